#pragma once
// CHECK macros for internal invariants (pbrt-v4's habit): a broken invariant is a bug of ours, not bad input,
// so it stops the program at once with the failed condition, both operands' values and where it is, instead
// of running on with a wrong state. Bad input is InputError (base/input_error.h); undefined values in hot
// loops are NaN. Always on: the checks guard set-up code (lifetimes, sizes), not inner loops.
//   CHECK(cond)        CHECK_EQ(a, b)  CHECK_NE(a, b)  CHECK_LT(a, b)  CHECK_LE(a, b)  CHECK_GT(a, b)  CHECK_GE(a, b)
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace ab::check {

[[noreturn]] inline void fail(const char* file, int line, const std::string& what) {
  std::fflush(stdout);
  std::fprintf(stderr, "%s:%d: internal check failed: %s\n", file, line, what.c_str());
  std::abort();
}

template <class A, class B>
[[noreturn]] void failBinary(const char* file, int line, const char* expression, const A& a, const B& b) {
  std::ostringstream s;
  s << expression << " with " << a << " and " << b;
  fail(file, line, s.str());
}

}  // namespace ab::check

#define CHECK(cond) ((cond) ? static_cast<void>(0) : ::ab::check::fail(__FILE__, __LINE__, #cond))

#define AB_CHECK_BINARY(a, op, b)                                                               \
  do {                                                                                          \
    const auto& ab_check_a_ = (a);                                                              \
    const auto& ab_check_b_ = (b);                                                              \
    if (!(ab_check_a_ op ab_check_b_))                                                          \
      ::ab::check::failBinary(__FILE__, __LINE__, #a " " #op " " #b, ab_check_a_, ab_check_b_); \
  } while (false)

#define CHECK_EQ(a, b) AB_CHECK_BINARY(a, ==, b)
#define CHECK_NE(a, b) AB_CHECK_BINARY(a, !=, b)
#define CHECK_LT(a, b) AB_CHECK_BINARY(a, <, b)
#define CHECK_LE(a, b) AB_CHECK_BINARY(a, <=, b)
#define CHECK_GT(a, b) AB_CHECK_BINARY(a, >, b)
#define CHECK_GE(a, b) AB_CHECK_BINARY(a, >=, b)
