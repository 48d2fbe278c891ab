#pragma once

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bioloc/core/pose2d.hpp"
#include "bioloc/io/output_directory.hpp"

namespace bioloc {

/// @brief The description of a localization case (meta.json in a case directory).
///
/// File format: a JSON object
/// `{"scenario": "tracking|global|kidnap", "initial_pose": [x, y, yaw] or null,
///   "initial_sigma": [sigma_xy, sigma_yaw] or null, "kidnaps": [t, ...], ...}`.
/// "scenario" is required; the others may be absent. Any other key is kept in `extra`.
struct CaseMeta {
  /// tracking (initial pose known), global (unknown) or kidnap (moved without odometry).
  std::string scenario = "tracking";
  std::optional<Pose2D> initial_pose;                  ///< metres, metres, radians
  std::optional<std::array<double, 2>> initial_sigma;  ///< [sigma_xy m, sigma_yaw rad], >= 0
  /// Times (s, same clock as the log's ipc stamps) of the kidnappings, non-decreasing.
  std::vector<double> kidnaps;
  nlohmann::json extra = nlohmann::json::object();  ///< any other keys, preserved on round trip
};

/// @brief Reads and validates meta.json; throws InputError naming the file (and the line,
/// for JSON syntax errors).
CaseMeta readCaseMeta(const std::filesystem::path& meta_json);

/// @brief Writes meta.json atomically (temp file + rename).
///
/// Throws std::invalid_argument for a CaseMeta that readCaseMeta would reject (unknown
/// scenario, non-finite numbers, negative sigmas, unsorted kidnaps, `extra` not an object
/// or holding one of the reserved keys) and OutputPathError or WriteError on I/O failure.
void writeCaseMeta(const std::filesystem::path& meta_json, const CaseMeta& meta);

/// @brief The entries of a case directory (what simulate and convert write): map.yaml,
/// map.pgm, run.log or run.log.gz, groundtruth.tum, meta.json and landmarks.txt. Writing a
/// case again drops the old ones, landmarks included, and keeps any other file.
io::DirectoryLayout caseDirectoryLayout();

/// @brief The files of one localization case, all in one directory.
struct CaseDirectory {
  std::filesystem::path root;  ///< the case's directory

  /// @brief root/map.yaml: the ROS map the robot localizes on.
  [[nodiscard]] std::filesystem::path mapYaml() const;
  /// @brief root/run.log, or root/run.log.gz when only the compressed log exists.
  [[nodiscard]] std::filesystem::path runLog() const;
  /// @brief root/groundtruth.tum: the true trajectory.
  [[nodiscard]] std::filesystem::path groundTruth() const;
  /// @brief root/meta.json: the CaseMeta.
  [[nodiscard]] std::filesystem::path meta() const;
  /// @brief root/landmarks.txt: the view-cell landmarks stored beside the map
  /// (docs/LANDMARKS.md).
  [[nodiscard]] std::filesystem::path landmarks() const;
};

}  // namespace bioloc
