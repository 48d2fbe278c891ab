// libFuzzer target: readPcd (frontend/cloud_io.hpp) on arbitrary bytes through a scratch
// file (the reader takes a path).
//
// PCL's reader crashes on some malformed files, so readPcd checks the header and body
// first; whatever passes must be read without a crash, and give WIDTH * HEIGHT points.

#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = bioloc::fuzz::scratch().write("input.pcd", bioloc::fuzz::asText(data, size));
  try {
    const bioloc::Cloud3D cloud = bioloc::readPcd(input);
    BIOLOC_FUZZ_CHECK(cloud.size() <= size);  // every point takes at least one byte
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
  }
  return 0;
}
