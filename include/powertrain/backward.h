/**
 * @file powertrain/backward.h
 * @brief Backward (quasi-static) drive-cycle simulation of any powertrain:
 *        wheel demand of each step, gear choice, rule-based energy
 *        management, operating point, battery SOC; time series, fuel and
 *        electric energy, and an energy audit that closes.
 *
 * Each step k of a cycle is evaluated at its mean speed, acceleration and
 * grade (see powertrain/cycle.h). The gear is the cycle's gear column when it
 * has one, else that of the shift policy the forward simulation uses too:
 * the gearbox shift map when the gearbox has one, else a rule on the engine
 * (or motor) speed and load with a least time in gear (docs/models.md "Gear
 * choice"); a forced shift to the nearest gear that can meet the step when
 * the policy's cannot. With the control's "gear_strategy": "least_fuel" it is
 * instead the feasible gear of least cost at every step, with shifts that
 * cost nothing: an ideal bound, not a driver (fuel power + equivalence factor
 * x battery chemical power; the chemical power alone for a BEV, the fuel
 * power for a conventional car), over every gear or by descent from the
 * current gear (the control's "gear_search"). pt_backward_gear_strategy()
 * names the one that ran. The control value of
 * pt_powertrain_operating_point() comes from the rule-based strategy of the
 * powertrain's "control" object (docs/json.md "control"). A step the
 * powertrain cannot meet in any gear and control is a miss: it is counted,
 * its force shortfall and the speed the full-load force would reach are
 * recorded, and the simulation goes on along the trace.
 *
 * The engine is fully warm by default (hot, at its thermostat temperature);
 * with PT_BWP_ENGINE_THERMAL (pt_backward_set_param) a run starts cold and
 * the engine's lumped temperature warms with the fuel's heat, its friction
 * and fuel raised while cold (docs/models.md "Engine thermal state";
 * parameters: the control's "engine_thermal"). pt_backward_ftp75() runs
 * EPA's FTP-75 with its cold start and weighting.
 *
 * Use: pt_backward_new(), then pt_backward_run() (or pt_backward_range())
 * for each cycle, then read channels and figures. A
 * pt_backward keeps the results of its last run; it is used by one thread at
 * a time and borrows the powertrain, which must outlive it.
 */
#ifndef POWERTRAIN_BACKWARD_H
#define POWERTRAIN_BACKWARD_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/export.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque simulator with the results of its last run. @since 0.1 */
typedef struct pt_backward pt_backward;

/** Flags of pt_backward_run(). @since 0.1 */
typedef enum pt_backward_flag {
    PT_BACKWARD_DEFAULT = 0,
    /** iterate the initial SOC until the run ends where it started
     *  (|dSOC * E_battery| < 0.5 % of the fuel energy); hybrids only */
    PT_BACKWARD_CHARGE_SUSTAINING = 1
} pt_backward_flag;

/**
 * Time series, one value per cycle step (pt_cycle_sample_count() - 1
 * values), SI units. Engine and motor values are 0 when they are off.
 * @since 0.1
 */
typedef enum pt_backward_channel_id {
    PT_BW_TIME = 0,             /**< s, start of the step */
    PT_BW_SPEED = 1,            /**< m/s, mean speed of the step (the trace) */
    PT_BW_ACCEL = 2,            /**< m/s^2 */
    PT_BW_DEMAND_FORCE = 3,     /**< N, tractive force demand at the wheels */
    PT_BW_DEMAND_POWER = 4,     /**< W, demand force x speed */
    PT_BW_GEAR = 5,             /**< 1-based gear */
    PT_BW_CONTROL = 6,          /**< the control value u of the operating point */
    PT_BW_ENGINE_SPEED = 7,     /**< rad/s */
    PT_BW_ENGINE_TORQUE = 8,    /**< N m */
    PT_BW_FUEL_RATE = 9,        /**< g/s (engine starts not included) */
    PT_BW_ENGINE_ON = 10,       /**< 0 or 1 */
    PT_BW_MOTOR_SPEED = 11,     /**< rad/s */
    PT_BW_MOTOR_TORQUE = 12,    /**< N m */
    PT_BW_MOTOR_EFFICIENCY = 13,/**< mechanical/electrical (motoring) or electrical/mechanical (generating); 0 idle */
    PT_BW_MOTOR_POWER = 14,     /**< W electrical, + consumed */
    PT_BW_GENERATOR_POWER = 15, /**< W electrical, - delivered (series) */
    PT_BW_BATTERY_CURRENT = 16, /**< A, + discharge */
    PT_BW_BATTERY_POWER = 17,   /**< W at the terminals, + discharge */
    PT_BW_SOC = 18,             /**< SOC at the start of the step */
    PT_BW_MODE = 19,            /**< a ::pt_op_mode (paper 002's five and standstill, braking) */
    PT_BW_BRAKE_FORCE = 20,     /**< N, friction braking at the wheels (>= 0) */
    PT_BW_CLUTCH_LOSS = 21,     /**< W, slipping clutch */
    PT_BW_SHORTFALL_FORCE = 22, /**< N, demand minus full-load force on a missed step (0 when met) */
    PT_BW_ACHIEVED_SPEED = 23,  /**< m/s at the end of the step: the trace, or on a miss what the full-load force reaches */
    PT_BW_INFEASIBLE = 24,      /**< a ::pt_op_reason, 0 when the step was met */
    PT_BW_DISTANCE = 25,        /**< m, at the end of the step */
    PT_BW_ENGINE_TEMP = 26,     /**< C, the engine's lumped temperature at the start of the step (its thermostat
                                     temperature when the run is hot, PT_BWP_ENGINE_THERMAL = 0; 0 without an engine) */
    PT_BW_CHANNEL_COUNT = 27
} pt_backward_channel_id;

/**
 * Figures of the last run (pt_backward_figure()). Energies in J over the
 * run. The audit (docs/models.md): fuel energy + battery chemical energy
 * released = wheel energy (traction + braking, braking negative) + the losses
 * + accessories + driveline inertia energy; the residual and its relative
 * size are AUDIT_RESIDUAL_J and AUDIT_REL_ERROR.
 * @since 0.1
 */
typedef enum pt_backward_figure_id {
    PT_BWF_DISTANCE_M = 0,
    PT_BWF_DURATION_S = 1,
    PT_BWF_FUEL_G = 2,               /**< including engine starts */
    PT_BWF_FUEL_KG = 3,
    PT_BWF_FUEL_L_PER_100KM = 4,     /**< by the engine's fuel density */
    PT_BWF_CO2_G_PER_KM = 5,         /**< fuel x CO2 factor (0 without an engine) */
    PT_BWF_CO2_FACTOR = 6,           /**< g CO2 per g fuel used (0 if the fuel is unknown and not given) */
    PT_BWF_ELECTRIC_KWH_PER_100KM = 7, /**< net battery terminal energy per distance (negative: net charged) */
    PT_BWF_SOC_INITIAL = 8,
    PT_BWF_SOC_FINAL = 9,
    PT_BWF_FUEL_CORRECTED_G = 10,    /**< SOC-corrected fuel (docs/models.md) */
    PT_BWF_FUEL_CORRECTED_L_PER_100KM = 11,
    PT_BWF_ENGINE_STARTS = 12,
    PT_BWF_MISSES = 13,              /**< steps not met */
    PT_BWF_MAX_SHORTFALL_N = 14,
    PT_BWF_CS_ITERATIONS = 15,       /**< runs made by PT_BACKWARD_CHARGE_SUSTAINING (1 otherwise) */
    PT_BWF_ELECTRIC_RANGE_M = 16,    /**< distance before the first engine start (the whole run if none) */
    PT_BWF_CD_DISTANCE_M = 17,       /**< distance in charge-depleting mode ("cd_cs" strategy; 0 otherwise) */
    PT_BWF_SHARE_STANDSTILL = 18,    /**< time shares of the modes, PT_BWF_SHARE_STANDSTILL + ::pt_op_mode */
    PT_BWF_SHARE_ENGINE_ONLY = 19,
    PT_BWF_SHARE_MOTOR_ONLY = 20,
    PT_BWF_SHARE_HYBRID = 21,
    PT_BWF_SHARE_CHARGING = 22,
    PT_BWF_SHARE_REGEN = 23,
    PT_BWF_SHARE_BRAKING = 24,
    PT_BWF_WHEEL_TRACTION_J = 25,    /**< sum of positive wheel energy */
    PT_BWF_WHEEL_BRAKING_J = 26,     /**< sum of negative wheel energy (<= 0) */
    PT_BWF_LOSS_GEARBOX_J = 27,
    PT_BWF_LOSS_COUPLER_J = 28,
    PT_BWF_LOSS_MOTOR_J = 29,
    PT_BWF_LOSS_GENERATOR_J = 30,
    PT_BWF_LOSS_BATTERY_J = 31,      /**< Rint losses R I^2 */
    PT_BWF_LOSS_CLUTCH_J = 32,       /**< slip and clutch efficiency */
    PT_BWF_LOSS_BRAKES_J = 33,       /**< friction brakes */
    PT_BWF_LOSS_ENGINE_J = 34,       /**< fuel energy minus engine shaft work (starts included) */
    PT_BWF_ACCESSORIES_J = 35,       /**< mechanical and electrical accessory energy */
    PT_BWF_INERTIA_J = 36,           /**< kinetic energy taken up by component inertias */
    PT_BWF_FUEL_ENERGY_J = 37,       /**< fuel x lower heating value, starts included */
    PT_BWF_ENGINE_START_J = 38,      /**< of which engine starts */
    PT_BWF_BATTERY_CHEMICAL_J = 39,  /**< sum of Voc I dt: chemical energy released (+) */
    PT_BWF_BATTERY_STORED_CHANGE_J = 40, /**< -sum Voc eta I dt: change of stored energy */
    PT_BWF_LOSS_COULOMBIC_J = 41,    /**< charge not stored (1 - eta_c), informative: chemical = -(stored + coulombic) */
    PT_BWF_AUDIT_RESIDUAL_J = 42,    /**< sources minus sinks */
    PT_BWF_AUDIT_REL_ERROR = 43,     /**< |residual| / (fuel energy + traction energy + sum |Voc I dt|) */
    PT_BWF_BATTERY_LIMITED = 44,     /**< missed steps where the battery (its SOC window or power) was the limit */
    PT_BWF_ENERGY_LIMITED = 45,      /**< of those, the steps where its SOC window was: the pack is empty */
    PT_BWF_ENGINE_TEMP_INITIAL_C = 46, /**< the engine's temperature at the start (0 without an engine) */
    PT_BWF_ENGINE_TEMP_FINAL_C = 47, /**< and at the end */
    PT_BWF_ENGINE_WARMUP_S = 48,            /**< time until the thermostat opens (0 for a hot run, < 0: not within the run) */
    PT_BWF_ENGINE_COLD_FUEL_G = 49,         /**< fuel the cold engine used beyond the warm engine at the same points */
    PT_BWF_ENGINE_HEAT_IN_J = 50,    /**< heat into the engine: coolant share of the fuel energy + motoring work */
    PT_BWF_ENGINE_HEAT_STORED_J = 51,  /**< of which stored: C (T_final - T_initial) */
    PT_BWF_ENGINE_HEAT_AMBIENT_J = 52, /**< lost to the ambient (UA) */
    PT_BWF_ENGINE_HEAT_RADIATOR_J = 53, /**< rejected by the radiator once the thermostat is open */
    PT_BWF_FIGURE_COUNT = 54
} pt_backward_figure_id;

/**
 * A simulator for a powertrain, running its control strategy (read and
 * checked with the powertrain: a bad "control" key is refused by
 * pt_powertrain_new_from_json, with its JSON pointer).
 * @param[out] out  the simulator, NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_UNSUPPORTED for the
 *         planetary architecture (its energy management is the DP); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_backward_new(pt_backward **out, const pt_powertrain *powertrain);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_backward_free(pt_backward *sim);

/**
 * Simulate a cycle.
 * @param soc0   initial SOC in [0, 1]; a negative value takes the control's
 *               "soc_initial" (default: soc_max of the battery for "cd_cs", else
 *               the strategy's target); ignored without a battery
 * @param flags  ::pt_backward_flag bits
 * @return PT_OK (misses are results, see PT_BWF_MISSES); PT_E_INVALID_ARG for
 *         NULL or unknown flags; PT_E_RANGE for soc0 > 1 or not finite;
 *         PT_E_UNSUPPORTED for PT_BACKWARD_CHARGE_SUSTAINING without both an
 *         engine and a battery; PT_E_INFEASIBLE when the charge-sustaining
 *         iteration does not converge in 60 runs (the results are those of the
 *         last run); PT_E_NOMEM. On failure other than PT_E_INFEASIBLE the
 *         simulator holds no results.
 * @since 0.1
 */
PT_API pt_status pt_backward_run(pt_backward *sim, const pt_cycle *cycle, double soc0, int32_t flags);

/**
 * One channel of the last run into buf (cap values).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed = steps when cap is too
 *         small (buf may be NULL with cap 0); PT_E_STATE before a run;
 *         PT_E_NOT_FOUND for an unknown channel; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_channel(double *buf, size_t cap, size_t *needed, const pt_backward *sim,
                                     pt_backward_channel_id channel);

/** Name of a channel ("speed_m_s", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_channel_name(pt_backward_channel_id channel);

/**
 * A figure of the last run.
 * @return PT_OK; PT_E_STATE before a run; PT_E_NOT_FOUND for an unknown id;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_figure(double *out_value, const pt_backward *sim, pt_backward_figure_id figure);

/** Name of a figure ("fuel_kg", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_figure_name(pt_backward_figure_id figure);

/** Most repetitions of a cycle pt_backward_range() runs. @since 0.1 */
#define PT_BACKWARD_RANGE_MAX_CYCLES 2000

/**
 * Range of a battery electric vehicle on a repeated cycle, as EPA's
 * multi-cycle range test drives it: the cycle is run again and again from
 * SOC soc0 (< 0: the strategy's default, the battery's soc_max or the
 * control's soc_initial), each repetition from the SOC the last one ended
 * at, until the first step the battery cannot supply because its SOC window
 * is reached (an energy-limited miss, PT_BWF_ENERGY_LIMITED: the pack is
 * empty; steps limited by its power alone, as a small pack on US06's peaks,
 * are misses that the range does not end at); *out_range_m is the distance
 * driven up to that step. The results (channels, figures) are
 * those of the repetition in which it happened; *out_cycles (may be NULL)
 * counts the repetitions run.
 * @return PT_OK; PT_E_UNSUPPORTED for a powertrain with an engine or without
 *         a battery; PT_E_INFEASIBLE if one repetition does not lower the
 *         SOC; PT_E_LIMIT beyond PT_BACKWARD_RANGE_MAX_CYCLES repetitions;
 *         PT_E_RANGE for soc0 above 1, not finite or outside the battery's
 *         window; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_range(double *out_range_m, int32_t *out_cycles, pt_backward *sim, const pt_cycle *cycle,
                                   double soc0);

/**
 * The gear choice of the last run (before any, of the next): "cycle" (the
 * cycle's gear column), "shift_map", "engine_speed_rule", "motor_speed_rule",
 * "single_gear", or "least_fuel" (the ideal bound). "" for NULL; never NULL.
 * The summary's "gear_strategy". @since 0.1
 */
PT_API const char *pt_backward_gear_strategy(const pt_backward *s);

/**
 * The summary of the last run as one JSON object: every figure by name
 * (the shares, audit terms and misses grouped below) and
 * "energy_audit_rel_error", "gear_strategy", "mode_shares", "energy_audit" (every term,
 * "residual_j", "rel_error"), "misses" (count, the first 100 missed steps,
 * largest shortfall), "control" (the strategy and its parameters as used).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; PT_E_STATE before a
 *         run; PT_E_NOMEM; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_summary_json(char *buf, size_t cap, size_t *needed, const pt_backward *sim);

/**
 * The time series of the last run as CSV text: a header of channel names and
 * one row per step.
 * @return as pt_backward_summary_json().
 * @since 0.1
 */
PT_API pt_status pt_backward_to_csv(char *buf, size_t cap, size_t *needed, const pt_backward *sim);

/**
 * Parameters of the runs (pt_backward_set_param()): the engine's thermal
 * state (docs/models.md "Engine thermal state"; its physical parameters are
 * the control's "engine_thermal", docs/json.md) and the FTP-75's soak.
 * @since 0.1
 */
typedef enum pt_backward_param {
    /** 0 (default): the engine is fully warm throughout (hot, its
     *  thermostat temperature: the idealisation of every run before the
     *  thermal state); 1: the run starts from PT_BWP_ENGINE_TEMP_INITIAL_C
     *  and the engine warms up, its friction and fuel raised while cold */
    PT_BWP_ENGINE_THERMAL = 0,
    /** C, the soak (initial) temperature of a cold start, default 25 (EPA's FTP: 68-86 F), in [-50, 150] */
    PT_BWP_ENGINE_TEMP_INITIAL_C = 1,
    /** C, the ambient temperature the engine loses heat to, default 25, in [-50, 60] */
    PT_BWP_AMBIENT_C = 2,
    /** s, the FTP-75's hot soak between bags 2 and 3, engine off, default 600 (40 CFR 86.137: 10 min), in [0, 1e6] */
    PT_BWP_FTP_SOAK_S = 3,
    PT_BWP_COUNT = 4
} pt_backward_param;

/**
 * Set a parameter of the next runs.
 * @return PT_OK; PT_E_NOT_FOUND for an unknown id; PT_E_RANGE for a value
 *         outside its range or not finite (PT_BWP_ENGINE_THERMAL: 0 or 1);
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_backward_set_param(pt_backward *sim, pt_backward_param param, double value);

/**
 * A parameter's value.
 * @return PT_OK; PT_E_NOT_FOUND for an unknown id; PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_get_param(double *out_value, const pt_backward *sim, pt_backward_param param);

/** Name of a parameter ("engine_thermal", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_param_name(pt_backward_param param);

/**
 * Figures of pt_backward_ftp75(). Bags: 1 = the first 505 s of the UDDS
 * from the cold start, 2 = the rest of the UDDS (864 s) straight after, 3 =
 * the first 505 s again after the soak (hot start). Composite per distance
 * by EPA's weights (40 CFR 600.113): 0.43 (bag 1 + bag 2) / (their
 * distance) + 0.57 (bag 3 + bag 2) / (their distance). "hot" is the same
 * weighting with bag 1 run fully warm (= bag 3 of a hot engine).
 * @since 0.1
 */
typedef enum pt_backward_ftp_id {
    PT_FTP_BAG1_FUEL_G = 0,      /**< starts included */
    PT_FTP_BAG2_FUEL_G = 1,
    PT_FTP_BAG3_FUEL_G = 2,
    PT_FTP_BAG1_DISTANCE_M = 3,
    PT_FTP_BAG2_DISTANCE_M = 4,
    PT_FTP_BAG3_DISTANCE_M = 5,
    PT_FTP_COMPOSITE_FUEL_G_PER_KM = 6,
    PT_FTP_COMPOSITE_FUEL_L_PER_100KM = 7,
    PT_FTP_COMPOSITE_CO2_G_PER_KM = 8, /**< PT_E_UNSUPPORTED from pt_backward_ftp_figure() when the fuel is unknown */
    PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM = 9, /**< the composite of a fully warm engine */
    PT_FTP_COLD_START_SHARE = 10,   /**< composite / hot composite - 1 */
    PT_FTP_BAG1_HOT_FUEL_G = 11,    /**< bag 1 driven fully warm */
    PT_FTP_TEMP_BAG1_START_C = 12,  /**< the soak temperature */
    PT_FTP_TEMP_BAG2_END_C = 13,
    PT_FTP_TEMP_BAG3_START_C = 14,  /**< after the soak */
    PT_FTP_WARMUP_S = 15,           /**< time from the cold start until the thermostat opens (< 0: not in bags 1-2) */
    PT_FTP_MISSES = 16,             /**< steps not met over the three bags */
    PT_FTP_FIGURE_COUNT = 17
} pt_backward_ftp_id;

/**
 * The FTP-75 as EPA runs it, on the built-in UDDS: bags 1 and 2 from a cold
 * start at PT_BWP_ENGINE_TEMP_INITIAL_C, the soak of PT_BWP_FTP_SOAK_S
 * with the engine off (it cools by the thermal model), bag 3 from the
 * temperature and SOC the soak leaves. The hot composite's bags 1-2 are
 * those of the cold run less the cold engine's extra fuel (the cold engine
 * runs the warm engine's operating points). Fuel is not SOC-corrected. The
 * simulator builds the built-in UDDS at its first call and keeps it. Afterwards the channels and
 * figures are those of the cold bags 1 + 2 run, the summary has an
 * "ftp75" object, and pt_backward_ftp_figure() reads the bags; a later
 * pt_backward_run() clears them. PT_BWP_ENGINE_THERMAL is not changed.
 * @param soc0 as pt_backward_run()
 * @return PT_OK; PT_E_UNSUPPORTED without an engine; as pt_backward_run().
 * @since 0.1
 */
PT_API pt_status pt_backward_ftp75(pt_backward *sim, double soc0);

/**
 * A figure of the last pt_backward_ftp75().
 * @return PT_OK; PT_E_STATE without one; PT_E_NOT_FOUND for an unknown id;
 *         PT_E_UNSUPPORTED for the CO2 composite of an unknown fuel;
 *         PT_E_INVALID_ARG.
 * @since 0.1
 */
PT_API pt_status pt_backward_ftp_figure(double *out_value, const pt_backward *sim, pt_backward_ftp_id figure);

/** Name of an FTP figure ("composite_co2_g_per_km", ...), NULL for an unknown id. @since 0.1 */
PT_API const char *pt_backward_ftp_figure_name(pt_backward_ftp_id figure);

PT_END_DECLS

#endif /* POWERTRAIN_BACKWARD_H */
