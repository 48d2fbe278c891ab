// libFuzzer target: parseOctomap (maps/octomap_reader.hpp) on arbitrary bytes, then the
// summary and a 2D slice of what it accepts.
//
// OctoMap's own readers trust the file; parseOctomap promises to check the header and the
// whole node stream first, so nothing here may crash, hang or read out of bounds.

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/octomap_reader.hpp"
#include "bioloc/maps/octomap_slicer.hpp"
#include "bioloc/maps/octomap_tree.hpp"
#include "fuzz_support.hpp"

namespace {

// A slice of a tiny voxel size over a big tree could be huge; the fuzzer must not be
// stopped by memory it was entitled to ask for, so slices are taken only up to this size.
constexpr double kMaxSliceCells = 1e6;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  bioloc::OctomapFileHeader header;
  bioloc::OctomapTree tree;
  try {
    tree = bioloc::parseOctomap(bioloc::fuzz::asText(data, size), "fuzz.bt", &header);
  } catch (const bioloc::InputError& e) {
    BIOLOC_FUZZ_CHECK(e.source() == "fuzz.bt");
    return 0;
  }
  BIOLOC_FUZZ_CHECK(tree != nullptr);
  BIOLOC_FUZZ_CHECK(std::isfinite(header.resolution) && header.resolution > 0.0);
  BIOLOC_FUZZ_CHECK(header.tree_type == "OcTree" || header.tree_type == "ColorOcTree");

  const bioloc::OctomapSummary summary = bioloc::summarizeOctomap(*tree);
  BIOLOC_FUZZ_CHECK(summary.nodes == header.nodes);
  BIOLOC_FUZZ_CHECK(summary.occupied_leaves + summary.free_leaves <= summary.nodes);
  if (summary.occupied_leaves + summary.free_leaves == 0) return 0;

  const double cells = (summary.max[0] - summary.min[0]) * (summary.max[1] - summary.min[1]) /
                       (summary.resolution * summary.resolution);
  if (!(cells <= kMaxSliceCells)) return 0;
  try {
    bioloc::OctomapSliceParams band;
    band.z_min = summary.min[2];
    band.z_max = summary.max[2];
    const bioloc::OccupancyGrid grid = bioloc::sliceOctomap(*tree, band);
    BIOLOC_FUZZ_CHECK(grid.geometry().resolution > 0.0);
  } catch (const bioloc::InputError&) {
  } catch (const bioloc::ConfigError&) {
  }
  return 0;
}
