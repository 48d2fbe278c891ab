// A deliberate data race in a loop body, for scripts/sanitize.sh: the TSan job runs this
// and fails unless ThreadSanitizer reports it. It proves that tests/robustness/tsan.supp and
// the happens-before edges of parallel_loops.hpp hide only TBB's own bookkeeping, not races
// between the chunks of a bioloc loop. Built only with BIOLOC_BUILD_TSAN_CANARY (tsan preset).

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <string_view>
#include <thread>

#include <tbb/global_control.h>

#include "bioloc/core/detail/parallel_loops.hpp"

namespace {

// Slow chunks, so that both threads take some: a race needs two threads.
void dawdle() { std::this_thread::sleep_for(std::chrono::milliseconds(2)); }

int racyFor() {
  int shared = 0;
  bioloc::parallelFor(16, 1, [&](std::size_t begin, std::size_t end) {
    dawdle();
    shared += static_cast<int>(end - begin);  // unsynchronized read-modify-write
  });
  return shared;
}

int racyReduce() {
  int shared = 0;
  return static_cast<int>(bioloc::parallelReduce(
             16, 1, std::size_t{0},
             [&](std::size_t begin, std::size_t end) {
               dawdle();
               shared += 1;  // unsynchronized, in the reduction's body
               return end - begin;
             },
             [](std::size_t a, std::size_t b) { return a + b; })) +
         shared;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view mode = argc > 1 ? argv[1] : "";
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  if (mode == "for") {
    std::printf("%d\n", racyFor());
  } else if (mode == "reduce") {
    std::printf("%d\n", racyReduce());
  } else {
    std::fprintf(stderr, "usage: tsan_canary for|reduce\n");
    return 2;
  }
  return 0;
}
