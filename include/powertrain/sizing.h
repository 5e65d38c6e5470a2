/**
 * @file powertrain/sizing.h
 * @brief Component sizing of a hybrid powertrain by the hybridization
 *        factor (paper 002 Sec. 2.3 and 3): scaled configurations of a base
 *        powertrain, each solved by the built-in DP (pt_dpmodel), on the
 *        whole cycle or on its terrain segments, and a parameter
 *        sensitivity study.
 *
 * A configuration at displacement factor d (paper 002 Sec. 2.3):
 * - engine: the base Willans engine at displacement d V_d0
 *   (pt_engine_scale_displacement(): bore-to-stroke ratio and the
 *   nondimensional parameters kept, so the rated power is d^(2/3) P_e0);
 * - motors: every traction motor (two on a two-sided planetary, else one)
 *   scaled in torque by m = (P_total - P_e) / P_em0 (pt_motor_scale(), speed
 *   kept), so that engine + motors keep the total power P_total (constant
 *   power-to-weight ratio; default the base's P_e0 + P_em0);
 * - battery: capacity times m (pt_battery_scale_capacity(): the maximum
 *   current follows the motors' power at the same voltage);
 * - everything else (vehicle, mass, gearbox, planetary) is the base's.
 * The hybridization factor is HF = P_em,max / (P_em,max + P_e,max) (eq. 1),
 * P_em,max the sum of the motors' peak powers, P_e,max the rated power.
 *
 * Each configuration is checked against the performance targets: the
 * powertrain's "targets" document if it has one (pt_perf_check_text()),
 * else the base's top speed and maximum gradeability in the hybrid mode
 * (pt_perf_top_speed(), pt_perf_max_grade(); relative tolerance 1e-6)
 * where the performance analysis covers the architecture (not planetary:
 * there the DP feasibility on the cycle, with its accelerations, turns and
 * soft terrain, is the only performance check, and PT_SZF_TOP_SPEED_M_S and
 * PT_SZF_MAX_GRADE are 0).
 * A configuration that misses them, or whose DP is infeasible, is flagged
 * (::pt_sizing_flag), never dropped; the optimum is the feasible, unflagged
 * configuration of least fuel.
 *
 * Configurations run in parallel, one thread per configuration, at most
 * PT_SZ_THREADS at a time; each DP runs single-threaded, so the results are
 * the same bits for every thread count.
 *
 * The base powertrain and the cycle are borrowed (pt_sizing_new()) or owned
 * (pt_sizing_new_from_json(), a study document, see docs/json.md "study").
 */
#ifndef POWERTRAIN_SIZING_H
#define POWERTRAIN_SIZING_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/dp.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque sizing study. @since 0.1 */
typedef struct pt_sizing pt_sizing;

/**
 * Parameters, pt_sizing_set_param(): X(ENUM, value, "name", "unit", lo, hi,
 * flags, default, "doc"), see powertrain/param.h.
 * @since 0.1
 */
#define PT_SIZING_PARAM_LIST(X)                                                                              \
    X(PT_SZ_TOTAL_POWER_W, 0, "total_power_w", "W", 1, 1e9, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                  \
      "engine + motors; default (NaN) the base's total")                                                     \
    X(PT_SZ_SOC_POINTS, 1, "soc_points", "", 2, 100000, PT_PARAM_INTEGER, 61, "DP SOC nodes")                \
    X(PT_SZ_SPLIT_POINTS, 2, "split_points", "", 1, 10001, PT_PARAM_INTEGER, 41,                             \
      "DP control nodes (planetary: motor-speed fractions)")                                                 \
    X(PT_SZ_SOC_INITIAL, 3, "soc_initial", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                         \
      "SOC_0 = SOC_N (charge-sustaining); default (NaN) the middle of the battery window")                   \
    X(PT_SZ_THREADS, 4, "threads", "", 1, 64, PT_PARAM_INTEGER, 1, "configurations at a time")               \
    X(PT_SZ_PERFORMANCE_EXCLUDES, 5, "performance_excludes", "", 0, 1, PT_PARAM_INTEGER, 1,                  \
      "1: a configuration flagged for performance (top speed, gradeability, targets) does not compete for "  \
      "the optimum; 0: the flags are reported only and the optimum is the least fuel among the DP-feasible " \
      "configurations (the setting of the sweep's time counts)")

/** Parameters (PT_SIZING_PARAM_LIST). @since 0.1 */
typedef enum pt_sizing_param {
#define PT_SIZING_PARAM_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_SIZING_PARAM_LIST(PT_SIZING_PARAM_ENUM_)
#undef PT_SIZING_PARAM_ENUM_
} pt_sizing_param;

/** Flags of a configuration (bits). @since 0.1 */
typedef enum pt_sizing_flag {
    PT_SZ_FLAG_INFEASIBLE = 1,  /**< the DP has no charge-sustaining solution (or the configuration cannot be built) */
    PT_SZ_FLAG_TOP_SPEED = 2,   /**< top speed below the base's (no targets document) */
    PT_SZ_FLAG_GRADE = 4,       /**< maximum gradeability below the base's (no targets document) */
    PT_SZ_FLAG_TARGETS = 8      /**< the powertrain's targets are not met */
} pt_sizing_flag;

/**
 * Values of one configuration, pt_sizing_point() / pt_sizing_configuration():
 * X(ENUM, value, "name", "unit", "doc"). PT_SZ_FIELD_MODE_STEPS_STANDSTILL
 * + m is the mode steps of ::pt_op_mode m.
 * @since 0.1
 */
#define PT_SIZING_FIELD_LIST(X)                                                                                \
    X(PT_SZ_FIELD_DISPLACEMENT_FACTOR, 0, "displacement_factor", "", "d")                                      \
    X(PT_SZ_FIELD_HF, 1, "hf", "", "hybridization factor (eq. 1)")                                             \
    X(PT_SZ_FIELD_ENGINE_POWER_W, 2, "engine_power_w", "W", "rated engine power")                              \
    X(PT_SZ_FIELD_MOTOR_POWER_W, 3, "motor_power_w", "W", "sum of the motors' peak powers")                    \
    X(PT_SZ_FIELD_MOTOR_TORQUE_FACTOR, 4, "motor_torque_factor", "", "m, relative to the base motor")          \
    X(PT_SZ_FIELD_BATTERY_CAPACITY_AH, 5, "battery_capacity_ah", "A.h", "battery capacity")                    \
    X(PT_SZ_FIELD_DISPLACEMENT_M3, 6, "displacement_m3", "m3", "engine displacement")                          \
    X(PT_SZ_FIELD_FUEL_G, 7, "fuel_g", "g", "DP fuel (0 when infeasible)")                                     \
    X(PT_SZ_FIELD_FUEL_L_100KM, 8, "fuel_l_per_100km", "l/100km", "the same per distance (0 when infeasible)") \
    X(PT_SZ_FIELD_SOC_FINAL, 9, "soc_final", "", "SOC_N of the DP trajectory (0 when infeasible)")             \
    X(PT_SZ_FIELD_FLAGS, 10, "flags", "", "::pt_sizing_flag bits")                                             \
    X(PT_SZ_FIELD_TOP_SPEED_M_S, 11, "top_speed_m_s", "m/s", "hybrid-mode top speed")                          \
    X(PT_SZ_FIELD_MAX_GRADE, 12, "max_grade", "", "hybrid-mode maximum gradeability, tan(alpha)")              \
    X(PT_SZ_FIELD_DP_STATUS, 13, "dp_status", "", "::pt_status of the DP (0 ok)")                              \
    X(PT_SZ_FIELD_INFEASIBLE_STAGE, 14, "infeasible_stage", "", "stage of an infeasible DP (-1 otherwise)")    \
    X(PT_SZ_FIELD_INFEASIBLE_REASON, 15, "infeasible_reason", "",                                              \
      "its reason (a ::pt_op_reason, 8: turn not drivable; -1 otherwise)")                                     \
    X(PT_SZ_FIELD_DISTANCE_M, 16, "distance_m", "m", "cycle (segment) distance")                               \
    X(PT_SZ_FIELD_DP_TIME_S, 17, "dp_time_s", "s", "wall time of the DP (precomputation and solve)")           \
    X(PT_SZ_FIELD_MODE_STEPS_STANDSTILL, 18, "mode_steps_standstill", "", "steps of the optimal trajectory "   \
      "in mode standstill")                                                                                    \
    X(PT_SZ_FIELD_MODE_STEPS_ENGINE_ONLY, 19, "mode_steps_engine_only", "", "... in mode engine only")         \
    X(PT_SZ_FIELD_MODE_STEPS_MOTOR_ONLY, 20, "mode_steps_motor_only", "", "... in mode motor only")            \
    X(PT_SZ_FIELD_MODE_STEPS_HYBRID, 21, "mode_steps_hybrid", "", "... in mode hybrid")                        \
    X(PT_SZ_FIELD_MODE_STEPS_CHARGING, 22, "mode_steps_charging", "", "... in mode charging")                  \
    X(PT_SZ_FIELD_MODE_STEPS_REGEN, 23, "mode_steps_regen", "", "... in mode regen")                           \
    X(PT_SZ_FIELD_MODE_STEPS_BRAKING, 24, "mode_steps_braking", "", "... in mode braking")                     \
    X(PT_SZ_FIELD_CANDIDATE, 25, "candidate", "", "1 if the configuration competes for the optimum "           \
      "(DP-feasible and, under PT_SZ_PERFORMANCE_EXCLUDES = 1, not flagged), else 0")

/** Values of one configuration (PT_SIZING_FIELD_LIST). @since 0.1 */
typedef enum pt_sizing_field {
#define PT_SIZING_FIELD_ENUM_(e, v, name, unit, doc) e = v,
    PT_SIZING_FIELD_LIST(PT_SIZING_FIELD_ENUM_)
#undef PT_SIZING_FIELD_ENUM_
    PT_SZ_FIELD_COUNT = 26
} pt_sizing_field;

/**
 * Parameters of the sensitivity study, pt_sizing_sensitivity():
 * X(ENUM, value, "name", "unit", "doc").
 * @since 0.1
 */
#define PT_SIZING_SENSITIVITY_LIST(X)                                                                       \
    X(PT_SZ_SENS_BATTERY_CAPACITY, 0, "battery_capacity", "", "capacity x (1 + c) (HF kept)")               \
    X(PT_SZ_SENS_BORE_TO_STROKE, 1, "bore_to_stroke", "", "bore/stroke x (1 + c) at the same displacement " \
      "(HF kept)")                                                                                          \
    X(PT_SZ_SENS_DISPLACEMENT, 2, "displacement", "", "displacement x (1 + c), motors kept (HF not kept)")  \
    X(PT_SZ_SENS_MOTOR_TORQUE, 3, "motor_torque", "", "motor torque factor x (1 + c), engine and battery "  \
      "kept (HF not kept)")

/** Parameters of the sensitivity study (PT_SIZING_SENSITIVITY_LIST). @since 0.1 */
typedef enum pt_sizing_parameter {
#define PT_SIZING_SENSITIVITY_ENUM_(e, v, name, unit, doc) e = v,
    PT_SIZING_SENSITIVITY_LIST(PT_SIZING_SENSITIVITY_ENUM_)
#undef PT_SIZING_SENSITIVITY_ENUM_
} pt_sizing_parameter;

/** Number of sensitivity parameters. @since 0.1 */
#define PT_SZ_SENS_COUNT 4

/*
 * Deprecated since 0.1: the names before the prefixes were made consistent
 * (PT_SZ_ parameters, PT_SZ_FIELD_ values, PT_SZ_SENS_ sensitivity
 * parameters, PT_SZ_FLAG_ flags); they stay so existing code compiles.
 */
#define PT_SZF_DISPLACEMENT_FACTOR PT_SZ_FIELD_DISPLACEMENT_FACTOR
#define PT_SZF_HF PT_SZ_FIELD_HF
#define PT_SZF_ENGINE_POWER_W PT_SZ_FIELD_ENGINE_POWER_W
#define PT_SZF_MOTOR_POWER_W PT_SZ_FIELD_MOTOR_POWER_W
#define PT_SZF_MOTOR_TORQUE_FACTOR PT_SZ_FIELD_MOTOR_TORQUE_FACTOR
#define PT_SZF_BATTERY_CAPACITY_AH PT_SZ_FIELD_BATTERY_CAPACITY_AH
#define PT_SZF_DISPLACEMENT_M3 PT_SZ_FIELD_DISPLACEMENT_M3
#define PT_SZF_FUEL_G PT_SZ_FIELD_FUEL_G
#define PT_SZF_FUEL_L_100KM PT_SZ_FIELD_FUEL_L_100KM
#define PT_SZF_SOC_FINAL PT_SZ_FIELD_SOC_FINAL
#define PT_SZF_FLAGS PT_SZ_FIELD_FLAGS
#define PT_SZF_TOP_SPEED_M_S PT_SZ_FIELD_TOP_SPEED_M_S
#define PT_SZF_MAX_GRADE PT_SZ_FIELD_MAX_GRADE
#define PT_SZF_DP_STATUS PT_SZ_FIELD_DP_STATUS
#define PT_SZF_INFEASIBLE_STAGE PT_SZ_FIELD_INFEASIBLE_STAGE
#define PT_SZF_INFEASIBLE_REASON PT_SZ_FIELD_INFEASIBLE_REASON
#define PT_SZF_DISTANCE_M PT_SZ_FIELD_DISTANCE_M
#define PT_SZF_DP_TIME_S PT_SZ_FIELD_DP_TIME_S
#define PT_SZF_MODE_STEPS PT_SZ_FIELD_MODE_STEPS_STANDSTILL
#define PT_SZF_CANDIDATE PT_SZ_FIELD_CANDIDATE
#define PT_SZF_COUNT PT_SZ_FIELD_COUNT
#define PT_SZP_BATTERY_CAPACITY PT_SZ_SENS_BATTERY_CAPACITY
#define PT_SZP_BORE_TO_STROKE PT_SZ_SENS_BORE_TO_STROKE
#define PT_SZP_DISPLACEMENT PT_SZ_SENS_DISPLACEMENT
#define PT_SZP_MOTOR_TORQUE PT_SZ_SENS_MOTOR_TORQUE

/**
 * New study of a base powertrain on a cycle (both borrowed, they must
 * outlive the study).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_UNSUPPORTED for a base
 *         without an engine, a motor or a battery, or whose engine is not a
 *         Willans model (the displacement scaling needs one); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_sizing_new(pt_sizing **out, const pt_powertrain *base, const pt_cycle *cycle);

/**
 * New study from a study document (docs/json.md "study"): the vehicle, the
 * cycle, the sweep, the segments, the sensitivity study and the DP
 * settings; files named in it are read relative to the working directory.
 * @return PT_OK; PT_E_PARSE, PT_E_SCHEMA, PT_E_RANGE, PT_E_NOT_FOUND naming
 *         the JSON pointer; as pt_sizing_new(); PT_E_IO; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_sizing_new_from_json(pt_sizing **out, const char *json, size_t len);

/** As pt_sizing_new_from_json() from a file (names in it relative to the file's directory). @since 0.1 */
PT_API pt_status pt_sizing_new_from_file(pt_sizing **out, const char *path);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_sizing_free(pt_sizing *sizing);

/**
 * Set a parameter.
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown parameter;
 *         PT_E_RANGE for a value out of its range (the message names it).
 * @since 0.1
 */
PT_API pt_status pt_sizing_set_param(pt_sizing *sizing, pt_sizing_param param, double value);

/**
 * A progress callback (::pt_progress_fn, dp.h) for the runs: called on the
 * calling thread as configurations complete, with (done, total) counted
 * over the whole study in pt_sizing_study_json() and its siblings (the
 * sweep, each terrain's sweep, the sensitivities), over the call in
 * pt_sizing_sweep() and pt_sizing_sensitivity(); a last call has
 * done == total. A non-zero return cancels: the configurations not yet
 * started are skipped and the run returns PT_E_CANCELLED (the results of an
 * earlier complete run stay). The callback must not call into this
 * pt_sizing. NULL removes it.
 * @return PT_OK; PT_E_INVALID_ARG for a NULL sizing.
 * @since 0.1
 */
PT_API pt_status pt_sizing_set_progress(pt_sizing *sizing, pt_progress_fn progress, void *user_data);

/** The value in force (defaults resolved). @return PT_OK; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_sizing_get_param(double *out_value, const pt_sizing *sizing, pt_sizing_param param);

/**
 * The scaled configuration at displacement factor d without running the DP:
 * fields 0-6 and 11-12 of ::pt_sizing_field (the others 0).
 * @param[out] out  PT_SZF_COUNT values
 * @param[in]  motor_torque_factor  m relative to the base motor, or NaN for
 *             the constant total power
 * @return PT_OK; PT_E_INVALID_ARG for NULL or cap < PT_SZF_COUNT;
 *         PT_E_RANGE for d not in (0, 10], an m not in (0, 100], or a total
 *         power not above the engine's (no motor power left); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_sizing_configuration(double *out, size_t cap, const pt_sizing *sizing, double displacement_factor,
                                         double motor_torque_factor);

/**
 * Run a sweep: one configuration per displacement factor, each solved by
 * the DP on the whole cycle (terrain -1) or on the steps of the cycle
 * labelled with one terrain id (the segment; its runs are joined). The
 * sweep replaces the previous one's results.
 * @param[in] factors  n displacement factors in (0, 10]
 * @return PT_OK (infeasible configurations are flagged, not errors);
 *         PT_E_INVALID_ARG for NULL or n = 0 or n > 1000; PT_E_RANGE for a
 *         bad factor or a terrain id no step has; PT_E_NOMEM; any other
 *         failure of a configuration's DP (e.g. PT_E_RANGE for an initial
 *         SOC outside its battery's bounds, PT_E_LIMIT for the memory
 *         limit), its message naming the configuration; the previous
 *         results are then kept.
 * @since 0.1
 */
PT_API pt_status pt_sizing_sweep(pt_sizing *sizing, const double *factors, size_t n, int32_t terrain);

/** Number of configurations of the last sweep (0 before one). @since 0.1 */
PT_API size_t pt_sizing_point_count(const pt_sizing *sizing);

/**
 * Values of configuration i of the last sweep.
 * @param[out] out  PT_SZF_COUNT values
 * @return PT_OK; PT_E_INVALID_ARG for NULL or cap < PT_SZF_COUNT;
 *         PT_E_RANGE for i out of range.
 * @since 0.1
 */
PT_API pt_status pt_sizing_point(double *out, size_t cap, const pt_sizing *sizing, size_t i);

/**
 * The optimum of the last sweep: the configuration of least fuel among the
 * candidates (PT_SZF_CANDIDATE; ties: the first).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_STATE before a sweep;
 *         PT_E_INFEASIBLE when no configuration is a candidate.
 * @since 0.1
 */
PT_API pt_status pt_sizing_optimum(size_t *out_index, const pt_sizing *sizing);

/**
 * Sensitivity of the DP fuel on the whole cycle to one parameter around the
 * configuration at displacement factor d (paper 002 Fig. 11-14): the fuel
 * at each relative change c (the parameter times 1 + c), and the average
 * fuel change per 10 % change (magnitude, as paper 002 Fig. 14), mean over
 * the feasible c != 0 of 100 |F(c) - F(0)| / F(0) / (|c| / 0.1), in %.
 * @param[out] out_fuel_change  n values: (F(c) - F(0)) / F(0) (0 where infeasible)
 * @param[out] out_feasible     n values 1 or 0 (may be NULL)
 * @param[out] out_avg_per_10   the average, % per 10 % (0 if none feasible)
 * @param[in]  changes          n relative changes in (-1, 10]
 * @return PT_OK; PT_E_INVALID_ARG for NULL, n = 0 or n > 1000; PT_E_RANGE
 *         for a bad change or d; PT_E_INFEASIBLE when the configuration at
 *         c = 0 is infeasible (no reference); PT_E_NOMEM; a configuration's
 *         DP failure other than infeasibility, as for pt_sizing_sweep.
 * @since 0.1
 */
PT_API pt_status pt_sizing_sensitivity(double *out_fuel_change, int32_t *out_feasible, double *out_avg_per_10,
                                       pt_sizing *sizing, pt_sizing_parameter which, const double *changes, size_t n,
                                       double displacement_factor);

/**
 * Run what a study document asks (pt_sizing_new_from_json()): the sweep on
 * the whole cycle, on each terrain segment when "segments" is true, and the
 * sensitivity study around the whole-cycle optimum; the report as one JSON
 * object (docs/json.md "study report").
 * @param[out] needed  bytes needed including the NUL; may be NULL
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed (the study is run once
 *         and kept: a second call only copies); PT_E_STATE for a study not
 *         made from a document; as pt_sizing_sweep(); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_sizing_study_json(char *buf, size_t cap, size_t *needed, pt_sizing *sizing);

/**
 * The points of every sweep of the study (pt_sizing_study_json() runs it if
 * needed): one row of 1 + PT_SZF_COUNT values per point, the terrain id of
 * the sweep (-1 the whole cycle) then the ::pt_sizing_field values; the
 * whole-cycle sweep first, then the segments by ascending terrain id.
 * @param[out] needed  values needed; may be NULL
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; as pt_sizing_study_json().
 * @since 0.1
 */
PT_API pt_status pt_sizing_study_points(double *buf, size_t cap, size_t *needed, pt_sizing *sizing);

/**
 * The sensitivity results of the study: one row of 2 + 2 C values per
 * parameter (C the number of changes, pt_sizing_study_changes()): the
 * ::pt_sizing_parameter, the average fuel change in % per 10 %, the
 * relative fuel change at each change (0 where infeasible), then 1 or 0 per
 * change (feasible or not). No rows
 * (needed 0, PT_OK) when the study has no sensitivity part or no feasible
 * whole-cycle optimum.
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; as pt_sizing_study_json().
 * @since 0.1
 */
PT_API pt_status pt_sizing_study_sensitivity(double *buf, size_t cap, size_t *needed, pt_sizing *sizing);

/**
 * The relative changes of the study's sensitivity part (none: needed 0, PT_OK).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with *needed.
 * @since 0.1
 */
PT_API pt_status pt_sizing_study_changes(double *buf, size_t cap, size_t *needed, const pt_sizing *sizing);

PT_END_DECLS

#endif /* POWERTRAIN_SIZING_H */
