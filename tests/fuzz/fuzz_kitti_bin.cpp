// libFuzzer target: readKittiBin (frontend/cloud_io.hpp) on arbitrary bytes through a
// scratch file (the reader takes a path).
//
// A KITTI scan is float32 records (x, y, z, intensity): a size that is a multiple of 16
// bytes gives size / 16 points, bit-exact; any other size is an InputError.

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "bioloc/core/error.hpp"
#include "bioloc/frontend/cloud_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto input = bioloc::fuzz::scratch().write("input.bin", bioloc::fuzz::asText(data, size));
  bioloc::Cloud3D cloud;
  try {
    cloud = bioloc::readKittiBin(input);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == input.string());
    BIOLOC_FUZZ_CHECK(size % 16 != 0);
    return 0;
  }
  BIOLOC_FUZZ_CHECK(size % 16 == 0);
  BIOLOC_FUZZ_CHECK(cloud.size() == size / 16);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    float xyz[3];
    std::memcpy(xyz, data + 16 * i, sizeof xyz);  // x86 is little-endian, as KITTI is
    for (int k = 0; k < 3; ++k) {
      BIOLOC_FUZZ_CHECK(std::memcmp(&xyz[k], &cloud[i][k], sizeof(float)) == 0);
    }
  }
  return 0;
}
