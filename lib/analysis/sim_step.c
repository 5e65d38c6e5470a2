/* The forward (dynamic) model: one fixed step of the driver, the hybrid
 * control unit, the engine, clutch and motor, the battery and the vehicle.
 * docs/models.md "Forward simulation" gives the equations; in short:
 *
 * - vehicle (paper 001 eq. 1 collapsed with eq. 2 onto the wheel speed):
 *     (m_eq + J_in i^2 eta / r^2) dv/dt = T_in i eta / r - F_brake - F_road(v)
 *   with T_in the source torque at the gearbox input, J_in the inertias
 *   turning with it (gearbox, motor, clutch, and the engine when the clutch
 *   is locked), eta = eta_fwd when T_in drives and 1/eta_rev when it brakes;
 *   integrated by Heun's method (RK2) with the torques held over the step;
 * - engine speed while the clutch slips or is open (paper 001 eq. 1, first
 *   line): J_e dw_e/dt = T_e - T_acc - T_clutch, explicit Euler;
 * - torque lags of engine and motor, exact for a held command:
 *     T += (1 - exp(-dt/tau)) (T_cmd - T)
 *   (pt_engine_torque_response, pt_motor_torque_response);
 * - battery: Rint current (paper 002 eq. 11) and coulomb counting (eq. 12-13);
 * - dynamometer mode: the wheel speed imposed (reached at the end of the
 *   step, a constant acceleration over it) instead of the vehicle equation;
 *   the hub torque T_hub = T_in i eta - J_in i^2 eta a / r - F_fric r (the
 *   powertrain's torque less its own rotating inertia and the friction
 *   brakes: the torque a wheel-hub dynamometer absorbs) is reported in
 *   every mode.
 * Nothing here allocates. */
#include "analysis/sim.h"

#include <math.h>
#include <string.h>

#include "components/battery_query.h"
#include "components/clutch_query.h"
#include "components/coupler_query.h"
#include "components/engine_query.h"
#include "components/motor_query.h"
#include "components/vehicle_query.h"
#include "core/error.h"
#include "powertrain/model.h"
#include "powertrain/control.h"

#define GOV_GAIN 10.0      /* engine speed governor, 1/s */

static double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }

/* Engine full-load and drag torque at w (0 beyond the maximum speed: the
 * rev limiter cuts the fuel). */
static double eng_tmax(const pt_sim *sim, double w)
{
    return w > sim->fx.e_max_w ? 0.0 : pt__engine_full_load_(sim->p->engine, w);
}

static double acc_torque(const pt_powertrain *p, double w) { return w > 1.0 ? p->acc_mech_w / w : p->acc_mech_w; }

/* Largest source torque at the gearbox input at input speed w_in: motor
 * peak (tm_max_in, through the coupler) plus engine full load at max(its
 * speed, the launch speed), net of the accessories, through clutch and
 * coupler. The accelerator pedal is a share of it. */
static double input_torque_max(const pt_sim *sim, double w_in, double tm_max_in, bool with_engine)
{
    const pt_powertrain *p = sim->p;
    const pt_sim_fixed *fx = &sim->fx;
    double t = 0.0;
    t += tm_max_in; /* 0 without a motor or beyond its speed */
    if (with_engine && pt__powertrain_engine_drives_wheels(p)) {
        double we = fx->s1 * w_in;
        if (we < sim->launch_w) we = sim->launch_w;
        double te = eng_tmax(sim, we) - acc_torque(p, we);
        if (te > 0.0) t += pt__cp_path_out(fx->s1, fx->eta1, te * sim->fx.cl_eta, 1.0);
    }
    return t;
}

/* Inertia turning with the gearbox input (pt__powertrain_input_inertia),
 * 0 where the vehicle's rotating-mass factor covers it. */
static double input_inertia(const pt_sim *sim, int g, bool engine_coupled)
{
    const pt_powertrain *p = sim->p;
    return p->add_inertias ? pt__powertrain_input_inertia(p, g, engine_coupled) : 0.0;
}

/* Gear for the next step: the powertrain's shift policy (shift.c), the
 * pedal as its load share. */
static int choose_gear(const pt_sim *sim, const pt_sim_state *s, int g, double v, double pedal)
{
    return pt__powertrain_next_gear(sim->p, g, v, pedal, s->shift_timer);
}

/* Road load at v (no inertia): rolling, aerodynamic, grade. */
static double road(const pt_powertrain *p, double v, double grade) { return pt__vehicle_road_force_n(p->vehicle, v, 0.0, grade); }

/* The built-in driver (docs/models.md): a force demand from the
 * feed-forward m_eff a* + F_road(v) (f_road, at the state's speed) plus a
 * PI on the speed error (gains per unit mass), turned into pedals:
 * accelerator = F / F_trac_max, brake = -F / F_brake_max. Conditional
 * integration (anti-windup). */
static void driver(pt_sim_state *s, double m_eff, double f_road, double f_trac_max, double f_brake_max, double *acc,
                   double *brk)
{
    double vt = s->input[PT_SIM_IN_TARGET_SPEED], at = s->input[PT_SIM_IN_TARGET_ACCEL];
    double dt = s->param[PT_SIM_P_DT];
    double kp = s->param[PT_SIM_P_DRIVER_KP], ki = s->param[PT_SIM_P_DRIVER_KI], kff = s->param[PT_SIM_P_DRIVER_KFF];
    if (vt <= 1e-3 && s->v <= 0.05 && at <= 0.0) { /* stopped: hold the brake */
        s->drv_int = 0.0;
        *acc = 0.0;
        *brk = 0.3;
        return;
    }
    double err = vt - s->v;
    double ff = kff * (m_eff * at + f_road);
    double f = ff + m_eff * (kp * err + ki * s->drv_int);
    double a = 0.0, b = 0.0;
    if (f >= 0.0) a = f_trac_max > 0.0 ? f / f_trac_max : 1.0;
    else b = -f / f_brake_max;
    bool sat = (a >= 1.0 && err > 0.0) || (b >= 1.0 && err < 0.0);
    if (!sat) s->drv_int += err * dt;
    *acc = clamp(a, 0.0, 1.0);
    *brk = clamp(b, 0.0, 1.0);
}

/* A gear change to g at the state's speed: a locked clutch stays locked at
 * the new engine speed, or slips when that is below the launch speed (the
 * automatic clutch). */
static void shift_to(const pt_sim *sim, pt_sim_state *s, int g, bool manual_clutch)
{
    const pt_powertrain *p = sim->p;
    s->gear = g;
    s->shift_timer = 0.0;
    if (s->engine_on && s->clutch == PT_CLUTCH_LOCKED) {
        double wn = sim->fx.s1 * s->v / p->radius * sim->fx.total[g];
        if (wn < sim->launch_w && !manual_clutch) s->clutch = PT_CLUTCH_SLIPPING;
        else s->w_e = wn;
    }
}

static void engine_stop(pt_sim_state *s)
{
    s->engine_on = 0;
    s->w_e = 0.0;
    s->t_e = 0.0;
    s->clutch = PT_CLUTCH_OPEN;
}

static bool all_finite(const pt_sim_state *s)
{
    double v = s->t + s->v + s->x + s->a + s->w_e + s->t_e + s->t_m + s->soc + s->fuel_g + s->drv_int;
    for (int k = 0; k < PT_SIM_OUT_COUNT; ++k) v += s->out[k];
    return isfinite(v);
}

/* Series hybrid: the electrical power the traction motor and the
 * accessories draw (the genset's load to follow), W. */
static double charge_need(const pt_powertrain *p, const pt_motor *m, double w_m, double tm_cmd)
{
    return (m ? pt__motor_electric_power_(m, w_m, tm_cmd) : 0.0) + p->acc_elec_w;
}

/* Series hybrid: the engine-generator set's speed on the engine's optimal
 * operating line for a brake power (the line tabulated at
 * PT_ENGINE_LINE_N powers, interpolated). */
static double genset_speed(const pt_sim *sim, double pe)
{
    double w = pt__engine_line_speed_(sim->p->engine, pe);
    return w < sim->fx.e_stall_w ? sim->fx.e_idle_w : w;
}

/* Motor torque t scaled down so that the battery's power, the motor's
 * electrical power plus `others` (accessories, generator), stays within
 * [pmin, pmax]: motoring and regenerating alike. */
static double bus_limited(const pt_motor *m, double w_m, double t, double others, double pmax, double pmin)
{
    double pm = pt__motor_electric_power_(m, w_m, t), pel = pm + others;
    if (pel > pmax && t > 0.0) {
        double room = pmax - others;
        return room > 0.0 && pm > 0.0 ? t * room / pm : 0.0;
    }
    if (pel < pmin && t < 0.0) {
        double room = pmin - others;
        return room < 0.0 && pm < 0.0 ? t * room / pm : 0.0;
    }
    return t;
}

/* Largest source torque of the engine path at the gearbox input: full
 * load at the clutch's input speed (locked) or at least the launch speed,
 * net of the accessories, through clutch and coupler. */
static double engine_path_max(const pt_sim *sim, const pt_sim_state *s, double w_ec)
{
    const pt_powertrain *p = sim->p;
    const pt_sim_fixed *fx = &sim->fx;
    double lw = sim->launch_w;
    double we = s->clutch == PT_CLUTCH_LOCKED ? w_ec : (s->w_e > lw ? s->w_e : lw);
    double t = pt__cp_path_out(fx->s1, fx->eta1, (eng_tmax(sim, we) - acc_torque(p, we)) * sim->fx.cl_eta, 1.0);
    return t > 0.0 ? t : 0.0;
}

/* The strategy's motor share of the input torque demand t_dem in HEV mode
 * (pt__ems_parallel_hybrid_u: load following with charging, the motor
 * assisting beyond the engine path's full load). */
static double hybrid_share(const pt_sim *sim, pt_ems_state *es, const pt_sim_state *s, double w_in, double w_ec,
                           double t_dem, double soc)
{
    return pt__ems_parallel_hybrid_u(&sim->ems, es, w_in, t_dem, engine_path_max(sim, s, w_ec), soc);
}

/* Series hybrid, the engine running: the genset at the strategy's power
 * fraction u_series of the rated power (no more than the bus takes: the
 * motor's demand at its command tm_cmd, the accessories and the battery's
 * charge limit pmin), on the optimal line; the generator holds the speed
 * on the line (its torque balances the engine's: quasi-static genset
 * speed). Sets the engine's speed and torque; *p_gen the generator's
 * electrical power (< 0 delivered). */
static pt_status genset_step(const pt_sim *sim, pt_sim_state *s, double u_series, double w_m, double tm_cmd,
                             double pmin, double *p_gen)
{
    const pt_powertrain *p = sim->p;
    const pt_engine *e = p->engine;
    const pt_motor *m = p->motor;
    double pe = clamp(u_series * sim->fx.e_rated_w, 0.0, sim->fx.e_rated_w);
    double p_take = (m ? pt__motor_electric_power_(m, w_m, tm_cmd > 0.0 ? tm_cmd : 0.0) : 0.0) + p->acc_elec_w - pmin;
    if (pe > p_take) pe = p_take > 0.0 ? p_take : 0.0;
    s->w_e = genset_speed(sim, pe);
    double t_acc = acc_torque(p, s->w_e);
    double te_cmd = clamp(pe / s->w_e + t_acc, pt__engine_drag_(e, s->w_e), eng_tmax(sim, s->w_e));
    double te_new;
    if (pt_engine_torque_response(&te_new, e, s->t_e, te_cmd, s->param[PT_SIM_P_DT]) != PT_OK) return pt_last_status();
    s->t_e = clamp(te_new, pt__engine_drag_(e, s->w_e), eng_tmax(sim, s->w_e));
    double wg = p->generator_ratio * s->w_e, tg = -(s->t_e - t_acc) / p->generator_ratio;
    double lim = pt__motor_peak_generating_(p->generator, fabs(wg));
    if (tg < -lim) { /* the generator limits the engine */
        tg = -lim;
        s->t_e = -tg * p->generator_ratio + t_acc;
    }
    *p_gen = pt__motor_electric_power_(p->generator, wg, tg);
    return PT_OK;
}

/* Battery over the step (paper 002 eq. 11-13): the bus power *p_bat =
 * motor + generator (p_gen) + accessories, the Rint current *i_bat and
 * terminal voltage *u_bat at the step's open-circuit state (voc, rdis,
 * rchg of the SOC soc at its start; read again where the step did not),
 * and the SOC after it. */
static void battery_step(const pt_sim *sim, pt_sim_state *s, double soc, double w_m, double p_gen, double voc,
                         double rdis, double rchg, double *p_bat, double *i_bat, double *u_bat)
{
    const pt_powertrain *p = sim->p;
    const pt_motor *m = p->motor;
    double pm = m ? pt__motor_electric_power_(m, w_m, s->t_m) : 0.0;
    *p_bat = pm + p_gen + p->acc_elec_w;
    if (!m) pt__battery_state_(p->battery, soc, &voc, &rdis, &rchg);
    else if (voc == 0.0) pt__battery_state_(p->battery, soc, &voc, &rdis, &rchg);
    double r_bat = *p_bat >= 0.0 ? rdis : rchg;
    *i_bat = pt__battery_current_rint(voc, r_bat, *p_bat);
    *u_bat = voc - *i_bat * r_bat; /* Rint terminal voltage (paper 002 eq. 11) */
    /* paper 002 eq. 12-13; the window limits keep the SOC inside
     * [soc_min, soc_max] but for the lags' round-off */
    s->soc = pt__battery_next_soc_(p->battery, soc, *i_bat, s->param[PT_SIM_P_DT]);
}

/* The step's pt_op_mode from the state after it: standstill, braking
 * (regenerating when the motor brakes), the engine driving through the
 * clutch (tc_out > 0) alone, with the motor or charging through it, the
 * series genset charging (p_bat < 0) or with the battery, else electric. */
static int step_mode(const pt_sim_state *s, bool series, bool motor, double v_new, double t_src, double f_brake,
                     double tc_out, double p_bat)
{
    bool eng_drive = s->engine_on && s->clutch != PT_CLUTCH_OPEN && tc_out > 0.0 && !series;
    if (v_new <= 0.0 && t_src <= 0.0) return PT_MODE_STANDSTILL;
    if (f_brake > 0.0 || t_src < 0.0) return (motor && s->t_m < 0.0) ? PT_MODE_REGEN : PT_MODE_BRAKING;
    if (eng_drive && motor && s->t_m < 0.0) return PT_MODE_CHARGING;
    if (eng_drive && motor && s->t_m > 0.0) return PT_MODE_HYBRID;
    if (eng_drive) return PT_MODE_ENGINE_ONLY;
    if (series && s->engine_on && p_bat < 0.0) return PT_MODE_CHARGING;
    if (series && s->engine_on) return PT_MODE_HYBRID;
    return PT_MODE_MOTOR_ONLY;
}

pt_status pt__sim_step_(pt_sim *sim)
{
    const pt_powertrain *p = sim->p;
    const pt_engine *e = p->engine;
    const pt_motor *m = p->motor;
    const pt_battery *bat = p->battery;
    pt_sim_state s = sim->s; /* work on a copy: a refused step changes nothing */
    double dt = s.param[PT_SIM_P_DT], r = p->radius;
    double grade = s.input[PT_SIM_IN_GRADE];
    double clutch_in = s.input[PT_SIM_IN_CLUTCH];
    bool manual_clutch = clutch_in >= 0.0;
    bool parallel = pt__powertrain_parallel(p);
    bool series = pt__powertrain_genset(p);
    bool dyno = s.input[PT_SIM_IN_WHEEL_SPEED] >= 0.0, has_driver = s.input[PT_SIM_IN_TARGET_SPEED] >= 0.0;
    /* the bench's gear, 0-based; any input <= 0 (down to -1e300, which no
     * int holds) is the shift strategy: -1 */
    int g_cmd = s.input[PT_SIM_IN_GEAR] >= 1.0 ? (int)s.input[PT_SIM_IN_GEAR] - 1 : -1;
    int mode_req = (int)s.input[PT_SIM_IN_MODE];   /* 0 the strategy, 1 electric, 2 engine */
    const pt_sim_fixed *fx = &sim->fx;
    if (dyno && has_driver)
        return pt__error(PT_E_STATE, "simulation: the built-in driver (input target_speed_m_s = %s) and the "
                                    "dynamometer (input wheel_speed_rad_s = %s) are both on: set one of them < 0",
                        pt__fmt_double((char[32]){0}, s.input[PT_SIM_IN_TARGET_SPEED]),
                        pt__fmt_double((char[32]){0}, s.input[PT_SIM_IN_WHEEL_SPEED]));
    if (g_cmd >= 0 && g_cmd != s.gear) shift_to(sim, &s, g_cmd, manual_clutch); /* the bench's gear, from now */
    int g = s.gear;
    double i = sim->fx.total[g];
    double w_w = s.v / r, w_in = w_w * i, w_ec = fx->s1 * w_in, w_m = fx->s2 * w_in;
    double lw = sim->launch_w;

    if (s.fuel_empty && e)
        return pt__error(PT_E_INFEASIBLE, "simulation: the fuel tank is empty (%s g used at t = %s s): the run is over",
                        pt__fmt_double((char[32]){0}, s.fuel_g), pt__fmt_double((char[32]){0}, s.t));

    /* ---- pedals: the bench's, or the built-in driver's -------------------- */
    double m_eq = sim->fx.m_eq;
    double f_brake_max = sim->fx.mass * s.param[PT_SIM_P_BRAKE_MAX_DECEL];
    /* the motor's peak torque at the gearbox input */
    double tm_max_in = 0.0;
    if (m && fabs(w_m) <= fx->m_max_w) tm_max_in = pt__cp_path_out(fx->s2, fx->eta2, pt__motor_peak_motoring_(m, fabs(w_m)), 1.0);
    double t_in_max = input_torque_max(sim, w_in, tm_max_in, e != NULL);
    double eta_f = sim->fx.eta_fwd[g], eta_r = sim->fx.eta_rev[g];
    double acc = s.input[PT_SIM_IN_ACCEL_PEDAL], brk = s.input[PT_SIM_IN_BRAKE_PEDAL];
    bool coupled_now = s.engine_on && s.clutch == PT_CLUTCH_LOCKED;
    double f_road0 = road(p, s.v, grade); /* at the start of the step: the driver's and Heun's first stage */
    if (has_driver) {
        double m_eff = m_eq + input_inertia(sim, g, coupled_now) * i * i * eta_f / (r * r);
        driver(&s, m_eff, f_road0, t_in_max * i * eta_f / r, f_brake_max, &acc, &brk);
    }
    double t_dem = acc * t_in_max;     /* source torque demand at the gearbox input */
    double f_brake = brk * f_brake_max; /* braking force demand at the wheels */
    if (acc > 0.0 && brk > 0.0 && !has_driver) t_dem = 0.0; /* brake overrides */

    /* ---- the control unit: the powertrain's strategy (lib/powertrain/control.c),
     * the same rules and parameters as the backward simulation ------------ */
    double soc = s.soc;
    const pt_ems *ctl = &sim->ems;
    pt_ems_state es = {.genset_on = s.genset_on != 0, .cs_phase = s.cs_phase != 0};
    /* the battery's power limits within its SOC window (pt__battery_window_limits, as backward) */
    double voc = 0.0, rdis = 0.0, rchg = 0.0, pmax = HUGE_VAL, pmin = -HUGE_VAL;
    if (bat) {
        pt__battery_state_(bat, soc, &voc, &rdis, &rchg);
        pt__battery_limits_at(bat, voc, rdis, rchg, &pmax, &pmin);
        pt__battery_window_limits(bat, soc, dt, voc, rdis, rchg, &pmax, &pmin);
    }
    bool driving = t_dem > 0.0, standstill = s.v <= 0.0 && !driving;
    double p_wheel = driving ? t_dem * w_in * eta_f : -f_brake * s.v; /* the demand at the wheels */
    double u_series = 0.0; /* series: the genset's power fraction */
    bool want_engine = false;
    if (e && !s.fuel_empty) {
        if (series) {
            double tm_dem = m && driving ? pt__cp_path_in(fx->s2, fx->eta2, t_dem < tm_max_in ? t_dem : tm_max_in, 1.0) : 0.0;
            u_series = pt__ems_series_u(ctl, &es, p, p_wheel, charge_need(p, m, w_m, tm_dem), soc, standstill);
            want_engine = pt__ems_hold(u_series > 0.0, s.engine_on, s.engine_timer, false);
            if (mode_req) want_engine = mode_req == 2; /* the bench's request: genset off, or on at the strategy's power */
            if (want_engine && !(u_series > 0.0)) u_series = 0.0; /* held on: idling on the line's low end */
        } else if (parallel) {
            bool ev = !standstill && pt__ems_parallel_electric(ctl, &es, s.v, p_wheel, soc);
            if (ctl->kind == PT_EMS_CD_CS && !es.cs_phase && soc <= ctl->soc_target) es.cs_phase = true;
            bool forced = false; /* the motor and battery alone cannot: the engine joins (backward's fallback) */
            if (driving && m) {
                double pel = pt__motor_electric_power_(m, w_m, pt__cp_path_in(fx->s2, fx->eta2, t_dem, 1.0)) + p->acc_elec_w;
                forced = t_dem > tm_max_in || pel > pmax;
            }
            /* in HEV mode a motor share u = 1 (the SOC above its target, a light
             * load) is electric driving too: the engine off, as backward has it */
            if (driving && !ev && !forced) ev = hybrid_share(sim, &es, &s, w_in, w_ec, t_dem, soc) >= 1.0;
            want_engine = pt__ems_hold(driving && (!ev || forced), s.engine_on, s.engine_timer, forced);
            if (mode_req == 1) want_engine = driving && forced; /* electric unless the motor and battery cannot */
            if (mode_req == 2) want_engine = driving || (s.engine_on && !standstill); /* on while moving */
        } else { /* conventional: always running, but stop-start at standstill */
            want_engine = !(p->stop_start && s.v <= 0.0 && t_dem <= 0.0);
        }
        if (manual_clutch && s.stalled && !s.engine_on) want_engine = false; /* a stalled engine under the bench's clutch stays off */
    }
    s.hev = want_engine;
    s.genset_on = es.genset_on;
    s.cs_phase = es.cs_phase;

    /* engine start / stop: a start brings the engine to the clutch's output
     * speed in one step (cranked by the starter or the P2 motor), at least to
     * its idle speed, and burns start_fuel_g */
    double fuel_step = 0.0;
    if (want_engine && !s.engine_on) {
        s.engine_on = 1;
        fuel_step += p->start_fuel_g;
        if (series) {
            s.w_e = genset_speed(sim, 0.0);
        } else if (w_ec >= lw && !manual_clutch) {
            s.w_e = w_ec;
            s.clutch = PT_CLUTCH_LOCKED;
        } else {
            s.w_e = sim->fx.e_idle_w;
            s.clutch = PT_CLUTCH_OPEN;
        }
        s.t_e = 0.0;
    } else if (!want_engine && s.engine_on && (parallel || series)) {
        engine_stop(&s);
    }

    /* ---- torque commands ------------------------------------------------- */
    double te_in = 0.0, tm_in = 0.0; /* shares of the input demand */
    if (t_dem > 0.0) {
        if (s.engine_on && e && !series) {
            double te_max_in = engine_path_max(sim, &s, w_ec);
            if (parallel) { /* the strategy's motor share u of the input torque (u < 0 charges) */
                double u = m ? hybrid_share(sim, &es, &s, w_in, w_ec, t_dem, soc) : 0.0;
                if (mode_req == 2 && u > 0.0) u = 0.0; /* engine mode: the engine drives, the motor only beyond it */
                te_in = (1.0 - u) * t_dem;
                if (te_in > te_max_in) te_in = te_max_in;
                tm_in = t_dem - te_in;
            } else {
                te_in = t_dem < te_max_in ? t_dem : te_max_in;
            }
        } else {
            tm_in = t_dem;
        }
    }
    if (tm_in > tm_max_in) tm_in = tm_max_in;
    /* regenerative braking: the motor takes the brake demand (at the input,
     * power flowing backwards through the gearbox) up to its generating
     * limit; the friction brakes take the rest (below) */
    if (f_brake > 0.0 && m && s.v > 0.0 && fabs(w_m) <= sim->fx.m_max_w) {
        double t_req = -ctl->regen_share * f_brake * r * eta_r / i; /* the regenerated share of the braking torque */
        double lim = -pt__cp_path_out(fx->s2, fx->eta2, pt__motor_peak_generating_(m, fabs(w_m)), 1.0);
        tm_in = t_req < lim ? lim : t_req;
    }
    double tm_cmd = 0.0;
    if (m) tm_cmd = pt__cp_path_in(fx->s2, fx->eta2, tm_in, 1.0);
    /* ---- clutch and engine -------------------------------------------------- */
    double t_acc = 0.0, tc_out = 0.0, t_fric = 0.0, te_cmd = 0.0;
    double engagement = 0.0;
    double p_gen = 0.0; /* series: generator electrical power (< 0 delivered) */
    if (series && s.engine_on && e && genset_step(sim, &s, u_series, w_m, tm_cmd, pmin, &p_gen) != PT_OK)
        return pt_last_status();

    /* the motor within the battery's limits (and SOC window); the bus:
     * battery = motor + accessories + generator (p_gen < 0 delivered) */
    if (bat && m) tm_cmd = bus_limited(m, w_m, tm_cmd, p->acc_elec_w + p_gen, pmax, pmin);

    if (!series && s.engine_on && e) {
        t_acc = acc_torque(p, s.w_e);
        double te_clutch = te_in > 0.0 ? pt__cp_path_in(fx->s1, fx->eta1, te_in, 1.0) / fx->cl_eta : 0.0; /* at the clutch input */
        bool braking = t_dem <= 0.0;
        if (manual_clutch) {
            engagement = clutch_in;
            if (engagement <= 0.0) s.clutch = PT_CLUTCH_OPEN;
            else if (s.clutch == PT_CLUTCH_OPEN) s.clutch = PT_CLUTCH_SLIPPING;
        } else {
            /* automatic: locked above the launch speed while driving (and for
             * engine braking in a conventional car); slipping at launch;
             * open when not driving below the launch speed */
            if (s.clutch == PT_CLUTCH_LOCKED && w_ec < 0.95 * lw)
                s.clutch = braking ? PT_CLUTCH_OPEN : PT_CLUTCH_SLIPPING;
            if (s.clutch == PT_CLUTCH_OPEN && !braking) {
                if (w_ec >= lw) {
                    s.w_e = w_ec;
                    s.clutch = PT_CLUTCH_LOCKED;
                } else {
                    s.clutch = PT_CLUTCH_SLIPPING;
                }
            }
            if (s.clutch == PT_CLUTCH_SLIPPING && braking) s.clutch = PT_CLUTCH_OPEN;
            if (parallel && braking) s.clutch = PT_CLUTCH_OPEN;
            engagement = s.clutch == PT_CLUTCH_OPEN ? 0.0 : 1.0;
            if (s.clutch == PT_CLUTCH_SLIPPING) {
                /* launch: the clutch passes the driver's engine torque, less
                 * near the stall speed, while the governor holds the engine
                 * at its launch speed */
                double avail = eng_tmax(sim, s.w_e) - t_acc;
                double want = te_clutch < avail ? te_clutch : avail;
                double guard = clamp((s.w_e - 1.2 * sim->fx.e_stall_w) / (lw - 1.2 * sim->fx.e_stall_w), 0.0, 1.0);
                want *= guard;
                engagement = want > 0.0 ? clamp(want / fx->cl_capacity, 0.0, 1.0) : 0.0;
            }
        }
        if (s.clutch == PT_CLUTCH_LOCKED) {
            s.w_e = w_ec;
            te_cmd = braking && !parallel ? pt__engine_drag_(e, s.w_e) : te_clutch + t_acc;
            if (!manual_clutch && braking && parallel) te_cmd = t_acc;
        } else {
            /* free or slipping engine: governor on its target speed */
            double target = s.clutch == PT_CLUTCH_SLIPPING && !manual_clutch ? lw : sim->fx.e_idle_w;
            double t_f = s.clutch == PT_CLUTCH_SLIPPING ? engagement * fx->cl_capacity * (s.w_e >= w_ec ? 1.0 : -1.0) : 0.0;
            te_cmd = t_f + t_acc + sim->fx.j_e * GOV_GAIN * (target - s.w_e);
            if (manual_clutch) /* the bench's clutch: the driver's torque, the governor only below idle */
                te_cmd = te_clutch + t_acc +
                         sim->fx.j_e * GOV_GAIN *
                             (target > s.w_e ? target - s.w_e : 0.0);
        }
        double we = s.w_e;
        double lo = pt__engine_drag_(e, we), hi = eng_tmax(sim, we);
        te_cmd = clamp(te_cmd, lo, hi);
        double te_new;
        if (pt_engine_torque_response(&te_new, e, s.t_e, te_cmd, dt) != PT_OK) return pt_last_status();
        s.t_e = clamp(te_new, lo, hi);
        /* the clutch: what reaches its output */
        double t_shaft = s.t_e - t_acc;
        if (s.clutch != PT_CLUTCH_OPEN) {
            double t_in_cl = t_shaft;
            if (s.clutch == PT_CLUTCH_LOCKED && p->add_inertias) t_in_cl -= sim->fx.e_inertia * fx->s1 * i * s.a / r;
            pt_clutch_state next = pt__clutch_coulomb(fx->cl_capacity, fx->cl_eta, fx->cl_lock_slip,
                                                     (pt_clutch_state)s.clutch, engagement, t_in_cl, s.w_e, w_ec,
                                                     &t_fric, &tc_out);
            if (s.clutch == PT_CLUTCH_LOCKED) {
                tc_out = t_shaft >= 0.0 ? t_shaft * fx->cl_eta : t_shaft / fx->cl_eta; /* inertia handled in the vehicle equation */
                if (next == PT_CLUTCH_SLIPPING) {
                    tc_out = t_fric * fx->cl_eta;
                    s.clutch = PT_CLUTCH_SLIPPING;
                }
            } else {
                s.clutch = next == PT_CLUTCH_LOCKED ? PT_CLUTCH_SLIPPING : next; /* locking is decided below */
            }
        }
    }

    /* ---- motor torque lag ------------------------------------------------ */
    if (m) {
        double tm_new;
        if (pt_motor_torque_response(&tm_new, m, s.t_m, tm_cmd, dt) != PT_OK) return pt_last_status();
        double wa = fabs(w_m);
        double hi = wa <= sim->fx.m_max_w ? pt__motor_peak_motoring_(m, wa) : 0.0;
        double lo = wa <= sim->fx.m_max_w ? -pt__motor_peak_generating_(m, wa) : 0.0;
        s.t_m = clamp(tm_new, lo, hi);
        /* the battery's current limit acts at once, not through the torque lag */
        if (bat) s.t_m = bus_limited(m, w_m, s.t_m, p->acc_elec_w + p_gen, pmax, pmin);
    }

    /* ---- vehicle (paper 001 eq. 1-2) ---------------------------------------- */
    bool locked = s.engine_on && s.clutch == PT_CLUTCH_LOCKED && !series;
    double t_src = 0.0; /* source torque at the gearbox input */
    if (m) t_src += pt__cp_path_out(fx->s2, fx->eta2, s.t_m, w_m >= 0.0 ? 1.0 : -1.0);
    if (s.engine_on && s.clutch != PT_CLUTCH_OPEN && !series) t_src += pt__cp_path_out(fx->s1, fx->eta1, tc_out, 1.0);
    double eta_dir = t_src >= 0.0 ? eta_f : 1.0 / eta_r;
    double t_w = t_src * i * eta_dir;
    double m_eff = m_eq + input_inertia(sim, g, locked) * i * i * eta_dir / (r * r);
    double f_trac = t_w / r;
    double f_fric = f_brake - (f_trac < 0.0 ? -f_trac : 0.0);
    if (f_fric < 0.0) f_fric = 0.0;
    if (!(s.v > 0.0) && brk > 0.0 && f_fric < f_brake) f_fric = f_brake;
    double v_new;
    if (dyno) { /* the dynamometer holds the wheels at its speed */
        v_new = s.input[PT_SIM_IN_WHEEL_SPEED] * r;
    } else {
        double a1 = (f_trac - f_fric - f_road0) / m_eff;
        if (s.v <= 0.0 && a1 < 0.0) a1 = 0.0; /* held: the car does not roll backwards */
        double v1 = s.v + a1 * dt;
        if (v1 < 0.0) v1 = 0.0;
        double a2 = (f_trac - f_fric - road(p, v1, grade)) / m_eff;
        v_new = s.v + 0.5 * (a1 + a2) * dt; /* Heun (RK2) */
        if (v_new < 0.0 || (s.v <= 0.0 && a1 <= 0.0)) v_new = 0.0;
    }
    s.a = (v_new - s.v) / dt;
    /* at the hubs: the source torque less the rotating inertia it drives and the friction brakes */
    double t_hub = t_w - input_inertia(sim, g, locked) * i * i * eta_dir * s.a / r - f_fric * r;
    s.x += 0.5 * (s.v + v_new) * dt;
    double w_ec_new = fx->s1 * v_new / r * i;

    /* ---- engine speed, clutch lock and the stall rule ------------------------- */
    if (s.engine_on && e && !series) {
        if (locked) {
            s.w_e = w_ec_new;
        } else {
            double je = sim->fx.j_e;
            double slip0 = s.w_e - w_ec;
            double we_new = s.w_e + dt * (s.t_e - t_acc - t_fric) / je; /* J_e dw_e/dt = T_e - T_acc - T_c */
            double slip1 = we_new - w_ec_new;
            if (s.clutch == PT_CLUTCH_SLIPPING && engagement > 0.0 &&
                ((slip0 > 0.0) != (slip1 > 0.0) || fabs(slip1) <= (fx->cl_lock_slip > 0.5 ? fx->cl_lock_slip : 0.5))) {
                s.clutch = PT_CLUTCH_LOCKED; /* synchronised: it sticks */
                we_new = w_ec_new;
            }
            s.w_e = we_new;
        }
        if (s.w_e < sim->fx.e_stall_w) { /* paper 001: below 500 rpm the engine stops */
            engine_stop(&s);
            s.stalled = 1;
        }
    }
    double fuel_rate = 0.0;
    if (s.engine_on && e) {
        fuel_rate = pt__engine_fuel_rate_(e, s.w_e, s.t_e); /* fuel cut-off at and below the drag torque */
        fuel_step += fuel_rate * dt;
    }
    s.fuel_g += fuel_step;
    if (e && s.fuel_g >= s.param[PT_SIM_P_FUEL_TANK_G]) { /* paper 001: the run stops when the tank is empty */
        s.fuel_g = s.param[PT_SIM_P_FUEL_TANK_G];
        s.fuel_empty = 1;
        engine_stop(&s);
    }

    /* ---- battery: Rint current and coulomb counting (paper 002 eq. 11-13) --- */
    double p_bat = 0.0, i_bat = 0.0, u_bat = 0.0;
    if (bat) battery_step(sim, &s, soc, w_m, p_gen, voc, rdis, rchg, &p_bat, &i_bat, &u_bat);

    /* ---- gear for the next step -------------------------------------------------- */
    s.v = v_new;
    s.steps += 1.0;
    s.t = s.steps * dt; /* no accumulated rounding: dt is fixed from SETUP on */
    s.shift_timer += dt;
    s.engine_timer = s.engine_on == sim->s.engine_on ? s.engine_timer + dt : 0.0; /* the control's hold */
    int g_next = g_cmd >= 0 ? g_cmd : choose_gear(sim, &s, g, v_new, acc);
    if (g_next != g) shift_to(sim, &s, g_next, manual_clutch);

    /* ---- mode and outputs ---------------------------------------------------------- */
    int mode = step_mode(&s, series, m != NULL, v_new, t_src, f_brake, tc_out, p_bat);
    s.mode = mode;
    double *o = s.out;
    o[PT_SIM_OUT_TIME] = s.t;
    o[PT_SIM_OUT_SPEED] = s.v;
    o[PT_SIM_OUT_ACCEL] = s.a;
    o[PT_SIM_OUT_DISTANCE] = s.x;
    o[PT_SIM_OUT_ENGINE_SPEED] = s.engine_on ? s.w_e : 0.0;
    o[PT_SIM_OUT_ENGINE_TORQUE] = s.engine_on ? s.t_e : 0.0;
    o[PT_SIM_OUT_FUEL_RATE] = fuel_rate;
    o[PT_SIM_OUT_ENGINE_ON] = s.engine_on;
    o[PT_SIM_OUT_MOTOR_SPEED] = m ? fx->s2 * v_new / r * sim->fx.total[s.gear] : 0.0;
    o[PT_SIM_OUT_MOTOR_TORQUE] = s.t_m;
    o[PT_SIM_OUT_SOC] = s.soc;
    o[PT_SIM_OUT_BATTERY_CURRENT] = i_bat;
    o[PT_SIM_OUT_BATTERY_POWER] = p_bat;
    o[PT_SIM_OUT_CLUTCH_STATE] = s.clutch;
    o[PT_SIM_OUT_GEAR] = s.gear + 1;
    o[PT_SIM_OUT_FUEL_USED] = s.fuel_g;
    o[PT_SIM_OUT_MODE] = mode;
    o[PT_SIM_OUT_BRAKE_FORCE] = f_fric;
    o[PT_SIM_OUT_ACCEL_PEDAL] = acc;
    o[PT_SIM_OUT_BRAKE_PEDAL] = brk;
    o[PT_SIM_OUT_TARGET_SPEED] = s.input[PT_SIM_IN_TARGET_SPEED];
    o[PT_SIM_OUT_FUEL_EMPTY] = s.fuel_empty;
    o[PT_SIM_OUT_STALLED] = s.stalled;
    o[PT_SIM_OUT_WHEEL_TORQUE] = t_hub;
    o[PT_SIM_OUT_BATTERY_VOLTAGE] = bat ? u_bat : 0.0;
    o[PT_SIM_OUT_MISS] = has_driver && fabs(s.input[PT_SIM_IN_TARGET_SPEED] - s.v) > 2.0 / 3.6;
    if (!all_finite(&s))
        return pt__error(PT_E_RANGE, "simulation: the step at t = %s s gave a non-finite state (refused)",
                        pt__fmt_double((char[32]){0}, sim->s.t));
    sim->s = s;
    return PT_OK;
}
