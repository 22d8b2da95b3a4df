#pragma once

// The error tiers of veer (docs/conventions.md):
//  1. VEER_ASSERT(cond, message): an internal invariant that holds unless veer itself has a bug. Checked in
//     debug builds only; in release builds the condition is not evaluated.
//  2. VEER_DEMAND(cond, message): a precondition whose violation would make going on unsafe or undefined.
//     Checked in every build. Both abort with the expression, the message and the source location.
//  3. Bad input at an API boundary is not an assertion: set-up code throws veer::InputError (error.hpp)
//     naming the source and the problem; per-frame code returns a status (an enum class result).

#include <cstdio>
#include <cstdlib>
#include <source_location>

namespace veer::detail {

/// Reports a failed VEER_ASSERT / VEER_DEMAND on stderr and aborts. Not for direct use.
[[noreturn]] inline void check_failed(const char* kind, const char* expression, const char* message,
                                      const std::source_location& where) noexcept {
  std::fprintf(stderr, "%s:%u: %s(%s) failed in %s: %s\n", where.file_name(), static_cast<unsigned>(where.line()), kind,
               expression, where.function_name(), message);
  std::abort();
}

}  // namespace veer::detail

/// Always-on check: aborts with `message` (a string literal) when `cond` is false.
#define VEER_DEMAND(cond, message) \
  ((cond) ? static_cast<void>(0)   \
          : ::veer::detail::check_failed("VEER_DEMAND", #cond, message, std::source_location::current()))

#ifdef NDEBUG
/// Debug-only check: compiled out (the condition is not evaluated) when NDEBUG is defined.
#define VEER_ASSERT(cond, message) static_cast<void>(sizeof(static_cast<bool>(cond)))
#else
/// Debug-only check: aborts with `message` (a string literal) when `cond` is false.
#define VEER_ASSERT(cond, message) \
  ((cond) ? static_cast<void>(0)   \
          : ::veer::detail::check_failed("VEER_ASSERT", #cond, message, std::source_location::current()))
#endif
