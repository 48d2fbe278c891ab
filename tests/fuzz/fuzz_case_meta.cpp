// libFuzzer target: readCaseMeta (frontend/case_directory.hpp) on arbitrary bytes through a
// scratch file (the reader takes a path).
//
// Accepted metadata must satisfy the documented ranges, and writeCaseMeta + readCaseMeta
// must give back exactly the same values (extra keys included).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/case_directory.hpp"
#include "fuzz_support.hpp"

namespace {

bool samePose(const bioloc::Pose2D& a, const bioloc::Pose2D& b) {
  return a.x == b.x && a.y == b.y && a.theta == b.theta;
}

void checkMeta(const bioloc::CaseMeta& m) {
  BIOLOC_FUZZ_CHECK(m.scenario == "tracking" || m.scenario == "global" || m.scenario == "kidnap");
  if (m.initial_pose) {
    BIOLOC_FUZZ_CHECK(std::isfinite(m.initial_pose->x) && std::isfinite(m.initial_pose->y) &&
                      std::isfinite(m.initial_pose->theta));
  }
  if (m.initial_sigma) {
    for (const double s : *m.initial_sigma) BIOLOC_FUZZ_CHECK(std::isfinite(s) && s >= 0.0);
  }
  for (const double t : m.kidnaps) BIOLOC_FUZZ_CHECK(std::isfinite(t));
  BIOLOC_FUZZ_CHECK(std::is_sorted(m.kidnaps.begin(), m.kidnaps.end()));
  BIOLOC_FUZZ_CHECK(m.extra.is_object());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto& dir = bioloc::fuzz::scratch();
  const auto input = dir.write("meta.json", bioloc::fuzz::asText(data, size));
  bioloc::CaseMeta meta;
  try {
    meta = bioloc::readCaseMeta(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    return 0;
  }
  checkMeta(meta);

  const auto output = dir.file("roundtrip.json");
  bioloc::writeCaseMeta(output, meta);
  const bioloc::CaseMeta back = bioloc::readCaseMeta(output);
  BIOLOC_FUZZ_CHECK(back.scenario == meta.scenario);
  BIOLOC_FUZZ_CHECK(back.initial_pose.has_value() == meta.initial_pose.has_value());
  if (meta.initial_pose) BIOLOC_FUZZ_CHECK(samePose(*back.initial_pose, *meta.initial_pose));
  BIOLOC_FUZZ_CHECK(back.initial_sigma == meta.initial_sigma);
  BIOLOC_FUZZ_CHECK(back.kidnaps == meta.kidnaps);
  BIOLOC_FUZZ_CHECK(back.extra == meta.extra);
  return 0;
}
