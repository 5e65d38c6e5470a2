/* The rule-based strategy's operating point of each architecture for one
 * wheel demand in one gear (docs/models.md "Backward simulation"): the
 * control value the strategy asks for (control.c), the operating point
 * there (pt__powertrain_eval), held to the battery's power limits and SOC
 * window by false position on the control, with the fallbacks of a
 * parallel hybrid (engine alone, then electric); the battery current by
 * Rint (paper 002 eq. 11). See candidate.h. */
#include "powertrain/candidate.h"

#include <math.h>

#include "components/battery.h"
#include "components/clutch.h"
#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"

void pt__cand_init(pt_cand_ctx *c, const pt_powertrain *p, const pt_ems *ems)
{
    c->p = p;
    c->ems = ems;
    c->parallel = pt__powertrain_parallel(p);
    c->lhv = p->engine ? p->engine->lhv_j_g : 0.0;
    c->s1 = p->coupler ? p->coupler->s1 : 1.0;
    c->s2 = p->coupler ? p->coupler->s2 : 1.0;
    c->eta1 = p->coupler ? p->coupler->eta1 : 1.0;
    c->launch = pt__powertrain_launch_speed(p);
}

static void eval_u(const pt_cand_ctx *s, const pt_demand *x, int g, double u, pt_cand *c)
{
    const pt_powertrain *p = s->p;
    pt__powertrain_eval(p, x->w, x->t, x->dw, g, u, &c->op);
    c->g = g;
    c->u = u;
    c->tier = 0;
    c->shed = 0.0;
    double pb = c->op.v[PT_OP_BATTERY_POWER];
    int reason = (int)c->op.v[PT_OP_INFEASIBLE];
    double fuel = c->op.v[PT_OP_FUEL_RATE] * s->lhv;
    c->pb = pb;
    if (p->battery) {
        if (!reason && (pb > x->pmax || pb < x->pmin))
            reason = PT_OP_BATTERY_LIMIT; /* beyond its power limits or its SOC window */
        /* the chemical power V_oc I = P + R I^2, I ~ P / V_oc: within 1e-3 relative at the
         * power limits and exact at P = 0; the current itself is solved for the chosen point */
        double r = pb >= 0.0 ? x->rdis : x->rchg, ia = pb * x->inv_voc;
        double chem = pb + r * ia * ia;
        c->cost = p->engine ? fuel + s->ems->equivalence_factor * chem : chem;
    } else {
        c->cost = fuel;
    }
    c->reason = reason;
}


/* The largest u in [lo, hi] (P decreasing in u: regeneration) or smallest
 * (increasing) for which the battery power stays within [pmin, pmax]: the
 * Illinois variant of false position on the limit that c (at u = from)
 * violates, towards `to` (assumed within the limit). */
static void solve_battery(const pt_cand_ctx *s, const pt_demand *x, int g, double from, double to, pt_cand *c)
{
    double limit = c->pb > x->pmax ? x->pmax : x->pmin;
    double ua = from, fa = c->pb - limit;
    pt_cand b;
    eval_u(s, x, g, to, &b);
    double ub = to, fb = b.pb - limit;
    if (fa * fb > 0.0 || b.reason) { /* `to` violates too: nothing better */
        if (!b.reason) *c = b;
        return;
    }
    /* the feasible end in `keep`, the latest trial in `m` (swapped, never copied) */
    pt_cand buf, *keep = &b, *m = &buf;
    int side = 0;
    for (int it = 0; it < 40 && fabs(fb) > 1e-9 * (fabs(limit) + 1.0); ++it) {
        double um = ub - fb * (ub - ua) / (fb - fa);
        eval_u(s, x, g, um, m);
        double fm = m->pb - limit;
        if (fm * fb > 0.0 || fm == 0.0) { /* same side as the feasible end */
            ub = um;
            fb = fm;
            if (!m->reason || m->reason == PT_OP_BATTERY_LIMIT) {
                pt_cand *t = keep;
                keep = m;
                m = t;
            }
            if (side == 1) fa *= 0.5;
            side = 1;
        } else {
            ua = um;
            fa = fm;
            if (side == -1) fb *= 0.5;
            side = -1;
        }
        if (fabs(ub - ua) < 1e-12) break;
    }
    *c = *keep;
}

/* A step the battery cannot supply in gear g (c->pb > pmax at the demand):
 * the largest share lambda in [0, 1] of the positive wheel torque whose
 * point stays within the battery's limits (bisection, 1e-9), evaluated into
 * *c; if even coasting (lambda = 0) draws more, the battery gives pmax and
 * the rest of the electrical demand goes unsupplied (c->shed). Returns
 * lambda; the energy audit closes on the point delivered. */
double pt__cand_battery_limited(const pt_cand_ctx *s, const pt_demand *x, int g, pt_cand *c)
{
    pt_demand y = *x;
    double lo = 0.0, hi = 1.0;
    if (x->t > 0.0) {
        y.t = 0.0;
        y.p_wheel = 0.0;
        eval_u(s, &y, g, c->u, c);
        if (c->pb <= x->pmax) {
            pt_cand m;
            for (int it = 0; it < 60 && hi - lo > 1e-9; ++it) {
                double mid = 0.5 * (lo + hi);
                y.t = mid * x->t;
                y.p_wheel = y.t * y.w;
                eval_u(s, &y, g, c->u, &m);
                if (m.pb <= x->pmax) {
                    lo = mid;
                    *c = m;
                } else {
                    hi = mid;
                }
            }
            return lo;
        }
    }
    c->shed = c->pb - x->pmax;
    c->pb = x->pmax;
    return 0.0;
}

/* Largest gearbox-input torque of the engine path (through clutch and coupler). */
static double engine_path_max(const pt_cand_ctx *s, double w_in, double dw_in)
{
    const pt_powertrain *p = s->p;
    const pt_engine *e = p->engine;
    double s1 = s->s1, launch = s->launch;
    double w1 = s1 * w_in;
    if (w1 > e->max_w) return 0.0;
    double we = w1 < launch ? launch : w1;
    double te = pt__engine_tmax_at(e, we) - p->acc_mech_w / we;
    if (p->clutch && p->clutch->eta < 1.0) te *= p->clutch->eta;
    if (w1 >= launch && p->add_inertias) te -= e->inertia_kg_m2 * s1 * dw_in;
    if (!(te > 0.0)) return 0.0;
    return pt__cp_path_out(s1, s->eta1, te, w1) * (1.0 - 1e-9); /* a hair inside full load */
}

/* A parallel hybrid's candidate (torque_coupled, p2): electric launch,
 * regeneration, the strategy's split in HEV mode (assist beyond the engine
 * path's full load), held to the battery; then the fallbacks. */
static void parallel_candidate(const pt_cand_ctx *s, const pt_demand *x, pt_ems_state *st, int g, pt_cand *c)
{
    const pt_powertrain *p = s->p;
    const pt_gearbox *gb = p->gearbox;
    const pt_ems *e = s->ems;
    double w_in, t_in, dw_in = x->dw * gb->total[g];
    pt__gb_input(gb, g, x->w, x->t, &w_in, &t_in);
    double jgb = p->add_inertias ? gb->inertia[g] * dw_in : 0.0;
    if (x->standstill) {
        eval_u(s, x, g, 1.0, c);
        return;
    }
    double T3 = t_in + jgb;
    if (T3 < 0.0) { /* braking: regenerate the share, within the charge limit */
        eval_u(s, x, g, e->regen_share, c);
        if (c->pb < x->pmin && c->u > 0.0) solve_battery(s, x, g, c->u, 0.0, c);
        return;
    }
    if (x->electric) {
        eval_u(s, x, g, 1.0, c);
        if (!c->reason) return;
    }
    /* from here on u = 1 is known infeasible when the strategy asked for EV */
    double t31max = engine_path_max(s, w_in, dw_in);
    double assist = t31max > 0.0 && T3 > 0.0 ? 1.0 - t31max / T3 : 1.0;
    if (assist > 1.0) assist = 1.0;
    double u = pt__ems_parallel_hybrid_u(e, st, w_in, T3, t31max, x->soc);
    if (!(x->electric && u == 1.0)) eval_u(s, x, g, u, c); /* else c holds that point already */
    if (c->reason == PT_OP_BATTERY_LIMIT) {
        if (c->pb > x->pmax && u > assist) solve_battery(s, x, g, u, assist > 0.0 ? assist : 0.0, c);
        else if (c->pb < x->pmin && u < 0.0) solve_battery(s, x, g, u, 0.0, c);
    }
    if (x->electric) c->tier = 1; /* the strategy asked for EV: another gear that can do it wins */
    if (!c->reason) return;
    /* fallbacks: engine alone (or at full load with assist), then electric */
    const double alt[3] = {assist > 0.0 ? assist : 0.0, 0.0, 1.0};
    for (int k = 0; k < 3; ++k) {
        if (alt[k] == u || (alt[k] == 1.0 && x->electric)) continue;
        pt_cand a;
        eval_u(s, x, g, alt[k], &a);
        if (!a.reason) {
            *c = a;
            c->tier = 1;
            return;
        }
    }
}

/* The strategy's candidate in gear g (feasible if c->reason == 0). */
void pt__cand_gear(const pt_cand_ctx *s, const pt_demand *x, pt_ems_state *st, int g, pt_cand *c)
{
    const pt_powertrain *p = s->p;
    const pt_gearbox *gb = p->gearbox;
    const pt_ems *e = s->ems;
    double w_in, t_in, dw_in = x->dw * gb->total[g];
    pt__gb_input(gb, g, x->w, x->t, &w_in, &t_in);
    switch (p->arch) {
    case PT_ARCH_CONVENTIONAL: eval_u(s, x, g, 0.0, c); return;
    case PT_ARCH_BEV: {
        double T = t_in + (p->add_inertias ? (gb->inertia[g] + p->motor->spec.inertia_kg_m2) * dw_in : 0.0);
        bool brake = !x->standstill && T < 0.0;
        eval_u(s, x, g, brake ? e->regen_share : 1.0, c);
        if (brake && c->pb < x->pmin && c->u > 0.0) solve_battery(s, x, g, c->u, 0.0, c);
        return;
    }
    case PT_ARCH_SERIES: {
        if (!x->standstill && x->t < 0.0) { /* braking: genset off, regenerate */
            eval_u(s, x, g, e->regen_share, c);
            if (c->pb < x->pmin && c->u > 0.0) solve_battery(s, x, g, c->u, 0.0, c);
            return;
        }
        eval_u(s, x, g, 0.0, c); /* genset off: the bus demand */
        double u = pt__ems_series_u(e, st, p, x->p_wheel, c->pb, x->soc, x->standstill);
        if (u != 0.0) eval_u(s, x, g, u, c);
        if (c->pb > x->pmax && c->u < 1.0) solve_battery(s, x, g, c->u, 1.0, c);
        else if (c->pb < x->pmin && c->u > 0.0) solve_battery(s, x, g, c->u, 0.0, c);
        return;
    }
    case PT_ARCH_TORQUE_COUPLED:
    case PT_ARCH_P2: break;
    case PT_ARCH_PLANETARY: return; /* refused by pt_backward_new */
    }
    parallel_candidate(s, x, st, g, c);
}

/* Gears not worth evaluating (bit g set), decided from speeds alone: a
 * motor that is always coupled (bev, series, p2, torque_coupled) beyond its
 * maximum speed, an engine that must run beyond its maximum speed; and,
 * where some gear lets a running engine turn at or above its launch speed,
 * the gears that would slip the clutch (they waste the slip power). Never
 * all gears: the caller's miss logic handles what remains infeasible. */
unsigned pt__cand_prescreen(const pt_cand_ctx *s, const pt_demand *x)
{
    const pt_powertrain *p = s->p;
    const pt_gearbox *gb = p->gearbox;
    double s1 = s->s1, s2 = s->s2, launch = s->launch;
    bool engine_runs = p->arch == PT_ARCH_CONVENTIONAL || (s->parallel && !x->electric && x->t > 0.0);
    /* the limits as locals (the loop reloads nothing); HUGE_VAL: no limit */
    double motor_max = p->motor && p->arch != PT_ARCH_CONVENTIONAL ? p->motor->max_speed : HUGE_VAL;
    bool engine = p->engine && engine_runs;
    double engine_max = engine ? p->engine->max_w : HUGE_VAL;
    unsigned skip = 0, slip = 0;
    bool some_above = false;
    int n = gb->n < 32 ? gb->n : 32;
    for (int g = 0; g < n; ++g) {
        double w_in = x->w * gb->total[g];
        bool bad = s2 * w_in > motor_max;
        if (engine) {
            double w1 = s1 * w_in;
            if (w1 > engine_max) bad = true;
            else if (w1 < launch) slip |= 1u << g;
            else if (!bad) some_above = true;
        }
        if (bad) skip |= 1u << g;
    }
    if (some_above) skip |= slip;
    unsigned all = gb->n >= 32 ? ~0u : (1u << gb->n) - 1u;
    return (skip & all) == all ? 0u : skip;
}

bool pt__cand_better(const pt_cand *c, const pt_cand *best)
{
    return c->tier < best->tier || (c->tier == best->tier && c->cost < best->cost - 1e-9 * fabs(best->cost));
}
