// libFuzzer target: readScanLog (frontend/cloud_scan_log.hpp), OctoMap's plain-text scan
// log, on arbitrary bytes (plain or gzip) through a scratch file.
//
// Accepted logs hold at least one point, and every pose and point is finite.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_scan_log.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = bioloc::fuzz::scratch().write("input.dat", bioloc::fuzz::asText(data, size));
  std::vector<bioloc::ScanLogEntry> scans;
  try {
    scans = bioloc::readScanLog(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return 0;
  }
  std::size_t points = 0;
  for (const bioloc::ScanLogEntry& s : scans) {
    const bioloc::PoseRPY& p = s.pose;
    BIOLOC_FUZZ_CHECK(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) &&
                      std::isfinite(p.roll) && std::isfinite(p.pitch) && std::isfinite(p.yaw));
    for (const Eigen::Vector3f& q : s.points) BIOLOC_FUZZ_CHECK(q.allFinite());
    points += s.points.size();
  }
  BIOLOC_FUZZ_CHECK(points > 0);
  return 0;
}
