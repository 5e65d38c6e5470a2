/* Tunable parameters: lookup and validation (see param.h). */
#include "core/param.h"

#include <math.h>

#include "core/error.h"

const pt_param_info *pt_param_find(const pt_param_info *table, size_t n, int32_t id)
{
    for (size_t i = 0; i < n; ++i)
        if (table[i].id == id) return &table[i];
    return NULL;
}

pt_status pt_param_check(const pt_param_info *pi, double value)
{
    bool ok = isnan(value) ? pi->nan_ok
                           : (isfinite(value) && value >= pi->lo && value <= pi->hi &&
                              (!pi->integer || value == floor(value)));
    if (ok) return PT_OK;
    char a[32], b[32], v[32];
    return pt_error(PT_E_RANGE, "%s: expected %s in [%s, %s]%s, got %s", pi->name,
                    pi->integer ? "an integer" : "a number", pt_fmt_double(a, pi->lo), pt_fmt_double(b, pi->hi),
                    pi->nan_ok ? " or NaN (default)" : "", pt_fmt_double(v, value));
}
