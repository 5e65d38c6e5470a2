/* The traction source of paper 000's component matching (see model.h):
 * the motor's ratings and its peak-torque curve at the maximum speed, or
 * the engine's rating and full-load curve, with the coupler path between
 * it and the gearbox input. */
#include "powertrain/model.h"

#include "components/coupler.h"
#include "components/engine.h"
#include "components/motor.h"

void pt__powertrain_traction_source(const pt_powertrain *p, pt_traction_source *q)
{
    const pt_coupler *c = p->coupler;
    if (p->motor) {
        const pt_motor *m = p->motor;
        q->rated = m->peak_power[PT_MOTOR_CONTINUOUS];
        q->peak = m->peak_power[PT_MOTOR_PEAK];
        q->tmax = m->peak_torque[PT_MOTOR_PEAK];
        q->base = q->peak / q->tmax; /* end of the constant-torque range */
        q->wmax = m->max_speed;
        q->t_at_wmax = pt__motor_tmot(m, m->max_speed, PT_MOTOR_PEAK);
        q->s = c ? c->s2 : 1.0;
        q->eta_c = c ? c->eta2 : 1.0;
        q->mode = PT_DRIVE_ELECTRIC;
    } else {
        const pt_engine *e = p->engine;
        q->rated = q->peak = e->rated_power_w;
        q->base = e->rated_speed_w;
        q->wmax = e->max_w;
        q->tmax = 0.0;
        for (size_t i = 0; i < e->w.n; ++i)
            if (e->tmax[i] > q->tmax) q->tmax = e->tmax[i];
        q->t_at_wmax = pt__engine_tmax_at(e, e->max_w);
        q->s = c ? c->s1 : 1.0;
        q->eta_c = c ? c->eta1 : 1.0;
        q->mode = PT_DRIVE_ENGINE;
    }
}
