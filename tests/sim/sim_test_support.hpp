#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace bioloc::sim::test {

/// @brief A fresh directory under the system temp dir, removed on destruction.
class TempDir {
 public:
  /// @brief A directory named after the running test, plus `suffix` for a second one.
  explicit TempDir(const std::string& suffix = "") {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name =
        std::string("bioloc_sim_") + info->test_suite_name() + "_" + info->name() + suffix;
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    path_ = std::filesystem::temp_directory_path() / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// @brief The whole file as bytes.
inline std::string readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// @brief Sample mean and (unbiased) variance.
struct Moments {
  double mean = 0.0;
  double variance = 0.0;
};

inline Moments moments(const std::vector<double>& values) {
  Moments m;
  for (const double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  for (const double v : values) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(values.size() - 1);
  return m;
}

/// @brief Tolerance for a sample mean of n draws with the given variance: 5 standard errors.
inline double meanTolerance(double variance, std::size_t n) {
  return 5.0 * std::sqrt(variance / static_cast<double>(n));
}

/// @brief Tolerance for the sample variance of n Gaussian draws: 5 standard errors
/// (the sample variance has variance 2σ⁴/(n - 1)).
inline double varianceTolerance(double variance, std::size_t n) {
  return 5.0 * variance * std::sqrt(2.0 / static_cast<double>(n - 1));
}

}  // namespace bioloc::sim::test
