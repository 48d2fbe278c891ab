// `bioloc map`: build an occupancy map from a log with known poses.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/log_mapping.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "command_registry.hpp"

namespace bioloc::cli {
namespace {

struct MapOptions {
  std::string log, poses = "laser", output;
  LogOddsMapperParams params;
};

}  // namespace

void registerMap(CLI::App& app, CommandRegistry& registry) {
  auto o = std::make_shared<MapOptions>();
  CLI::App* sub = app.add_subcommand("map", "Build an occupancy map (ROS YAML+PGM) from a log");
  sub->footer(
      "Mapping with known poses: log-odds ray casting of every scan from its pose, as\n"
      "`convert radish` does. The poses come from --poses:\n"
      "  laser    each laser message's own pose (SLAM-corrected logs such as Radish's)\n"
      "  truepos  the TRUEPOS line stamped like the scan (bioloc simulate's logs)\n"
      "  GT.tum   a TUM trajectory, matched to each scan by the nearest stamp\n"
      "Writes DIR/map.yaml and DIR/map.pgm.\n"
      "Example:\n"
      "  bioloc map --log data/radish/freiburg-101-corrected.log.gz --poses laser \\\n"
      "             --resolution 0.05 --output maps/fr101");
  sub->add_option("--log", o->log, "CARMEN log (.log, .clf, .gz)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--poses", o->poses, "laser | truepos | a TUM file")->capture_default_str();
  sub->add_option("--resolution", o->params.resolution, "Map resolution, m/cell")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--max-range", o->params.max_range, "Readings longer than this (m) are not used")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--output", o->output, "Directory for map.yaml and map.pgm")->required();
  registry.add(sub, [o] {
    LogMappingReport report;
    const OccupancyGrid map =
        mapFromLog(o->log, parseMappingPoseSource(o->poses), o->params, &report);
    std::filesystem::create_directories(o->output);
    const std::filesystem::path yaml = std::filesystem::path(o->output) / "map.yaml";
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
