/* Internal: the tables behind powertrain/param.h. Each family's table is
 * generated from its X-macro list (lib/analysis/params.c); this is the
 * one validation of a parameter value for every setter. Not API. */
#ifndef PT_CORE_PARAM_H
#define PT_CORE_PARAM_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <powertrain/param.h>
#include <powertrain/status.h>

typedef struct pt_param_info {
    int32_t id;         /* the object's enum value */
    const char *symbol; /* "PT_DP_THREADS" */
    const char *name;   /* "threads" */
    const char *unit;   /* FMI unit syntax, "" dimensionless */
    double lo, hi;      /* bounds (inclusive unless PT_PARAM_LO_OPEN); NaN for an id */
    int32_t flags;      /* pt_param_flag bits */
    double def;         /* default; NaN: derived by the object */
    const char *doc;
} pt_param_info;

typedef struct pt_param_table {
    const pt_param_info *entries;
    size_t n;
    const char *key;    /* "dp_param" */
    const char *prefix; /* message prefix: "" or e.g. "simulation: parameter " */
    bool by_name;       /* messages name the key ("dt_s"), else the symbol */
} pt_param_table;

/* The entry of `id` in table t, or NULL: the slot of a list numbered from
 * 0 or 1 first (every setter call goes through here, some once per step). */
const pt_param_info *pt__param_find_slow(const pt_param_table *t, int32_t id);
static inline const pt_param_info *pt__param_find(const pt_param_table *t, int32_t id)
{
    if (id >= 0 && (size_t)id < t->n && t->entries[id].id == id) return &t->entries[id];
    if (id >= 1 && (size_t)id - 1 < t->n && t->entries[id - 1].id == id) return &t->entries[id - 1];
    return pt__param_find_slow(t, id);
}

/* A finite value inside closed bounds without the integer rule: accepted
 * at once; anything else goes through pt__param_check. */
static inline bool pt__param_plainly_ok(const pt_param_info *pi, double value)
{
    return isfinite(value) && value >= pi->lo && value <= pi->hi &&
           !(pi->flags & (PT_PARAM_INTEGER | PT_PARAM_LO_OPEN));
}

/* PT_OK if value is allowed for pi (of table t); else PT_E_RANGE, e.g.
 * "PT_DP_THREADS: expected an integer in [1, 64], got 0". */
pt_status pt__param_check(const pt_param_table *t, const pt_param_info *pi, double value);

/* pt__param_find + pt__param_check: PT_E_INVALID_ARG "<fn>: unknown parameter
 * <id>" for an id not in t (or not settable). */
pt_status pt__param_validate_slow(const pt_param_table *t, int32_t id, double value, const char *fn);
static inline pt_status pt__param_validate(const pt_param_table *t, int32_t id, double value, const char *fn)
{
    const pt_param_info *pi = pt__param_find(t, id);
    if (pi && (pi->flags & PT_PARAM_SETTABLE) && pt__param_plainly_ok(pi, value)) return PT_OK;
    return pt__param_validate_slow(t, id, value, fn);
}

/* The entry named `name` (key or symbol), or NULL. */
const pt_param_info *pt__param_find_name(const pt_param_table *t, const char *name);

/* PT_E_NOT_FOUND "<what>: no <noun> named "x"; the <noun>s are "a", "b", ..." */
pt_status pt__param_not_found(const pt_param_table *t, const char *what, const char *noun, const char *name);

#endif
