/* Internal: the powertrain struct and the quasi-static operating point, the
 * model shared by the performance analyses, the cycle simulation and the DP.
 * Not API; see include/powertrain/powertrain.h. */
#ifndef PT_POWERTRAIN_MODEL_H
#define PT_POWERTRAIN_MODEL_H

#include <stdbool.h>
#include <stdint.h>

#include <powertrain/battery.h>
#include <powertrain/clutch.h>
#include <powertrain/coupler.h>
#include <powertrain/engine.h>
#include <powertrain/gearbox.h>
#include <powertrain/motor.h>
#include <powertrain/planetary.h>
#include <powertrain/powertrain.h>
#include <powertrain/vehicle.h>

#include "core/json.h"
#include "powertrain/control.h"
#include "powertrain/targets.h"

#define PT_POWERTRAIN_NAME_MAX 64

struct pt_powertrain {
    pt_architecture arch;
    char name[PT_POWERTRAIN_NAME_MAX];
    /* components (owned; NULL where the architecture has none) */
    pt_vehicle *vehicle;
    pt_engine *engine;
    pt_motor *motor;
    pt_motor *generator;   /* series */
    pt_battery *battery;
    pt_gearbox *gearbox;
    pt_clutch *clutch;     /* p2 engine clutch (optional elsewhere) */
    pt_coupler *coupler;   /* torque_coupled */
    pt_planetary *planetary; /* planetary: one set per side */
    int32_t sides;         /* planetary: identical sets (and motors), 1 or 2 */
    double motor_ratio;    /* planetary: motor speed / sun speed (a reduction between them) */
    double output_ratio;   /* planetary: ring speed / sprocket (wheel) speed (a final drive after the ring), 1 default */
    double generator_ratio;/* series: generator speed / engine speed */
    /* loads */
    double acc_mech_w;     /* mechanical accessory load on the running engine */
    double acc_elec_w;     /* electrical accessory load on the battery */
    bool stop_start;       /* engine off at standstill (else it idles) */
    double start_fuel_g;   /* fuel of one engine start */
    /* derived */
    double radius;         /* wheel radius, m */
    bool add_inertias;     /* component inertias enter the operating point (no rotating-mass factor) */
    /* the control strategy and the performance targets, parsed from
     * "control" and "targets" at construction */
    pt_ems strategy;
    pt_perf_targets target_spec;
    /* the documents as given (written back by pt_powertrain_to_json), owned or NULL */
    cJSON *control;
    cJSON *targets;
};

/* One operating point (channels of pt_op_channel, as doubles). */
typedef struct pt_op {
    double v[PT_OP_CHANNEL_COUNT];
} pt_op;

/* The operating point for a wheel speed w (rad/s), wheel torque t (N m,
 * demand including the vehicle's own inertia), wheel acceleration dw (rad/s^2,
 * for the component inertias) in gear index g (0-based, valid) with control
 * u. Inputs are not validated here. */
void pt__powertrain_eval(const pt_powertrain *p, double w, double t, double dw, int g, double u, pt_op *op);
/* The gearbox's total ratio at wheel speed w and torque t in gear g: the
 * gear's, or a CVT's by its ratio strategy (conventional architecture). */
double pt__powertrain_ratio(const pt_powertrain *p, int g, double w, double t);
/* Does the torque converter slip at wheel speed w in gear g with the turbine
 * (gearbox input) at w_in carrying T (inertia included)? false without a
 * converter, when its lock-up clutch is closed (its schedule, or the coast
 * rule: T < 0 at w_in >= idle), and for every architecture but the
 * conventional one. pt__powertrain_eval's branch, for the energy audit. */
bool pt__powertrain_tc_slips(const pt_powertrain *p, int g, double w, double w_in, double T);

/* Wheel speed, torque and acceleration for a vehicle speed, acceleration
 * and grade (straight running on terrain 0). */
void pt__powertrain_wheel(const pt_powertrain *p, double speed, double accel, double grade, double *w, double *t,
                         double *dw);

/* As pt__powertrain_wheel for a tracked vehicle in a turn of radius R (0:
 * straight) on terrain `terrain`: the sprocket torque carries both tracks'
 * power, steering included (paper 002 eq. 2-3: the torque that delivers
 * F_o V_o + F_i V_i at the drive speed V/r). Returns PT_OK or PT_E_INFEASIBLE (skid or
 * rollover; outputs still finite). Wheeled vehicles ignore R and terrain. */
pt_status pt_powertrain_wheel_turn(const pt_powertrain *p, double speed, double accel, double grade, double radius,
                                   int32_t terrain, double *w, double *t, double *dw);

/* A parallel hybrid (torque_coupled or p2): engine and motor both drive the
 * gearbox input. */
bool pt__powertrain_parallel(const pt_powertrain *p);

/* The planetary (speed coupling): the gearbox is the engine's alone and the
 * motor sets speeds, not torques (paper 002 eq. 18-20); its engine-off mode
 * is a control of its own (u = -2), not a value of the split. */
bool pt__powertrain_speed_coupled(const pt_powertrain *p);

/* The engine turns the wheels through the gearbox (every architecture with
 * an engine but the series hybrid, whose engine drives a generator only). */
bool pt__powertrain_engine_drives_wheels(const pt_powertrain *p);

/* The engine is the only source of traction (conventional): it runs whenever
 * the vehicle does (idles at rest unless stop-start stops it). */
bool pt__powertrain_engine_only(const pt_powertrain *p);

/* The engine runs a generator on the electric bus (series hybrid): its
 * power is a control of the energy management, not of the traction. */
bool pt__powertrain_genset(const pt_powertrain *p);

/* The drive mode whose full-load force bounds the powertrain: hybrid for a
 * parallel hybrid, engine for a conventional, else electric. */
pt_drive_mode pt__powertrain_strongest_mode(const pt_powertrain *p);

/* The lowest control value of pt__powertrain_eval in the hybrid modes: 0 for
 * the series hybrid (the genset power fraction), -1 for the others (the
 * motor's share of the input torque: charging at -1). */
double pt__powertrain_control_min(const pt_powertrain *p);

/* The source that drives the wheels through the gearbox, as paper 000's
 * component matching sizes it: the motor where there is one (electric
 * mode), else the engine; its rated and peak power (W), base speed (end of
 * the constant-torque range) and maximum speed (rad/s), peak torque and the
 * torque at the maximum speed (N m), and its coupler path (speed ratio to
 * the gearbox input, efficiency; 1 without a coupler). */
typedef struct pt_traction_source {
    double rated, peak, base, wmax, tmax, t_at_wmax;
    double s, eta_c;
    pt_drive_mode mode;
} pt_traction_source;
void pt__powertrain_traction_source(const pt_powertrain *p, pt_traction_source *q);

/* The number of traction motors (the planetary's sides, else 1). */
int pt__powertrain_motor_count(const pt_powertrain *p);

/* Inertia (kg m^2) turning with the gearbox input in gear index g, reflected
 * to it (paper 001 eq. 1): the gearbox's, the motor's x s2^2, the clutch's x
 * s1^2 and, when coupled, the engine's x s1^2 (s1, s2 the coupler ratios, 1
 * without one). The analyses reflect it to the wheels (J i^2 / r^2). */
double pt__powertrain_input_inertia(const pt_powertrain *p, int g, bool engine_coupled);

/* The gear-shift policy (shift.c), shared by the forward and backward
 * simulations: the next gear index from gear index g at vehicle speed v
 * (m/s), a load share in [0, 1] (accelerator pedal, or demand over full-load
 * force) and the time spent in gear g; the engine's launch speed (the larger
 * of its minimum running and idle speeds, 0 without an engine); and the name
 * of the policy that runs ("shift_map", "engine_speed_rule",
 * "motor_speed_rule" or "single_gear"). */
#define PT_SHIFT_DWELL_S 1.0 /* least time in a gear between two changes (but for forced downshifts) */
int pt__powertrain_next_gear(const pt_powertrain *p, int g, double v, double load, double time_in_gear_s);
double pt__powertrain_launch_speed(const pt_powertrain *p);
const char *pt__powertrain_shift_policy_name(const pt_powertrain *p);

/* Full-load tractive force (see pt_powertrain_max_tractive_force). */
double pt__powertrain_max_force(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit);

/* The same and, for the planetary, the control of pt__powertrain_eval that
 * reaches it (the motor-speed fraction in [-1, 1]; -2 in the electric
 * mode); 0 for the other architectures (full load is not one control). */
double pt__powertrain_max_force_u(const pt_powertrain *p, pt_drive_mode mode, int g, double speed, int32_t *limit,
                                 double *control);

/* Equivalent mass (kg) the wheels accelerate in gear index g (paper 001
 * eq. 1): the vehicle's m_eq plus what turns with the gearbox input
 * (pt__powertrain_input_inertia) reflected through the gear, J i^2 eta / r^2
 * (eta: the gear's efficiency in the direction of the power flow, 1 for
 * the ideal reflection); m_eq alone under a rotating-mass factor. */
double pt__powertrain_equivalent_mass(const pt_powertrain *p, int g, bool engine_coupled, double eta);

/* The highest vehicle speed vmax (m/s) gear index g covers in a drive mode,
 * *limit the pt_op_reason that ends it (motor or engine speed; 0: none),
 * and the equivalent mass in that gear and mode (the engine turns in the
 * engine and hybrid modes). */
void pt__powertrain_gear_limits(const pt_powertrain *p, pt_drive_mode mode, int g, double *vmax, int32_t *limit,
                               double *m_eq);

/* Planetary only: the highest vehicle speed vmax (m/s) gear g covers in a
 * drive mode (electric: the motor's maximum speed with the carrier locked,
 * every gear alike; hybrid: some motor speed within its range puts the
 * engine within [min running, max], eq. 18 and 20); *limit the pt_op_reason
 * that ends the range (motor or engine speed). */
void pt__powertrain_speed_range(const pt_powertrain *p, pt_drive_mode mode, int g, double *vmax, int32_t *limit);

/* describe function for pt_check_json ("powertrain") */
pt_status pt__powertrain_describe(char *line, size_t cap, const cJSON *doc);
/* Append one line of key figures per component ("\n  engine (map) ...":
 * vehicle, engine, motor, generator, battery, gearbox) to line. */
pt_status pt__powertrain_describe_components(char *line, size_t cap, const cJSON *doc);

/* Number of gears. */
int pt__powertrain_gears(const pt_powertrain *p);

/* The architecture's name in the JSON documents ("bev", ..., "planetary"). */
const char *pt__powertrain_arch_name(const pt_powertrain *p);

#endif
