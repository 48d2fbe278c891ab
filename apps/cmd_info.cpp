// `bioloc info`: what is in a map, a log or a case directory, for a quick sanity check.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "bag_commands.hpp"
#include "bioloc/core/error.hpp"
#include "bioloc/core/occupancy_grid.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "bioloc/frontend/log_summary.hpp"
#include "bioloc/frontend/tum_io.hpp"
#include "bioloc/maps/map_loader.hpp"
#include "bioloc/maps/octomap_ground.hpp"
#include "bioloc/maps/octomap_height_histogram.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "command_registry.hpp"
#include "ground_options.hpp"

namespace bioloc::cli {
namespace {

namespace fs = std::filesystem;

bool hasExtension(const fs::path& path, std::initializer_list<const char*> extensions) {
  const std::string ext = path.extension().string();
  for (const char* e : extensions) {
    if (ext == e) return true;
  }
  return false;
}

void printGrid(const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  const double cell_area = g.resolution * g.resolution;
  const auto free = map.count(Occupancy::Free);
  std::printf("  size        %d x %d cells, %.2f x %.2f m\n", g.width, g.height, g.sizeX(),
              g.sizeY());
  std::printf("  resolution  %.4f m/cell\n", g.resolution);
  std::printf("  origin      (%.3f, %.3f) m\n", g.origin_x, g.origin_y);
  std::printf("  free        %zu cells, %.2f m^2\n", free, static_cast<double>(free) * cell_area);
  std::printf("  occupied    %zu cells\n", map.count(Occupancy::Occupied));
  std::printf("  unknown     %zu cells\n", map.count(Occupancy::Unknown));
}

void printMap(const fs::path& yaml) {
  const OccupancyGrid map = loadRosMap(yaml);
  std::printf("map %s\n", yaml.string().c_str());
  printGrid(map);
}

// Where the occupied voxels are, by height: floors, tables and ceilings show as peaks.
void printHeightHistogram(const octomap::AbstractOccupancyOcTree& tree) {
  const HeightHistogram h = occupiedHeightHistogram(tree);
  if (h.voxels.empty()) return;
  std::size_t peak = 1;
  for (const std::size_t n : h.voxels) peak = std::max(peak, n);
  std::printf("  occupied voxels by height (%g m bins):\n", h.bin);
  for (std::size_t i = 0; i < h.voxels.size(); ++i) {
    const double lo = h.z0 + static_cast<double>(i) * h.bin;
    const int bar = static_cast<int>(40 * h.voxels[i] / peak);
    std::printf("    %7.2f .. %7.2f m %10zu %.*s\n", lo, lo + h.bin, h.voxels[i], bar,
                "########################################");
  }
}

void printGroundRange(const octomap::AbstractOccupancyOcTree& tree, const MapLoadOptions& band) {
  const GroundSurface ground = estimateOctomapGround(tree, band.ground);
  const GroundRange r = groundRange(ground);
  std::printf("  ground      %zu of %zu voxel columns estimated (%zu steeper than %g deg)\n",
              r.cells, ground.height.cells.size(), ground.steep_cells, band.ground.max_slope_deg);
  if (r.cells == 0) return;
  std::printf("  ground z    %.2f .. %.2f m, median %.2f m, 5-95 %% %.2f .. %.2f m\n", r.min, r.max,
              r.median, r.p05, r.p95);
  std::printf(
      "  (a band B m above the ground is about B + %.2f m in the map's frame where the ground is "
      "at its median)\n",
      r.median);
}

void printOctomap(const fs::path& path, const MapLoadOptions& band) {
  OctomapFileHeader header;
  const OctomapTree tree = readOctomap(path, &header);
  const OctomapSummary s = summarizeOctomap(*tree);
  std::printf("octomap %s\n", path.string().c_str());
  std::printf("  tree        %s (%s file), %zu nodes\n", s.tree_type.c_str(),
              header.binary ? "binary .bt" : "full .ot", s.nodes);
  std::printf("  resolution  %.4f m\n", s.resolution);
  std::printf("  leaves      %zu occupied, %zu free (%zu above the finest level)\n",
              s.occupied_leaves, s.free_leaves, s.coarse_leaves);
  std::printf("  bounds      (%.2f, %.2f, %.2f) .. (%.2f, %.2f, %.2f) m\n", s.min[0], s.min[1],
              s.min[2], s.max[0], s.max[1], s.max[2]);
  printHeightHistogram(*tree);
  printGroundRange(*tree, band);
  if (!band.z_min || !band.z_max) {
    std::printf("  (give --z-min and --z-max for the 2D slice of a height band)\n");
    return;
  }
  const bool ground = band.z_reference == ZReference::Ground;
  const OccupancyGrid map = sliceOctomap(
      *tree, {*band.z_min, *band.z_max, band.resolution, band.z_reference, band.ground});
  if (map.geometry().size() == 0) {
    throw InputError(path.string(), std::string("no known voxel lies in the height band") +
                                        (ground ? " above the estimated ground" : ""));
  }
  std::printf("slice [%g, %g] m%s\n", *band.z_min, *band.z_max, ground ? " above the ground" : "");
  printGrid(map);
}

void printLog(const fs::path& log) {
  const LogSummary s = summarizeLog(log);
  std::printf("log %s\n", log.string().c_str());
  std::printf("  lines       %zu (%zu comments)\n", s.stats.lines, s.stats.comments);
  std::printf("  messages    %zu laser, %zu odometry, %zu truepos, %zu param\n", s.stats.laser,
              s.stats.odom, s.stats.truepos, s.stats.param);
  for (const auto& [type, count] : s.stats.skipped) {
    std::printf("  skipped     %zu %s (unknown message type)\n", count, type.c_str());
  }
  if (s.stats.laser + s.stats.odom + s.stats.truepos > 0) {
    std::printf("  duration    %.3f s (%.6f .. %.6f)\n", s.last_stamp - s.first_stamp,
                s.first_stamp, s.last_stamp);
  }
  if (s.stats.laser > 0) {
    std::string types;
    for (const auto& t : s.laser_types_seen) types += (types.empty() ? "" : ", ") + t;
    const double deg = 180.0 / std::numbers::pi;
    std::printf(
        "  laser       %s; %zu..%zu beams from %.2f to %.2f deg, step %.3f deg, max %.2f m\n",
        types.c_str(), s.beams_min, s.beams_max, s.angle_min * deg, s.angle_max * deg,
        s.angle_increment * deg, s.range_max);
  }
  if (s.stats.invalid_ranges > 0) {
    std::printf("  warning     %zu NaN/inf/negative ranges kept as invalid beams\n",
                s.stats.invalid_ranges);
  }
  if (s.stats.backwards_stamps > 0) {
    std::printf("  warning     %zu timestamps go backwards\n", s.stats.backwards_stamps);
  }
}

void printCase(const fs::path& root) {
  const CaseDirectory dir{root};
  std::printf("case %s\n", root.string().c_str());
  const CaseMeta meta = readCaseMeta(dir.meta());
  std::printf("  scenario    %s\n", meta.scenario.c_str());
  if (meta.initial_pose) {
    std::printf("  initial     (%.3f, %.3f, %.3f rad)\n", meta.initial_pose->x,
                meta.initial_pose->y, meta.initial_pose->theta);
  }
  for (const double t : meta.kidnaps) std::printf("  kidnap at   %.2f s\n", t);
  const Trajectory truth = readTum(dir.groundTruth());
  std::printf("  groundtruth %zu poses\n", truth.size());
  printMap(dir.mapYaml());
  printLog(dir.runLog());
}

}  // namespace

void registerInfo(CLI::App& app, CommandRegistry& registry) {
  auto paths = std::make_shared<std::vector<std::string>>();
  auto band = std::make_shared<MapLoadOptions>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a map, a CARMEN log or a case directory");
  sub->footer(
      "Summarise a map (ROS map YAML), an OctoMap (.bt, .ot; with --z-min/--z-max also its\n"
      "2D slice), a CARMEN log (.log, .clf, .gz), a ROS 1 bag (.bag: topics, types, counts\n"
      "and rates) or a case directory.\n"
      "Examples:\n"
      "  bioloc info data/sim-maze-tracking/map.yaml\n"
      "  bioloc info data/radish/freiburg-079-corrected.log.gz\n"
      "  bioloc info data/sim-maze-tracking\n"
      "  bioloc info data/octomap/fr_079.bt --z-min 0.2 --z-max 1.8\n"
      "  bioloc info data/octomap/fr_079.bt --z-reference ground --z-min 0.2 --z-max 1.8\n"
      "An OctoMap's summary includes the height histogram of its occupied voxels and the\n"
      "height range of its estimated ground, to choose a band from.\n" +
      std::string(groundReferenceHelp()));
  sub->add_option("paths", *paths, "Maps, logs or case directories")
      ->required()
      ->check(CLI::ExistingPath);
  sub->add_option("--z-min", band->z_min, "OctoMaps: bottom of the height band to slice, m");
  sub->add_option("--z-max", band->z_max, "OctoMaps: top of the height band to slice, m");
  addGroundOptions(sub, *band);
  registry.add(sub, [paths, band] {
    for (const std::string& p : *paths) {
      const fs::path path(p);
      if (fs::is_directory(path)) {
        printCase(path);
      } else if (hasExtension(path, {".yaml", ".yml"})) {
        printMap(path);
      } else if (isOctomapPath(path)) {
        printOctomap(path, *band);
      } else if (hasExtension(path, {".log", ".clf", ".gz", ".txt"})) {
        printLog(path);
      } else if (isBagPath(path)) {
        printBagInfo(path);  // bag_commands.cpp
      } else {
        throw InputError(p,
                         "unknown kind of file: expected a map .yaml, an OctoMap (.bt, .ot), "
                         "a CARMEN log (.log, .clf, .gz), a ROS bag (.bag) or a case directory");
      }
    }
    return 0;
  });
}

}  // namespace bioloc::cli
