/* Tunable parameters and id tables: lookup and the one validation (see param.h). */
#include "core/param.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "core/error.h"

const pt_param_info *pt__param_find_slow(const pt_param_table *t, int32_t id)
{
    for (size_t i = 0; i < t->n; ++i)
        if (t->entries[i].id == id) return &t->entries[i];
    return NULL;
}

const pt_param_info *pt__param_find_name(const pt_param_table *t, const char *name)
{
    for (size_t i = 0; i < t->n; ++i)
        if (strcmp(t->entries[i].name, name) == 0 || strcmp(t->entries[i].symbol, name) == 0) return &t->entries[i];
    return NULL;
}

/* "in [lo, hi]", "in (lo, hi]", ">= lo", "> lo", "<= hi" or "" (unbounded) */
static void range_text(char *buf, size_t cap, const pt_param_info *pi)
{
    char a[32], b[32];
    bool open = pi->flags & PT_PARAM_LO_OPEN;
    if (isinf(pi->lo) && isinf(pi->hi)) buf[0] = 0;
    else if (isinf(pi->hi)) snprintf(buf, cap, "%s %s", open ? ">" : ">=", pt__fmt_double(a, pi->lo));
    else if (isinf(pi->lo)) snprintf(buf, cap, "<= %s", pt__fmt_double(b, pi->hi));
    else snprintf(buf, cap, "in %s%s, %s]", open ? "(" : "[", pt__fmt_double(a, pi->lo), pt__fmt_double(b, pi->hi));
}

pt_status pt__param_check(const pt_param_table *t, const pt_param_info *pi, double value)
{
    bool above = (pi->flags & PT_PARAM_LO_OPEN) ? value > pi->lo : value >= pi->lo;
    bool ok = isnan(value) ? (pi->flags & PT_PARAM_NAN_OK) != 0
                           : (isfinite(value) && above && value <= pi->hi &&
                              (!(pi->flags & PT_PARAM_INTEGER) || value == floor(value)));
    if (ok) return PT_OK;
    char r[96], v[32];
    range_text(r, sizeof r, pi);
    const char *kind = (pi->flags & PT_PARAM_INTEGER) ? (*r ? "an integer " : "a finite integer")
                                                       : (*r ? "a number " : "a finite number");
    return pt__error(PT_E_RANGE, "%s%s: expected %s%s%s, got %s", t->prefix, t->by_name ? pi->name : pi->symbol, kind,
                    r, (pi->flags & PT_PARAM_NAN_OK) ? " or NaN (default)" : "", pt__fmt_double(v, value));
}

pt_status pt__param_validate_slow(const pt_param_table *t, int32_t id, double value, const char *fn)
{
    const pt_param_info *pi = pt__param_find(t, id);
    if (!pi || !(pi->flags & PT_PARAM_SETTABLE)) return pt__error(PT_E_INVALID_ARG, "%s: unknown parameter %d", fn, (int)id);
    return pt__param_check(t, pi, value);
}

pt_status pt__param_not_found(const pt_param_table *t, const char *what, const char *noun, const char *name)
{
    char list[1024];
    size_t len = 0;
    list[0] = 0;
    for (size_t k = 0; k < t->n && len + 40 < sizeof list; ++k)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s\"%s\"", k ? ", " : "", t->entries[k].name);
    return pt__error(PT_E_NOT_FOUND, "%s: no %s named \"%s\"; the %ss are %s", what, noun, name, noun, list);
}
