/* Internal: tunable parameters set one at a time (zstd-style set_param with
 * bounds), one table per object and one validation for all. Not API. */
#ifndef PT_CORE_PARAM_H
#define PT_CORE_PARAM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <powertrain/status.h>

typedef struct pt_param_info {
    int32_t id;       /* the object's parameter enum value */
    const char *name; /* its name in messages, e.g. "PT_DP_THREADS" */
    double lo, hi;    /* bounds, inclusive */
    bool integer;     /* integral values only */
    bool nan_ok;      /* NaN selects the default */
} pt_param_info;

/* The entry of `id` in table[0..n), or NULL. */
const pt_param_info *pt_param_find(const pt_param_info *table, size_t n, int32_t id);

/* PT_OK if value is allowed; else PT_E_RANGE, e.g.
 * "PT_DP_THREADS: expected an integer in [1, 64], got 0". */
pt_status pt_param_check(const pt_param_info *pi, double value);

#endif
