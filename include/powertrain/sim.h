/**
 * @file powertrain/sim.h
 * @brief Forward (dynamic) simulation of a powertrain, shaped as an FMI 2/3
 *        co-simulation slave for test benches: parameters, inputs and
 *        outputs by id, a fixed-step integrator, snapshots.
 *
 * Model (docs/models.md "Forward simulation"): paper 001 eq. 1-2, the vehicle
 * speed integrated from the component torques with the rotating inertias
 * reflected to the wheels, gearbox efficiencies by power direction; engine
 * and motor first-order torque lags; a Coulomb engine clutch (open,
 * slipping, locked) with its own engine-speed state while it slips; the
 * engine's 1000 rpm minimum running speed and 500 rpm stall speed (paper
 * 001); the powertrain's own control strategy as its hybrid control unit
 * (EV / HEV with a torque split, the same rules and parameters as the
 * backward simulation, docs/json.md "control"); regenerative braking
 * blended with friction brakes; a fuel tank.
 * Architectures: bev, conventional, p2, torque_coupled and series (an
 * engine-generator set on the engine's optimal line following the load).
 *
 * State machine (docs/testbench.md has the table of allowed calls):
 *
 *     pt_sim_new -> CREATED -pt_sim_setup-> SETUP -pt_sim_initialise->
 *     INITIALISED -pt_sim_step-> STEPPING -pt_sim_terminate-> TERMINATED
 *     pt_sim_reset: any state -> CREATED (parameters back to their defaults)
 *
 * Bench modes (docs/fmu.md): the pedals set from outside (target_speed_m_s
 * < 0, the default), the built-in driver following target_speed_m_s (its
 * pedals are then outputs), or a dynamometer (wheel_speed_rad_s >= 0: the
 * wheel speed imposed, the vehicle equation replaced by it, the pedals from
 * outside, the hub torque reported as wheel_torque_nm). The gear is the
 * shift strategy's or commanded (gear_command >= 1) in every mode. The
 * driver and the dynamometer together are refused by pt_sim_step
 * (PT_E_STATE).
 *
 * A call not allowed in the current state returns PT_E_STATE and changes
 * nothing. A refused call (bad id, non-finite value, empty fuel tank)
 * changes nothing either. pt_sim_step() never allocates.
 *
 * The powertrain is borrowed: it must outlive the simulation (a
 * pt_powertrain is immutable, so several simulations may share one).
 * A pt_sim may be used by one thread at a time.
 */
#ifndef POWERTRAIN_SIM_H
#define POWERTRAIN_SIM_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque forward simulation. @since 0.1 */
typedef struct pt_sim pt_sim;

/** States of the simulation (FMI-like). @since 0.1 */
typedef enum pt_sim_phase {
    PT_SIM_CREATED = 0,     /**< made by pt_sim_new() or pt_sim_reset() */
    PT_SIM_SETUP = 1,       /**< parameters may be set */
    PT_SIM_INITIALISED = 2, /**< the initial state is computed; inputs may be set */
    PT_SIM_STEPPING = 3,    /**< at least one step done */
    PT_SIM_TERMINATED = 4   /**< outputs and snapshots may still be read */
} pt_sim_phase;

/**
 * Parameters (state SETUP), pt_sim_set_param(): X(ENUM, value, "name",
 * "unit", lo, hi, flags, default, "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_SIM_PARAM_LIST(X)                                                                             \
    X(PT_SIM_P_DT, 0, "dt_s", "s", 0, 1, PT_PARAM_LO_OPEN, 0.01, "step size of the simulation")          \
    X(PT_SIM_P_FUEL_TANK_G, 1, "fuel_tank_g", "g", 0, PT_PARAM_INF, 0, 35000,                            \
      "fuel in the tank at the start; the run stops when it is used up")                                 \
    X(PT_SIM_P_INITIAL_SOC, 2, "initial_soc", "", 0, 1, 0, PT_PARAM_AUTO,                                \
      "battery state of charge at the start (default: the control strategy's)")                          \
    X(PT_SIM_P_INITIAL_SPEED, 3, "initial_speed_m_s", "m/s", 0, 200, 0, 0, "vehicle speed at the start") \
    X(PT_SIM_P_DRIVER_KP, 4, "driver_kp", "1/s", 0, PT_PARAM_INF, 0, 4,                                  \
      "built-in driver: proportional gain on the speed error, per unit mass")                            \
    X(PT_SIM_P_DRIVER_KI, 5, "driver_ki", "1/s2", 0, PT_PARAM_INF, 0, 1,                                 \
      "built-in driver: integral gain on the speed error, per unit mass")                                \
    X(PT_SIM_P_DRIVER_KFF, 6, "driver_kff", "", 0, 2, 0, 1,                                              \
      "built-in driver: weight of its feed-forward force (target acceleration and road load), "          \
      "0..2")                                                                                            \
    X(PT_SIM_P_EV_POWER_W, 7, "ev_power_w", "W", 0, PT_PARAM_INF, 0, PT_PARAM_AUTO,                      \
      "hybrid control: the wheel power above which the engine joins (engine_on_power_w)")                \
    X(PT_SIM_P_SOC_LOW, 8, "soc_low", "", 0, 1, 0, PT_PARAM_AUTO,                                        \
      "hybrid control: the SOC below which the engine charges the battery")                              \
    X(PT_SIM_P_SOC_HIGH, 9, "soc_high", "", 0, 1, PT_PARAM_NARROWED, PT_PARAM_AUTO,                      \
      "hybrid control: the SOC target (soc_high of the thermostat strategy)")                            \
    X(PT_SIM_P_CHARGE_POWER_W, 10, "charge_power_w", "W", 0, PT_PARAM_INF, 0, PT_PARAM_AUTO,             \
      "hybrid control: the charging power")                                                              \
    X(PT_SIM_P_BRAKE_MAX_DECEL, 11, "brake_max_decel_m_s2", "m/s2", 0, 100, PT_PARAM_LO_OPEN, 8,         \
      "brake pedal 1 asks for the vehicle mass times this deceleration")

/** Parameters (state SETUP) (PT_SIM_PARAM_LIST). @since 0.1 */
typedef enum pt_sim_param {
#define PT_SIM_PARAM_LIST_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_SIM_PARAM_LIST(PT_SIM_PARAM_LIST_ENUM_)
#undef PT_SIM_PARAM_LIST_ENUM_
    PT_SIM_P_COUNT = 12
} pt_sim_param;

/**
 * Inputs (states INITIALISED and STEPPING), pt_sim_set_input(): X(ENUM,
 * value, "name", "unit", lo, hi, flags, default, "doc"), see
 * powertrain/param.h. PT_PARAM_NARROWED: the powertrain narrows the bounds
 * (its gears, whether it is a hybrid, its wheel radius).
 * @since 0.1
 */
#define PT_SIM_INPUT_LIST(X)                                                                                      \
    X(PT_SIM_IN_ACCEL_PEDAL, 0, "accel_pedal", "", 0, 1, 0, 0,                                                    \
      "accelerator pedal 0..1: share of the full-load torque at the gearbox input (the driver's "                 \
      "while it drives)")                                                                                         \
    X(PT_SIM_IN_BRAKE_PEDAL, 1, "brake_pedal", "", 0, 1, 0, 0,                                                    \
      "brake pedal 0..1: share of mass x brake_max_decel_m_s2")                                                   \
    X(PT_SIM_IN_GRADE, 2, "grade", "", -1, 1, 0, 0, "road grade, rise over run, -1..1")                           \
    X(PT_SIM_IN_TARGET_SPEED, 3, "target_speed_m_s", "m/s", -PT_PARAM_INF, 200, 0, -1,                            \
      ">= 0: the built-in driver follows this speed (its pedals are then outputs); < 0: driver "                  \
      "off")                                                                                                      \
    X(PT_SIM_IN_TARGET_ACCEL, 4, "target_accel_m_s2", "m/s2", -100, 100, 0, 0,                                    \
      "the built-in driver's feed-forward acceleration, -100..100")                                               \
    X(PT_SIM_IN_CLUTCH, 5, "clutch", "", -PT_PARAM_INF, 1, 0, -1,                                                 \
      "< 0: automatic clutch; 0..1: the engagement set by the bench")                                             \
    X(PT_SIM_IN_GEAR, 6, "gear_command", "", -PT_PARAM_INF, 255, PT_PARAM_NARROWED, 0,                            \
      "<= 0: the shift strategy chooses the gear; 1..n: the gear, from the next step")                            \
    X(PT_SIM_IN_WHEEL_SPEED, 7, "wheel_speed_rad_s", "rad/s", -PT_PARAM_INF, PT_PARAM_INF, PT_PARAM_NARROWED, -1, \
      ">= 0: dynamometer mode, this wheel speed imposed (not with the driver); < 0: off")                         \
    X(PT_SIM_IN_MODE, 8, "mode_request", "", 0, 2, PT_PARAM_INTEGER | PT_PARAM_NARROWED, 0,                       \
      "hybrids: 0 the control strategy decides; 1 electric (the engine only when the motor "                      \
      "cannot); 2 engine on while moving")

/** Inputs (states INITIALISED and STEPPING) (PT_SIM_INPUT_LIST). @since 0.1 */
typedef enum pt_sim_input {
#define PT_SIM_INPUT_LIST_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_SIM_INPUT_LIST(PT_SIM_INPUT_LIST_ENUM_)
#undef PT_SIM_INPUT_LIST_ENUM_
    PT_SIM_IN_COUNT = 9
} pt_sim_input;

/**
 * Outputs, pt_sim_get_output(): X(ENUM, value, "name", "unit", "doc"), see
 * powertrain/param.h.
 * @since 0.1
 */
#define PT_SIM_OUTPUT_LIST(X)                                                                       \
    X(PT_SIM_OUT_TIME, 0, "time_s", "s", "simulated time")                                          \
    X(PT_SIM_OUT_SPEED, 1, "speed_m_s", "m/s", "vehicle speed")                                     \
    X(PT_SIM_OUT_ACCEL, 2, "accel_m_s2", "m/s2", "acceleration over the last step")                 \
    X(PT_SIM_OUT_DISTANCE, 3, "distance_m", "m", "distance driven")                                 \
    X(PT_SIM_OUT_ENGINE_SPEED, 4, "engine_speed_rad_s", "rad/s", "engine speed (0 when off)")       \
    X(PT_SIM_OUT_ENGINE_TORQUE, 5, "engine_torque_nm", "N.m",                                       \
      "engine brake torque, accessories included")                                                  \
    X(PT_SIM_OUT_FUEL_RATE, 6, "fuel_rate_g_s", "g/s", "engine fuel rate")                          \
    X(PT_SIM_OUT_ENGINE_ON, 7, "engine_on", "", "1 while the engine runs")                          \
    X(PT_SIM_OUT_MOTOR_SPEED, 8, "motor_speed_rad_s", "rad/s", "motor speed")                       \
    X(PT_SIM_OUT_MOTOR_TORQUE, 9, "motor_torque_nm", "N.m", "motor torque (< 0 generating)")        \
    X(PT_SIM_OUT_SOC, 10, "soc", "", "battery state of charge")                                     \
    X(PT_SIM_OUT_BATTERY_CURRENT, 11, "battery_current_a", "A", "battery current (+ discharge)")    \
    X(PT_SIM_OUT_BATTERY_POWER, 12, "battery_power_w", "W", "battery terminal power (+ discharge)") \
    X(PT_SIM_OUT_CLUTCH_STATE, 13, "clutch_state", "", "clutch: 0 open, 1 slipping, 2 locked")      \
    X(PT_SIM_OUT_GEAR, 14, "gear", "", "gear engaged, 1-based")                                     \
    X(PT_SIM_OUT_FUEL_USED, 15, "fuel_used_g", "g", "fuel used")                                    \
    X(PT_SIM_OUT_MODE, 16, "mode", "",                                                              \
      "operating mode: 0 standstill, 1 engine only, 2 motor only, 3 hybrid, 4 charging, 5 "         \
      "regenerating, 6 friction braking")                                                           \
    X(PT_SIM_OUT_BRAKE_FORCE, 17, "brake_force_n", "N", "friction brake force")                     \
    X(PT_SIM_OUT_ACCEL_PEDAL, 18, "accel_pedal", "",                                                \
      "accelerator pedal in use (the driver's when it drives)")                                     \
    X(PT_SIM_OUT_BRAKE_PEDAL, 19, "brake_pedal", "", "brake pedal in use")                          \
    X(PT_SIM_OUT_TARGET_SPEED, 20, "target_speed_m_s", "m/s",                                       \
      "target speed of the built-in driver (-1: off)")                                              \
    X(PT_SIM_OUT_FUEL_EMPTY, 21, "fuel_empty", "", "1 once the fuel tank ran dry")                  \
    X(PT_SIM_OUT_STALLED, 22, "stalled", "", "1 once the engine stalled")                           \
    X(PT_SIM_OUT_WHEEL_TORQUE, 23, "wheel_torque_nm", "N.m",                                        \
      "torque at the wheel hubs (what a dynamometer measures)")                                     \
    X(PT_SIM_OUT_BATTERY_VOLTAGE, 24, "battery_voltage_v", "V",                                     \
      "battery terminal voltage (0 without a battery)")                                             \
    X(PT_SIM_OUT_MISS, 25, "miss", "",                                                              \
      "1 when the built-in driver is more than 2 km/h off its target")

/** Outputs (PT_SIM_OUTPUT_LIST). @since 0.1 */
typedef enum pt_sim_output {
#define PT_SIM_OUTPUT_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_SIM_OUTPUT_LIST(PT_SIM_OUTPUT_LIST_ENUM_)
#undef PT_SIM_OUTPUT_LIST_ENUM_
    PT_SIM_OUT_COUNT = 26
} pt_sim_output;

/**
 * Entries of the pt_sim_run_cycle() summary: X(ENUM, value, "name", "unit",
 * "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_SIM_SUMMARY_LIST(X)                                                                                        \
    X(PT_SIM_SUM_FUEL_KG, 0, "fuel_kg", "kg", "fuel used, kg")                                                        \
    X(PT_SIM_SUM_RMS_ERROR_KMH, 1, "speed_rms_error_kmh", "km/h", "RMS of target - speed at the cycle samples, km/h") \
    X(PT_SIM_SUM_MAX_ERROR_KMH, 2, "speed_max_error_kmh", "km/h", "largest |target - speed| at the samples, km/h")    \
    X(PT_SIM_SUM_DISTANCE_M, 3, "distance_m", "m", "distance driven")                                                 \
    X(PT_SIM_SUM_FINAL_SOC, 4, "soc_final", "", "final SOC")                                                          \
    X(PT_SIM_SUM_FUEL_EMPTY, 5, "fuel_tank_empty", "", "1 if the run ended with an empty tank")                       \
    X(PT_SIM_SUM_DURATION_S, 6, "duration_s", "s", "simulated time")                                                  \
    X(PT_SIM_SUM_STEPS, 7, "steps", "", "steps done")

/** Entries of the pt_sim_run_cycle() summary (PT_SIM_SUMMARY_LIST). @since 0.1 */
typedef enum pt_sim_summary {
#define PT_SIM_SUMMARY_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_SIM_SUMMARY_LIST(PT_SIM_SUMMARY_LIST_ENUM_)
#undef PT_SIM_SUMMARY_LIST_ENUM_
    PT_SIM_SUM_COUNT = 8
} pt_sim_summary;

/**
 * A simulation of a powertrain, in state CREATED with default parameters.
 * @param[out] out  the simulation, or NULL on failure
 * @param[in]  powertrain  borrowed: must outlive the simulation
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_sim_new(pt_sim **out, const pt_powertrain *powertrain);

/** Free; NULL is accepted. The powertrain is not freed. @since 0.1 */
PT_API void pt_sim_free(pt_sim *sim);

/**
 * The current state.
 * @param[out] out_phase  a ::pt_sim_phase
 * @return PT_OK; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_phase_of(int32_t *out_phase, const pt_sim *sim);

/**
 * CREATED -> SETUP: parameters may now be set.
 * @return PT_OK; PT_E_STATE in any other state; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_setup(pt_sim *sim);

/**
 * Set a parameter (SETUP only).
 * @param[in] id     a ::pt_sim_param
 * @param[in] value  within the range of the parameter's documentation
 * @return PT_OK; PT_E_STATE outside SETUP; PT_E_NOT_FOUND for a bad id;
 *         PT_E_RANGE for a value out of range or not finite (nothing set);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_set_param(pt_sim *sim, pt_sim_param id, double value);

/**
 * A parameter's value (any state).
 * @return PT_OK; PT_E_NOT_FOUND for a bad id; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_get_param(double *out_value, const pt_sim *sim, pt_sim_param id);

/**
 * SETUP -> INITIALISED: the initial state from the parameters (speed,
 * SOC, gear for the speed, engine off or idling, clutch).
 * @return PT_OK; PT_E_STATE outside SETUP; PT_E_RANGE when the initial
 *         speed is beyond what the powertrain can reach in any gear, or
 *         soc_high <= soc_low for a hybrid strategy (the state stays SETUP);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_initialise(pt_sim *sim);

/**
 * Set an input (INITIALISED or STEPPING); it holds until set again.
 * @param[in] id     a ::pt_sim_input
 * @return PT_OK; PT_E_STATE in another state; PT_E_NOT_FOUND for a bad id;
 *         PT_E_RANGE for a value out of range or not finite (nothing set);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_set_input(pt_sim *sim, pt_sim_input id, double value);

/**
 * An input's value (any state but CREATED and SETUP).
 * @return PT_OK; PT_E_STATE; PT_E_NOT_FOUND; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_sim_get_input(double *out_value, const pt_sim *sim, pt_sim_input id);

/**
 * One step of dt_s (INITIALISED or STEPPING -> STEPPING). No allocation.
 * @return PT_OK; PT_E_STATE in another state, or with both the built-in
 *         driver (target_speed_m_s >= 0) and the dynamometer
 *         (wheel_speed_rad_s >= 0) on (nothing changes); PT_E_INFEASIBLE when the fuel
 *         tank is empty (the run is over: nothing changes); PT_E_RANGE if
 *         the step would give a non-finite state (nothing changes);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_step(pt_sim *sim);

/**
 * An output (INITIALISED, STEPPING or TERMINATED).
 * @param[in] id  a ::pt_sim_output
 * @return PT_OK; PT_E_STATE; PT_E_NOT_FOUND for a bad id; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_sim_get_output(double *out_value, const pt_sim *sim, pt_sim_output id);

/**
 * All outputs at once: out[id] for every id < cap (cap may exceed
 * PT_SIM_OUT_COUNT; the rest is untouched).
 * @return as pt_sim_get_output().
 * @since 0.1
 */
PT_API pt_status pt_sim_get_outputs(double *out_values, size_t cap, const pt_sim *sim);

/**
 * The full state (phase, parameters, inputs, dynamic states, counters)
 * into a caller buffer: a versioned binary record (docs/testbench.md),
 * valid for this library build and this powertrain. Allowed in
 * INITIALISED, STEPPING and TERMINATED.
 * @param[out] buf     cap bytes, or NULL with cap 0 to query the size
 * @param[out] needed  the size of the record (may be NULL)
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed set; PT_E_STATE;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_sim_snapshot(char *buf, size_t cap, size_t *needed, const pt_sim *sim);

/**
 * Restore a snapshot: the simulation continues bit-identically from it.
 * Allowed in INITIALISED, STEPPING and TERMINATED; the phase becomes the
 * snapshot's.
 * @return PT_OK; PT_E_STATE; PT_E_INVALID_ARG for NULL, a wrong size or
 *         magic, another record version or a snapshot of another
 *         powertrain (each said so); PT_E_RANGE for a corrupted record (a
 *         checksum mismatch, or a field out of range: the message names
 *         it). On failure nothing changes.
 * @since 0.1
 */
PT_API pt_status pt_sim_restore(pt_sim *sim, const char *buf, size_t len);

/**
 * INITIALISED or STEPPING -> TERMINATED.
 * @return PT_OK; PT_E_STATE; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_sim_terminate(pt_sim *sim);

/**
 * Any state -> CREATED, parameters back to their defaults.
 * @return PT_OK; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_reset(pt_sim *sim);

/** The most steps pt_sim_run_cycle() runs (about 20 s of computing). @since 0.1 */
#define PT_SIM_MAX_CYCLE_STEPS 100000000

/**
 * Drive a whole cycle with the built-in driver (INITIALISED -> STEPPING):
 * the target speed and acceleration interpolated in time from the cycle
 * (its time 0 is the simulation's time 0), steps of dt_s until the cycle's
 * end or an empty tank; the grade from the cycle. The speed error is
 * sampled at the cycle's samples.
 * @param[out] out_summary   summary_cap doubles, by ::pt_sim_summary (may be NULL)
 * @param[out] out_series    NULL, or rows of PT_SIM_OUT_COUNT outputs every
 *                           `decimation` steps (from the initial state)
 * @param[in]  series_cap    doubles in out_series
 * @param[out] out_rows      rows written, or needed when too small (may be NULL)
 * @param[in]  decimation    >= 1
 * @return PT_OK (an empty tank is a result: see PT_SIM_SUM_FUEL_EMPTY);
 *         PT_E_STATE outside INITIALISED or in dynamometer mode; PT_E_BUFFER_TOO_SMALL with *out_rows
 *         the rows needed (nothing run); PT_E_RANGE for decimation < 1 or
 *         a step giving a non-finite state (the simulation is then back in
 *         its initial state, as for a non-finite summary);
 *         PT_E_LIMIT for a run of more than PT_SIM_MAX_CYCLE_STEPS steps
 *         (cycle duration / dt_s; nothing run); PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_sim_run_cycle(double *out_summary, size_t summary_cap, double *out_series, size_t series_cap,
                                  size_t *out_rows, pt_sim *sim, const pt_cycle *cycle, int32_t decimation);

/**
 * Id of a parameter, input or output from its name (the names in brackets
 * above), for benches that configure by name.
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_sim_param_id(int32_t *out_id, const char *name);
/** As pt_sim_param_id() for an input name. @return PT_OK; PT_E_NOT_FOUND; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_sim_input_id(int32_t *out_id, const char *name);
/** As pt_sim_param_id() for an output name. @return PT_OK; PT_E_NOT_FOUND; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_sim_output_id(int32_t *out_id, const char *name);

/** Name of a parameter id; NULL for a bad id. @since 0.1 */
PT_API const char *pt_sim_param_name(int32_t id);
/** Name of an input id; NULL for a bad id. @since 0.1 */
PT_API const char *pt_sim_input_name(int32_t id);
/** Name of an output id; NULL for a bad id. @since 0.1 */
PT_API const char *pt_sim_output_name(int32_t id);

PT_END_DECLS

#endif /* POWERTRAIN_SIM_H */
