#pragma once

#include <memory>
#include <new>
#include <utility>

namespace bioloc::detail {

/// @brief An allocator whose resize() leaves trivial values uninitialized, for large
/// buffers that a parallel loop writes in full right after: the serial zero fill (and the
/// page faults it takes on one thread) never happens.
template <typename T>
struct DefaultInitAllocator : std::allocator<T> {
  template <typename U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <typename U>
  DefaultInitAllocator(const DefaultInitAllocator<U>& /*other*/) noexcept {}  // NOLINT
  template <typename U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

}  // namespace bioloc::detail
