#pragma once

// Helpers shared by the maps/ tests: temporary files, random maps, thread counts.

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <utility>

#include "bioloc/core/occupancy_grid.hpp"

namespace bioloc::test {

/// A fresh, empty folder for the running test, under GoogleTest's temporary directory.
inline std::filesystem::path freshTestDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("bioloc_maps_") + info->test_suite_name() + "_" + info->name();
  for (char& c : name) {
    if (c == '/') {
      c = '_';
    }
  }
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Writes bytes to a file, failing the test if that is impossible.
inline void writeFile(const std::filesystem::path& path, std::string_view bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  ASSERT_TRUE(out) << path;
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out) << path;
}

/// A map whose cells are Occupied with probability occupied, else Free or Unknown (even odds).
inline OccupancyGrid randomGrid(const GridGeometry& geometry, double occupied, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  OccupancyGrid grid(geometry);
  for (int iy = 0; iy < geometry.height; ++iy) {
    for (int ix = 0; ix < geometry.width; ++ix) {
      const double r = uniform(rng);
      grid.set(ix, iy,
               r < occupied ? Occupancy::Occupied
                            : (uniform(rng) < 0.5 ? Occupancy::Free : Occupancy::Unknown));
    }
  }
  return grid;
}

/// Runs f on one thread, then on an arena of four (more than the cores of a small machine,
/// so the loops really split), and returns both results.
template <typename F>
auto onOneAndFourThreads(F&& f) {
  decltype(f()) one;
  {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = f();
  }
  tbb::task_arena arena(4);
  decltype(f()) four = arena.execute([&] { return f(); });
  return std::make_pair(std::move(one), std::move(four));
}

}  // namespace bioloc::test
