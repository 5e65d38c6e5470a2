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

/** Parameters (set in SETUP). Names in brackets are those of pt_sim_param_id(). @since 0.1 */
typedef enum pt_sim_param {
    PT_SIM_P_DT = 0,              /**< "dt_s": step size, s, (0, 1], default 0.01 */
    PT_SIM_P_FUEL_TANK_G = 1,     /**< "fuel_tank_g": fuel in the tank, g, >= 0, default 35000 */
    PT_SIM_P_INITIAL_SOC = 2,     /**< "initial_soc": [0, 1]; default the control strategy's, as the backward simulation's (docs/json.md soc_initial) */
    PT_SIM_P_INITIAL_SPEED = 3,   /**< "initial_speed_m_s": m/s, >= 0, default 0 */
    PT_SIM_P_DRIVER_KP = 4,       /**< "driver_kp": 1/s, >= 0, default 4 */
    PT_SIM_P_DRIVER_KI = 5,       /**< "driver_ki": 1/s^2, >= 0, default 1 */
    PT_SIM_P_DRIVER_KFF = 6,      /**< "driver_kff": feed-forward weight, [0, 2], default 1 */
    PT_SIM_P_EV_POWER_W = 7,      /**< "ev_power_w": the control's engine_on_power_w (the engine joins above this wheel power), W, >= 0; default: the powertrain's control */
    PT_SIM_P_SOC_LOW = 8,         /**< "soc_low": the control's soc_low, [0, 1]; default: the powertrain's control */
    PT_SIM_P_SOC_HIGH = 9,        /**< "soc_high": the control's soc_target (soc_high for the thermostat), (soc_low, 1]; default: the powertrain's control */
    PT_SIM_P_CHARGE_POWER_W = 10, /**< "charge_power_w": the control's charge_power_w, W, >= 0; default: the powertrain's control */
    PT_SIM_P_BRAKE_MAX_DECEL = 11,/**< "brake_max_decel_m_s2": brake pedal 1 = mass x this, > 0, default 8 */
    PT_SIM_P_COUNT = 12
} pt_sim_param;

/** Inputs (set in INITIALISED or STEPPING). @since 0.1 */
typedef enum pt_sim_input {
    PT_SIM_IN_ACCEL_PEDAL = 0,  /**< "accel_pedal": [0, 1], share of the full-load gearbox-input torque */
    PT_SIM_IN_BRAKE_PEDAL = 1,  /**< "brake_pedal": [0, 1], share of mass x brake_max_decel */
    PT_SIM_IN_GRADE = 2,        /**< "grade": rise over run, [-1, 1] */
    PT_SIM_IN_TARGET_SPEED = 3, /**< "target_speed_m_s": >= 0 for the built-in driver (then the pedals are its output); < 0 driver off (default -1) */
    PT_SIM_IN_TARGET_ACCEL = 4, /**< "target_accel_m_s2": the driver's feed-forward acceleration, m/s^2, [-100, 100], default 0 */
    PT_SIM_IN_CLUTCH = 5,       /**< "clutch": < 0 automatic (default); 0..1 engagement forced by the bench */
    PT_SIM_IN_GEAR = 6,         /**< "gear_command": <= 0 the shift strategy (default 0); 1..n the gear, a whole number (another value: PT_E_RANGE); takes effect at the next step */
    PT_SIM_IN_WHEEL_SPEED = 7,  /**< "wheel_speed_rad_s": < 0 off (default -1); >= 0 dynamometer mode: the wheel speed imposed (reached at the end of the next step), at most 200 m/s / wheel radius; not with the built-in driver */
    PT_SIM_IN_MODE = 8,         /**< "mode_request": hybrids only: 0 the control strategy (default); 1 electric (the engine only when the motor and battery cannot meet the demand); 2 engine (running while moving, driving the wheels; the motor assists beyond its full load and charges as the strategy asks) */
    PT_SIM_IN_COUNT = 9
} pt_sim_input;

/** Outputs (read in INITIALISED, STEPPING and TERMINATED). SI units. @since 0.1 */
typedef enum pt_sim_output {
    PT_SIM_OUT_TIME = 0,            /**< "time_s" */
    PT_SIM_OUT_SPEED = 1,           /**< "speed_m_s" */
    PT_SIM_OUT_ACCEL = 2,           /**< "accel_m_s2" over the last step */
    PT_SIM_OUT_DISTANCE = 3,        /**< "distance_m" */
    PT_SIM_OUT_ENGINE_SPEED = 4,    /**< "engine_speed_rad_s" (0 when off) */
    PT_SIM_OUT_ENGINE_TORQUE = 5,   /**< "engine_torque_nm" brake torque incl. accessories */
    PT_SIM_OUT_FUEL_RATE = 6,       /**< "fuel_rate_g_s" */
    PT_SIM_OUT_ENGINE_ON = 7,       /**< "engine_on": 0 or 1 */
    PT_SIM_OUT_MOTOR_SPEED = 8,     /**< "motor_speed_rad_s" */
    PT_SIM_OUT_MOTOR_TORQUE = 9,    /**< "motor_torque_nm" */
    PT_SIM_OUT_SOC = 10,            /**< "soc" */
    PT_SIM_OUT_BATTERY_CURRENT = 11,/**< "battery_current_a": + discharge */
    PT_SIM_OUT_BATTERY_POWER = 12,  /**< "battery_power_w": terminal, + discharge */
    PT_SIM_OUT_CLUTCH_STATE = 13,   /**< "clutch_state": a ::pt_clutch_state */
    PT_SIM_OUT_GEAR = 14,           /**< "gear": 1-based */
    PT_SIM_OUT_FUEL_USED = 15,      /**< "fuel_used_g" */
    PT_SIM_OUT_MODE = 16,           /**< "mode": a ::pt_op_mode */
    PT_SIM_OUT_BRAKE_FORCE = 17,    /**< "brake_force_n": friction brakes */
    PT_SIM_OUT_ACCEL_PEDAL = 18,    /**< "accel_pedal" in use (the driver's when it drives) */
    PT_SIM_OUT_BRAKE_PEDAL = 19,    /**< "brake_pedal" in use */
    PT_SIM_OUT_TARGET_SPEED = 20,   /**< "target_speed_m_s" (-1: driver off) */
    PT_SIM_OUT_FUEL_EMPTY = 21,     /**< "fuel_empty": 1 once the tank ran dry */
    PT_SIM_OUT_STALLED = 22,        /**< "stalled": 1 once the engine stalled (below its stall speed) */
    PT_SIM_OUT_WHEEL_TORQUE = 23,   /**< "wheel_torque_nm": at the wheel hubs (what a dynamometer measures): powertrain less friction brakes less the powertrain's rotating inertia */
    PT_SIM_OUT_BATTERY_VOLTAGE = 24,/**< "battery_voltage_v": terminal voltage (Rint: open-circuit voltage - current x resistance); 0 without a battery */
    PT_SIM_OUT_MISS = 25,           /**< "miss": 1 when the built-in driver ended the step more than 2 km/h off its target speed (the WLTP trace tolerance, UN GTR 15, speed only) */
    PT_SIM_OUT_COUNT = 26
} pt_sim_output;

/** Entries of the pt_sim_run_cycle() summary. @since 0.1 */
typedef enum pt_sim_summary {
    PT_SIM_SUM_FUEL_KG = 0,           /**< fuel used, kg */
    PT_SIM_SUM_RMS_ERROR_KMH = 1,     /**< RMS of target - speed at the cycle samples, km/h */
    PT_SIM_SUM_MAX_ERROR_KMH = 2,     /**< largest |target - speed| at the samples, km/h */
    PT_SIM_SUM_DISTANCE_M = 3,        /**< distance driven */
    PT_SIM_SUM_FINAL_SOC = 4,
    PT_SIM_SUM_FUEL_EMPTY = 5,        /**< 1 if the run ended with an empty tank */
    PT_SIM_SUM_DURATION_S = 6,        /**< simulated time */
    PT_SIM_SUM_STEPS = 7,             /**< steps done */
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
