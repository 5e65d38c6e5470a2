/* Internal: the engine's thermal state (engine_thermal.c), the one home of
 * warm-up and of the fuel a cold engine costs; used by the backward
 * simulation. A lumped coolant/block/oil temperature T (one heat capacity
 * C) is warmed by a share of the fuel's heat and by motoring work, loses
 * heat to the ambient through UA, and an ideal thermostat holds it at its
 * opening temperature (the radiator takes the rest). A cold engine's
 * friction rises with its oil's viscosity; the added friction torque is an
 * added load on the same engine (its fuel at T + dT). docs/models.md
 * "Engine thermal state". Not API. */
#ifndef PT_COMPONENTS_ENGINE_THERMAL_H
#define PT_COMPONENTS_ENGINE_THERMAL_H

#include <stdbool.h>

#include <powertrain/engine.h>

#include "core/json.h"

/* The physical parameters as given (the control's "engine_thermal"
 * object); a value <= 0 of a derived one means "the default from the
 * engine". */
typedef struct pt_engine_thermal {
    bool given;               /* the object was present */
    double heat_capacity_j_k; /* <= 0: 40 kJ/K per litre of displacement */
    double ambient_ua_w_k;    /* <= 0: 9 W/K per litre */
    double coolant_share;     /* share of the fuel power that heats the engine */
    double thermostat_c;      /* opening temperature = the fully warm temperature */
    double friction_exponent; /* n of FMEP ~ (nu / nu_hot)^n */
    double oil_kv40_mm2_s, oil_kv100_mm2_s; /* the oil's kinematic viscosity at 40 and 100 C */
} pt_engine_thermal;

/* Resolved for one engine: constants of the step loop. */
typedef struct pt_thermal_model {
    double c_j_k, ua_w_k, share, t_open_c, n;
    double walther_a, walther_b, nu_hot; /* ASTM D341 line and nu(T_open) */
    double lhv_j_g;
} pt_thermal_model;

/* Heat flows over a run (J): in = stored + ambient + radiator. */
typedef struct pt_thermal_flows {
    double in, stored, ambient, radiator;
} pt_thermal_flows;

/* The defaults (none derived yet). */
void pt__engine_thermal_defaults(pt_engine_thermal *t);
/* Read the optional object o["engine_thermal"] for engine e into *t
 * (defaults first); messages and plausibility warnings name its JSON
 * pointer. */
pt_status pt__engine_thermal_read(pt_engine_thermal *t, pt_jobj *o, const pt_engine *e);
/* Write *t as used for engine e (derived values filled) into obj. */
bool pt__engine_thermal_write(cJSON *obj, const pt_engine_thermal *t, const pt_engine *e);
/* The constants for engine e. */
void pt__thermal_prepare(pt_thermal_model *m, const pt_engine_thermal *t, const pt_engine *e);

/* Friction factor phi(T) = FMEP(T) / FMEP(T_open) >= 1; exactly 1 at and
 * above T_open. */
double pt__thermal_friction_factor(const pt_thermal_model *m, double t_c);
/* Fuel (g/s) a cold engine at T needs beyond the warm engine's fuel_g_s at
 * (w, Te): 0 when warm, off or under fuel cut-off (fuel_g_s <= 0). */
double pt__thermal_extra_fuel(const pt_thermal_model *m, const pt_engine *e, double t_c, double w, double te,
                             double fuel_g_s);
/* Heat into the engine (W): the coolant share of the fuel power plus the
 * motoring work (-Te w > 0, friction turned into heat) while running. */
double pt__thermal_heat_in(const pt_thermal_model *m, bool on, double w, double te, double fuel_g_s);
/* The decay factor exp(-dt UA / C) of an interval dt (state-independent:
 * a run computes it once for its step). */
double pt__thermal_decay(const pt_thermal_model *m, double dt);
/* One interval dt (its decay factor from pt__thermal_decay) with constant
 * heat input q_w at ambient t_amb: *t_c advanced by the exact solution of
 * C dT/dt = q - UA (T - T_amb), held at T_open by the thermostat when it
 * would pass it (the radiator takes the excess); the flows added to *f
 * (may be NULL). An engine at rest soaks with q = 0. */
void pt__thermal_step(const pt_thermal_model *m, double q_w, double t_amb_c, double dt, double decay, double *t_c,
                     pt_thermal_flows *f);

#endif
