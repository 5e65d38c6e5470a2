/* Internal: the electric machine struct and its inline evaluators, for the
 * powertrain and DP layers. Not API.
 *
 * A motor keeps its specification as read (`spec`, what to_json writes and
 * scaling transforms) and the derived evaluation data:
 *   - envelope: power form (t_base, p_lim per envelope) or table form
 *     (continuous motoring / generating magnitude curves over speed, peak =
 *     factor × continuous);
 *   - losses: a constant efficiency, or a loss-power table over
 *     (|w|, signed torque) from which P_el = T·w + P_loss (see motor.c for
 *     how the ADVISOR first-quadrant map is turned into losses).
 * Inline evaluators take w >= 0 ("wa") unless named otherwise; callers
 * check the speed limit themselves (pt__motor_flags()). */
#ifndef PT_COMPONENTS_MOTOR_H
#define PT_COMPONENTS_MOTOR_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/motor.h>

#include "components/component.h"
#include "components/locate.h"
#include "components/motor_query.h"
#include "core/table.h"

enum { PT_MOTOR_ENV_POWER = 0, PT_MOTOR_ENV_TABLE = 1 };

typedef struct pt_motor_spec {
    int env_kind; /* PT_MOTOR_ENV_* */
    /* power form */
    double rated_power_w, peak_power_w, base_speed_rad_s, max_speed_rad_s;
    /* table form: continuous curves over curve_speed (starting at 0) */
    double *curve_speed, *curve_torque, *curve_gen; /* curve_gen NULL: mirror; values <= 0 */
    size_t n_curve;
    double overtorque_factor;
    /* efficiency: constant (eta_const > 0, map_eta NULL) or map */
    double eta_const;
    double *map_speed, *map_torque, *map_eta; /* map_eta[i*n_mt + j] */
    size_t n_ms, n_mt;
    double inertia_kg_m2, time_constant_s, mass_kg;
} pt_motor_spec;

struct pt_motor {
    pt_motor_spec spec;
    double max_speed;
    double factor[2];           /* envelope factor on the continuous curves: {overtorque, 1} */
    double t_base[2], p_lim[2]; /* power form, per envelope */
    pt_tab1 mot, gen;           /* table form: continuous magnitudes (>= 0) */
    bool has_map;
    pt_tab2 loss;  /* loss power W over (|w|, signed torque), clamped */
    double eta;    /* constant efficiency when !has_map */
    double peak_torque[2], peak_power[2];
    bool shared_speed_axis; /* table envelope and loss map on the same speed nodes */
};

extern const pt_component_kind pt__motor_kind;

static inline double pt__motor_tab1(const pt_tab1 *t, double x)
{
    double f;
    size_t i = pt_locate_clamped(&t->x, x, &f);
    return t->y[i] + f * (t->y[i + 1] - t->y[i]);
}

static inline double pt__motor_tab2(const pt_tab2 *t, double x, double y)
{
    double fx, fy;
    size_t i = pt_locate_clamped(&t->x, x, &fx);
    size_t j = pt_locate_clamped(&t->y, y, &fy);
    const double *r0 = t->z + i * t->y.n + j;
    const double *r1 = r0 + t->y.n;
    double a = r0[0] + fy * (r0[1] - r0[0]);
    double b = r1[0] + fy * (r1[1] - r1[0]);
    return a + fx * (b - a);
}

/* Motoring / generating torque magnitude limits at wa in [0, max_speed]. */
static inline double pt__motor_tmot(const pt_motor *m, double wa, int env)
{
    if (m->spec.env_kind == PT_MOTOR_ENV_POWER) {
        double t = m->t_base[env];
        return wa * t > m->p_lim[env] ? m->p_lim[env] / wa : t;
    }
    return m->factor[env] * pt__motor_tab1(&m->mot, wa);
}

static inline double pt__motor_tgen(const pt_motor *m, double wa, int env)
{
    if (m->spec.env_kind == PT_MOTOR_ENV_POWER) return pt__motor_tmot(m, wa, env);
    return m->factor[env] * pt__motor_tab1(&m->gen, wa);
}

/* Electrical power at signed (w, T), finite for finite inputs; no checks
 * (paper 002 eq. 10; map: P_el = T·w + P_loss(|w|, T·sgn w)). */
static inline double pt__motor_pel(const pt_motor *m, double w, double t)
{
    double pm = t * w;
    if (!m->has_map) return pm > 0.0 ? pm / m->eta : pm * m->eta;
    double wa = fabs(w), ts = w < 0.0 ? -t : t;
    return pm + pt__motor_tab2(&m->loss, wa, ts);
}

/* Torque limit at wa in the direction of tq (motoring for tq >= 0):
 * one axis lookup for both curves, a select rather than a branch. */
static inline double pt__motor_limit(const pt_motor *m, double wa, double tq, int env)
{
    if (m->spec.env_kind == PT_MOTOR_ENV_POWER) return pt__motor_tmot(m, wa, env);
    double f;
    size_t i = pt_locate_clamped(&m->mot.x, wa, &f);
    const double *y = tq >= 0.0 ? m->mot.y : m->gen.y;
    return m->factor[env] * (y[i] + f * (y[i + 1] - y[i]));
}

/* PT_MOTOR_FLAG_* bits of (w, T) against the envelope. */
static inline int32_t pt__motor_flags(const pt_motor *m, double w, double t, int env)
{
    if (!isfinite(w) || !isfinite(t)) return PT_MOTOR_FLAG_INPUT;
    double wa = fabs(w);
    if (wa > m->max_speed) return PT_MOTOR_FLAG_SPEED;
    double tq = w < 0.0 ? -t : t;
    return fabs(tq) > pt__motor_limit(m, wa, tq, env) ? PT_MOTOR_FLAG_TORQUE : 0;
}

/* Electrical power and flags in one pass (the array fast path): when the
 * envelope curve and the loss map share their speed nodes the speed is
 * located once. Same results as pt__motor_pel() / pt__motor_flags(). */
static inline double pt__motor_pel_flags(const pt_motor *m, double w, double t, int env, int32_t *flags)
{
    if (!isfinite(w) || !isfinite(t)) {
        *flags = PT_MOTOR_FLAG_INPUT;
        return 0.0;
    }
    double wa = fabs(w), tq = w < 0.0 ? -t : t;
    if (!m->shared_speed_axis) {
        *flags = wa > m->max_speed ? PT_MOTOR_FLAG_SPEED
                                   : (fabs(tq) > pt__motor_limit(m, wa, tq, env) ? PT_MOTOR_FLAG_TORQUE : 0);
        return pt__motor_pel(m, w, t);
    }
    double fx, fy;
    size_t i = pt_locate_clamped(&m->loss.x, wa, &fx);
    const double *y = tq >= 0.0 ? m->mot.y : m->gen.y;
    double lim = m->factor[env] * (y[i] + fx * (y[i + 1] - y[i]));
    *flags = wa > m->max_speed ? PT_MOTOR_FLAG_SPEED : (fabs(tq) > lim ? PT_MOTOR_FLAG_TORQUE : 0);
    size_t j = pt_locate_clamped(&m->loss.y, tq, &fy);
    const double *r0 = m->loss.z + i * m->loss.y.n + j;
    const double *r1 = r0 + m->loss.y.n;
    double a = r0[0] + fy * (r0[1] - r0[0]);
    double b = r1[0] + fy * (r1[1] - r1[0]);
    return t * w + (a + fx * (b - a));
}

/* Torque for an electrical power at speed w (finite inputs, |w| <= max);
 * returns false when no torque in the envelope reaches it (*out is then the
 * envelope torque on that side, *reach the power there). */
bool pt__motor_torque_for_power(const pt_motor *m, double w, double p, int env, double *out, double *reach);

/* describe function for pt_check_json ("motor") */
pt_status pt__motor_describe(char *line, size_t cap, const cJSON *doc);

#endif
