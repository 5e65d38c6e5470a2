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
 * corrected for the change of stored battery energy (PT_DPM_FUEL_CORRECTED_G,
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

/** Parameters, set with pt_dpmodel_set_param(). @since 0.1 */
typedef enum pt_dpmodel_param {
    PT_DPM_SOC_POINTS = 1,      /**< SOC grid nodes, integer in [2, 100000]; default 61 */
    PT_DPM_SOC_MIN = 2,         /**< lower SOC bound in [0, 1], not below the battery's soc_min; default that */
    PT_DPM_SOC_MAX = 3,         /**< upper SOC bound in [0, 1], not above the battery's soc_max; default that */
    PT_DPM_SOC_INITIAL = 4,     /**< SOC_0; default the middle of the bounds */
    PT_DPM_FINAL_MIN = 5,       /**< final window, lower; default (NaN) SOC_0, without an engine the SOC min */
    PT_DPM_FINAL_MAX = 6,       /**< final window, upper; default (NaN) SOC_0, without an engine the SOC max */
    PT_DPM_FINAL_TOLERANCE = 7, /**< half-width added to an equality window (min == max, as the default
                                     SOC_N = SOC_0), SOC units, in [0, 1]; default (NaN) 0.001 whatever the
                                     grid (the boundary lines meet windows narrower than a grid step
                                     exactly); with PT_DP_INFINITY or PT_DP_PENALTY handling at least half a
                                     grid step (those need a node inside the window) */
    PT_DPM_SPLIT_POINTS = 8,    /**< control grid nodes, integer in [1, 10001]; default 21 */
    PT_DPM_SPLIT_MIN = 9,       /**< lowest control; default -1 (parallel: engine charging), 0 (series) */
    PT_DPM_SPLIT_MAX = 10,      /**< highest control; default 1 (parallel: electric; series: rated power) */
    PT_DPM_GEAR = 11,           /**< 0: every gear is a control (default); k >= 1: gear k only;
                                     -1: per stage and split the gear with the least equivalent fuel
                                     fuel + s_gear P_b dt / LHV (preselected in the precomputation) */
    PT_DPM_GEAR_EQUIVALENCE = 12, /**< s_gear of PT_DPM_GEAR = -1, >= 0; default 2.5 */
    PT_DPM_THREADS = 13,        /**< threads for the precomputation and the solve, [1, 64]; default 1;
                                     results are bit-identical for every count */
    PT_DPM_RESERVED_14 = 14,    /**< reserved (was a test switch between the built-in and the callback
                                     model route, now internal); refused with PT_E_INVALID_ARG */
    PT_DPM_INFEASIBLE_HANDLING = 15, /**< a ::pt_dp_infeasible_handling; default PT_DP_BOUNDARY_LINE */
    PT_DPM_ECMS_TOLERANCE = 16, /**< ECMS: |SOC_N - target| accepted as charge-sustaining, > 0; default 0.002 */
    PT_DPM_ECMS_S_MAX = 17,     /**< ECMS: the largest equivalence factor searched, > 0; default 20 */
    PT_DPM_ECMS_FEEDBACK = 18,  /**< ECMS: SOC feedback kp >= 0, s_k = s + kp (target - SOC_k) (adaptive
                                     ECMS; smooths SOC_N(s) on cycles with long cruises); default 0 */
    PT_DPM_START_FUEL_G = 19,   /**< fuel of one engine start, g, >= 0; > 0 prices starts in the DP (engine
                                     state as a discrete state); default (NaN) the powertrain's
                                     engine_start_fuel_g */
    PT_DPM_SHIFT_COST_G = 20,   /**< equivalent fuel of one gear change, g, >= 0; > 0 prices shifts in the DP
                                     (the gear as a discrete state; with PT_DPM_GEAR 0 or -1, on the
                                     planetary architecture 0 only, else PT_E_UNSUPPORTED); default 0 */
    PT_DPM_ENGINE_INITIAL = 21, /**< engine state before the first step, 0 off (the first start counts) or 1
                                     on; default 0. The initial gear is 1 (PT_DPM_GEAR when fixed) */
    PT_DPM_MEMORY_LIMIT = 22,   /**< bytes the problem may hold (PT_DPM_MEMORY_BYTES), integer >= 0, 0: no
                                     limit; default 2^30 (1 GiB): stage tables beyond it are refused
                                     (PT_E_LIMIT), the solver keeps its cost-to-go at checkpoints within
                                     what remains (PT_DP_MEMORY_LIMIT: the same results) */
    PT_DPM_SOC_CORRECTION_EFF = 23, /**< eta of the SOC correction (PT_DPM_FUEL_CORRECTED_G), in (0, 1];
                                     default (NaN) the run's mean engine efficiency (shaft work / fuel
                                     energy), 0.3 if the engine did no work */
    PT_DPM_GRID = 24            /**< the DP's SOC grid, a ::pt_dp_grid (PT_DP_GRID); default PT_DP_GRID_FIXED */
} pt_dpmodel_param;

/** Scalar results of the last run (DP or ECMS), pt_dpmodel_figure(). @since 0.1 */
typedef enum pt_dpmodel_figure_id {
    PT_DPM_FUEL_G = 0,            /**< fuel of the trajectory, g, with its engine starts' fuel */
    PT_DPM_FUEL_KG = 1,           /**< the same in kg */
    PT_DPM_SOC_FINAL = 2,         /**< SOC_N of the trajectory */
    PT_DPM_SOLVE_TIME_S = 3,      /**< wall time of the run (precomputation excluded), s */
    PT_DPM_PRECOMPUTE_TIME_S = 4, /**< wall time of the stage tables, s (0 if they were reused) */
    PT_DPM_MEMORY_BYTES = 5,      /**< bytes held: stage tables, node constants, solver, results */
    PT_DPM_BACKWARD_COST = 6,     /**< DP: the backward cost-to-go at SOC_0, g: fuel, priced starts and
                                       shifts (NaN for ECMS) */
    PT_DPM_STAGES = 7,            /**< stages (cycle steps) */
    PT_DPM_CONTROLS = 8,          /**< controls per stage (splits x gears) */
    PT_DPM_ACTIVE_CONTROLS = 9,   /**< mean number per stage of controls feasible somewhere */
    PT_DPM_EQUIVALENCE_FACTOR = 10, /**< ECMS: the equivalence factor s used (NaN for DP) */
    PT_DPM_ECMS_ITERATIONS = 11,  /**< ECMS: runs of the shooting (0 for DP) */
    PT_DPM_SOC_INITIAL_USED = 12, /**< SOC_0 of the run */
    PT_DPM_DISTANCE_M = 13,       /**< cycle distance, m */
    PT_DPM_THREADS_USED = 14,     /**< worker threads the solve used */
    PT_DPM_ENGINE_STARTS = 15,    /**< engine starts (off -> on) of the trajectory */
    PT_DPM_GEAR_SHIFTS = 16,      /**< gear changes of the trajectory */
    PT_DPM_START_FUEL_USED_G = 17,/**< fuel of one start counted in PT_DPM_FUEL_G, g */
    PT_DPM_MODES = 18,            /**< discrete states of the DP: 1 none, 2 engine state, gears, or both */
    PT_DPM_FUEL_CORRECTED_G = 19, /**< fuel corrected to SOC_N = SOC_0, g: PT_DPM_FUEL_G - dE / (eta LHV) with
                                       dE = PT_DPM_BATTERY_STORED_CHANGE_J and eta =
                                       PT_DPM_CORRECTION_EFFICIENCY (the backward cycle simulation's
                                       fuel_corrected_g convention); = PT_DPM_FUEL_G without an engine */
    PT_DPM_BATTERY_STORED_CHANGE_J = 20, /**< dE = E_oc(SOC_N) - E_oc(SOC_0), J: the change of the energy
                                       stored in the battery (3600 Q times the integral of Voc over SOC) */
    PT_DPM_CORRECTION_EFFICIENCY = 21, /**< eta of the correction: PT_DPM_SOC_CORRECTION_EFF, or the run's mean
                                       engine efficiency (NaN without an engine) */
    PT_DPM_FIGURE_COUNT = 22
} pt_dpmodel_figure_id;

/**
 * Series of the last run, pt_dpmodel_series(): SOC has stages+1 values,
 * every other one value per stage. PT_DPM_SERIES_OP + c is operating-point
 * channel c (a ::pt_op_channel) of the trajectory, re-evaluated with the
 * powertrain model at each step's control.
 * @since 0.1
 */
typedef enum pt_dpmodel_series_id {
    PT_DPM_SERIES_SOC = 0,             /**< SOC at the start of each step, and SOC_N */
    PT_DPM_SERIES_SPLIT = 1,           /**< control u of each step */
    PT_DPM_SERIES_GEAR = 2,            /**< gear of each step (1-based) */
    PT_DPM_SERIES_FUEL_G = 3,          /**< fuel of each step, g (with a start's fuel in its step) */
    PT_DPM_SERIES_BATTERY_CURRENT = 4, /**< A, + discharge (eq. 11 at the step's SOC) */
    PT_DPM_SERIES_CONTROL_INDEX = 5,   /**< index of the control (split + splits*gear_index) */
    PT_DPM_SERIES_OP = 16              /**< + a ::pt_op_channel (PT_OP_CHANNEL_COUNT of them) */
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
