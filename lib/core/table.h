/* Internal lookup tables: the inner loop of every component map. Not API.
 *
 * Components embed pt_tab1 / pt_tab2 by value and call the inline evaluators;
 * the public pt_table1d / pt_table2d handles wrap the same code. An axis that
 * is uniform (to 1e-9 of its span) is located by one multiplication, any other
 * by binary search; interpolation always uses the stored nodes, so a node is
 * reproduced exactly. */
#ifndef PT_CORE_TABLE_H
#define PT_CORE_TABLE_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>

#include <powertrain/table.h>

typedef struct pt_axis {
    double *v;       /* n strictly increasing values (owned) */
    size_t n;        /* >= 2 */
    double inv_step; /* 1/step if uniform, else 0 */
} pt_axis;

typedef struct pt_tab1 {
    pt_axis x;
    double *y; /* n values (owned) */
    pt_extrapolation policy;
} pt_tab1;

typedef struct pt_tab2 {
    pt_axis x, y;
    double *z; /* nx*ny values, z[i*ny + j] (owned) */
    pt_extrapolation policy;
} pt_tab2;

/* Validate and copy. `what` names the data in messages, e.g. "/speed_rad_s".
 * On failure the table is left zeroed (safe to free). */
pt_status pt__axis_init(pt_axis *a, const double *v, size_t n, const char *what);
pt_status pt__tab1_init(pt_tab1 *t, const double *x, const double *y, size_t n,
                       pt_extrapolation policy, const char *what);
pt_status pt__tab2_init(pt_tab2 *t, const double *x, size_t nx, const double *y, size_t ny,
                       const double *z, pt_extrapolation policy, const char *what);
/* Copy of a table (for scaled handles). */
pt_status pt__tab1_copy(pt_tab1 *dst, const pt_tab1 *src);
pt_status pt__tab2_copy(pt_tab2 *dst, const pt_tab2 *src);
void pt__axis_free(pt_axis *a);
void pt__tab1_free(pt_tab1 *t);
void pt__tab2_free(pt_tab2 *t);

static inline double pt__axis_lo(const pt_axis *a) { return a->v[0]; }
static inline double pt__axis_hi(const pt_axis *a) { return a->v[a->n - 1]; }

/* Segment i (0 <= i <= n-2) containing x, and the fraction t along it.
 * For x outside the axis t < 0 or t > 1 (linear extrapolation); callers that
 * clamp pass an x already clamped. */
static inline size_t pt__axis_locate(const pt_axis *a, double x, double *t)
{
    size_t i;
    const double *v = a->v;
    if (a->inv_step > 0.0) {
        double p = (x - v[0]) * a->inv_step;
        if (!(p > 0.0)) {
            i = 0;
        } else {
            i = p >= (double)(a->n - 2) ? a->n - 2 : (size_t)p;
            /* correct for rounding in the step so the node test is exact */
            if (i > 0 && x < v[i]) --i;
            else if (i < a->n - 2 && x >= v[i + 1]) ++i;
        }
    } else {
        size_t lo = 0, hi = a->n - 1; /* v[lo] <= x < v[hi] where possible */
        while (hi - lo > 1) {
            size_t mid = (lo + hi) / 2;
            if (x >= v[mid]) lo = mid;
            else hi = mid;
        }
        i = lo;
    }
    *t = (x - v[i]) / (v[i + 1] - v[i]);
    return i;
}

static inline double pt__clamp(double x, double lo, double hi)
{
    return x < lo ? lo : (x > hi ? hi : x);
}

/* true if x is inside [lo, hi] (NaN is not) */
static inline bool pt__axis_contains(const pt_axis *a, double x)
{
    return x >= a->v[0] && x <= a->v[a->n - 1];
}

/* y(x) with the table's policy; PT_EXTRAP_REFUSE is treated as clamp here
 * (callers check pt__axis_contains first when they must refuse). x must not
 * be NaN. */
static inline double pt__tab1_eval(const pt_tab1 *t, double x)
{
    if (t->policy != PT_EXTRAP_LINEAR) x = pt__clamp(x, pt__axis_lo(&t->x), pt__axis_hi(&t->x));
    double f;
    size_t i = pt__axis_locate(&t->x, x, &f);
    return t->y[i] + f * (t->y[i + 1] - t->y[i]);
}

static inline double pt__tab2_eval(const pt_tab2 *t, double x, double y)
{
    if (t->policy != PT_EXTRAP_LINEAR) {
        x = pt__clamp(x, pt__axis_lo(&t->x), pt__axis_hi(&t->x));
        y = pt__clamp(y, pt__axis_lo(&t->y), pt__axis_hi(&t->y));
    }
    double fx, fy;
    size_t i = pt__axis_locate(&t->x, x, &fx);
    size_t j = pt__axis_locate(&t->y, y, &fy);
    const double *r0 = t->z + i * t->y.n + j;
    const double *r1 = r0 + t->y.n;
    double a = r0[0] + fy * (r0[1] - r0[0]);
    double b = r1[0] + fy * (r1[1] - r1[0]);
    return a + fx * (b - a);
}

#endif
