/* Stepped gearbox with final drive (powertrain/gearbox.h).
 *
 * Kinematics: w_in = i * w_out with i = ratio[g] * final_drive (paper 002
 * eq. 20, w_e = w_c * i_gb; paper 000 Table 1: i_1, i_2 and i_0).
 * Torque: T_in = T_out / (i * eta) when the input drives, T_out * eta_rev / i
 * when the output drives (paper 001 eq. 1: eta_t N_t T_t and eta_d N_d T_d in
 * the driving direction; the reverse direction applies the efficiency so that
 * the loss stays positive, as in Guzzella & Sciarretta, Vehicle Propulsion
 * Systems, 3rd ed., sec. 3.3.2). */
#include "components/gearbox.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/plausibility.h"
#include "components/summary.h"
#include "core/error.h"
#include "core/json.h"
#include "core/units.h"
#include "core/warning.h"

static const char *const shift_speed_names[] = {"input", "output"};

static void gearbox_destroy(void *p)
{
    pt_gearbox *g = p;
    if (!g) return;
    pt__axis_free(&g->load);
    free(g->up_given);
    free(g->down_given);
    free(g->up_out);
    free(g->down_out);
    free(g);
}

static bool all_equal(const double *v, int32_t n)
{
    for (int32_t k = 1; k < n; ++k)
        if (v[k] != v[0]) return false;
    return true;
}

/* o[key] as one number in r for every gear, or an array of n numbers in r.
 * Missing: every gear gets dflt. */
static pt_status per_gear(pt_jobj *o, const char *key, int32_t n, pt_range r, double dflt, bool *present,
                          double *out)
{
    char path[PT_JSON_PATH_MAX], want[64];
    const cJSON *item = pt__jobj_take(o, key);
    pt__json_path(path, o->path, key);
    if (present) *present = item != NULL;
    if (!item) {
        for (int32_t k = 0; k < n; ++k) out[k] = dflt;
        return PT_OK;
    }
    if (cJSON_IsNumber(item)) {
        double x;
        pt_status s = pt__jitem_num(item, path, r, &x);
        if (s != PT_OK) return s;
        for (int32_t k = 0; k < n; ++k) out[k] = x;
        return PT_OK;
    }
    if (!cJSON_IsArray(item))
        return pt__error(PT_E_SCHEMA, "%s: expected %s or an array of %d (one per gear), got %s", path,
                        pt__range_text(want, r), (int)n, pt__json_kind(item));
    if (cJSON_GetArraySize(item) != n)
        return pt__error(PT_E_SCHEMA, "%s: expected %d numbers (one per gear), got %d", path, (int)n,
                        cJSON_GetArraySize(item));
    double *v;
    size_t got;
    pt_status s = pt__jarr_item(item, path, r, (size_t)n, (size_t)n, &v, &got);
    if (s != PT_OK) return s;
    memcpy(out, v, (size_t)n * sizeof *v);
    free(v);
    return PT_OK;
}

static pt_status read_shift_map(pt_gearbox *g, pt_jobj *o)
{
    pt_jobj m;
    bool present;
    char a[32], b[32], c[32], path[PT_JSON_PATH_MAX];
    pt_status s = pt__jobj_child(&m, o, "shift_map", false, &present);
    if (s != PT_OK || !present) return s;
    if (g->n < 2) return pt__error(PT_E_SCHEMA, "%s: a gearbox with 1 gear has no shifts", m.path);
    int speed = PT_SHIFT_INPUT_SPEED;
    double *load = NULL;
    size_t nl = 0, rows = (size_t)g->n - 1;
    s = pt__jenum(&m, "speed", shift_speed_names, 2, &speed);
    if (s == PT_OK) s = pt__jaxis(&m, "load", PT_IN(0.0, 1.0), &load, &nl);
    if (s == PT_OK) s = pt__jmatrix(&m, "upshift_rad_s", rows, "gear change", nl, "load", PT_GE(0.0), &g->up_given);
    if (s == PT_OK)
        s = pt__jmatrix(&m, "downshift_rad_s", rows, "gear change", nl, "load", PT_GE(0.0), &g->down_given);
    if (s == PT_OK) s = pt__jobj_finish(&m);
    if (s == PT_OK) s = pt__axis_init(&g->load, load, nl, m.path);
    free(load);
    if (s != PT_OK) return s;
    g->shift_speed = speed;
    g->up_out = malloc(rows * nl * sizeof *g->up_out);
    g->down_out = malloc(rows * nl * sizeof *g->down_out);
    if (!g->up_out || !g->down_out) return pt__error(PT_E_NOMEM, "%s: out of memory", m.path);
    for (size_t r = 0; r < rows; ++r)
        for (size_t j = 0; j < nl; ++j) {
            size_t k = r * nl + j;
            double u = g->up_given[k], d = g->down_given[k];
            /* lines drawn in input speed: the upshift line of gear r+1 is
             * read in gear r+1, the downshift line of gear r+2 in gear r+2 */
            g->up_out[k] = speed == PT_SHIFT_OUTPUT_SPEED ? u : u / g->total[r];
            g->down_out[k] = speed == PT_SHIFT_OUTPUT_SPEED ? d : d / g->total[r + 1];
            /* hysteresis: no hunting at constant speed and load */
            if (!(g->down_out[k] < g->up_out[k])) {
                double lim = speed == PT_SHIFT_OUTPUT_SPEED ? u : u * g->total[r + 1] / g->total[r];
                snprintf(path, sizeof path, "%s/downshift_rad_s/%zu/%zu", m.path, r, j);
                return pt__error(PT_E_RANGE,
                                "%s: expected a number < %s (the downshift %zu->%zu must lie below the upshift "
                                "%zu->%zu at load %s), got %s",
                                path, pt__fmt_double(a, lim), r + 2, r + 1, r + 1, r + 2,
                                pt__fmt_double(b, g->load.v[j]), pt__fmt_double(c, d));
            }
        }
    g->has_shift = true;
    return PT_OK;
}

/* "cvt": {"min_input_speed_rad_s"}: the ratios' span is its range, its
 * losses one set for every ratio. */
static pt_status read_cvt(pt_gearbox *g, pt_jobj *o)
{
    pt_jobj m;
    bool present;
    char path[PT_JSON_PATH_MAX];
    pt_status s = pt__jobj_child(&m, o, "cvt", false, &present);
    if (s != PT_OK || !present) return s;
    if (g->n < 2)
        return pt__error(PT_E_SCHEMA, "%s: a CVT needs at least 2 ratios (its range: the first and the last)", m.path);
    s = pt__jnum_opt(&m, "min_input_speed_rad_s", PT_IN(0.0, 1e4), 0.0, &g->cvt_min_w);
    if (s == PT_OK) s = pt__jobj_finish(&m);
    if (s != PT_OK) return s;
    static const char *const same[] = {"efficiency", "efficiency_reverse", "inertia_kg_m2", "drag_torque_nm",
                                       "drag_torque_nm_per_rad_s"};
    const double *v[] = {g->eff, g->eff_rev, g->inertia, g->drag0, g->drag1};
    for (size_t k = 0; k < sizeof v / sizeof v[0]; ++k)
        if (!all_equal(v[k], g->n))
            return pt__error(PT_E_SCHEMA, "%s: expected one number (a CVT has one set of losses for every ratio)",
                            pt__json_path(path, o->path, same[k]));
    g->has_cvt = true;
    g->cvt_lo = g->total[g->n - 1];
    g->cvt_hi = g->total[0];
    return PT_OK;
}

static pt_status gearbox_build(void **out, pt_jobj *o)
{
    pt_gearbox *g = calloc(1, sizeof *g);
    if (!g) return pt__error(PT_E_NOMEM, "gearbox: out of memory");
    *out = g;
    char path[PT_JSON_PATH_MAX], ipath[PT_JSON_PATH_MAX], a[32], b[32];
    double *ratios = NULL;
    size_t n = 0;
    pt_status s = pt__jtype(o, "gearbox");
    if (s == PT_OK) s = pt__jarr(o, "ratios", PT_IN_OC(0.0, PT_RATIO_MAX), 1, PT_GEARBOX_MAX_GEARS, &ratios, &n);
    if (s != PT_OK) return s;
    g->n = (int32_t)n;
    memcpy(g->ratio, ratios, n * sizeof *ratios);
    free(ratios);
    for (size_t k = 1; k < n; ++k)
        if (!(g->ratio[k] < g->ratio[k - 1])) {
            pt__json_path_index(ipath, pt__json_path(path, o->path, "ratios"), k);
            return pt__error(PT_E_RANGE, "%s: expected a number < %s (ratios from 1st gear must be strictly "
                            "decreasing), got %s", ipath, pt__fmt_double(a, g->ratio[k - 1]),
                            pt__fmt_double(b, g->ratio[k]));
        }
    bool rev_present;
    s = pt__jnum_opt(o, "final_drive_ratio", PT_IN_OC(0.0, PT_RATIO_MAX), 1.0, &g->final_drive);
    if (s == PT_OK) s = pt__jnum_opt(o, "final_drive_efficiency", PT_IN_OC(0.0, 1.0), 1.0, &g->final_eff);
    if (s == PT_OK) s = per_gear(o, "efficiency", g->n, PT_IN_OC(0.0, 1.0), 1.0, NULL, g->eff);
    if (s == PT_OK) s = per_gear(o, "efficiency_reverse", g->n, PT_IN_OC(0.0, 1.0), 1.0, &rev_present, g->eff_rev);
    if (s == PT_OK) s = per_gear(o, "inertia_kg_m2", g->n, PT_IN(0.0, PT_INERTIA_MAX), 0.0, NULL, g->inertia);
    if (s == PT_OK) s = per_gear(o, "drag_torque_nm", g->n, PT_IN(0.0, 1e4), 0.0, NULL, g->drag0);
    if (s == PT_OK) s = per_gear(o, "drag_torque_nm_per_rad_s", g->n, PT_IN(0.0, 1e3), 0.0, NULL, g->drag1);
    if (s == PT_OK) s = pt__tc_read(&g->tc, o, g->n, &g->has_tc);
    if (s != PT_OK) return s;
    for (int32_t k = 0; k < g->n; ++k) {
        if (!rev_present) g->eff_rev[k] = g->eff[k];
        g->total[k] = g->ratio[k] * g->final_drive;
        g->eta_fwd[k] = g->eff[k] * g->final_eff;
        g->eta_rev[k] = g->eff_rev[k] * g->final_eff;
        if (g->drag0[k] != 0.0 || g->drag1[k] != 0.0) g->has_drag = true;
    }
    s = read_cvt(g, o);
    return s == PT_OK ? read_shift_map(g, o) : s;
}

const pt_component_kind pt__gearbox_kind = {"gearbox", gearbox_build, gearbox_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(gearbox, pt__gearbox_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(gearbox, pt__gearbox_kind)

void pt_gearbox_free(pt_gearbox *gearbox) { gearbox_destroy(gearbox); }

static bool write_per_gear(cJSON *obj, const char *key, const double *v, int32_t n)
{
    return all_equal(v, n) ? pt__jw_num(obj, key, v[0]) : pt__jw_arr(obj, key, v, (size_t)n);
}

pt_status pt_gearbox_to_json(char *buf, size_t cap, size_t *needed, const pt_gearbox *g)
{
    if (needed) *needed = 0;
    if (!g) return pt__error(PT_E_INVALID_ARG, "gearbox: gearbox is NULL");
    cJSON *root = cJSON_CreateObject();
    bool ok = root != NULL;
    ok = ok && pt__jw_str(root, "type", "gearbox");
    ok = ok && pt__jw_arr(root, "ratios", g->ratio, (size_t)g->n);
    ok = ok && pt__jw_num(root, "final_drive_ratio", g->final_drive);
    ok = ok && pt__jw_num(root, "final_drive_efficiency", g->final_eff);
    ok = ok && write_per_gear(root, "efficiency", g->eff, g->n);
    if (memcmp(g->eff, g->eff_rev, (size_t)g->n * sizeof g->eff[0]) != 0)
        ok = ok && write_per_gear(root, "efficiency_reverse", g->eff_rev, g->n);
    ok = ok && write_per_gear(root, "inertia_kg_m2", g->inertia, g->n);
    if (g->has_drag) {
        ok = ok && write_per_gear(root, "drag_torque_nm", g->drag0, g->n);
        ok = ok && write_per_gear(root, "drag_torque_nm_per_rad_s", g->drag1, g->n);
    }
    if (g->has_tc) ok = ok && pt__tc_write(root, &g->tc);
    if (g->has_cvt) {
        cJSON *m = cJSON_AddObjectToObject(root, "cvt");
        ok = ok && m && pt__jw_num(m, "min_input_speed_rad_s", g->cvt_min_w);
    }
    if (ok && g->has_shift) {
        cJSON *m = cJSON_AddObjectToObject(root, "shift_map");
        size_t rows = (size_t)g->n - 1, nl = g->load.n;
        ok = m != NULL;
        ok = ok && pt__jw_str(m, "speed", shift_speed_names[g->shift_speed]);
        ok = ok && pt__jw_arr(m, "load", g->load.v, nl);
        ok = ok && pt__jw_matrix(m, "upshift_rad_s", g->up_given, rows, nl);
        ok = ok && pt__jw_matrix(m, "downshift_rad_s", g->down_given, rows, nl);
    }
    return pt__json_emit(root, ok, buf, cap, needed);
}

int32_t pt_gearbox_gear_count(const pt_gearbox *g) { return g ? g->n : 0; }

static pt_status check_gear(const pt_gearbox *g, int32_t gear)
{
    if (gear < 1 || gear > g->n)
        return pt__error(PT_E_RANGE, "gearbox: gear %d does not exist (gears 1 to %d)", (int)gear, (int)g->n);
    return PT_OK;
}

pt_status pt_gearbox_ratio(double *out_ratio, const pt_gearbox *g, int32_t gear)
{
    if (!out_ratio || !g) return pt__error(PT_E_INVALID_ARG, "pt_gearbox_ratio: NULL argument");
    *out_ratio = 0.0;
    pt_status s = check_gear(g, gear);
    if (s == PT_OK) *out_ratio = g->total[gear - 1];
    return s;
}

pt_status pt_gearbox_efficiency(double *out_forward, double *out_reverse, const pt_gearbox *g, int32_t gear)
{
    if (!out_forward || !out_reverse || !g)
        return pt__error(PT_E_INVALID_ARG, "pt_gearbox_efficiency: NULL argument");
    *out_forward = *out_reverse = 0.0;
    pt_status s = check_gear(g, gear);
    if (s != PT_OK) return s;
    *out_forward = g->eta_fwd[gear - 1];
    *out_reverse = g->eta_rev[gear - 1];
    return PT_OK;
}

pt_status pt_gearbox_inertia(double *out_inertia, const pt_gearbox *g, int32_t gear)
{
    if (!out_inertia || !g) return pt__error(PT_E_INVALID_ARG, "pt_gearbox_inertia: NULL argument");
    *out_inertia = 0.0;
    pt_status s = check_gear(g, gear);
    if (s == PT_OK) *out_inertia = g->inertia[gear - 1];
    return s;
}

/* One point of the input/output queries: validates, then evaluates. */
static pt_status convert(double *o1, double *o2, const pt_gearbox *g, int32_t gear, double w, double t, bool to_input,
                         const char *wname, const char *tname, const char *where)
{
    char a[32];
    *o1 = *o2 = 0.0;
    if (gear < 1 || gear > g->n)
        return pt__error(PT_E_RANGE, "gearbox: %sgear %d does not exist (gears 1 to %d)", where, (int)gear, (int)g->n);
    if (!isfinite(w)) return pt__error(PT_E_RANGE, "gearbox: %s%s = %s is not finite", where, wname, pt__fmt_double(a, w));
    if (!isfinite(t)) return pt__error(PT_E_RANGE, "gearbox: %s%s = %s is not finite", where, tname, pt__fmt_double(a, t));
    if (to_input) pt__gb_input(g, gear - 1, w, t, o1, o2);
    else pt__gb_output(g, gear - 1, w, t, o1, o2);
    return PT_OK;
}

pt_status pt_gearbox_input(double *out_w_in, double *out_t_in, const pt_gearbox *g, int32_t gear, double w_out,
                           double t_out)
{
    if (!out_w_in || !out_t_in || !g) return pt__error(PT_E_INVALID_ARG, "pt_gearbox_input: NULL argument");
    return convert(out_w_in, out_t_in, g, gear, w_out, t_out, true, "w_out", "t_out", "");
}

pt_status pt_gearbox_output(double *out_w_out, double *out_t_out, const pt_gearbox *g, int32_t gear, double w_in,
                            double t_in)
{
    if (!out_w_out || !out_t_out || !g) return pt__error(PT_E_INVALID_ARG, "pt_gearbox_output: NULL argument");
    return convert(out_w_out, out_t_out, g, gear, w_in, t_in, false, "w_in", "t_in", "");
}

static pt_status convert_array(double *o1, double *o2, const pt_gearbox *g, const int32_t *gears, const double *w,
                               const double *t, size_t n, bool to_input, const char *fn)
{
    if (!g || (n > 0 && (!o1 || !o2 || !gears || !w || !t)))
        return pt__error(PT_E_INVALID_ARG, "%s: NULL argument", fn);
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        int32_t gear = gears[k];
        if (gear >= 1 && gear <= g->n && isfinite(w[k]) && isfinite(t[k])) {
            if (to_input) pt__gb_input(g, gear - 1, w[k], t[k], &o1[k], &o2[k]);
            else pt__gb_output(g, gear - 1, w[k], t[k], &o1[k], &o2[k]);
        } else {
            o1[k] = o2[k] = 0.0;
            if (bad == n) bad = k;
        }
    }
    if (bad == n) return PT_OK;
    char where[48];
    double d1, d2;
    snprintf(where, sizeof where, "point %zu: ", bad);
    return convert(&d1, &d2, g, gears[bad], w[bad], t[bad], to_input, to_input ? "w_out" : "w_in",
                   to_input ? "t_out" : "t_in", where);
}

pt_status pt_gearbox_input_array(double *out_w_in, double *out_t_in, const pt_gearbox *g, const int32_t *gears,
                                 const double *w_out, const double *t_out, size_t n)
{
    return convert_array(out_w_in, out_t_in, g, gears, w_out, t_out, n, true, "pt_gearbox_input_array");
}

pt_status pt_gearbox_output_array(double *out_w_out, double *out_t_out, const pt_gearbox *g, const int32_t *gears,
                                  const double *w_in, const double *t_in, size_t n)
{
    return convert_array(out_w_out, out_t_out, g, gears, w_in, t_in, n, false, "pt_gearbox_output_array");
}

/* Shift lines at one load, interpolated linearly along the load axis. */
static inline double line_at(const double *lines, size_t row, size_t nl, size_t j, double f)
{
    const double *r = lines + row * nl + j;
    return r[0] + f * (r[1] - r[0]);
}

int pt__gb_shift(const pt_gearbox *g, int idx, double w_out, double load)
{
    size_t nl = g->load.n;
    double f, w = fabs(w_out);
    load = pt__clamp(load, pt__axis_lo(&g->load), pt__axis_hi(&g->load));
    size_t j = pt__axis_locate(&g->load, load, &f);
    int k = idx;
    /* upshift while above the upshift line of the gear we are in */
    while (k < g->n - 1 && w > line_at(g->up_out, (size_t)k, nl, j, f)) ++k;
    if (k != idx) return k;
    /* otherwise downshift while below the downshift line into the gear below */
    while (k > 0 && w < line_at(g->down_out, (size_t)k - 1, nl, j, f)) --k;
    return k;
}

pt_status pt_gearbox_shift(int32_t *out_gear, const pt_gearbox *g, int32_t current_gear, double w_out, double load)
{
    char a[32];
    if (!out_gear || !g) return pt__error(PT_E_INVALID_ARG, "pt_gearbox_shift: NULL argument");
    *out_gear = current_gear < 1 ? 1 : (current_gear > g->n ? g->n : current_gear);
    if (!g->has_shift) return pt__error(PT_E_UNSUPPORTED, "gearbox: no shift_map was given");
    pt_status s = check_gear(g, current_gear);
    if (s != PT_OK) return s;
    if (!isfinite(w_out)) return pt__error(PT_E_RANGE, "gearbox: w_out = %s is not finite", pt__fmt_double(a, w_out));
    if (!isfinite(load)) return pt__error(PT_E_RANGE, "gearbox: load = %s is not finite", pt__fmt_double(a, load));
    *out_gear = (int32_t)pt__gb_shift(g, current_gear - 1, w_out, load) + 1;
    return PT_OK;
}

void pt__gearbox_summary(char *line, size_t cap, const pt_gearbox *g)
{
    char a[32], b[32], c[32], d[32], e[32];
    snprintf(line, cap, "gearbox: %d gear%s, ratios %s to %s, final drive %s (top gear overall %s), efficiency %s%s%s%s%s%s",
             (int)g->n, g->n == 1 ? "" : "s", pt__fmt_double(a, g->ratio[0]), pt__fmt_double(b, g->ratio[g->n - 1]),
             pt__fmt_double(c, g->final_drive), pt__fmt_double(e, g->total[g->n - 1]), pt__fmt_double(d, g->eta_fwd[0]),
             all_equal(g->eta_fwd, g->n) ? "" : " (1st gear)", g->has_drag ? ", drag losses" : "",
             g->has_shift ? ", shift map" : "", g->has_tc ? ", torque converter" : "",
             g->has_cvt ? ", continuously variable" : "");
}

pt_status pt__gearbox_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_gearbox *g;
    pt_status s = pt__component_from_item((void **)&g, &pt__gearbox_kind, doc, "");
    if (s != PT_OK) return s;
    pt__gearbox_summary(line, cap, g);
    gearbox_destroy(g);
    return PT_OK;
}

/* ---- plausibility --------------------------------------------------------- */

/* Vehicle gear ratios stay below 30 (a truck's crawler gear: 17; with the
 * final drive a tracked vehicle's overall first gear reaches 60). */
#define GEAR_RATIO_MAX 30.0
#define TC_K_STALL_MAX 40.0 /* rad/s/sqrt(N m), see below */
/* A gearbox's input-side inertia: 0.01-0.1 kg m^2 in cars, about 1 in heavy
 * trucks (the engine's flywheel is the engine's own). */
#define GEAR_INERTIA_MAX 2.0

void pt__gearbox_plausibility(const void *obj, const cJSON *node, const char *path)
{
    (void)node;
    const pt_gearbox *g = obj;
    char p[PT_JSON_PATH_MAX], key[PT_JSON_PATH_MAX];
    if (g->ratio[0] > GEAR_RATIO_MAX)
        pt__warn(pt__json_path_index(p, pt__json_path(key, path, "ratios"), 0),
                "ratio %.6g: the overall ratio (with the final drive) given as the gear's?", g->ratio[0]);
    /* passenger-car and truck converters: K(0) of 8-25 rad/s/sqrt(N m)
     * (90-280 rpm/sqrt(lbf ft), the unit of US data sheets) */
    if (g->has_tc && g->tc.k_stall > TC_K_STALL_MAX)
        pt__warn(pt__json_path(p, pt__json_path(key, path, "torque_converter"),
                             g->tc.generic ? "stall_capacity_factor_rad_s_per_sqrt_nm" : "capacity_factor_rad_s_per_sqrt_nm"),
                "K(0) = %.6g rad/s/sqrt(N m): given in rpm/sqrt(lbf ft)? (x 0.0899 converts)", g->tc.k_stall);
    if (g->final_drive > GEAR_RATIO_MAX)
        pt__warn(pt__json_path(p, path, "final_drive_ratio"), "%.6g: the overall ratio given as the final drive's?",
                g->final_drive);
    for (int k = 0; k < g->n; ++k)
        if (g->inertia[k] > GEAR_INERTIA_MAX) {
            pt__warn(pt__json_path(p, path, "inertia_kg_m2"),
                    "gear %d: %.6g kg m^2 at the gearbox input (cars 0.01-0.1, heavy trucks about 1)", k + 1,
                    g->inertia[k]);
            break;
        }
}

double pt__gearbox_final_drive_(const pt_gearbox *g) { return g->final_drive; }
double pt__gearbox_gear_ratio_(const pt_gearbox *g, int idx) { return g->ratio[idx]; }
double pt__gearbox_eta_forward_(const pt_gearbox *g, int idx) { return g->eta_fwd[idx]; }
double pt__gearbox_total_ratio_(const pt_gearbox *g, int idx) { return g->total[idx]; }
double pt__gearbox_eta_reverse_(const pt_gearbox *g, int idx) { return g->eta_rev[idx]; }
bool pt__gearbox_has_converter_(const pt_gearbox *g) { return g->has_tc; }
bool pt__gearbox_is_cvt_(const pt_gearbox *g) { return g->has_cvt; }
bool pt__gearbox_has_drag_(const pt_gearbox *g) { return g->has_drag; }
