/* Lookup tables: validation, copies, and the public pt_table1d/pt_table2d. */
#include "table.h"

#include <stdlib.h>
#include <string.h>

#include "error.h"

static double *dup_doubles(const double *src, size_t n)
{
    double *d = malloc(n * sizeof *d);
    if (d) memcpy(d, src, n * sizeof *d);
    return d;
}

pt_status pt__axis_init(pt_axis *a, const double *v, size_t n, const char *what)
{
    char b1[32], b2[32];
    memset(a, 0, sizeof *a);
    if (n < 2) return pt__error(PT_E_RANGE, "%s: expected an axis of at least 2 points, got %zu", what, n);
    for (size_t i = 0; i < n; ++i) {
        if (!isfinite(v[i]))
            return pt__error(PT_E_RANGE, "%s/%zu: expected a finite number, got %s", what, i,
                            pt__fmt_double(b1, v[i]));
        if (i > 0 && !(v[i] > v[i - 1]))
            return pt__error(PT_E_RANGE, "%s/%zu: expected a number > %s (axis must be strictly increasing), got %s",
                            what, i, pt__fmt_double(b1, v[i - 1]), pt__fmt_double(b2, v[i]));
    }
    if (!isfinite(v[n - 1] - v[0]))
        return pt__error(PT_E_RANGE, "%s: axis span is not finite", what);
    a->v = dup_doubles(v, n);
    if (!a->v) return pt__error(PT_E_NOMEM, "%s: out of memory", what);
    a->n = n;
    double step = (v[n - 1] - v[0]) / (double)(n - 1);
    double tol = 1e-9 * (v[n - 1] - v[0]);
    bool uniform = true;
    for (size_t i = 0; i < n && uniform; ++i) uniform = fabs(v[i] - (v[0] + (double)i * step)) <= tol;
    a->inv_step = uniform ? 1.0 / step : 0.0;
    return PT_OK;
}

static pt_status check_values(const double *v, size_t n, const char *what)
{
    char b[32];
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(v[i]))
            return pt__error(PT_E_RANGE, "%s/%zu: expected a finite number, got %s", what, i, pt__fmt_double(b, v[i]));
    return PT_OK;
}

static pt_status check_policy(pt_extrapolation policy, const char *what)
{
    if (policy != PT_EXTRAP_CLAMP && policy != PT_EXTRAP_LINEAR && policy != PT_EXTRAP_REFUSE)
        return pt__error(PT_E_INVALID_ARG, "%s: unknown extrapolation policy %d", what, (int)policy);
    return PT_OK;
}

void pt__axis_free(pt_axis *a)
{
    free(a->v);
    memset(a, 0, sizeof *a);
}

void pt__tab1_free(pt_tab1 *t)
{
    pt__axis_free(&t->x);
    free(t->y);
    t->y = NULL;
}

void pt__tab2_free(pt_tab2 *t)
{
    pt__axis_free(&t->x);
    pt__axis_free(&t->y);
    free(t->z);
    t->z = NULL;
}

pt_status pt__tab1_init(pt_tab1 *t, const double *x, const double *y, size_t n,
                       pt_extrapolation policy, const char *what)
{
    memset(t, 0, sizeof *t);
    pt_status s = check_policy(policy, what);
    if (s == PT_OK) s = pt__axis_init(&t->x, x, n, what);
    if (s == PT_OK) s = check_values(y, n, what);
    if (s == PT_OK && !(t->y = dup_doubles(y, n))) s = pt__error(PT_E_NOMEM, "%s: out of memory", what);
    if (s != PT_OK) {
        pt__tab1_free(t);
        return s;
    }
    t->policy = policy;
    return PT_OK;
}

pt_status pt__tab2_init(pt_tab2 *t, const double *x, size_t nx, const double *y, size_t ny,
                       const double *z, pt_extrapolation policy, const char *what)
{
    memset(t, 0, sizeof *t);
    pt_status s = check_policy(policy, what);
    if (s == PT_OK) s = pt__axis_init(&t->x, x, nx, what);
    if (s == PT_OK) s = pt__axis_init(&t->y, y, ny, what);
    if (s == PT_OK) s = check_values(z, nx * ny, what);
    if (s == PT_OK && !(t->z = dup_doubles(z, nx * ny))) s = pt__error(PT_E_NOMEM, "%s: out of memory", what);
    if (s != PT_OK) {
        pt__tab2_free(t);
        return s;
    }
    t->policy = policy;
    return PT_OK;
}

static pt_status axis_copy(pt_axis *dst, const pt_axis *src)
{
    *dst = *src;
    dst->v = dup_doubles(src->v, src->n);
    return dst->v ? PT_OK : pt__error(PT_E_NOMEM, "out of memory");
}

pt_status pt__tab1_copy(pt_tab1 *dst, const pt_tab1 *src)
{
    memset(dst, 0, sizeof *dst);
    if (axis_copy(&dst->x, &src->x) != PT_OK || !(dst->y = dup_doubles(src->y, src->x.n))) {
        pt__tab1_free(dst);
        return pt__error(PT_E_NOMEM, "out of memory");
    }
    dst->policy = src->policy;
    return PT_OK;
}

pt_status pt__tab2_copy(pt_tab2 *dst, const pt_tab2 *src)
{
    memset(dst, 0, sizeof *dst);
    if (axis_copy(&dst->x, &src->x) != PT_OK || axis_copy(&dst->y, &src->y) != PT_OK ||
        !(dst->z = dup_doubles(src->z, src->x.n * src->y.n))) {
        pt__tab2_free(dst);
        return pt__error(PT_E_NOMEM, "out of memory");
    }
    dst->policy = src->policy;
    return PT_OK;
}

/* ---- public handles ------------------------------------------------------ */

struct pt_table1d {
    pt_tab1 t;
};
struct pt_table2d {
    pt_tab2 t;
};

pt_status pt_table1d_new(pt_table1d **out, const double *x, const double *y, size_t n,
                         pt_extrapolation policy)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_table1d_new: out is NULL");
    *out = NULL;
    if (!x || !y) return pt__error(PT_E_INVALID_ARG, "pt_table1d_new: x or y is NULL");
    pt_table1d *h = calloc(1, sizeof *h);
    if (!h) return pt__error(PT_E_NOMEM, "pt_table1d_new: out of memory");
    pt_status s = pt__tab1_init(&h->t, x, y, n, policy, "table");
    if (s != PT_OK) {
        free(h);
        return s;
    }
    *out = h;
    return PT_OK;
}

void pt_table1d_free(pt_table1d *table)
{
    if (!table) return;
    pt__tab1_free(&table->t);
    free(table);
}

pt_status pt_table2d_new(pt_table2d **out, const double *x, size_t nx, const double *y, size_t ny,
                         const double *z, pt_extrapolation policy)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_table2d_new: out is NULL");
    *out = NULL;
    if (!x || !y || !z) return pt__error(PT_E_INVALID_ARG, "pt_table2d_new: x, y or z is NULL");
    if (ny != 0 && nx > ((size_t)-1) / sizeof(double) / ny)
        return pt__error(PT_E_LIMIT, "pt_table2d_new: table of %zu x %zu is too large", nx, ny);
    pt_table2d *h = calloc(1, sizeof *h);
    if (!h) return pt__error(PT_E_NOMEM, "pt_table2d_new: out of memory");
    pt_status s = pt__tab2_init(&h->t, x, nx, y, ny, z, policy, "table");
    if (s != PT_OK) {
        free(h);
        return s;
    }
    *out = h;
    return PT_OK;
}

void pt_table2d_free(pt_table2d *table)
{
    if (!table) return;
    pt__tab2_free(&table->t);
    free(table);
}

/* Refusal and non-finite input share one message; index < 0 for a single point. */
static pt_status out_of_axis(const char *axis, long index, double v)
{
    char b[32];
    if (index < 0)
        return pt__error(PT_E_RANGE, "table: %s = %s is %s", axis, pt__fmt_double(b, v),
                        isfinite(v) ? "outside the axis" : "not finite");
    return pt__error(PT_E_RANGE, "table: %s[%ld] = %s is %s", axis, index, pt__fmt_double(b, v),
                    isfinite(v) ? "outside the axis" : "not finite");
}

static bool point_ok(const pt_axis *a, double v, pt_extrapolation policy)
{
    return policy == PT_EXTRAP_REFUSE ? pt__axis_contains(a, v) : isfinite(v);
}

/* A point the policy refuses (or a non-finite one) is evaluated at the
 * nearest edge (NaN at the lower edge) so no output is ever NaN. */
static double usable(const pt_axis *a, double v, pt_extrapolation policy, bool *ok)
{
    *ok = point_ok(a, v, policy);
    if (*ok) return v;
    return isnan(v) ? pt__axis_lo(a) : pt__clamp(v, pt__axis_lo(a), pt__axis_hi(a));
}

pt_status pt_table1d_eval(double *out_y, const pt_table1d *table, double x)
{
    if (!out_y || !table) return pt__error(PT_E_INVALID_ARG, "pt_table1d_eval: NULL argument");
    bool ok;
    *out_y = pt__tab1_eval(&table->t, usable(&table->t.x, x, table->t.policy, &ok));
    return ok ? PT_OK : out_of_axis("x", -1, x);
}

pt_status pt_table1d_eval_array(double *out_y, const pt_table1d *table, const double *x, size_t n)
{
    if (!table || (n > 0 && (!out_y || !x)))
        return pt__error(PT_E_INVALID_ARG, "pt_table1d_eval_array: NULL argument");
    const pt_tab1 *t = &table->t;
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        bool ok;
        out_y[k] = pt__tab1_eval(t, usable(&t->x, x[k], t->policy, &ok));
        if (!ok && bad == n) bad = k;
    }
    return bad == n ? PT_OK : out_of_axis("x", (long)bad, x[bad]);
}

/* One 2-D point; *bad_axis is set to "x" or "y" when the point is refused. */
static double eval2(const pt_tab2 *t, double x, double y, const char **bad_axis)
{
    bool okx, oky;
    double u = usable(&t->x, x, t->policy, &okx);
    double v = usable(&t->y, y, t->policy, &oky);
    *bad_axis = !okx ? "x" : (!oky ? "y" : NULL);
    return pt__tab2_eval(t, u, v);
}

pt_status pt_table2d_eval(double *out_z, const pt_table2d *table, double x, double y)
{
    if (!out_z || !table) return pt__error(PT_E_INVALID_ARG, "pt_table2d_eval: NULL argument");
    const char *bad_axis;
    *out_z = eval2(&table->t, x, y, &bad_axis);
    return bad_axis ? out_of_axis(bad_axis, -1, bad_axis[0] == 'x' ? x : y) : PT_OK;
}

pt_status pt_table2d_eval_array(double *out_z, const pt_table2d *table, const double *x,
                                const double *y, size_t n)
{
    if (!table || (n > 0 && (!out_z || !x || !y)))
        return pt__error(PT_E_INVALID_ARG, "pt_table2d_eval_array: NULL argument");
    size_t bad = n;
    const char *first_bad_axis = NULL;
    for (size_t k = 0; k < n; ++k) {
        const char *bad_axis;
        out_z[k] = eval2(&table->t, x[k], y[k], &bad_axis);
        if (bad_axis && bad == n) {
            bad = k;
            first_bad_axis = bad_axis;
        }
    }
    if (bad == n) return PT_OK;
    return out_of_axis(first_bad_axis, (long)bad, first_bad_axis[0] == 'x' ? x[bad] : y[bad]);
}

/* ---- from JSON ------------------------------------------------------------ */

#include "core/table_json.h"

/* Parse a document and fill the table embedded in a new handle of `size`
 * bytes with `fill`; the pt_tab1/pt_tab2 is the handle's first member. */
static pt_status new_from_json(void **out, size_t size, pt_status (*fill)(void *tab, const cJSON *doc),
                               const char *json, size_t len, const char *fn)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", fn);
    *out = NULL;
    cJSON *doc;
    pt_status s = pt__json_parse(&doc, json, len);
    if (s != PT_OK) return s;
    void *h = calloc(1, size);
    s = h ? fill(h, doc) : pt__error(PT_E_NOMEM, "out of memory");
    cJSON_Delete(doc);
    if (s != PT_OK) {
        free(h);
        return s;
    }
    *out = h;
    return PT_OK;
}

static pt_status fill1(void *tab, const cJSON *doc) { return pt__tab1_from_doc(tab, doc); }
static pt_status fill2(void *tab, const cJSON *doc) { return pt__tab2_from_doc(tab, doc); }

pt_status pt_table1d_new_from_json(pt_table1d **out, const char *json, size_t len)
{
    void *h = NULL;
    pt_status s = new_from_json(&h, sizeof(pt_table1d), fill1, json, len, "pt_table1d_new_from_json");
    if (out) *out = h;
    return s;
}

pt_status pt_table2d_new_from_json(pt_table2d **out, const char *json, size_t len)
{
    void *h = NULL;
    pt_status s = new_from_json(&h, sizeof(pt_table2d), fill2, json, len, "pt_table2d_new_from_json");
    if (out) *out = h;
    return s;
}
