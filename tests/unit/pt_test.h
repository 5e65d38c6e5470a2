/* Minimal test helpers: each CHECK counts; main returns pt_test_done().
 * Tolerances are explicit at every numeric comparison. */
#ifndef PT_TEST_H
#define PT_TEST_H

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <powertrain.h>

static int pt_test_checks = 0, pt_test_failed = 0;

#define CHECK(cond)                                                                   \
    do {                                                                              \
        ++pt_test_checks;                                                             \
        if (!(cond)) {                                                                \
            ++pt_test_failed;                                                         \
            fprintf(stderr, "%s:%d: CHECK failed: %s\n", __FILE__, __LINE__, #cond);  \
        }                                                                             \
    } while (0)

/* |a - b| <= tol */
#define CHECK_NEAR(a, b, tol)                                                          \
    do {                                                                               \
        double a_ = (a), b_ = (b), t_ = (tol);                                         \
        ++pt_test_checks;                                                              \
        if (!(fabs(a_ - b_) <= t_)) {                                                  \
            ++pt_test_failed;                                                          \
            fprintf(stderr, "%s:%d: CHECK_NEAR failed: %s = %.17g, %s = %.17g, tol %g\n", \
                    __FILE__, __LINE__, #a, a_, #b, b_, t_);                           \
        }                                                                              \
    } while (0)

/* |a - b| <= rel * |b| */
#define CHECK_REL(a, b, rel) CHECK_NEAR(a, b, fabs((double)(b)) * (rel))

#define CHECK_OK(call)                                                                 \
    do {                                                                               \
        pt_status s_ = (call);                                                         \
        ++pt_test_checks;                                                              \
        if (s_ != PT_OK) {                                                             \
            ++pt_test_failed;                                                          \
            fprintf(stderr, "%s:%d: %s returned %s: %s\n", __FILE__, __LINE__, #call,  \
                    pt_status_name(s_), pt_last_error());                              \
        }                                                                              \
    } while (0)

/* The call fails with `status` and exactly message `msg`. */
#define CHECK_ERR(call, status, msg)                                                   \
    do {                                                                               \
        pt_clear_error();                                                              \
        pt_status s_ = (call);                                                         \
        ++pt_test_checks;                                                              \
        if (s_ != (status) || strcmp(pt_last_error(), (msg)) != 0) {                   \
            ++pt_test_failed;                                                          \
            fprintf(stderr, "%s:%d: %s\n  expected %s \"%s\"\n  got      %s \"%s\"\n", \
                    __FILE__, __LINE__, #call, pt_status_name(status), (msg),          \
                    pt_status_name(s_), pt_last_error());                              \
        }                                                                              \
    } while (0)

static inline int pt_test_done(const char *name)
{
    printf("%s: %d checks, %d failed\n", name, pt_test_checks, pt_test_failed);
    return pt_test_failed ? 1 : 0;
}

#endif
