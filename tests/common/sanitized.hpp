#pragma once
// Whether this test program (and the CLI it runs, built alike) is instrumented by
// AddressSanitizer: its shadow memory and quarantine make peak memory meaningless
// as a measure of the program's own.
namespace unpile::test {

#if defined(__SANITIZE_ADDRESS__)  // GCC
inline constexpr bool kAddressSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)  // Clang
inline constexpr bool kAddressSanitized = true;
#else
inline constexpr bool kAddressSanitized = false;
#endif
#else
inline constexpr bool kAddressSanitized = false;
#endif

}  // namespace unpile::test
