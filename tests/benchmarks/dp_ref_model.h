/* The yardstick problem of bench_dp: a DPM-style parallel hybrid of our own
 * on the first 661 s of UDDS (661 stages of 1 s), state = SOC, control = the
 * torque split u in [-1, 1] (motor share of the gearbox input torque; u < 0
 * charges from the engine, u = 1 electric). Shared by the hand-written
 * reference solver (dp_reference.c) and the callback models of bench_dp, so
 * both solve the same problem with the same arithmetic.
 *
 * Physics (textbook quasi-static, Guzzella & Sciarretta, "Vehicle
 * Propulsion Systems", 3rd ed.): road load F = m a + m g c_r + rho/2 cd A v^2
 * (eq. 2.1-2.5) at the step's mean speed; gear by speed (highest gear with
 * the engine above 105 rad/s); gearbox efficiency on the power flow; engine
 * by the Willans line P_fuel = (w T + P_0(w)) / e (eq. 3.2) with a full-load
 * torque curve; motor of constant efficiency with torque and power limits;
 * battery Rint (eq. 4.37): I = (Voc - sqrt(Voc^2 - 4 R P)) / (2 R),
 * SOC+ = SOC - I dt / Q. Everything but the battery step depends on
 * (stage, control) only and is tabulated once. */
#ifndef BENCH_DP_REF_MODEL_H
#define BENCH_DP_REF_MODEL_H

#include <math.h>
#include <stdint.h>
#include <stdlib.h>

#include <powertrain.h>

enum { REF_STAGES = 661, REF_CONTROLS = 21 };

typedef struct ref_problem {
    int32_t N, nu;
    double dt, dtq, i_max;   /* step s, dt / Q (1/A), current limit A */
    double *p_b, *fuel;      /* N * nu: battery power W (NaN: infeasible) and fuel g */
    double u[REF_CONTROLS];  /* the splits */
} ref_problem;

/* Open-circuit voltage and resistance at a state of charge. */
static inline double ref_voc(double soc) { return 300.0 + 40.0 * soc; }
static inline double ref_r(double soc) { return 0.12 + 0.06 * (1.0 - soc); }

/* Per-state constants of the battery step (per grid node, or at any x). */
typedef struct ref_cell {
    double voc, voc2, r4, inv2r;
} ref_cell;

static inline ref_cell ref_cell_at(double soc)
{
    ref_cell c;
    double r = ref_r(soc);
    c.voc = ref_voc(soc);
    c.voc2 = c.voc * c.voc;
    c.r4 = 4.0 * r;
    c.inv2r = 1.0 / (2.0 * r);
    return c;
}

/* The battery step: next SOC, or NaN beyond the battery's limits. */
static inline double ref_step(const ref_cell *c, double soc, double p, double dtq, double i_max)
{
    double disc = c->voc2 - c->r4 * p;
    if (!(disc >= 0.0)) return (double)NAN;
    double cur = (c->voc - sqrt(disc)) * c->inv2r;
    if (!(fabs(cur) <= i_max)) return (double)NAN;
    return soc - cur * dtq;
}

/* The stage tables from the first REF_STAGES steps of UDDS. */
static inline int ref_build(ref_problem *p)
{
    pt_cycle *cy = NULL;
    if (pt_cycle_new_builtin(&cy, "UDDS") != PT_OK) return -1;
    size_t all = pt_cycle_sample_count(cy), needed;
    double *v = malloc(all * sizeof *v);
    pt_cycle_column(v, all, &needed, cy, PT_CYCLE_COL_SPEED_M_S);
    pt_cycle_free(cy);
    const int32_t N = REF_STAGES, nu = REF_CONTROLS;
    p->N = N;
    p->nu = nu;
    p->dt = 1.0;
    p->dtq = p->dt / (6.5 * 3600.0);
    p->i_max = 150.0;
    p->p_b = malloc((size_t)N * nu * sizeof *p->p_b);
    p->fuel = malloc((size_t)N * nu * sizeof *p->fuel);
    for (int32_t j = 0; j < nu; ++j) p->u[j] = -1.0 + 2.0 * j / (nu - 1);
    const double m = 1500.0, g = 9.81, cr = 0.012, rho_cda = 1.2 * 0.3 * 2.2, rw = 0.31;
    const double ratios[5] = {3.5, 2.1, 1.4, 1.0, 0.8}, fd = 4.0, eta_g = 0.95;
    const double eta_m = 0.9, tm_max = 200.0, pm_max = 30e3, p_aux = 300.0;
    const double e_w = 0.4, lhv = 42.7e3; /* Willans efficiency; J/g */
    for (int32_t k = 0; k < N; ++k) {
        double v0 = v[k], v1 = v[k + 1], vm = 0.5 * (v0 + v1), a = (v1 - v0) / p->dt;
        double f = m * a + (vm > 0 ? m * g * cr : 0.0) + 0.5 * rho_cda * vm * vm;
        double ww = vm / rw, tw = f * rw;
        int gear = 0;
        for (int i = 4; i >= 0; --i)
            if (ww * ratios[i] * fd >= 105.0) {
                gear = i;
                break;
            }
        double ig = ratios[gear] * fd, w = ww * ig;
        double t = tw > 0 ? tw / (ig * eta_g) : tw * eta_g / ig; /* gearbox input torque */
        double te_max = 90.0 + 70.0 * (w / 300.0) - 35.0 * (w / 300.0) * (w / 300.0);
        double tm_lim = w > 0 ? fmin(tm_max, pm_max / w) : tm_max;
        for (int32_t j = 0; j < nu; ++j) {
            double u = p->u[j], tm = u * t, te = t - tm, pb = (double)NAN, fu = 0.0;
            int ok = fabs(tm) <= tm_lim && w <= 600.0;
            if (t < 0 && u < 0) ok = 0;             /* braking: the motor does not drive */
            if (te > 0) ok = ok && te <= te_max;    /* engine on */
            if (ok) {
                double pm = w * tm;
                pb = (pm > 0 ? pm / eta_m : pm * eta_m) + p_aux;
                if (te > 0) fu = (w * te + 0.004 * w * w * w / 300.0 + 600.0) / e_w / lhv * p->dt;
            }
            p->p_b[(size_t)k * nu + j] = pb;
            p->fuel[(size_t)k * nu + j] = ok ? fu : (double)NAN;
        }
    }
    free(v);
    return 0;
}

static inline void ref_free(ref_problem *p)
{
    free(p->p_b);
    free(p->fuel);
}

#endif
