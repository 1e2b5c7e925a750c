#pragma once
// Attributes of the runtime's API that C++17 and C++20 spell differently.

// A configure() that returns false has kept the previous configuration (or none), so a caller
// that ignores it may fly an unconfigured controller: the result must be read. C++20 lets the
// warning say why; C++17 (many embedded toolchains) only that it was ignored.
#if __cplusplus >= 202002L
#define LADRC_NODISCARD(reason) [[nodiscard(reason)]]
#else
#define LADRC_NODISCARD(reason) [[nodiscard]]
#endif

// A small law or helper that must be inlined into its caller: instantiated with a simulator's
// lane type (eight values in four registers) the compiler's size estimate keeps it out of line,
// and every operand and result then makes a round trip through memory (docs/benchmarks.md,
// "Rollout maths written once"). Plain inline for compilers without the GNU attribute.
#if defined(__GNUC__)
#define LADRC_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define LADRC_ALWAYS_INLINE inline
#endif
