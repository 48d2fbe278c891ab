#pragma once

#include <tbb/global_control.h>

#include <memory>

namespace bioloc::cli {

/// @brief `--threads N`: caps TBB's worker threads for the lifetime of this object.
/// N <= 0 leaves TBB's default (all cores). Results do not depend on N; only speed does.
class ThreadLimit {
 public:
  explicit ThreadLimit(int threads) {
    if (threads > 0) {
      control_ = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                       static_cast<std::size_t>(threads));
    }
  }

 private:
  std::unique_ptr<tbb::global_control> control_;
};

}  // namespace bioloc::cli
