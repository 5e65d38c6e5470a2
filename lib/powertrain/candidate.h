/* Internal: the operating point the rule-based strategy (control.c) asks of
 * each architecture for one wheel demand in one gear, held to the battery's
 * power limits and SOC window (candidate.c); the gears worth trying from
 * speeds alone; and the drive mode whose full-load force bounds the
 * powertrain. The backward simulation loops over steps and gears and calls
 * these; it decides no architecture's physics of its own. Not API. */
#ifndef PT_POWERTRAIN_CANDIDATE_H
#define PT_POWERTRAIN_CANDIDATE_H

#include <math.h>
#include <stdbool.h>

#include "components/battery_query.h"
#include "powertrain/control.h"
#include "powertrain/model.h"

/* The constants of a step loop over one powertrain and strategy. */
typedef struct pt_cand_ctx {
    const pt_powertrain *p;
    const pt_ems *ems;
    bool parallel;       /* torque_coupled or p2 */
    double lhv;          /* J/g of the engine's fuel, 0 without an engine */
    double s1, s2, eta1; /* coupler ratios and engine-path efficiency (1 without a coupler) */
    double launch;       /* engine launch speed: the larger of minimum running and idle */
} pt_cand_ctx;

/* One step's demand at the wheels and the battery's state and limits. */
typedef struct pt_demand {
    double v, w, t, dw, p_wheel, soc, voc, inv_voc, rdis, rchg, pmax, pmin;
    bool window_binds; /* the SOC window, not the power limit, sets pmax */
    bool standstill, electric;
} pt_demand;

/* One candidate point. */
typedef struct pt_cand {
    pt_op op;
    int g;
    double u, pb, i, r, cost;
    double shed; /* electrical demand the battery could not supply (W; a battery-limited miss) */
    int reason;  /* 0 feasible */
    int tier;    /* 0: the strategy's point; 1: a fallback (used only when no gear has a tier-0 point) */
} pt_cand;

void pt__cand_init(pt_cand_ctx *c, const pt_powertrain *p, const pt_ems *ems);

/* The demand of a step at speed v (m/s), acceleration a, grade, turn radius
 * and terrain (pt_powertrain_wheel_turn; a skid or rollover still gives the
 * finite demand) from SOC soc over dt: the battery's state, its power limits
 * narrowed to the SOC window (pt__battery_window_limits), and whether the
 * strategy drives a parallel hybrid electrically (st is updated). */
static inline void pt__cand_demand(const pt_cand_ctx *c, pt_demand *x, pt_ems_state *st, double v, double a,
                                  double grade, double turn_radius, int32_t terrain, double soc, double dt)
{
    const pt_powertrain *p = c->p;
    const pt_battery *bat = p->battery;
    x->v = v;
    (void)pt_powertrain_wheel_turn(p, v, a, grade, turn_radius, terrain, &x->w, &x->t, &x->dw);
    x->standstill = x->w == 0.0 && x->dw <= 0.0;
    x->p_wheel = x->t * x->w;
    x->soc = soc;
    if (bat) {
        pt__battery_at(bat, soc, &x->voc, &x->rdis, &x->rchg, &x->pmax, &x->pmin);
        double pmax_power = x->pmax;
        pt__battery_window_limits(bat, soc, dt, x->voc, x->rdis, x->rchg, &x->pmax, &x->pmin); /* SOC stays in it */
        x->window_binds = x->pmax < pmax_power;
        x->inv_voc = 1.0 / x->voc;
    } else {
        x->voc = x->inv_voc = x->rdis = x->rchg = 0.0;
        x->window_binds = false;
        x->pmax = HUGE_VAL;
        x->pmin = -HUGE_VAL;
    }
    x->electric = c->parallel && !x->standstill && pt__ems_parallel_electric(c->ems, st, x->v, x->p_wheel, soc);
    pt__ems_update(c->ems, st, soc);
}

/* The strategy's candidate in gear index g (feasible if out->reason == 0);
 * its cost is fuel power plus the equivalence factor times the battery's
 * chemical power. */
void pt__cand_gear(const pt_cand_ctx *c, const pt_demand *x, pt_ems_state *st, int g, pt_cand *out);

/* Gears not worth evaluating (bit g set), from speeds alone; never all. */
unsigned pt__cand_prescreen(const pt_cand_ctx *c, const pt_demand *x);

/* a is better than b (lower tier, else lower cost beyond round-off). */
bool pt__cand_better(const pt_cand *a, const pt_cand *b);

/* The battery cannot supply the demand in gear g (out->pb > pmax): the
 * largest share in [0, 1] of the positive wheel torque the battery can
 * supply, evaluated into *out (else the battery gives pmax and out->shed
 * the rest). Returns the share. */
double pt__cand_battery_limited(const pt_cand_ctx *c, const pt_demand *x, int g, pt_cand *out);

/* The battery current of the chosen point (paper 002 eq. 11), into out->i, out->r. */
static inline void pt__cand_battery_current(const pt_cand_ctx *c, const pt_demand *x, pt_cand *out)
{
    if (c->p->battery) {
        out->r = out->pb >= 0.0 ? x->rdis : x->rchg;
        out->i = pt__battery_current_rint(x->voc, out->r, out->pb);
    } else {
        out->r = out->i = 0.0;
    }
}

#endif
