// libFuzzer target: parsePgm (maps/pgm_io.hpp) on arbitrary bytes.
//
// Accepted images must be self-consistent, survive a write/read round trip unchanged and
// convert to an occupancy grid of the same size; rejected ones must throw InputError.

#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/pgm_io.hpp"
#include "bioloc/maps/ros_map_io.hpp"
#include "fuzz_support.hpp"

namespace {

void checkImage(const bioloc::PgmImage& image) {
  BIOLOC_FUZZ_CHECK(image.width > 0 && image.height > 0);
  BIOLOC_FUZZ_CHECK(image.maxval >= 1 && image.maxval <= 65535);
  BIOLOC_FUZZ_CHECK(image.samples.size() ==
                    static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  for (const std::uint16_t v : image.samples) BIOLOC_FUZZ_CHECK(v <= image.maxval);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bioloc::PgmImage image;
  try {
    image = bioloc::parsePgm(bioloc::fuzz::asText(data, size), "fuzz.pgm");
  } catch (const bioloc::InputError&) {
    return 0;  // the documented outcome for bad input
  }
  checkImage(image);

  // writePgm emits P5 whatever was read, so this also checks P2 against P5.
  const auto path = bioloc::fuzz::scratch().file("roundtrip.pgm");
  bioloc::writePgm(image, path);
  const bioloc::PgmImage back = bioloc::readPgm(path);
  BIOLOC_FUZZ_CHECK(back.width == image.width && back.height == image.height);
  BIOLOC_FUZZ_CHECK(back.maxval == image.maxval);
  BIOLOC_FUZZ_CHECK(back.samples == image.samples);

  bioloc::RosMapMetadata meta;
  meta.resolution = 0.05;
  const bioloc::OccupancyGrid grid = bioloc::occupancyFromImage(image, meta);
  BIOLOC_FUZZ_CHECK(grid.geometry().width == image.width);
  BIOLOC_FUZZ_CHECK(grid.geometry().height == image.height);
  BIOLOC_FUZZ_CHECK(grid.count(bioloc::Occupancy::Free) + grid.count(bioloc::Occupancy::Occupied) +
                        grid.count(bioloc::Occupancy::Unknown) ==
                    image.samples.size());
  return 0;
}
