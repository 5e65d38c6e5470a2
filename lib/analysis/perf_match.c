/* Component matching of paper 000 (P1, P2, P3; speed and torque needs;
 * bounds on i1 and i2; the shift condition), the "targets" object of a
 * powertrain file, the check of a design against it, and the JSON report. */
#include "analysis/perf_internal.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/vehicle_query.h"
#include "core/error.h"
#include "core/json.h"

#define KMH (1.0 / 3.6)

static const char *const mode_keys[] = {"electric", "engine", "hybrid"};

/* ---- targets ----------------------------------------------------------- */

pt_status pt__perf_read_targets(pt_perf_targets *t, const pt_powertrain *p)
{
    *t = p->target_spec; /* read with the powertrain (targets.c) */
    return PT_OK;
}

/* ---- matching ---------------------------------------------------------- */

static pt_status need_target(bool has, const char *key)
{
    char path[PT_JSON_PATH_MAX];
    if (has) return PT_OK;
    return pt__error(PT_E_SCHEMA, "%s: required for component matching (paper 000)", pt__json_path(path, "/targets", key));
}

/* Paper 000's matching sizes one source driving the wheels through the
 * gearbox; in the planetary the gearbox is the engine's alone and the
 * motor sets speeds, not torques (eq. 18-20). */
static bool matching_applies(const pt_powertrain *p) { return !pt__powertrain_speed_coupled(p); }

static pt_status match(double *m, const pt_powertrain *p, const pt_perf_targets *t)
{
    if (!matching_applies(p))
        return pt__error(PT_E_UNSUPPORTED, "pt_perf_match: component matching (paper 000) does not apply to the "
                                          "planetary architecture");
    if (!t->present) return pt__error(PT_E_SCHEMA, "/targets: required for component matching (paper 000)");
    pt_status s = need_target(t->has_top, "top_speed_kmh");
    if (s == PT_OK) s = need_target(t->has_grade, "max_grade_pct");
    if (s == PT_OK) s = need_target(t->has_grade_speed, "grade_speed_kmh");
    if (s == PT_OK) s = need_target(t->has_accel, "accel_0_100_s");
    if (s != PT_OK) return s;
    pt_traction_source q;
    pt__powertrain_traction_source(p, &q);
    pt_perf_ctx c;
    s = pt__perf_ctx_init(&c, p, q.mode, 0, "pt_perf_match");
    if (s != PT_OK) return s;
    const pt_vehicle *v = p->vehicle;
    const pt_gearbox *gb = p->gearbox;
    int top = pt__powertrain_gears(p) - 1;
    double W = pt__vehicle_weight_n(v), r = p->radius, i0 = pt__gearbox_final_drive_(gb), i1 = pt__gearbox_gear_ratio_(gb, 0);
    double i2 = pt__gearbox_gear_ratio_(gb, top);
    double eta1 = pt__gearbox_eta_forward_(gb, 0) * q.eta_c, eta2 = pt__gearbox_eta_forward_(gb, top) * q.eta_c;
    double um = t->top_speed_kmh * KMH, up = t->grade_speed_kmh * KMH, alpha = atan(t->max_grade_pct / 100.0);
    double ua = t->accel_to_kmh * KMH, dudt = (t->accel_to_kmh - t->accel_from_kmh) * KMH / t->accel_s;
    /* level-road resistance at u (paper 000: m g f + C_D A u^2 / 21.15) */
    double road_um = pt__vehicle_level_road_n(v, um), road_ua = pt__vehicle_level_road_n(v, ua);
    /* grade resistance m g f cos a + m g sin a (+ drag at u_p for P2) */
    double climb = pt__vehicle_rolling_n(v, up, cos(alpha)) + W * sin(alpha);
    for (int k = 0; k < PT_MATCH_COUNT; ++k) m[k] = 0.0;
    m[PT_MATCH_P1_W] = um * road_um / eta2;                                  /* P1, paper 000 */
    m[PT_MATCH_P2_W] = up * (climb + pt__vehicle_aero_n(v, up)) / eta1;        /* P2 */
    m[PT_MATCH_P3_W] = ua * (road_ua + c.meq[0] * dudt) / eta1;              /* P3, mean du/dt */
    m[PT_MATCH_RATED_POWER_W] = q.rated;
    m[PT_MATCH_PEAK_POWER_W] = q.peak;
    /* n_emax >= 0.377 u_max i0 i / r with the top gear (paper 000 prints i1: one ratio) */
    m[PT_MATCH_MAX_SPEED_NEED_RAD_S] = um / r * i0 * i2 * q.s;
    m[PT_MATCH_MAX_SPEED_RAD_S] = q.wmax;
    m[PT_MATCH_BASE_SPEED_RAD_S] = q.base;
    m[PT_MATCH_RATED_TORQUE_NM] = q.rated / q.base; /* T_e = 9550 P_e / n_e */
    /* T_emax >= r (m g f cos a + m g sin a) / (eta_t i0 i1) */
    m[PT_MATCH_MAX_TORQUE_NEED_NM] = r * climb / (eta1 * i0 * i1 * q.s);
    m[PT_MATCH_MAX_TORQUE_NM] = q.tmax;
    /* i1 between the grade need and the adhesion limit phi m g b/L (paper 000
     * prints the two bounds the other way round) */
    m[PT_MATCH_I1_MIN] = r * (climb + pt__vehicle_aero_n(v, up)) / (eta1 * q.tmax * i0 * q.s);
    m[PT_MATCH_I1_MAX] = r * pt__vehicle_max_force_(v, 0.0, 0.0) / (eta1 * q.tmax * i0 * q.s);
    m[PT_MATCH_I1] = i1;
    /* i2 between the road load at u_max with the torque at the maximum
     * speed and the speed limit 0.377 n_emax r / (u_max i0) */
    m[PT_MATCH_I2_MIN] = q.t_at_wmax > 0.0 ? r * road_um / (eta2 * q.t_at_wmax * i0 * q.s) : 0.0;
    m[PT_MATCH_I2_MAX] = q.wmax * r / (um * i0 * q.s);
    m[PT_MATCH_I2] = i2;
    m[PT_MATCH_SPEED_RATIO] = q.wmax / q.base;
    return PT_OK;
}

pt_status pt_perf_match(double *out_values, size_t cap, const pt_powertrain *p)
{
    if (!out_values || !p) return pt__error(PT_E_INVALID_ARG, "pt_perf_match: NULL argument");
    pt_perf_targets t;
    pt_status s = pt__perf_read_targets(&t, p);
    if (s != PT_OK) return s;
    double m[PT_MATCH_COUNT];
    s = match(m, p, &t);
    if (s != PT_OK) return s;
    memcpy(out_values, m, (cap < PT_MATCH_COUNT ? cap : PT_MATCH_COUNT) * sizeof(double));
    return PT_OK;
}

/* ---- report ---------------------------------------------------------------- */

typedef struct report {
    cJSON *checks;
    int failures;          /* of the simulated figures against the targets: the verdict */
    int estimate_failures; /* of paper 000's matching estimates: hints */
    bool ok;
} report;

/* What decides a target: the simulated figure (top speed, grade,
 * acceleration time from the force balance and the acceleration run), or
 * paper 000's matching estimate of a component's need (P1-P3, speed and
 * torque needs, ratio bounds), which is a hint: the matching exists only with
 * all four targets, so each estimate has its simulated verdict beside it. */
typedef enum check_kind { CHECK_SIMULATED, CHECK_ESTIMATE } check_kind;

/* One condition: value (relation) bound; margin = value - bound for ">=",
 * bound - value for "<=" (>= 0 holds). */
static void check(report *r, check_kind kind, const char *what, const char *unit, double value, const char *rel,
                  double bound)
{
    cJSON *c = cJSON_CreateObject();
    if (!c) {
        r->ok = false;
        return;
    }
    bool ge = rel[0] == '>';
    double margin = ge ? value - bound : bound - value;
    bool ok = margin >= -1e-12 * fabs(bound);
    r->ok = r->ok && pt__jw_str(c, "condition", what) && pt__jw_str(c, "unit", unit) && pt__jw_num(c, "value", value) &&
            pt__jw_str(c, "relation", rel) && pt__jw_num(c, "bound", bound) && pt__jw_num(c, "margin", margin) &&
            pt__jw_num(c, "margin_pct", bound != 0.0 ? 100.0 * margin / fabs(bound) : 0.0) && pt__jw_bool(c, "ok", ok) &&
            pt__jw_str(c, "kind", kind == CHECK_SIMULATED ? "simulated" : "estimate");
    cJSON_AddItemToArray(r->checks, c);
    if (!ok && kind == CHECK_SIMULATED) ++r->failures;
    if (!ok && kind == CHECK_ESTIMATE) ++r->estimate_failures;
}

static bool jw_null(cJSON *o, const char *key) { return cJSON_AddNullToObject(o, key) != NULL; }

static bool jw_grade(cJSON *o, const char *pct_key, const char *deg_key, double a, int32_t lim)
{
    bool ok = lim == PT_PERF_LIMIT_NONE ? jw_null(o, pct_key) : pt__jw_num(o, pct_key, 100.0 * tan(a));
    return ok && pt__jw_num(o, deg_key, a * 180.0 / PT_PI);
}

/* One mode's figures into o; the check of the targets when `checked`. */
static pt_status mode_report(cJSON *o, report *r, const pt_powertrain *p, pt_drive_mode mode, int32_t flags,
                             const pt_perf_targets *t, bool checked)
{
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, flags, "pt_perf_report_json");
    if (s != PT_OK) return s;
    bool ok = pt__jw_str(o, "mode", mode_keys[mode]);
    /* top speed */
    int32_t tg, tl;
    double top = pt__perf_top_ctx(&c, &tg, &tl);
    ok = ok && pt__jw_num(o, "top_speed_kmh", top * 3.6) && pt__jw_int(o, "top_speed_gear", tg) &&
         pt__jw_str(o, "top_speed_limit", pt_perf_limit_name(tl));
    /* gradeability */
    double gv = 0.0;
    int gg = 0;
    int32_t gl = 0;
    double ga = pt__perf_max_grade_ctx(&c, &gv, &gg, &gl);
    ok = ok && jw_grade(o, "max_grade_pct", "max_grade_deg", ga, gl) && pt__jw_num(o, "max_grade_speed_kmh", gv * 3.6) &&
         pt__jw_int(o, "max_grade_gear", gg + 1) && pt__jw_str(o, "max_grade_limit", pt_perf_limit_name(gl));
    double gs = 0.0;
    int32_t gsl = 0;
    if (t->has_grade_speed) {
        int used;
        gs = pt__perf_grade_angle(&c, t->grade_speed_kmh * KMH, -1, &used, &gsl);
        ok = ok && pt__jw_num(o, "grade_speed_kmh", t->grade_speed_kmh) &&
             jw_grade(o, "grade_at_speed_pct", "grade_at_speed_deg", gs, gsl) &&
             pt__jw_int(o, "grade_at_speed_gear", used + 1) &&
             pt__jw_str(o, "grade_at_speed_limit", pt_perf_limit_name(gsl));
    }
    /* acceleration: 0-100 km/h, and the target's interval if it differs */
    double shifts[4 * PT_GEARBOX_MAX_GEARS], tt = 0.0, dist = 0.0;
    size_t ns = 0;
    s = pt__perf_accel_ctx(&c, 0.0, 100.0 * KMH, t->shift_time_s, &tt, &dist, shifts, 4 * PT_GEARBOX_MAX_GEARS, &ns);
    bool accel_ok = s == PT_OK;
    if (accel_ok) {
        cJSON *a = cJSON_AddArrayToObject(o, "accel_shift_speeds_kmh");
        ok = ok && a && pt__jw_num(o, "accel_0_100_s", tt) && pt__jw_num(o, "accel_0_100_distance_m", dist);
        for (size_t k = 0; a && k < ns && k < 4 * PT_GEARBOX_MAX_GEARS; ++k)
            cJSON_AddItemToArray(a, pt__jw_number_node(shifts[k] * 3.6));
    } else {
        ok = ok && jw_null(o, "accel_0_100_s") && pt__jw_str(o, "accel_error", pt_last_error());
    }
    ok = ok && pt__jw_num(o, "shift_time_s", t->shift_time_s);
    double target_time = tt;
    bool target_ok = accel_ok;
    if (t->accel_from_kmh != 0.0 || t->accel_to_kmh != 100.0) {
        s = pt__perf_accel_ctx(&c, t->accel_from_kmh * KMH, t->accel_to_kmh * KMH, t->shift_time_s, &target_time,
                              &dist, NULL, 0, &ns);
        target_ok = s == PT_OK;
        ok = ok && pt__jw_num(o, "accel_from_kmh", t->accel_from_kmh) && pt__jw_num(o, "accel_to_kmh", t->accel_to_kmh) &&
             (target_ok ? pt__jw_num(o, "accel_time_s", target_time) : jw_null(o, "accel_time_s"));
    }
    double meq[PT_GEARBOX_MAX_GEARS], vl[PT_GEARBOX_MAX_GEARS];
    for (int g = 0; g < c.ng; ++g) {
        meq[g] = c.meq[g];
        vl[g] = isfinite(c.vlim[g]) ? c.vlim[g] * 3.6 : 0.0;
    }
    ok = ok && pt__jw_arr(o, "equivalent_mass_kg", meq, (size_t)c.ng) && pt__jw_arr(o, "gear_speed_limit_kmh", vl, (size_t)c.ng);
    if (checked) {
        char what[96];
        if (t->has_top) {
            snprintf(what, sizeof what, "%s: top speed", mode_keys[mode]);
            check(r, CHECK_SIMULATED, what, "km/h", top * 3.6, ">=", t->top_speed_kmh);
        }
        if (t->has_grade) {
            double a = t->has_grade_speed ? gs : ga;
            int32_t l = t->has_grade_speed ? gsl : gl;
            if (t->has_grade_speed)
                snprintf(what, sizeof what, "%s: grade at %g km/h", mode_keys[mode], t->grade_speed_kmh);
            else
                snprintf(what, sizeof what, "%s: maximum grade", mode_keys[mode]);
            /* nothing bounds the grade: any target holds */
            check(r, CHECK_SIMULATED, what, "%", l == PT_PERF_LIMIT_NONE ? t->max_grade_pct : 100.0 * tan(a), ">=", t->max_grade_pct);
        }
        if (t->has_accel) {
            snprintf(what, sizeof what, "%s: acceleration %g-%g km/h", mode_keys[mode], t->accel_from_kmh,
                     t->accel_to_kmh);
            /* unreachable: reported as 10 times the target */
            check(r, CHECK_SIMULATED, what, "s", target_ok ? target_time : 10.0 * t->accel_s, "<=", t->accel_s);
        }
    }
    r->ok = r->ok && ok;
    return PT_OK;
}

static void match_report(cJSON *root, report *r, const double *m, const pt_powertrain *p)
{
    cJSON *o = cJSON_AddObjectToObject(root, "matching");
    if (!o) {
        r->ok = false;
        return;
    }
    static const char *const keys[PT_MATCH_COUNT] = {
        "p1_w", "p2_w", "p3_w", "rated_power_w", "peak_power_w", "max_speed_need_rad_s", "max_speed_rad_s",
        "base_speed_rad_s", "rated_torque_nm", "max_torque_need_nm", "max_torque_nm", "i1_min", "i1_max", "i1",
        "i2_min", "i2_max", "i2", "speed_ratio"};
    bool ok = pt__jw_str(o, "source", p->motor ? "motor" : "engine");
    for (int k = 0; k < PT_MATCH_COUNT; ++k) ok = ok && pt__jw_num(o, keys[k], m[k]);
    r->ok = r->ok && ok;
    double pmax = fmax(m[PT_MATCH_P1_W], fmax(m[PT_MATCH_P2_W], m[PT_MATCH_P3_W]));
    check(r, CHECK_ESTIMATE, "rated power >= P1 (the power at the top speed)", "W", m[PT_MATCH_RATED_POWER_W], ">=", m[PT_MATCH_P1_W]);
    check(r, CHECK_ESTIMATE, "peak power >= max(P1, P2 for the grade, P3 for the acceleration)", "W", m[PT_MATCH_PEAK_POWER_W], ">=", pmax);
    check(r, CHECK_ESTIMATE, "maximum speed >= speed at the top speed", "rad/s", m[PT_MATCH_MAX_SPEED_RAD_S], ">=",
          m[PT_MATCH_MAX_SPEED_NEED_RAD_S]);
    check(r, CHECK_ESTIMATE, "peak torque >= torque for the target grade", "N m", m[PT_MATCH_MAX_TORQUE_NM], ">=",
          m[PT_MATCH_MAX_TORQUE_NEED_NM]);
    check(r, CHECK_ESTIMATE, "i1 >= grade bound", "-", m[PT_MATCH_I1], ">=", m[PT_MATCH_I1_MIN]);
    check(r, CHECK_ESTIMATE, "i1 <= adhesion bound", "-", m[PT_MATCH_I1], "<=", m[PT_MATCH_I1_MAX]);
    check(r, CHECK_ESTIMATE, "i2 >= resistance bound", "-", m[PT_MATCH_I2], ">=", m[PT_MATCH_I2_MIN]);
    check(r, CHECK_ESTIMATE, "i2 <= speed bound", "-", m[PT_MATCH_I2], "<=", m[PT_MATCH_I2_MAX]);
    if (pt__powertrain_gears(p) > 1 && p->motor) { /* the motor's constant-power range (paper 000) */
        check(r, CHECK_ESTIMATE, "i2/i1 <= n_emax/n_e (paper 000)", "-", m[PT_MATCH_I2] / m[PT_MATCH_I1], "<=",
              m[PT_MATCH_SPEED_RATIO]);
        check(r, CHECK_ESTIMATE, "i1/i2 <= n_emax/n_e (full power after the shift)", "-", m[PT_MATCH_I1] / m[PT_MATCH_I2], "<=",
              m[PT_MATCH_SPEED_RATIO]);
    }
}

/* The report tree (*out owns it; *ok false after an allocation failure). */
static pt_status build_report(cJSON **out, bool *out_ok, int32_t *out_failures, const pt_powertrain *p, int32_t mode,
                              int32_t flags, const char *fn)
{
    *out = NULL;
    *out_ok = false;
    if (!p) return pt__error(PT_E_INVALID_ARG, "%s: powertrain is NULL", fn);
    if (mode < -1 || mode > PT_DRIVE_HYBRID) return pt__error(PT_E_INVALID_ARG, "%s: unknown drive mode %d", fn, (int)mode);
    pt_perf_targets t;
    pt_status s = pt__perf_read_targets(&t, p);
    if (s != PT_OK) return s;
    double m[PT_MATCH_COUNT];
    bool matching =
        t.present && t.has_top && t.has_grade && t.has_grade_speed && t.has_accel && matching_applies(p);
    if (matching) {
        s = match(m, p, &t);
        if (s != PT_OK) return s;
    }
    /* the mode the targets are for: hybrid when available, else the only one */
    int32_t avail[3] = {0, 0, 0}, target_mode = -1;
    for (int k = 0; k < 3; ++k) pt_powertrain_has_mode(&avail[k], p, (pt_drive_mode)k);
    target_mode = avail[PT_DRIVE_HYBRID] ? PT_DRIVE_HYBRID : (avail[PT_DRIVE_ENGINE] ? PT_DRIVE_ENGINE : PT_DRIVE_ELECTRIC);
    if (mode >= 0 && !avail[mode])
        return pt__error(PT_E_UNSUPPORTED, "%s: this powertrain has no %s mode", fn, mode_keys[mode]);
    cJSON *root = cJSON_CreateObject();
    report r = {cJSON_CreateArray(), 0, 0, true};
    if (!root || !r.checks) {
        cJSON_Delete(root);
        cJSON_Delete(r.checks);
        return pt__error(PT_E_NOMEM, "%s: out of memory", fn);
    }
    r.ok = pt__jw_str(root, "name", p->name) && pt__jw_str(root, "architecture", pt__powertrain_arch_name(p)) &&
           pt__jw_int(root, "gears", pt__powertrain_gears(p));
    cJSON *modes = cJSON_AddArrayToObject(root, "modes");
    r.ok = r.ok && modes;
    /* an unreachable speed is a result here: keep the caller's message as it was */
    char saved[1024];
    pt_status saved_status = pt_last_status();
    snprintf(saved, sizeof saved, "%s", pt_last_error());
    for (int k = 0; k < 3 && s == PT_OK; ++k) {
        if (!avail[k] || (mode >= 0 && mode != k)) continue;
        cJSON *o = cJSON_CreateObject();
        if (!o || !cJSON_AddItemToArray(modes, o)) {
            cJSON_Delete(o);
            r.ok = false;
            break;
        }
        s = mode_report(o, &r, p, (pt_drive_mode)k, flags, &t, t.present && k == target_mode);
    }
    if (s != PT_OK) {
        cJSON_Delete(root);
        cJSON_Delete(r.checks);
        return s;
    }
    if (saved_status != PT_OK) pt__error(saved_status, "%s", saved);
    else pt_clear_error();
    if (t.present) {
        cJSON *to = cJSON_AddObjectToObject(root, "targets");
        r.ok = r.ok && to && pt__jw_str(to, "mode", mode_keys[target_mode]);
        if (to && t.has_top) r.ok = r.ok && pt__jw_num(to, "top_speed_kmh", t.top_speed_kmh);
        if (to && t.has_grade) r.ok = r.ok && pt__jw_num(to, "max_grade_pct", t.max_grade_pct);
        if (to && t.has_grade_speed) r.ok = r.ok && pt__jw_num(to, "grade_speed_kmh", t.grade_speed_kmh);
        if (to && t.has_accel) r.ok = r.ok && pt__jw_num(to, "accel_0_100_s", t.accel_s);
        if (to)
            r.ok = r.ok && pt__jw_num(to, "accel_from_kmh", t.accel_from_kmh) &&
                   pt__jw_num(to, "accel_to_kmh", t.accel_to_kmh) && pt__jw_num(to, "shift_time_s", t.shift_time_s);
    }
    if (matching) match_report(root, &r, m, p);
    r.ok = r.ok && cJSON_AddItemToObject(root, "checks", r.checks);
    if (!r.ok) cJSON_Delete(r.checks); /* not attached */
    r.ok = r.ok && pt__jw_int(root, "failures", r.failures) && pt__jw_int(root, "estimate_failures", r.estimate_failures);
    if (out_failures) *out_failures = r.failures;
    *out = root;
    *out_ok = r.ok;
    return PT_OK;
}

pt_status pt_perf_report_json(char *buf, size_t cap, size_t *needed, int32_t *out_failures, const pt_powertrain *p,
                              int32_t mode, int32_t flags)
{
    if (needed) *needed = 0;
    if (out_failures) *out_failures = 0;
    cJSON *root;
    bool ok;
    pt_status s = build_report(&root, &ok, out_failures, p, mode, flags, "pt_perf_report_json");
    if (s != PT_OK) return s;
    return pt__json_emit(root, ok, buf, cap, needed);
}

static size_t put(char *buf, size_t cap, size_t used, const char *fmt, ...) PT_PRINTF(4, 5);
static size_t put(char *buf, size_t cap, size_t used, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(used < cap ? buf + used : NULL, used < cap ? cap - used : 0, fmt, ap);
    va_end(ap);
    return used + (n > 0 ? (size_t)n : 0);
}

static double num(const cJSON *o, const char *key)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(o, key);
    if (cJSON_IsRaw(x)) return strtod(x->valuestring, NULL); /* pt__jw_num writes raw shortest text */
    return cJSON_IsNumber(x) ? x->valuedouble : 0.0;
}

pt_status pt_perf_check_text(char *buf, size_t cap, size_t *needed, int32_t *out_failures, const pt_powertrain *p,
                             int32_t flags)
{
    if (needed) *needed = 0;
    if (out_failures) *out_failures = 0;
    if (cap && !buf) return pt__error(PT_E_INVALID_ARG, "pt_perf_check_text: buf is NULL");
    cJSON *root;
    bool ok;
    pt_status s = build_report(&root, &ok, out_failures, p, -1, flags, "pt_perf_check_text");
    if (s != PT_OK) return s;
    if (!ok) {
        cJSON_Delete(root);
        return pt__error(PT_E_NOMEM, "pt_perf_check_text: out of memory");
    }
    size_t used = 0;
    const cJSON *c;
    cJSON_ArrayForEach(c, cJSON_GetObjectItemCaseSensitive(root, "checks"))
    {
        const cJSON *ck = cJSON_GetObjectItemCaseSensitive(c, "ok");
        char v[32], b[32], m[32];
        bool estimate = strcmp(cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(c, "kind")), "estimate") == 0;
        used = put(buf, cap, used, "%-4s %s%s: %s %s %s %s, margin %s %s (%.1f %%)\n",
                   cJSON_IsTrue(ck) ? "ok" : estimate ? "hint" : "FAIL", estimate ? "estimate, " : "",
                   cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(c, "condition")),
                   pt__fmt_double(v, round(num(c, "value") * 1e4) / 1e4),
                   cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(c, "relation")),
                   pt__fmt_double(b, round(num(c, "bound") * 1e4) / 1e4),
                   cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(c, "unit")),
                   pt__fmt_double(m, round(num(c, "margin") * 1e4) / 1e4),
                   cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(c, "unit")), num(c, "margin_pct"));
    }
    cJSON_Delete(root);
    if (needed) *needed = used + 1;
    if (used + 1 > cap)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_perf_check_text: %zu bytes needed, room for %zu", used + 1, cap);
    if (used == 0) buf[0] = '\0';
    return PT_OK;
}
