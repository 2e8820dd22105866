/* SPDX-License-Identifier: MIT */
/* A minimal test harness: CHECK* macros count failures; a test file's main returns
 * lc_check_finish(), which prints "N passed, N failed" and is nonzero on any failure. */
#ifndef LC_TESTS_CHECK_H
#define LC_TESTS_CHECK_H

#include <math.h>
#include <stdio.h>
#include <string.h>

static int lc_check_passed, lc_check_failed;

#define CHECK(cond)                                                                        \
    do {                                                                                   \
        if (cond) lc_check_passed++;                                                       \
        else { lc_check_failed++; fprintf(stderr, "%s:%d: CHECK(%s) failed\n", __FILE__, __LINE__, #cond); } \
    } while (0)

#define CHECK_NEAR(a, b, tol)                                                              \
    do {                                                                                   \
        double lc_a_ = (double)(a), lc_b_ = (double)(b), lc_t_ = (double)(tol);            \
        if (fabs(lc_a_ - lc_b_) <= lc_t_) lc_check_passed++;                               \
        else { lc_check_failed++; fprintf(stderr, "%s:%d: %s = %.9g, expected %s = %.9g (tol %g)\n", \
                   __FILE__, __LINE__, #a, lc_a_, #b, lc_b_, lc_t_); }                     \
    } while (0)

#define CHECK_STR_CONTAINS(hay, needle)                                                    \
    do {                                                                                   \
        const char *lc_h_ = (hay), *lc_n_ = (needle);                                      \
        if (lc_h_ && strstr(lc_h_, lc_n_)) lc_check_passed++;                              \
        else { lc_check_failed++; fprintf(stderr, "%s:%d: \"%s\" does not contain \"%s\"\n", \
                   __FILE__, __LINE__, lc_h_ ? lc_h_ : "(null)", lc_n_); }                 \
    } while (0)

static inline int lc_check_finish(void)
{
    printf("%d passed, %d failed\n", lc_check_passed, lc_check_failed);
    return lc_check_failed ? 1 : 0;
}

#endif
