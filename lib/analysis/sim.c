/* The forward simulation's public surface: the FMI-like state machine,
 * parameters, inputs and outputs by id and by name, snapshots, and whole
 * cycles. The model itself is in sim_step.c. */
#include "analysis/sim.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/battery_query.h"
#include "components/clutch_query.h"
#include "components/coupler_query.h"
#include "components/cycle_query.h"
#include "components/engine_query.h"
#include "components/gearbox_query.h"
#include "components/motor_query.h"
#include "components/vehicle_query.h"
#include "analysis/params.h"
#include "core/error.h"
#include "core/warning.h"
#include "powertrain/model.h"

/* ---- names ------------------------------------------------------------------ */

/* Names, units and bounds: PT_SIM_PARAM_LIST, PT_SIM_INPUT_LIST and
 * PT_SIM_OUTPUT_LIST (the tables of lib/analysis/params.c). */
#define SIM_TABLE_(family) pt__param_table_of(family)
/* Units (SI, FMI unit syntax; "" dimensionless), whether the value is
 * discrete (a whole number that changes at steps), and a description, by
 * id: the tables behind the FMU's variables (lib/fmu) and docs/fmu.md. */
const pt_sim_var_doc pt__sim_param_docs[PT_SIM_P_COUNT] = {
    {"s", 0, "step size of the simulation"},
    {"g", 0, "fuel in the tank at the start; the run stops when it is used up"},
    {"", 0, "battery state of charge at the start (default: the control strategy's)"},
    {"m/s", 0, "vehicle speed at the start"},
    {"1/s", 0, "built-in driver: proportional gain on the speed error, per unit mass"},
    {"1/s2", 0, "built-in driver: integral gain on the speed error, per unit mass"},
    {"", 0, "built-in driver: weight of its feed-forward force (target acceleration and road load), 0..2"},
    {"W", 0, "hybrid control: the wheel power above which the engine joins (engine_on_power_w)"},
    {"", 0, "hybrid control: the SOC below which the engine charges the battery"},
    {"", 0, "hybrid control: the SOC target (soc_high of the thermostat strategy)"},
    {"W", 0, "hybrid control: the charging power"},
    {"m/s2", 0, "brake pedal 1 asks for the vehicle mass times this deceleration"},
};
const pt_sim_var_doc pt__sim_input_docs[PT_SIM_IN_COUNT] = {
    {"", 0, "accelerator pedal 0..1: share of the full-load torque at the gearbox input (the driver's while it drives)"},
    {"", 0, "brake pedal 0..1: share of mass x brake_max_decel_m_s2"},
    {"", 0, "road grade, rise over run, -1..1"},
    {"m/s", 0, ">= 0: the built-in driver follows this speed (its pedals are then outputs); < 0: driver off"},
    {"m/s2", 0, "the built-in driver's feed-forward acceleration, -100..100"},
    {"", 0, "< 0: automatic clutch; 0..1: the engagement set by the bench"},
    {"", 1, "<= 0: the shift strategy chooses the gear; 1..n: the gear, from the next step"},
    {"rad/s", 0, ">= 0: dynamometer mode, this wheel speed imposed (not with the driver); < 0: off"},
    {"", 1, "hybrids: 0 the control strategy decides; 1 electric (the engine only when the motor cannot); 2 engine on while moving"},
};
const pt_sim_var_doc pt__sim_output_docs[PT_SIM_OUT_COUNT] = {
    {"s", 0, "simulated time"},
    {"m/s", 0, "vehicle speed"},
    {"m/s2", 0, "acceleration over the last step"},
    {"m", 0, "distance driven"},
    {"rad/s", 0, "engine speed (0 when off)"},
    {"N.m", 0, "engine brake torque, accessories included"},
    {"g/s", 0, "engine fuel rate"},
    {"", 1, "1 while the engine runs"},
    {"rad/s", 0, "motor speed"},
    {"N.m", 0, "motor torque (< 0 generating)"},
    {"", 0, "battery state of charge"},
    {"A", 0, "battery current (+ discharge)"},
    {"W", 0, "battery terminal power (+ discharge)"},
    {"", 1, "clutch: 0 open, 1 slipping, 2 locked"},
    {"", 1, "gear engaged, 1-based"},
    {"g", 0, "fuel used"},
    {"", 1, "operating mode: 0 standstill, 1 engine only, 2 motor only, 3 hybrid, 4 charging, 5 regenerating, 6 friction braking"},
    {"N", 0, "friction brake force"},
    {"", 0, "accelerator pedal in use (the driver's when it drives)"},
    {"", 0, "brake pedal in use"},
    {"m/s", 0, "target speed of the built-in driver (-1: off)"},
    {"", 1, "1 once the fuel tank ran dry"},
    {"", 1, "1 once the engine stalled"},
    {"N.m", 0, "torque at the wheel hubs (what a dynamometer measures)"},
    {"V", 0, "battery terminal voltage (0 without a battery)"},
    {"", 1, "1 when the built-in driver is more than 2 km/h off its target"},
};
static const char *const phase_names[] = {"CREATED", "SETUP", "INITIALISED", "STEPPING", "TERMINATED"};

static pt_status lookup(int32_t *out, const char *name, pt_param_family family, const char *what)
{
    if (!out || !name) return pt__error(PT_E_INVALID_ARG, "pt_sim_%s_id: NULL argument", what);
    const pt_param_info *pi = pt__param_find_name(SIM_TABLE_(family), name);
    if (!pi) return pt__param_not_found(SIM_TABLE_(family), "simulation", what, name);
    *out = pi->id;
    return PT_OK;
}

pt_status pt_sim_param_id(int32_t *out, const char *name) { return lookup(out, name, PT_FAMILY_SIM_PARAM, "param"); }
pt_status pt_sim_input_id(int32_t *out, const char *name) { return lookup(out, name, PT_FAMILY_SIM_INPUT, "input"); }
pt_status pt_sim_output_id(int32_t *out, const char *name) { return lookup(out, name, PT_FAMILY_SIM_OUTPUT, "output"); }
const char *pt_sim_param_name(int32_t id) { return pt__param_key(PT_FAMILY_SIM_PARAM, id); }
const char *pt_sim_input_name(int32_t id) { return pt__param_key(PT_FAMILY_SIM_INPUT, id); }
const char *pt_sim_output_name(int32_t id) { return pt__param_key(PT_FAMILY_SIM_OUTPUT, id); }

/* ---- state machine helpers -------------------------------------------------- */

#define NEED(cond, fn)                                                            \
    do {                                                                          \
        if (!(cond)) return pt__error(PT_E_INVALID_ARG, "%s: NULL argument", fn); \
    } while (0)

static pt_status bad_state(const pt_sim *sim, const char *fn, const char *allowed)
{
    return pt__error(PT_E_STATE, "%s: not allowed in state %s (allowed in %s)", fn, phase_names[sim->s.phase], allowed);
}

#define IN_PHASE(sim, mask) ((1u << (unsigned)(sim)->s.phase) & (mask))
#define M_CREATED (1u << PT_SIM_CREATED)
#define M_SETUP (1u << PT_SIM_SETUP)
#define M_INIT (1u << PT_SIM_INITIALISED)
#define M_STEP (1u << PT_SIM_STEPPING)
#define M_TERM (1u << PT_SIM_TERMINATED)

static void defaults(pt_sim *sim)
{
    const pt_powertrain *p = sim->p;
    pt_sim_state *s = &sim->s;
    memset(s, 0, sizeof *s);
    s->phase = PT_SIM_CREATED;
    s->param[PT_SIM_P_DT] = 0.01;
    s->param[PT_SIM_P_FUEL_TANK_G] = 35000.0;
    /* the initial SOC by the strategy's rule, as the backward simulation's */
    double lo = 0.0, hi = 1.0;
    if (p->battery) pt__battery_window(p->battery, &lo, &hi);
    s->param[PT_SIM_P_INITIAL_SOC] = p->battery ? pt__ems_default_soc0(&p->strategy, lo, hi) : 0.6;
    s->param[PT_SIM_P_INITIAL_SPEED] = 0.0;
    s->param[PT_SIM_P_DRIVER_KP] = 4.0;
    s->param[PT_SIM_P_DRIVER_KI] = 1.0;
    s->param[PT_SIM_P_DRIVER_KFF] = 1.0;
    /* the control unit's parameters: the powertrain's strategy's, which the
     * bench may override in SETUP (control_overrides) */
    const pt_ems *c = &p->strategy;
    s->param[PT_SIM_P_EV_POWER_W] = c->engine_on_power;
    s->param[PT_SIM_P_SOC_LOW] = c->soc_low;
    s->param[PT_SIM_P_SOC_HIGH] = c->kind == PT_EMS_THERMOSTAT ? c->soc_high : c->soc_target;
    s->param[PT_SIM_P_CHARGE_POWER_W] = c->charge_power;
    s->param[PT_SIM_P_BRAKE_MAX_DECEL] = 8.0;
    s->input[PT_SIM_IN_TARGET_SPEED] = -1.0;
    s->input[PT_SIM_IN_CLUTCH] = -1.0;
    s->input[PT_SIM_IN_GEAR] = 0.0;
    s->input[PT_SIM_IN_WHEEL_SPEED] = -1.0;
}

/* The powertrain's strategy with the bench's control parameters: ev_power_w
 * is its engine_on_power_w, soc_low its soc_low, soc_high its soc_target
 * (soc_high for the thermostat), charge_power_w its charge_power_w. */
static void control_overrides(pt_sim *sim)
{
    const double *q = sim->s.param;
    pt_ems *c = &sim->ems;
    *c = sim->p->strategy;
    c->engine_on_power = q[PT_SIM_P_EV_POWER_W];
    c->soc_low = q[PT_SIM_P_SOC_LOW];
    if (c->kind == PT_EMS_THERMOSTAT) c->soc_high = q[PT_SIM_P_SOC_HIGH];
    else c->soc_target = q[PT_SIM_P_SOC_HIGH];
    c->charge_power = q[PT_SIM_P_CHARGE_POWER_W];
}

/* FNV-1a 64 of n bytes, continuing from h (FNV_OFFSET to start): the
 * powertrain's fingerprint (of its JSON) and the snapshots' checksum. */
#define FNV_OFFSET 1469598103934665603ull
static uint64_t fnv1a(uint64_t h, const void *t, size_t n)
{
    const unsigned char *b = t;
    for (size_t k = 0; k < n; ++k) {
        h ^= b[k];
        h *= 1099511628211ull;
    }
    return h;
}

/* The components' state-independent values for the step, through their
 * query functions (the powertrain is immutable: read once). */
static void fixed_init(pt_sim_fixed *fx, const pt_powertrain *p)
{
    memset(fx, 0, sizeof *fx);
    pt__coupler_paths(p->coupler, &fx->s1, &fx->s2, &fx->eta1, &fx->eta2);
    if (p->engine) {
        fx->e_stall_w = pt__engine_stall_speed_(p->engine);
        fx->e_idle_w = pt__engine_idle_speed_(p->engine);
        fx->e_max_w = pt__engine_max_speed_(p->engine);
        fx->e_rated_w = pt__engine_rated_power_w_(p->engine);
        fx->e_inertia = pt__engine_inertia_(p->engine);
    }
    fx->j_e = fx->e_inertia > PT_SIM_J_E_MIN ? fx->e_inertia : PT_SIM_J_E_MIN;
    if (p->motor) fx->m_max_w = pt__motor_max_speed_(p->motor);
    if (p->clutch) {
        pt__clutch_values_(p->clutch, &fx->cl_capacity, &fx->cl_eta, &fx->cl_lock_slip);
    } else { /* no clutch given: an ideal one of ample capacity (twice the engine's peak torque) */
        double tpk = p->engine ? pt__engine_peak_torque_(p->engine) : 0.0;
        fx->cl_capacity = 2.0 * tpk + 1.0;
        fx->cl_eta = 1.0;
        fx->cl_lock_slip = 0.0;
    }
    fx->mass = pt__vehicle_mass_kg_(p->vehicle);
    fx->m_eq = pt__vehicle_equivalent_mass_kg_(p->vehicle);
    fx->gears = pt__powertrain_gears(p);
    for (int g = 0; g < fx->gears; ++g) {
        fx->total[g] = pt__gearbox_total_ratio_(p->gearbox, g);
        fx->eta_fwd[g] = pt__gearbox_eta_forward_(p->gearbox, g);
        fx->eta_rev[g] = pt__gearbox_eta_reverse_(p->gearbox, g);
    }
}

pt_status pt_sim_new(pt_sim **out, const pt_powertrain *p)
{
    NEED(out, "pt_sim_new");
    *out = NULL;
    NEED(p, "pt_sim_new");
    size_t need = 0;
    pt_status st = pt_powertrain_to_json(NULL, 0, &need, p);
    if (st != PT_OK && st != PT_E_BUFFER_TOO_SMALL) return st;
    char *text = malloc(need + 1);
    if (!text) return pt__error(PT_E_NOMEM, "simulation: out of memory");
    st = pt_powertrain_to_json(text, need + 1, &need, p);
    if (st != PT_OK) {
        free(text);
        return st;
    }
    pt_sim *sim = calloc(1, sizeof *sim);
    if (!sim) {
        free(text);
        return pt__error(PT_E_NOMEM, "simulation: out of memory");
    }
    sim->fp = fnv1a(FNV_OFFSET, text, strlen(text));
    free(text);
    sim->p = p;
    sim->launch_w = pt__powertrain_launch_speed(p);
    fixed_init(&sim->fx, p);
    /* what the forward model leaves out (docs/models.md "Torque converter") */
    pt__warning_enter();
    if (pt__gearbox_has_converter_(p->gearbox))
        pt__warn("/gearbox/torque_converter", "the forward simulation treats the torque converter as locked (the "
                "launch slips in its clutch model, without torque multiplication); the backward simulation models "
                "its slip");
    if (pt__gearbox_is_cvt_(p->gearbox))
        pt__warn("/gearbox/cvt", "the forward simulation steps the CVT through its ratios as gears; the backward "
                "simulation sets its ratio continuously");
    if (pt__gearbox_has_drag_(p->gearbox))
        pt__warn("/gearbox/drag_torque_nm", "the forward simulation leaves out the gearbox drag torque; the backward "
                "simulation includes it");
    pt__warning_leave(PT_OK);
    defaults(sim);
    control_overrides(sim);
    *out = sim;
    return PT_OK;
}

void pt_sim_free(pt_sim *sim) { free(sim); }

pt_status pt_sim_phase_of(int32_t *out, const pt_sim *sim)
{
    NEED(out && sim, "pt_sim_phase_of");
    *out = sim->s.phase;
    return PT_OK;
}

pt_status pt_sim_setup(pt_sim *sim)
{
    NEED(sim, "pt_sim_setup");
    if (!IN_PHASE(sim, M_CREATED)) return bad_state(sim, "pt_sim_setup", "CREATED");
    sim->s.phase = PT_SIM_SETUP;
    return PT_OK;
}

static pt_status check_input(const pt_sim *sim, int id, double value);

pt_status pt_sim_set_param(pt_sim *sim, pt_sim_param id, double value)
{
    NEED(sim, "pt_sim_set_param");
    if (!IN_PHASE(sim, M_SETUP)) return bad_state(sim, "pt_sim_set_param", "SETUP");
    if ((int)id < 0 || (int)id >= PT_SIM_P_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_sim_set_param: no parameter id %d (0..%d)", (int)id, PT_SIM_P_COUNT - 1);
    pt_status s = pt__param_validate(SIM_TABLE_(PT_FAMILY_SIM_PARAM), id, value, "pt_sim_set_param");
    if (s != PT_OK) return s;
    sim->s.param[id] = value;
    return PT_OK;
}

pt_status pt_sim_get_param(double *out, const pt_sim *sim, pt_sim_param id)
{
    NEED(out && sim, "pt_sim_get_param");
    if ((int)id < 0 || (int)id >= PT_SIM_P_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_sim_get_param: no parameter id %d (0..%d)", (int)id, PT_SIM_P_COUNT - 1);
    *out = sim->s.param[id];
    return PT_OK;
}

/* The initial gear for a speed: the lowest gear in which the engine (motor)
 * stays within its maximum speed and, if possible, above its launch speed. */
static int initial_gear(const pt_sim *sim, double v, bool *ok)
{
    const pt_powertrain *p = sim->p;
    const pt_sim_fixed *fx = &sim->fx;
    double ww = v / p->radius;
    *ok = true;
    if (v <= 0.0) return 0;
    double s1 = fx->s1, s2 = fx->s2;
    int best = -1;
    for (int g = 0; g < fx->gears; ++g) {
        double wi = ww * fx->total[g];
        bool fits = true;
        bool drive_engine = pt__powertrain_engine_drives_wheels(p);
        if (drive_engine && s1 * wi > 0.9 * fx->e_max_w) fits = false;
        if (p->motor && s2 * wi > fx->m_max_w) fits = false;
        if (!fits) continue;
        if (best < 0) best = g;
        if (drive_engine && s1 * wi >= 1.3 * sim->launch_w) best = g;
        if (!drive_engine) break;
    }
    if (best < 0) {
        *ok = false;
        return fx->gears - 1;
    }
    return best;
}

pt_status pt_sim_initialise(pt_sim *sim)
{
    NEED(sim, "pt_sim_initialise");
    if (!IN_PHASE(sim, M_SETUP)) return bad_state(sim, "pt_sim_initialise", "SETUP");
    pt_sim_state *s = &sim->s;
    const pt_powertrain *p = sim->p;
    char a[32], b[32];
    bool hybrid_rules = p->strategy.kind != PT_EMS_NONE;
    if (hybrid_rules && !(s->param[PT_SIM_P_SOC_HIGH] > s->param[PT_SIM_P_SOC_LOW]))
        return pt__error(PT_E_RANGE, "simulation: parameter soc_high (%s) must be above soc_low (%s)",
                        pt__fmt_double(a, s->param[PT_SIM_P_SOC_HIGH]), pt__fmt_double(b, s->param[PT_SIM_P_SOC_LOW]));
    control_overrides(sim);
    if (p->battery) {
        double soc0 = s->param[PT_SIM_P_INITIAL_SOC], lo, hi;
        pt__battery_window(p->battery, &lo, &hi);
        if (!(soc0 >= lo && soc0 <= hi))
            return pt__error(PT_E_RANGE, "simulation: parameter initial_soc (%s) is outside the battery's window "
                                        "[soc_min %s, soc_max %s]", pt__fmt_double(a, soc0), pt__fmt_double(b, lo),
                            pt__fmt_double((char[32]){0}, hi));
    }
    double v = s->param[PT_SIM_P_INITIAL_SPEED];
    bool ok;
    int g = initial_gear(sim, v, &ok);
    if (!ok)
        return pt__error(PT_E_RANGE, "simulation: initial speed %s m/s is beyond the speed limits in every gear",
                        pt__fmt_double(a, v));
    pt_sim_state n = *s;
    n.gear = g;
    n.v = v;
    n.t = n.x = n.a = 0.0;
    n.soc = p->battery ? n.param[PT_SIM_P_INITIAL_SOC] : 0.0;
    n.fuel_g = 0.0;
    n.t_e = n.t_m = n.w_e = 0.0;
    n.clutch = PT_CLUTCH_OPEN;
    n.engine_on = 0;
    n.hev = 0;
    pt_ems_state es;
    pt__ems_start(&sim->ems, &es, n.soc);
    n.genset_on = es.genset_on;
    n.cs_phase = es.cs_phase;
    n.shift_timer = 1e9;
    n.engine_timer = 1e9; /* no hold at the start */
    if (pt__powertrain_engine_only(p) && !(p->stop_start && v <= 0.0)) {
        double we = v / p->radius * sim->fx.total[g];
        n.engine_on = 1;
        if (we >= sim->launch_w) {
            n.w_e = we;
            n.clutch = PT_CLUTCH_LOCKED;
        } else {
            n.w_e = sim->fx.e_idle_w;
        }
    }
    n.phase = PT_SIM_INITIALISED;
    double *o = n.out;
    memset(o, 0, sizeof n.out);
    o[PT_SIM_OUT_SPEED] = v;
    o[PT_SIM_OUT_ENGINE_SPEED] = n.w_e;
    o[PT_SIM_OUT_ENGINE_ON] = n.engine_on;
    o[PT_SIM_OUT_MOTOR_SPEED] = p->motor ? sim->fx.s2 * v / p->radius * sim->fx.total[g] : 0.0;
    o[PT_SIM_OUT_SOC] = n.soc;
    o[PT_SIM_OUT_CLUTCH_STATE] = n.clutch;
    o[PT_SIM_OUT_GEAR] = g + 1;
    o[PT_SIM_OUT_MODE] = v > 0.0 ? PT_MODE_MOTOR_ONLY : PT_MODE_STANDSTILL;
    o[PT_SIM_OUT_TARGET_SPEED] = n.input[PT_SIM_IN_TARGET_SPEED];
    if (p->battery) { /* at rest: the open-circuit voltage */
        double voc, rdis, rchg;
        pt__battery_state_(p->battery, n.soc, &voc, &rdis, &rchg);
        o[PT_SIM_OUT_BATTERY_VOLTAGE] = voc;
    }
    *s = n;
    return PT_OK;
}

pt_status pt_sim_set_input(pt_sim *sim, pt_sim_input id, double value)
{
    NEED(sim, "pt_sim_set_input");
    if (!IN_PHASE(sim, M_INIT | M_STEP)) return bad_state(sim, "pt_sim_set_input", "INITIALISED, STEPPING");
    if ((int)id < 0 || (int)id >= PT_SIM_IN_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_sim_set_input: no input id %d (0..%d)", (int)id, PT_SIM_IN_COUNT - 1);
    pt_status s = check_input(sim, (int)id, value);
    if (s != PT_OK) return s;
    sim->s.input[id] = value;
    if (id == PT_SIM_IN_TARGET_SPEED) sim->s.out[PT_SIM_OUT_TARGET_SPEED] = value;
    return PT_OK;
}

/* The bounds of PT_SIM_INPUT_LIST, and for the PT_PARAM_NARROWED ones
 * first what this powertrain allows: the gears it has, whether it is a
 * hybrid, its wheel radius. */
static pt_status check_input(const pt_sim *sim, int id, double value)
{
    char b[64];
    bool ok = isfinite(value);
    const char *want = "";
    switch (id) {
    case PT_SIM_IN_GEAR: {
        /* a gear the gearbox has, or <= 0 for the shift strategy */
        int n_gears = sim->fx.gears;
        ok = ok && (value <= 0.0 || (value == floor(value) && value <= n_gears));
        if (!ok) snprintf(b, sizeof b, "<= 0 (the shift strategy) or a whole gear 1..%d", n_gears);
        want = b;
        break;
    }
    case PT_SIM_IN_MODE: {
        bool hybrid = sim->p->engine && sim->p->motor; /* p2, torque_coupled, series */
        ok = ok && (value == 0.0 || (hybrid && (value == 1.0 || value == 2.0)));
        want = hybrid ? "0 (the strategy), 1 (electric) or 2 (engine)" : "0 (this powertrain is not a hybrid)";
        break;
    }
    case PT_SIM_IN_WHEEL_SPEED: {
        double w_max = 200.0 / sim->p->radius; /* the speed limit of the target speed, at the wheel */
        ok = ok && value <= w_max;
        if (!ok) snprintf(b, sizeof b, "<= %.6g rad/s (200 m/s; < 0: off)", w_max);
        want = b;
        break;
    }
    default: return pt__param_validate(SIM_TABLE_(PT_FAMILY_SIM_INPUT), id, value, "pt_sim_set_input");
    }
    char v[32];
    if (!ok)
        return pt__error(PT_E_RANGE, "simulation: input %s: expected a number %s, got %s",
                        pt__param_key(PT_FAMILY_SIM_INPUT, id), want, pt__fmt_double(v, value));
    /* the narrowed ones within the table's bounds too (the table is what pt_param_describe reports) */
    return pt__param_validate(SIM_TABLE_(PT_FAMILY_SIM_INPUT), id, value, "pt_sim_set_input");
}

pt_status pt_sim_get_input(double *out, const pt_sim *sim, pt_sim_input id)
{
    NEED(out && sim, "pt_sim_get_input");
    if (!IN_PHASE(sim, M_INIT | M_STEP | M_TERM))
        return bad_state(sim, "pt_sim_get_input", "INITIALISED, STEPPING, TERMINATED");
    if ((int)id < 0 || (int)id >= PT_SIM_IN_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_sim_get_input: no input id %d (0..%d)", (int)id, PT_SIM_IN_COUNT - 1);
    *out = sim->s.input[id];
    return PT_OK;
}

pt_status pt_sim_step(pt_sim *sim)
{
    NEED(sim, "pt_sim_step");
    if (!IN_PHASE(sim, M_INIT | M_STEP)) return bad_state(sim, "pt_sim_step", "INITIALISED, STEPPING");
    pt_status s = pt__sim_step_(sim);
    if (s == PT_OK) sim->s.phase = PT_SIM_STEPPING;
    return s;
}

pt_status pt_sim_get_output(double *out, const pt_sim *sim, pt_sim_output id)
{
    NEED(out && sim, "pt_sim_get_output");
    if (!IN_PHASE(sim, M_INIT | M_STEP | M_TERM))
        return bad_state(sim, "pt_sim_get_output", "INITIALISED, STEPPING, TERMINATED");
    if ((int)id < 0 || (int)id >= PT_SIM_OUT_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_sim_get_output: no output id %d (0..%d)", (int)id, PT_SIM_OUT_COUNT - 1);
    *out = sim->s.out[id];
    return PT_OK;
}

pt_status pt_sim_get_outputs(double *out, size_t cap, const pt_sim *sim)
{
    NEED(out && sim, "pt_sim_get_outputs");
    if (!IN_PHASE(sim, M_INIT | M_STEP | M_TERM))
        return bad_state(sim, "pt_sim_get_outputs", "INITIALISED, STEPPING, TERMINATED");
    size_t n = cap < PT_SIM_OUT_COUNT ? cap : PT_SIM_OUT_COUNT;
    memcpy(out, sim->s.out, n * sizeof *out);
    return PT_OK;
}

pt_status pt_sim_terminate(pt_sim *sim)
{
    NEED(sim, "pt_sim_terminate");
    if (!IN_PHASE(sim, M_INIT | M_STEP)) return bad_state(sim, "pt_sim_terminate", "INITIALISED, STEPPING");
    sim->s.phase = PT_SIM_TERMINATED;
    return PT_OK;
}

pt_status pt_sim_reset(pt_sim *sim)
{
    NEED(sim, "pt_sim_reset");
    defaults(sim);
    return PT_OK;
}

/* ---- snapshots ------------------------------------------------------------------ */

/* Record: magic u32, version u32, total size u64, powertrain fingerprint
 * u64, sizeof(pt_sim_state) u64, checksum u64 (FNV-1a 64 of the 32 bytes
 * before it, then of the state), then the state (native byte order). */
#define SNAP_HEADER 40u
#define SNAP_SIZE (SNAP_HEADER + sizeof(pt_sim_state))

static uint64_t snap_checksum(const char *buf)
{
    return fnv1a(fnv1a(FNV_OFFSET, buf, 32), buf + SNAP_HEADER, sizeof(pt_sim_state));
}

pt_status pt_sim_snapshot(char *buf, size_t cap, size_t *needed, const pt_sim *sim)
{
    NEED(sim, "pt_sim_snapshot");
    if (needed) *needed = SNAP_SIZE;
    if (!IN_PHASE(sim, M_INIT | M_STEP | M_TERM))
        return bad_state(sim, "pt_sim_snapshot", "INITIALISED, STEPPING, TERMINATED");
    if (!buf || cap < SNAP_SIZE)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_sim_snapshot: needs %zu bytes, got %zu", (size_t)SNAP_SIZE, cap);
    uint32_t magic = PT_SIM_SNAPSHOT_MAGIC, version = PT_SIM_SNAPSHOT_VERSION;
    uint64_t size = SNAP_SIZE, fp = sim->fp, ss = sizeof(pt_sim_state);
    memcpy(buf, &magic, 4);
    memcpy(buf + 4, &version, 4);
    memcpy(buf + 8, &size, 8);
    memcpy(buf + 16, &fp, 8);
    memcpy(buf + 24, &ss, 8);
    memcpy(buf + SNAP_HEADER, &sim->s, sizeof sim->s);
    uint64_t sum = snap_checksum(buf);
    memcpy(buf + 32, &sum, 8);
    return PT_OK;
}

/* The range of every floating-point field of the state record but the
 * parameters and inputs (checked as pt_sim_set_param/_input do) and the
 * outputs (finite). */
static const struct {
    const char *name;
    size_t off;
    double lo, hi;
} state_ranges[] = {
    {"t", offsetof(pt_sim_state, t), 0.0, 1e12},
    {"v", offsetof(pt_sim_state, v), 0.0, 1000.0},
    {"x", offsetof(pt_sim_state, x), 0.0, 1e15},
    {"a", offsetof(pt_sim_state, a), -1000.0, 1000.0},
    {"w_e", offsetof(pt_sim_state, w_e), 0.0, 1e5},
    {"t_e", offsetof(pt_sim_state, t_e), -1e7, 1e7},
    {"t_m", offsetof(pt_sim_state, t_m), -1e7, 1e7},
    {"soc", offsetof(pt_sim_state, soc), 0.0, 1.0},
    {"fuel_g", offsetof(pt_sim_state, fuel_g), 0.0, 1e12},
    {"drv_int", offsetof(pt_sim_state, drv_int), -1e12, 1e12},
    {"shift_timer", offsetof(pt_sim_state, shift_timer), 0.0, 1e12},
    {"engine_timer", offsetof(pt_sim_state, engine_timer), 0.0, 1e12},
    {"steps", offsetof(pt_sim_state, steps), 0.0, 9007199254740992.0},
};

/* Every field of a restored record in its range; the message names it. */
static pt_status state_check(const pt_sim *sim, const pt_sim_state *s)
{
    static const char fn[] = "pt_sim_restore: the snapshot's";
    const int32_t ints[][3] = {{s->phase, PT_SIM_INITIALISED, PT_SIM_TERMINATED},
                               {s->gear, 0, sim->fx.gears - 1},
                               {s->clutch, PT_CLUTCH_OPEN, PT_CLUTCH_LOCKED},
                               {s->engine_on, 0, 1}, {s->hev, 0, 1}, {s->genset_on, 0, 1},
                               {s->fuel_empty, 0, 1}, {s->stalled, 0, 1},
                               {s->mode, PT_MODE_STANDSTILL, PT_MODE_BRAKING}, {s->cs_phase, 0, 1}};
    static const char *const int_names[] = {"phase",    "gear",       "clutch",  "engine_on", "hev",
                                            "genset_on", "fuel_empty", "stalled", "mode",      "cs_phase"};
    for (size_t k = 0; k < sizeof ints / sizeof *ints; ++k)
        if (ints[k][0] < ints[k][1] || ints[k][0] > ints[k][2])
            return pt__error(PT_E_RANGE, "%s %s = %d: expected an integer in [%d, %d]", fn, int_names[k], ints[k][0],
                            ints[k][1], ints[k][2]);
    char a[32], b[32], c[32];
    for (size_t k = 0; k < sizeof state_ranges / sizeof *state_ranges; ++k) {
        double v;
        memcpy(&v, (const char *)s + state_ranges[k].off, sizeof v);
        if (!(v >= state_ranges[k].lo && v <= state_ranges[k].hi))
            return pt__error(PT_E_RANGE, "%s %s = %s: expected a number in [%s, %s]", fn, state_ranges[k].name,
                            pt__fmt_double(a, v), pt__fmt_double(b, state_ranges[k].lo),
                            pt__fmt_double(c, state_ranges[k].hi));
    }
    if (s->steps != floor(s->steps))
        return pt__error(PT_E_RANGE, "%s steps = %s: expected a whole number", fn, pt__fmt_double(a, s->steps));
    for (int k = 0; k < PT_SIM_P_COUNT; ++k)
        if (pt__param_validate(SIM_TABLE_(PT_FAMILY_SIM_PARAM), k, s->param[k], fn) != PT_OK) return pt__error_prefix(PT_E_RANGE, "pt_sim_restore: the snapshot");
    for (int k = 0; k < PT_SIM_IN_COUNT; ++k)
        if (check_input(sim, k, s->input[k]) != PT_OK) return pt__error_prefix(PT_E_RANGE, "pt_sim_restore: the snapshot");
    for (int k = 0; k < PT_SIM_OUT_COUNT; ++k)
        if (!isfinite(s->out[k]))
            return pt__error(PT_E_RANGE, "%s output %s = %s: expected a finite number", fn,
                            pt__param_key(PT_FAMILY_SIM_OUTPUT, (int32_t)k), pt__fmt_double(a, s->out[k]));
    return PT_OK;
}

pt_status pt_sim_restore(pt_sim *sim, const char *buf, size_t len)
{
    NEED(sim && buf, "pt_sim_restore");
    if (!IN_PHASE(sim, M_INIT | M_STEP | M_TERM))
        return bad_state(sim, "pt_sim_restore", "INITIALISED, STEPPING, TERMINATED");
    uint32_t magic, version;
    uint64_t size, fp, ss, sum;
    if (len < SNAP_HEADER) return pt__error(PT_E_INVALID_ARG, "pt_sim_restore: %zu bytes is not a snapshot", len);
    memcpy(&magic, buf, 4);
    memcpy(&version, buf + 4, 4);
    memcpy(&size, buf + 8, 8);
    memcpy(&fp, buf + 16, 8);
    memcpy(&ss, buf + 24, 8);
    memcpy(&sum, buf + 32, 8);
    if (magic != PT_SIM_SNAPSHOT_MAGIC) return pt__error(PT_E_INVALID_ARG, "pt_sim_restore: not a simulation snapshot");
    if (version != PT_SIM_SNAPSHOT_VERSION)
        return pt__error(PT_E_INVALID_ARG,
                        "pt_sim_restore: the snapshot is of another version (%u), this library reads version %u",
                        (unsigned)version, PT_SIM_SNAPSHOT_VERSION);
    if (len != SNAP_SIZE)
        return pt__error(PT_E_INVALID_ARG, "pt_sim_restore: snapshot of %zu bytes, expected %zu", len, (size_t)SNAP_SIZE);
    if (size != SNAP_SIZE || ss != sizeof(pt_sim_state))
        return pt__error(PT_E_INVALID_ARG,
                        "pt_sim_restore: the snapshot's header gives %llu bytes (a state of %llu), this library's "
                        "are %zu (%zu): corrupted, or of another build",
                        (unsigned long long)size, (unsigned long long)ss, (size_t)SNAP_SIZE, sizeof(pt_sim_state));
    if (sum != snap_checksum(buf))
        return pt__error(PT_E_RANGE, "pt_sim_restore: the snapshot is corrupted (checksum mismatch)");
    if (fp != sim->fp)
        return pt__error(PT_E_INVALID_ARG, "pt_sim_restore: the snapshot is of another powertrain (vehicle)");
    pt_sim_state s;
    memcpy(&s, buf + SNAP_HEADER, sizeof s);
    pt_status st = state_check(sim, &s);
    if (st != PT_OK) return st;
    sim->s = s;
    control_overrides(sim); /* the strategy from the restored parameters */
    return PT_OK;
}

/* ---- whole cycles --------------------------------------------------------------- */

/* Cycle speed, grade and acceleration at time t (linear between samples;
 * after the end, the last sample and 0). */
static void cycle_at(const pt_cycle_view *c, double t, double *v, double *a, double *grade)
{
    double x = (t - c->t0_s) / c->dt_s;
    if (x <= 0.0) x = 0.0;
    size_t k = (size_t)x;
    if (k >= c->n - 1) {
        *v = c->speed_m_s[c->n - 1];
        *grade = c->grade[c->n - 1];
        *a = 0.0;
        return;
    }
    double f = x - (double)k;
    *v = c->speed_m_s[k] + f * (c->speed_m_s[k + 1] - c->speed_m_s[k]);
    *grade = c->grade[k] + f * (c->grade[k + 1] - c->grade[k]);
    *a = c->accel_m_s2[k];
}

pt_status pt_sim_run_cycle(double *out_summary, size_t summary_cap, double *out_series, size_t series_cap,
                           size_t *out_rows, pt_sim *sim, const pt_cycle *cycle, int32_t decimation)
{
    NEED(sim && cycle, "pt_sim_run_cycle");
    pt_cycle_view view;
    pt__cycle_view_(cycle, &view);
    const pt_cycle_view *c = &view;
    if (out_rows) *out_rows = 0;
    if (!IN_PHASE(sim, M_INIT)) return bad_state(sim, "pt_sim_run_cycle", "INITIALISED");
    if (sim->s.input[PT_SIM_IN_WHEEL_SPEED] >= 0.0)
        return pt__error(PT_E_STATE, "pt_sim_run_cycle: the dynamometer is on (input wheel_speed_rad_s >= 0): a cycle "
                                    "is driven by the built-in driver; set wheel_speed_rad_s < 0 first");
    if (decimation < 1) return pt__error(PT_E_RANGE, "pt_sim_run_cycle: decimation %d: expected >= 1", (int)decimation);
    double dt = sim->s.param[PT_SIM_P_DT];
    double duration = c->dt_s * (double)(c->n - 1);
    double whole = ceil(duration / dt - 1e-9);
    if (!(whole <= PT_SIM_MAX_CYCLE_STEPS)) {
        char a[32], b[32], d[32];
        return pt__error(PT_E_LIMIT,
                        "pt_sim_run_cycle: %s steps (a cycle of %s s at dt_s = %s) exceed the limit of %.0f steps",
                        pt__fmt_double(a, whole), pt__fmt_double(b, duration), pt__fmt_double(d, dt),
                        (double)PT_SIM_MAX_CYCLE_STEPS);
    }
    size_t steps = (size_t)whole;
    size_t rows = steps / (size_t)decimation + 1;
    if (out_series && series_cap < rows * PT_SIM_OUT_COUNT) {
        if (out_rows) *out_rows = rows;
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_sim_run_cycle: the series needs %zu rows of %d values", rows,
                        PT_SIM_OUT_COUNT);
    }
    pt_sim_state start = sim->s;
    size_t row = 0;
    double v, a, grade;
    cycle_at(c, c->t0_s, &v, &a, &grade);
    sim->s.input[PT_SIM_IN_GRADE] = grade;
    sim->s.input[PT_SIM_IN_TARGET_SPEED] = v;
    sim->s.out[PT_SIM_OUT_TARGET_SPEED] = v;
    if (out_series) memcpy(out_series + (row++) * PT_SIM_OUT_COUNT, sim->s.out, sizeof sim->s.out);
    double se = 0.0, emax = 0.0;
    size_t ns = 0, next_sample = 1;
    {
        double e0 = (c->speed_m_s[0] - sim->s.v) * 3.6;
        se += e0 * e0;
        emax = fabs(e0);
        ns = 1;
    }
    size_t done = 0;
    pt_status st = PT_OK;
    for (size_t k = 0; k < steps; ++k) {
        double t1 = c->t0_s + (double)(k + 1) * dt; /* the driver aims at the speed at the end of the step */
        cycle_at(c, t1, &v, &a, &grade);
        double g0;
        cycle_at(c, c->t0_s + (double)k * dt, &(double){0}, &(double){0}, &g0);
        sim->s.input[PT_SIM_IN_TARGET_SPEED] = v;
        sim->s.input[PT_SIM_IN_TARGET_ACCEL] = a;
        sim->s.input[PT_SIM_IN_GRADE] = g0;
        if (sim->p->engine && sim->s.fuel_empty) break;
        st = pt__sim_step_(sim);
        if (st != PT_OK) break;
        sim->s.phase = PT_SIM_STEPPING;
        ++done;
        /* error at the cycle samples passed by this step (nearest step end) */
        double tn = sim->s.t + c->t0_s;
        while (next_sample < c->n && c->t0_s + (double)next_sample * c->dt_s <= tn + 0.5 * dt) {
            double err = (c->speed_m_s[next_sample] - sim->s.v) * 3.6;
            se += err * err;
            if (fabs(err) > emax) emax = fabs(err);
            ++ns;
            ++next_sample;
        }
        if (out_series && (k + 1) % (size_t)decimation == 0)
            memcpy(out_series + (row++) * PT_SIM_OUT_COUNT, sim->s.out, sizeof sim->s.out);
    }
    if (st != PT_OK) {
        sim->s = start;
        return st;
    }
    if (out_rows) *out_rows = row;
    double sum[PT_SIM_SUM_COUNT];
    sum[PT_SIM_SUM_FUEL_KG] = sim->s.fuel_g / 1000.0;
    sum[PT_SIM_SUM_RMS_ERROR_KMH] = sqrt(se / (double)ns);
    sum[PT_SIM_SUM_MAX_ERROR_KMH] = emax;
    sum[PT_SIM_SUM_DISTANCE_M] = sim->s.x;
    sum[PT_SIM_SUM_FINAL_SOC] = sim->s.soc;
    sum[PT_SIM_SUM_FUEL_EMPTY] = sim->s.fuel_empty;
    sum[PT_SIM_SUM_DURATION_S] = sim->s.t;
    sum[PT_SIM_SUM_STEPS] = (double)done;
    for (int k = 0; k < PT_SIM_SUM_COUNT; ++k)
        if (!isfinite(sum[k])) {
            char b[32];
            sim->s = start;
            return pt__error(PT_E_RANGE, "pt_sim_run_cycle: summary value %d is not finite (%s)", k,
                            pt__fmt_double(b, sum[k]));
        }
    if (out_summary) memcpy(out_summary, sum, (summary_cap < PT_SIM_SUM_COUNT ? summary_cap : PT_SIM_SUM_COUNT) * sizeof(double));
    return PT_OK;
}
