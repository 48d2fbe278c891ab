#include "bioloc/frontend/status_log.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "bioloc/core/error.hpp"
#include "bioloc/core/status_evaluation.hpp"
#include "bioloc/io/output_file.hpp"
#include "line_source.hpp"
#include "text_fields.hpp"

namespace bioloc {

namespace {

constexpr std::size_t kStatusFields = 8;
constexpr std::size_t kHypothesisFields = 6;
// xy² may exceed xx·yy by this much relative rounding and still be a covariance: a
// perfectly correlated one written and read back must stay valid.
constexpr double kCorrelationSlack = 1e-9;

// The rules both the writer and the reader apply: the text of what is wrong, or nothing.
std::optional<std::string> statusProblem(const StatusRecord& r) {
  const Eigen::Matrix3d& c = r.covariance;
  const std::array<std::pair<const char*, double>, 6> numbers = {{{"stamp", r.stamp},
                                                                  {"confidence", r.confidence},
                                                                  {"cov_xx", c(0, 0)},
                                                                  {"cov_xy", c(0, 1)},
                                                                  {"cov_yy", c(1, 1)},
                                                                  {"cov_yawyaw", c(2, 2)}}};
  for (const auto& [name, value] : numbers) {
    if (!std::isfinite(value)) return std::string(name) + " is not finite";
  }
  if (r.confidence < 0.0 || r.confidence > 1.0) {
    return "confidence " + detail::formatShortest(r.confidence) + " is outside [0, 1]";
  }
  for (const auto& [name, value] : {std::pair{"cov_xx", c(0, 0)}, std::pair{"cov_yy", c(1, 1)},
                                    std::pair{"cov_yawyaw", c(2, 2)}}) {
    if (value < 0.0)
      return std::string(name) + " " + detail::formatShortest(value) +
             " is negative: a variance is >= 0";
  }
  if (c(0, 1) * c(0, 1) > c(0, 0) * c(1, 1) * (1.0 + kCorrelationSlack)) {
    return "cov_xy " + detail::formatShortest(c(0, 1)) +
           " is larger than sqrt(cov_xx * cov_yy): not a covariance";
  }
  return std::nullopt;
}

std::optional<std::string> hypothesisProblem(const HypothesisRecord& h) {
  const std::array<std::pair<const char*, double>, 5> numbers = {{{"stamp", h.stamp},
                                                                  {"x", h.pose.x},
                                                                  {"y", h.pose.y},
                                                                  {"yaw", h.pose.theta},
                                                                  {"weight", h.weight}}};
  for (const auto& [name, value] : numbers) {
    if (!std::isfinite(value)) return std::string(name) + " is not finite";
  }
  if (h.weight < 0.0 || h.weight > 1.0) {
    return "weight " + detail::formatShortest(h.weight) + " is outside [0, 1]";
  }
  if (h.rank < 1) return "rank " + std::to_string(h.rank) + " is not a positive integer";
  return std::nullopt;
}

// Ranks run 1..k at each stamp, most weighted first; a new stamp starts again at 1.
std::optional<std::string> hypothesisOrderProblem(const HypothesisRecord* previous,
                                                  const HypothesisRecord& h) {
  if (previous != nullptr && h.stamp < previous->stamp) {
    return "stamp " + detail::formatShortest(h.stamp) + " is lower than the previous row's";
  }
  if (h.rank == 1) return std::nullopt;
  if (previous == nullptr || h.rank != previous->rank + 1 || h.stamp != previous->stamp) {
    return "rank " + std::to_string(h.rank) + " does not follow rank " +
           std::to_string(h.rank - 1) + " of the same stamp (ranks run 1..k per stamp)";
  }
  if (h.weight > previous->weight) {
    return "weight " + detail::formatShortest(h.weight) + " is above rank " +
           std::to_string(previous->rank) + "'s (ranks go by weight, highest first)";
  }
  return std::nullopt;
}

// Comma-separated fields, each without surrounding blanks.
void splitCsv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t begin = 0;
  while (true) {
    const std::size_t comma = line.find(',', begin);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    fields.push_back(detail::trimFields(line.substr(begin, end - begin)));
    if (comma == std::string_view::npos) return;
    begin = comma + 1;
  }
}

// Throws the error about the line the source is at.
struct RowError {
  const detail::LineSource& source;
  [[noreturn]] void operator()(const std::string& what) const {
    throw InputError(source.name(), source.lineNumber(), what);
  }
};

// Reads the rows of a CSV file after checking its header; calls row(fields, fail) for each.
template <typename Row>
void readCsvRows(const std::filesystem::path& path, const char* header, std::size_t columns,
                 Row&& row) {
  detail::LineSource source(path);
  const RowError fail{source};
  std::string line;
  if (!source.next(line)) {
    throw InputError(source.name(), std::string("is empty; expected the header ") + header);
  }
  if (detail::trimFields(line) != header) {
    fail("header is " + detail::quoteField(detail::trimFields(line)) + ", expected " + header);
  }
  std::vector<std::string_view> fields;
  while (source.next(line)) {
    if (detail::trimFields(line).empty())
      fail("is empty; expected a row of " + std::string(header));
    splitCsv(line, fields);
    if (fields.size() != columns) {
      fail("has " + std::to_string(fields.size()) + " fields, expected " + std::to_string(columns) +
           " (" + header + ")");
    }
    row(fields, fail);
  }
}

double numberField(std::string_view field, const char* name, const RowError& fail) {
  const auto value = detail::parseDouble(field);
  if (!value) fail(std::string(name) + " is not a number: " + detail::quoteField(field));
  if (!std::isfinite(*value))
    fail(std::string(name) + " is not finite: " + detail::quoteField(field));
  return *value;
}

long long integerField(std::string_view field, const char* name, long long min, long long max,
                       const RowError& fail) {
  const auto value = detail::parseInteger(field);
  if (!value || *value < min || *value > max) {
    fail(std::string(name) + " is not an integer in [" + std::to_string(min) + ", " +
         std::to_string(max) + "]: " + detail::quoteField(field));
  }
  return *value;
}

std::string number(double value) { return detail::formatShortest(value); }

}  // namespace

void writeStatusCsv(const std::filesystem::path& path, const std::vector<StatusRecord>& records) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    std::optional<std::string> problem = statusProblem(records[i]);
    if (!problem && i > 0 && records[i].stamp < records[i - 1].stamp) {
      problem = "stamp is lower than the previous record's";
    }
    if (problem) {
      throw std::invalid_argument("writeStatusCsv: record " + std::to_string(i) + ": " + *problem);
    }
  }
  io::OutputFile file(path);
  file.write(std::string(kStatusCsvHeader) + "\n");
  std::string row;
  for (const StatusRecord& r : records) {
    const Eigen::Matrix3d& c = r.covariance;
    row = number(r.stamp) + "," + std::string(statusName(r.status)) + "," + number(r.confidence) +
          "," + number(c(0, 0)) + "," + number(c(0, 1)) + "," + number(c(1, 1)) + "," +
          number(c(2, 2)) + "," + std::to_string(r.hypotheses) + "\n";
    file.write(row);
  }
  file.commit();
}

std::vector<StatusRecord> readStatusCsv(const std::filesystem::path& path) {
  std::vector<StatusRecord> records;
  readCsvRows(path, kStatusCsvHeader, kStatusFields,
              [&](const std::vector<std::string_view>& f, const RowError& fail) {
                StatusRecord r;
                r.stamp = numberField(f[0], "stamp", fail);
                const std::optional<LocalizationStatus> status = parseStatus(f[1]);
                if (!status) {
                  fail("status " + detail::quoteField(f[1]) +
                       " is not one of initializing, tracking, ambiguous, lost");
                }
                r.status = *status;
                r.confidence = numberField(f[2], "confidence", fail);
                r.covariance(0, 0) = numberField(f[3], "cov_xx", fail);
                r.covariance(0, 1) = r.covariance(1, 0) = numberField(f[4], "cov_xy", fail);
                r.covariance(1, 1) = numberField(f[5], "cov_yy", fail);
                r.covariance(2, 2) = numberField(f[6], "cov_yawyaw", fail);
                r.hypotheses = static_cast<std::size_t>(integerField(
                    f[7], "hypotheses", 0, std::numeric_limits<long long>::max(), fail));
                if (const auto problem = statusProblem(r)) fail(*problem);
                if (!records.empty() && r.stamp < records.back().stamp) {
                  fail("stamp " + detail::quoteField(f[0]) + " is lower than the previous row's");
                }
                records.push_back(r);
              });
  return records;
}

void writeHypothesesCsv(const std::filesystem::path& path,
                        const std::vector<HypothesisRecord>& records) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    std::optional<std::string> problem = hypothesisProblem(records[i]);
    if (!problem) problem = hypothesisOrderProblem(i > 0 ? &records[i - 1] : nullptr, records[i]);
    if (problem) {
      throw std::invalid_argument("writeHypothesesCsv: record " + std::to_string(i) + ": " +
                                  *problem);
    }
  }
  io::OutputFile file(path);
  file.write(std::string(kHypothesesCsvHeader) + "\n");
  std::string row;
  for (const HypothesisRecord& h : records) {
    row = number(h.stamp) + "," + std::to_string(h.rank) + "," + number(h.pose.x) + "," +
          number(h.pose.y) + "," + number(h.pose.theta) + "," + number(h.weight) + "\n";
    file.write(row);
  }
  file.commit();
}

std::vector<HypothesisRecord> readHypothesesCsv(const std::filesystem::path& path) {
  std::vector<HypothesisRecord> records;
  readCsvRows(path, kHypothesesCsvHeader, kHypothesisFields,
              [&](const std::vector<std::string_view>& f, const RowError& fail) {
                HypothesisRecord h;
                h.stamp = numberField(f[0], "stamp", fail);
                h.rank = static_cast<int>(
                    integerField(f[1], "rank", 1, std::numeric_limits<int>::max(), fail));
                h.pose.x = numberField(f[2], "x", fail);
                h.pose.y = numberField(f[3], "y", fail);
                h.pose.theta = numberField(f[4], "yaw", fail);
                h.weight = numberField(f[5], "weight", fail);
                std::optional<std::string> problem = hypothesisProblem(h);
                if (!problem)
                  problem = hypothesisOrderProblem(records.empty() ? nullptr : &records.back(), h);
                if (problem) fail(*problem);
                records.push_back(h);
              });
  return records;
}

void checkStatusPairing(const Trajectory& estimate, const std::string& estimate_name,
                        const std::vector<StatusRecord>& rows, const std::string& status_path) {
  const std::optional<std::size_t> mismatch = firstStatusMismatch(estimate, rows);
  if (!mismatch) return;
  if (*mismatch < rows.size() && *mismatch < estimate.size()) {
    throw InputError(status_path, *mismatch + 2,
                     "stamp " + std::to_string(rows[*mismatch].stamp) +
                         " is not the stamp of the estimate's pose " +
                         std::to_string(*mismatch + 1) + " (" +
                         std::to_string(estimate[*mismatch].stamp) +
                         "): the status file must have one row per pose of " + estimate_name);
  }
  throw InputError(status_path, "has " + std::to_string(rows.size()) + " rows but " +
                                    estimate_name + " has " + std::to_string(estimate.size()) +
                                    " poses: the status file must have one row per pose");
}

StatusEvaluationInput readStatusInput(const Trajectory& estimate, const std::string& estimate_name,
                                      const std::string& status_path,
                                      const std::string& hypotheses_path) {
  StatusEvaluationInput in;
  in.statuses = readStatusCsv(status_path);
  checkStatusPairing(estimate, estimate_name, in.statuses, status_path);
  if (!hypotheses_path.empty()) in.hypotheses = readHypothesesCsv(hypotheses_path);
  return in;
}

}  // namespace bioloc
