#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/core/status_record.hpp"
#include "bioloc/core/trajectory.hpp"

namespace bioloc {

/// @brief The header line of a status file.
inline constexpr const char* kStatusCsvHeader =
    "stamp,status,confidence,cov_xx,cov_xy,cov_yy,cov_yawyaw,hypotheses";
/// @brief The header line of a hypotheses file.
inline constexpr const char* kHypothesesCsvHeader = "stamp,rank,x,y,yaw,weight";

/// @brief Writes a status file atomically through the output module: the header
/// kStatusCsvHeader, then one row per record (docs/EVALUATION.md, "Status file"). Numbers
/// are written in their shortest round-trip form, so readStatusCsv gives the records back
/// exactly (of the covariance, only xx, xy, yy and yawyaw). A ".gz" path is compressed.
/// @throws std::invalid_argument for a record readStatusCsv would reject (non-finite
/// number, confidence outside [0, 1], negative variance, |xy| > sqrt(xx yy), a stamp lower
/// than the previous one), OutputPathError or WriteError naming the file.
void writeStatusCsv(const std::filesystem::path& path, const std::vector<StatusRecord>& records);

/// @brief Reads a status file written by writeStatusCsv (or by hand; plain or gzip).
/// Stamps may repeat, as a TUM trajectory's may, but never decrease.
/// @throws InputError "file:line: what" for a missing or wrong header, a row without
/// exactly 8 comma-separated fields, an unknown status, a field that is not a number, a
/// non-finite number, a confidence outside [0, 1], a negative variance, a covariance that
/// is not positive semi-definite, a hypotheses count that is not a non-negative integer or
/// a stamp lower than the previous row's.
std::vector<StatusRecord> readStatusCsv(const std::filesystem::path& path);

/// @brief Checks that a status file's rows pair one to one with the estimate's poses, as
/// `localize --status` writes them: row i (line i + 2) has the stamp of pose i.
/// @param estimate_name the estimate's file, for the message.
/// @throws InputError naming the status file and the first row that does not pair.
void checkStatusPairing(const Trajectory& estimate, const std::string& estimate_name,
                        const std::vector<StatusRecord>& rows, const std::string& status_path);

/// @brief What `bioloc evaluate --status` reads of one run: its status file, checked to pair
/// with `estimate` (checkStatusPairing), and its hypotheses file when `hypotheses_path` is
/// not empty. The kidnaps and the cue intervals, which come from the case, are left for
/// the caller.
/// @throws InputError naming the file and line, as the readers and the pairing check do.
StatusEvaluationInput readStatusInput(const Trajectory& estimate, const std::string& estimate_name,
                                      const std::string& status_path,
                                      const std::string& hypotheses_path);

/// @brief Writes a hypotheses file atomically: the header kHypothesesCsvHeader, then per
/// pose stamp its top hypotheses, rank 1, 2, ... k, most weighted first. Shortest
/// round-trip numbers, so readHypothesesCsv gives the records back exactly.
/// @throws std::invalid_argument for records readHypothesesCsv would reject,
/// OutputPathError or WriteError naming the file.
void writeHypothesesCsv(const std::filesystem::path& path,
                        const std::vector<HypothesisRecord>& records);

/// @brief Reads a hypotheses file (plain or gzip).
/// @throws InputError "file:line: what" for a missing or wrong header, a row without
/// exactly 6 fields, a field that is not a number, a non-finite number, a weight outside
/// [0, 1], a rank that is not 1 after the previous stamp's last or the previous rank + 1
/// at the same stamp, a weight above the previous rank's, or a stamp lower than the
/// previous row's.
std::vector<HypothesisRecord> readHypothesesCsv(const std::filesystem::path& path);

}  // namespace bioloc
