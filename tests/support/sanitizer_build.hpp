#pragma once

// Whether this test binary runs under ASan or TSan: budgets of time and memory, and
// address-space limits, mean nothing there (the sanitizer's allocator aborts instead).

namespace bioloc::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
inline constexpr bool kSanitized = true;
#else
inline constexpr bool kSanitized = false;
#endif
#else
inline constexpr bool kSanitized = false;
#endif

}  // namespace bioloc::test
