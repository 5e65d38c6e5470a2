/* Torque coupler (powertrain/coupler.h), paper 000 torque-coupling model:
 * T3 w3 = T1 w1 + T2 w2, T3 = S1 T1 + S2 T2, w3 = w1/S1 = w2/S2; with an
 * efficiency on each input path applied by the direction of power flow. */
#include "components/coupler.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "core/error.h"
#include "core/json.h"
#include "core/units.h"

void pt__coupler_paths(const pt_coupler *c, double *s1, double *s2, double *eta1, double *eta2)
{
    *s1 = c ? c->s1 : 1.0;
    *s2 = c ? c->s2 : 1.0;
    *eta1 = c ? c->eta1 : 1.0;
    *eta2 = c ? c->eta2 : 1.0;
}

static void coupler_destroy(void *p) { free(p); }

static pt_status coupler_build(void **out, pt_jobj *o)
{
    pt_coupler *c = calloc(1, sizeof *c);
    if (!c) return pt__error(PT_E_NOMEM, "torque_coupler: out of memory");
    *out = c;
    pt_status s = pt__jtype(o, "torque_coupler");
    if (s == PT_OK) s = pt__jnum(o, "ratio_1", PT_IN_OC(0.0, PT_RATIO_MAX), &c->s1);
    if (s == PT_OK) s = pt__jnum(o, "ratio_2", PT_IN_OC(0.0, PT_RATIO_MAX), &c->s2);
    if (s == PT_OK) s = pt__jnum_opt(o, "efficiency_1", PT_IN_OC(0.0, 1.0), 1.0, &c->eta1);
    if (s == PT_OK) s = pt__jnum_opt(o, "efficiency_2", PT_IN_OC(0.0, 1.0), 1.0, &c->eta2);
    return s;
}

const pt_component_kind pt__coupler_kind = {"torque_coupler", coupler_build, coupler_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(coupler, pt__coupler_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(coupler, pt__coupler_kind)

void pt_coupler_free(pt_coupler *coupler) { coupler_destroy(coupler); }

pt_status pt_coupler_to_json(char *buf, size_t cap, size_t *needed, const pt_coupler *c)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "torque_coupler: coupler is NULL");
    cJSON *root = cJSON_CreateObject();
    bool ok = root != NULL;
    ok = ok && pt__jw_str(root, "type", "torque_coupler");
    ok = ok && pt__jw_num(root, "ratio_1", c->s1);
    ok = ok && pt__jw_num(root, "ratio_2", c->s2);
    ok = ok && pt__jw_num(root, "efficiency_1", c->eta1);
    ok = ok && pt__jw_num(root, "efficiency_2", c->eta2);
    return pt__json_emit(root, ok, buf, cap, needed);
}

static pt_status not_finite(const char *name, double x)
{
    char a[32];
    return pt__error(PT_E_RANGE, "torque_coupler: %s = %s is not finite", name, pt__fmt_double(a, x));
}

pt_status pt_coupler_output(double *out_t3, double *out_w3, const pt_coupler *c, double t1, double w1, double t2,
                            double w2)
{
    char a[32], b[32];
    if (!out_t3 || !out_w3 || !c) return pt__error(PT_E_INVALID_ARG, "pt_coupler_output: NULL argument");
    *out_t3 = *out_w3 = 0.0;
    const double v[4] = {t1, w1, t2, w2};
    static const char *const names[4] = {"t1", "w1", "t2", "w2"};
    for (int k = 0; k < 4; ++k)
        if (!isfinite(v[k])) return not_finite(names[k], v[k]);
    double w3a = w1 / c->s1, w3b = w2 / c->s2; /* paper 000: w3 = w1/S1 = w2/S2 */
    if (fabs(w3a - w3b) > 1e-9 * fmax(fabs(w3a), fabs(w3b)) + 1e-12)
        return pt__error(PT_E_INFEASIBLE,
                        "torque_coupler: input speeds are not kinematically compatible: w1/S1 = %s rad/s but "
                        "w2/S2 = %s rad/s",
                        pt__fmt_double(a, w3a), pt__fmt_double(b, w3b));
    *out_w3 = w3a;
    *out_t3 = pt__cp_path_out(c->s1, c->eta1, t1, w1) + pt__cp_path_out(c->s2, c->eta2, t2, w2);
    return PT_OK;
}

pt_status pt_coupler_input_speeds(double *out_w1, double *out_w2, const pt_coupler *c, double w3)
{
    if (!out_w1 || !out_w2 || !c) return pt__error(PT_E_INVALID_ARG, "pt_coupler_input_speeds: NULL argument");
    *out_w1 = *out_w2 = 0.0;
    if (!isfinite(w3)) return not_finite("w3", w3);
    *out_w1 = c->s1 * w3;
    *out_w2 = c->s2 * w3;
    return PT_OK;
}

pt_status pt_coupler_split(double *out_t1, double *out_t2, const pt_coupler *c, double t3, double w3, double share2)
{
    if (!out_t1 || !out_t2 || !c) return pt__error(PT_E_INVALID_ARG, "pt_coupler_split: NULL argument");
    *out_t1 = *out_t2 = 0.0;
    if (!isfinite(t3)) return not_finite("t3", t3);
    if (!isfinite(w3)) return not_finite("w3", w3);
    if (!isfinite(share2)) return not_finite("share2", share2);
    pt__cp_split(c, t3, w3, share2, out_t1, out_t2);
    return PT_OK;
}

pt_status pt_coupler_split_t2(double *out_t1, const pt_coupler *c, double t3, double w3, double t2)
{
    if (!out_t1 || !c) return pt__error(PT_E_INVALID_ARG, "pt_coupler_split_t2: NULL argument");
    *out_t1 = 0.0;
    if (!isfinite(t3)) return not_finite("t3", t3);
    if (!isfinite(w3)) return not_finite("w3", w3);
    if (!isfinite(t2)) return not_finite("t2", t2);
    /* input 2 turns at S2*w3; what it delivers leaves t3 - T3_2 for path 1 */
    double t32 = pt__cp_path_out(c->s2, c->eta2, t2, c->s2 * w3);
    *out_t1 = pt__cp_path_in(c->s1, c->eta1, t3 - t32, w3);
    return PT_OK;
}

pt_status pt_coupler_split_array(double *out_t1, double *out_t2, const pt_coupler *c, double t3, double w3,
                                 const double *share2, size_t n)
{
    char a[32];
    if (!c || (n > 0 && (!out_t1 || !out_t2 || !share2)))
        return pt__error(PT_E_INVALID_ARG, "pt_coupler_split_array: NULL argument");
    if (!isfinite(t3) || !isfinite(w3)) {
        for (size_t k = 0; k < n; ++k) out_t1[k] = out_t2[k] = 0.0;
        return not_finite(isfinite(t3) ? "w3" : "t3", isfinite(t3) ? w3 : t3);
    }
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        if (isfinite(share2[k])) {
            pt__cp_split(c, t3, w3, share2[k], &out_t1[k], &out_t2[k]);
        } else {
            out_t1[k] = out_t2[k] = 0.0;
            if (bad == n) bad = k;
        }
    }
    if (bad == n) return PT_OK;
    return pt__error(PT_E_RANGE, "torque_coupler: share2[%zu] = %s is not finite", bad, pt__fmt_double(a, share2[bad]));
}

pt_status pt__coupler_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_coupler *c;
    pt_status s = pt__component_from_item((void **)&c, &pt__coupler_kind, doc, "");
    if (s != PT_OK) return s;
    char a[32], b[32], d[32], e[32];
    snprintf(line, cap, "torque_coupler: S1 %s, S2 %s, efficiencies %s and %s", pt__fmt_double(a, c->s1),
             pt__fmt_double(b, c->s2), pt__fmt_double(d, c->eta1), pt__fmt_double(e, c->eta2));
    coupler_destroy(c);
    return PT_OK;
}
