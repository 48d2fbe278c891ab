// libFuzzer target: readStatusCsv and readHypothesesCsv (frontend/status_log.hpp) on
// arbitrary bytes through a scratch file; the first byte picks the reader (even: status,
// odd: hypotheses), the rest is the file.
//
// Accepted records must satisfy every documented rule, and the writer + reader must give
// them back exactly (the files hold shortest round-trip numbers).

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/status_log.hpp"
#include "fuzz_support.hpp"

namespace {

void checkStatuses(const std::vector<bioloc::StatusRecord>& records) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const bioloc::StatusRecord& r = records[i];
    const Eigen::Matrix3d& c = r.covariance;
    BIOLOC_FUZZ_CHECK(std::isfinite(r.stamp) && std::isfinite(r.confidence));
    BIOLOC_FUZZ_CHECK(r.confidence >= 0.0 && r.confidence <= 1.0);
    BIOLOC_FUZZ_CHECK(c(0, 0) >= 0.0 && c(1, 1) >= 0.0 && c(2, 2) >= 0.0);
    BIOLOC_FUZZ_CHECK(std::isfinite(c(0, 1)) && c(0, 1) == c(1, 0));
    if (i > 0) BIOLOC_FUZZ_CHECK(r.stamp >= records[i - 1].stamp);
  }
}

void checkHypotheses(const std::vector<bioloc::HypothesisRecord>& records) {
  for (std::size_t i = 0; i < records.size(); ++i) {
    const bioloc::HypothesisRecord& h = records[i];
    BIOLOC_FUZZ_CHECK(std::isfinite(h.stamp) && std::isfinite(h.pose.x) &&
                      std::isfinite(h.pose.y) && std::isfinite(h.pose.theta));
    BIOLOC_FUZZ_CHECK(h.weight >= 0.0 && h.weight <= 1.0 && h.rank >= 1);
    if (h.rank > 1) {
      BIOLOC_FUZZ_CHECK(i > 0 && records[i - 1].rank == h.rank - 1);
      BIOLOC_FUZZ_CHECK(records[i - 1].stamp == h.stamp && records[i - 1].weight >= h.weight);
    }
    if (i > 0) BIOLOC_FUZZ_CHECK(h.stamp >= records[i - 1].stamp);
  }
}

template <typename Read, typename Write, typename Check, typename Same>
void fuzzOne(std::string_view text, Read read, Write write, Check check, Same same) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("input.csv", text);
  decltype(read(input)) records;
  try {
    records = read(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return;
  }
  check(records);
  const auto output = dir.file("roundtrip.csv");
  write(output, records);
  const auto back = read(output);
  BIOLOC_FUZZ_CHECK(back.size() == records.size());
  for (std::size_t i = 0; i < back.size(); ++i) BIOLOC_FUZZ_CHECK(same(records[i], back[i]));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text = bioloc::fuzz::asText(data + 1, size - 1);
  if (data[0] % 2 == 0) {
    fuzzOne(
        text, [](const auto& p) { return bioloc::readStatusCsv(p); },
        [](const auto& p, const auto& r) { bioloc::writeStatusCsv(p, r); }, checkStatuses,
        [](const bioloc::StatusRecord& a, const bioloc::StatusRecord& b) {
          return a.stamp == b.stamp && a.status == b.status && a.confidence == b.confidence &&
                 a.covariance == b.covariance && a.hypotheses == b.hypotheses;
        });
  } else {
    fuzzOne(
        text, [](const auto& p) { return bioloc::readHypothesesCsv(p); },
        [](const auto& p, const auto& r) { bioloc::writeHypothesesCsv(p, r); }, checkHypotheses,
        [](const bioloc::HypothesisRecord& a, const bioloc::HypothesisRecord& b) {
          return a.stamp == b.stamp && a.rank == b.rank && a.pose.x == b.pose.x &&
                 a.pose.y == b.pose.y && a.pose.theta == b.pose.theta && a.weight == b.weight;
        });
  }
  return 0;
}
