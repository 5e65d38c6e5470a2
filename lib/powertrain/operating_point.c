/* The quasi-static operating point of every architecture (backward: from the
 * wheel demand to the power sources) and the full-load tractive force.
 *
 * Torque balance at each shaft, paper 001 eq. 1 with the inertia terms
 * J w' where the vehicle has no rotating-mass factor; gearbox and coupler
 * efficiencies by power-flow direction; the motor's electrical power by
 * paper 002 eq. 10; engine fuel from its map or Willans model. */
#include "powertrain/model.h"

#include <math.h>
#include <string.h>

#include "components/battery.h"
#include "components/clutch.h"
#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"
#include "components/planetary.h"
#include "components/vehicle.h"

enum { ENV_PEAK = 0 };

static double clamp01(double u) { return u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u); }

int pt__powertrain_gears(const pt_powertrain *p) { return p->gearbox->n; }

void pt__powertrain_wheel(const pt_powertrain *p, double speed, double accel, double grade, double *w, double *t,
                         double *dw)
{
    *w = speed / p->radius;
    *dw = accel / p->radius;
    *t = pt__vehicle_force_(p->vehicle, speed, accel, grade) * p->radius;
}

pt_status pt_powertrain_wheel_turn(const pt_powertrain *p, double speed, double accel, double grade, double radius,
                                   int32_t terrain, double *w, double *t, double *dw)
{
    const pt_vehicle *v = p->vehicle;
    if (v->body != PT_VEHICLE_TRACKED || (radius == 0.0 && terrain == 0)) {
        pt__powertrain_wheel(p, speed, accel, grade, w, t, dw);
        return PT_OK;
    }
    if (terrain < 0 || terrain >= v->nterrain) terrain = 0;
    double fo, fi, power;
    const char *why;
    pt_status s = pt__vehicle_track_(&fo, &fi, &power, v, speed, accel, grade, radius, &v->terrain[terrain], &why);
    *w = speed / p->radius;
    *dw = accel / p->radius;
    /* The sprocket demand is the whole track power of paper 002 eq. 2-3,
     * steering included: P = F_o V_o + F_i V_i, V_o,i = V (1 +- B/(2R)), i.e.
     * (F_o + F_i) V + (F_o - F_i) V B/(2R). It is given as the equivalent
     * torque at the drive speed V/r (P r / V, its limit at V = 0), shared by
     * the sides, so every analysis gets it; R -> inf gives (F_o + F_i) r. */
    *t = pt__vehicle_track_drive_force_(v, fo, fi, radius) * p->radius;
    return s;
}

/* ---- the power sources ------------------------------------------------------ */

/* Engine at (w, T): fuel and feasibility; the mechanical accessories are
 * added to T. Returns the reason (0 feasible). */
static int engine_point(const pt_powertrain *p, double w, double *T, double *fuel)
{
    const pt_engine *e = p->engine;
    if (w > 0.0) *T += p->acc_mech_w / w;
    if (!(w <= e->max_w)) return PT_OP_ENGINE_SPEED_LIMIT;
    if (!(w >= e->stall_w)) return PT_OP_ENGINE_SPEED_LIMIT;
    if (pt__engine_fuel_point(e, w, *T, fuel) != 0) {
        *fuel = pt__engine_fuel_raw(e, w, *T);
        return PT_OP_ENGINE_TORQUE_LIMIT;
    }
    return PT_OP_FEASIBLE;
}

/* Idling engine (standstill, or decoupled while braking/creeping). */
static void engine_idle(const pt_powertrain *p, pt_op *op)
{
    double T = 0.0, fuel = 0.0;
    int r = engine_point(p, p->engine->idle_w, &T, &fuel);
    op->v[PT_OP_ENGINE_SPEED] = p->engine->idle_w;
    op->v[PT_OP_ENGINE_TORQUE] = T;
    op->v[PT_OP_FUEL_RATE] = fuel;
    op->v[PT_OP_ENGINE_ON] = 1;
    if (r) op->v[PT_OP_INFEASIBLE] = r;
}

/* Peak torque magnitude of a motor at signed speed w for a torque of sign
 * s (+1 or -1): the motoring envelope where the torque drives the rotor in
 * its direction of rotation (T w > 0, or T >= 0 at rest), else the
 * generating one. Speeds are negative only on the planetary's sun. */
static double motor_cap(const pt_motor *m, double w, double s)
{
    double wa = fabs(w);
    return (w < 0.0 ? -s : s) >= 0.0 ? pt__motor_tmot(m, wa, ENV_PEAK) : pt__motor_tgen(m, wa, ENV_PEAK);
}

/* Motor delivering T at w: limits and electrical power. */
static int motor_point(const pt_motor *m, double w, double T, double *p_el)
{
    double wa = fabs(w);
    *p_el = pt__motor_pel(m, w, T);
    if (!(wa <= m->max_speed)) return PT_OP_MOTOR_SPEED_LIMIT;
    if (fabs(T) > motor_cap(m, w, T >= 0.0 ? 1.0 : -1.0) * (1.0 + 1e-12)) return PT_OP_MOTOR_TORQUE_LIMIT;
    return PT_OP_FEASIBLE;
}

/* Regenerating share u of a braking torque T (< 0) at w within the
 * generating limit; returns the torque regenerated. */
static double regen_torque(const pt_motor *m, double w, double T, double u)
{
    if (T >= 0.0) return T; /* the motor's own inertia needs more than the braking gives: nothing to regenerate */
    double t = clamp01(u) * T, lim = -pt__motor_tgen(m, fabs(w), ENV_PEAK);
    return t < lim ? lim : t;
}

/* Friction braking at the wheels: what the demand t_w asks beyond the
 * wheel torque the driveline delivers (both negative when braking). */
static double brake_at_wheels(const pt_powertrain *p, int g, double i, double w_in, double t_in_delivered, double t_w)
{
    double w_out, t_out;
    pt__gb_output_at(p->gearbox, g, i, w_in, t_in_delivered, &w_out, &t_out);
    double b = t_out - t_w;
    return b > 0.0 ? b : 0.0;
}

/* ---- architectures ------------------------------------------------------- */

static void eval_bev(const pt_powertrain *p, double t_w, int g, double u, double w_in, double t_in, double dw_in,
                     pt_op *op)
{
    const pt_motor *m = p->motor;
    double T = t_in + (p->add_inertias ? (p->gearbox->inertia[g] + m->spec.inertia_kg_m2) * dw_in : 0.0);
    if (T < 0.0) {
        double tr = regen_torque(m, w_in, T, u);
        op->v[PT_OP_BRAKE_TORQUE] = brake_at_wheels(p, g, p->gearbox->total[g], w_in, tr - (T - t_in), t_w);
        T = tr;
    }
    double pel;
    op->v[PT_OP_INFEASIBLE] = motor_point(m, w_in, T, &pel);
    op->v[PT_OP_MOTOR_SPEED] = w_in;
    op->v[PT_OP_MOTOR_TORQUE] = T;
    op->v[PT_OP_MOTOR_POWER] = pel;
}

/* Engine driving the gearbox input at w_in with torque T_in (inertia of the
 * engine included here), through a clutch that slips below the engine's
 * minimum running speed (launch). */
static void engine_drive(const pt_powertrain *p, double w_in, double T_in, double dw_in, pt_op *op)
{
    const pt_engine *e = p->engine;
    double launch = e->min_run_w > e->idle_w ? e->min_run_w : e->idle_w;
    double we = w_in, T = T_in;
    if (we < launch) { /* slipping clutch: the engine holds its launch speed */
        op->v[PT_OP_CLUTCH_LOSS] = T_in * (launch - w_in);
        we = launch;
    } else if (p->add_inertias) {
        T += e->inertia_kg_m2 * dw_in;
    }
    if (p->clutch && p->clutch->eta < 1.0) T /= p->clutch->eta;
    double fuel = 0.0;
    int r = engine_point(p, we, &T, &fuel);
    op->v[PT_OP_ENGINE_SPEED] = we;
    op->v[PT_OP_ENGINE_TORQUE] = T;
    op->v[PT_OP_FUEL_RATE] = fuel;
    op->v[PT_OP_ENGINE_ON] = 1;
    if (r && !op->v[PT_OP_INFEASIBLE]) op->v[PT_OP_INFEASIBLE] = r;
}

/* ---- the CVT's ratio strategy ------------------------------------------------ */

#define PT_CVT_RESERVE 0.9 /* share of full-load power the ratio strategy plans for */

double pt__powertrain_ratio(const pt_powertrain *p, int g, double w, double t)
{
    const pt_gearbox *gb = p->gearbox;
    if (!gb->has_cvt) return gb->total[g];
    /* the engine on its best-efficiency line (pt__engine_line_speed) for the
     * power the wheels demand through the variator's efficiency, plus the
     * accessories; at least the CVT's minimum input speed (and the engine's
     * minimum running speed) while driving or coasting; the ratio bounded
     * by the range. At rest: the launch ratio (the largest). */
    const pt_engine *e = p->engine;
    if (!(w > 0.0)) return gb->cvt_hi;
    double pw = t * w, pe = pw > 0.0 ? pw / gb->eta_fwd[0] + p->acc_mech_w : 0.0;
    double w_min = gb->cvt_min_w > e->min_run_w ? gb->cvt_min_w : e->min_run_w;
    double w_target = pe > 0.0 ? pt__engine_line_speed(e, pe) : 0.0;
    if (w_target < w_min) w_target = w_min;
    /* a torque reserve: faster along the speed axis (32 steps at most up to
     * the maximum speed) until the power is at most PT_CVT_RESERVE of full
     * load, as a CVT calibration keeps for drivability; the best-efficiency
     * line of an engine runs close to full load */
    double h = (e->max_w - w_target) / 32.0;
    for (int k = 0; k < 32 && h > 0.0 && pe > PT_CVT_RESERVE * w_target * pt__engine_tmax_at(e, w_target); ++k)
        w_target += h;
    double i = w_target / w;
    return i < gb->cvt_lo ? gb->cvt_lo : (i > gb->cvt_hi ? gb->cvt_hi : i);
}

/* ---- the torque converter (components/torque_converter.h) ------------------ */

bool pt__powertrain_tc_slips(const pt_powertrain *p, int g, double w, double w_in, double T)
{
    const pt_gearbox *gb = p->gearbox;
    if (!gb->has_tc || p->arch != PT_ARCH_CONVENTIONAL || pt__tc_locked(&gb->tc, g, w)) return false;
    /* coast rule: with the turbine driving (T < 0) above idle the lock-up
     * clutch closes, so the engine is dragged under fuel cut-off as with a
     * locked converter; below idle it opens and the idling engine drives
     * the converter (creep) */
    return T >= 0.0 || w_in < p->engine->idle_w;
}

/* The engine idling at w_idle against the converter at turbine speed w_t
 * (< w_idle): eq. TC1-TC2 at SR = w_t / w_idle give the pump load and the
 * creep torque T_t; the brakes take what T_t gives beyond the turbine
 * demand T (the inertia term T - t_in included, as brake_at_wheels wants). */
static void converter_idle(const pt_powertrain *p, double t_w, int g, double i, double w_t, double T, double t_in,
                           pt_op *op)
{
    const pt_engine *e = p->engine;
    double tp, tt, fuel = 0.0;
    pt__tc_torques(&p->gearbox->tc, e->idle_w, w_t, &tp, &tt);
    double te = p->clutch && p->clutch->eta < 1.0 ? tp / p->clutch->eta : tp;
    op->v[PT_OP_CLUTCH_LOSS] = te * e->idle_w - tt * w_t; /* eq. TC3 (and the clutch's own loss) */
    int r = engine_point(p, e->idle_w, &te, &fuel);
    op->v[PT_OP_ENGINE_SPEED] = e->idle_w;
    op->v[PT_OP_ENGINE_TORQUE] = te;
    op->v[PT_OP_FUEL_RATE] = fuel;
    op->v[PT_OP_ENGINE_ON] = 1;
    if (r) op->v[PT_OP_INFEASIBLE] = r;
    if (w_t > 0.0 || T > 0.0) op->v[PT_OP_BRAKE_TORQUE] = brake_at_wheels(p, g, i, w_t, tt - (T - t_in), t_w);
}

/* Engine driving the turbine demand T >= 0 at w_t through the slipping
 * converter: the pump point of the turbine point; where it lies below idle
 * the idling engine's creep exceeds the demand (converter_idle). The
 * engine's inertia is not charged while the converter slips (its speed
 * follows the converter, not the wheels), as for a slipping clutch. */
static void converter_drive(const pt_powertrain *p, double t_w, int g, double i, double w_t, double T, double t_in,
                            pt_op *op)
{
    const pt_engine *e = p->engine;
    double wp, tp, fuel = 0.0;
    pt__tc_pump_point(&p->gearbox->tc, w_t, T, &wp, &tp);
    if (wp < e->idle_w) {
        converter_idle(p, t_w, g, i, w_t, T, t_in, op);
        return;
    }
    double te = p->clutch && p->clutch->eta < 1.0 ? tp / p->clutch->eta : tp;
    op->v[PT_OP_CLUTCH_LOSS] = te * wp - T * w_t; /* eq. TC3 */
    int r = engine_point(p, wp, &te, &fuel);
    op->v[PT_OP_ENGINE_SPEED] = wp;
    op->v[PT_OP_ENGINE_TORQUE] = te;
    op->v[PT_OP_FUEL_RATE] = fuel;
    op->v[PT_OP_ENGINE_ON] = 1;
    if (r) op->v[PT_OP_INFEASIBLE] = r;
}

static void eval_conventional(const pt_powertrain *p, double t_w, int g, double i, double w, double w_in,
                              double t_in, double dw_in, pt_op *op)
{
    const pt_engine *e = p->engine;
    double T = t_in + (p->add_inertias ? p->gearbox->inertia[g] * dw_in : 0.0);
    if (pt__powertrain_tc_slips(p, g, w, w_in, T)) {
        if (T >= 0.0) converter_drive(p, t_w, g, i, w_in, T, t_in, op);
        else converter_idle(p, t_w, g, i, w_in, T, t_in, op);
        return;
    }
    if (T >= 0.0) {
        engine_drive(p, w_in, T, dw_in, op);
        return;
    }
    /* braking: fuel cut-off and engine drag while coupled, friction for the rest */
    if (w_in >= e->idle_w) {
        /* engine torque = shaft torque + J_e w' + accessories (paper 001 eq. 1, first line) */
        double t_acc = w_in > 0.0 ? p->acc_mech_w / w_in : 0.0;
        double t_je = p->add_inertias ? e->inertia_kg_m2 * dw_in : 0.0;
        double t_total = T + t_je + t_acc;
        double drag = pt__engine_drag_at(e, w_in);
        if (t_total < drag) t_total = drag; /* the engine absorbs down to its drag torque */
        double t_shaft = t_total - t_acc - t_je;
        op->v[PT_OP_ENGINE_SPEED] = w_in;
        op->v[PT_OP_ENGINE_TORQUE] = t_total;
        op->v[PT_OP_FUEL_RATE] = pt__engine_fuel_raw(e, w_in, t_total); /* 0 under fuel cut-off */
        op->v[PT_OP_ENGINE_ON] = 1;
        op->v[PT_OP_BRAKE_TORQUE] = brake_at_wheels(p, g, i, w_in, t_shaft - (T - t_in), t_w);
    } else { /* below idle the clutch opens: the engine idles, the brakes stop the car and
              * absorb what the gearbox input inertia releases */
        engine_idle(p, op);
        op->v[PT_OP_BRAKE_TORQUE] = brake_at_wheels(p, g, i, w_in, -(T - t_in), t_w);
    }
}

/* Parallel hybrids: the share u of the gearbox input torque through the
 * motor; coupler ratios s1 (engine), s2 (motor) and path efficiencies. */
static void eval_parallel(const pt_powertrain *p, double t_w, int g, double u, double w_in, double t_in,
                          double dw_in, pt_op *op)
{
    const pt_motor *m = p->motor;
    const pt_coupler *c = p->coupler;
    double s1 = c ? c->s1 : 1.0, s2 = c ? c->s2 : 1.0, eta1 = c ? c->eta1 : 1.0, eta2 = c ? c->eta2 : 1.0;
    double wm = s2 * w_in, dwm = s2 * dw_in;
    double T3 = t_in + (p->add_inertias ? p->gearbox->inertia[g] * dw_in : 0.0);
    double jm = p->add_inertias ? m->spec.inertia_kg_m2 * dwm : 0.0;
    op->v[PT_OP_MOTOR_SPEED] = wm;
    if (T3 < 0.0) { /* braking: engine off, regenerate the share u */
        double t2 = pt__cp_path_in(s2, eta2, T3, w_in) + jm;
        double tr = regen_torque(m, wm, t2, u);
        double delivered = pt__cp_path_out(s2, eta2, tr - jm, wm) - (T3 - t_in);
        op->v[PT_OP_BRAKE_TORQUE] = brake_at_wheels(p, g, p->gearbox->total[g], w_in, delivered, t_w);
        double pel;
        op->v[PT_OP_INFEASIBLE] = motor_point(m, wm, tr, &pel);
        op->v[PT_OP_MOTOR_TORQUE] = tr;
        op->v[PT_OP_MOTOR_POWER] = pel;
        return;
    }
    double t1, t2;
    if (u > 1.0) {
        op->v[PT_OP_INFEASIBLE] = PT_OP_CONTROL_RANGE;
        u = 1.0;
    }
    if (u == 1.0) { /* electric: engine off and decoupled */
        t1 = 0.0;
        t2 = pt__cp_path_in(s2, eta2, T3, w_in);
    } else {
        double t32 = u * T3;
        t1 = pt__cp_path_in(s1, eta1, T3 - t32, w_in);
        t2 = pt__cp_path_in(s2, eta2, t32, w_in);
        engine_drive(p, s1 * w_in, t1, s1 * dw_in, op);
    }
    double pel;
    int r = motor_point(m, wm, t2 + jm, &pel);
    if (r && !op->v[PT_OP_INFEASIBLE]) op->v[PT_OP_INFEASIBLE] = r;
    op->v[PT_OP_MOTOR_TORQUE] = t2 + jm;
    op->v[PT_OP_MOTOR_POWER] = pel;
}

/* Engine-generator set of a series hybrid at a fraction u of the rated
 * power, on the engine's optimal operating line. */
static void genset(const pt_powertrain *p, double u, pt_op *op)
{
    const pt_engine *e = p->engine;
    if (!(u > 0.0)) return;
    if (u > 1.0) {
        op->v[PT_OP_INFEASIBLE] = PT_OP_CONTROL_RANGE;
        u = 1.0;
    }
    double pe = u * e->rated_power_w;
    double we = pt__engine_line_speed(e, pe);
    double T = pe / we;
    double fuel = 0.0;
    double te = T;
    int r = engine_point(p, we, &te, &fuel);
    double wg = p->generator_ratio * we, tg = -T / p->generator_ratio, pg;
    int rg = motor_point(p->generator, wg, tg, &pg);
    op->v[PT_OP_ENGINE_SPEED] = we;
    op->v[PT_OP_ENGINE_TORQUE] = te;
    op->v[PT_OP_FUEL_RATE] = fuel;
    op->v[PT_OP_ENGINE_ON] = 1;
    op->v[PT_OP_GENERATOR_POWER] = pg;
    if (!op->v[PT_OP_INFEASIBLE]) op->v[PT_OP_INFEASIBLE] = r ? r : (rg ? PT_OP_GENERATOR_LIMIT : 0);
}

/* Speed-coupled parallel hybrid (paper 002): per side the ring carries the
 * sprocket torque t/sides at speed w; the motor speed (the control, eq. 18)
 * sets the carrier speed; eq. 19 gives the carrier and sun torques; the
 * engine drives the carriers through the gearbox (eq. 20). u <= -2: engine
 * off with the carrier locked, the motor alone drives (w_sun = -k w_ring). */
static void eval_planetary(const pt_powertrain *p, double w, double t, double dw, int g, double u, pt_op *op)
{
    const pt_planetary *pg = p->planetary;
    const pt_motor *m = p->motor;
    const pt_engine *e = p->engine;
    const double n = (double)p->sides, k = pg->k, rm = p->motor_ratio, ro = p->output_ratio;
    /* a final drive of ratio ro (lossless) between each ring and the sprocket */
    w *= ro;
    t /= ro;
    double t_side = t / n;
    double wm, ws, wc, tc, ts;
    bool engine_on = u > -2.0;
    (void)dw; /* paper 002's model has no component inertias beyond its mass factor */
    if (engine_on && (u < -1.0 || u > 1.0)) {
        op->v[PT_OP_INFEASIBLE] = PT_OP_CONTROL_RANGE;
        u = u < -1.0 ? -1.0 : 1.0;
    }
    /* motor speed: the control, or with the carrier locked the sun follows the ring */
    wm = engine_on ? u * m->max_speed : -k * w * rm;
    ws = wm / rm;
    if (engine_on) {
        if (t_side < 0.0) { /* braking with the engine coupled: its drag holds the carrier */
            pt__pg_engine_point(pg, w, t_side, ws, &wc, &tc, &ts);
            double we, te;
            pt__gb_input(p->gearbox, g, wc, n * tc, &we, &te);
            double drag = we > 0.0 ? pt__engine_drag_at(e, we) : 0.0;
            if (te < drag) t_side *= drag / te; /* the friction brakes take the rest */
        }
        pt__pg_engine_point(pg, w, t_side, ws, &wc, &tc, &ts);
        double we, te, fuel = 0.0;
        pt__gb_input(p->gearbox, g, wc, n * tc, &we, &te);
        int r = PT_OP_FEASIBLE;
        if (!(we <= e->max_w)) {
            r = PT_OP_ENGINE_SPEED_LIMIT;
        } else if (t_side < 0.0) {
            te += we > 0.0 ? p->acc_mech_w / we : 0.0;
            if (!(we >= e->stall_w)) r = PT_OP_ENGINE_SPEED_LIMIT;
            else fuel = pt__engine_fuel_raw(e, we, te); /* fuel cut-off at and below the drag torque */
        } else if (!(we >= e->min_run_w)) {
            r = PT_OP_ENGINE_SPEED_LIMIT;
        } else {
            r = engine_point(p, we, &te, &fuel);
        }
        op->v[PT_OP_ENGINE_SPEED] = we;
        op->v[PT_OP_ENGINE_TORQUE] = te;
        op->v[PT_OP_FUEL_RATE] = fuel;
        op->v[PT_OP_ENGINE_ON] = 1;
        if (r) op->v[PT_OP_INFEASIBLE] = r;
    } else {
        /* carrier locked: the sun torque balances the ring (eq. 19) */
        ts = -t_side / k;
        if (t_side < 0.0) { /* regeneration within the generating envelope, friction for the rest */
            double lim = pt__motor_tgen(m, fabs(wm), ENV_PEAK) * rm;
            if (fabs(ts) > lim) {
                ts = ts > 0.0 ? lim : -lim;
                t_side = -ts * k;
            }
        }
    }
    double tm = ts / rm, pel;
    int rmot = motor_point(m, wm, tm, &pel);
    if (rmot && !op->v[PT_OP_INFEASIBLE]) op->v[PT_OP_INFEASIBLE] = rmot;
    if (t < 0.0 && t_side * n > t) op->v[PT_OP_BRAKE_TORQUE] = (t_side * n - t) * ro; /* at the sprocket */
    op->v[PT_OP_MOTOR_SPEED] = wm;
    op->v[PT_OP_MOTOR_TORQUE] = tm;
    op->v[PT_OP_MOTOR_POWER] = n * pel;
}

/* ---- the operating point --------------------------------------------------- */

static void classify(const pt_powertrain *p, double w, double t_w, pt_op *op)
{
    bool engine = op->v[PT_OP_ENGINE_ON] > 0.5;
    double pm = op->v[PT_OP_MOTOR_POWER], pb = op->v[PT_OP_BATTERY_POWER];
    int mode;
    if (p->arch == PT_ARCH_PLANETARY) {
        /* the sun torque's sign follows the Willis convention (the motor
         * generates at positive torque when its speed is negative): classify
         * by the motor's mechanical power T w; at zero motor speed the
         * engine alone drives (the motor only holds the reaction torque) */
        double pmech = op->v[PT_OP_MOTOR_TORQUE] * op->v[PT_OP_MOTOR_SPEED];
        if (w == 0.0 && t_w <= 0.0) mode = PT_MODE_STANDSTILL;
        else if (t_w < 0.0) mode = pmech < 0.0 ? (engine ? PT_MODE_CHARGING : PT_MODE_REGEN) : PT_MODE_BRAKING;
        else if (!engine) mode = PT_MODE_MOTOR_ONLY;
        else if (pmech < 0.0) mode = PT_MODE_CHARGING;
        else if (pmech > 0.0) mode = PT_MODE_HYBRID;
        else mode = PT_MODE_ENGINE_ONLY;
        op->v[PT_OP_MODE] = mode;
        return;
    }
    if (w == 0.0 && t_w <= 0.0) mode = engine && pb < -1e-9 ? PT_MODE_CHARGING : PT_MODE_STANDSTILL;
    else if (t_w < 0.0) mode = op->v[PT_OP_MOTOR_TORQUE] < 0.0 ? PT_MODE_REGEN : PT_MODE_BRAKING;
    else if (!engine) mode = PT_MODE_MOTOR_ONLY;
    else if (pb < -1e-9 && p->battery) mode = PT_MODE_CHARGING;
    else if (pm > 1e-9) mode = PT_MODE_HYBRID;
    else mode = PT_MODE_ENGINE_ONLY;
    op->v[PT_OP_MODE] = mode;
}

void pt__powertrain_eval(const pt_powertrain *p, double w, double t, double dw, int g, double u, pt_op *op)
{
    memset(op, 0, sizeof *op);
    op->v[PT_OP_WHEEL_SPEED] = w;
    bool standstill = w == 0.0 && dw <= 0.0;
    if (standstill) t = 0.0; /* the brakes hold the vehicle */
    op->v[PT_OP_WHEEL_TORQUE] = t;
    double i = pt__powertrain_ratio(p, g, w, t), w_in, t_in, dw_in = dw * i;
    pt__gb_input_at(p->gearbox, g, i, w, t, &w_in, &t_in);
    switch (p->arch) {
    case PT_ARCH_BEV:
        if (!standstill) eval_bev(p, t, g, u, w_in, t_in, dw_in, op);
        break;
    case PT_ARCH_CONVENTIONAL:
        if (standstill) {
            /* in drive at rest the idling engine loads the open converter at stall */
            if (!p->stop_start && pt__powertrain_tc_slips(p, g, 0.0, 0.0, 0.0))
                converter_idle(p, 0.0, g, i, 0.0, 0.0, 0.0, op);
            else if (!p->stop_start) engine_idle(p, op);
        } else {
            eval_conventional(p, t, g, i, w, w_in, t_in, dw_in, op);
        }
        break;
    case PT_ARCH_TORQUE_COUPLED:
    case PT_ARCH_P2:
        if (!standstill) eval_parallel(p, t, g, u, w_in, t_in, dw_in, op);
        else if (!p->stop_start) engine_idle(p, op);
        break;
    case PT_ARCH_PLANETARY:
        if (!standstill) eval_planetary(p, w, t, dw, g, u, op);
        break;
    case PT_ARCH_SERIES:
        if (!standstill) eval_bev(p, t, g, t < 0.0 ? u : 1.0, w_in, t_in, dw_in, op);
        genset(p, t < 0.0 ? 0.0 : u, op);
        break;
    }
    op->v[PT_OP_BATTERY_POWER] = p->battery ? op->v[PT_OP_MOTOR_POWER] + op->v[PT_OP_GENERATOR_POWER] + p->acc_elec_w
                                            : 0.0;
    classify(p, w, t, op);
}

/* ---- full-load tractive force of the planetary ------------------------------ *
 *
 * Per side the ring turns at w_r = output_ratio * w (w the sprocket speed)
 * and carries T_r = t / (sides * output_ratio) (t the sprocket torque), the
 * conventions of eval_planetary, whose feasibility conditions these are
 * solved for T_r at full load.
 *
 * Electric (u <= -2): engine off, carrier locked. Eq. 18 with w_c = 0 gives
 * w_s = -k w_r, the motor turns at w_m = motor_ratio * w_s; eq. 19 with the
 * carrier held gives T_s = -T_r / k (the gear set lossless in this branch,
 * as in eval_planetary), the motor torque T_s / motor_ratio. So
 * T_r <= k * motor_ratio * T_peak(|w_m|), for |w_m| <= w_m,max.
 *
 * Hybrid (engine on): the motor speed w_m (the control, u = w_m / w_m,max in
 * [-1, 1]) and w_r fix the engine member's speed by eq. 18,
 * w_c = we_m w_s + we_o w_r (pt__pg_engine_point), and the engine speed by
 * eq. 20, w_e = i_g w_c, which must lie in [min running, max]. The torques
 * follow the ring torque (eq. 19 with the lumped efficiency, driving):
 * T_c = te T_r / eta, T_s = tm T_r / eta; the engine gives
 * T_e = sides T_c / (i_g eta_g) (eq. 20 through the gearbox efficiency) plus
 * its accessories, T_e + P_acc / w_e <= T_max(w_e), and the motor holds
 * |T_s| / motor_ratio within its peak envelope (the reaction torque: without
 * it the ring carries nothing, so there is no engine-only mode). At one w_m
 * the ring torque is the smaller of the two bounds; the full-load force is
 * its maximum over the admissible w_m: a grid, then golden-section
 * refinement around the best node. */

#define PG_GRID 128 /* motor speeds of the grid over the admissible window */

/* Admissible motor speeds [lo, hi] (engine on) at ring speed w_r in gear g:
 * eq. 18 and 20 solved for w_m with w_e in [min running, max], within
 * |w_m| <= w_m,max; narrowed by 1e-12 w_m,max so that eval_planetary, which
 * recomputes the speeds from u, agrees at the ends. false if empty. */
static bool pg_motor_window(const pt_powertrain *p, int g, double w_r, double *lo, double *hi)
{
    const pt_planetary *pg = p->planetary;
    const pt_engine *e = p->engine;
    double i = p->gearbox->total[g], rm = p->motor_ratio, wmax = p->motor->max_speed;
    /* w_e = i (we_m w_m / rm + we_o w_r) */
    double a = rm * (e->min_run_w / i - pg->we_o * w_r) / pg->we_m;
    double b = rm * (e->max_w / i - pg->we_o * w_r) / pg->we_m;
    double eps = 1e-12 * wmax;
    *lo = fmax(fmin(a, b), -wmax) + eps;
    *hi = fmin(fmax(a, b), wmax) - eps;
    return *lo <= *hi;
}

/* Ring torque per side at full load with the engine on and the motor at
 * w_m (inside the window): the smaller of the engine and motor bounds. */
static double pg_ring_torque(const pt_powertrain *p, int g, double w_r, double w_m)
{
    const pt_planetary *pg = p->planetary;
    const pt_engine *e = p->engine;
    const pt_gearbox *gb = p->gearbox;
    double n = (double)p->sides, rm = p->motor_ratio;
    double w_c = pg->we_m * (w_m / rm) + pg->we_o * w_r; /* eq. 18 */
    double w_e = w_c * gb->total[g];                      /* eq. 20 */
    if (!(w_e >= e->min_run_w && w_e <= e->max_w)) return 0.0;
    double t_e = pt__engine_tmax_at(e, w_e) - p->acc_mech_w / w_e;
    /* T_e = sides te T_r / (eta i_g eta_g) (eq. 19-20) at full load */
    double by_engine = t_e > 0.0 ? t_e * gb->total[g] * gb->eta_fwd[g] * pg->eta / (n * pg->te) : 0.0;
    /* |T_m| = |tm| T_r / (eta rm) (eq. 19) within the envelope; T_m has the sign of tm */
    double by_motor = motor_cap(p->motor, w_m, pg->tm >= 0.0 ? 1.0 : -1.0) * rm * pg->eta / fabs(pg->tm);
    return by_engine < by_motor ? by_engine : by_motor;
}

/* Largest ring torque per side in the hybrid mode and the motor speed
 * reaching it; 0 (and *limit) where the gear cannot run the engine. */
static double pg_hybrid(const pt_powertrain *p, int g, double w_r, double *w_best, int32_t *limit)
{
    double lo, hi;
    *w_best = 0.0;
    if (!pg_motor_window(p, g, w_r, &lo, &hi)) {
        *limit = PT_OP_ENGINE_SPEED_LIMIT; /* the engine is outside its speed range at any motor speed */
        return 0.0;
    }
    double h = (hi - lo) / PG_GRID, best = -1.0;
    int jb = 0;
    for (int j = 0; j <= PG_GRID; ++j) {
        double x = j == PG_GRID ? hi : lo + h * j;
        double t = pg_ring_torque(p, g, w_r, x);
        if (t > best) {
            best = t;
            jb = j;
        }
    }
    *w_best = jb == PG_GRID ? hi : lo + h * jb;
    if (h > 0.0) {
        /* golden section on the two cells around the best node (the bound is
         * piecewise smooth; the grid is finer than the engine and motor
         * tables, so one extremum lies there); the grid value is kept if
         * the refinement finds less */
        double a = jb > 0 ? lo + h * (jb - 1) : lo, b = jb < PG_GRID ? lo + h * (jb + 1) : hi;
        if (b > hi) b = hi;
        const double r = 0.5 * (sqrt(5.0) - 1.0);
        double x1 = b - r * (b - a), x2 = a + r * (b - a);
        double f1 = pg_ring_torque(p, g, w_r, x1), f2 = pg_ring_torque(p, g, w_r, x2);
        for (int it = 0; it < 100 && b - a > 1e-12 * p->motor->max_speed; ++it) {
            if (f1 >= f2) {
                b = x2; x2 = x1; f2 = f1;
                x1 = b - r * (b - a);
                f1 = pg_ring_torque(p, g, w_r, x1);
            } else {
                a = x1; x1 = x2; f1 = f2;
                x2 = a + r * (b - a);
                f2 = pg_ring_torque(p, g, w_r, x2);
            }
        }
        double xm = f1 >= f2 ? x1 : x2, fm = f1 >= f2 ? f1 : f2;
        if (fm > best) {
            best = fm;
            *w_best = xm;
        }
    }
    return best;
}

/* Full-load force of the planetary and its control (u of eval_planetary). */
static double pg_max_force(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit,
                           double *control)
{
    const pt_motor *m = p->motor;
    double n = (double)p->sides, ro = p->output_ratio, k = p->planetary->k, rm = p->motor_ratio;
    double w_r = speed / p->radius * ro, t_r;
    if (mode == PT_DRIVE_ELECTRIC) {
        *control = -2.0;
        double w_m = -k * w_r * rm; /* eq. 18, carrier locked */
        if (!(fabs(w_m) <= m->max_speed)) {
            *limit = PT_OP_MOTOR_SPEED_LIMIT;
            return 0.0;
        }
        t_r = k * rm * motor_cap(m, w_m, -1.0); /* eq. 19, T_s = -T_r / k */
    } else if (mode == PT_DRIVE_HYBRID) {
        double w_m;
        t_r = pg_hybrid(p, g, w_r, &w_m, limit);
        *control = w_m / m->max_speed;
    } else {
        *control = 0.0;
        *limit = PT_OP_MOTOR_TORQUE_LIMIT; /* no engine-only mode: nothing holds the reaction */
        return 0.0;
    }
    return n * ro * t_r / p->radius; /* sprocket torque sides * ro * T_r */
}

void pt__powertrain_speed_range(const pt_powertrain *p, pt_drive_mode mode, int g, double *vmax, int32_t *limit)
{
    double k = p->planetary->k, rm = p->motor_ratio, ro = p->output_ratio, wmax = p->motor->max_speed;
    *limit = PT_OP_MOTOR_SPEED_LIMIT;
    if (mode == PT_DRIVE_ELECTRIC) { /* |w_m| = k rm w_r <= w_m,max */
        *vmax = wmax / (k * rm) / ro * p->radius;
        return;
    }
    /* w_e over |w_m| <= w_m,max spans i (we_o w_r -+ |we_m| w_m,max / rm);
     * it meets [min running, max] where
     * min_run / i - A <= we_o w_r <= max / i + A, A = |we_m| w_m,max / rm */
    const pt_planetary *pg = p->planetary;
    const pt_engine *e = p->engine;
    double i = p->gearbox->total[g], A = fabs(pg->we_m) * wmax / rm;
    double a = (e->min_run_w / i - A) / pg->we_o, b = (e->max_w / i + A) / pg->we_o;
    double hi = fmax(a, b);
    *vmax = hi > 0.0 ? hi * p->radius / ro : 0.0;
    *limit = PT_OP_ENGINE_SPEED_LIMIT;
}

/* ---- full-load tractive force ---------------------------------------------- */

/* Full-load turbine torque of an engine driving the slipping converter with
 * the turbine at w_t: the pump speed where the converter absorbs what the
 * engine gives, (w_p / K(w_t / w_p))^2 = T_max(w_p) - P_acc / w_p (eq. TC1;
 * the absorbed torque rises with w_p), bracketed in [max(w_t, launch),
 * max speed] and solved by false position (Illinois); beyond the maximum
 * speed the engine is held there. Then T_t = TR T_p (eq. TC2). */
static double converter_full_load(const pt_powertrain *p, double w_t, double launch)
{
    const pt_engine *e = p->engine;
    const pt_tconv *tc = &p->gearbox->tc;
    double eta = p->clutch ? p->clutch->eta : 1.0;
    double lo = w_t > launch ? w_t : launch, hi = e->max_w, tp, tt;
#define TC_AVAIL(w) ((pt__engine_tmax_at(e, (w)) - p->acc_mech_w / (w)) * eta)
    pt__tc_torques(tc, hi, w_t, &tp, &tt);
    if (tp <= TC_AVAIL(hi)) return tt; /* the engine at its maximum speed */
    pt__tc_torques(tc, lo, w_t, &tp, &tt);
    if (tp >= TC_AVAIL(lo)) { /* even at the launch speed it absorbs all the engine gives */
        double a = TC_AVAIL(lo);
        return a > 0.0 ? tt * a / tp : 0.0;
    }
    /* f(w) = absorbed - available, f(lo) < 0 <= f(hi): false position with
     * the Illinois modification (the retained end's value halved), at most
     * 60 steps, to 1e-10 of the speed */
    double flo = tp - TC_AVAIL(lo), fhi, m = lo;
    pt__tc_torques(tc, hi, w_t, &tp, &tt);
    fhi = tp - TC_AVAIL(hi);
    int side = 0;
    for (int k = 0; k < 60 && hi - lo > 1e-10 * hi; ++k) {
        m = (lo * fhi - hi * flo) / (fhi - flo);
        if (!(m > lo && m < hi)) m = 0.5 * (lo + hi);
        pt__tc_torques(tc, m, w_t, &tp, &tt);
        double fm = tp - TC_AVAIL(m);
        if (fm < 0.0) {
            lo = m, flo = fm;
            if (side == -1) fhi *= 0.5;
            side = -1;
        } else {
            hi = m, fhi = fm;
            if (side == 1) flo *= 0.5;
            side = 1;
        }
    }
    pt__tc_torques(tc, lo, w_t, &tp, &tt);
#undef TC_AVAIL
    return tt;
}

/* Every architecture but the planetary: the sources' full-load torques
 * through the coupler and gearbox (an unlocked converter: its full load). */
static double coupled_max_force(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit)
{
    double w = speed / p->radius, w_in = w * p->gearbox->total[g], T = 0.0;
    const pt_coupler *c = p->coupler;
    double s1 = c ? c->s1 : 1.0, s2 = c ? c->s2 : 1.0, eta1 = c ? c->eta1 : 1.0, eta2 = c ? c->eta2 : 1.0;
    if (mode == PT_DRIVE_ELECTRIC || mode == PT_DRIVE_HYBRID) {
        const pt_motor *m = p->motor;
        double wm = s2 * w_in;
        if (wm > m->max_speed) {
            *limit = PT_OP_MOTOR_SPEED_LIMIT;
            return 0.0;
        }
        T += pt__cp_path_out(s2, eta2, pt__motor_tmot(m, wm, ENV_PEAK), wm);
    }
    if (mode == PT_DRIVE_ENGINE && p->motor && s2 * w_in > p->motor->max_speed) {
        /* a parallel hybrid's motor turns with the gearbox input in engine
         * mode too (pt__powertrain_eval checks its speed there) */
        *limit = PT_OP_MOTOR_SPEED_LIMIT;
        return 0.0;
    }
    if (mode == PT_DRIVE_ENGINE || mode == PT_DRIVE_HYBRID) {
        const pt_engine *e = p->engine;
        double we = s1 * w_in;
        if (we > e->max_w) {
            *limit = PT_OP_ENGINE_SPEED_LIMIT;
            return 0.0;
        }
        double launch = e->min_run_w > e->idle_w ? e->min_run_w : e->idle_w;
        if (pt__powertrain_tc_slips(p, g, w, w_in, 0.0)) {
            T += converter_full_load(p, w_in, launch);
        } else {
            double wr = we < launch ? launch : we; /* below it the clutch slips at the launch speed */
            double te = pt__engine_tmax_at(e, wr) - p->acc_mech_w / wr;
            if (p->clutch) te *= p->clutch->eta;
            T += pt__cp_path_out(s1, eta1, te > 0.0 ? te : 0.0, we);
        }
    }
    double w_out, t_out;
    pt__gb_output(p->gearbox, g, w_in, T, &w_out, &t_out);
    return t_out / p->radius;
}

double pt__powertrain_max_force_u(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit,
                                 double *control)
{
    *limit = PT_OP_FEASIBLE;
    *control = 0.0;
    if (p->arch == PT_ARCH_PLANETARY) return pg_max_force(p, mode, g, speed, limit, control);
    return coupled_max_force(p, mode, g, speed, limit);
}

double pt__powertrain_max_force(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit)
{
    double u;
    return pt__powertrain_max_force_u(p, mode, g, speed, limit, &u);
}
