// `bioloc map`: build an occupancy map from a log with known poses, or slice an OctoMap.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/log_mapping.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "command_registry.hpp"

namespace bioloc::cli {
namespace {

struct MapOptions {
  std::string log, octomap, poses = "laser", output;
  std::optional<double> z_min, z_max;
  LogOddsMapperParams params;
};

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
      "if only free voxels do, unknown otherwise; at the tree's resolution unless --resolution.\n"
      "Writes DIR/map.yaml and DIR/map.pgm.\n"
      "Examples:\n"
      "  bioloc map --log data/radish/freiburg-101-corrected.log.gz --poses laser \\\n"
      "             --resolution 0.05 --output maps/fr101\n"
      "  bioloc map --octomap data/octomap/fr_079.bt --z-min 0.2 --z-max 1.8 --output maps/fr079");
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
          ->check(CLI::PositiveNumber);
  sub->add_option("--max-range", o->params.max_range, "Readings longer than this (m) are not used")
      ->capture_default_str()
      ->check(CLI::PositiveNumber)
      ->excludes(octomap);
  sub->add_option("--z-min", o->z_min, "Bottom of the OctoMap height band, m")->needs(octomap);
  sub->add_option("--z-max", o->z_max, "Top of the OctoMap height band, m")->needs(octomap);
  sub->add_option("--output", o->output, "Directory for map.yaml and map.pgm")->required();
  registry.add(sub, [o, resolution] {
    const std::filesystem::path yaml = std::filesystem::path(o->output) / "map.yaml";
    if (!o->octomap.empty()) {
      if (!o->z_min || !o->z_max) throw ConfigError("--octomap needs --z-min and --z-max");
      const double cell = resolution->count() > 0 ? o->params.resolution : 0.0;
      const OccupancyGrid map = loadOctomapSlice(o->octomap, {*o->z_min, *o->z_max, cell});
      std::filesystem::create_directories(o->output);
      saveRosMap(map, yaml);
      const GridGeometry& g = map.geometry();
      std::printf("map %s: %d x %d cells at %.3f m, slice [%g, %g] m of %s\n",
                  yaml.string().c_str(), g.width, g.height, g.resolution, *o->z_min, *o->z_max,
                  o->octomap.c_str());
      return 0;
    }
    if (o->log.empty()) throw ConfigError("give --log (with --poses) or --octomap");
    LogMappingReport report;
    const OccupancyGrid map =
        mapFromLog(o->log, parseMappingPoseSource(o->poses), o->params, &report);
    std::filesystem::create_directories(o->output);
    saveRosMap(map, yaml);
    const GridGeometry& g = map.geometry();
    std::printf("map %s: %d x %d cells at %.3f m from %zu scans", yaml.string().c_str(), g.width,
                g.height, g.resolution, report.scans_used);
    if (report.scans_skipped > 0)
      std::printf(" (%zu without a pose skipped)", report.scans_skipped);
    std::printf("\n");
    return 0;
  });
}

}  // namespace bioloc::cli
