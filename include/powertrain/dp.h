/**
 * @file powertrain/dp.h
 * @brief Dynamic programming over a one-dimensional continuous state with a
 *        final-state constraint (the optimal energy management of paper 002,
 *        eq. 14-17), for any model given as a vectorised callback.
 *
 * The problem: minimise J = sum_k g_k(x_k, u_k) over stages k = 0..N-1 with
 * x_{k+1} = f_k(x_k, u_k), x_0 given, x_N in [final_min, final_max], and
 * x_k in [state_min, state_max]. The state is discretised on a uniform grid
 * of `state_points` nodes; the controls are a fixed set of `controls`
 * vectors of `control_dims` components (a torque-split grid, a gear, ...).
 * The cost-to-go is interpolated linearly between nodes. Infeasible states
 * next to the constraint are handled by the boundary-line method
 * (Sundström, Ambühl, Guzzella 2010), so no infeasibility penalty leaks into
 * feasible costs on coarse grids; the plain methods are available for
 * comparison (::PT_DP_INFEASIBLE_HANDLING).
 *
 * Optionally a discrete state d (a "mode": engine off/on to price engine
 * starts, the engaged gear to price shifts) rides along: each control leads
 * to a mode (per stage, pt_dp_set_modes()), moving from mode d to mode e
 * adds a finite cost T(d, e), and the cost-to-go is kept per mode:
 * J_k(d, x) = min_u g_k(x, u) + T(d, e(u)) + J_{k+1}(e(u), f_k(x, u)).
 * The model itself does not see the mode. As every move has a finite cost,
 * the set of states from which the final window is reachable does not
 * depend on the mode, so one pair of boundary lines per stage serves all
 * modes (each mode has its own cost on the lines).
 *
 * The forward pass starts at x_0 and at each stage re-minimises over all
 * controls with the stored cost-to-go of the next stage (a one-step
 * look-ahead with the real model), so the trajectory is the model's own, and
 * the difference between its cost and the backward value at x_0 is reported.
 *
 * Use: pt_dp_new(), set parameters and controls, pt_dp_set_model() (or
 * the faster pt_dp_set_callbacks(); docs/dp.md), pt_dp_solve(), then read
 * results (and pt_dp_policy(), pt_dp_forward_from()). A pt_dp is used by one thread at a time.
 *
 * Callbacks (the model, the progress): while pt_dp_solve() runs, every call
 * that would change the handle or read its results (pt_dp_set_*(),
 * pt_dp_solve(), the result queries), whether made from one of its own
 * callbacks or from another thread, returns PT_E_STATE and changes nothing.
 * A callback may call pt_dp_get_param(), pt_dp_param_bounds(), any function
 * on other handles, and return non-zero to cancel; it must not call
 * pt_dp_free() on the handle being solved.
 */
#ifndef POWERTRAIN_DP_H
#define POWERTRAIN_DP_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque solver. @since 0.1 */
typedef struct pt_dp pt_dp;

/**
 * The model, vectorised as in DPM: evaluate n (state, control) pairs of stage
 * `stage` and fill the next state, the stage cost and an infeasibility code.
 * @param[out] x_next      n next states
 * @param[out] cost        n stage costs (finite where feasible)
 * @param[out] infeasible  n codes: 0 feasible, > 0 a reason of the model's
 *                         own numbering (reported by pt_dp_infeasibility())
 * @param[in]  stage       0..stages-1
 * @param[in]  x           n states
 * @param[in]  u           control components, component-major: component c
 *                         of pair i is u[c*n + i]
 * @param[in]  n           number of pairs
 * @return 0 to go on, non-zero to cancel the solve (PT_E_CANCELLED).
 * Outputs the callback leaves NaN or infinite count as infeasible. The
 * solver sets `infeasible` to 0 before every call, so the model need only
 * write the codes of infeasible pairs; x_next and cost of such pairs are not
 * read.
 *
 * Call layout (the same in every version 0.1): the backward pass calls the
 * model once per stage and worker with n = (nodes of the worker's block) x
 * controls pairs, control-major: pair j*nb + i is control j at grid node
 * i0 + i (nb nodes from i0; one worker: all nodes). The boundary-line
 * search steps the low and the high line's root searches together: while
 * both search, one call per step with their two trial states (the same
 * layout with nb = 2: pair 2j + s is control j at the low (s = 0) or the
 * high line's (s = 1) state); then, at each line's end and per stage of
 * the forward pass, one state and every control (n = controls, pair j is
 * control j). Only the backward calls run on several threads at once, and
 * only under PT_DP_MODEL_THREAD_SAFE = 1.
 * pt_dp_set_callbacks() is the faster interface.
 * @since 0.1
 */
typedef int32_t (*pt_dp_model_fn)(double *x_next, double *cost, int32_t *infeasible, int32_t stage,
                                  const double *x, const double *u, size_t n, void *user_data);

/**
 * The fast model interface (pt_dp_set_callbacks()), for models whose
 * mechanical part depends on (stage, control) only, as a parallel hybrid's.
 * Three calls, each with indices, none with per-pair input copies:
 *
 * 1. stage (optional): whenever the solver moves to another stage, before
 *    any other call there (once per stage of the backward pass, which
 *    includes its boundary-line search; again per stage of the forward pass
 *    but for stage 0, which follows the backward pass's stage 0; per
 *    recomputed stage of the checkpoint mode; per pt_dp_policy() call), on
 *    the thread that called the solve, never while another callback runs.
 *    `feasible[j]` comes in as 1 for every control j; set it to 0 for a
 *    control that is infeasible at every state of this stage: it is then
 *    never evaluated at this stage (the same result, less work). If the
 *    stage cost of every control does not depend on the state, write it to
 *    `cost[j]` and set `*cost_fixed` to 1 (it comes in as 0): the other
 *    calls then get cost == NULL and the solver uses cost[j]. Return
 *    non-zero to cancel.
 *
 * 2. run: a run of states for one control `control` (its control_dims
 *    components at u[0..control_dims)). x[0..n) are the states; node0 >= 0
 *    tells that x[i] is exactly grid node node0 + i (so per-node constants
 *    may be used), node0 == -1 arbitrary states. Fill x_next[0..n),
 *    cost[0..n) (unless NULL) and set infeasible[i] (zeroed before the
 *    call) to a code > 0 for an infeasible pair; a non-finite x_next or
 *    cost counts as infeasible too. The backward pass calls run, per stage
 *    and worker block of nodes, in sub-blocks of at most
 *    max(4, (4096 / m) rounded down to a multiple of 4) consecutive nodes
 *    (m: the feasible controls of the stage), and per sub-block once per
 *    feasible control in ascending order; with PT_DP_MODEL_THREAD_SAFE = 1
 *    and several workers (pt_dp_workers_used()) run is called from several
 *    threads at once, on disjoint nodes. When a stage turns out infeasible,
 *    run is called once more per feasible control over the whole grid
 *    (node0 = 0, n = states, one thread) to find the most frequent code.
 *
 * 3. points (optional): n pairs (x[i], control[i]) with the controls
 *    ascending, on the solving thread only; outputs as run. The
 *    boundary-line search steps both lines' root searches together: while
 *    both search, one call per step with n = 2m pairs, pair 2a + s the
 *    a-th feasible control at the low (s = 0) or the high line's (s = 1)
 *    trial state; then one state times the feasible controls per step, as
 *    at each line's end and per stage of the forward pass. Without points
 *    the solver calls run once per control with node0 == -1.
 *
 * Worked example (the parallel hybrid of tests/benchmarks/bench_dp.c): the
 * stage call sets feasible[j] from the torque limits at that stage's speed
 * and demand and writes the fuel of split j to cost[j] (cost_fixed = 1);
 * run computes the Rint battery step of the one battery power P_j over the
 * nodes: I = (Voc_i - sqrt(Voc_i^2 - 4 R_i P_j)) / (2 R_i),
 * x_next = x_i - I dt / Q with Voc_i, R_i tabulated per node when
 * node0 >= 0:
 *
 *     int32_t run(double *xn, double *cost, int32_t *inf, int32_t k,
 *                 int32_t j, const double *u, const double *x,
 *                 int32_t node0, int32_t n, void *ud) {
 *         const hev *h = ud; double p = h->p_batt[k][j];
 *         for (int32_t i = 0; i < n; ++i) {
 *             cell c = node0 >= 0 ? h->node[node0 + i] : cell_at(x[i]);
 *             xn[i] = battery_step(&c, x[i], p);  // NaN beyond the limits
 *         }
 *         return 0;
 *     }
 *
 * @since 0.1
 */
typedef int32_t (*pt_dp_stage_fn)(int32_t *feasible, double *cost, int32_t *cost_fixed, int32_t stage,
                                  int32_t controls, void *user_data);

/** The fast interface's run call: see ::pt_dp_stage_fn. @since 0.1 */
typedef int32_t (*pt_dp_run_fn)(double *x_next, double *cost, int32_t *infeasible, int32_t stage, int32_t control,
                                const double *u, const double *x, int32_t node0, int32_t n, void *user_data);

/** The fast interface's points call: see ::pt_dp_stage_fn. @since 0.1 */
typedef int32_t (*pt_dp_points_fn)(double *x_next, double *cost, int32_t *infeasible, int32_t stage,
                                   const int32_t *control, const double *x, int32_t n, void *user_data);

/**
 * Progress: called after each stage of the backward pass with the number of
 * stages done and the total; non-zero cancels (PT_E_CANCELLED). What it may
 * call: see the file comment.
 * @since 0.1
 */
typedef int32_t (*pt_progress_fn)(int32_t done, int32_t total, void *user_data);

/** How infeasible states enter the cost-to-go interpolation. X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_DP_HANDLING_LIST(X)                                                                      \
    X(PT_DP_BOUNDARY_LINE, 0, "boundary_line", "",                                                  \
      "boundary lines of the reachable set (default, converged on coarse grids)")                   \
    X(PT_DP_INFINITY, 1, "infinity", "",                                                            \
      "+inf nodes with plain linear interpolation (feasible set shrinks)")                          \
    X(PT_DP_PENALTY, 2, "penalty", "",                                                              \
      "a finite penalty interpolated like a cost (DPM's plain mode; leaks)")

/** The enum of PT_DP_HANDLING_LIST. @since 0.1 */
typedef enum pt_dp_infeasible_handling {
#define PT_DP_HANDLING_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_DP_HANDLING_LIST(PT_DP_HANDLING_LIST_ENUM_)
#undef PT_DP_HANDLING_LIST_ENUM_
} pt_dp_infeasible_handling;

/**
 * Solver parameters, set one at a time with pt_dp_set_param(): the one list
 * X(ENUM, value, "name", "unit", lo, hi, flags, default, "doc") behind the
 * enum and pt_param_describe(PT_FAMILY_DP_PARAM) (powertrain/param.h).
 * @since 0.1
 */
#define PT_DP_PARAM_LIST(X)                                                                                     \
    X(PT_DP_STATE_POINTS, 1, "state_points", "", 2, 100000, PT_PARAM_INTEGER, 61, "grid nodes")                 \
    X(PT_DP_STATE_MIN, 2, "state_min", "", -PT_PARAM_INF, PT_PARAM_INF, 0, 0, "lower state bound")              \
    X(PT_DP_STATE_MAX, 3, "state_max", "", -PT_PARAM_INF, PT_PARAM_INF, 0, 1, "upper state bound")              \
    X(PT_DP_STATE_INITIAL, 4, "state_initial", "", -PT_PARAM_INF, PT_PARAM_INF, 0, 0.5,                         \
      "x_0, within the bounds")                                                                                 \
    X(PT_DP_FINAL_MIN, 5, "final_min", "", -PT_PARAM_INF, PT_PARAM_INF, PT_PARAM_NAN_OK, PT_PARAM_AUTO,         \
      "final window, lower; default (NaN) the state min")                                                       \
    X(PT_DP_FINAL_MAX, 6, "final_max", "", -PT_PARAM_INF, PT_PARAM_INF, PT_PARAM_NAN_OK, PT_PARAM_AUTO,         \
      "final window, upper; default (NaN) the state max")                                                       \
    X(PT_DP_FINAL_TOLERANCE, 7, "final_tolerance", "", 0, PT_PARAM_INF, PT_PARAM_NAN_OK, PT_PARAM_AUTO,         \
      "half-width added to an equality window (min == max); default (NaN) half a grid step")                    \
    X(PT_DP_INFEASIBLE_HANDLING, 8, "infeasible_handling", "", 0, 2, PT_PARAM_INTEGER, 0,                       \
      "a ::pt_dp_infeasible_handling; default PT_DP_BOUNDARY_LINE")                                             \
    X(PT_DP_PENALTY_COST, 9, "penalty_cost", "", 0, PT_PARAM_INF, 0, 1e6,                                       \
      "cost of an infeasible node under PT_DP_PENALTY")                                                         \
    X(PT_DP_THREADS, 10, "threads", "", 1, 64, PT_PARAM_INTEGER, 1,                                             \
      "worker threads over the state grid; results are bit-identical")                                          \
    X(PT_DP_MODEL_THREAD_SAFE, 11, "model_thread_safe", "", 0, 1, PT_PARAM_INTEGER, 0,                          \
      "1 if the model may be called from several threads at once")                                              \
    X(PT_DP_MODE_INITIAL, 12, "mode_initial", "", -1, 63, PT_PARAM_INTEGER | PT_PARAM_NARROWED, 0,              \
      "mode at stage 0, below the mode count; -1: free (the cheapest)")                                         \
    X(PT_DP_MEMORY_LIMIT, 13, "memory_limit", "B", 0, 1e15, PT_PARAM_INTEGER, 1073741824,                       \
      "bytes the solver may hold (pt_dp_memory_bytes()), 0: no limit; default 2^30 (1 GiB). Beyond it the "     \
      "cost-to-go is kept only at checkpoints every ceil(sqrt(stages)) stages and the forward pass recomputes " \
      "the rows between them (the same results, one more backward pass of time); a problem that does not fit "  \
      "even so is refused")

/** Solver parameters (PT_DP_PARAM_LIST). @since 0.1 */
typedef enum pt_dp_param {
#define PT_DP_PARAM_ENUM_(e, v, name, unit, lo, hi, flags, def, doc) e = v,
    PT_DP_PARAM_LIST(PT_DP_PARAM_ENUM_)
#undef PT_DP_PARAM_ENUM_
} pt_dp_param;

/**
 * New solver for `stages` stages and `controls` control vectors of
 * `control_dims` components (all zero until pt_dp_set_controls()).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for stages < 1,
 *         controls < 1 or control_dims not in [1, 8]; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dp_new(pt_dp **out, int32_t stages, int32_t controls, int32_t control_dims);

/** Free a solver and its results; NULL is accepted. @since 0.1 */
PT_API void pt_dp_free(pt_dp *dp);

/**
 * Set a parameter. Integer parameters take an integral value.
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown parameter;
 *         PT_E_RANGE for a value outside pt_dp_param_bounds() (the message
 *         names the parameter and its bounds).
 * @since 0.1
 */
PT_API pt_status pt_dp_set_param(pt_dp *dp, pt_dp_param param, double value);

/** Current value of a parameter. @return PT_OK; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_dp_get_param(double *out_value, const pt_dp *dp, pt_dp_param param);

/** Bounds of a parameter (state and window values: -inf..inf). @return PT_OK; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_dp_param_bounds(double *out_min, double *out_max, pt_dp_param param);

/**
 * The control set: u[c*controls + j] is component c of control j (copied).
 * @param[in] n  controls*control_dims
 * @return PT_OK; PT_E_INVALID_ARG for NULL or a wrong n; PT_E_RANGE for a
 *         non-finite value.
 * @since 0.1
 */
PT_API pt_status pt_dp_set_controls(pt_dp *dp, const double *u, size_t n);

/**
 * The discrete state (see the file comment): `modes` modes; control j of
 * stage k leads to mode control_mode[k*controls + j], or control_mode[j] at
 * every stage when n_control_mode == controls; moving from mode d to mode e
 * costs transition_cost[d*modes + e] (finite, >= 0; 0 on the diagonal for
 * "no cost to stay"). modes == 1 removes the discrete state (the arrays may
 * then be NULL). Arrays are copied.
 * @param[in] n_control_mode     controls, or stages*controls
 * @param[in] n_transition_cost  modes*modes
 * @return PT_OK; PT_E_INVALID_ARG for NULL or a wrong array length;
 *         PT_E_RANGE for modes outside [1, 64], a control mode outside
 *         [0, modes) or a negative or non-finite cost (the message names
 *         the index); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dp_set_modes(pt_dp *dp, int32_t modes, const int32_t *control_mode, size_t n_control_mode,
                                 const double *transition_cost, size_t n_transition_cost);

/** The model callback and its user data. @return PT_OK; PT_E_INVALID_ARG for NULL. @since 0.1 */
PT_API pt_status pt_dp_set_model(pt_dp *dp, pt_dp_model_fn model, void *user_data);

/**
 * The model through the fast interface (see ::pt_dp_stage_fn): `run` is
 * required, `stage` and `points` may be NULL. Replaces a model set by
 * pt_dp_set_model() (and the reverse). The results are those of the same
 * model through pt_dp_set_model(), bit for bit.
 * @return PT_OK; PT_E_INVALID_ARG for NULL dp or run; PT_E_STATE while solving.
 * @since 0.1
 */
PT_API pt_status pt_dp_set_callbacks(pt_dp *dp, pt_dp_stage_fn stage, pt_dp_run_fn run, pt_dp_points_fn points,
                                     void *user_data);

/** A progress callback (NULL removes it). @return PT_OK; PT_E_INVALID_ARG. @since 0.1 */
PT_API pt_status pt_dp_set_progress(pt_dp *dp, pt_progress_fn progress, void *user_data);

/**
 * Solve: boundary lines, backward pass, forward pass.
 * @return PT_OK; PT_E_STATE without a model; PT_E_RANGE for inconsistent
 *         parameters (initial state outside the bounds, a final window
 *         that does not meet them (one partly outside is cut to them),
 *         final_min > final_max); PT_E_LIMIT when the problem does not fit
 *         in PT_DP_MEMORY_LIMIT even with checkpoints (the message gives
 *         the bytes needed); PT_E_INFEASIBLE when no control sequence
 *         from x_0 meets the constraints (pt_dp_infeasibility() names the
 *         stage and reason; the message too); PT_E_CANCELLED; PT_E_NOMEM;
 *         PT_E_STATE as well while the handle is being solved (from its
 *         own callback or another thread), which applies to every
 *         pt_dp_set_*() call too.
 * @since 0.1
 */
PT_API pt_status pt_dp_solve(pt_dp *dp);

/**
 * Results of the last successful solve.
 * @param[out] out_cost         total cost of the forward trajectory (stage
 *                              costs and mode transition costs)
 * @param[out] out_backward_cost the backward cost-to-go at x_0
 * Either may be NULL.
 * @return PT_OK; PT_E_STATE before a successful solve.
 * @since 0.1
 */
PT_API pt_status pt_dp_optimal_cost(double *out_cost, double *out_backward_cost, const pt_dp *dp);

/**
 * Trajectories into caller arrays: states (stages+1 values), control
 * indices (stages values, 0..controls-1) and stage costs (stages values,
 * each with the cost of the mode transition the control makes).
 * Any out pointer may be NULL. `cap` is the capacity of each array.
 * @return PT_OK; PT_E_STATE before a solve; PT_E_BUFFER_TOO_SMALL with
 *         *needed = stages+1 when cap is too small.
 * @since 0.1
 */
PT_API pt_status pt_dp_trajectory(double *out_state, int32_t *out_control, double *out_stage_cost, size_t cap,
                                  size_t *needed, const pt_dp *dp);

/**
 * Cost-to-go at stage k (0..stages) and state x, with the solver's
 * interpolation (inf where infeasible); with a discrete state the least
 * over the modes (pt_dp_cost_to_go_mode() gives one).
 * @return PT_OK; PT_E_STATE before a solve; PT_E_RANGE for k out of range;
 *         PT_E_LIMIT for a stage whose row was not kept (checkpoints under
 *         PT_DP_MEMORY_LIMIT: stage 0, every checkpoint and the last
 *         segment the forward pass recomputed are kept).
 * @since 0.1
 */
PT_API pt_status pt_dp_cost_to_go(double *out_value, const pt_dp *dp, int32_t stage, double x);

/**
 * Cost-to-go at stage k (0..stages), mode `mode` and state x.
 * @return PT_OK; PT_E_STATE before a solve; PT_E_RANGE for k or mode out of
 *         range or x not finite; PT_E_INVALID_ARG for NULL; PT_E_LIMIT as
 *         pt_dp_cost_to_go().
 * @since 0.1
 */
PT_API pt_status pt_dp_cost_to_go_mode(double *out_value, const pt_dp *dp, int32_t stage, int32_t mode, double x);

/**
 * The mode of the optimal trajectory at each stage (stages+1 values: the
 * initial mode, then the mode after each step's control; all 0 without a
 * discrete state).
 * @return as pt_dp_trajectory(); PT_E_INVALID_ARG for a NULL out_mode.
 * @since 0.1
 */
PT_API pt_status pt_dp_mode_trajectory(int32_t *out_mode, size_t cap, size_t *needed, const pt_dp *dp);

/**
 * The boundary lines: lowest and highest state at each stage (stages+1
 * values each) from which the final window can still be reached (the state
 * bounds where the line is not active). NULL outputs are skipped.
 * @return as pt_dp_trajectory().
 * @since 0.1
 */
PT_API pt_status pt_dp_boundary(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp);

/**
 * The boundary lines' costs-to-go in mode `mode` (stages+1 values each; 0
 * at the final stage, +inf where the line is not reachable): the costs the
 * interpolation uses between a line and the first node inside it. NULL
 * outputs are skipped.
 * @return as pt_dp_trajectory(); PT_E_RANGE for a mode out of range;
 *         PT_E_STATE unless PT_DP_INFEASIBLE_HANDLING is PT_DP_BOUNDARY_LINE.
 * @since 0.1
 */
PT_API pt_status pt_dp_boundary_cost(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp,
                                     int32_t mode);

/**
 * The optimal policy of the last solve at stage k (0..stages-1), mode
 * `mode` and any state x: the control minimising stage cost + mode move +
 * cost-to-go of stage k+1 at the model's next state (the forward pass's
 * rule), the mode it leads to and that minimum (*out_value, about the
 * cost-to-go at (k, x)). Calls the model (stage call, then points or run
 * calls for the one state) on the calling thread. Any output may be NULL.
 * @return PT_OK; PT_E_INVALID_ARG for NULL dp; PT_E_STATE before a solve or
 *         while solving; PT_E_RANGE for stage or mode out of range or x not
 *         finite; PT_E_LIMIT when the row of stage k+1 was not kept
 *         (checkpoints, as pt_dp_cost_to_go()); PT_E_INFEASIBLE (control
 *         -1) when no control at x reaches a state of finite cost-to-go;
 *         PT_E_CANCELLED if the model cancels.
 * @since 0.1
 */
PT_API pt_status pt_dp_policy(int32_t *out_control, int32_t *out_mode, double *out_value, pt_dp *dp, int32_t stage,
                              int32_t mode, double x);

/**
 * A forward pass of the last solve's policy from another initial state x0
 * and mode mode0 at stage 0 (the solve's own trajectory is kept): states
 * and modes (stages+1 values), controls and stage costs (stages values)
 * into caller arrays of capacity `cap` (any may be NULL), the total cost
 * to *out_cost (may be NULL). Calls the model as the solve's forward pass
 * does; under checkpoints it recomputes the rows it needs.
 * @return PT_OK; PT_E_STATE before a solve or while solving; PT_E_RANGE
 *         for a mode out of range or x0 outside the state bounds;
 *         PT_E_INFEASIBLE when the final window cannot be reached from x0
 *         (the message gives the reachable states); PT_E_BUFFER_TOO_SMALL
 *         with *needed = stages+1; PT_E_CANCELLED; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_dp_forward_from(double *out_state, int32_t *out_control, double *out_stage_cost, int32_t *out_mode,
                                    size_t cap, size_t *needed, double *out_cost, pt_dp *dp, double x0, int32_t mode0);

/**
 * Where feasibility was lost in the last failed solve: the last stage
 * (counting from 0) from which the final window cannot be reached, and the
 * model's most frequent infeasibility code at that stage (0 if the states
 * were reachable but x_0 lies outside the boundary lines).
 * @return PT_OK; PT_E_STATE if the last solve did not fail as infeasible.
 * @since 0.1
 */
PT_API pt_status pt_dp_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dp *dp);

/**
 * Worker threads the last solve used (1 unless PT_DP_THREADS > 1, the model
 * is thread-safe (PT_DP_MODEL_THREAD_SAFE) and the grid is large enough to
 * pay for them: from 200 states per worker through pt_dp_set_model(), 4000
 * (state, control) pairs per worker through pt_dp_set_callbacks()).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_STATE before a solve.
 * @since 0.1
 */
PT_API pt_status pt_dp_workers_used(int32_t *out_workers, const pt_dp *dp);

/** Bytes held by the solver (grids, cost-to-go of every stage, buffers, results). @since 0.1 */
PT_API pt_status pt_dp_memory_bytes(size_t *out_bytes, const pt_dp *dp);

PT_END_DECLS

#endif /* POWERTRAIN_DP_H */
