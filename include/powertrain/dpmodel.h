/**
 * @file powertrain/dpmodel.h
 * @brief The optimal energy management of a hybrid powertrain on a drive
 *        cycle by dynamic programming (paper 002 eq. 14-17) with the
 *        library's own model, and the equivalent consumption minimisation
 *        strategy (ECMS) on the same model for comparison.
 *
 * The problem: state SOC on a uniform grid in [soc_min, soc_max] (default
 * the battery's operating window); controls (u, gear): u on a uniform grid
 * (pt_powertrain_operating_point()'s control: the motor's share of the
 * gearbox input torque for torque_coupled and p2, the engine power fraction
 * for series, the motor speed as a fraction of its maximum in [-1, 1] for
 * planetary - paper 002's control) times the gears; planetary adds one
 * engine-off control u = -2 (carrier locked, motor only; listed once, in
 * gear 1, as the gear plays no part; once per gear when shifts are priced
 * with every gear a control), the last control indices; stage cost the fuel of the step (g); the
 * terminal window SOC_N in [final_min, final_max] (default SOC_N = SOC_0
 * within PT_DPM_FINAL_TOLERANCE, 0.001 in SOC whatever the grid:
 * charge-sustaining, eq. 16; the boundary lines take the final cost at the
 * exact next state, so the window may be narrower than a grid step).
 *
 * Every run (DP and ECMS) reports its raw fuel and, next to it, the fuel
 * corrected for the change of stored battery energy (PT_DPM_FIG_FUEL_CORRECTED_G,
 * the convention of the backward cycle simulation): the raw figure of a run
 * that ends below SOC_0 is not comparable with one that ends at it.
 *
 * Engine starts and gear shifts: with a start fuel (PT_DPM_START_FUEL_G,
 * by default the powertrain's engine_start_fuel_g) the DP carries the
 * engine state (off/on) as a discrete state and each off -> on move costs
 * that fuel; with a shift cost (PT_DPM_SHIFT_COST_G, g of equivalent fuel)
 * it carries the gear and each change of gear costs it (pt_dp_set_modes():
 * the cost-to-go is kept per engine state and gear). The fuel figures of
 * DP and ECMS count the starts of their trajectories either way, so they
 * are comparable with the cycle simulation's.
 *
 * Everything that does not depend on the SOC (the whole mechanical path:
 * fuel rate, battery terminal power, feasibility) is computed once per
 * stage and control; a solve then only steps the Rint battery (eq. 11-13)
 * per state. The architectures with a battery are accepted: torque_coupled,
 * p2, series, planetary and bev (bev has no fuel: its DP only checks
 * feasibility).
 *
 * Stage demand: the step's mean speed, acceleration and grade; for a
 * tracked vehicle also the turn radius and terrain of the step's sample
 * (paper 002 eq. 2, pt_powertrain_wheel_turn); straight running on terrain 0
 * (and every wheeled vehicle) gives the straight demand. A step whose turn
 * cannot be driven (skid or rollover) makes every control infeasible with
 * reason 8 ("turn not drivable") in pt_dpmodel_infeasibility().
 *
 * Use: pt_dpmodel_new(), pt_dpmodel_set_param(), pt_dpmodel_solve() (or
 * pt_dpmodel_ecms()), then pt_dpmodel_figure() and pt_dpmodel_series().
 * The powertrain and the cycle are borrowed and must outlive the pt_dpmodel.
 * A pt_dpmodel is used by one thread at a time (a solve may use more).
 *
 * Callbacks: while pt_dpmodel_solve() or pt_dpmodel_ecms() runs, every
 * call on the same model but pt_dpmodel_get_param() and
 * pt_dpmodel_infeasibility() (a solve, ECMS, pt_dpmodel_set_param(),
 * pt_dpmodel_set_progress(), pt_dpmodel_precompute(), the result queries),
 * from its progress callback or from another thread, returns PT_E_STATE
 * and changes nothing; pt_dpmodel_free() must not be called on it. A
 * failed or cancelled run leaves the last successful run's results as they
 * were.
 */
#ifndef POWERTRAIN_DPMODEL_H
#define POWERTRAIN_DPMODEL_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/cycle.h>
#include <powertrain/dp.h>
#include <powertrain/export.h>
#include <powertrain/powertrain.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque DP problem of a powertrain on a cycle. @since 0.1 */
typedef struct pt_dpmodel pt_dpmodel;

/**
 * Parameters, set with pt_dpmodel_set_param(): X(ENUM, value, "name", "unit",
 * lo, hi, flags, default, "doc"), see powertrain/param.h. PT_PARAM_AUTO
 * (NaN) defaults are derived from the powertrain as the doc says.
 * @since 0.1
 */
#define PT_DPMODEL_PARAM_LIST(X)                                                                               \
    X(PT_DPM_SOC_POINTS, 1, "soc_points", "", 2, 100000, PT_PARAM_INTEGER, 61, "SOC grid nodes")               \
    X(PT_DPM_SOC_MIN, 2, "soc_min", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                                  \
      "lower SOC bound, not below the battery's soc_min; default that")                                        \
    X(PT_DPM_SOC_MAX, 3, "soc_max", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                                  \
      "upper SOC bound, not above the battery's soc_max; default that")                                        \
    X(PT_DPM_SOC_INITIAL, 4, "soc_initial", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                          \
      "SOC_0; default the middle of the bounds")                                                               \
    X(PT_DPM_FINAL_MIN, 5, "final_min", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                              \
      "final window, lower; default SOC_0, without an engine the SOC min")                                     \
    X(PT_DPM_FINAL_MAX, 6, "final_max", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                              \
      "final window, upper; default SOC_0, without an engine the SOC max")                                     \
    X(PT_DPM_FINAL_TOLERANCE, 7, "final_tolerance", "", 0, 1, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                  \
      "half-width added to an equality window (min == max, as the default SOC_N = SOC_0), SOC units; "         \
      "default 0.001 whatever the grid (the boundary lines meet windows narrower than a grid step exactly); "  \
      "with PT_DP_INFINITY or PT_DP_PENALTY handling at least half a grid step (those need a node inside "     \
      "the window)")                                                                                           \
    X(PT_DPM_SPLIT_POINTS, 8, "split_points", "", 1, 10001, PT_PARAM_INTEGER, 21, "control grid nodes")        \
    X(PT_DPM_SPLIT_MIN, 9, "split_min", "", -1e6, 1e6, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                         \
      "lowest control; default -1 (parallel: engine charging), 0 (series)")                                    \
    X(PT_DPM_SPLIT_MAX, 10, "split_max", "", -1e6, 1e6, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                        \
      "highest control; default 1 (parallel: electric; series: rated power)")                                  \
    X(PT_DPM_GEAR, 11, "gear", "", -1, 30, PT_PARAM_INTEGER | PT_PARAM_NARROWED, 0,                            \
      "0: every gear is a control; k >= 1: gear k only (up to the gearbox's count); -1: per stage and "        \
      "split the gear with the least equivalent fuel fuel + s_gear P_b dt / LHV (preselected in the "          \
      "precomputation)")                                                                                       \
    X(PT_DPM_GEAR_EQUIVALENCE, 12, "gear_equivalence", "", 0, 1e6, 0, 2.5, "s_gear of PT_DPM_GEAR = -1")       \
    X(PT_DPM_THREADS, 13, "threads", "", 1, 64, PT_PARAM_INTEGER, 1,                                           \
      "threads for the precomputation and the solve; results are bit-identical for every count")               \
    X(PT_DPM_INFEASIBLE_HANDLING, 15, "infeasible_handling", "", 0, 2, PT_PARAM_INTEGER, 0,                    \
      "a ::pt_dp_infeasible_handling; default PT_DP_BOUNDARY_LINE")                                            \
    X(PT_DPM_ECMS_TOLERANCE, 16, "ecms_tolerance", "", 0, 1, PT_PARAM_LO_OPEN, 0.002,                          \
      "ECMS: |SOC_N - target| accepted as charge-sustaining")                                                  \
    X(PT_DPM_ECMS_S_MAX, 17, "ecms_s_max", "", 0, 1e6, PT_PARAM_LO_OPEN, 20,                                   \
      "ECMS: the largest equivalence factor searched")                                                         \
    X(PT_DPM_ECMS_FEEDBACK, 18, "ecms_feedback", "1", 0, 1e6, 0, 0,                                            \
      "ECMS: SOC feedback kp, s_k = s + kp (target - SOC_k) (adaptive ECMS; smooths SOC_N(s) on cycles "       \
      "with long cruises)")                                                                                    \
    X(PT_DPM_START_FUEL_G, 19, "start_fuel_g", "g", 0, 1e6, PT_PARAM_NAN_OK, PT_PARAM_AUTO,                    \
      "fuel of one engine start; > 0 prices starts in the DP (engine state as a discrete state); default "     \
      "the powertrain's engine_start_fuel_g")                                                                  \
    X(PT_DPM_SHIFT_COST_G, 20, "shift_cost_g", "g", 0, 1e6, 0, 0,                                              \
      "equivalent fuel of one gear change; > 0 prices shifts in the DP (the gear as a discrete state; "        \
      "with PT_DPM_GEAR 0 or -1, on the planetary architecture 0 only, else PT_E_UNSUPPORTED)")                \
    X(PT_DPM_ENGINE_INITIAL, 21, "engine_initial", "", 0, 1, PT_PARAM_INTEGER, 0,                              \
      "engine state before the first step, 0 off (the first start counts) or 1 on. The initial gear is 1 "     \
      "(PT_DPM_GEAR when fixed)")                                                                              \
    X(PT_DPM_MEMORY_LIMIT, 22, "memory_limit", "B", 0, 1e15, PT_PARAM_INTEGER, 1073741824,                     \
      "bytes the problem may hold (PT_DPM_FIG_MEMORY_BYTES), 0: no limit; default 2^30 (1 GiB): stage tables " \
      "beyond it are refused (PT_E_LIMIT), the solver keeps its cost-to-go at checkpoints within what "        \
      "remains (PT_DP_MEMORY_LIMIT: the same results)")                                                        \
    X(PT_DPM_SOC_CORRECTION_EFF, 23, "soc_correction_eff", "", 0, 1, PT_PARAM_LO_OPEN | PT_PARAM_NAN_OK,       \
      PT_PARAM_AUTO,                                                                                           \
      "eta of the SOC correction (PT_DPM_FIG_FUEL_CORRECTED_G); default the run's mean engine efficiency "     \
      "(shaft work / fuel energy), 0.3 if the engine did no work")

/** Parameters (PT_DPMODEL_PARAM_LIST). @since 0.1 */
typedef enum pt_dpmodel_param {
#define PT_DPMODEL_PARAM_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_DPMODEL_PARAM_LIST(PT_DPMODEL_PARAM_ENUM_)
#undef PT_DPMODEL_PARAM_ENUM_
    /** reserved (was a test switch between the built-in and the callback model route, now internal);
     *  refused with PT_E_INVALID_ARG */
    PT_DPM_RESERVED_14 = 14
} pt_dpmodel_param;

/**
 * Scalar results of the last run (DP or ECMS), pt_dpmodel_figure():
 * X(ENUM, value, "name", "unit", "doc").
 * @since 0.1
 */
#define PT_DPMODEL_FIGURE_LIST(X)                                                                                      \
    X(PT_DPM_FIG_FUEL_G, 0, "fuel_g", "g", "fuel of the trajectory, with its engine starts' fuel")                     \
    X(PT_DPM_FIG_FUEL_KG, 1, "fuel_kg", "kg", "the same in kg")                                                        \
    X(PT_DPM_FIG_SOC_FINAL, 2, "soc_final", "", "SOC_N of the trajectory")                                             \
    X(PT_DPM_FIG_SOLVE_TIME_S, 3, "solve_time_s", "s", "wall time of the run (precomputation excluded)")               \
    X(PT_DPM_FIG_PRECOMPUTE_TIME_S, 4, "precompute_time_s", "s", "wall time of the stage tables (0 if reused)")        \
    X(PT_DPM_FIG_MEMORY_BYTES, 5, "memory_bytes", "B", "bytes held: stage tables, node constants, solver, results")    \
    X(PT_DPM_FIG_BACKWARD_COST, 6, "backward_cost_g", "g",                                                             \
      "DP: the backward cost-to-go at SOC_0: fuel, priced starts and shifts (NaN for ECMS)")                           \
    X(PT_DPM_FIG_STAGES, 7, "stages", "", "stages (cycle steps)")                                                      \
    X(PT_DPM_FIG_CONTROLS, 8, "controls", "", "controls per stage (splits x gears)")                                   \
    X(PT_DPM_FIG_ACTIVE_CONTROLS, 9, "active_controls", "", "mean number per stage of controls feasible somewhere")    \
    X(PT_DPM_FIG_EQUIVALENCE_FACTOR, 10, "equivalence_factor", "", "ECMS: the equivalence factor s used (NaN for DP)") \
    X(PT_DPM_FIG_ECMS_ITERATIONS, 11, "ecms_runs", "", "ECMS: runs of the shooting (0 for DP)")                        \
    X(PT_DPM_FIG_SOC_INITIAL_USED, 12, "soc_initial", "", "SOC_0 of the run")                                          \
    X(PT_DPM_FIG_DISTANCE_M, 13, "distance_m", "m", "cycle distance")                                                  \
    X(PT_DPM_FIG_THREADS_USED, 14, "threads_used", "", "worker threads the solve used")                                \
    X(PT_DPM_FIG_ENGINE_STARTS, 15, "engine_starts", "", "engine starts (off -> on) of the trajectory")                \
    X(PT_DPM_FIG_GEAR_SHIFTS, 16, "gear_shifts", "", "gear changes of the trajectory")                                 \
    X(PT_DPM_FIG_START_FUEL_USED_G, 17, "start_fuel_g", "g", "fuel of one start counted in PT_DPM_FIG_FUEL_G")         \
    X(PT_DPM_FIG_MODES, 18, "dp_modes", "", "discrete states of the DP: 1 none, 2 engine state, gears, or both")       \
    X(PT_DPM_FIG_FUEL_CORRECTED_G, 19, "fuel_corrected_g", "g",                                                        \
      "fuel corrected to SOC_N = SOC_0: PT_DPM_FIG_FUEL_G - dE / (eta LHV) with dE = "                                 \
      "PT_DPM_FIG_BATTERY_STORED_CHANGE_J and eta = PT_DPM_FIG_CORRECTION_EFFICIENCY (the backward cycle "             \
      "simulation's fuel_corrected_g convention); = PT_DPM_FIG_FUEL_G without an engine")                              \
    X(PT_DPM_FIG_BATTERY_STORED_CHANGE_J, 20, "battery_stored_change_j", "J",                                          \
      "dE = E_oc(SOC_N) - E_oc(SOC_0): the change of the energy stored in the battery (3600 Q times the "              \
      "integral of Voc over SOC)")                                                                                     \
    X(PT_DPM_FIG_CORRECTION_EFFICIENCY, 21, "soc_correction_efficiency", "",                                           \
      "eta of the correction: PT_DPM_SOC_CORRECTION_EFF, or the run's mean engine efficiency (NaN without "            \
      "an engine)")

/** Scalar results (PT_DPMODEL_FIGURE_LIST). @since 0.1 */
typedef enum pt_dpmodel_figure_id {
#define PT_DPMODEL_FIGURE_ENUM_(e, v, name, unit, doc) e = v,
    PT_DPMODEL_FIGURE_LIST(PT_DPMODEL_FIGURE_ENUM_)
#undef PT_DPMODEL_FIGURE_ENUM_
    PT_DPM_FIG_COUNT = 22
} pt_dpmodel_figure_id;

/*
 * Deprecated since 0.1: the figure names before they got their kind
 * (PT_DPM_FIG_, beside the PT_DPM_ parameters and PT_DPM_SERIES_ series);
 * they stay so existing code compiles.
 */
#define PT_DPM_FUEL_G PT_DPM_FIG_FUEL_G
#define PT_DPM_FUEL_KG PT_DPM_FIG_FUEL_KG
#define PT_DPM_SOC_FINAL PT_DPM_FIG_SOC_FINAL
#define PT_DPM_SOLVE_TIME_S PT_DPM_FIG_SOLVE_TIME_S
#define PT_DPM_PRECOMPUTE_TIME_S PT_DPM_FIG_PRECOMPUTE_TIME_S
#define PT_DPM_MEMORY_BYTES PT_DPM_FIG_MEMORY_BYTES
#define PT_DPM_BACKWARD_COST PT_DPM_FIG_BACKWARD_COST
#define PT_DPM_STAGES PT_DPM_FIG_STAGES
#define PT_DPM_CONTROLS PT_DPM_FIG_CONTROLS
#define PT_DPM_ACTIVE_CONTROLS PT_DPM_FIG_ACTIVE_CONTROLS
#define PT_DPM_EQUIVALENCE_FACTOR PT_DPM_FIG_EQUIVALENCE_FACTOR
#define PT_DPM_ECMS_ITERATIONS PT_DPM_FIG_ECMS_ITERATIONS
#define PT_DPM_SOC_INITIAL_USED PT_DPM_FIG_SOC_INITIAL_USED
#define PT_DPM_DISTANCE_M PT_DPM_FIG_DISTANCE_M
#define PT_DPM_THREADS_USED PT_DPM_FIG_THREADS_USED
#define PT_DPM_ENGINE_STARTS PT_DPM_FIG_ENGINE_STARTS
#define PT_DPM_GEAR_SHIFTS PT_DPM_FIG_GEAR_SHIFTS
#define PT_DPM_START_FUEL_USED_G PT_DPM_FIG_START_FUEL_USED_G
#define PT_DPM_MODES PT_DPM_FIG_MODES
#define PT_DPM_FUEL_CORRECTED_G PT_DPM_FIG_FUEL_CORRECTED_G
#define PT_DPM_BATTERY_STORED_CHANGE_J PT_DPM_FIG_BATTERY_STORED_CHANGE_J
#define PT_DPM_CORRECTION_EFFICIENCY PT_DPM_FIG_CORRECTION_EFFICIENCY
#define PT_DPM_FIGURE_COUNT PT_DPM_FIG_COUNT

/**
 * Series of the last run, pt_dpmodel_series(): SOC has stages+1 values,
 * every other one value per stage. PT_DPM_SERIES_OP + c is operating-point
 * channel c (a ::pt_op_channel) of the trajectory, re-evaluated with the
 * powertrain model at each step's control.
 * @since 0.1
 */
#define PT_DPMODEL_SERIES_LIST(X)                                                                              \
    X(PT_DPM_SERIES_SOC, 0, "soc", "", "SOC at the start of each step, and SOC_N")                             \
    X(PT_DPM_SERIES_SPLIT, 1, "split", "", "control u of each step")                                           \
    X(PT_DPM_SERIES_GEAR, 2, "gear", "", "gear of each step (1-based)")                                        \
    X(PT_DPM_SERIES_FUEL_G, 3, "step_fuel_g", "g", "fuel of each step (with a start's fuel in its step)")      \
    X(PT_DPM_SERIES_BATTERY_CURRENT, 4, "battery_current_a", "A", "+ discharge (eq. 11 at the step's SOC)")    \
    X(PT_DPM_SERIES_CONTROL_INDEX, 5, "control_index", "", "index of the control (split + splits*gear_index)") \
    X(PT_DPM_SERIES_OP, 16, "op", "", "+ a ::pt_op_channel (PT_OP_CHANNEL_COUNT of them): that channel")

/** Series of the last run (PT_DPMODEL_SERIES_LIST). @since 0.1 */
typedef enum pt_dpmodel_series_id {
#define PT_DPMODEL_SERIES_ENUM_(e, v, name, unit, doc) e = v,
    PT_DPMODEL_SERIES_LIST(PT_DPMODEL_SERIES_ENUM_)
#undef PT_DPMODEL_SERIES_ENUM_
} pt_dpmodel_series_id;

/**
 * New problem for a powertrain on a cycle (both borrowed).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_UNSUPPORTED for a
 *         powertrain without a battery (conventional) or a cycle whose time
 *         step is not positive; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_new(pt_dpmodel **out, const pt_powertrain *powertrain, const pt_cycle *cycle);

/** Free; NULL is accepted. @since 0.1 */
PT_API void pt_dpmodel_free(pt_dpmodel *model);

/**
 * Set a parameter (NaN restores the default of the SOC and window ones).
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown parameter;
 *         PT_E_RANGE for a value out of its range (the message names the
 *         parameter and the range).
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_set_param(pt_dpmodel *model, pt_dpmodel_param param, double value);

/** The value in force (defaults resolved). @return PT_OK; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_dpmodel_get_param(double *out_value, const pt_dpmodel *model, pt_dpmodel_param param);

/** Progress of the backward pass (done stages, total); non-zero cancels. NULL removes it. @since 0.1 */
PT_API pt_status pt_dpmodel_set_progress(pt_dpmodel *model, pt_progress_fn progress, void *user_data);

/**
 * DP: precompute the stage tables (when the control grid changed), solve,
 * re-evaluate the optimal trajectory's operating points.
 * @return PT_OK; PT_E_RANGE for inconsistent parameters (bounds crossed
 *         or beyond the battery's window, SOC_0 outside the bounds, a final
 *         window that does not meet them (one partly outside is cut to
 *         them), a fixed gear the gearbox lacks); PT_E_INFEASIBLE when no control sequence meets the
 *         constraints (pt_dpmodel_infeasibility() and the message name the
 *         stage and the reason, a ::pt_op_reason); PT_E_CANCELLED; PT_E_NOMEM;
 *         PT_E_STATE while the model is being solved (see the file
 *         comment: the same for every changing call).
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_solve(pt_dpmodel *model);

/**
 * ECMS on the same controls and stage tables: at every step the control
 * minimising fuel + s P_b dt / LHV among those feasible at the SOC (battery
 * limits, next SOC within the bounds). With `s` NaN, s is found by
 * bisection in [0, PT_DPM_ECMS_S_MAX] so that |SOC_N - target| <=
 * PT_DPM_ECMS_TOLERANCE, target the middle of the final window; a finite
 * s >= 0 is used as given.
 * @param[out] out_s  the equivalence factor used (may be NULL)
 * @return PT_OK; PT_E_RANGE for a bad s or parameters; PT_E_INFEASIBLE
 *         when a step has no feasible control (stage and reason as for DP)
 *         or no s in the range sustains the charge (the message gives the
 *         closest SOC_N, or the jump of SOC_N(s) across the window and the s
 *         where it happens); PT_E_CANCELLED (the progress callback, per run);
 *         PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_ecms(double *out_s, pt_dpmodel *model, double s);

/** A scalar result of the last successful run. @return PT_OK; PT_E_STATE before one; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_dpmodel_figure(double *out_value, const pt_dpmodel *model, pt_dpmodel_figure_id which);

/**
 * A series of the last successful run into buf (cap values).
 * @return PT_OK; PT_E_STATE before a run; PT_E_INVALID_ARG for an unknown
 *         series; PT_E_BUFFER_TOO_SMALL with *needed set.
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_series(double *buf, size_t cap, size_t *needed, const pt_dpmodel *model,
                                   int32_t which);

/**
 * Where the last failed run lost feasibility: the stage and a ::pt_op_reason
 * (0 when every state of the stage was reachable but SOC_0 lies outside the
 * reachable set).
 * @return PT_OK; PT_E_STATE if the last run did not fail as infeasible.
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dpmodel *model);

/**
 * The problem's model as a public DP callback (what the tests' callback
 * route solves, to compare with the built-in route): controls are (u, gear, index) triples, component-major; the
 * stage tables must exist (after pt_dpmodel_solve() or
 * pt_dpmodel_precompute()). user_data is the pt_dpmodel; it is thread-safe.
 * @since 0.1
 */
PT_API int32_t pt_dpmodel_callback(double *x_next, double *cost, int32_t *infeasible, int32_t stage,
                                   const double *x, const double *u, size_t n, void *user_data);

/**
 * Build the stage tables now (pt_dpmodel_solve() does it when needed) and
 * give the control set of the callback route: 3 * controls values (u, gear
 * (0 when preselected per stage), index), component-major, into buf
 * (buf NULL with cap 0: only build the tables and set *needed).
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed; as pt_dpmodel_solve()
 *         for parameters; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dpmodel_precompute(double *buf, size_t cap, size_t *needed, pt_dpmodel *model);

PT_END_DECLS

#endif /* POWERTRAIN_DPMODEL_H */
