#pragma once

#include <cstddef>
#include <utility>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

// ThreadSanitizer build? (GCC defines __SANITIZE_THREAD__; Clang has the feature test.)
#if defined(__SANITIZE_THREAD__)
#define BIOLOC_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define BIOLOC_TSAN 1
#endif
#endif

#if defined(BIOLOC_TSAN)
extern "C" void __tsan_acquire(void* addr);  // NOLINT(bugprone-reserved-identifier)
extern "C" void __tsan_release(void* addr);  // NOLINT(bugprone-reserved-identifier)
#endif

namespace bioloc {
namespace detail {

/// @brief The happens-before edges of a fork-join loop, told to ThreadSanitizer.
///
/// Debian's libtbb is not built with -fsanitize=thread, so TSan cannot see how TBB hands
/// a task to a worker and back: it would report every read of the caller's data in a loop
/// body as a race. These edges are exactly the ones TBB guarantees (the caller before every
/// chunk, every chunk before the caller continues, reduced chunks before their join) and
/// no more: two chunks are never ordered, so a race between them is still reported.
/// Outside TSan builds every member is empty and inlines away.
class ForkJoinEdges {
 public:
  ForkJoinEdges() { release(&fork_); }
  ForkJoinEdges(const ForkJoinEdges&) = delete;
  ForkJoinEdges& operator=(const ForkJoinEdges&) = delete;
  ~ForkJoinEdges() = default;

  /// @brief At the start of a chunk: everything the caller did before the loop is visible.
  void enterChunk() { acquire(&fork_); }
  /// @brief At the end of a chunk: what it wrote is visible to joins and to the caller.
  void leaveChunk() { release(&join_); }
  /// @brief Before a reduction join reads the partial results of finished chunks.
  void enterJoin() { acquire(&join_); }
  /// @brief After the loop, in the caller.
  void joined() { acquire(&join_); }

 private:
#if defined(BIOLOC_TSAN)
  static void acquire(char* token) { __tsan_acquire(token); }
  static void release(char* token) { __tsan_release(token); }
#else
  static void acquire(char* /*token*/) {}
  static void release(char* /*token*/) {}
#endif
  char fork_ = 0;
  char join_ = 0;
};

}  // namespace detail

/// @brief Calls body(begin, end) on disjoint chunks covering [0, n), each at least `grain`
/// long (but the last), on TBB's threads; returns when all have run.
///
/// Every parallel loop of bioloc goes through here (or parallelReduce), so that the
/// sanitizer build sees the loop's ordering. The chunking depends on the thread count: a
/// body must make its writes depend only on the indices it is given.
template <typename Body>
void parallelFor(std::size_t n, std::size_t grain, Body&& body) {
  detail::ForkJoinEdges edges;
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, grain),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      edges.enterChunk();
                      body(r.begin(), r.end());
                      edges.leaveChunk();
                    });
  edges.joined();
}

/// @brief join over body(begin, end) of the chunks of [0, n), starting from `identity`.
///
/// TBB splits and joins in an order that depends on the thread count, so `join` must give
/// the same result in any order and grouping: integer sums, max, min. Not for float sums.
template <typename T, typename Body, typename Join>
T parallelReduce(std::size_t n, std::size_t grain, T identity, Body&& body, Join&& join) {
  detail::ForkJoinEdges edges;
  T result = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, n, grain), std::move(identity),
      [&](const tbb::blocked_range<std::size_t>& r, T partial) {
        edges.enterChunk();
        T out = join(std::move(partial), body(r.begin(), r.end()));
        edges.leaveChunk();
        return out;
      },
      [&](T a, T b) {
        edges.enterJoin();
        T out = join(std::move(a), std::move(b));
        edges.leaveChunk();
        return out;
      });
  edges.joined();
  return result;
}

}  // namespace bioloc
