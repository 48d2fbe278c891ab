// `bioloc map`: build an occupancy map from a log with known poses, or slice an OctoMap.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/landmark_mapping.hpp"
#include "bioloc/frontend/localization_config.hpp"
#include "bioloc/frontend/log_mapping.hpp"
#include "bioloc/io/output_directory.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "ground_options.hpp"
#include "option_checks.hpp"

namespace bioloc::cli {
namespace {

struct MapOptions {
  std::string log, octomap, poses = "laser", output, config;
  bool landmarks = true;
  std::optional<double> z_min, z_max;
  MapLoadOptions slice;  // --z-reference and --max-slope of an OctoMap slice
  LogOddsMapperParams params;
};

// A map directory: the YAML, its image and the view cells of the mapping pass.
io::DirectoryLayout mapLayout() { return {{"map.yaml", "map.pgm", "landmarks.txt"}, {}}; }

void checkFiles(const MapOptions& o) {
  if (o.octomap.empty() && o.log.empty())
    throw ConfigError("give --log (with --poses) or --octomap");
  if (!o.octomap.empty() && (!o.z_min || !o.z_max)) {
    throw ConfigError("--octomap needs --z-min and --z-max");
  }
  if (o.octomap.empty() && o.slice.z_reference != ZReference::Absolute) {
    throw ConfigError("--z-reference applies to --octomap only");
  }
  CommandFiles files;
  files.input(o.octomap);
  files.input(o.log);
  files.input(o.config);
  if (o.poses != "laser" && o.poses != "truepos") files.input(o.poses);
  files.outputDirectory(o.output);
}

void printMap(const std::filesystem::path& yaml, const OccupancyGrid& map) {
  const GridGeometry& g = map.geometry();
  std::printf("map %s: %d x %d cells at %.3f m", yaml.string().c_str(), g.width, g.height,
              g.resolution);
}

int sliceOctomap(const MapOptions& o, bool resolution_given) {
  const double cell = resolution_given ? o.params.resolution : 0.0;
  io::OutputDirectory out(o.output, mapLayout());
  const OccupancyGrid map =
      loadOctomapSlice(o.octomap, {*o.z_min, *o.z_max, cell, o.slice.z_reference, o.slice.ground});
  saveRosMap(map, out.file("map.yaml"));
  out.commit();
  printMap(std::filesystem::path(o.output) / "map.yaml", map);
  const bool ground = o.slice.z_reference == ZReference::Ground;
  std::printf(", slice [%g, %g] m %s of %s\n", *o.z_min, *o.z_max,
              ground ? "above the ground" : "(absolute)", o.octomap.c_str());
  return 0;
}

int mapFromLog(const MapOptions& o) {
  LocalizationConfig config;
  if (!o.config.empty()) applyConfigYaml(o.config, config);
  io::OutputDirectory out(o.output, mapLayout());
  LogMappingReport report;
  const std::vector<PosedScan> scans =
      posedScansFromLog(o.log, parseMappingPoseSource(o.poses), &report);
  const OccupancyGrid map = buildOccupancyMap(scans, o.params);
  saveRosMap(map, out.file("map.yaml"));
  LandmarkMappingReport lm;
  std::vector<StoredViewCell> cells;
  if (o.landmarks) {
    cells = viewCellsFromScans(scans, config.posecell.viewcells, &lm);
    writeLandmarksFile(out.file("landmarks.txt"), cells,
                       "bioloc map: view cells of the mapping pass over " +
                           std::filesystem::path(o.log).filename().string() + " (--poses " +
                           std::filesystem::path(o.poses).filename().string() + ")");
  }
  out.commit();
  printMap(std::filesystem::path(o.output) / "map.yaml", map);
  std::printf(" from %zu scans", report.scans_used);
  if (report.scans_skipped > 0) std::printf(" (%zu without a pose skipped)", report.scans_skipped);
  std::printf("\n");
  if (o.landmarks) {
    std::printf(
        "landmarks %s: %zu view cells from %zu scans (%.1f corners per scan, %zu scans with "
        "too few corners)\n",
        (std::filesystem::path(o.output) / "landmarks.txt").string().c_str(), cells.size(),
        lm.scans, lm.corners_per_scan, lm.without_corners);
  }
  return 0;
}

}  // namespace

void registerMap(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* sub = app.add_subcommand(
      "map", "Build an occupancy map (ROS YAML+PGM) from a log, or slice an OctoMap");
  sub->footer(
      "Mapping with known poses: log-odds ray casting of every scan from its pose, as\n"
      "`convert radish` does. The poses come from --poses:\n"
      "  laser    each laser message's own pose (SLAM-corrected logs such as Radish's)\n"
      "  truepos  the TRUEPOS line stamped like the scan (bioloc simulate's logs)\n"
      "  GT.tum   a TUM trajectory, matched to each scan by the nearest stamp\n"
      "OctoMap slicing (--octomap FILE.bt|.ot --z-min A --z-max B): a cell is occupied if an\n"
      "occupied voxel of the height band [A, B] (metres, the OctoMap's frame) overlaps it, free\n"
      "if only free voxels do, unknown otherwise; at the tree's resolution unless --resolution.\n" +
      std::string(groundReferenceHelp()) +
      "Writes DIR/map.yaml and DIR/map.pgm. A log also gives DIR/landmarks.txt: the local\n"
      "view cells of the mapping pass (corner landmarks, registered where a place is new;\n"
      "docs/LANDMARKS.md), which `localize` and `compare` use to recover from kidnapping.\n"
      "Their parameters are the viewcells: section of --config (docs/PARAMETERS.md).\n"
      "Examples:\n"
      "  bioloc map --log data/radish/freiburg-101-corrected.log.gz --poses laser \\\n"
      "             --resolution 0.05 --output maps/fr101\n"
      "  bioloc map --octomap data/octomap/fr_079.bt --z-min 0.2 --z-max 1.8 --output maps/fr079\n"
      "  bioloc map --octomap campus.bt --z-reference ground --z-min 0.3 --z-max 1.5 \\\n"
      "             --max-slope 25 --output maps/campus");
  auto* log =
      sub->add_option("--log", o->log, "CARMEN log (.log, .clf, .gz)")->check(CLI::ExistingFile);
  auto* octomap = sub->add_option("--octomap", o->octomap, "OctoMap to slice (.bt, .ot)")
                      ->check(CLI::ExistingFile)
                      ->excludes(log);
  sub->add_option("--poses", o->poses, "laser | truepos | a TUM file")
      ->capture_default_str()
      ->excludes(octomap);
  auto* resolution =
      sub->add_option("--resolution", o->params.resolution,
                      "Map resolution, m/cell (OctoMap: default the tree's resolution)")
          ->capture_default_str()
          ->check(positiveNumber());
  sub->add_option("--max-range", o->params.max_range, "Readings longer than this (m) are not used")
      ->capture_default_str()
      ->check(positiveNumber())
      ->excludes(octomap);
  sub->add_option("--z-min", o->z_min, "Bottom of the OctoMap height band, m")
      ->check(finiteNumber())
      ->needs(octomap);
  sub->add_option("--z-max", o->z_max, "Top of the OctoMap height band, m")
      ->check(finiteNumber())
      ->needs(octomap);
  addGroundOptions(sub, o->slice);
  sub->add_option("--config", o->config, "YAML parameters; its viewcells: section is used")
      ->check(CLI::ExistingFile)
      ->excludes(octomap);
  sub->add_flag("!--no-landmarks", o->landmarks, "Do not run the view-cell mapping pass")
      ->excludes(octomap);
  sub->add_option("--output", o->output, "Directory for map.yaml, map.pgm (and landmarks.txt)")
      ->required();
  registry.add(sub, [o, resolution] {
    checkFiles(*o);
    if (!o->octomap.empty()) return sliceOctomap(*o, resolution->count() > 0);
    return mapFromLog(*o);
  });
}

}  // namespace bioloc::cli
