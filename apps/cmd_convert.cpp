// `bioloc convert radish`: a SLAM-corrected Radish CARMEN log becomes a localization case.
// `bioloc convert bag`: a ROS 1 bag's scans and odometry become a CARMEN log or a case.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "bag_commands.hpp"
#include "bioloc/core/error.hpp"
#include "bioloc/frontend/radish_converter.hpp"
#include "bioloc/frontend/rosbag_conversion.hpp"
#include "bioloc/io/output_directory.hpp"
#include "command_files.hpp"
#include "command_registry.hpp"
#include "option_checks.hpp"

namespace bioloc::cli {
namespace {

/// Where a conversion writes: both subcommands take --output and --force alike.
struct ConversionOutput {
  std::string path;
  bool force = false;

  void addOptions(CLI::App* sub, const std::string& help) {
    sub->add_option("--output", path, help)->required();
    sub->add_flag("--force", force, "Write into a non-empty output directory");
  }
  /// Claims the output as a case directory, refused if it holds files and --force is not
  /// given; checked before any conversion work.
  void claimDirectory(CommandFiles& files) const {
    files.outputDirectory(path);
    io::refuseNonEmptyDirectory(path, force, "--force");
  }
};

struct ConvertOptions {
  std::string log;
  ConversionOutput output;
  RadishConversionParams params;
};

struct ConvertBagOptions {
  BagOptions bag;
  ConversionOutput output;
};

void registerConvertBag(CLI::App* convert, CommandRegistry& registry) {
  auto opt = std::make_shared<ConvertBagOptions>();
  CLI::App* sub = convert->add_subcommand(
      "bag", "Convert a ROS 1 bag's scans and odometry into a CARMEN log or a case directory");
  sub->footer(
      "Pairs each scan with the odometry interpolated at its stamp and writes, in stamp\n"
      "order, one ROBOTLASER1 line per scan (robot pose = that odometry, laser pose = it\n"
      "composed with the sensor's mount) and one ODOM line per odometry sample.\n"
      "OUTPUT ending in .log, .clf, .log.gz or .clf.gz is that CARMEN log; anything else is\n"
      "a case directory: run.log and meta.json (scenario global). No map is included: put\n"
      "one in as map.yaml/map.pgm (or build one with `bioloc map`).\n" +
      bagSourceHelp() +
      "Examples:\n"
      "  bioloc info run.bag\n"
      "  bioloc convert bag run.bag --scan-topic /scan --odom-topic /odom --output run.log\n"
      "  bioloc convert bag run.bag --cloud-topic /velodyne_points --cloud-z-min 0.2 \\\n"
      "         --cloud-z-max 1.8 --odom-frame odom --base-frame base_link --output cases/run");
  sub->add_option("bag", opt->bag.bag, "ROS 1 bag (.bag)")->required()->check(CLI::ExistingFile);
  opt->output.addOptions(sub, "CARMEN log (.log, .clf, .gz) or case directory");
  addBagSourceOptions(sub, opt->bag);
  registry.add(sub, [opt] {
    const BagSource source = opt->bag.checkedSource();
    CommandFiles files;
    files.input(opt->bag.bag);
    const std::string& output = opt->output.path;
    if (isCarmenLogPath(output)) {
      files.output(output);
    } else {
      opt->output.claimDirectory(files);
    }
    const BagConversionReport r = convertBag(opt->bag.bag, source, output);
    std::printf("%s %s\n", r.case_directory ? "case" : "log", output.c_str());
    std::printf("  scans       %zu of %zu paired with odometry, over %.1f s\n", r.bag.scans,
                r.bag.scan_messages, r.duration);
    std::printf("  odometry    %zu ODOM lines\n", r.odometry_lines);
    std::printf("  sensor      frame %s, mount from %s\n",
                r.bag.sensor_frame.empty() ? "(none)" : r.bag.sensor_frame.c_str(),
                r.bag.mount_source.c_str());
    if (r.bag.without_odometry > 0) {
      std::fprintf(stderr, "bioloc: warning: %zu scans skipped: outside the odometry's time span\n",
                   r.bag.without_odometry);
    }
    return 0;
  });
}

void addRadishOptions(CLI::App* sub, ConvertOptions& opt) {
  sub->add_option("log", opt.log, "Corrected CARMEN log (.log, .clf or .gz)")
      ->required()
      ->check(CLI::ExistingFile);
  opt.output.addOptions(sub, "Case directory to write");
  sub->add_option("--kidnap", opt.params.kidnaps, "Number of artificial kidnaps to splice in")
      ->capture_default_str()
      ->check(CLI::Range(0, 10));
  sub->add_option("--kidnap-first", opt.params.first_kidnap_time,
                  "Seconds after the start of the first kidnap")
      ->capture_default_str()
      ->check(nonNegativeNumber());
  sub->add_option("--kidnap-spacing", opt.params.kidnap_spacing, "Seconds between kidnaps")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--resolution", opt.params.mapping.resolution, "Map resolution, m/cell")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--max-range", opt.params.mapping.max_range,
                  "Readings longer than this (m) are not used for mapping")
      ->capture_default_str()
      ->check(positiveNumber());
  sub->add_option("--source", opt.params.source_name,
                  "Name of the data set for meta.json, e.g. \"Radish, Freiburg building 079\"");
  sub->add_flag("--gzip", opt.params.compress_log, "Write run.log.gz instead of run.log");
  sub->add_flag("!--keep-reverse-sign", opt.params.repair_reverse_motion,
                "Keep odometry increments as logged even where the corrected path backs up\n"
                "and the odometry does not (by default their translation is mirrored)");
  sub->add_option("--keep-every", opt.params.keep_every,
                  "Keep every Nth laser scan (odometry all kept; the map still uses every\n"
                  "scan): a sparse-scan case with large odometry steps between scans")
      ->capture_default_str()
      ->check(wholeNumberIn(1, 1000000, "N"));
}

void printRadishReport(const RadishConversionReport& r, const std::string& output,
                       const RadishConversionParams& params) {
  std::printf("case %s\n", output.c_str());
  std::printf("  scans       %zu of %zu in the source, %zu ODOM lines\n", r.output_scans,
              r.source_scans, r.output_odometry);
  std::printf("  duration    %.1f s, ground truth travels %.1f m\n", r.duration, r.path_length);
  std::printf("  map         %d x %d cells at %.3f m\n", r.map_width, r.map_height,
              params.mapping.resolution);
  std::printf("  timestamps  %s\n", r.timestamp_note.c_str());
  std::printf("  truth       %.2f%% of scans on free cells\n", 100.0 * r.truth_in_free_fraction);
  if (params.kidnaps == 0) {
    std::printf("  odometry    drifts %.2f m from the truth by the end (max %.2f m)\n",
                r.odometry_drift_final, r.odometry_drift_max);
  }
  if (r.dropped_scans > 0) {
    std::printf(
        "  thinned     1 scan in %zu kept; %zu dropped, their odometry kept as ODOM lines\n",
        params.keep_every, r.dropped_scans);
  }
  if (r.reverse_steps_repaired > 0) {
    std::printf(
        "  reversing   %zu odometry steps mirrored: the log drops the sign of reverse "
        "motion\n",
        r.reverse_steps_repaired);
  }
  for (std::size_t k = 0; k < r.kidnap_stamps.size(); ++k) {
    std::printf("  kidnap      at %.2f s, %.2f m\n", r.kidnap_stamps[k], r.kidnap_distances[k]);
  }
}

void registerConvertRadish(CLI::App* convert, CommandRegistry& registry) {
  auto opt = std::make_shared<ConvertOptions>();
  CLI::App* sub = convert->add_subcommand(
      "radish", "Convert a SLAM-corrected Radish log into a case directory");
  sub->footer(
      "Convert a SLAM-corrected Radish CARMEN log (FLASER lines carrying corrected poses,\n"
      "ODOM lines = last corrected pose + raw odometry increment) into a case directory:\n"
      "  map.yaml/map.pgm  occupancy map, log-odds ray casting on the corrected poses\n"
      "  run.log           ODOM + ROBOTLASER1 + TRUEPOS with the raw odometry rebuilt\n"
      "  groundtruth.tum   the corrected poses, one per scan\n"
      "  meta.json         scenario, initial pose, kidnap times, timestamp notes\n"
      "With --kidnap N the log is spliced N times (near 50 s, 150 s, ...): the robot jumps\n"
      "1-3 m (even splices) or more than 5 m (odd splices) while odometry reports no motion.\n"
      "With --keep-every N only every Nth scan goes into run.log and groundtruth.tum; the\n"
      "odometry of the others stays as ODOM lines (a sparse-scan case).\n"
      "Examples:\n"
      "  bioloc convert radish freiburg-079-corrected.log.gz --output cases/fr079 \\\n"
      "         --source \"Radish, Freiburg building 079\"\n"
      "  bioloc convert radish freiburg-101-corrected.log.gz --output cases/fr101-sparse \\\n"
      "         --keep-every 5");
  addRadishOptions(sub, *opt);
  registry.add(sub, [opt] {
    CommandFiles files;
    files.input(opt->log);
    opt->output.claimDirectory(files);
    const RadishConversionReport r = convertRadish(opt->log, opt->output.path, opt->params);
    printRadishReport(r, opt->output.path, opt->params);
    return 0;
  });
}

}  // namespace

void registerConvert(CLI::App& app, CommandRegistry& registry) {
  CLI::App* convert = app.add_subcommand(
      "convert",
      "Turn recorded data sets into bioloc case directories (`convert radish`, `convert bag`)");
  convert->require_subcommand(1);
  registerConvertRadish(convert, registry);
  registerConvertBag(convert, registry);
}

}  // namespace bioloc::cli
