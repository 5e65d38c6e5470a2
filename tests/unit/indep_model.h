/* The DP model of dpmodel.h written independently on the public API, for
 * tests that compare the built-in route with it: one (state, control) gives
 * fuel and battery power from the public operating point and the Rint step
 * of docs/models.md (paper 002 eq. 11-13). Controls are (u, gear). */
#ifndef PT_TEST_INDEP_MODEL_H
#define PT_TEST_INDEP_MODEL_H

#include <math.h>

#include <powertrain.h>

#include "components/battery.h"
#include "components/cycle.h"

typedef struct indep_base {
    const pt_powertrain *p;
    const pt_cycle *c;
    const pt_battery *b;
} indep_base;

static int32_t indep_step(const indep_base *d, int32_t k, double x, double u, int gear, double *xn, double *cost)
{
    double v, a, g;
    pt_cycle_step(&v, &a, &g, d->c, (size_t)k);
    double op[PT_OP_CHANNEL_COUNT];
    pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, d->p, v, a, g, gear, u);
    double dt = d->c->dt_s;
    *cost = op[PT_OP_FUEL_RATE] * dt;
    *xn = x;
    if (op[PT_OP_INFEASIBLE] != 0) return (int32_t)op[PT_OP_INFEASIBLE];
    double pb = op[PT_OP_BATTERY_POWER], voc, rd, rc, pmax, pmin;
    pt__battery_state(d->b, x, &voc, &rd, &rc);
    pt__battery_limits_at(d->b, voc, rd, rc, &pmax, &pmin);
    double r = pb >= 0 ? rd : rc;
    double disc = voc * voc - (4.0 * r) * pb;
    if (pb > pmax || pb < pmin || disc < 0) return PT_OP_BATTERY_LIMIT;
    double i = (voc - sqrt(disc)) * (0.5 / r); /* eq. 11 */
    double kf = i >= 0 ? -dt / (3600.0 * d->b->q_ah) : -d->b->eta_c * dt / (3600.0 * d->b->q_ah); /* eq. 12-13 */
    *xn = x + i * kf;
    return 0;
}

/* The public DP callback over indep_step (user_data: an indep_base). */
static int32_t indep_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                           void *ud)
{
    const indep_base *d = ud;
    for (size_t i = 0; i < n; ++i) inf[i] = indep_step(d, k, x[i], u[i], (int)u[n + i], &xn[i], &c[i]);
    return 0;
}

#endif
