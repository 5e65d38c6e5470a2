/* Electric machine: envelope, losses, electrical power and its inverse.
 *
 * Envelope (paper 000 Table 1 parameters, paper 001 Sec. III.C): with rated
 * power P_r, peak power P_p, base speed w_b, maximum speed w_max,
 *   T_max(w) = P/w_b for w <= w_b, P/w above (constant torque, then
 *   constant power), P = P_p (peak) or P_r (continuous);
 * generating is the mirror image (paper 001: the motor acts as a generator
 * in regenerative braking). Table form (ADVISOR mc_max_trq): continuous
 * torque against speed, optional generating curve (default: mirror), peak =
 * overtorque_factor × continuous (ADVISOR mc_overtrq_factor).
 *
 * Losses: P_el = T·w + P_loss (paper 002 eq. 10 with the efficiency map).
 * The loss power, not the efficiency, is interpolated: eta is 0/0 on the
 * axes (T·w = 0), P_loss is finite and goes to its physical limits there.
 * From a first-quadrant efficiency map (ADVISOR MC_*.m):
 *   P_loss = T·w·(1/eta - 1) at every node with w > 0 and T > 0;
 *   the zero-torque column is 0 at every speed: without torque there is no
 *   current and the machine dissipates nothing (the document gives no
 *   no-load loss), so P_el(w, 0) = 0 and P_loss -> 0 linearly as T -> 0;
 *   the zero-speed row takes the losses of the lowest positive speed: at
 *   standstill a torque still needs its current, and that loss (copper and
 *   inverter conduction, a function of the torque only) is estimated by the
 *   loss at the lowest mapped speed (the map's own entries on both axes are
 *   empty of loss information: T·w = 0 there);
 *   losses are symmetric about zero torque, so generating at (w, -T) has
 *   the same loss, i.e. efficiency 1 - P_loss/|T·w| = 2 - 1/eta(w, T).
 * A map covering both signs of torque gives P_loss = |T·w|·(1 - eta) for
 * T < 0 (eq. 10, generating), the zero-torque column 0 likewise. Losses are
 * interpolated bilinearly (nodes exact), from tables built at construction. */
#include "components/motor.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/json.h"
#include "core/units.h"

static const char *const env_names[] = {"peak", "continuous"};

/* ---- spec ---------------------------------------------------------------- */

static void spec_free(pt_motor_spec *s)
{
    free(s->curve_speed);
    free(s->curve_torque);
    free(s->curve_gen);
    free(s->map_speed);
    free(s->map_torque);
    free(s->map_eta);
    memset(s, 0, sizeof *s);
}

static double *dup_or_null(const double *v, size_t n, bool *ok)
{
    if (!v) return NULL;
    double *d = malloc(n * sizeof *d);
    if (!d) {
        *ok = false;
        return NULL;
    }
    memcpy(d, v, n * sizeof *d);
    return d;
}

static pt_status spec_copy(pt_motor_spec *d, const pt_motor_spec *s)
{
    bool ok = true;
    *d = *s;
    d->curve_speed = dup_or_null(s->curve_speed, s->n_curve, &ok);
    d->curve_torque = dup_or_null(s->curve_torque, s->n_curve, &ok);
    d->curve_gen = dup_or_null(s->curve_gen, s->n_curve, &ok);
    d->map_speed = dup_or_null(s->map_speed, s->n_ms, &ok);
    d->map_torque = dup_or_null(s->map_torque, s->n_mt, &ok);
    d->map_eta = dup_or_null(s->map_eta, s->n_ms * s->n_mt, &ok);
    if (!ok) {
        spec_free(d);
        return pt__error(PT_E_NOMEM, "motor: out of memory");
    }
    return PT_OK;
}

static void scale_v(double *v, size_t n, double f)
{
    if (v)
        for (size_t i = 0; i < n; ++i) v[i] *= f;
}

/* Torque factor k, speed factor s (paper 002 Sec. 2.3: linear torque
 * scaling, efficiency kept at normalised torque and speed). */
static void spec_scale(pt_motor_spec *p, double k, double s)
{
    p->rated_power_w *= k * s;
    p->peak_power_w *= k * s;
    p->base_speed_rad_s *= s;
    p->max_speed_rad_s *= s;
    scale_v(p->curve_speed, p->n_curve, s);
    scale_v(p->curve_torque, p->n_curve, k);
    scale_v(p->curve_gen, p->n_curve, k);
    scale_v(p->map_speed, p->n_ms, s);
    scale_v(p->map_torque, p->n_mt, k);
    p->inertia_kg_m2 *= k;
    p->mass_kg *= k;
}

/* ---- derived data --------------------------------------------------------- */

static void motor_destroy(void *obj)
{
    pt_motor *m = obj;
    if (!m) return;
    spec_free(&m->spec);
    pt__tab1_free(&m->mot);
    pt__tab1_free(&m->gen);
    pt__tab2_free(&m->loss);
    free(m);
}

/* max over [w0, w1] of (t0 + slope (w - w0)) w */
static double segment_max_power(double w0, double t0, double w1, double t1)
{
    double best = t0 * w0 > t1 * w1 ? t0 * w0 : t1 * w1;
    double slope = (t1 - t0) / (w1 - w0);
    if (slope < 0.0) {
        double wv = (slope * w0 - t0) / (2.0 * slope);
        if (wv > w0 && wv < w1) {
            double pv = (t0 + slope * (wv - w0)) * wv;
            if (pv > best) best = pv;
        }
    }
    return best;
}

static pt_status derive_losses(pt_motor *m, const char *path)
{
    const pt_motor_spec *p = &m->spec;
    char a[32], b[32], mp[PT_JSON_PATH_MAX];
    size_t ns = p->n_ms, nt = p->n_mt;
    const double *ws = p->map_speed, *ts = p->map_torque, *eta = p->map_eta;
    bool first = ts[0] >= 0.0;
    pt__json_path(mp, path, "efficiency");
    if (!(ts[nt - 1] > 0.0))
        return pt__error(PT_E_RANGE, "%s/torque_nm/%zu: expected a number > 0 (the map must include motoring torque), got %s",
                        mp, nt - 1, pt__fmt_double(a, ts[nt - 1]));
    /* losses on the given grid */
    double *l = malloc(ns * nt * sizeof *l);
    if (!l) return pt__error(PT_E_NOMEM, "motor: out of memory");
    for (size_t i = 0; i < ns; ++i)
        for (size_t j = 0; j < nt; ++j) {
            double pm = fabs(ts[j] * ws[i]), e = eta[i * nt + j];
            l[i * nt + j] = ts[j] > 0.0 ? pm * (1.0 / e - 1.0) : pm * (1.0 - e);
        }
    if (ws[0] == 0.0 && ns > 1) /* the zero-speed row (no loss information): the standstill (torque-only) loss */
        memcpy(l, l + nt, nt * sizeof *l);
    for (size_t j = 0; j < nt; ++j) /* zero-torque column: no torque, no loss (any speed) */
        if (ts[j] == 0.0)
            for (size_t i = 0; i < ns; ++i) l[i * nt + j] = 0.0;
    /* signed torque axis */
    size_t skip = first && ts[0] == 0.0 ? 1 : 0;
    size_t n2 = first ? 2 * nt - skip : nt;
    double *t2 = malloc(n2 * sizeof *t2), *l2 = malloc(ns * n2 * sizeof *l2);
    pt_status s = PT_OK;
    if (!t2 || !l2) {
        s = pt__error(PT_E_NOMEM, "motor: out of memory");
    } else if (first) {
        size_t neg = nt - skip; /* mirrored nodes */
        for (size_t j = 0; j < neg; ++j) t2[j] = -ts[nt - 1 - j];
        for (size_t j = 0; j < nt; ++j) t2[neg + j] = ts[j];
        for (size_t i = 0; i < ns; ++i) {
            for (size_t j = 0; j < neg; ++j) l2[i * n2 + j] = l[i * nt + nt - 1 - j];
            for (size_t j = 0; j < nt; ++j) l2[i * n2 + neg + j] = l[i * nt + j];
        }
    } else {
        memcpy(t2, ts, nt * sizeof *t2);
        memcpy(l2, l, ns * nt * sizeof *l2);
    }
    if (s == PT_OK) s = pt__tab2_init(&m->loss, ws, ns, t2, n2, l2, PT_EXTRAP_CLAMP, mp);
    free(l);
    free(t2);
    free(l2);
    if (s != PT_OK) return s;
    m->has_map = true;
    m->shared_speed_axis = p->env_kind == PT_MOTOR_ENV_TABLE && p->n_curve == ns &&
                           memcmp(p->curve_speed, ws, ns * sizeof *ws) == 0;
    /* the map must cover the envelope */
    const double tol = 1e-12;
    if (ws[ns - 1] < m->max_speed * (1.0 - tol))
        return pt__error(PT_E_RANGE, "%s/speed_rad_s/%zu: expected the map to reach the maximum speed %s rad/s, got %s", mp,
                        ns - 1, pt__fmt_double(a, m->max_speed), pt__fmt_double(b, ws[ns - 1]));
    double tmax = m->peak_torque[PT_MOTOR_PEAK];
    if (m->loss.y.v[n2 - 1] < tmax * (1.0 - tol))
        return pt__error(PT_E_RANGE, "%s/torque_nm/%zu: expected the map to reach the peak torque %s N·m, got %s", mp, nt - 1,
                        pt__fmt_double(a, tmax), pt__fmt_double(b, ts[nt - 1]));
    double gmax = 0.0;
    for (size_t i = 0; i < (p->env_kind == PT_MOTOR_ENV_TABLE ? p->n_curve : 1); ++i) {
        double g = p->env_kind == PT_MOTOR_ENV_TABLE ? m->gen.y[i] * m->factor[0] : m->t_base[0];
        if (g > gmax) gmax = g;
    }
    if (-m->loss.y.v[0] < gmax * (1.0 - tol))
        return pt__error(PT_E_RANGE, "%s/torque_nm/0: expected the map to reach the peak generating torque -%s N·m, got %s", mp,
                        pt__fmt_double(a, gmax), pt__fmt_double(b, ts[0]));
    return PT_OK;
}

/* Build the evaluation data of m from m->spec; `path` names the document
 * for messages ("" at the root). */
static pt_status motor_derive(pt_motor *m, const char *path)
{
    const pt_motor_spec *p = &m->spec;
    char a[32], b[32], kp[PT_JSON_PATH_MAX];
    m->factor[PT_MOTOR_PEAK] = p->env_kind == PT_MOTOR_ENV_TABLE ? p->overtorque_factor : 1.0;
    m->factor[PT_MOTOR_CONTINUOUS] = 1.0;
    if (p->env_kind == PT_MOTOR_ENV_POWER) {
        if (p->peak_power_w < p->rated_power_w)
            return pt__error(PT_E_RANGE, "%s: expected a number >= %s (rated_power_w), got %s",
                            pt__json_path(kp, path, "peak_power_w"), pt__fmt_double(a, p->rated_power_w),
                            pt__fmt_double(b, p->peak_power_w));
        if (p->base_speed_rad_s > p->max_speed_rad_s)
            return pt__error(PT_E_RANGE, "%s: expected a number <= %s (max_speed_rad_s), got %s",
                            pt__json_path(kp, path, "base_speed_rad_s"), pt__fmt_double(a, p->max_speed_rad_s),
                            pt__fmt_double(b, p->base_speed_rad_s));
        m->max_speed = p->max_speed_rad_s;
        m->p_lim[PT_MOTOR_PEAK] = p->peak_power_w;
        m->p_lim[PT_MOTOR_CONTINUOUS] = p->rated_power_w;
        for (int e = 0; e < 2; ++e) {
            m->t_base[e] = m->p_lim[e] / p->base_speed_rad_s;
            m->peak_torque[e] = m->t_base[e];
            m->peak_power[e] = m->p_lim[e];
        }
    } else {
        pt__json_path(kp, path, "speed_rad_s");
        if (p->curve_speed[0] != 0.0)
            return pt__error(PT_E_RANGE, "%s/0: expected 0 (the curve starts at standstill), got %s", kp,
                            pt__fmt_double(a, p->curve_speed[0]));
        if (!(p->curve_torque[0] > 0.0))
            return pt__error(PT_E_RANGE, "%s/0: expected a number > 0 (torque at standstill), got %s",
                            pt__json_path(kp, path, "max_torque_nm"), pt__fmt_double(a, p->curve_torque[0]));
        m->max_speed = p->curve_speed[p->n_curve - 1];
        double *g = malloc(p->n_curve * sizeof *g);
        if (!g) return pt__error(PT_E_NOMEM, "motor: out of memory");
        for (size_t i = 0; i < p->n_curve; ++i) g[i] = p->curve_gen ? -p->curve_gen[i] : p->curve_torque[i];
        pt_status s = pt__tab1_init(&m->mot, p->curve_speed, p->curve_torque, p->n_curve, PT_EXTRAP_CLAMP, kp);
        if (s == PT_OK) s = pt__tab1_init(&m->gen, p->curve_speed, g, p->n_curve, PT_EXTRAP_CLAMP, kp);
        free(g);
        if (s != PT_OK) return s;
        double tpk = 0.0, ppk = 0.0;
        for (size_t i = 0; i < p->n_curve; ++i) {
            if (p->curve_torque[i] > tpk) tpk = p->curve_torque[i];
            if (i > 0) {
                double pp = segment_max_power(p->curve_speed[i - 1], p->curve_torque[i - 1], p->curve_speed[i],
                                              p->curve_torque[i]);
                if (pp > ppk) ppk = pp;
            }
        }
        for (int e = 0; e < 2; ++e) {
            m->peak_torque[e] = m->factor[e] * tpk;
            m->peak_power[e] = m->factor[e] * ppk;
        }
    }
    if (!p->map_eta) {
        m->has_map = false;
        m->eta = p->eta_const;
        return PT_OK;
    }
    return derive_losses(m, path);
}

/* ---- JSON ----------------------------------------------------------------- */

static pt_status read_efficiency(pt_motor_spec *p, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX], want[64];
    const cJSON *item = pt__jobj_peek(o, "efficiency");
    pt__json_path(path, o->path, "efficiency");
    if (!item || cJSON_IsNumber(item)) {
        if (!item) {
            pt__jobj_take(o, "efficiency");
            return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected a number in (0, 1] or a map object)", path);
        }
        return pt__jnum(o, "efficiency", PT_IN_OC(0.0, 1.0), &p->eta_const);
    }
    if (!cJSON_IsObject(item)) {
        pt__jobj_take(o, "efficiency");
        return pt__error(PT_E_SCHEMA, "%s: expected %s or a map object, got %s", path,
                        pt__range_text(want, PT_IN_OC(0.0, 1.0)), pt__json_kind(item));
    }
    pt_jobj c;
    pt_status s = pt__jobj_child(&c, o, "efficiency", true, NULL);
    if (s == PT_OK) s = pt__jaxis(&c, "speed_rad_s", PT_GE(0.0), &p->map_speed, &p->n_ms);
    if (s == PT_OK) s = pt__jaxis(&c, "torque_nm", PT_ANY, &p->map_torque, &p->n_mt);
    if (s == PT_OK)
        s = pt__jmatrix(&c, "efficiency", p->n_ms, "speed_rad_s", p->n_mt, "torque_nm", PT_IN_OC(0.0, 1.0), &p->map_eta);
    if (s == PT_OK) s = pt__jobj_finish(&c);
    return s;
}

static pt_status read_spec(pt_motor_spec *p, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    bool power = pt__jobj_peek(o, "rated_power_w") != NULL, table = pt__jobj_peek(o, "max_torque_nm") != NULL;
    pt_status s = pt__jtype(o, "motor");
    if (s != PT_OK) return s;
    if (power && table)
        return pt__error(PT_E_SCHEMA,
                        "%s: not allowed with rated_power_w (give either the power envelope or the torque table)",
                        pt__json_path(path, o->path, "max_torque_nm"));
    if (!power && !table)
        return pt__error(PT_E_SCHEMA,
                        "%s: expected an envelope: either rated_power_w, peak_power_w, base_speed_rad_s and "
                        "max_speed_rad_s, or speed_rad_s and max_torque_nm",
                        o->path[0] ? o->path : "(root)");
    if (power) {
        p->env_kind = PT_MOTOR_ENV_POWER;
        s = pt__jnum(o, "rated_power_w", PT_GT(0.0), &p->rated_power_w);
        if (s == PT_OK) s = pt__jnum(o, "peak_power_w", PT_GT(0.0), &p->peak_power_w);
        if (s == PT_OK) s = pt__jnum(o, "base_speed_rad_s", PT_GT(0.0), &p->base_speed_rad_s);
        if (s == PT_OK) s = pt__jnum(o, "max_speed_rad_s", PT_GT(0.0), &p->max_speed_rad_s);
    } else {
        p->env_kind = PT_MOTOR_ENV_TABLE;
        s = pt__jaxis(o, "speed_rad_s", PT_GE(0.0), &p->curve_speed, &p->n_curve);
        if (s == PT_OK) s = pt__jvec(o, "max_torque_nm", p->n_curve, "speed_rad_s", PT_GE(0.0), &p->curve_torque);
        if (s == PT_OK && pt__jobj_peek(o, "max_gen_torque_nm"))
            s = pt__jvec(o, "max_gen_torque_nm", p->n_curve, "speed_rad_s", PT_LE(0.0), &p->curve_gen);
        else
            pt__jobj_take(o, "max_gen_torque_nm");
        if (s == PT_OK) s = pt__jnum_opt(o, "overtorque_factor", PT_GE(1.0), 1.0, &p->overtorque_factor);
    }
    if (s == PT_OK) s = read_efficiency(p, o);
    if (s == PT_OK) s = pt__jnum_opt(o, "inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), 0.0, &p->inertia_kg_m2);
    if (s == PT_OK) s = pt__jnum_opt(o, "time_constant_s", PT_GE(0.0), 0.0, &p->time_constant_s);
    if (s == PT_OK) s = pt__jnum_opt(o, "mass_kg", PT_GE(0.0), 0.0, &p->mass_kg);
    double k = 1.0, f = 1.0;
    if (s == PT_OK) s = pt__jnum_opt(o, "torque_factor", PT_GT(0.0), 1.0, &k);
    if (s == PT_OK) s = pt__jnum_opt(o, "speed_factor", PT_GT(0.0), 1.0, &f);
    if (s == PT_OK && (k != 1.0 || f != 1.0)) spec_scale(p, k, f);
    return s;
}

static pt_status motor_build(void **out, pt_jobj *o)
{
    pt_motor *m = calloc(1, sizeof *m);
    if (!m) return pt__error(PT_E_NOMEM, "motor: out of memory");
    *out = m;
    pt_status s = read_spec(&m->spec, o);
    if (s == PT_OK) s = motor_derive(m, o->path);
    return s;
}

const pt_component_kind pt__motor_kind = {"motor", motor_build, motor_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(motor, pt__motor_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(motor, pt__motor_kind)

double pt__motor_max_speed_(const pt_motor *m) { return m->max_speed; }
double pt__motor_peak_motoring_(const pt_motor *m, double wa) { return pt__motor_tmot(m, wa, PT_MOTOR_PEAK); }
double pt__motor_peak_generating_(const pt_motor *m, double wa) { return pt__motor_tgen(m, wa, PT_MOTOR_PEAK); }
double pt__motor_electric_power_(const pt_motor *m, double w, double t) { return pt__motor_pel(m, w, t); }

void pt_motor_free(pt_motor *motor) { motor_destroy(motor); }

pt_status pt_motor_to_json(char *buf, size_t cap, size_t *needed, const pt_motor *motor)
{
    if (needed) *needed = 0;
    if (!motor) return pt__error(PT_E_INVALID_ARG, "pt_motor_to_json: motor is NULL");
    const pt_motor_spec *p = &motor->spec;
    cJSON *r = cJSON_CreateObject();
    bool ok = r && pt__jw_str(r, "type", "motor");
    if (p->env_kind == PT_MOTOR_ENV_POWER) {
        ok = ok && pt__jw_num(r, "rated_power_w", p->rated_power_w) && pt__jw_num(r, "peak_power_w", p->peak_power_w) &&
             pt__jw_num(r, "base_speed_rad_s", p->base_speed_rad_s) && pt__jw_num(r, "max_speed_rad_s", p->max_speed_rad_s);
    } else {
        ok = ok && pt__jw_arr(r, "speed_rad_s", p->curve_speed, p->n_curve) &&
             pt__jw_arr(r, "max_torque_nm", p->curve_torque, p->n_curve) &&
             (!p->curve_gen || pt__jw_arr(r, "max_gen_torque_nm", p->curve_gen, p->n_curve)) &&
             pt__jw_num(r, "overtorque_factor", p->overtorque_factor);
    }
    if (!p->map_eta) {
        ok = ok && pt__jw_num(r, "efficiency", p->eta_const);
    } else {
        cJSON *e = cJSON_CreateObject();
        ok = ok && e && cJSON_AddItemToObject(r, "efficiency", e);
        if (!ok) cJSON_Delete(e);
        ok = ok && pt__jw_arr(e, "speed_rad_s", p->map_speed, p->n_ms) && pt__jw_arr(e, "torque_nm", p->map_torque, p->n_mt) &&
             pt__jw_matrix(e, "efficiency", p->map_eta, p->n_ms, p->n_mt);
    }
    ok = ok && pt__jw_num(r, "inertia_kg_m2", p->inertia_kg_m2) && pt__jw_num(r, "time_constant_s", p->time_constant_s) &&
         pt__jw_num(r, "mass_kg", p->mass_kg);
    return pt__json_emit(r, ok, buf, cap, needed);
}

pt_status pt_motor_scale(pt_motor **out, const pt_motor *motor, double torque_factor, double speed_factor)
{
    char a[32];
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_motor_scale: out is NULL");
    *out = NULL;
    if (!motor) return pt__error(PT_E_INVALID_ARG, "pt_motor_scale: motor is NULL");
    if (!(isfinite(torque_factor) && torque_factor > 0.0))
        return pt__error(PT_E_RANGE, "pt_motor_scale: torque_factor: expected a number > 0, got %s",
                        pt__fmt_double(a, torque_factor));
    if (!(isfinite(speed_factor) && speed_factor > 0.0))
        return pt__error(PT_E_RANGE, "pt_motor_scale: speed_factor: expected a number > 0, got %s",
                        pt__fmt_double(a, speed_factor));
    pt_motor *m = calloc(1, sizeof *m);
    if (!m) return pt__error(PT_E_NOMEM, "motor: out of memory");
    pt_status s = spec_copy(&m->spec, &motor->spec);
    if (s == PT_OK) {
        spec_scale(&m->spec, torque_factor, speed_factor);
        s = motor_derive(m, "");
    }
    if (s != PT_OK) {
        motor_destroy(m);
        return s;
    }
    *out = m;
    return PT_OK;
}

/* ---- queries ------------------------------------------------------------- */

#define NEED(cond, fn)                                                                    \
    do {                                                                                  \
        if (!(cond)) return pt__error(PT_E_INVALID_ARG, "%s: NULL argument", fn);         \
    } while (0)

static pt_status check_env(pt_motor_envelope env, const char *fn)
{
    if (env != PT_MOTOR_PEAK && env != PT_MOTOR_CONTINUOUS)
        return pt__error(PT_E_INVALID_ARG, "%s: unknown envelope %d", fn, (int)env);
    return PT_OK;
}

pt_status pt_motor_param(double *out, const pt_motor *motor, pt_motor_param_id which)
{
    NEED(out && motor, "pt_motor_param");
    switch (which) {
    case PT_MOTOR_MAX_SPEED_RAD_S: *out = motor->max_speed; break;
    case PT_MOTOR_PEAK_TORQUE_NM: *out = motor->peak_torque[PT_MOTOR_PEAK]; break;
    case PT_MOTOR_CONT_TORQUE_NM: *out = motor->peak_torque[PT_MOTOR_CONTINUOUS]; break;
    case PT_MOTOR_PEAK_POWER_W: *out = motor->peak_power[PT_MOTOR_PEAK]; break;
    case PT_MOTOR_CONT_POWER_W: *out = motor->peak_power[PT_MOTOR_CONTINUOUS]; break;
    case PT_MOTOR_INERTIA_KG_M2: *out = motor->spec.inertia_kg_m2; break;
    case PT_MOTOR_TIME_CONSTANT_S: *out = motor->spec.time_constant_s; break;
    case PT_MOTOR_MASS_KG: *out = motor->spec.mass_kg; break;
    default: return pt__error(PT_E_INVALID_ARG, "pt_motor_param: unknown parameter %d", (int)which);
    }
    return PT_OK;
}

/* Status and message for a point with flags f (index < 0: single point). */
static pt_status point_error(const pt_motor *m, int32_t f, long index, double w, double t, int env, const char *what)
{
    char a[32], b[32], c[32], at[40] = "";
    if (index >= 0) snprintf(at, sizeof at, "[%ld]", index);
    if (f & PT_MOTOR_FLAG_INPUT)
        return pt__error(PT_E_RANGE, "motor: point%s (w = %s rad/s, %s = %s) is not finite", at, pt__fmt_double(a, w), what,
                        pt__fmt_double(b, t));
    if (f & PT_MOTOR_FLAG_SPEED)
        return pt__error(PT_E_RANGE, "motor: speed%s = %s rad/s is beyond the maximum speed %s rad/s", at,
                        pt__fmt_double(a, w), pt__fmt_double(b, m->max_speed));
    double wa = fabs(w), tq = w < 0.0 ? -t : t;
    double lim = tq >= 0.0 ? pt__motor_tmot(m, wa, env) : pt__motor_tgen(m, wa, env);
    return pt__error(PT_E_INFEASIBLE, "motor: torque%s = %s N·m is beyond the %s %s limit %s%s N·m at %s rad/s", at,
                    pt__fmt_double(a, t), env_names[env], tq >= 0.0 ? "motoring" : "generating",
                    (tq >= 0.0) == (w >= 0.0) ? "" : "-", pt__fmt_double(b, lim), pt__fmt_double(c, w));
}

static pt_status limits_one(double *tmax, double *tmin, const pt_motor *m, double w, int env)
{
    *tmax = *tmin = 0.0;
    if (!isfinite(w) || fabs(w) > m->max_speed) return PT_E_RANGE;
    double wa = fabs(w);
    *tmax = pt__motor_tmot(m, wa, env);
    *tmin = -pt__motor_tgen(m, wa, env);
    return PT_OK;
}

static pt_status speed_error(const pt_motor *m, double w, long index)
{
    return point_error(m, isfinite(w) ? PT_MOTOR_FLAG_SPEED : PT_MOTOR_FLAG_INPUT, index, w, 0.0, 0, "torque");
}

pt_status pt_motor_max_torque(double *out, const pt_motor *motor, double speed_rad_s, pt_motor_envelope envelope)
{
    NEED(out && motor, "pt_motor_max_torque");
    *out = 0.0;
    pt_status s = check_env(envelope, "pt_motor_max_torque");
    if (s != PT_OK) return s;
    double lo;
    if (limits_one(out, &lo, motor, speed_rad_s, envelope) != PT_OK) return speed_error(motor, speed_rad_s, -1);
    return PT_OK;
}

pt_status pt_motor_min_torque(double *out, const pt_motor *motor, double speed_rad_s, pt_motor_envelope envelope)
{
    NEED(out && motor, "pt_motor_min_torque");
    *out = 0.0;
    pt_status s = check_env(envelope, "pt_motor_min_torque");
    if (s != PT_OK) return s;
    double hi;
    if (limits_one(&hi, out, motor, speed_rad_s, envelope) != PT_OK) return speed_error(motor, speed_rad_s, -1);
    return PT_OK;
}

pt_status pt_motor_torque_limits_array(double *out_max, double *out_min, const pt_motor *motor, const double *speed_rad_s,
                                       size_t n, pt_motor_envelope envelope)
{
    NEED(motor && (n == 0 || (speed_rad_s && (out_max || out_min))), "pt_motor_torque_limits_array");
    pt_status s = check_env(envelope, "pt_motor_torque_limits_array");
    if (s != PT_OK) return s;
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        double hi, lo;
        if (limits_one(&hi, &lo, motor, speed_rad_s[k], envelope) != PT_OK && bad == n) bad = k;
        if (out_max) out_max[k] = hi;
        if (out_min) out_min[k] = lo;
    }
    return bad == n ? PT_OK : speed_error(motor, speed_rad_s[bad], (long)bad);
}

static double efficiency_at(const pt_motor *m, double w, double t)
{
    double pm = t * w;
    if (pm == 0.0) return 0.0;
    double pe = pt__motor_pel(m, w, t);
    return pm > 0.0 ? pm / pe : pe / pm;
}

pt_status pt_motor_efficiency(double *out, const pt_motor *motor, double speed_rad_s, double torque_nm)
{
    NEED(out && motor, "pt_motor_efficiency");
    *out = 0.0;
    if (!isfinite(speed_rad_s) || !isfinite(torque_nm))
        return point_error(motor, PT_MOTOR_FLAG_INPUT, -1, speed_rad_s, torque_nm, 0, "torque");
    *out = efficiency_at(motor, speed_rad_s, torque_nm);
    return PT_OK;
}

pt_status pt_motor_efficiency_array(double *out, const pt_motor *motor, const double *speed_rad_s,
                                    const double *torque_nm, size_t n)
{
    NEED(motor && (n == 0 || (out && speed_rad_s && torque_nm)), "pt_motor_efficiency_array");
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        double w = speed_rad_s[k], t = torque_nm[k];
        if (isfinite(w) && isfinite(t)) {
            out[k] = efficiency_at(motor, w, t);
        } else {
            out[k] = 0.0;
            if (bad == n) bad = k;
        }
    }
    return bad == n ? PT_OK
                    : point_error(motor, PT_MOTOR_FLAG_INPUT, (long)bad, speed_rad_s[bad], torque_nm[bad], 0, "torque");
}

pt_status pt_motor_electric_power(double *out, const pt_motor *motor, double speed_rad_s, double torque_nm,
                                  pt_motor_envelope envelope)
{
    NEED(out && motor, "pt_motor_electric_power");
    *out = 0.0;
    pt_status s = check_env(envelope, "pt_motor_electric_power");
    if (s != PT_OK) return s;
    int32_t f = pt__motor_flags(motor, speed_rad_s, torque_nm, envelope);
    if (!(f & PT_MOTOR_FLAG_INPUT)) *out = pt__motor_pel(motor, speed_rad_s, torque_nm);
    return f ? point_error(motor, f, -1, speed_rad_s, torque_nm, envelope, "torque") : PT_OK;
}

pt_status pt_motor_electric_power_array(double *out_power, int32_t *out_flags, const pt_motor *motor,
                                        const double *speed_rad_s, const double *torque_nm, size_t n,
                                        pt_motor_envelope envelope)
{
    NEED(motor && (n == 0 || (out_power && speed_rad_s && torque_nm)), "pt_motor_electric_power_array");
    pt_status s = check_env(envelope, "pt_motor_electric_power_array");
    if (s != PT_OK) return s;
    size_t bad = n;
    int32_t bad_f = 0;
    for (size_t k = 0; k < n; ++k) {
        double w = speed_rad_s[k], t = torque_nm[k];
        int32_t f;
        out_power[k] = pt__motor_pel_flags(motor, w, t, envelope, &f);
        if (out_flags) out_flags[k] = f;
        if (f && bad == n) {
            bad = k;
            bad_f = f;
        }
    }
    return bad == n ? PT_OK
                    : point_error(motor, bad_f, (long)bad, speed_rad_s[bad], torque_nm[bad], envelope, "torque");
}

/* P_el(T) at fixed speed is piecewise linear in T between the torque nodes
 * of the loss table (bilinear interpolation at a fixed speed), so the first
 * crossing going out from T = 0 is found exactly by walking the nodes. */
bool pt__motor_torque_for_power(const pt_motor *m, double w, double p, int env, double *out, double *reach)
{
    double wa = fabs(w), sg = w < 0.0 ? -1.0 : 1.0;
    double p0 = pt__motor_pel(m, w, 0.0);
    if (p == p0) {
        *out = 0.0;
        *reach = p0;
        return true;
    }
    int dir = p > p0 ? 1 : -1; /* direction of P_el; with w >= 0 torque moves the same way */
    /* shaft torque in the positive-speed frame: ts in [-tgen, tmot] */
    double lim = dir > 0 ? pt__motor_tmot(m, wa, env) : pt__motor_tgen(m, wa, env);
    double ta = 0.0, pa = p0;
    const double *nodes = m->has_map ? m->loss.y.v : NULL;
    size_t nn = m->has_map ? m->loss.y.n : 0;
    size_t j = 0;
    if (nodes && dir > 0) {
        while (j < nn && nodes[j] <= 0.0) ++j;
    } else if (nodes) {
        j = nn;
        while (j > 0 && nodes[j - 1] >= 0.0) --j;
    }
    for (;;) {
        double tb;
        bool last;
        if (nodes && dir > 0 && j < nn && nodes[j] < lim) {
            tb = nodes[j++];
            last = false;
        } else if (nodes && dir < 0 && j > 0 && -nodes[j - 1] < lim) {
            tb = nodes[--j];
            last = false;
        } else {
            tb = dir * lim;
            last = true;
        }
        double pb = pt__motor_pel(m, sg * wa, sg * tb);
        if ((pa - p) * (pb - p) <= 0.0 && pb != pa) {
            double f = (p - pa) / (pb - pa);
            *out = sg * (ta + f * (tb - ta));
            *reach = p;
            return true;
        }
        if (last) {
            *out = sg * tb;
            *reach = pb;
            return false;
        }
        ta = tb;
        pa = pb;
    }
}

static pt_status inverse_error(const pt_motor *m, int32_t f, long index, double w, double p, double t, double reach, int env)
{
    char a[32], b[32], c[32], d[32], at[40] = "";
    if (f != PT_MOTOR_FLAG_TORQUE) return point_error(m, f, index, w, p, env, "power");
    if (index >= 0) snprintf(at, sizeof at, "[%ld]", index);
    return pt__error(PT_E_INFEASIBLE,
                    "motor: electrical power%s = %s W is out of reach at %s rad/s (the %s envelope ends at %s N·m, %s W)",
                    at, pt__fmt_double(a, p), pt__fmt_double(b, w), env_names[env], pt__fmt_double(d, t),
                    pt__fmt_double(c, reach));
}

static int32_t inverse_one(double *t, double *reach, const pt_motor *m, double w, double p, int env)
{
    *t = 0.0;
    *reach = 0.0;
    if (!isfinite(w) || !isfinite(p)) return PT_MOTOR_FLAG_INPUT;
    if (fabs(w) > m->max_speed) return PT_MOTOR_FLAG_SPEED;
    return pt__motor_torque_for_power(m, w, p, env, t, reach) ? 0 : PT_MOTOR_FLAG_TORQUE;
}

pt_status pt_motor_torque_from_power(double *out, const pt_motor *motor, double speed_rad_s, double power_w,
                                     pt_motor_envelope envelope)
{
    NEED(out && motor, "pt_motor_torque_from_power");
    *out = 0.0;
    pt_status s = check_env(envelope, "pt_motor_torque_from_power");
    if (s != PT_OK) return s;
    double reach;
    int32_t f = inverse_one(out, &reach, motor, speed_rad_s, power_w, envelope);
    return f ? inverse_error(motor, f, -1, speed_rad_s, power_w, *out, reach, envelope) : PT_OK;
}

pt_status pt_motor_torque_from_power_array(double *out_torque, int32_t *out_flags, const pt_motor *motor,
                                           const double *speed_rad_s, const double *power_w, size_t n,
                                           pt_motor_envelope envelope)
{
    NEED(motor && (n == 0 || (out_torque && speed_rad_s && power_w)), "pt_motor_torque_from_power_array");
    pt_status s = check_env(envelope, "pt_motor_torque_from_power_array");
    if (s != PT_OK) return s;
    size_t bad = n;
    int32_t bad_f = 0;
    double bad_reach = 0.0;
    for (size_t k = 0; k < n; ++k) {
        double reach;
        int32_t f = inverse_one(&out_torque[k], &reach, motor, speed_rad_s[k], power_w[k], envelope);
        if (out_flags) out_flags[k] = f;
        if (f && bad == n) {
            bad = k;
            bad_f = f;
            bad_reach = reach;
        }
    }
    return bad == n ? PT_OK
                    : inverse_error(motor, bad_f, (long)bad, speed_rad_s[bad], power_w[bad], out_torque[bad], bad_reach,
                                    envelope);
}

pt_status pt_motor_inertia_torque(double *out, const pt_motor *motor, double accel_rad_s2)
{
    char a[32];
    NEED(out && motor, "pt_motor_inertia_torque");
    *out = 0.0;
    if (!isfinite(accel_rad_s2))
        return pt__error(PT_E_RANGE, "motor: acceleration = %s rad/s^2 is not finite", pt__fmt_double(a, accel_rad_s2));
    *out = motor->spec.inertia_kg_m2 * accel_rad_s2; /* paper 002 eq. 9 */
    return PT_OK;
}

pt_status pt_motor_torque_response(double *out, const pt_motor *motor, double torque_nm, double command_nm, double dt_s)
{
    char a[32], b[32], c[32];
    NEED(out && motor, "pt_motor_torque_response");
    *out = 0.0;
    if (!isfinite(torque_nm) || !isfinite(command_nm) || !isfinite(dt_s) || dt_s < 0.0)
        return pt__error(PT_E_RANGE, "motor: torque response needs finite torques and dt >= 0, got %s, %s, %s",
                        pt__fmt_double(a, torque_nm), pt__fmt_double(b, command_nm), pt__fmt_double(c, dt_s));
    double tau = motor->spec.time_constant_s;
    /* first-order lag T' = (T_cmd - T)/tau, exact over a step (paper 001) */
    *out = tau > 0.0 ? torque_nm + (command_nm - torque_nm) * -expm1(-dt_s / tau) : command_nm;
    return PT_OK;
}

/* ---- check ------------------------------------------------------------------ */

#include "components/summary.h"

void pt__motor_summary(char *line, size_t cap, const pt_motor *m)
{
    int used = snprintf(line, cap,
                        "motor (%s envelope, %s): peak %.1f kW / %.1f N·m, continuous %.1f kW, 0-%.0f rpm (%.4g rad/s)",
                        m->spec.env_kind == PT_MOTOR_ENV_POWER ? "power" : "table",
                        m->has_map ? "efficiency map" : "constant efficiency", m->peak_power[0] / 1000.0,
                        m->peak_torque[0], m->peak_power[1] / 1000.0, pt__rad_s_to_rpm(m->max_speed), m->max_speed);
    if (m->spec.mass_kg > 0.0 && used > 0 && (size_t)used < cap)
        snprintf(line + used, cap - (size_t)used, ", %.4g kg", m->spec.mass_kg);
}

pt_status pt__motor_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_motor *m;
    pt_status s = pt__component_from_item((void **)&m, &pt__motor_kind, doc, "");
    if (s != PT_OK) return s;
    pt__motor_summary(line, cap, m);
    pt_motor_free(m);
    return PT_OK;
}

/* ---- plausibility --------------------------------------------------------- */

#include "components/plausibility.h"
#include "core/warning.h"

/* Traction motors reach 2600 rad/s (25 000 rpm) at most; direct-drive hub
 * motors still turn above 50 rad/s (480 rpm). Peak power: 100 W (a bicycle)
 * to 5 MW (a locomotive's machine). */
#define MOTOR_SPEED_MAX_RAD_S 3000.0
#define MOTOR_SPEED_MIN_RAD_S 50.0
#define MOTOR_POWER_MIN_W 100.0
#define MOTOR_POWER_MAX_W 5e6

void pt__motor_plausibility(const void *obj, const cJSON *node, const char *path)
{
    (void)node;
    const pt_motor *m = obj;
    char p[PT_JSON_PATH_MAX];
    bool power_form = m->spec.env_kind == PT_MOTOR_ENV_POWER;
    const char *speed_key = power_form ? "max_speed_rad_s" : "speed_rad_s";
    if (m->max_speed > MOTOR_SPEED_MAX_RAD_S || m->max_speed < MOTOR_SPEED_MIN_RAD_S) {
        pt__warn(pt__json_path(p, path, speed_key), "maximum speed %.6g rad/s (%.0f rpm): %s", m->max_speed,
                pt__rad_s_to_rpm(m->max_speed),
                m->max_speed > MOTOR_SPEED_MAX_RAD_S ? "rpm given as rad/s?" : "rev/s or 1000 rpm given as rad/s?");
        return; /* one cause: a wrong speed unit also skews the power */
    }
    double peak = m->peak_power[0];
    if (peak < MOTOR_POWER_MIN_W || peak > MOTOR_POWER_MAX_W)
        pt__warn(pt__json_path(p, path, power_form ? "peak_power_w" : "max_torque_nm"), "peak power %.6g kW: %s",
                peak / 1000.0, peak < MOTOR_POWER_MIN_W ? "kW given as W?" : "W given as mW, or torque in N*cm?");
}
