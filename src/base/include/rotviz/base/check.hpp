// ROTVIZ_CHECK — a programmer's error caught in every build, release ones included: the
// condition and its message go to stderr and the process aborts. For what a caller of the
// library can get wrong in a way no input can (asking a plan for a frame it did not plan);
// bad input is a Result's Error instead.
#pragma once

#include <cstdio>
#include <cstdlib>

namespace rotviz::detail {

[[noreturn]] inline void checkFailed(const char* condition, const char* message, const char* file,
                                     int line) {
  std::fprintf(stderr, "%s:%d: %s (%s)\n", file, line, message, condition);
  std::abort();
}

}  // namespace rotviz::detail

#define ROTVIZ_CHECK(condition, message) \
  ((condition) ? static_cast<void>(0)    \
               : ::rotviz::detail::checkFailed(#condition, message, __FILE__, __LINE__))
