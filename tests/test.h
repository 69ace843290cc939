/*
 * test.h - a small test harness: each test program holds a table of named
 * cases; `prog NAME` runs one (one CTest per case), `prog` runs them all.
 * Assertions print both values and the line, and fail the case.
 */
#ifndef ISOLAYOUT_TEST_H
#define ISOLAYOUT_TEST_H

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct test_case {
  const char *name;
  void (*fn)(void);
} test_case;

static int test_failures;

#define FAILF(...)                                                             \
  do {                                                                         \
    fprintf(stderr, "%s:%d: ", __FILE__, __LINE__);                            \
    fprintf(stderr, __VA_ARGS__);                                              \
    fprintf(stderr, "\n");                                                     \
    test_failures++;                                                           \
  } while (0)

#define ASSERT_TRUE(c)                                                         \
  do {                                                                         \
    if (!(c))                                                                  \
      FAILF("expected %s", #c);                                                \
  } while (0)

#define ASSERT_EQ_INT(a, b)                                                    \
  do {                                                                         \
    long long a_ = (long long)(a), b_ = (long long)(b);                        \
    if (a_ != b_)                                                              \
      FAILF("%s == %s: %lld vs %lld", #a, #b, a_, b_);                         \
  } while (0)

/* |a - b| <= tol */
#define ASSERT_NEAR(a, b, tol)                                                 \
  do {                                                                         \
    double a_ = (a), b_ = (b), t_ = (tol);                                     \
    if (!(fabs(a_ - b_) <= t_))                                                \
      FAILF("%s ~ %s: %.17g vs %.17g (diff %.3g > tol %.3g)", #a, #b, a_, b_,  \
            fabs(a_ - b_), t_);                                                \
  } while (0)

/* |a - b| <= rel * max(|a|, |b|) */
#define ASSERT_REL(a, b, rel)                                                  \
  do {                                                                         \
    double a_ = (a), b_ = (b), r_ = (rel);                                     \
    double s_ = fabs(a_) > fabs(b_) ? fabs(a_) : fabs(b_);                     \
    if (!(fabs(a_ - b_) <= r_ * s_))                                           \
      FAILF("%s ~ %s: %.17g vs %.17g (rel diff %.3g > %.3g)", #a, #b, a_, b_,  \
            s_ > 0 ? fabs(a_ - b_) / s_ : 0.0, r_);                            \
  } while (0)

/* splitmix64: seeded, portable random numbers for identity tests. */
static inline uint64_t test_rng_next(uint64_t *s)
{
  uint64_t z = (*s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
/* Uniform in [lo, hi). */
static inline double test_uniform(uint64_t *s, double lo, double hi)
{
  return lo + (hi - lo) * (double)(test_rng_next(s) >> 11) * (1.0 / 9007199254740992.0);
}

static inline int test_main(const test_case *cases, size_t n, int argc, char **argv)
{
  int ran = 0;
  for (size_t i = 0; i < n; i++) {
    if (argc > 1 && strcmp(argv[1], cases[i].name) != 0)
      continue;
    int before = test_failures;
    cases[i].fn();
    ran++;
    printf("%s %s\n", test_failures == before ? "PASS" : "FAIL", cases[i].name);
  }
  if (!ran) {
    fprintf(stderr, "no test named '%s'\n", argc > 1 ? argv[1] : "");
    return 2;
  }
  return test_failures ? 1 : 0;
}

#define TEST_MAIN(cases)                                                       \
  int main(int argc, char **argv)                                              \
  {                                                                            \
    return test_main(cases, sizeof cases / sizeof cases[0], argc, argv);       \
  }

#endif
