// An OctoMap slice too large to build used to be reported as "OctoMap slice: ...", naming
// no file; loadOctomapSlice now names the OctoMap.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "bioloc/core/error.hpp"
#include "bioloc/maps/octomap_slicer.hpp"

namespace bioloc {
namespace {

TEST(OctomapSliceErrorSource, ASliceBeyondTheMapLimitNamesTheFile) {
  const std::filesystem::path path =
      std::filesystem::path(BIOLOC_DATA_DIR) / "octomap" / "fr_079.bt";
  try {
    (void)loadOctomapSlice(path, {0.2, 1.8, 1e-4});  // 0.1 mm cells over a whole building
    FAIL() << "a slice beyond the map size limit was built";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), path.string());
    EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace bioloc
