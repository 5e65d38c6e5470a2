/* Engine component: construction from JSON, validation, JSON output and
 * the point/array queries. Models: a measured map (paper 001, eq. 3-5) and
 * the Willans line (paper 002, eq. 4-8); see lib/components/engine.h. */
#include "components/engine.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/component.h"
#include "components/plausibility.h"
#include "components/summary.h"
#include "core/error.h"
#include "core/json.h"
#include "core/units.h"
#include "core/warning.h"

static const char *const model_names[] = {"map", "willans", "generic"}; /* "generic" builds a Willans engine */
static const char *const motoring_names[] = {"cut", "continue"};


/* ---- lifetime ----------------------------------------------------------- */

void pt__engine_destroy(void *obj)
{
    pt_engine *e = obj;
    if (!e) return;
    free(e->name);
    free(e->fuel_name);
    pt__axis_free(&e->w);
    pt__axis_free(&e->t);
    free(e->tmax);
    free(e->drag);
    pt__engine_lut_free(&e->wlut);
    pt__engine_lut_free(&e->tlut);
    free(e->wseg);
    free(e->cell);
    free(e->fuel);
    free(e->bsfc);
    free(e);
}

void pt_engine_free(pt_engine *engine) { pt__engine_destroy(engine); }

static char *dup_str(const char *s)
{
    size_t n = strlen(s) + 1;
    char *d = malloc(n);
    if (d) memcpy(d, s, n);
    return d;
}

static double *dup_arr(const double *v, size_t n)
{
    if (!v) return NULL;
    double *d = malloc(n * sizeof *d);
    if (d) memcpy(d, v, n * sizeof *d);
    return d;
}

static int copy_axis(pt_axis *dst, const pt_axis *src)
{
    *dst = *src;
    dst->v = NULL;
    if (!src->v) return 1;
    dst->v = dup_arr(src->v, src->n);
    return dst->v != NULL;
}

pt_engine *pt__engine_clone(const pt_engine *e)
{
    pt_engine *c = malloc(sizeof *c);
    if (!c) return NULL;
    *c = *e;
    c->name = c->fuel_name = NULL;
    c->w.v = c->t.v = NULL;
    c->tmax = c->drag = c->fuel = c->bsfc = NULL;
    c->wlut = c->tlut = (pt_engine_lut){0}; /* look-up aids are rebuilt by pt__engine_prepare (axes may be rescaled) */
    c->wseg = NULL;
    c->cell = NULL;
    int ok = (c->name = dup_str(e->name)) != NULL;
    ok = ok && (c->fuel_name = dup_str(e->fuel_name)) != NULL;
    ok = ok && copy_axis(&c->w, &e->w) && copy_axis(&c->t, &e->t);
    ok = ok && (c->tmax = dup_arr(e->tmax, e->w.n)) != NULL;
    if (ok && e->drag) ok = (c->drag = dup_arr(e->drag, e->w.n)) != NULL;
    if (ok && e->fuel) ok = (c->fuel = dup_arr(e->fuel, e->w.n * e->t.n)) != NULL;
    if (ok && e->bsfc) ok = (c->bsfc = dup_arr(e->bsfc, e->w.n * e->t.n)) != NULL;
    if (!ok) {
        pt__engine_destroy(c);
        return NULL;
    }
    return c;
}

/* ---- construction ------------------------------------------------------- */

/* Exactly one of two keys (a and b) must be present, or neither if optional.
 * *which = 0 (a), 1 (b) or -1 (neither). */
pt_status pt__engine_one_of(pt_jobj *o, const char *a, const char *b, bool required, int *which)
{
    char path[PT_JSON_PATH_MAX];
    bool ha = pt__jobj_peek(o, a) != NULL, hb = pt__jobj_peek(o, b) != NULL;
    *which = ha ? 0 : (hb ? 1 : -1);
    if (ha && hb)
        return pt__error(PT_E_SCHEMA, "%s: give either %s or %s, not both", pt__json_path(path, o->path, b), a, b);
    if (!ha && !hb && required)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (or give %s)", pt__json_path(path, o->path, a), b);
    return PT_OK;
}

static pt_status read_map(pt_engine *e, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX], b1[32], b2[32], b3[32];
    double *v = NULL;
    size_t n = 0, nw = e->w.n;
    int which;
    pt_status s = pt__jaxis(o, "torque_nm", PT_GE(0.0), &v, &n);
    if (s == PT_OK) s = pt__axis_init(&e->t, v, n, pt__json_path(path, o->path, "torque_nm"));
    free(v);
    if (s != PT_OK) return s;
    size_t nt = e->t.n;
    s = pt__engine_one_of(o, "fuel_rate_g_s", "bsfc_g_kwh", true, &which);
    if (s != PT_OK) return s;
    if (which == 0) {
        s = pt__jmatrix(o, "fuel_rate_g_s", nw, "speed_rad_s", nt, "torque_nm", PT_GE(0.0), &e->fuel);
        if (s != PT_OK) return s;
        for (size_t i = 0; i < nw; ++i)
            for (size_t j = 0; j < nt; ++j)
                if (e->t.v[j] > 0.0 && !(e->fuel[i * nt + j] > 0.0))
                    return pt__error(PT_E_RANGE, "%s/%zu/%zu: expected a number > 0 (fuel at positive torque), got %s",
                                    pt__json_path(path, o->path, "fuel_rate_g_s"), i, j,
                                    pt__fmt_double(b1, e->fuel[i * nt + j]));
    } else {
        if (!(e->t.v[0] > 0.0))
            return pt__error(PT_E_RANGE, "%s/0: expected a number > 0 (BSFC is undefined at zero torque), got %s",
                            pt__json_path(path, o->path, "torque_nm"), pt__fmt_double(b1, e->t.v[0]));
        s = pt__jmatrix(o, "bsfc_g_kwh", nw, "speed_rad_s", nt, "torque_nm", PT_GT(0.0), &e->bsfc);
        if (s != PT_OK) return s;
        e->fuel = malloc(nw * nt * sizeof *e->fuel);
        if (!e->fuel) return pt__error(PT_E_NOMEM, "engine: out of memory");
        /* fuel rate = BSFC * T * w / 3.6e6 (eq. 3 and 4; ADVISOR's conversion) */
        for (size_t i = 0; i < nw; ++i)
            for (size_t j = 0; j < nt; ++j)
                e->fuel[i * nt + j] = e->bsfc[i * nt + j] * e->t.v[j] * e->w.v[i] / 3.6e6;
    }
    s = pt__jvec(o, "closed_throttle_torque_nm", nw, "speed_rad_s", PT_LE(0.0), &e->drag);
    if (s != PT_OK) return s;
    /* The full-load curve may exceed the grid's top torque a little (CI60). */
    double top = pt__axis_hi(&e->t) + pt__axis_hi(&e->t) / 10.0;
    for (size_t i = 0; i < nw; ++i)
        if (e->tmax[i] > top)
            return pt__error(PT_E_RANGE, "%s/%zu: expected a number <= %s (10 %% above the top of torque_nm), got %s",
                            pt__json_path(path, o->path, "max_torque_nm"), i, pt__fmt_double(b1, top),
                            pt__fmt_double(b2, e->tmax[i]));
    /* Physics: brake efficiency below 1 at every reachable node. */
    const char *fkey = e->bsfc ? "bsfc_g_kwh" : "fuel_rate_g_s";
    for (size_t i = 0; i < nw; ++i)
        for (size_t j = 0; j < nt; ++j) {
            double T = e->t.v[j];
            if (!(T > 0.0) || T > e->tmax[i]) continue;
            double eta = T * e->w.v[i] / (e->fuel[i * nt + j] * e->lhv_j_g);
            if (!(eta < 1.0))
                return pt__error(PT_E_RANGE,
                                "%s/%zu/%zu: brake efficiency %.3g >= 1 at %s rad/s, %s N*m (check the units and fuel_lhv_j_g %s)",
                                pt__json_path(path, o->path, fkey), i, j, eta, pt__fmt_double(b1, e->w.v[i]),
                                pt__fmt_double(b2, T), pt__fmt_double(b3, e->lhv_j_g));
        }
    return PT_OK;
}

static pt_status read_willans(pt_engine *e, pt_jobj *o)
{
    pt_engine_willans *p = &e->wl;
    int which;
    double x;
    pt_status s = pt__jnum(o, "e00", PT_IN_OC(0.0, 1.0), &p->e00);
    if (s == PT_OK) s = pt__jnum_opt(o, "e01_s_per_m", PT_ANY, 0.0, &p->e01);
    if (s == PT_OK) s = pt__jnum_opt(o, "e02_s2_per_m2", PT_ANY, 0.0, &p->e02);
    if (s == PT_OK) s = pt__jnum_opt(o, "e10_per_pa", PT_ANY, 0.0, &p->e10);
    if (s == PT_OK) s = pt__jnum_opt(o, "e11_s_per_m_pa", PT_ANY, 0.0, &p->e11);
    if (s == PT_OK) s = pt__jnum(o, "p_mloss0_pa", PT_GE(0.0), &p->pml0);
    if (s == PT_OK) s = pt__jnum_opt(o, "p_mloss2_pa_s2_per_m2", PT_ANY, 0.0, &p->pml2);
    if (s == PT_OK) s = pt__jint(o, "cylinders", 1, 32, &p->cylinders);
    if (s == PT_OK) s = pt__engine_one_of(o, "stroke_m", "bore_to_stroke", true, &which);
    if (s != PT_OK) return s;
    if (which == 0) {
        s = pt__jnum(o, "stroke_m", PT_IN_OC(0.0, 10.0), &p->stroke_m);
    } else {
        s = pt__jnum(o, "bore_to_stroke", PT_IN_OC(0.0, 10.0), &x);
        /* V_d = z * pi/4 * B^2 * S with B = r S  =>  S = (4 V_d / (z pi r^2))^(1/3) */
        if (s == PT_OK)
            p->stroke_m = cbrt(4.0 * e->displacement_m3 / ((double)p->cylinders * PT_PI * x * x));
    }
    return s;
}

/* Validation that needs the whole Willans model: e0 > 0 and p_mloss >= 0
 * over [stall, max speed]; the full-load curve within eq. 8's real roots. */
pt_status pt__engine_check_willans(const pt_engine *e, const char *opath)
{
    char path[PT_JSON_PATH_MAX], b1[32], b2[32];
    const pt_engine_willans *p = &e->wl;
    double c0 = p->k_cm * e->stall_w, c1 = p->k_cm * e->max_w;
    double cs[3] = {c0, c1, c0};
    if (p->e02 != 0.0) {
        double cv = -p->e01 / (2.0 * p->e02);
        if (cv > c0 && cv < c1) cs[2] = cv;
    }
    for (int k = 0; k < 3; ++k) {
        double e0 = p->e00 + cs[k] * (p->e01 + cs[k] * p->e02);
        if (!(e0 > 0.0))
            return pt__error(PT_E_RANGE, "%s: e0(c_m) = e00 + e01 c_m + e02 c_m^2 must be > 0 over the speed range; it is %s at %s rad/s",
                            pt__json_path(path, opath, "e00"), pt__fmt_double(b1, e0),
                            pt__fmt_double(b2, cs[k] / p->k_cm));
    }
    for (int k = 0; k < 2; ++k) {
        double pm = pt__willans_pmloss(p, cs[k]);
        if (!(pm >= 0.0))
            return pt__error(PT_E_RANGE, "%s: p_mloss(c_m) must be >= 0 over the speed range; it is %s Pa at %s rad/s",
                            pt__json_path(path, opath, "p_mloss2_pa_s2_per_m2"), pt__fmt_double(b1, pm),
                            pt__fmt_double(b2, cs[k] / p->k_cm));
    }
    /* full load: first the nodes, then 8 points inside every segment, within
     * [stall, max speed] */
    const int sub = 8;
    for (int pass = 0; pass < 2; ++pass)
        for (size_t i = 0; i < e->w.n; ++i) {
            if (pass == 1 && i + 1 == e->w.n) break;
            for (int k = pass; k < (pass ? sub : 1); ++k) {
                double w = e->w.v[i] + (pass ? (e->w.v[i + 1] - e->w.v[i]) * k / sub : 0.0);
                if (w < e->stall_w || w > e->max_w) continue;
                double T = pt__engine_tmax_at(e, w);
                int ok;
                (void)pt__willans_pma(p, p->k_cm * w, p->k_p * T, &ok);
                if (ok) continue;
                double cm = p->k_cm * w, e0 = p->e00 + cm * (p->e01 + cm * p->e02), e1 = p->e10 + p->e11 * cm;
                double tw = (e0 * e0 / (4.0 * e1) - pt__willans_pmloss(p, cm)) / p->k_p;
                char where[64] = "";
                if (pass) snprintf(where, sizeof where, " (between points %zu and %zu)", i, i + 1);
                return pt__error(PT_E_RANGE, "%s/%zu: full-load torque %s N*m at %s rad/s%s is above the Willans maximum %s N*m (eq. 8 has no real root)",
                                pt__json_path(path, opath, "max_torque_nm"), i, pt__fmt_double(b1, T),
                                pt__fmt_double(b2, w), where, pt__fmt_double((char[32]){0}, tw));
            }
        }
    return PT_OK;
}

pt_status pt__engine_read_displacement(pt_engine *e, pt_jobj *o, bool required)
{
    int which;
    double x;
    pt_status s = pt__engine_one_of(o, "displacement_l", "displacement_m3", required, &which);
    if (s == PT_OK && which == 0) {
        s = pt__jnum(o, "displacement_l", PT_IN_OC(0.0, 1e5), &x);
        e->displacement_m3 = x / 1000.0;
    } else if (s == PT_OK && which == 1) {
        s = pt__jnum(o, "displacement_m3", PT_IN_OC(0.0, 100.0), &e->displacement_m3);
    }
    return s;
}

/* Speed limits and the motoring fuel, common to every model; the defaults
 * are paper 001's (stall 500 rpm, minimum running 1000 rpm), the idle speed
 * `idle_default` (<= 0: the minimum running speed), the maximum speed the
 * last speed point. The idle speed may lie below the minimum running speed
 * (a warm engine idles at 600-800 rpm; the minimum running speed bounds the
 * optimal line and where the clutch engages, not the idle). */
static pt_status read_limits(pt_engine *e, pt_jobj *o, double idle_default)
{
    char path[PT_JSON_PATH_MAX], b1[32], b2[32];
    int motoring = 0;
    double wlast = pt__axis_hi(&e->w);
    pt_status s = pt__jnum_opt(o, "stall_speed_rad_s", PT_GT(0.0), pt__rpm_to_rad_s(500.0), &e->stall_w);
    if (s == PT_OK) s = pt__jnum_opt(o, "min_running_speed_rad_s", PT_GT(0.0), pt__rpm_to_rad_s(1000.0), &e->min_run_w);
    if (s == PT_OK) s = pt__jnum_opt(o, "max_speed_rad_s", PT_GT(0.0), wlast, &e->max_w);
    if (s == PT_OK)
        s = pt__jnum_opt(o, "idle_speed_rad_s", PT_GT(0.0), idle_default > 0.0 ? idle_default : e->min_run_w, &e->idle_w);
    if (s == PT_OK) s = pt__jenum_opt(o, "motoring_fuel", motoring_names, 2, 0, &motoring);
    if (s != PT_OK) return s;
    e->motoring_cut = motoring == 0;
    if (e->max_w > wlast)
        return pt__error(PT_E_RANGE, "%s: expected a number <= %s (the last speed_rad_s point), got %s",
                        pt__json_path(path, o->path, "max_speed_rad_s"), pt__fmt_double(b1, wlast),
                        pt__fmt_double(b2, e->max_w));
    if (!(e->min_run_w > e->stall_w))
        return pt__error(PT_E_RANGE, "%s: expected a number > %s (stall_speed_rad_s), got %s",
                        pt__json_path(path, o->path, "min_running_speed_rad_s"), pt__fmt_double(b1, e->stall_w),
                        pt__fmt_double(b2, e->min_run_w));
    if (!(e->min_run_w < e->max_w))
        return pt__error(PT_E_RANGE, "%s: expected a number < %s (max_speed_rad_s), got %s",
                        pt__json_path(path, o->path, "min_running_speed_rad_s"), pt__fmt_double(b1, e->max_w),
                        pt__fmt_double(b2, e->min_run_w));
    if (e->idle_w < e->stall_w || e->idle_w > e->max_w)
        return pt__error(PT_E_RANGE, "%s: expected a number in [%s, %s] (stall to maximum speed), got %s",
                        pt__json_path(path, o->path, "idle_speed_rad_s"), pt__fmt_double(b1, e->stall_w),
                        pt__fmt_double(b2, e->max_w), pt__fmt_double((char[32]){0}, e->idle_w));
    return PT_OK;
}

static pt_status build_engine(pt_engine *e, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    int model = 0;
    const char *name = "", *fuel = "";
    double *v = NULL, idle_default = 0.0;
    size_t n = 0;
    pt_status s = pt__jtype(o, "engine");
    if (s == PT_OK) s = pt__jenum(o, "model", model_names, 3, &model);
    if (s == PT_OK) s = pt__jstr_opt(o, "name", "", &name);
    if (s == PT_OK) s = pt__jstr_opt(o, "fuel", "", &fuel);
    if (s != PT_OK) return s;
    e->model = model == 2 ? PT_ENGINE_WILLANS : (pt_engine_model)model;
    e->name = dup_str(name);
    e->fuel_name = dup_str(fuel);
    if (!e->name || !e->fuel_name) return pt__error(PT_E_NOMEM, "engine: out of memory");
    if (model == 2) {
        s = pt__engine_generic_read(e, o, &idle_default);
    } else {
        s = pt__jnum(o, "fuel_lhv_j_g", PT_IN_OC(0.0, 2e5), &e->lhv_j_g);
        if (s == PT_OK) s = pt__jnum(o, "fuel_density_g_l", PT_IN_OC(0.0, 2e4), &e->density_g_l);
        if (s == PT_OK) s = pt__jnum(o, "inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), &e->inertia_kg_m2);
        if (s == PT_OK) s = pt__jnum_opt(o, "torque_time_constant_s", PT_GE(0.0), 0.0, &e->tau_s);
        if (s == PT_OK) s = pt__engine_read_displacement(e, o, model == PT_ENGINE_WILLANS);
        if (s == PT_OK) s = pt__jaxis(o, "speed_rad_s", PT_GT(0.0), &v, &n);
        if (s == PT_OK) s = pt__axis_init(&e->w, v, n, pt__json_path(path, o->path, "speed_rad_s"));
        free(v);
        if (s == PT_OK) s = pt__jvec(o, "max_torque_nm", e->w.n, "speed_rad_s", PT_GT(0.0), &e->tmax);
        if (s == PT_OK) s = model == PT_ENGINE_MAP ? read_map(e, o) : read_willans(e, o);
    }
    if (s == PT_OK) s = read_limits(e, o, idle_default);
    if (s != PT_OK) return s;
    if (e->model == PT_ENGINE_WILLANS) {
        e->wl.k_cm = e->wl.stroke_m / PT_PI;      /* eq. 7 */
        e->wl.k_p = 4.0 * PT_PI / e->displacement_m3; /* eq. 6, four-stroke */
        s = pt__engine_prepare(e);
        if (s == PT_OK) s = pt__engine_check_willans(e, o->path);
        if (s != PT_OK) return s;
    }
    return pt__engine_finish(e);
}

/* "scale": {"displacement_l" | "displacement_m3" | "power_w": X} applied
 * after construction (pt_engine_scale_displacement / _power), so that a
 * built-in can be resized by a merge patch. */
static pt_status build(void **out, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    pt_engine *e = calloc(1, sizeof *e);
    if (!e) return pt__error(PT_E_NOMEM, "engine: out of memory");
    *out = e;
    bool has_scale = false;
    pt_jobj sc;
    pt_status s = build_engine(e, o);
    if (s == PT_OK) s = pt__jobj_child(&sc, o, "scale", false, &has_scale);
    if (s != PT_OK || !has_scale) return s;
    double vl = 0.0, vd = 0.0, pw = 0.0;
    int which;
    s = pt__engine_one_of(&sc, "displacement_l", "displacement_m3", false, &which);
    if (s == PT_OK) s = pt__jnum_opt(&sc, "displacement_l", PT_IN_OC(0.0, 1e5), 0.0, &vl);
    if (s == PT_OK) s = pt__jnum_opt(&sc, "displacement_m3", PT_IN_OC(0.0, 100.0), vl / 1000.0, &vd);
    if (s == PT_OK) s = pt__jnum_opt(&sc, "power_w", PT_IN_OC(0.0, 1e9), 0.0, &pw);
    if (s == PT_OK) s = pt__jobj_finish(&sc);
    if (s == PT_OK && (vd > 0.0) == (pw > 0.0))
        s = pt__error(PT_E_SCHEMA, "%s: give one of displacement_l, displacement_m3 or power_w",
                     pt__json_path(path, o->path, "scale"));
    if (s != PT_OK) return s;
    pt_engine *c = NULL;
    s = vd > 0.0 ? pt_engine_scale_displacement(&c, e, vd) : pt_engine_scale_power(&c, e, pw);
    if (s != PT_OK) return s;
    pt__engine_destroy(e);
    *out = c;
    return PT_OK;
}

static const pt_component_kind engine_kind = {"engine", build, pt__engine_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(engine, engine_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(engine, engine_kind)

pt_status pt__engine_from_item(pt_engine **out, const cJSON *item, const char *path)
{
    return pt__component_from_item((void **)out, &engine_kind, item, path);
}

void pt__engine_summary(char *line, size_t cap, const pt_engine *e)
{
    size_t peak = 0;
    for (size_t i = 1; i < e->w.n; ++i) peak = e->tmax[i] > e->tmax[peak] ? i : peak;
    double w_lo = pt__axis_lo(&e->w), w_hi = pt__axis_hi(&e->w);
    int used = snprintf(line, cap,
                        "engine (%s) \"%s\": %.1f kW at %.0f rpm (%.4g rad/s), peak %.4g N·m at %.0f rpm, "
                        "%.0f-%.0f rpm (%.4g-%.4g rad/s)",
                        model_names[e->model], e->name, e->rated_power_w / 1000.0, pt__rad_s_to_rpm(e->rated_speed_w),
                        e->rated_speed_w, e->tmax[peak], pt__rad_s_to_rpm(e->w.v[peak]), pt__rad_s_to_rpm(w_lo),
                        pt__rad_s_to_rpm(w_hi), w_lo, w_hi);
    if (used < 0 || (size_t)used >= cap) return;
    if (e->model == PT_ENGINE_WILLANS) {
        double r = sqrt(4.0 * e->displacement_m3 / ((double)e->wl.cylinders * PT_PI * e->wl.stroke_m)) / e->wl.stroke_m;
        snprintf(line + used, cap - (size_t)used, ", %.3g L, %d cylinders, bore/stroke %.3g",
                 e->displacement_m3 * 1000.0, (int)e->wl.cylinders, r);
    } else if (e->displacement_m3 > 0.0) {
        snprintf(line + used, cap - (size_t)used, ", %.3g L", e->displacement_m3 * 1000.0);
    }
}

pt_status pt__engine_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_engine *e;
    pt_status s = pt__engine_from_item(&e, doc, "");
    if (s != PT_OK) return s;
    pt__engine_summary(line, cap, e);
    pt_engine_free(e);
    return PT_OK;
}

/* ---- JSON output -------------------------------------------------------- */

pt_status pt_engine_to_json(char *buf, size_t cap, size_t *needed, const pt_engine *e)
{
    if (needed) *needed = 0;
    if (!e) return pt__error(PT_E_INVALID_ARG, "pt_engine_to_json: engine is NULL");
    cJSON *r = cJSON_CreateObject();
    bool ok = r != NULL;
    ok = ok && pt__jw_str(r, "type", "engine");
    ok = ok && pt__jw_str(r, "model", model_names[e->model]);
    if (e->name[0]) ok = ok && pt__jw_str(r, "name", e->name);
    if (e->fuel_name[0]) ok = ok && pt__jw_str(r, "fuel", e->fuel_name);
    ok = ok && pt__jw_arr(r, "speed_rad_s", e->w.v, e->w.n);
    ok = ok && pt__jw_arr(r, "max_torque_nm", e->tmax, e->w.n);
    if (e->model == PT_ENGINE_MAP) {
        ok = ok && pt__jw_arr(r, "torque_nm", e->t.v, e->t.n);
        if (e->bsfc) ok = ok && pt__jw_matrix(r, "bsfc_g_kwh", e->bsfc, e->w.n, e->t.n);
        else ok = ok && pt__jw_matrix(r, "fuel_rate_g_s", e->fuel, e->w.n, e->t.n);
        ok = ok && pt__jw_arr(r, "closed_throttle_torque_nm", e->drag, e->w.n);
    } else {
        const pt_engine_willans *p = &e->wl;
        ok = ok && pt__jw_num(r, "e00", p->e00);
        ok = ok && pt__jw_num(r, "e01_s_per_m", p->e01);
        ok = ok && pt__jw_num(r, "e02_s2_per_m2", p->e02);
        ok = ok && pt__jw_num(r, "e10_per_pa", p->e10);
        ok = ok && pt__jw_num(r, "e11_s_per_m_pa", p->e11);
        ok = ok && pt__jw_num(r, "p_mloss0_pa", p->pml0);
        ok = ok && pt__jw_num(r, "p_mloss2_pa_s2_per_m2", p->pml2);
        ok = ok && pt__jw_int(r, "cylinders", p->cylinders);
        ok = ok && pt__jw_num(r, "stroke_m", p->stroke_m);
    }
    if (e->displacement_m3 > 0.0) ok = ok && pt__jw_num(r, "displacement_m3", e->displacement_m3);
    ok = ok && pt__jw_num(r, "fuel_lhv_j_g", e->lhv_j_g);
    ok = ok && pt__jw_num(r, "fuel_density_g_l", e->density_g_l);
    ok = ok && pt__jw_num(r, "inertia_kg_m2", e->inertia_kg_m2);
    ok = ok && pt__jw_num(r, "torque_time_constant_s", e->tau_s);
    ok = ok && pt__jw_num(r, "stall_speed_rad_s", e->stall_w);
    ok = ok && pt__jw_num(r, "min_running_speed_rad_s", e->min_run_w);
    ok = ok && pt__jw_num(r, "idle_speed_rad_s", e->idle_w);
    ok = ok && pt__jw_num(r, "max_speed_rad_s", e->max_w);
    ok = ok && pt__jw_str(r, "motoring_fuel", motoring_names[e->motoring_cut ? 0 : 1]);
    return pt__json_emit(r, ok, buf, cap, needed);
}

/* ---- properties --------------------------------------------------------- */

#define NEED_ENGINE(e, fn) \
    if (!(e)) return pt__error(PT_E_INVALID_ARG, fn ": engine is NULL")

pt_status pt_engine_get_model(pt_engine_model *out_model, const pt_engine *e)
{
    NEED_ENGINE(e, "pt_engine_get_model");
    if (!out_model) return pt__error(PT_E_INVALID_ARG, "pt_engine_get_model: out_model is NULL");
    *out_model = e->model;
    return PT_OK;
}

pt_status pt_engine_rated_power(double *out_power_w, double *out_speed_rad_s, const pt_engine *e)
{
    NEED_ENGINE(e, "pt_engine_rated_power");
    if (out_power_w) *out_power_w = e->rated_power_w;
    if (out_speed_rad_s) *out_speed_rad_s = e->rated_speed_w;
    return PT_OK;
}

pt_status pt_engine_speed_limits(double *out_stall, double *out_min_running, double *out_idle, double *out_max,
                                 const pt_engine *e)
{
    NEED_ENGINE(e, "pt_engine_speed_limits");
    if (out_stall) *out_stall = e->stall_w;
    if (out_min_running) *out_min_running = e->min_run_w;
    if (out_idle) *out_idle = e->idle_w;
    if (out_max) *out_max = e->max_w;
    return PT_OK;
}

pt_status pt_engine_properties(double *out_inertia_kg_m2, double *out_tau_s, double *out_lhv_j_g,
                               double *out_density_g_l, double *out_displacement_m3, const pt_engine *e)
{
    NEED_ENGINE(e, "pt_engine_properties");
    if (out_inertia_kg_m2) *out_inertia_kg_m2 = e->inertia_kg_m2;
    if (out_tau_s) *out_tau_s = e->tau_s;
    if (out_lhv_j_g) *out_lhv_j_g = e->lhv_j_g;
    if (out_density_g_l) *out_density_g_l = e->density_g_l;
    if (out_displacement_m3) *out_displacement_m3 = e->displacement_m3;
    return PT_OK;
}

pt_status pt_engine_willans_parameters(double *out_params, double *out_stroke_m, double *out_bore_to_stroke,
                                       int32_t *out_cylinders, const pt_engine *e)
{
    NEED_ENGINE(e, "pt_engine_willans_parameters");
    if (!out_params) return pt__error(PT_E_INVALID_ARG, "pt_engine_willans_parameters: out_params is NULL");
    if (e->model != PT_ENGINE_WILLANS)
        return pt__error(PT_E_UNSUPPORTED, "pt_engine_willans_parameters: engine \"%s\" is a map engine", e->name);
    const pt_engine_willans *p = &e->wl;
    const double v[7] = {p->e00, p->e01, p->e02, p->e10, p->e11, p->pml0, p->pml2};
    memcpy(out_params, v, sizeof v);
    if (out_stroke_m) *out_stroke_m = p->stroke_m;
    if (out_bore_to_stroke)
        *out_bore_to_stroke = sqrt(4.0 * e->displacement_m3 / ((double)p->cylinders * PT_PI * p->stroke_m)) / p->stroke_m;
    if (out_cylinders) *out_cylinders = p->cylinders;
    return PT_OK;
}

/* ---- point queries ------------------------------------------------------ */

enum { OK_POINT = 0, W_NAN, W_LOW, W_HIGH, T_NAN, T_HIGH, T_LOW };

static int check_speed(const pt_engine *e, double w)
{
    if (!isfinite(w)) return W_NAN;
    if (w < e->stall_w) return W_LOW;
    if (w > e->max_w) return W_HIGH;
    return OK_POINT;
}

pt_status pt__engine_check_point(const pt_engine *e, double w, double T, double *limit, int *which)
{
    int k = check_speed(e, w);
    double lim = 0.0;
    if (k == W_LOW) lim = e->stall_w;
    else if (k == W_HIGH) lim = e->max_w;
    else if (k == OK_POINT) {
        if (!isfinite(T)) k = T_NAN;
        else if (T > (lim = pt__engine_tmax_at(e, w)) * (1.0 + PT_ENGINE_TMAX_RTOL)) k = T_HIGH;
        else if (T < (lim = pt__engine_drag_at(e, w))) k = T_LOW;
    }
    if (limit) *limit = lim;
    if (which) *which = k;
    if (k == OK_POINT) return PT_OK;
    return k == T_HIGH || k == T_LOW ? PT_E_INFEASIBLE : PT_E_RANGE;
}

/* Message for point failure `k`; idx is SIZE_MAX for a single query. */
static pt_status point_error(int k, double w, double T, double lim, size_t idx, size_t bad, size_t n)
{
    char pre[96] = "", post[96] = "", b1[32], b2[32], b3[32];
    if (idx != SIZE_MAX) {
        snprintf(pre, sizeof pre, "point %zu: ", idx);
        snprintf(post, sizeof post, " (%zu of %zu points outside the operating envelope)", bad, n);
    }
    pt__fmt_double(b1, w);
    pt__fmt_double(b2, T);
    pt__fmt_double(b3, lim);
    switch (k) {
    case W_NAN: return pt__error(PT_E_RANGE, "engine: %sspeed %s rad/s is not finite%s", pre, b1, post);
    case W_LOW:
        return pt__error(PT_E_RANGE, "engine: %sspeed %s rad/s is below the stall speed %s rad/s (the engine stops)%s",
                        pre, b1, b3, post);
    case W_HIGH:
        return pt__error(PT_E_RANGE, "engine: %sspeed %s rad/s is above the maximum speed %s rad/s%s", pre, b1, b3, post);
    case T_NAN: return pt__error(PT_E_RANGE, "engine: %storque %s N*m is not finite%s", pre, b2, post);
    case T_HIGH:
        return pt__error(PT_E_INFEASIBLE, "engine: %storque %s N*m is above the full-load torque %s N*m at %s rad/s%s",
                        pre, b2, b3, b1, post);
    default:
        return pt__error(PT_E_INFEASIBLE,
                        "engine: %storque %s N*m is below the closed-throttle torque %s N*m at %s rad/s%s", pre, b2, b3,
                        b1, post);
    }
}

/* The nearest point of the envelope (for outputs of refused points). */
static void nearest(const pt_engine *e, double *w, double *T)
{
    double x = isfinite(*w) ? pt__clamp(*w, e->stall_w, e->max_w) : e->stall_w;
    double y = isfinite(*T) ? *T : 0.0;
    double hi = pt__engine_tmax_at(e, x), lo = pt__engine_drag_at(e, x);
    *w = x;
    *T = pt__clamp(y, lo, hi);
}

enum { Q_FUEL, Q_BSFC, Q_EFF, Q_TMAX, Q_DRAG };

static double from_fuel(const pt_engine *e, int q, double w, double T, double f)
{
    double P = T * w; /* eq. 3 */
    if (q == Q_BSFC) return P > 0.0 ? 3.6e6 * f / P : 0.0;     /* eq. 4, g/kWh */
    if (q == Q_EFF) return P > 0.0 && f > 0.0 ? P / (f * e->lhv_j_g) : 0.0; /* eq. 5, general form */
    return f;
}

static pt_status query1(double *out, const pt_engine *e, double w, double T, int q, const char *fn)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: output is NULL", fn);
    *out = 0.0;
    if (!e) return pt__error(PT_E_INVALID_ARG, "%s: engine is NULL", fn);
    double lim;
    int k;
    pt_status s;
    if (q == Q_TMAX || q == Q_DRAG) {
        k = check_speed(e, w);
        double x = isfinite(w) ? pt__clamp(w, e->stall_w, e->max_w) : e->stall_w;
        *out = q == Q_TMAX ? pt__engine_tmax_at(e, x) : pt__engine_drag_at(e, x);
        if (k == OK_POINT) return PT_OK;
        return point_error(k, w, T, k == W_LOW ? e->stall_w : e->max_w, SIZE_MAX, 0, 0);
    }
    s = pt__engine_check_point(e, w, T, &lim, &k);
    double x = w, y = T;
    if (s != PT_OK) nearest(e, &x, &y);
    *out = from_fuel(e, q, x, y, pt__engine_fuel_raw(e, x, y));
    if (s != PT_OK) return point_error(k, w, T, lim, SIZE_MAX, 0, 0);
    if (q == Q_BSFC && !(T > 0.0)) {
        char b[32];
        return pt__error(PT_E_RANGE, "engine: BSFC is undefined at torque %s N*m (no brake power)", pt__fmt_double(b, T));
    }
    return PT_OK;
}

pt_status pt_engine_max_torque(double *out, const pt_engine *e, double w)
{
    return query1(out, e, w, 0.0, Q_TMAX, "pt_engine_max_torque");
}
pt_status pt_engine_drag_torque(double *out, const pt_engine *e, double w)
{
    return query1(out, e, w, 0.0, Q_DRAG, "pt_engine_drag_torque");
}
pt_status pt_engine_fuel_rate(double *out, const pt_engine *e, double w, double T)
{
    return query1(out, e, w, T, Q_FUEL, "pt_engine_fuel_rate");
}
pt_status pt_engine_bsfc(double *out, const pt_engine *e, double w, double T)
{
    return query1(out, e, w, T, Q_BSFC, "pt_engine_bsfc");
}
pt_status pt_engine_efficiency(double *out, const pt_engine *e, double w, double T)
{
    return query1(out, e, w, T, Q_EFF, "pt_engine_efficiency");
}

/* ---- array queries (the fast path) -------------------------------------- */

/* out is restrict: its stores cannot change the engine, so the compiler keeps
 * the engine's fields in registers across the loop. */
static pt_status query_array(double *restrict out, const pt_engine *e, const double *W, const double *T, size_t n,
                             int q, const char *fn)
{
    if (!e) return pt__error(PT_E_INVALID_ARG, "%s: engine is NULL", fn);
    if (n == 0) return PT_OK;
    if (!out || !W || (!T && q != Q_TMAX && q != Q_DRAG))
        return pt__error(PT_E_INVALID_ARG, "%s: NULL array", fn);
    size_t bad = 0, first = 0;
    if (q == Q_FUEL) {
        /* the envelope check and the fuel in one call-free loop per model;
         * refused points, rare, are found again by the same test and
         * evaluated at the nearest envelope point afterwards */
        if (e->model == PT_ENGINE_MAP)
            for (size_t k = 0; k < n; ++k) bad += (size_t)pt__engine_map_fuel_point(e, W[k], T[k], &out[k]);
        else
            for (size_t k = 0; k < n; ++k) bad += (size_t)pt__engine_willans_fuel_point(e, W[k], T[k], &out[k]);
        for (size_t k = 0, left = bad; left > 0; ++k) {
            double x = W[k], y = T[k];
            if (!pt__engine_fuel_point(e, x, y, &out[k])) continue;
            if (left-- == bad) first = k;
            nearest(e, &x, &y);
            out[k] = pt__engine_fuel_raw(e, x, y);
        }
    } else {
        for (size_t k = 0; k < n; ++k) {
            double x = W[k], y = T ? T[k] : 0.0;
            int bk;
            if (q == Q_TMAX || q == Q_DRAG) {
                bk = check_speed(e, x);
                if (bk) x = isfinite(x) ? pt__clamp(x, e->stall_w, e->max_w) : e->stall_w;
                out[k] = q == Q_TMAX ? pt__engine_tmax_at(e, x) : pt__engine_drag_at(e, x);
            } else {
                bk = pt__engine_check_point(e, x, y, NULL, NULL) != PT_OK;
                if (bk) nearest(e, &x, &y);
                out[k] = from_fuel(e, q, x, y, pt__engine_fuel_raw(e, x, y));
                if (!bk && q == Q_BSFC && !(y > 0.0)) bk = 1;
            }
            if (bk && !bad++) first = k;
        }
    }
    if (!bad) return PT_OK;
    double w = W[first], tq = T ? T[first] : 0.0, lim = 0.0;
    int k;
    if (q == Q_TMAX || q == Q_DRAG) {
        k = check_speed(e, w);
        lim = k == W_LOW ? e->stall_w : e->max_w;
    } else if (pt__engine_check_point(e, w, tq, &lim, &k) == PT_OK) {
        char b[32];
        return pt__error(PT_E_RANGE, "engine: point %zu: BSFC is undefined at torque %s N*m (no brake power) (%zu of %zu points)",
                        first, pt__fmt_double(b, tq), bad, n);
    }
    return point_error(k, w, tq, lim, first, bad, n);
}

pt_status pt_engine_max_torque_array(double *out, const pt_engine *e, const double *w, size_t n)
{
    return query_array(out, e, w, NULL, n, Q_TMAX, "pt_engine_max_torque_array");
}
pt_status pt_engine_drag_torque_array(double *out, const pt_engine *e, const double *w, size_t n)
{
    return query_array(out, e, w, NULL, n, Q_DRAG, "pt_engine_drag_torque_array");
}
pt_status pt_engine_fuel_rate_array(double *out, const pt_engine *e, const double *w, const double *T, size_t n)
{
    return query_array(out, e, w, T, n, Q_FUEL, "pt_engine_fuel_rate_array");
}
pt_status pt_engine_bsfc_array(double *out, const pt_engine *e, const double *w, const double *T, size_t n)
{
    return query_array(out, e, w, T, n, Q_BSFC, "pt_engine_bsfc_array");
}
pt_status pt_engine_efficiency_array(double *out, const pt_engine *e, const double *w, const double *T, size_t n)
{
    return query_array(out, e, w, T, n, Q_EFF, "pt_engine_efficiency_array");
}

/* ---- torque lag --------------------------------------------------------- */

pt_status pt_engine_torque_response(double *out, const pt_engine *e, double torque, double command, double dt)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_engine_torque_response: out_torque_nm is NULL");
    *out = 0.0;
    NEED_ENGINE(e, "pt_engine_torque_response");
    char b[32];
    if (!isfinite(torque) || !isfinite(command))
        return pt__error(PT_E_RANGE, "engine: torque %s N*m / command %s N*m is not finite", pt__fmt_double(b, torque),
                        pt__fmt_double((char[32]){0}, command));
    if (!(dt >= 0.0) || !isfinite(dt))
        return pt__error(PT_E_RANGE, "engine: time step %s s: expected a finite number >= 0", pt__fmt_double(b, dt));
    /* first-order lag tau dT/dt = T_cmd - T, exact for a constant command */
    *out = e->tau_s > 0.0 ? command + (torque - command) * exp(-dt / e->tau_s) : command;
    return PT_OK;
}

/* ---- plausibility --------------------------------------------------------- */

/* Road and racing engines stay below 1500 rad/s (14 300 rpm; Formula 1:
 * 15 000 rpm); a top speed below 100 rad/s (955 rpm) is none of the
 * vehicle engines' either. */
#define ENGINE_SPEED_MAX_RAD_S 1500.0
#define ENGINE_SPEED_MIN_RAD_S 100.0
/* Specific power: slow diesels reach 10 kW/L (paper 002's 21 L: 11 kW/L),
 * the highest-output road engines 200 kW/L. */
#define ENGINE_KW_PER_L_MIN 3.0
#define ENGINE_KW_PER_L_MAX 300.0
/* Peak torque: vehicle engines have 20 N*m (small motorcycles) to 6000 N*m
 * (heavy trucks, tanks). */
#define ENGINE_TORQUE_MIN_NM 5.0
#define ENGINE_TORQUE_MAX_NM 20000.0

static double engine_peak_torque(const pt_engine *e)
{
    double t = 0.0;
    for (size_t i = 0; i < e->w.n; ++i) t = e->tmax[i] > t ? e->tmax[i] : t;
    return t;
}

void pt__engine_plausibility(const void *obj, const cJSON *node, const char *path)
{
    const pt_engine *e = obj;
    char p[PT_JSON_PATH_MAX];
    double w_hi = pt__axis_hi(&e->w);
    /* one cause per engine: a wrong speed unit also skews power per litre */
    if (w_hi > ENGINE_SPEED_MAX_RAD_S) {
        pt__warn(pt__json_path(p, path, "speed_rad_s"), "up to %.6g rad/s (%.0f rpm): rpm given as rad/s?", w_hi,
                pt__rad_s_to_rpm(w_hi));
        return;
    }
    if (w_hi < ENGINE_SPEED_MIN_RAD_S) {
        pt__warn(pt__json_path(p, path, "speed_rad_s"), "only up to %.6g rad/s (%.0f rpm): rev/s or 1000 rpm given as rad/s?",
                w_hi, pt__rad_s_to_rpm(w_hi));
        return;
    }
    double t_peak = engine_peak_torque(e);
    if (t_peak > ENGINE_TORQUE_MAX_NM || t_peak < ENGINE_TORQUE_MIN_NM) {
        pt__warn(pt__json_path(p, path, "max_torque_nm"), "peak torque %.6g N*m: %s", t_peak,
                t_peak > ENGINE_TORQUE_MAX_NM ? "N*cm or N*dm given as N*m?" : "kN*m given as N*m?");
        return;
    }
    if (e->displacement_m3 > 0.0) {
        double kw_per_l = e->rated_power_w / 1000.0 / (e->displacement_m3 * 1000.0);
        const char *key = cJSON_GetObjectItemCaseSensitive(node, "displacement_m3") ? "displacement_m3" : "displacement_l";
        if (kw_per_l > ENGINE_KW_PER_L_MAX)
            pt__warn(pt__json_path(p, path, key), "%.4g kW per litre (%.4g kW from %.4g L): %s?", kw_per_l,
                    e->rated_power_w / 1000.0, e->displacement_m3 * 1000.0,
                    strcmp(key, "displacement_l") == 0 ? "m^3 given as L" : "the displacement in the wrong unit");
        else if (kw_per_l < ENGINE_KW_PER_L_MIN)
            pt__warn(pt__json_path(p, path, key), "%.4g kW per litre (%.4g kW from %.4g L): %s?", kw_per_l,
                    e->rated_power_w / 1000.0, e->displacement_m3 * 1000.0,
                    strcmp(key, "displacement_l") == 0 ? "cm^3 given as L" : "L given as m^3");
    }
}

double pt__engine_lhv_j_g(const pt_engine *e) { return e->lhv_j_g; }
double pt__engine_density_g_l(const pt_engine *e) { return e->density_g_l; }
const char *pt__engine_fuel_name(const pt_engine *e) { return e->fuel_name; }
double pt__engine_rated_power_w_(const pt_engine *e) { return e->rated_power_w; }
double pt__engine_displacement_m3_(const pt_engine *e) { return e->displacement_m3; }
bool pt__engine_is_willans(const pt_engine *e) { return e->model == PT_ENGINE_WILLANS; }
double pt__engine_stall_speed_(const pt_engine *e) { return e->stall_w; }
double pt__engine_idle_speed_(const pt_engine *e) { return e->idle_w; }
double pt__engine_max_speed_(const pt_engine *e) { return e->max_w; }
double pt__engine_inertia_(const pt_engine *e) { return e->inertia_kg_m2; }
double pt__engine_peak_torque_(const pt_engine *e)
{
    double t = 0.0;
    for (size_t k = 0; k < e->w.n; ++k)
        if (e->tmax[k] > t) t = e->tmax[k];
    return t;
}
double pt__engine_full_load_(const pt_engine *e, double w) { return pt__engine_tmax_at(e, w); }
double pt__engine_drag_(const pt_engine *e, double w) { return pt__engine_drag_at(e, w); }
double pt__engine_fuel_rate_(const pt_engine *e, double w, double T) { return pt__engine_fuel_raw(e, w, T); }
double pt__engine_line_speed_(const pt_engine *e, double pe) { return pt__engine_line_speed(e, pe); }
