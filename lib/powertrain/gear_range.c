/* What one gear covers in a drive mode: the highest vehicle speed (the
 * first of the motor's and the engine's maximum speeds reflected through
 * coupler and gear, w_max / (S i) r; the planetary's from its speed
 * coupling, eq. 18 and 20) and the equivalent mass the wheels accelerate
 * (paper 001 eq. 1: m_eq + J_in i^2 eta / r^2). */
#include "powertrain/model.h"

#include <math.h>

#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"
#include "components/vehicle.h"

double pt__powertrain_equivalent_mass(const pt_powertrain *p, int g, bool engine_coupled, double eta)
{
    const pt_vehicle *v = p->vehicle;
    if (!p->add_inertias) return v->m_eq; /* a rotating-mass factor covers every rotating part (paper 000) */
    double i = p->gearbox->total[g];
    return v->m_eq + pt__powertrain_input_inertia(p, g, engine_coupled) * i * i * eta / (p->radius * p->radius);
}

void pt__powertrain_gear_limits(const pt_powertrain *p, pt_drive_mode mode, int g, double *vmax, int32_t *limit,
                               double *m_eq)
{
    if (pt__powertrain_speed_coupled(p)) {
        /* the gearbox sits between the engine and the carriers; eval_planetary
         * has no component inertias beyond the vehicle's own (its mass
         * factor, paper 002 eq. 2) */
        int32_t why;
        pt__powertrain_speed_range(p, mode, g, vmax, &why);
        *limit = why == PT_OP_MOTOR_SPEED_LIMIT ? PT_OP_MOTOR_SPEED_LIMIT : PT_OP_ENGINE_SPEED_LIMIT;
        *m_eq = p->vehicle->m_eq;
        return;
    }
    const pt_coupler *cp = p->coupler;
    double s1 = cp ? cp->s1 : 1.0, s2 = cp ? cp->s2 : 1.0;
    /* the motor of a parallel hybrid turns (and bounds the speed) in engine
     * mode too; the engine is declutched in electric mode */
    bool engine = (mode == PT_DRIVE_ENGINE || mode == PT_DRIVE_HYBRID) && p->engine;
    double i = p->gearbox->total[g];
    double w_in_max = HUGE_VAL;
    int32_t lim = 0;
    if (p->motor && p->motor->max_speed / s2 < w_in_max) {
        w_in_max = p->motor->max_speed / s2;
        lim = PT_OP_MOTOR_SPEED_LIMIT;
    }
    if (engine && p->engine->max_w / s1 < w_in_max) {
        w_in_max = p->engine->max_w / s1;
        lim = PT_OP_ENGINE_SPEED_LIMIT;
    }
    *vmax = w_in_max / i * p->radius;
    *limit = lim;
    *m_eq = pt__powertrain_equivalent_mass(p, g, engine, 1.0);
}
