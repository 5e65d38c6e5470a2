/* The energy audit of a quasi-static run (see audit.h): the flows of the
 * operating point (pt__powertrain_eval) through the gearbox, coupler paths,
 * motor, generator, clutch, brakes, inertias and battery (Rint: R I^2 and the
 * coulombic loss of charging, paper 002 eq. 11-13), component by component
 * as the architecture connects them. */
#include "powertrain/audit.h"

#include <math.h>

#include "components/battery.h"
#include "components/clutch.h"
#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"

/* Engine coupled to the gearbox input (speed w1 = s1 w_in) through the
 * clutch: reconstruct the flows of the model's engine_drive from the
 * operating point; returns the torque delivered to the coupler input. */
static double audit_engine_drive(pt_audit *A, const pt_powertrain *p, double launch, const pt_op *op, double w1,
                                 double dw1, double dt)
{
    const pt_engine *e = p->engine;
    double te = op->v[PT_OP_ENGINE_TORQUE], we = op->v[PT_OP_ENGINE_SPEED];
    double tc = te - (we > 0.0 ? p->acc_mech_w / we : 0.0); /* into the clutch */
    double ta = tc;
    if (p->clutch && p->clutch->eta < 1.0) {
        ta = tc * p->clutch->eta;
        A->clutch += (tc - ta) * we * dt;
    }
    if (w1 < launch) { /* slipping clutch */
        A->clutch += ta * (we - w1) * dt;
        return ta;
    }
    double je = p->add_inertias ? e->inertia_kg_m2 * dw1 : 0.0;
    A->inertia += je * w1 * dt;
    return ta - je;
}

/* One step's flows at wheel speed w, acceleration dw and open-circuit voltage voc. */
static void audit_step(pt_audit *A, const pt_cand_ctx *cc, const pt_cand *c, double w, double dw, double voc,
                       double dt)
{
    const pt_powertrain *p = cc->p;
    const pt_op *op = &c->op;
    const pt_gearbox *gb = p->gearbox;
    int g = c->g;
    double t = op->v[PT_OP_WHEEL_TORQUE], b = op->v[PT_OP_BRAKE_TORQUE];
    double pw = t * w;
    if (pw > 0.0) A->traction += pw * dt;
    else A->braking += pw * dt;
    A->brakes += b * w * dt;
    double t_go = t + b, w_in, t_gi, ratio = gb->has_cvt ? pt__powertrain_ratio(p, g, w, t) : gb->total[g]; /* a CVT's as the model set it */
    pt__gb_input_at(gb, g, ratio, w, t_go, &w_in, &t_gi);
    A->gearbox += (t_gi * w_in - t_go * w) * dt;
    double dw_in = dw * ratio;
    double jgb = p->add_inertias ? gb->inertia[g] * dw_in : 0.0;
    A->inertia += jgb * w_in * dt;
    /* the model's branch: its gearbox input torque from the demand */
    double w_m, t_m;
    pt__gb_input_at(gb, g, ratio, w, t, &w_m, &t_m);
    double T_model = t_m + jgb;
    bool standstill = w == 0.0 && dw <= 0.0;
    bool on = op->v[PT_OP_ENGINE_ON] > 0.5;
    double we = op->v[PT_OP_ENGINE_SPEED], te = op->v[PT_OP_ENGINE_TORQUE];
    if (on) {
        A->shaft += te * we * dt;
        if (we > 0.0) A->accessories += p->acc_mech_w * dt;
        A->fuel += op->v[PT_OP_FUEL_RATE] * p->engine->lhv_j_g * dt;
    }
    if (p->motor) {
        double tm = op->v[PT_OP_MOTOR_TORQUE], wm = op->v[PT_OP_MOTOR_SPEED];
        A->motor += (op->v[PT_OP_MOTOR_POWER] - tm * wm) * dt;
        const pt_coupler *cp = p->coupler;
        double s2 = cp ? cp->s2 : 1.0, eta2 = cp ? cp->eta2 : 1.0;
        double jm = p->add_inertias ? p->motor->spec.inertia_kg_m2 * s2 * dw_in : 0.0;
        A->inertia += jm * wm * dt;
        if (cp) {
            double t2 = tm - jm;
            A->coupler += (t2 * wm - pt__cp_path_out(s2, eta2, t2, wm) * w_in) * dt;
        }
    }
    switch (p->arch) {
    case PT_ARCH_SERIES:
        if (on) A->generator += (te * we - (we > 0.0 ? p->acc_mech_w : 0.0) + op->v[PT_OP_GENERATOR_POWER]) * dt;
        break;
    case PT_ARCH_CONVENTIONAL:
        if (on && gb->has_tc && pt__powertrain_tc_slips(p, g, standstill ? 0.0 : w, standstill ? 0.0 : w_in, standstill ? 0.0 : T_model)) {
            A->clutch += op->v[PT_OP_CLUTCH_LOSS] * dt; /* the slipping torque converter (eq. TC3) */
            break;
        }
        if (!on || standstill) break;
        if (T_model >= 0.0) {
            audit_engine_drive(A, p, cc->launch, op, w_in, dw_in, dt);
        } else if (w_in >= p->engine->idle_w) { /* coupled under fuel cut-off: engine inertia */
            A->inertia += (p->add_inertias ? p->engine->inertia_kg_m2 * dw_in : 0.0) * w_in * dt;
        }
        break;
    case PT_ARCH_TORQUE_COUPLED:
    case PT_ARCH_P2:
        if (on && !standstill && T_model >= 0.0) {
            const pt_coupler *cp = p->coupler;
            double s1 = cp ? cp->s1 : 1.0, eta1 = cp ? cp->eta1 : 1.0;
            double w1 = s1 * w_in;
            double t1 = audit_engine_drive(A, p, cc->launch, op, w1, s1 * dw_in, dt);
            if (cp) A->coupler += (t1 * w1 - pt__cp_path_out(s1, eta1, t1, w1) * w_in) * dt;
        }
        break;
    case PT_ARCH_BEV:
    case PT_ARCH_PLANETARY: break; /* planetary: refused by pt_backward_new */
    }
    if (p->battery) {
        double i = c->i;
        A->accessories += (p->acc_elec_w - c->shed) * dt;
        A->battery += (voc * i - c->pb) * dt; /* = R I^2 within the battery's maximum power */
        A->chem += voc * i * dt;
        double eta = i >= 0.0 ? 1.0 : p->battery->eta_c;
        A->stored -= voc * eta * i * dt;
        A->coulombic += i < 0.0 ? -voc * i * (1.0 - eta) * dt : 0.0;
    }
}

double pt__audit_commit(pt_audit *A, const pt_cand_ctx *cc, const pt_demand *x, pt_cand *c, double dt)
{
    pt__cand_battery_current(cc, x, c);
    audit_step(A, cc, c, x->w, x->dw, x->voc, dt);
    const pt_battery *b = cc->p->battery;
    return b ? pt__battery_next_soc(b, x->soc, c->i, dt) : x->soc;
}

void pt__audit_starts(pt_audit *A, const pt_powertrain *p, double starts)
{
    A->start = starts * p->start_fuel_g * (p->engine ? p->engine->lhv_j_g : 0.0);
    A->fuel += A->start;
}

double pt__audit_residual(const pt_audit *A, double *rel_error)
{
    double sinks = A->traction + A->braking + A->gearbox + A->coupler + A->motor + A->generator + A->battery +
                   A->clutch + A->brakes + (A->fuel - A->shaft) + A->accessories + A->inertia;
    double residual = A->fuel + A->chem - sinks;
    /* relative to the energy that flowed: fuel, the battery's chemical energy and
     * the wheels' both ways (a descent with a full battery has only braking) */
    double scale = A->fuel + fabs(A->chem) + fabs(A->traction) + fabs(A->braking) + A->battery;
    *rel_error = scale > 0.0 ? fabs(residual) / scale : fabs(residual);
    return residual;
}
