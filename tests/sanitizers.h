#pragma once

// Whether this test binary runs under AddressSanitizer, which changes what some tests
// can check (an address-space limit cannot be set, a crash may end in ASan's report).
namespace deltaseek::test {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kAsan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kAsan = true;
#else
inline constexpr bool kAsan = false;
#endif
#else
inline constexpr bool kAsan = false;
#endif

}  // namespace deltaseek::test
