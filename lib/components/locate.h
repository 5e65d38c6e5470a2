/* Internal: axis lookup for the component fast paths. Not API. */
#ifndef PT_COMPONENTS_LOCATE_H
#define PT_COMPONENTS_LOCATE_H

#include <stdint.h>

#include "core/table.h"

/* The fast paths must not pay a call per lookup (GCC otherwise keeps one
 * out-of-line copy of the locate function). */
#if defined(__GNUC__)
#define PT_HOT_INLINE static inline __attribute__((always_inline))
#else
#define PT_HOT_INLINE static inline
#endif

/* Segment of a clamped x on axis a and the fraction along it. The same
 * segment as pt__axis_locate(); on a uniform axis the fraction is a
 * multiplication by 1/step instead of a division (a node still gives
 * exactly 0). The hot path of the motor and battery
 * queries. */
PT_HOT_INLINE size_t pt_locate_clamped(const pt_axis *a, double x, double *f)
{
    const double *v = a->v;
    size_t n = a->n;
    if (!(x > v[0])) {
        *f = 0.0;
        return 0;
    }
    if (x >= v[n - 1]) {
        *f = 1.0;
        return n - 2;
    }
    if (a->inv_step > 0.0) {
        double p = (x - v[0]) * a->inv_step;
        size_t i = (size_t)(int64_t)p; /* p < n - 1 here; signed conversion is one instruction */
        if (i > n - 2) i = n - 2;
        if (x < v[i]) --i; /* rounding of the step; i > 0 since x > v[0] */
        else if (x >= v[i + 1]) ++i;
        *f = (x - v[i]) * a->inv_step;
        return i;
    }
    return pt__axis_locate(a, x, f);
}

#endif
