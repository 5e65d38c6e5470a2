/* Internal: the powertrain's control strategy (control.c), parsed from its
 * "control" object when the powertrain is built: the rule-based energy
 * management and the gear strategy that the backward and the forward
 * simulations both run (one policy, one home). Not API; the keys are
 * documented in docs/json.md. */
#ifndef PT_POWERTRAIN_CONTROL_H
#define PT_POWERTRAIN_CONTROL_H

#include <stdbool.h>

#include <powertrain/status.h>

#include "core/json.h"
#include "components/engine_thermal.h"

struct pt_powertrain;

typedef enum pt_ems_kind {
    PT_EMS_NONE = 0,          /* bev, conventional: only the regenerative share */
    PT_EMS_RULE_BASED = 1,    /* parallel, charge-sustaining */
    PT_EMS_CD_CS = 2,         /* parallel plug-in: charge-depleting then charge-sustaining (paper 001's HCU) */
    PT_EMS_THERMOSTAT = 3,    /* series */
    PT_EMS_LOAD_FOLLOWING = 4 /* series */
} pt_ems_kind;

typedef struct pt_ems {
    pt_ems_kind kind;
    /* every architecture */
    double regen_share;        /* share of the braking torque regenerated, [0, 1] */
    double equivalence_factor; /* J of fuel per J of battery chemical energy in the gear choice */
    double soc_initial;        /* < 0: the strategy's default */
    double soc_correction_eff; /* <= 0: the run's mean engine efficiency */
    double co2_factor;         /* g CO2 / g fuel; <= 0: from the engine's fuel name */
    bool gear_descent;         /* gear search: descent from the current gear (else every gear) */
    bool least_fuel_gears;     /* gear_strategy "least_fuel": the ideal bound (else the shift policy) */
    /* hybrids */
    double ev_speed_max;       /* m/s: electric launch below it (rule_based) */
    double engine_on_power;    /* W at the wheels: engine on above it */
    double soc_low, soc_high, soc_target;
    double charge_power;       /* W of charging at soc_low, tapering to 0 at soc_target */
    double hev_motor_share;    /* cd_cs: power distribution ratio (motor share) in HEV mode while depleting */
    double cd_hysteresis;      /* cd_cs: a run starts depleting only above soc_target + this */
    double engine_power_fraction; /* series thermostat: genset power / rated power when on */
    pt_engine_thermal thermal; /* "engine_thermal": the engine's warm-up (components/engine_thermal.h) */
} pt_ems;

/* Per-run state of a strategy. */
typedef struct pt_ems_state {
    bool genset_on;   /* series thermostat latch */
    bool cs_phase;    /* cd_cs: charge sustaining reached (latched) */
} pt_ems_state;

/* Least time between an engine start and stop the strategy asks for (s):
 * the backward simulation decides once a 1 s step; a simulation of finer
 * steps holds each decision this long (pt__ems_hold). */
#define PT_CONTROL_DWELL_S 1.0

/* The engine request after the hold: `want` once the engine has been in its
 * state `on` for at least PT_CONTROL_DWELL_S (`since` seconds so far), else
 * `on`; a start the electric drive needs (`forced`: it cannot meet the
 * demand) is never held. */
bool pt__ems_hold(bool want, bool on, double since, bool forced);

/* Read a powertrain's control object strictly (NULL: defaults) with
 * messages under the JSON pointer `path` (its place in the document); p's
 * architecture and components are set. */
pt_status pt__ems_parse(pt_ems *e, const struct pt_powertrain *p, const cJSON *control, const char *path);
/* The strategy's name ("none", "rule_based", "cd_cs", "thermostat", "load_following"). */
const char *pt__ems_name(pt_ems_kind k);
/* The parameters as used, into a JSON object. false on allocation failure. */
bool pt__ems_write(cJSON *obj, const pt_ems *e);
/* The default initial SOC of the strategy for a battery window [lo, hi]. */
double pt__ems_default_soc0(const pt_ems *e, double soc_lo, double soc_hi);

/* The state at the start of a run from SOC soc0. */
void pt__ems_start(const pt_ems *e, pt_ems_state *st, double soc0);
/* After a step's decision at SOC soc: a plug-in's charge-depleting phase
 * ends (latched) once the SOC has come down to its target. */
static inline void pt__ems_update(const pt_ems *e, pt_ems_state *st, double soc)
{
    if (e->kind == PT_EMS_CD_CS && !st->cs_phase && soc <= e->soc_target) st->cs_phase = true;
}
/* Is a plug-in (cd_cs) still depleting its charge? */
static inline bool pt__ems_depleting(const pt_ems *e, const pt_ems_state *st)
{
    return e->kind == PT_EMS_CD_CS && !st->cs_phase;
}
/* Parallel hybrids: is the step electric? (speed, wheel power, SOC) */
bool pt__ems_parallel_electric(const pt_ems *e, pt_ems_state *st, double v, double p_wheel, double soc);
/* Parallel hybrids in HEV mode: the motor share u of the gearbox input torque
 * t3 > 0 at w_in given the engine path's largest torque at that node t31max
 * (assist beyond it) and the SOC (load following with charging). */
double pt__ems_parallel_hybrid_u(const pt_ems *e, const pt_ems_state *st, double w_in, double t3, double t31max,
                                double soc);
/* Series hybrids: the genset power fraction; p_bus_w is the electrical
 * demand of the motor and accessories with the genset off. */
double pt__ems_series_u(const pt_ems *e, pt_ems_state *st, const struct pt_powertrain *p, double p_wheel,
                       double p_bus_w, double soc, bool standstill);

#endif
