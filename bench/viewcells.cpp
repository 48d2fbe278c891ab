// Cost of the local view cells' core, single-threaded: the signature of one landmark, and
// one ViewCells::match call (signature ranking of every stored cell, RANSAC on the
// `candidates` closest) against N = 50, 200, 1000 stored cells of random ~30-corner layouts.
// "Revisit" queries are a stored place seen from elsewhere (1.5 cm noise, 20 % dropped and
// 20 % spurious corners), so one candidate matches; "unknown" queries match nothing, the
// costlier case, since RANSAC then runs to its draw bound for every candidate.

#include <benchmark/benchmark.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "../tests/core/viewcells/synthetic_landmarks.hpp"
#include "bioloc/core/viewcells/landmark_matcher.hpp"
#include "bioloc/core/viewcells/landmark_signature.hpp"
#include "bioloc/core/viewcells/view_cells.hpp"

namespace {

using bioloc::Landmark;
using bioloc::Pose2D;

constexpr std::size_t kQueries = 16;

struct Store {
  bioloc::ViewCells cells;
  std::vector<Landmark> revisits;
  std::vector<Landmark> unknown;
};

// N cells of 25..35 corners; queries revisit evenly spread cells.
Store makeStore(std::size_t n) {
  Store store;
  bioloc::test::TestRng rng(5);
  std::vector<Landmark> layouts;
  for (std::size_t i = 0; i < n; ++i) {
    layouts.push_back(bioloc::test::randomLayout(10000 + i, 25 + i % 11));
    store.cells.add({rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-3, 3)},
                    layouts.back());
  }
  for (std::size_t q = 0; q < kQueries; ++q) {
    const std::size_t k = q * n / kQueries;
    const Pose2D seen_from{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3)};
    store.revisits.push_back(
        bioloc::test::perturb(bioloc::test::seenFrom(layouts[k], seen_from), 0.015, 0.2, 0.2, q));
    store.unknown.push_back(bioloc::test::randomLayout(900000 + q, 30));
  }
  return store;
}

void runMatches(benchmark::State& state, bool revisit) {
  const Store store = makeStore(static_cast<std::size_t>(state.range(0)));
  const std::vector<Landmark>& queries = revisit ? store.revisits : store.unknown;
  std::vector<bioloc::ViewCellMatch> matches;
  std::size_t calls = 0;
  std::size_t matched = 0;
  for (auto _ : state) {
    store.cells.match(queries[calls % kQueries], matches);
    matched += matches.empty() ? 0 : 1;
    ++calls;
    benchmark::DoNotOptimize(matches.data());
  }
  state.counters["matched_share"] =
      static_cast<double>(matched) / static_cast<double>(calls > 0 ? calls : 1);
}

void matchRevisit(benchmark::State& state) { runMatches(state, true); }
void matchUnknown(benchmark::State& state) { runMatches(state, false); }

void signature(benchmark::State& state) {
  const Landmark landmark = bioloc::test::randomLayout(3, static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(bioloc::computeSignature(landmark, 16.0));
  }
}

// One RANSAC verification of a true revisit against its stored landmark, and of an
// unrelated pair (30 corners each).
void verifyPair(benchmark::State& state) {
  const bool related = state.range(0) == 1;
  const bioloc::ViewCellParams params;
  const bioloc::LandmarkMatcher matcher(params);
  const Landmark stored = bioloc::test::randomLayout(7, 30);
  const Landmark query =
      related ? bioloc::test::perturb(bioloc::test::seenFrom(stored, {1.0, -0.5, 2.5}), 0.015, 0.2,
                                      0.2, 7)
              : bioloc::test::randomLayout(8, 30);
  const bioloc::PreparedLandmark q(query, params);
  const bioloc::PreparedLandmark s(stored, params);
  bioloc::MatcherWorkspace workspace;
  for (auto _ : state) {
    benchmark::DoNotOptimize(matcher.match(q, s, 0, workspace));
  }
}

void storeSizes(benchmark::internal::Benchmark* b) {
  for (const int n : {50, 200, 1000}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(signature)->Arg(30)->Arg(40)->Unit(benchmark::kMicrosecond);
BENCHMARK(verifyPair)->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);
BENCHMARK(matchRevisit)->Apply(storeSizes);
BENCHMARK(matchUnknown)->Apply(storeSizes);

BENCHMARK_MAIN();
