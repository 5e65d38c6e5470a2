/* Dynamic programming over a 1-D state with a final-state window
 * (paper 002 eq. 14-17), boundary-line method of Sundström, Ambühl and
 * Guzzella (2010) for the infeasible region; see include/powertrain/dp.h.
 *
 * Layout: the cost-to-go of every stage is stored row by row, J[s*n_x + i]
 * at node x_i = x_min + i*dx. A stage's model evaluations are made in one
 * vectorised call over (control j, node i) pairs, control-major, into
 * buffers allocated once. */
#include <powertrain/dp.h>

#include <math.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/dp_internal.h"
#include "analysis/dp_pool.h"
#include "core/busy.h"
#include "core/error.h"
#include "analysis/params.h"

#define DP_MAX_DIMS 8
#define DP_MAX_MODES 64
#define DP_DEFAULT_MEMORY_LIMIT 1073741824.0 /* 1 GiB */
#define DP_STATES_PER_THREAD 200
/* built-in models: a worker pays off from about this many (state, control) pairs a stage */
#define DP_PAIRS_PER_THREAD_FAST 4000
/* the fast public interface: from about this many (bench_dp, docs/performance.md) */
#define DP_PAIRS_PER_THREAD_CB 4000

struct pt_dp {
    int32_t stages, n_u, n_c;
    double *u;  /* n_c * n_u, component-major */
    double *uj; /* n_u * n_c, control-major: control j's components at uj + j*n_c */
    /* parameters */
    int32_t n_x;
    double x_min, x_max, x0, f_min, f_max, f_tol; /* f_tol NAN: half a grid step */
    int32_t handling, grid; /* PT_DP_INFEASIBLE_HANDLING, PT_DP_GRID */
    double penalty;
    int32_t threads, thread_safe;
    pt_dp_model_fn model;
    void *model_ud;
    pt_dp_fast_model fast; /* the built-in model route (dp_internal.h) */
    bool has_fast;
    /* the fast public interface (pt_dp_set_callbacks) */
    pt_dp_stage_fn cb_stage;
    pt_dp_run_fn cb_run;
    pt_dp_points_fn cb_points;
    void *cb_ud;
    bool has_cb;
    /* its plan of stage plan_k (-1: none): the m feasible controls plan_idx,
     * their fixed costs plan_cc when plan_fixed; scratch plan_mask, plan_cost */
    int32_t plan_k, plan_m, plan_fixed;
    int32_t *plan_idx, *plan_mask, *pair_ctl; /* pair_ctl: 2 n_u, the lines' batched points call */
    double *plan_cc, *plan_cost;
    bool scalar;          /* the scalar kernels only (tests: pt__dp_force_scalar_) */
    int32_t workers_used; /* by the last solve */
    size_t allocs;        /* times the per-solve storage was allocated */
    size_t key[6];        /* the sizes it was allocated for */
    pt_progress_fn progress;
    void *progress_ud;
    /* the discrete state: control j of stage k leads to mode
     * cmode[k*cmode_stride + j] (stride 0: the same at every stage); the
     * move from mode d to e costs tcost[d*n_d + e] */
    int32_t n_d, cmode_stride, d0; /* d0: PT_DP_MODE_INITIAL, -1 free */
    int32_t *cmode;
    double *tcost;
    /* per-solve storage */
    double dx, inv_dx;
    double *J, *seg;                    /* cost-to-go rows (n_d * n_x each): allocate() */
    double **Jrow;                      /* stages+1: row of stage s (mode d at + d*n_x) */
    int32_t ck, seg_valid;              /* checkpoint spacing (0: every row kept), segment in seg */
    double mem_limit;                   /* PT_DP_MEMORY_LIMIT, bytes (0: none) */
    double *b_lo, *b_hi;                /* stages+1 each: boundary lines (the same for every mode) */
    double *g_lo, *g_dx, *g_inv;        /* stages+1 each: stage s's node i at g_lo[s] + i*g_dx[s] (grid_at) */
    double *J_lo, *J_hi;                /* (stages+1) * n_d: the lines' costs per mode */
    int32_t *i_lo, *i_hi;               /* first/last node inside the lines, per stage */
    double *n_max, *n_min;              /* per node of the current stage: extreme feasible next states */
    /* model buffers: pairs of one stage (n_x * n_u), then one row of n_u
     * for single-state evaluations (boundary lines, forward pass) */
    double *bx, *bu, *bxn, *bc;
    int32_t *binf;
    size_t buf_pairs;
    /* results */
    double *traj_x, *traj_c;
    int32_t *traj_u, *traj_d;
    bool solved, infeasible_known, cancelled;
    int32_t inf_stage, inf_reason;
    double cost, backward_cost;
    size_t bytes;
    pt_busy busy; /* held by pt_dp_solve and by every call that changes the handle */
};

/* ---- parameters ---------------------------------------------------------- */

/* the table generated from PT_DP_PARAM_LIST (lib/analysis/params.c) */
static const pt_param_info *find_param(pt_dp_param p)
{
    return pt__param_find(pt__param_table_of(PT_FAMILY_DP_PARAM), p);
}

static double *param_slot_d(pt_dp *dp, pt_dp_param p)
{
    switch (p) {
    case PT_DP_STATE_MIN: return &dp->x_min;
    case PT_DP_STATE_MAX: return &dp->x_max;
    case PT_DP_STATE_INITIAL: return &dp->x0;
    case PT_DP_FINAL_MIN: return &dp->f_min;
    case PT_DP_FINAL_MAX: return &dp->f_max;
    case PT_DP_FINAL_TOLERANCE: return &dp->f_tol;
    case PT_DP_PENALTY_COST: return &dp->penalty;
    case PT_DP_MEMORY_LIMIT: return &dp->mem_limit;
    default: return NULL;
    }
}

static int32_t *param_slot_i(pt_dp *dp, pt_dp_param p)
{
    switch (p) {
    case PT_DP_STATE_POINTS: return &dp->n_x;
    case PT_DP_INFEASIBLE_HANDLING: return &dp->handling;
    case PT_DP_THREADS: return &dp->threads;
    case PT_DP_MODEL_THREAD_SAFE: return &dp->thread_safe;
    case PT_DP_MODE_INITIAL: return &dp->d0;
    case PT_DP_GRID: return &dp->grid;
    default: return NULL;
    }
}

pt_status pt_dp_param_bounds(double *out_min, double *out_max, pt_dp_param param)
{
    const pt_param_info *pi = find_param(param);
    if (!pi) return pt__error(PT_E_INVALID_ARG, "pt_dp_param_bounds: unknown parameter %d", (int)param);
    if (out_min) *out_min = pi->lo;
    if (out_max) *out_max = pi->hi;
    return PT_OK;
}

static pt_status dp_set_param_(pt_dp *dp, pt_dp_param param, double value)
{
    const pt_param_info *pi = find_param(param);
    if (!pi) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_param: unknown parameter %d", (int)param);
    pt_status st = pt__param_check(pt__param_table_of(PT_FAMILY_DP_PARAM), pi, value);
    if (st != PT_OK) return st;
    int32_t *si = param_slot_i(dp, param);
    if (si) *si = (int32_t)value;
    else *param_slot_d(dp, param) = value;
    dp->solved = false;
    return PT_OK;
}

pt_status pt_dp_set_param(pt_dp *dp, pt_dp_param param, double value)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_param: dp is NULL");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_param");
    return pt__busy_give(&dp->busy, dp_set_param_(dp, param, value));
}

pt_status pt_dp_get_param(double *out_value, const pt_dp *dp, pt_dp_param param)
{
    if (!out_value || !dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_get_param: NULL argument");
    if (!find_param(param)) return pt__error(PT_E_INVALID_ARG, "pt_dp_get_param: unknown parameter %d", (int)param);
    pt_dp *m = (pt_dp *)(uintptr_t)dp; /* the slot getters only read here */
    int32_t *si = param_slot_i(m, param);
    *out_value = si ? (double)*si : *param_slot_d(m, param);
    if (param == PT_DP_FINAL_TOLERANCE && isnan(*out_value))
        *out_value = 0.5 * (dp->x_max - dp->x_min) / (dp->n_x - 1);
    return PT_OK;
}

/* ---- lifetime ------------------------------------------------------------ */

static void free_solution(pt_dp *dp)
{
    free(dp->J);
    free(dp->seg);
    free(dp->Jrow);
    free(dp->b_lo);
    free(dp->b_hi);
    free(dp->g_lo);
    free(dp->g_dx);
    free(dp->g_inv);
    free(dp->J_lo);
    free(dp->J_hi);
    free(dp->i_lo);
    free(dp->i_hi);
    free(dp->n_max);
    free(dp->n_min);
    free(dp->bx);
    free(dp->bu);
    free(dp->bxn);
    free(dp->bc);
    free(dp->binf);
    free(dp->traj_x);
    free(dp->traj_c);
    free(dp->traj_u);
    free(dp->traj_d);
    dp->J = dp->seg = dp->b_lo = dp->b_hi = dp->J_lo = dp->J_hi = NULL;
    dp->g_lo = dp->g_dx = dp->g_inv = NULL;
    dp->Jrow = NULL;
    dp->i_lo = dp->i_hi = NULL;
    dp->n_max = dp->n_min = NULL;
    dp->bx = dp->bu = dp->bxn = dp->bc = NULL;
    dp->binf = NULL;
    dp->traj_x = dp->traj_c = NULL;
    dp->traj_u = dp->traj_d = NULL;
    dp->bytes = 0;
}

pt_status pt_dp_new(pt_dp **out, int32_t stages, int32_t controls, int32_t control_dims)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_dp_new: out is NULL");
    *out = NULL;
    if (stages < 1) return pt__error(PT_E_RANGE, "pt_dp_new: stages: expected an integer >= 1, got %d", stages);
    if (controls < 1) return pt__error(PT_E_RANGE, "pt_dp_new: controls: expected an integer >= 1, got %d", controls);
    if (control_dims < 1 || control_dims > DP_MAX_DIMS)
        return pt__error(PT_E_RANGE, "pt_dp_new: control_dims: expected an integer in [1, %d], got %d", DP_MAX_DIMS,
                        control_dims);
    pt_dp *dp = calloc(1, sizeof *dp);
    if (!dp) return pt__error(PT_E_NOMEM, "pt_dp_new: out of memory");
    size_t nu = (size_t)controls;
    dp->u = calloc(nu * (size_t)control_dims, sizeof *dp->u);
    dp->uj = calloc(nu * (size_t)control_dims, sizeof *dp->uj);
    dp->plan_idx = malloc(nu * sizeof *dp->plan_idx);
    dp->plan_mask = malloc(nu * sizeof *dp->plan_mask);
    dp->plan_cc = malloc(nu * sizeof *dp->plan_cc);
    dp->plan_cost = malloc(nu * sizeof *dp->plan_cost);
    dp->pair_ctl = malloc(2 * nu * sizeof *dp->pair_ctl);
    if (!dp->u || !dp->uj || !dp->plan_idx || !dp->plan_mask || !dp->plan_cc || !dp->plan_cost || !dp->pair_ctl) {
        pt_dp_free(dp);
        return pt__error(PT_E_NOMEM, "pt_dp_new: out of memory");
    }
    dp->stages = stages;
    dp->n_u = controls;
    dp->n_c = control_dims;
    dp->n_x = 61;
    dp->x_min = 0.0;
    dp->x_max = 1.0;
    dp->x0 = 0.5;
    dp->f_min = (double)NAN; /* NaN: the state bound */
    dp->f_max = (double)NAN;
    dp->f_tol = (double)NAN;
    dp->handling = PT_DP_BOUNDARY_LINE;
    dp->penalty = 1e6;
    dp->threads = 1;
    dp->n_d = 1;
    dp->mem_limit = DP_DEFAULT_MEMORY_LIMIT;
    dp->plan_k = -1;
    dp->workers_used = 0;
    *out = dp;
    return PT_OK;
}

void pt_dp_free(pt_dp *dp)
{
    if (!dp) return;
    free_solution(dp);
    free(dp->cmode);
    free(dp->tcost);
    free(dp->u);
    free(dp->uj);
    free(dp->plan_idx);
    free(dp->plan_mask);
    free(dp->plan_cc);
    free(dp->plan_cost);
    free(dp->pair_ctl);
    free(dp);
}

static pt_status dp_set_controls_(pt_dp *dp, const double *u, size_t n)
{
    size_t want = (size_t)dp->n_u * (size_t)dp->n_c;
    if (n != want)
        return pt__error(PT_E_INVALID_ARG, "pt_dp_set_controls: expected %zu values (controls x control_dims), got %zu",
                        want, n);
    char b[32];
    for (size_t i = 0; i < n; ++i)
        if (!isfinite(u[i]))
            return pt__error(PT_E_RANGE, "pt_dp_set_controls: value %zu is not finite (%s)", i, pt__fmt_double(b, u[i]));
    memcpy(dp->u, u, n * sizeof *u);
    for (int32_t j = 0; j < dp->n_u; ++j)
        for (int32_t c = 0; c < dp->n_c; ++c) dp->uj[(size_t)j * dp->n_c + c] = u[(size_t)c * dp->n_u + j];
    dp->solved = false;
    return PT_OK;
}

pt_status pt_dp_set_controls(pt_dp *dp, const double *u, size_t n)
{
    if (!dp || !u) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_controls: NULL argument");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_controls");
    return pt__busy_give(&dp->busy, dp_set_controls_(dp, u, n));
}

static pt_status dp_set_model_(pt_dp *dp, pt_dp_model_fn model, void *user_data)
{
    dp->model = model;
    dp->model_ud = user_data;
    dp->has_fast = false;
    dp->has_cb = false;
    dp->solved = false;
    return PT_OK;
}

static pt_status dp_set_callbacks_(pt_dp *dp, pt_dp_stage_fn stage, pt_dp_run_fn run, pt_dp_points_fn points,
                                   void *user_data)
{
    dp->cb_stage = stage;
    dp->cb_run = run;
    dp->cb_points = points;
    dp->cb_ud = user_data;
    dp->has_cb = true;
    dp->has_fast = false;
    dp->solved = false;
    return PT_OK;
}

pt_status pt_dp_set_callbacks(pt_dp *dp, pt_dp_stage_fn stage, pt_dp_run_fn run, pt_dp_points_fn points,
                              void *user_data)
{
    if (!dp || !run) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_callbacks: %s is NULL", dp ? "run" : "dp");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_callbacks");
    return pt__busy_give(&dp->busy, dp_set_callbacks_(dp, stage, run, points, user_data));
}

pt_status pt_dp_set_model(pt_dp *dp, pt_dp_model_fn model, void *user_data)
{
    if (!dp || !model) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_model: NULL argument");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_model");
    return pt__busy_give(&dp->busy, dp_set_model_(dp, model, user_data));
}

static pt_status dp_set_progress_(pt_dp *dp, pt_progress_fn progress, void *user_data)
{
    dp->progress = progress;
    dp->progress_ud = user_data;
    return PT_OK;
}

pt_status pt_dp_set_progress(pt_dp *dp, pt_progress_fn progress, void *user_data)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_progress: dp is NULL");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_progress");
    return pt__busy_give(&dp->busy, dp_set_progress_(dp, progress, user_data));
}

static pt_status dp_set_modes_(pt_dp *dp, int32_t modes, const int32_t *control_mode, size_t n_control_mode,
                             const double *transition_cost, size_t n_transition_cost)
{
    if (modes < 1 || modes > DP_MAX_MODES)
        return pt__error(PT_E_RANGE, "pt_dp_set_modes: modes: expected an integer in [1, %d], got %d", DP_MAX_MODES,
                        modes);
    dp->solved = false;
    if (modes == 1) { /* no discrete state */
        free(dp->cmode);
        free(dp->tcost);
        dp->cmode = NULL;
        dp->tcost = NULL;
        dp->n_d = 1;
        return PT_OK;
    }
    size_t nu = (size_t)dp->n_u, all = nu * (size_t)dp->stages, nt = (size_t)modes * (size_t)modes;
    if (!control_mode || !transition_cost) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_modes: NULL argument");
    if (n_control_mode != nu && n_control_mode != all)
        return pt__error(PT_E_INVALID_ARG,
                        "pt_dp_set_modes: control_mode: expected %zu values (controls) or %zu (stages x controls), "
                        "got %zu", nu, all, n_control_mode);
    if (n_transition_cost != nt)
        return pt__error(PT_E_INVALID_ARG, "pt_dp_set_modes: transition_cost: expected %zu values (modes x modes), got %zu",
                        nt, n_transition_cost);
    for (size_t i = 0; i < n_control_mode; ++i)
        if (control_mode[i] < 0 || control_mode[i] >= modes)
            return pt__error(PT_E_RANGE, "pt_dp_set_modes: control_mode[%zu]: expected a mode in [0, %d], got %d", i,
                            modes - 1, control_mode[i]);
    char b[32];
    for (size_t i = 0; i < nt; ++i)
        if (!(transition_cost[i] >= 0.0 && transition_cost[i] < HUGE_VAL))
            return pt__error(PT_E_RANGE, "pt_dp_set_modes: transition_cost[%zu]: expected a finite value >= 0, got %s", i,
                            pt__fmt_double(b, transition_cost[i]));
    int32_t *cm = malloc(n_control_mode * sizeof *cm);
    double *tc = malloc(nt * sizeof *tc);
    if (!cm || !tc) {
        free(cm);
        free(tc);
        return pt__error(PT_E_NOMEM, "pt_dp_set_modes: out of memory");
    }
    memcpy(cm, control_mode, n_control_mode * sizeof *cm);
    memcpy(tc, transition_cost, nt * sizeof *tc);
    free(dp->cmode);
    free(dp->tcost);
    dp->cmode = cm;
    dp->tcost = tc;
    dp->cmode_stride = n_control_mode == nu ? 0 : dp->n_u;
    dp->n_d = modes;
    return PT_OK;
}

pt_status pt_dp_set_modes(pt_dp *dp, int32_t modes, const int32_t *control_mode, size_t n_control_mode,
                          const double *transition_cost, size_t n_transition_cost)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_set_modes: dp is NULL");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_set_modes");
    return pt__busy_give(&dp->busy,
                        dp_set_modes_(dp, modes, control_mode, n_control_mode, transition_cost, n_transition_cost));
}

/* ---- the discrete state -------------------------------------------------- */

/* The mode control j leads to at stage k. */
static inline int32_t mode_of(const pt_dp *dp, int32_t k, int32_t j)
{
    return dp->n_d == 1 ? 0 : dp->cmode[(size_t)k * (size_t)dp->cmode_stride + (size_t)j];
}

/* Cost of moving from mode d to mode e. */
static inline double move_cost(const pt_dp *dp, int32_t d, int32_t e)
{
    return dp->n_d == 1 ? 0.0 : dp->tcost[(size_t)d * (size_t)dp->n_d + (size_t)e];
}

/* Cost-to-go row of stage s in mode d, and its boundary-line costs. */
static inline double *J_row(const pt_dp *dp, int32_t s, int32_t d)
{
    return dp->Jrow[s] + (size_t)d * (size_t)dp->n_x;
}

static inline size_t line_at(const pt_dp *dp, int32_t s, int32_t d) { return (size_t)s * (size_t)dp->n_d + (size_t)d; }

/* The cost-to-go in every mode d (out[d*stride]) from the best cost per next mode e
 * (stage cost + cost-to-go in e): J_k(d, x) = min_e best_e + T(d, e),
 * capped by the penalty under PT_DP_PENALTY (Bellman over the discrete
 * state; the transition cost depends on the modes only). */
static void combine_modes(const pt_dp *dp, const double *best_e, double *out, size_t stride)
{
    const int32_t nd = dp->n_d;
    const bool penalty = dp->handling == PT_DP_PENALTY;
    for (int32_t d = 0; d < nd; ++d) {
        double best = HUGE_VAL;
        for (int32_t e = 0; e < nd; ++e) {
            double c = best_e[e] + move_cost(dp, d, e);
            best = c < best ? c : best;
        }
        if (penalty && best > dp->penalty) best = dp->penalty;
        out[(size_t)d * stride] = best;
    }
}

/* ---- cost-to-go interpolation -------------------------------------------- */

/* Cost-to-go of stage s at x. Boundary-line mode: inside the lines
 * [b_lo, b_hi] interpolate between grid nodes, and between a line and the
 * first node inside it using the line's own cost (Sundström et al. 2010);
 * outside: inf. Other modes: plain linear interpolation of the nodes, inf or
 * the penalty outside the state bounds. */
static double ctg_slow(const pt_dp *dp, int32_t s, int32_t d, double x);

/* The common case inline: between two finite nodes inside the lines
 * (mode d's row of stage s). */
static inline double ctg(const pt_dp *dp, int32_t s, int32_t d, double x)
{
    if (dp->handling == PT_DP_BOUNDARY_LINE) {
        const int32_t il = dp->i_lo[s], ih = dp->i_hi[s];
        double p = (x - dp->g_lo[s]) * dp->g_inv[s];
        if (p >= il && p < ih) {
            const double *J = J_row(dp, s, d);
            int32_t i = (int32_t)p;
            double t = p - i;
            double a = J[i], b = J[i + 1];
            if (a < HUGE_VAL && b < HUGE_VAL) return a + t * (b - a);
        }
        /* outside the lines: infeasible (the slow path's first test) */
        const double eps = 1e-9 * dp->dx;
        if (!(x >= dp->b_lo[s] - eps && x <= dp->b_hi[s] + eps)) return HUGE_VAL;
    }
    return ctg_slow(dp, s, d, x);
}

static double ctg_slow(const pt_dp *dp, int32_t s, int32_t d, double x)
{
    const double *J = J_row(dp, s, d);
    const size_t L = line_at(dp, s, d);
    if (dp->handling == PT_DP_BOUNDARY_LINE) { /* on stage s's grid (grid_at) */
        const double x_min = dp->g_lo[s], dx = dp->g_dx[s];
        const int32_t il = dp->i_lo[s], ih = dp->i_hi[s];
        double p = (x - x_min) * dp->g_inv[s];
        /* fast path: between two nodes inside the lines */
        if (p >= il && p < ih) {
            int32_t i = (int32_t)p;
            double t = p - i;
            double a = J[i], b = J[i + 1];
            if (a < HUGE_VAL && b < HUGE_VAL) return a + t * (b - a);
            return (t == 0 && a < HUGE_VAL) ? a : HUGE_VAL;
        }
        const double eps = 1e-9 * dp->dx;
        double lo = dp->b_lo[s], hi = dp->b_hi[s];
        if (!(x >= lo - eps && x <= hi + eps)) return HUGE_VAL;
        if (il > ih) { /* no node between the lines */
            if (!(hi > lo)) return dp->J_lo[L];
            double t = (x - lo) / (hi - lo);
            t = t < 0 ? 0 : (t > 1 ? 1 : t);
            return dp->J_lo[L] + t * (dp->J_hi[L] - dp->J_lo[L]);
        }
        double xl = x_min + il * dx, xh = x_min + ih * dx;
        if (x < xl) { /* between the low line and the first node inside it */
            if (!(xl > lo)) return J[il];
            double t = (x - lo) / (xl - lo);
            t = t < 0 ? 0 : t;
            return dp->J_lo[L] + t * (J[il] - dp->J_lo[L]);
        }
        if (x > xh) { /* between the last node and the high line */
            if (!(hi > xh)) return J[ih];
            double t = (x - xh) / (hi - xh);
            t = t > 1 ? 1 : t;
            return J[ih] + t * (dp->J_hi[L] - J[ih]);
        }
        /* on a node inside the lines that rounding kept off the fast path */
        if (il == ih) return J[il];
        int32_t i = p < il ? il : ih - 1;
        double t = p - i;
        t = t < 0 ? 0 : (t > 1 ? 1 : t);
        double a = J[i], b = J[i + 1];
        if (a < HUGE_VAL && b < HUGE_VAL) return a + t * (b - a);
        return (t == 0 && a < HUGE_VAL) ? a : ((t == 1 && b < HUGE_VAL) ? b : HUGE_VAL);
    }
    const double x_min = dp->x_min, dx = dp->dx;
    const double eps = 1e-9 * dx;
    double outside = dp->handling == PT_DP_PENALTY ? dp->penalty : HUGE_VAL;
    if (!(x >= x_min - eps && x <= dp->x_max + eps)) return outside;
    double p = (x - x_min) * dp->inv_dx;
    int32_t i = (int32_t)p;
    if (i < 0) i = 0;
    if (i > dp->n_x - 2) i = dp->n_x - 2;
    double t = p - i;
    double a = J[i], b = J[i + 1];
    if (a == HUGE_VAL || b == HUGE_VAL) return HUGE_VAL;
    return a + t * (b - a);
}

/* Without a discrete state (mode 0): the general case of the minimum
 * (stage_node), whose common case is ctg()'s inline one. */
static double cost_to_go_slow(const pt_dp *dp, int32_t s, double x) { return ctg_slow(dp, s, 0, x); }

/* ---- model evaluation ---------------------------------------------------- */

/* Fill the model inputs at `off` for states xs[0..nx) and every control
 * (pairs control-major: pair j*nx + i; controls component-major, stride n). */
static void fill_inputs(pt_dp *dp, const double *xs, int32_t nx, size_t off)
{
    size_t n = (size_t)nx * (size_t)dp->n_u;
    double *bx = dp->bx + off;
    double *bu = dp->bu + off * (size_t)dp->n_c;
    for (int32_t j = 0; j < dp->n_u; ++j) {
        memcpy(bx + (size_t)j * nx, xs, (size_t)nx * sizeof *xs);
        for (int32_t c = 0; c < dp->n_c; ++c) {
            double v = dp->u[(size_t)c * dp->n_u + j];
            double *dst = bu + (size_t)c * n + (size_t)j * nx;
            for (int32_t i = 0; i < nx; ++i) dst[i] = v;
        }
    }
}

/* Run the model on the inputs at `off` (filled by fill_inputs) for stage k.
 * Returns false if the model cancels. */
static bool run_model(pt_dp *dp, int32_t k, int32_t nx, size_t off)
{
    size_t n = (size_t)nx * (size_t)dp->n_u;
    double *bx = dp->bx + off, *bxn = dp->bxn + off, *bc = dp->bc + off;
    double *bu = dp->bu + off * (size_t)dp->n_c;
    int32_t *binf = dp->binf + off;
    memset(binf, 0, n * sizeof *binf);
    if (dp->model(bxn, bc, binf, k, bx, bu, n, dp->model_ud) != 0) return false;
    for (size_t p = 0; p < n; ++p)
        if (!isfinite(bxn[p]) || !isfinite(bc[p])) {
            if (binf[p] == 0) binf[p] = -1; /* NaN/inf from the model */
        }
    return true;
}

static bool eval_pairs(pt_dp *dp, int32_t k, const double *xs, int32_t nx, size_t off)
{
    fill_inputs(dp, xs, nx, off);
    return run_model(dp, k, nx, off);
}

/* ---- boundary lines ------------------------------------------------------ */

/* Extreme next state over the feasible controls from x: the largest if
 * want_max, else the smallest; -inf/+inf if no control is feasible. The
 * control reaching it goes to *j_best. */
static size_t spare_row(const pt_dp *dp) { return (size_t)dp->n_x * (size_t)dp->n_u; }

static bool plan_stage(pt_dp *dp, int32_t k);
static bool eval_row_cb(pt_dp *dp, int32_t k, double x, size_t off);
static void mark_pairs(double *xn, const double *c, int32_t *inf, size_t n);

/* Evaluate every control (or, with a built-in model, the active ones) at
 * one state into the spare row; *m gets the number of outputs and *idx the
 * control index of each (NULL: output a is control a). */
static bool eval_row(pt_dp *dp, int32_t k, double x, int32_t *m, const int32_t **idx)
{
    size_t off = spare_row(dp);
    if (dp->has_fast) {
        *m = dp->fast.active(idx, k, dp->fast.ud);
        dp->fast.eval(dp->bxn + off, dp->bc + off, dp->binf + off, k, &x, 1, -1, false, dp->fast.ud);
        return true;
    }
    if (dp->has_cb) {
        if (!plan_stage(dp, k)) return false;
        *m = dp->plan_m;
        *idx = dp->plan_idx;
        return eval_row_cb(dp, k, x, off);
    }
    *m = dp->n_u;
    *idx = NULL;
    return eval_pairs(dp, k, &x, 1, off);
}

/* *pos: the position of that control's outputs in the spare row. */
static bool extreme_next(pt_dp *dp, int32_t k, double x, bool want_max, double *out, int32_t *j_best, int32_t *pos,
                         int32_t *m_out, const int32_t **idx_out)
{
    size_t off = spare_row(dp);
    int32_t m;
    const int32_t *idx;
    if (!eval_row(dp, k, x, &m, &idx)) return false;
    if (m_out) *m_out = m;
    if (idx_out) *idx_out = idx;
    double best = want_max ? -HUGE_VAL : HUGE_VAL;
    *j_best = -1;
    *pos = -1;
    for (int32_t a = 0; a < m; ++a) {
        if (dp->binf[off + a] != 0) continue;
        double v = dp->bxn[off + a];
        if (want_max ? v > best : v < best) {
            best = v;
            *pos = a;
            *j_best = idx ? idx[a] : a;
        }
    }
    *out = best;
    return true;
}

/* One boundary line at stage k: the lowest (low) or highest state whose
 * extreme feasible next state equals the line at k+1. The node extremes of
 * the stage give the bracket (the first node that reaches, and its
 * neighbour that does not); regula falsi (Illinois) refines it, with
 * bisection where the model is infeasible inside the bracket. J_line gets
 * the line's cost in each mode. The search is a state (line_search) so
 * that the two lines can step together (one batched model call a step). */
typedef struct line_search {
    bool low, reachable, searching;
    double target, a, b, ha, hb, x;
    int side, it;
    /* PT_DP_GRID_LINES: the bracket is found by widening from the line of
     * stage k+1 (line_begin_near): `widen` while it is, the last trial
     * state and its h and whether it reached, the next step and direction */
    bool widen, first_reached;
    double last, h_last, step;
    int dir;
} line_search;

static void line_begin(const pt_dp *dp, int32_t k, bool low, line_search *ls)
{
    const double eps = 1e-9 * dp->dx;
    const int32_t n = dp->n_x;
    ls->low = low;
    ls->target = low ? dp->b_lo[k + 1] : dp->b_hi[k + 1];
    ls->searching = false;
    /* first node (low) / last node (high) whose extreme next state reaches
     * the line at k+1; the line lies between it and its outer neighbour.
     * The node itself may overshoot the other line: when the reachable set
     * is narrower than a grid step, both lines fall in the same cell. */
    int32_t edge = -1;
    if (low) {
        for (int32_t i = 0; i < n && edge < 0; ++i)
            if (dp->n_max[i] >= ls->target - eps) edge = i;
    } else {
        for (int32_t i = n - 1; i >= 0 && edge < 0; --i)
            if (dp->n_min[i] <= ls->target + eps) edge = i;
    }
    ls->widen = false;
    ls->reachable = edge >= 0;
    if (!ls->reachable) return;
    if ((low && edge == 0) || (!low && edge == n - 1)) {
        ls->x = low ? dp->x_min : dp->x_max; /* line inactive at the state bound */
        return;
    }
    /* h(x) = extreme(x) - target; reached where h >= 0 (low) / h <= 0 (high) */
    int32_t out_node = low ? edge - 1 : edge + 1;
    ls->a = dp->x_min + (low ? out_node : edge) * dp->dx;
    ls->b = dp->x_min + (low ? edge : out_node) * dp->dx;
    ls->ha = (low ? dp->n_max[out_node] : dp->n_min[edge]) - ls->target;
    ls->hb = (low ? dp->n_max[edge] : dp->n_min[out_node]) - ls->target;
    ls->side = 0;
    ls->it = 0;
    ls->searching = true;
    ls->x = low ? ls->b : ls->a;
}

/* The same search without the nodes' extremes (PT_DP_GRID_LINES, where
 * the lines of stage k come before its nodes): the first trial is the line
 * of stage k+1 (lines move little in a stage), then steps of one fixed
 * grid step, doubling, away from it (outwards while the trial reaches the
 * line at k+1, inwards while it does not) until the answer changes, which
 * brackets the line, or a state bound is met: reached there, the line is
 * inactive at the bound; not reached at the far bound, unreachable. */
static void line_begin_near(const pt_dp *dp, int32_t k, bool low, line_search *ls)
{
    ls->low = low;
    ls->target = low ? dp->b_lo[k + 1] : dp->b_hi[k + 1];
    ls->reachable = true;
    ls->searching = true;
    ls->widen = true;
    ls->it = 0;
    ls->side = 0;
    ls->step = dp->dx;
    ls->dir = 0;
    double g = ls->target < dp->x_min ? dp->x_min : (ls->target > dp->x_max ? dp->x_max : ls->target);
    ls->x = ls->last = g; /* the first trial */
}

/* The next state to try, false when the search is done. */
static bool line_trial(const pt_dp *dp, const line_search *ls, double *m)
{
    if (ls->searching && ls->widen) {
        *m = ls->x;
        return true;
    }
    const double tol = 1e-10 * dp->dx;
    if (!ls->searching || ls->it >= 100 || !(ls->b - ls->a > tol)) return false;
    *m = 0.5 * (ls->a + ls->b);
    if (isfinite(ls->ha) && isfinite(ls->hb) && ls->hb != ls->ha) {
        double r = ls->a - ls->ha * (ls->b - ls->a) / (ls->hb - ls->ha);
        /* at least half the tolerance from either end: a secant that lands
         * on the root keeps landing on it, and the bracket would then
         * shrink by halves only (about 33 halvings to the tolerance); a step
         * just past it closes the bracket at once */
        const double h = 0.5 * tol;
        if (r >= ls->a && r <= ls->b) *m = r < ls->a + h ? ls->a + h : (r > ls->b - h ? ls->b - h : r);
    }
    return true;
}

/* A widening step of line_begin_near's search: the extreme v at trial m. */
static void line_widen(const pt_dp *dp, line_search *ls, double m, double v)
{
    const double eps = 1e-9 * dp->dx, hm = v - ls->target;
    const bool reached = ls->low ? v >= ls->target - eps : v <= ls->target + eps;
    if (ls->dir == 0) { /* the first trial sets the direction */
        ls->first_reached = reached;
        ls->dir = reached == ls->low ? -1 : 1; /* low: reached, go down; high: reached, go up */
    } else if (reached != ls->first_reached) { /* bracketed: [a, b] between the last two trials */
        const bool up = ls->dir > 0;
        ls->a = up ? ls->last : m;
        ls->b = up ? m : ls->last;
        ls->ha = up ? ls->h_last : hm;
        ls->hb = up ? hm : ls->h_last;
        ls->widen = false;
        ls->x = ls->low ? ls->b : ls->a;
        return;
    }
    const double bound = ls->dir > 0 ? dp->x_max : dp->x_min;
    if (m == bound) { /* the bound met without a change */
        ls->searching = ls->widen = false;
        ls->reachable = reached;
        ls->x = bound;
        return;
    }
    ls->last = m;
    ls->h_last = hm;
    double next = m + ls->dir * ls->step;
    ls->step *= 2.0;
    ls->x = ls->dir > 0 ? (next > bound ? bound : next) : (next < bound ? bound : next);
}

/* The extreme next state v at the trial m narrows the bracket. */
static void line_update(line_search *ls, double m, double v)
{
    double hm = v - ls->target;
    bool reached = ls->low ? hm >= 0 : hm <= 0;
    if (reached == ls->low) { /* the root is left of m */
        ls->b = m;
        ls->hb = hm;
        if (ls->side == 1) ls->ha *= 0.5;
        ls->side = 1;
    } else {
        ls->a = m;
        ls->ha = hm;
        if (ls->side == -1) ls->hb *= 0.5;
        ls->side = -1;
    }
    ls->it++;
    ls->x = ls->low ? ls->b : ls->a; /* the side from which the line at k+1 is reached */
}

/* The line at the search's end: its state and its cost in each mode. */
static bool line_end(pt_dp *dp, int32_t k, line_search *ls, double *x_line, double *J_line)
{
    if (!ls->reachable) return true;
    double v, x = ls->x;
    int32_t j, pos, m;
    const int32_t *idx;
    if (!extreme_next(dp, k, x, ls->low, &v, &j, &pos, &m, &idx)) return false;
    if (j < 0) {
        ls->reachable = false;
        return true;
    }
    /* the line's cost in each mode: Bellman's minimum at x over every
     * control whose next state the next stage can still use (several may
     * tie with the extreme one, e.g. at zero demand) */
    size_t off = spare_row(dp);
    double best_e[DP_MAX_MODES];
    for (int32_t e = 0; e < dp->n_d; ++e) best_e[e] = HUGE_VAL;
    for (int32_t a = 0; a < m; ++a) {
        if (dp->binf[off + a]) continue;
        int32_t e = mode_of(dp, k, idx ? idx[a] : a);
        double c = dp->bc[off + a] + ctg(dp, k + 1, e, dp->bxn[off + a]);
        best_e[e] = c < best_e[e] ? c : best_e[e];
    }
    *x_line = x;
    combine_modes(dp, best_e, J_line, 1);
    if (!(J_line[0] < HUGE_VAL)) ls->reachable = false;
    return true;
}

/* The extremes at the two lines' trial states in one model call, into the
 * spare rows: pairs interleaved by control, pair 2a + s the a-th control
 * (feasible control of the stage) at state s (0: the low line's, 1: the
 * high line's), as the backward pass lays out nb = 2 states. */
static bool extremes2(pt_dp *dp, int32_t k, double x_lo, double x_hi, double *v_lo, double *v_hi)
{
    const size_t off = spare_row(dp);
    const double xs2[2] = {x_lo, x_hi};
    double *xn = dp->bxn + off, *c = dp->bc + off;
    int32_t *inf = dp->binf + off, m;
    if (dp->has_fast) {
        const int32_t *idx;
        m = dp->fast.active(&idx, k, dp->fast.ud);
        dp->fast.eval(xn, c, inf, k, xs2, 2, -1, false, dp->fast.ud);
    } else if (dp->has_cb) {
        if (!plan_stage(dp, k)) return false;
        m = dp->plan_m;
        double *xs = dp->bx + off;
        for (int32_t a = 0; a < m; ++a) {
            xs[2 * a] = x_lo;
            xs[2 * a + 1] = x_hi;
            dp->pair_ctl[2 * a] = dp->pair_ctl[2 * a + 1] = dp->plan_idx[a];
        }
        memset(inf, 0, 2 * (size_t)m * sizeof *inf);
        if (m > 0 && dp->cb_points(xn, dp->plan_fixed ? NULL : c, inf, k, dp->pair_ctl, xs, 2 * m, dp->cb_ud) != 0)
            return false;
        mark_pairs(xn, dp->plan_fixed ? NULL : c, inf, 2 * (size_t)m);
    } else {
        m = dp->n_u;
        if (!eval_pairs(dp, k, xs2, 2, off)) return false;
    }
    double hi = -HUGE_VAL, lo = HUGE_VAL;
    for (int32_t a = 0; a < m; ++a) {
        if (!inf[2 * a] && xn[2 * a] > hi) hi = xn[2 * a];
        if (!inf[2 * a + 1] && xn[2 * a + 1] < lo) lo = xn[2 * a + 1];
    }
    *v_lo = hi;
    *v_hi = lo;
    return true;
}

/* Both lines of stage k: the searches step together, both trial states in
 * one model call while both search (a fast-interface model without a
 * points call: one evaluation each); the same trial states either way, so
 * the same lines. */
static bool boundary_lines(pt_dp *dp, int32_t k, double *xl, double *jl, bool *reach_lo, double *xh, double *jh,
                           bool *reach_hi)
{
    line_search s[2];
    if (dp->grid == PT_DP_GRID_LINES) {
        line_begin_near(dp, k, true, &s[0]);
        line_begin_near(dp, k, false, &s[1]);
    } else {
        line_begin(dp, k, true, &s[0]);
        line_begin(dp, k, false, &s[1]);
    }
    const bool batch = !dp->has_cb || dp->cb_points;
    for (;;) {
        double m[2], v[2];
        bool t0 = line_trial(dp, &s[0], &m[0]), t1 = line_trial(dp, &s[1], &m[1]);
        if (!t0 && !t1) break;
        if (t0 && t1 && batch) {
            if (!extremes2(dp, k, m[0], m[1], &v[0], &v[1])) return false;
        } else {
            int32_t j, pos;
            for (int q = 0; q < 2; ++q)
                if ((q ? t1 : t0) && !extreme_next(dp, k, m[q], q == 0, &v[q], &j, &pos, NULL, NULL)) return false;
        }
        for (int q = 0; q < 2; ++q) {
            if (!(q ? t1 : t0)) continue;
            if (s[q].widen) line_widen(dp, &s[q], m[q], v[q]);
            else line_update(&s[q], m[q], v[q]);
        }
    }
    if (!line_end(dp, k, &s[0], xl, jl) || !line_end(dp, k, &s[1], xh, jh)) return false;
    *reach_lo = s[0].reachable;
    *reach_hi = s[1].reachable;
    return true;
}

/* Node i of stage s (the fixed grid's x_min + i*dx, or PT_DP_GRID_LINES'). */
static inline double grid_at(const pt_dp *dp, int32_t s, int32_t i) { return dp->g_lo[s] + i * dp->g_dx[s]; }

/* The nodes of stage s: PT_DP_GRID_LINES spreads them evenly between the
 * stage's boundary lines (DPM's boundary-line grid, Sundström et al. 2010),
 * where they are at least 1e-6 grid steps apart; else the fixed grid. */
static void set_grid(pt_dp *dp, int32_t s)
{
    if (dp->grid == PT_DP_GRID_LINES && dp->b_hi[s] - dp->b_lo[s] > 1e-6 * dp->dx) {
        dp->g_lo[s] = dp->b_lo[s];
        dp->g_dx[s] = (dp->b_hi[s] - dp->b_lo[s]) / (dp->n_x - 1);
        dp->g_inv[s] = 1.0 / dp->g_dx[s];
    } else {
        dp->g_lo[s] = dp->x_min;
        dp->g_dx[s] = dp->dx;
        dp->g_inv[s] = dp->inv_dx;
    }
}

static void set_node_range(pt_dp *dp, int32_t s)
{
    double lo = (dp->b_lo[s] - dp->g_lo[s]) / dp->g_dx[s], hi = (dp->b_hi[s] - dp->g_lo[s]) / dp->g_dx[s];
    double il = ceil(lo - 1e-9), ih = floor(hi + 1e-9);
    dp->i_lo[s] = il < 0 ? 0 : (int32_t)il;
    dp->i_hi[s] = ih > dp->n_x - 1 ? dp->n_x - 1 : (int32_t)ih;
}

/* ---- backward pass ------------------------------------------------------- */

typedef struct stage_job {
    pt_dp *dp;
    int32_t k, i0, i1; /* nodes [i0, i1) of stage k are evaluated */
    double *nodes;     /* scratch: node states */
    bool fill;         /* fill the model inputs first (the first stage of a solve) */
    bool cancelled;
} stage_job;

/* ---- the built-in model route of the backward pass ------------------------- */

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(PT_NO_AVX2)
#define DP_AVX2 1
#include <immintrin.h>
#else
#define DP_AVX2 0
#endif

/* Nodes of a sub-block: its next states (every active control) take about
 * this many bytes, in L1 between the model and the minimum (measured 8 to
 * 64 KiB: smaller blocks pay loop overhead with many controls, 64 KiB is
 * no faster). */
#define DP_FAST_BLOCK_BYTES 32768

/* ctg()'s inline case at one stage, its values held in registers:
 * nodes i_lo..i_hi (p_lo, p_hi; empty outside boundary-line mode) and the
 * slow path's first test, the lines with their tolerance (x_lo, x_hi). */
typedef struct dp_ctg {
    const double *J;
    double x_min, inv_dx, p_lo, p_hi, x_lo, x_hi;
} dp_ctg;

/* At node i of a sub-block of n nodes, with the next states X[a*n + i] of
 * the m active controls (NaN: infeasible) and their costs cc[a] (`pair`:
 * the cost of each pair, cc[a*n + i]): the
 * minimum of cost + cost-to-go of stage k+1 over the controls, and the
 * extreme feasible next states. A pair between two finite nodes inside
 * the lines takes ctg()'s inline case (the same arithmetic), one
 * outside the lines none (+inf cannot lower the minimum), any other
 * cost_to_go_slow(). The scalar twin of stage_nodes_avx2. */
static void stage_node(const pt_dp *dp, int32_t k, const dp_ctg *g, const double *X, int32_t n, int32_t i,
                       const double *cc, bool pair, int32_t m, double *best, double *hi, double *lo)
{
    double b = HUGE_VAL, h = -HUGE_VAL, l = HUGE_VAL;
    const size_t cs = pair ? (size_t)n : 1, c0 = pair ? (size_t)i : 0;
    for (int32_t a = 0; a < m; ++a) {
        const double xn = X[(size_t)a * (size_t)n + (size_t)i], p = (xn - g->x_min) * g->inv_dx;
        const double ca = cc[(size_t)a * cs + c0];
        h = xn > h ? xn : h; /* NaN (infeasible) compares false */
        l = xn < l ? xn : l;
        if (p >= g->p_lo && p < g->p_hi) {
            const int32_t q = (int32_t)p;
            const double t = p - q, ja = g->J[q], jb = g->J[q + 1];
            if (ja < HUGE_VAL && jb < HUGE_VAL) {
                const double c = ca + (ja + t * (jb - ja));
                b = c < b ? c : b;
                continue;
            }
        } else if (!(xn >= g->x_lo && xn <= g->x_hi)) {
            continue;
        }
        const double c = ca + cost_to_go_slow(dp, k + 1, xn);
        b = c < b ? c : b;
    }
    best[i] = b;
    hi[i] = h;
    lo[i] = l;
}

#if DP_AVX2
/* stage_node for four nodes at a time (AVX2): per control one vector of
 * next states, the interpolation nodes loaded by index; lanes that need
 * cost_to_go_slow() (rare: next to a boundary line, or an infinite node)
 * take it one by one. The same operations in the same order per node, so
 * the same bits. Returns the number of nodes done (a multiple of 4). */
/* The stage's values of dp_ctg in vectors. */
typedef struct dp_ctg4 {
    __m256d x_min, inv_dx, p_lo, p_hi, x_lo, x_hi;
} dp_ctg4;

/* One control (next states xa[0..4), cost *ca, or with `pair` the costs
 * ca[0..4)) into the minima vb of four nodes: ctg()'s inline case
 * with masks; lanes that need cost_to_go_slow() take it one by one. */
__attribute__((target("avx2"), always_inline)) static inline __m256d
ctg_step_avx2(const pt_dp *dp, int32_t k, const dp_ctg4 *v, const double *J, const double *xa, const double *ca,
              __m256d vb, const bool finite, const bool pair)
{
    const __m256d inf = _mm256_set1_pd(HUGE_VAL);
    const __m256d x_min = v->x_min, inv_dx = v->inv_dx, p_lo = v->p_lo, p_hi = v->p_hi, x_lo = v->x_lo,
                  x_hi = v->x_hi;
    const __m256d xn = _mm256_loadu_pd(xa);
    const __m256d p = _mm256_mul_pd(_mm256_sub_pd(xn, x_min), inv_dx);
    const __m256d in = _mm256_and_pd(_mm256_cmp_pd(p, p_lo, _CMP_GE_OQ), _mm256_cmp_pd(p, p_hi, _CMP_LT_OQ));
    /* node index (truncation, as the cast); 0 in lanes outside */
    const __m128i q = _mm256_cvttpd_epi32(_mm256_and_pd(p, in));
    const __m256d t = _mm256_sub_pd(p, _mm256_cvtepi32_pd(q));
    /* (J[q], J[q+1]) of each lane in one load: [ja0 jb0 ja2 jb2], [ja1 jb1 ja3 jb3]
     * (the indices are >= 0: unsigned, no sign extension) */
    const __m256d j02 = _mm256_insertf128_pd(
        _mm256_castpd128_pd256(_mm_loadu_pd(J + (uint32_t)_mm_cvtsi128_si32(q))),
        _mm_loadu_pd(J + (uint32_t)_mm_extract_epi32(q, 2)), 1);
    const __m256d j13 = _mm256_insertf128_pd(
        _mm256_castpd128_pd256(_mm_loadu_pd(J + (uint32_t)_mm_extract_epi32(q, 1))),
        _mm_loadu_pd(J + (uint32_t)_mm_extract_epi32(q, 3)), 1);
    const __m256d ja = _mm256_unpacklo_pd(j02, j13), jb = _mm256_unpackhi_pd(j02, j13);
    /* the inline case: both nodes finite (known for the whole range when `finite`) */
    const __m256d ok = finite ? in
                              : _mm256_and_pd(in, _mm256_and_pd(_mm256_cmp_pd(ja, inf, _CMP_LT_OQ),
                                                                _mm256_cmp_pd(jb, inf, _CMP_LT_OQ)));
    const __m256d c = _mm256_add_pd(pair ? _mm256_loadu_pd(ca) : _mm256_broadcast_sd(ca),
                                    _mm256_add_pd(ja, _mm256_mul_pd(t, _mm256_sub_pd(jb, ja))));
    vb = _mm256_min_pd(_mm256_blendv_pd(inf, c, ok), vb); /* c < vb ? c : vb */
    const __m256d inside = _mm256_and_pd(_mm256_cmp_pd(xn, x_lo, _CMP_GE_OQ), _mm256_cmp_pd(xn, x_hi, _CMP_LE_OQ));
    /* the slow path: not the inline case, but in range or inside the lines */
    const int slow = _mm256_movemask_pd(finite ? _mm256_andnot_pd(in, inside)
                                               : _mm256_andnot_pd(ok, _mm256_or_pd(in, inside)));
    if (slow) {
        double b[4];
        _mm256_storeu_pd(b, vb);
        for (int r = 0; r < 4; ++r)
            if (slow >> r & 1) {
                const double cs = ca[pair ? r : 0] + cost_to_go_slow(dp, k + 1, xa[r]);
                b[r] = cs < b[r] ? cs : b[r];
            }
        vb = _mm256_loadu_pd(b);
    }
    return vb;
}

__attribute__((target("avx2"), always_inline)) static inline int32_t
stage_nodes_avx2_(const pt_dp *dp, int32_t k, const dp_ctg *g, const double *X, int32_t n, const double *cc, int32_t m,
                  double *best, double *hi, double *lo, const bool finite, const bool pair)
{
    const __m256d x_min = _mm256_set1_pd(g->x_min), inv_dx = _mm256_set1_pd(g->inv_dx);
    const __m256d p_lo = _mm256_set1_pd(g->p_lo), p_hi = _mm256_set1_pd(g->p_hi);
    const __m256d x_lo = _mm256_set1_pd(g->x_lo), x_hi = _mm256_set1_pd(g->x_hi);
    const __m256d inf = _mm256_set1_pd(HUGE_VAL), ninf = _mm256_set1_pd(-HUGE_VAL);
    const dp_ctg4 v = {x_min, inv_dx, p_lo, p_hi, x_lo, x_hi};
    int32_t i = 0;
    for (; i + 4 <= n; i += 4) {
        /* the extremes, two controls a step (a maximum, a minimum are exact
         * in any order) */
        __m256d vb = inf, vh = ninf, vl = inf, vh1 = ninf, vl1 = inf;
        const double *xi = X + i;
        int32_t a = 0;
        for (; a + 2 <= m; a += 2) {
            const __m256d x0 = _mm256_loadu_pd(xi + (size_t)a * (size_t)n);
            const __m256d x1 = _mm256_loadu_pd(xi + (size_t)(a + 1) * (size_t)n);
            vh = _mm256_max_pd(x0, vh); /* xn > vh ? xn : vh: NaN keeps vh */
            vl = _mm256_min_pd(x0, vl);
            vh1 = _mm256_max_pd(x1, vh1);
            vl1 = _mm256_min_pd(x1, vl1);
        }
        if (a < m) {
            const __m256d x0 = _mm256_loadu_pd(xi + (size_t)a * (size_t)n);
            vh = _mm256_max_pd(x0, vh);
            vl = _mm256_min_pd(x0, vl);
        }
        vh = _mm256_max_pd(vh1, vh);
        vl = _mm256_min_pd(vl1, vl);
        _mm256_storeu_pd(hi + i, vh);
        _mm256_storeu_pd(lo + i, vl);
        /* nodes whose feasible next states are all below the low line or
         * all above the high line, and off the interpolation range (p is
         * monotone in xn): +inf without the interpolation (often a third
         * of the grid) */
        const __m256d ph = _mm256_mul_pd(_mm256_sub_pd(vh, x_min), inv_dx);
        const __m256d pl = _mm256_mul_pd(_mm256_sub_pd(vl, x_min), inv_dx);
        const __m256d below = _mm256_and_pd(_mm256_cmp_pd(vh, x_lo, _CMP_LT_OQ), _mm256_cmp_pd(ph, p_lo, _CMP_LT_OQ));
        const __m256d above = _mm256_and_pd(_mm256_cmp_pd(vl, x_hi, _CMP_GT_OQ), _mm256_cmp_pd(pl, p_hi, _CMP_GE_OQ));
        if (_mm256_movemask_pd(_mm256_or_pd(below, above)) == 15) {
            _mm256_storeu_pd(best + i, inf);
            continue;
        }
        /* two controls a step, two minima (exact in any order) */
        __m256d vb1 = inf;
        /* the cost of control a: cc[a], or with `pair` cc[a*n + i..] */
        const double *ci = pair ? cc + i : cc;
        const size_t cs = pair ? (size_t)n : 1;
        for (a = 0; a + 2 <= m; a += 2) {
            vb = ctg_step_avx2(dp, k, &v, g->J, xi + (size_t)a * (size_t)n, ci + (size_t)a * cs, vb, finite, pair);
            vb1 = ctg_step_avx2(dp, k, &v, g->J, xi + (size_t)(a + 1) * (size_t)n, ci + (size_t)(a + 1) * cs, vb1,
                                finite, pair);
        }
        if (a < m)
            vb = ctg_step_avx2(dp, k, &v, g->J, xi + (size_t)a * (size_t)n, ci + (size_t)a * cs, vb, finite, pair);
        vb = _mm256_min_pd(vb1, vb);
        _mm256_storeu_pd(best + i, vb);
    }
    return i;
}

/* stage_nodes_avx2_ specialised: `finite` tells that the cost-to-go is
 * finite at every node i_lo..i_hi of stage k+1 (the usual case), so the
 * inline case needs no test of the two nodes; `pair`: a cost per pair. */
__attribute__((target("avx2"))) static int32_t stage_nodes_avx2(const pt_dp *dp, int32_t k, const dp_ctg *g,
                                                                 const double *X, int32_t n, const double *cc,
                                                                 int32_t m, double *best, double *hi, double *lo,
                                                                 bool finite, bool pair)
{
    if (pair)
        return finite ? stage_nodes_avx2_(dp, k, g, X, n, cc, m, best, hi, lo, true, true)
                      : stage_nodes_avx2_(dp, k, g, X, n, cc, m, best, hi, lo, false, true);
    return finite ? stage_nodes_avx2_(dp, k, g, X, n, cc, m, best, hi, lo, true, false)
                  : stage_nodes_avx2_(dp, k, g, X, n, cc, m, best, hi, lo, false, false);
}
#endif

/* The values of stage k+1's cost-to-go the minimum needs (dp_ctg), and
 * whether it is finite at every node of the inline case's range: i_lo..i_hi
 * inside the lines; without lines the whole grid, where ctg_slow() gives
 * the same a + t (b - a) for p in [0, n_x - 1) between finite nodes (its
 * index clamps change nothing there), and outside the bounds the slow path
 * keeps the penalty or +inf (x_lo, x_hi infinite: never skipped). */
static dp_ctg stage_ctg(const pt_dp *dp, int32_t k, bool *finite)
{
    const bool lines = dp->handling == PT_DP_BOUNDARY_LINE;
    const double eps = 1e-9 * dp->dx;
    const int32_t i_lo = lines ? dp->i_lo[k + 1] : 0, i_hi = lines ? dp->i_hi[k + 1] : dp->n_x - 1;
    const dp_ctg g = {J_row(dp, k + 1, 0),
                      dp->g_lo[k + 1],
                      dp->g_inv[k + 1],
                      i_lo,
                      i_hi,
                      lines ? dp->b_lo[k + 1] - eps : -HUGE_VAL,
                      lines ? dp->b_hi[k + 1] + eps : HUGE_VAL};
    *finite = true;
    for (int32_t i = i_lo; i <= i_hi; ++i) *finite = *finite && g.J[i] < HUGE_VAL;
    return g;
}

/* The minimum of stage k over m controls at the n nodes of a sub-block
 * (stage_node's layout), into best/hi/lo[0..n), then the penalty cap:
 * four nodes at a time with AVX2, the scalar twin for the tail and without
 * it (the same bits). Skipped or infeasible controls under PT_DP_PENALTY
 * would offer the penalty, which the cap gives as well. */
static void stage_min(const pt_dp *dp, int32_t k, const dp_ctg *g, bool finite, const double *X, int32_t n,
                      const double *cc, bool pair, int32_t m, double *best, double *hi, double *lo)
{
    int32_t i = 0;
#if DP_AVX2
    if (!dp->scalar && __builtin_cpu_supports("avx2"))
        i = stage_nodes_avx2(dp, k, g, X, n, cc, m, best, hi, lo, finite, pair);
#else
    (void)finite;
#endif
    for (; i < n; ++i) stage_node(dp, k, g, X, n, i, cc, pair, m, best, hi, lo);
    if (dp->handling == PT_DP_PENALTY)
        for (i = 0; i < n; ++i) best[i] = best[i] > dp->penalty ? dp->penalty : best[i];
}

/* Nodes per sub-block of the built-in route: the next states of m
 * controls within DP_FAST_BLOCK_BYTES, a multiple of 4. */
static int32_t fast_block_size(int32_t m, int32_t nb)
{
    int32_t bs = m > 0 ? (int32_t)(DP_FAST_BLOCK_BYTES / sizeof(double)) / m : nb;
    return bs < 4 ? 4 : bs & ~3;
}

/* The built-in model route of stage_block, nodes [i0, i0+nb): per
 * sub-block the model's next states of every active control
 * (control-major, in this block's part of the buffers), then per node the
 * minimum over the controls in their order: the values of the callback
 * route. */
static void mark_nan(const pt_dp *dp, double *xn, const double *c, const int32_t *inf, size_t n);

/* The built-in model's next states of the m active controls of stage k at
 * nodes [b0, b0+n) into X (pair a*n + i, NaN where infeasible): the fixed
 * grid's tables (next_nodes), or on PT_DP_GRID_LINES' grid the model at
 * those states (eval, its codes into F). */
static void fast_next(pt_dp *dp, int32_t k, int32_t m, const double *nodes, int32_t b0, int32_t n, double *X,
                      int32_t *F)
{
    if (m <= 0) return;
    if (dp->grid != PT_DP_GRID_LINES) {
        dp->fast.next_nodes(X, k, b0, n, dp->fast.ud);
        return;
    }
    memset(F, 0, (size_t)m * (size_t)n * sizeof *F);
    dp->fast.eval(X, NULL, F, k, nodes + b0, n, -1, false, dp->fast.ud);
    mark_nan(dp, X, NULL, F, (size_t)m * (size_t)n);
}

static void stage_block_fast(pt_dp *dp, int32_t k, int32_t i0, int32_t nb, const double *nodes)
{
    const int32_t *idx;
    const int32_t m = dp->fast.active(&idx, k, dp->fast.ud);
    const double *cc = dp->fast.costs(k, dp->fast.ud);
    double *X = dp->bxn + (size_t)i0 * (size_t)dp->n_u; /* room for nb * n_u pairs */
    int32_t *F = dp->binf + (size_t)i0 * (size_t)dp->n_u;
    double *Jk = J_row(dp, k, 0);
    bool finite;
    const dp_ctg g = stage_ctg(dp, k, &finite);
    const int32_t bs = fast_block_size(m, nb);
    for (int32_t b0 = i0; b0 < i0 + nb; b0 += bs) {
        const int32_t n = b0 + bs <= i0 + nb ? bs : i0 + nb - b0;
        fast_next(dp, k, m, nodes, b0, n, X, F);
        stage_min(dp, k, &g, finite, X, n, cc, false, m, Jk + b0, dp->n_max + b0, dp->n_min + b0);
    }
}

/* With a discrete state: per node the best cost per next mode over the
 * feasible pairs, then every mode's cost-to-go (combine_modes). Pairs of
 * node i are at a*stride + i (a the output's position, idx[a] its control,
 * NULL: a itself); costs at cc[a*cstride + i]; infeasible where binf is
 * nonzero (binf NULL: where the next state is NaN). */
static void reduce_node_modes(pt_dp *dp, int32_t k, int32_t i_node, const double *bxn, const double *cc,
                              size_t cstride, const int32_t *binf, size_t stride, int32_t m, const int32_t *idx)
{
    double best_e[DP_MAX_MODES];
    double hi = -HUGE_VAL, lo = HUGE_VAL;
    const int32_t *cm = dp->cmode + (size_t)k * (size_t)dp->cmode_stride;
    for (int32_t e = 0; e < dp->n_d; ++e) best_e[e] = HUGE_VAL;
    for (int32_t a = 0; a < m; ++a) {
        size_t p = (size_t)a * stride;
        double xn = bxn[p];
        if (binf ? binf[p] != 0 : !(xn == xn)) continue;
        hi = xn > hi ? xn : hi;
        lo = xn < lo ? xn : lo;
        int32_t e = cm[idx ? idx[a] : a];
        double c = cc[(size_t)a * cstride] + ctg(dp, k + 1, e, xn);
        best_e[e] = c < best_e[e] ? c : best_e[e];
    }
    combine_modes(dp, best_e, J_row(dp, k, 0) + i_node, (size_t)dp->n_x);
    dp->n_max[i_node] = hi;
    dp->n_min[i_node] = lo;
}

/* The callback route's block with a discrete state (pairs j*nb + i). */
static void stage_block_modes(pt_dp *dp, int32_t k, int32_t i0, int32_t nb, const double *bxn, const double *bc,
                              const int32_t *binf)
{
    for (int32_t i = 0; i < nb; ++i)
        reduce_node_modes(dp, k, i0 + i, bxn + i, bc + i, (size_t)nb, binf + i, (size_t)nb, dp->n_u, NULL);
}

/* The built-in route's block with a discrete state: next states per
 * sub-block of nodes (as stage_block_fast), then node by node. */
static void stage_block_fast_modes(pt_dp *dp, int32_t k, int32_t i0, int32_t nb, const double *nodes)
{
    const int32_t *idx;
    const int32_t m = dp->fast.active(&idx, k, dp->fast.ud);
    const double *cc = dp->fast.costs(k, dp->fast.ud);
    double *X = dp->bxn + (size_t)i0 * (size_t)dp->n_u;
    int32_t *F = dp->binf + (size_t)i0 * (size_t)dp->n_u;
    const int32_t bs = fast_block_size(m, nb);
    for (int32_t b0 = i0; b0 < i0 + nb; b0 += bs) {
        const int32_t n = b0 + bs <= i0 + nb ? bs : i0 + nb - b0;
        fast_next(dp, k, m, nodes, b0, n, X, F);
        for (int32_t i = 0; i < n; ++i) reduce_node_modes(dp, k, b0 + i, X + i, cc, 1, NULL, (size_t)n, m, idx);
    }
}

/* ---- the fast public interface (pt_dp_set_callbacks) --------------------- */

/* The plan of stage k: the stage call, then its feasible controls and their
 * fixed costs (a control whose fixed cost is not finite is infeasible).
 * Once per stage while the plan is current. False if the model cancels. */
static bool plan_stage(pt_dp *dp, int32_t k)
{
    if (!dp->has_cb || dp->plan_k == k) return true;
    int32_t fixed = 0;
    for (int32_t j = 0; j < dp->n_u; ++j) dp->plan_mask[j] = 1;
    if (dp->cb_stage && dp->cb_stage(dp->plan_mask, dp->plan_cost, &fixed, k, dp->n_u, dp->cb_ud) != 0) return false;
    int32_t m = 0;
    for (int32_t j = 0; j < dp->n_u; ++j) {
        if (!dp->plan_mask[j] || (fixed && !isfinite(dp->plan_cost[j]))) continue;
        dp->plan_idx[m] = j;
        if (fixed) dp->plan_cc[m] = dp->plan_cost[j];
        ++m;
    }
    dp->plan_m = m;
    dp->plan_fixed = fixed != 0;
    dp->plan_k = k;
    return true;
}

/* Outputs of n pairs from the model: infeasible (code, non-finite next
 * state or cost; c NULL: fixed costs, finite) as NaN next state, the code
 * -1 where the model gave none. */
static void mark_pairs(double *xn, const double *c, int32_t *inf, size_t n)
{
    for (size_t p = 0; p < n; ++p) {
        if (inf[p] == 0 && !(isfinite(xn[p]) && (!c || isfinite(c[p])))) inf[p] = -1;
        if (inf[p]) xn[p] = (double)NAN;
    }
}

/* mark_pairs' next states only (the backward pass reads no codes); AVX2
 * four pairs at a time, then the scalar twin. */
static inline void mark_nan_scalar(double *xn, const double *c, const int32_t *inf, size_t p, size_t n)
{
    for (; p < n; ++p)
        if (inf[p] != 0 || !isfinite(xn[p]) || (c && !isfinite(c[p]))) xn[p] = (double)NAN;
}

#if DP_AVX2
__attribute__((target("avx2"))) static size_t mark_nan_avx2(double *xn, const double *c, const int32_t *inf, size_t n)
{
    const __m256d zero = _mm256_setzero_pd(), nan = _mm256_set1_pd((double)NAN);
    size_t p = 0;
    for (; p + 4 <= n; p += 4) {
        const __m256d v = _mm256_loadu_pd(xn + p);
        __m256d ok = _mm256_cmp_pd(_mm256_sub_pd(v, v), zero, _CMP_EQ_OQ); /* v - v == 0: finite */
        if (c) {
            const __m256d w = _mm256_loadu_pd(c + p);
            ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_sub_pd(w, w), zero, _CMP_EQ_OQ));
        }
        const __m128i f = _mm_cmpeq_epi32(_mm_loadu_si128((const __m128i *)(const void *)(inf + p)), _mm_setzero_si128());
        ok = _mm256_and_pd(ok, _mm256_castsi256_pd(_mm256_cvtepi32_epi64(f)));
        _mm256_storeu_pd(xn + p, _mm256_blendv_pd(nan, v, ok));
    }
    return p;
}
#endif

static void mark_nan(const pt_dp *dp, double *xn, const double *c, const int32_t *inf, size_t n)
{
    size_t p = 0;
#if DP_AVX2
    if (!dp->scalar && __builtin_cpu_supports("avx2")) p = mark_nan_avx2(xn, c, inf, n);
#else
    (void)dp;
#endif
    mark_nan_scalar(xn, c, inf, p, n);
}

/* The run call's node0 for the nodes from i: -1 on PT_DP_GRID_LINES' grid,
 * whose states are no fixed nodes. */
static inline int32_t node0(const pt_dp *dp, int32_t i) { return dp->grid == PT_DP_GRID_LINES ? -1 : i; }

/* One run call: control j at states x[0..n) (grid nodes from node0, or -1). */
static bool run_cb(pt_dp *dp, int32_t k, int32_t j, const double *x, int32_t node0, int32_t n, double *xn, double *c,
                   int32_t *inf)
{
    memset(inf, 0, (size_t)n * sizeof *inf);
    return dp->cb_run(xn, dp->plan_fixed ? NULL : c, inf, k, j, dp->uj + (size_t)j * (size_t)dp->n_c, x, node0, n,
                      dp->cb_ud) == 0;
}

/* The backward pass's block of nodes [i0, i0+nb) through the run call: per
 * sub-block (as stage_block_fast) one call per feasible control, then the
 * minimum of the built-in route (or the modes' reduction). */
static bool stage_block_cb(pt_dp *dp, int32_t k, int32_t i0, int32_t nb, const double *nodes)
{
    const int32_t m = dp->plan_m, *idx = dp->plan_idx;
    const bool fixed = dp->plan_fixed;
    const size_t base = (size_t)i0 * (size_t)dp->n_u; /* room for nb * n_u pairs */
    double *X = dp->bxn + base, *C = dp->bc + base;
    int32_t *F = dp->binf + base;
    double *Jk = J_row(dp, k, 0);
    bool finite;
    const dp_ctg g = stage_ctg(dp, k, &finite);
    const int32_t bs = fast_block_size(m, nb);
    for (int32_t b0 = i0; b0 < i0 + nb; b0 += bs) {
        const int32_t n = b0 + bs <= i0 + nb ? bs : i0 + nb - b0;
        for (int32_t a = 0; a < m; ++a) {
            size_t o = (size_t)a * (size_t)n;
            if (!run_cb(dp, k, idx[a], nodes + b0, node0(dp, b0), n, X + o, C + o, F + o)) return false;
        }
        mark_nan(dp, X, fixed ? NULL : C, F, (size_t)m * (size_t)n);
        if (dp->n_d > 1) {
            for (int32_t i = 0; i < n; ++i)
                reduce_node_modes(dp, k, b0 + i, X + i, fixed ? dp->plan_cc : C + i, fixed ? 1 : (size_t)n, NULL,
                                  (size_t)n, m, idx);
            continue;
        }
        stage_min(dp, k, &g, finite, X, n, fixed ? dp->plan_cc : C, !fixed, m, Jk + b0, dp->n_max + b0,
                  dp->n_min + b0);
    }
    return true;
}

/* The feasible controls of stage k at one state x into the spare row (a
 * points call, or a run call per control). */
static bool eval_row_cb(pt_dp *dp, int32_t k, double x, size_t off)
{
    const int32_t m = dp->plan_m;
    double *xn = dp->bxn + off, *c = dp->bc + off, *xs = dp->bx + off;
    int32_t *inf = dp->binf + off;
    if (dp->cb_points) {
        for (int32_t a = 0; a < m; ++a) xs[a] = x;
        memset(inf, 0, (size_t)m * sizeof *inf);
        if (m > 0 && dp->cb_points(xn, dp->plan_fixed ? NULL : c, inf, k, dp->plan_idx, xs, m, dp->cb_ud) != 0)
            return false;
    } else {
        for (int32_t a = 0; a < m; ++a)
            if (!run_cb(dp, k, dp->plan_idx[a], &x, -1, 1, xn + a, c + a, inf + a)) return false;
    }
    if (dp->plan_fixed) memcpy(c, dp->plan_cc, (size_t)m * sizeof *c);
    mark_pairs(xn, c, inf, (size_t)m);
    return true;
}

/* The parts of a stage's grid (stage_block): one alone; with several
 * workers DP_PARTS_PER_WORKER each, of at least DP_PART_NODES nodes, claimed
 * by whichever worker is free (dp_pool.h). Any split gives the same bits:
 * every node's arithmetic is its own. */
#define DP_PARTS_PER_WORKER 4
#define DP_PART_NODES 32
static int stage_parts(const pt_dp *dp, const pt_pool *pool)
{
    const int w = pt__pool_workers(pool);
    if (w <= 1) return 1;
    int parts = w * DP_PARTS_PER_WORKER, most = dp->n_x / DP_PART_NODES;
    if (parts > most) parts = most;
    return parts < w ? w : parts;
}

static void stage_block(void *ctx, int part, int parts)
{
    stage_job *job = ctx;
    pt_dp *dp = job->dp;
    int b0, b1;
    pt__pool_share(part, parts, job->i1 - job->i0, &b0, &b1);
    int32_t i0 = job->i0 + b0, nb = b1 - b0;
    if (nb <= 0) return;
    if (dp->has_cb) {
        if (!stage_block_cb(dp, job->k, i0, nb, job->nodes)) job->cancelled = true;
        return;
    }
    if (dp->has_fast) {
        if (dp->n_d > 1) stage_block_fast_modes(dp, job->k, i0, nb, job->nodes);
        else stage_block_fast(dp, job->k, i0, nb, job->nodes);
        return;
    }
    size_t off = (size_t)i0 * (size_t)dp->n_u;
    if (job->fill) {
        double *xs = job->nodes + i0;
        for (int32_t i = 0; i < nb; ++i) xs[i] = grid_at(dp, job->k, i0 + i);
        fill_inputs(dp, xs, nb, off);
    }
    if (!run_model(dp, job->k, nb, off)) {
        job->cancelled = true;
        return;
    }
    double *bxn = dp->bxn + off, *bc = dp->bc + off;
    const int32_t *binf = dp->binf + off;
    if (dp->n_d > 1) {
        stage_block_modes(dp, job->k, i0, nb, bxn, bc, binf);
        return;
    }
    /* the built-in route's minimum over every control with a cost per pair */
    const size_t n = (size_t)nb * (size_t)dp->n_u;
    for (size_t p = 0; p < n; ++p)
        if (binf[p]) bxn[p] = (double)NAN;
    bool finite;
    const dp_ctg g = stage_ctg(dp, job->k, &finite);
    stage_min(dp, job->k, &g, finite, bxn, nb, bc, true, dp->n_u, J_row(dp, job->k, 0) + i0, dp->n_max + i0,
              dp->n_min + i0);
}

/* The most frequent positive infeasibility code of stage k over the grid. */
static int32_t dominant_reason(pt_dp *dp, int32_t k, double *nodes)
{
    for (int32_t i = 0; i < dp->n_x; ++i) nodes[i] = dp->x_min + i * dp->dx;
    size_t n = (size_t)dp->n_x * (size_t)dp->n_u;
    if (dp->has_cb) { /* the feasible controls of the stage */
        if (!plan_stage(dp, k)) return 0;
        n = (size_t)dp->n_x * (size_t)dp->plan_m;
        for (int32_t a = 0; a < dp->plan_m; ++a) {
            size_t o = (size_t)a * (size_t)dp->n_x;
            if (!run_cb(dp, k, dp->plan_idx[a], nodes, node0(dp, 0), dp->n_x, dp->bxn + o, dp->bc + o, dp->binf + o)) return 0;
        }
    } else if (dp->has_fast) {
        dp->fast.eval(dp->bxn, dp->bc, dp->binf, k, nodes, dp->n_x, 0, true, dp->fast.ud);
    } else if (!eval_pairs(dp, k, nodes, dp->n_x, 0)) {
        return 0;
    }
    int32_t best = 0;
    size_t best_count = 0;
    for (size_t p = 0; p < n; ++p) {
        int32_t r = dp->binf[p];
        if (r <= 0 || r == best) continue;
        size_t count = 0;
        for (size_t q = 0; q < n; ++q) count += dp->binf[q] == r;
        if (count > best_count) {
            best_count = count;
            best = r;
        }
    }
    return best;
}

static pt_status fail_infeasible(pt_dp *dp, int32_t stage, double *nodes, const char *why)
{
    dp->infeasible_known = true;
    dp->inf_stage = stage;
    dp->inf_reason = stage >= 0 && stage < dp->stages ? dominant_reason(dp, stage, nodes) : 0;
    return pt__error(PT_E_INFEASIBLE, "dp: infeasible at stage %d: %s (most frequent model infeasibility code there: %d)",
                    stage, why, dp->inf_reason);
}

/* Cost-to-go storage. Every row (one stage: n_d * n_x doubles) is kept
 * when the whole fits in PT_DP_MEMORY_LIMIT with the rest of the solver;
 * else rows are kept at checkpoints (every ck stages, and stage N) and the
 * rows between two checkpoints live in one segment buffer: the backward
 * pass fills it segment by segment, and the forward pass recomputes a
 * segment from the checkpoint that ends it (the same arithmetic, so the
 * same values) before it enters it. Memory O((N/ck + ck) rows), time one
 * more backward pass; ck = ceil(sqrt(N)) minimises the rows. */
static bool is_checkpoint(const pt_dp *dp, int32_t s)
{
    return dp->ck == 0 || s % dp->ck == 0 || s == dp->stages;
}

static bool row_resident(const pt_dp *dp, int32_t s)
{
    return is_checkpoint(dp, s) || s / dp->ck == dp->seg_valid;
}

/* The handle with its controls (u, uj) and the stage plan's arrays. */
static size_t handle_bytes(const pt_dp *dp)
{
    size_t nu = (size_t)dp->n_u;
    return sizeof *dp + 2 * nu * (size_t)dp->n_c * sizeof(double) + nu * (2 * sizeof(double) + 4 * sizeof(int32_t));
}

static pt_status allocate(pt_dp *dp)
{
    size_t S = (size_t)dp->stages + 1, nx = (size_t)dp->n_x, nu = (size_t)dp->n_u, nd = (size_t)dp->n_d;
    if (nx * nd > ((size_t)1 << 40) / S || nx * nu > ((size_t)1 << 34))
        return pt__error(PT_E_LIMIT, "dp: %zu stages x %zu states x %zu controls is too large", S, nx, nu);
    dp->buf_pairs = (nx + 2) * nu; /* the stage's pairs, then two states' for the lines */
    const size_t row = nd * nx * sizeof(double);
    size_t modes = nd > 1 ? nd * nd * sizeof(double) + (dp->cmode_stride ? S - 1 : 1) * nu * sizeof(int32_t) : 0;
    size_t fixed = handle_bytes(dp) + modes + S * sizeof(double *) +
                   S * (5 * sizeof(double) + 2 * nd * sizeof(double) + 2 * sizeof(int32_t)) +
                   3 * nx * sizeof(double) + dp->buf_pairs * ((3 + (size_t)dp->n_c) * sizeof(double) + sizeof(int32_t)) +
                   S * (2 * sizeof(double) + 2 * sizeof(int32_t));
    size_t rows = S, seg_rows = 0;
    dp->ck = 0;
    dp->seg_valid = -1;
    const double limit = dp->mem_limit;
    if (limit > 0 && (double)(fixed + S * row) > limit && dp->stages > 2) {
        int32_t ck = (int32_t)ceil(sqrt((double)dp->stages));
        dp->ck = ck;
        rows = (size_t)(dp->stages / ck) + 1 + (dp->stages % ck != 0);
        seg_rows = (size_t)ck;
    }
    /* the storage of the last solve serves again if the sizes are the same */
    const size_t key[6] = {S, nx, nd, rows, seg_rows, (size_t)dp->ck};
    if (dp->J && memcmp(key, dp->key, sizeof key) == 0) {
        dp->bytes = fixed + (rows + seg_rows) * row;
        return PT_OK;
    }
    free_solution(dp);
    if (limit > 0 && (double)(fixed + (rows + seg_rows) * row) > limit) {
        char a[32];
        dp->ck = 0;
        return pt__error(PT_E_LIMIT,
                        "dp: %zu stages x %zu modes x %zu states need %zu bytes even with checkpoints, above "
                        "PT_DP_MEMORY_LIMIT = %s",
                        S - 1, nd, nx, fixed + (rows + seg_rows) * row, pt__fmt_double(a, limit));
    }
    dp->J = malloc(rows * row);
    dp->seg = seg_rows ? malloc(seg_rows * row) : NULL;
    dp->Jrow = malloc(S * sizeof *dp->Jrow);
    dp->b_lo = malloc(S * sizeof(double));
    dp->g_lo = malloc(S * sizeof(double));
    dp->g_dx = malloc(S * sizeof(double));
    dp->g_inv = malloc(S * sizeof(double));
    dp->b_hi = malloc(S * sizeof(double));
    dp->J_lo = malloc(S * nd * sizeof(double));
    dp->J_hi = malloc(S * nd * sizeof(double));
    dp->i_lo = malloc(S * sizeof(int32_t));
    dp->i_hi = malloc(S * sizeof(int32_t));
    dp->n_max = malloc(nx * sizeof(double));
    dp->n_min = malloc(nx * sizeof(double));
    dp->bx = malloc(dp->buf_pairs * sizeof(double));
    dp->bu = malloc(dp->buf_pairs * (size_t)dp->n_c * sizeof(double));
    dp->bxn = malloc(dp->buf_pairs * sizeof(double));
    dp->bc = malloc(dp->buf_pairs * sizeof(double));
    dp->binf = malloc(dp->buf_pairs * sizeof(int32_t));
    dp->traj_x = malloc(S * sizeof(double));
    dp->traj_c = malloc(S * sizeof(double));
    dp->traj_u = malloc(S * sizeof(int32_t));
    dp->traj_d = malloc(S * sizeof(int32_t));
    if (!dp->J || (seg_rows && !dp->seg) || !dp->Jrow || !dp->b_lo || !dp->b_hi || !dp->g_lo || !dp->g_dx || !dp->g_inv || !dp->J_lo || !dp->J_hi ||
        !dp->i_lo || !dp->i_hi || !dp->n_max || !dp->n_min || !dp->bx || !dp->bu || !dp->bxn || !dp->bc ||
        !dp->binf || !dp->traj_x || !dp->traj_c || !dp->traj_u || !dp->traj_d) {
        free_solution(dp);
        return pt__error(PT_E_NOMEM, "dp: out of memory for %zu stages x %zu states", S, nx);
    }
    for (size_t k = 0, c = 0; k < S; ++k) /* checkpoint rows in order, the others in the segment buffer */
        dp->Jrow[k] = is_checkpoint(dp, (int32_t)k) ? dp->J + (c++) * nd * nx
                                                     : dp->seg + (k % (size_t)dp->ck) * nd * nx;
    dp->bytes = fixed + (rows + seg_rows) * row;
    memcpy(dp->key, key, sizeof key);
    ++dp->allocs;
    return PT_OK;
}

static pt_status check_setup(pt_dp *dp, double *f_lo, double *f_hi)
{
    char a[32], b[32], c[32];
    if (!dp->model && !dp->has_fast && !dp->has_cb) return pt__error(PT_E_STATE, "dp: no model set (pt_dp_set_model)");
    if (!(dp->x_max > dp->x_min))
        return pt__error(PT_E_RANGE, "dp: PT_DP_STATE_MAX (%s) must exceed PT_DP_STATE_MIN (%s)",
                        pt__fmt_double(a, dp->x_max), pt__fmt_double(b, dp->x_min));
    if (!(dp->x0 >= dp->x_min && dp->x0 <= dp->x_max))
        return pt__error(PT_E_RANGE, "dp: PT_DP_STATE_INITIAL = %s is outside the state bounds [%s, %s]",
                        pt__fmt_double(a, dp->x0), pt__fmt_double(b, dp->x_min), pt__fmt_double(c, dp->x_max));
    if (dp->d0 >= dp->n_d)
        return pt__error(PT_E_RANGE, "dp: PT_DP_MODE_INITIAL = %d is not a mode (modes 0..%d, or -1: free)", dp->d0,
                        dp->n_d - 1);
    dp->dx = (dp->x_max - dp->x_min) / (dp->n_x - 1);
    dp->inv_dx = 1.0 / dp->dx;
    double lo = isnan(dp->f_min) ? dp->x_min : dp->f_min, hi = isnan(dp->f_max) ? dp->x_max : dp->f_max;
    if (lo > hi)
        return pt__error(PT_E_RANGE, "dp: PT_DP_FINAL_MIN (%s) exceeds PT_DP_FINAL_MAX (%s)", pt__fmt_double(a, lo),
                        pt__fmt_double(b, hi));
    if (lo == hi) {
        double tol = isnan(dp->f_tol) ? 0.5 * dp->dx : dp->f_tol;
        lo -= tol;
        hi += tol;
    }
    if (lo < dp->x_min) lo = dp->x_min;
    if (hi > dp->x_max) hi = dp->x_max;
    if (!(lo <= hi))
        return pt__error(PT_E_RANGE, "dp: the final window does not intersect the state bounds [%s, %s]",
                        pt__fmt_double(a, dp->x_min), pt__fmt_double(b, dp->x_max));
    if (dp->grid == PT_DP_GRID_LINES && dp->handling != PT_DP_BOUNDARY_LINE)
        return pt__error(PT_E_RANGE,
                        "dp: PT_DP_GRID = PT_DP_GRID_LINES follows the boundary lines and needs "
                        "PT_DP_INFEASIBLE_HANDLING = PT_DP_BOUNDARY_LINE (0), got %d (pt_dpmodel: PT_DPM_GRID, "
                        "PT_DPM_INFEASIBLE_HANDLING)", dp->handling);
    /* into a single state, the states that reach it with finitely many
     * controls are isolated points, not the interval between the lines that
     * the lines' grid fills with nodes */
    if (dp->grid == PT_DP_GRID_LINES && !(hi > lo))
        return pt__error(PT_E_RANGE,
                        "dp: PT_DP_GRID = PT_DP_GRID_LINES needs a final window of positive width, got the single "
                        "state %s (PT_DP_FINAL_TOLERANCE > 0 widens an equality window)", pt__fmt_double(a, lo));
    *f_lo = lo;
    *f_hi = hi;
    return PT_OK;
}

static void final_stage(pt_dp *dp, double f_lo, double f_hi)
{
    int32_t N = dp->stages;
    double outside = dp->handling == PT_DP_PENALTY ? dp->penalty : HUGE_VAL;
    const double eps = 1e-9 * dp->dx;
    dp->b_lo[N] = f_lo;
    dp->b_hi[N] = f_hi;
    set_grid(dp, N);
    for (int32_t d = 0; d < dp->n_d; ++d) { /* no terminal cost on the mode */
        double *JN = J_row(dp, N, d);
        for (int32_t i = 0; i < dp->n_x; ++i) {
            double x = grid_at(dp, N, i);
            JN[i] = (x >= f_lo - eps && x <= f_hi + eps) ? 0.0 : outside;
        }
        dp->J_lo[line_at(dp, N, d)] = dp->J_hi[line_at(dp, N, d)] = 0.0;
    }
    set_node_range(dp, N);
}

/* The boundary lines of stage k (and their costs), or the failure. */
static pt_status stage_lines(pt_dp *dp, int32_t k, double *nodes)
{
    bool reach_lo = false, reach_hi = false;
    double xl = 0, xh = 0;
    double *jl = dp->J_lo + line_at(dp, k, 0), *jh = dp->J_hi + line_at(dp, k, 0);
    if (!boundary_lines(dp, k, &xl, jl, &reach_lo, &xh, jh, &reach_hi))
        return pt__error(PT_E_CANCELLED, "dp: cancelled by the model at stage %d", k);
    if (!reach_lo || !reach_hi || xl > xh) {
        /* on the lines' grid, nodes between the lines of stage k+1 that
         * cannot reach the window break its premise (say so) */
        bool holes = false;
        if (dp->grid == PT_DP_GRID_LINES)
            for (int32_t i = dp->i_lo[k + 1]; i <= dp->i_hi[k + 1]; ++i) holes = holes || !(J_row(dp, k + 1, 0)[i] < HUGE_VAL);
        return fail_infeasible(dp, k, nodes,
                               holes ? "no state can reach the states from which the final window is reachable; "
                                       "PT_DP_GRID_LINES: some nodes between the next stage's lines cannot reach it "
                                       "(the states that can are no interval, e.g. control steps wider than the "
                                       "window), so its lines may be lost: PT_DP_GRID_FIXED may solve it"
                                     : "no state can reach the states from which the final window is reachable");
    }
    dp->b_lo[k] = xl;
    dp->b_hi[k] = xh;
    return PT_OK;
}

/* The node states of stage k into nodes[] (PT_DP_GRID_LINES; the fixed
 * grid's are set once per solve). */
static void stage_nodes(const pt_dp *dp, int32_t k, double *nodes)
{
    if (dp->grid == PT_DP_GRID_LINES)
        for (int32_t i = 0; i < dp->n_x; ++i) nodes[i] = grid_at(dp, k, i);
}

static pt_status backward(pt_dp *dp, pt_pool *pool, double *nodes)
{
    const bool lines = dp->handling == PT_DP_BOUNDARY_LINE, moving = dp->grid == PT_DP_GRID_LINES;
    for (int32_t k = dp->stages - 1; k >= 0; --k) {
        /* every node: model, cost-to-go, extreme next states (outside the
         * boundary lines no next state is inside them, so J is inf there).
         * The fixed grid's inputs are the same at every stage: filled once;
         * the lines' grid needs the lines of the stage first. */
        stage_job job = {dp, k, 0, dp->n_x, nodes, k == dp->stages - 1 || moving, false};
        if (!plan_stage(dp, k)) return pt__error(PT_E_CANCELLED, "dp: cancelled by the model's stage call at stage %d", k);
        pt_status s = PT_OK;
        if (moving) {
            s = stage_lines(dp, k, nodes);
            if (s != PT_OK) return s;
            set_grid(dp, k);
            stage_nodes(dp, k, nodes);
        }
        pt__pool_run_parts(pool, stage_block, &job, stage_parts(dp, pool));
        if (job.cancelled) return pt__error(PT_E_CANCELLED, "dp: cancelled by the model at stage %d", k);
        if (lines && !moving) s = stage_lines(dp, k, nodes);
        if (s != PT_OK) return s;
        if (lines) set_node_range(dp, k);
        if (dp->progress && dp->progress(dp->stages - k, dp->stages, dp->progress_ud) != 0)
            return pt__error(PT_E_CANCELLED, "dp: cancelled by the progress callback at stage %d", k);
    }
    return PT_OK;
}

/* ---- forward pass -------------------------------------------------------- */

/* Checkpoint mode: recompute the rows of segment q (stages q*ck+1 ..
 * min((q+1)*ck, N)-1) from the checkpoint that ends it, as the backward
 * pass computed them (the boundary lines are kept for every stage). */
static pt_status recompute_segment(pt_dp *dp, pt_pool *pool, double *nodes, int32_t q)
{
    int32_t a = q * dp->ck, b = a + dp->ck < dp->stages ? a + dp->ck : dp->stages;
    for (int32_t k = b - 1; k > a; --k) {
        /* the inputs anew: the pool (and so the parts' layout) may differ from the solve's */
        stage_job job = {dp, k, 0, dp->n_x, nodes, true, false};
        if (!plan_stage(dp, k)) return pt__error(PT_E_CANCELLED, "dp: cancelled by the model's stage call at stage %d", k);
        stage_nodes(dp, k, nodes);
        pt__pool_run_parts(pool, stage_block, &job, stage_parts(dp, pool));
        if (job.cancelled) return pt__error(PT_E_CANCELLED, "dp: cancelled by the model at stage %d", k);
    }
    dp->seg_valid = q;
    return PT_OK;
}

/* The policy at stage k, mode d, state x: the control minimising stage
 * cost + move cost + cost-to-go of stage k+1 (Bellman's minimum, with the
 * real model: a one-step look-ahead). out->j -1 when no control is
 * feasible; else its value, next state, next mode and stage cost (with the
 * move). False if the model cancels. */
typedef struct dp_step {
    int32_t j, e;
    double value, x_next, cost;
} dp_step;

static bool policy_step(pt_dp *dp, int32_t k, int32_t d, double x, dp_step *out)
{
    const size_t off = spare_row(dp);
    int32_t m;
    const int32_t *idx;
    if (!eval_row(dp, k, x, &m, &idx)) return false;
    const double *bxn = dp->bxn + off, *bc = dp->bc + off;
    const int32_t *binf = dp->binf + off;
    double best = HUGE_VAL, move = 0.0;
    int32_t ab = -1, e_best = 0;
    for (int32_t a = 0; a < m; ++a) {
        if (binf[a]) continue;
        int32_t j = idx ? idx[a] : a, e = mode_of(dp, k, j);
        double t = move_cost(dp, d, e), c = bc[a] + t + ctg(dp, k + 1, e, bxn[a]);
        if (c < best) {
            best = c;
            ab = a;
            e_best = e;
            move = t;
        }
    }
    out->j = ab < 0 || best == HUGE_VAL ? -1 : (idx ? idx[ab] : ab);
    if (out->j >= 0) {
        out->e = e_best;
        out->value = best;
        out->x_next = bxn[ab];
        out->cost = bc[ab] + move;
    }
    return true;
}

/* The forward pass from (x, d) at stage 0 into xs, us, cs, ds (stages+1
 * each; the last control -1, its cost 0), its total cost to *total. */
static pt_status forward_from(pt_dp *dp, double x, int32_t d, pt_pool *pool, double *nodes, double *xs, int32_t *us,
                              double *cs, int32_t *ds, double *total)
{
    double sum = 0.0;
    for (int32_t k = 0; k < dp->stages; ++k) {
        if (!row_resident(dp, k + 1)) {
            pt_status s = recompute_segment(dp, pool, nodes, (k + 1) / dp->ck);
            if (s != PT_OK) return s;
        }
        xs[k] = x;
        ds[k] = d;
        dp_step st;
        if (!policy_step(dp, k, d, x, &st)) return pt__error(PT_E_CANCELLED, "dp: cancelled by the model at stage %d", k);
        if (st.j < 0)
            return pt__error(PT_E_INTERNAL, "dp: forward pass found no feasible control at stage %d, x = %.17g", k, x);
        us[k] = st.j;
        cs[k] = st.cost;
        sum += st.cost;
        x = st.x_next;
        d = st.e;
    }
    xs[dp->stages] = x;
    ds[dp->stages] = d;
    us[dp->stages] = -1;
    cs[dp->stages] = 0.0;
    *total = sum;
    return PT_OK;
}

static pt_status forward(pt_dp *dp, int32_t d, pt_pool *pool, double *nodes)
{
    return forward_from(dp, dp->x0, d, pool, nodes, dp->traj_x, dp->traj_u, dp->traj_c, dp->traj_d, &dp->cost);
}

int pt__dp_workers_(const pt_dp *dp)
{
    /* a worker needs a few hundred states per stage to pay for waking it
     * (a built-in model: a few thousand state-control pairs) */
    int workers = (dp->has_fast ? dp->fast.thread_safe : dp->thread_safe) ? dp->threads : 1;
    int most = dp->has_fast ? (int)((size_t)dp->n_x * (size_t)dp->n_u / DP_PAIRS_PER_THREAD_FAST)
               : dp->has_cb ? (int)((size_t)dp->n_x * (size_t)dp->n_u / DP_PAIRS_PER_THREAD_CB)
                            : dp->n_x / DP_STATES_PER_THREAD;
    if (most > dp->n_x) most = dp->n_x;
    if (workers > most) workers = most;
    return workers < 1 ? 1 : workers;
}

void pt__dp_set_fast_model_(pt_dp *dp, const pt_dp_fast_model *m)
{
    dp->has_fast = m != NULL;
    if (m) {
        dp->fast = *m;
        dp->has_cb = false;
    }
    dp->solved = false;
}

double pt__dp_node_(const pt_dp *dp, int32_t i)
{
    double dx = (dp->x_max - dp->x_min) / (dp->n_x - 1);
    return dp->x_min + i * dx;
}

static pt_status dp_solve_(pt_dp *dp)
{
    dp->solved = false;
    dp->infeasible_known = false;
    double f_lo = 0.0, f_hi = 0.0;
    pt_status s = check_setup(dp, &f_lo, &f_hi);
    if (s == PT_OK) s = allocate(dp);
    if (s != PT_OK) return s;
    int workers = pt__dp_workers_(dp);
    dp->workers_used = workers;
    dp->plan_k = -1;
    pt_pool *pool = NULL;
    double *nodes = malloc((size_t)dp->n_x * sizeof *nodes);
    s = nodes ? pt__pool_new(&pool, workers) : pt__error(PT_E_NOMEM, "dp: out of memory");
    if (nodes)
        for (int32_t i = 0; i < dp->n_x; ++i) nodes[i] = dp->x_min + i * dp->dx;
    if (s == PT_OK) {
        for (int32_t k = 0; k <= dp->stages; ++k) { /* the fixed grid; PT_DP_GRID_LINES sets its own per stage */
            dp->g_lo[k] = dp->x_min;
            dp->g_dx[k] = dp->dx;
            dp->g_inv[k] = dp->inv_dx;
        }
        final_stage(dp, f_lo, f_hi);
        s = backward(dp, pool, nodes);
        dp->seg_valid = 0; /* the backward pass ends in the first segment */
    }
    int32_t d0 = dp->d0 < 0 ? 0 : dp->d0;
    if (s == PT_OK) {
        if (dp->d0 < 0) /* a free initial mode: the cheapest */
            for (int32_t d = 1; d < dp->n_d; ++d)
                if (ctg(dp, 0, d, dp->x0) < ctg(dp, 0, d0, dp->x0)) d0 = d;
        dp->backward_cost = ctg(dp, 0, d0, dp->x0);
        bool infeasible = dp->handling == PT_DP_PENALTY ? !(dp->backward_cost < dp->penalty)
                                                        : dp->backward_cost == HUGE_VAL;
        if (infeasible) {
            bool lines = dp->handling == PT_DP_BOUNDARY_LINE;
            s = fail_infeasible(dp, 0, nodes, "");
            s = pt__error(PT_E_INFEASIBLE,
                         "dp: infeasible: from x_0 = %.6g the final window cannot be reached (reachable initial states: [%.6g, %.6g])",
                         dp->x0, lines ? dp->b_lo[0] : dp->x_min, lines ? dp->b_hi[0] : dp->x_max);
            dp->inf_reason = 0;
        }
    }
    if (s == PT_OK) s = forward(dp, d0, pool, nodes);
    pt__pool_free(pool);
    free(nodes);
    dp->bytes += (size_t)dp->n_x * sizeof(double);
    if (s == PT_OK) dp->solved = true;
    return s;
}

pt_status pt_dp_solve(pt_dp *dp)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_solve: dp is NULL");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_solve");
    return pt__busy_give(&dp->busy, dp_solve_(dp));
}

/* ---- results ------------------------------------------------------------- */

static pt_status need_solved(const pt_dp *dp, const char *fn)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "%s: dp is NULL", fn);
    if (pt__busy_held(&dp->busy)) return pt__busy_error(fn);
    if (!dp->solved) return pt__error(PT_E_STATE, "%s: no successful solve yet", fn);
    return PT_OK;
}

pt_status pt_dp_optimal_cost(double *out_cost, double *out_backward_cost, const pt_dp *dp)
{
    pt_status s = need_solved(dp, "pt_dp_optimal_cost");
    if (s != PT_OK) return s;
    if (out_cost) *out_cost = dp->cost;
    if (out_backward_cost) *out_backward_cost = dp->backward_cost;
    return PT_OK;
}

static pt_status check_cap(size_t cap, size_t *needed, const pt_dp *dp)
{
    size_t n = (size_t)dp->stages + 1;
    if (needed) *needed = n;
    if (cap < n) return pt__error(PT_E_BUFFER_TOO_SMALL, "dp: arrays of %zu values needed, capacity %zu", n, cap);
    return PT_OK;
}

pt_status pt_dp_trajectory(double *out_state, int32_t *out_control, double *out_stage_cost, size_t cap,
                           size_t *needed, const pt_dp *dp)
{
    pt_status s = need_solved(dp, "pt_dp_trajectory");
    if (s == PT_OK) s = check_cap(cap, needed, dp);
    if (s != PT_OK) return s;
    size_t S = (size_t)dp->stages;
    if (out_state) memcpy(out_state, dp->traj_x, (S + 1) * sizeof(double));
    if (out_control) memcpy(out_control, dp->traj_u, S * sizeof(int32_t));
    if (out_stage_cost) memcpy(out_stage_cost, dp->traj_c, S * sizeof(double));
    return PT_OK;
}

static pt_status not_kept(const pt_dp *dp, const char *fn, int32_t stage)
{
    int32_t a = dp->seg_valid * dp->ck, b = a + dp->ck < dp->stages ? a + dp->ck : dp->stages;
    return pt__error(PT_E_LIMIT,
                    "%s: the cost-to-go of stage %d was not kept (PT_DP_MEMORY_LIMIT: rows kept every %d stages, "
                    "and those of stages %d..%d)",
                    fn, stage, dp->ck, a + 1, b - 1);
}

/* The checks of a cost-to-go query (function fn): solved, stage in range and
 * kept, x finite. */
static pt_status ctg_query(const char *fn, const double *out_value, const pt_dp *dp, int32_t stage, double x)
{
    pt_status s = need_solved(dp, fn);
    if (s != PT_OK) return s;
    if (!out_value) return pt__error(PT_E_INVALID_ARG, "%s: out_value is NULL", fn);
    if (stage < 0 || stage > dp->stages)
        return pt__error(PT_E_RANGE, "%s: stage %d outside [0, %d]", fn, stage, dp->stages);
    if (!isfinite(x)) return pt__error(PT_E_RANGE, "%s: x is not finite", fn);
    if (!row_resident(dp, stage)) return not_kept(dp, fn, stage);
    return PT_OK;
}

pt_status pt_dp_cost_to_go(double *out_value, const pt_dp *dp, int32_t stage, double x)
{
    pt_status s = ctg_query("pt_dp_cost_to_go", out_value, dp, stage, x);
    if (s != PT_OK) return s;
    double best = HUGE_VAL;
    for (int32_t d = 0; d < dp->n_d; ++d) {
        double v = ctg(dp, stage, d, x);
        best = v < best ? v : best;
    }
    *out_value = best;
    return PT_OK;
}

pt_status pt_dp_cost_to_go_mode(double *out_value, const pt_dp *dp, int32_t stage, int32_t mode, double x)
{
    pt_status s = ctg_query("pt_dp_cost_to_go_mode", out_value, dp, stage, x);
    if (s != PT_OK) return s;
    if (mode < 0 || mode >= dp->n_d)
        return pt__error(PT_E_RANGE, "pt_dp_cost_to_go_mode: mode %d outside [0, %d]", mode, dp->n_d - 1);
    *out_value = ctg(dp, stage, mode, x);
    return PT_OK;
}

pt_status pt_dp_mode_trajectory(int32_t *out_mode, size_t cap, size_t *needed, const pt_dp *dp)
{
    pt_status s = need_solved(dp, "pt_dp_mode_trajectory");
    if (s == PT_OK) s = check_cap(cap, needed, dp);
    if (s != PT_OK) return s;
    if (!out_mode) return pt__error(PT_E_INVALID_ARG, "pt_dp_mode_trajectory: out_mode is NULL");
    memcpy(out_mode, dp->traj_d, ((size_t)dp->stages + 1) * sizeof(int32_t));
    return PT_OK;
}

pt_status pt_dp_boundary(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp)
{
    pt_status s = need_solved(dp, "pt_dp_boundary");
    if (s == PT_OK) s = check_cap(cap, needed, dp);
    if (s != PT_OK) return s;
    for (int32_t k = 0; k <= dp->stages; ++k) {
        bool lines = dp->handling == PT_DP_BOUNDARY_LINE;
        if (out_low) out_low[k] = lines ? dp->b_lo[k] : dp->x_min;
        if (out_high) out_high[k] = lines ? dp->b_hi[k] : dp->x_max;
    }
    return PT_OK;
}

pt_status pt_dp_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dp *dp)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_infeasibility: dp is NULL");
    if (!dp->infeasible_known) return pt__error(PT_E_STATE, "pt_dp_infeasibility: the last solve did not fail as infeasible");
    if (out_stage) *out_stage = dp->inf_stage;
    if (out_reason) *out_reason = dp->inf_reason;
    return PT_OK;
}

pt_status pt_dp_memory_bytes(size_t *out_bytes, const pt_dp *dp)
{
    if (!out_bytes || !dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_memory_bytes: NULL argument");
    *out_bytes = dp->bytes ? dp->bytes : handle_bytes(dp);
    return PT_OK;
}

pt_status pt_dp_workers_used(int32_t *out_workers, const pt_dp *dp)
{
    if (!out_workers || !dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_workers_used: NULL argument");
    if (pt__busy_held(&dp->busy)) return pt__busy_error("pt_dp_workers_used");
    if (dp->workers_used < 1) return pt__error(PT_E_STATE, "pt_dp_workers_used: no solve yet");
    *out_workers = dp->workers_used;
    return PT_OK;
}

pt_status pt_dp_boundary_cost(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp,
                              int32_t mode)
{
    pt_status s = need_solved(dp, "pt_dp_boundary_cost");
    if (s == PT_OK) s = check_cap(cap, needed, dp);
    if (s != PT_OK) return s;
    if (dp->handling != PT_DP_BOUNDARY_LINE)
        return pt__error(PT_E_STATE, "pt_dp_boundary_cost: the lines are computed under PT_DP_BOUNDARY_LINE only");
    if (mode < 0 || mode >= dp->n_d)
        return pt__error(PT_E_RANGE, "pt_dp_boundary_cost: mode %d outside [0, %d]", mode, dp->n_d - 1);
    for (int32_t k = 0; k <= dp->stages; ++k) {
        if (out_low) out_low[k] = dp->J_lo[line_at(dp, k, mode)];
        if (out_high) out_high[k] = dp->J_hi[line_at(dp, k, mode)];
    }
    return PT_OK;
}

/* The checks of pt_dp_policy and pt_dp_forward_from with the handle taken. */
static pt_status query_model(const pt_dp *dp, const char *fn, int32_t mode, double x)
{
    if (!dp->solved) return pt__error(PT_E_STATE, "%s: no successful solve yet", fn);
    if (mode < 0 || mode >= dp->n_d) return pt__error(PT_E_RANGE, "%s: mode %d outside [0, %d]", fn, mode, dp->n_d - 1);
    if (!isfinite(x)) return pt__error(PT_E_RANGE, "%s: x is not finite", fn);
    return PT_OK;
}

static pt_status dp_policy_(int32_t *out_control, int32_t *out_mode, double *out_value, pt_dp *dp, int32_t stage,
                            int32_t mode, double x)
{
    pt_status s = query_model(dp, "pt_dp_policy", mode, x);
    if (s != PT_OK) return s;
    if (stage < 0 || stage >= dp->stages)
        return pt__error(PT_E_RANGE, "pt_dp_policy: stage %d outside [0, %d]", stage, dp->stages - 1);
    if (!row_resident(dp, stage + 1)) return not_kept(dp, "pt_dp_policy", stage + 1);
    dp_step st;
    dp->plan_k = -1; /* the stage call comes first */
    if (!policy_step(dp, stage, mode, x, &st))
        return pt__error(PT_E_CANCELLED, "pt_dp_policy: cancelled by the model at stage %d", stage);
    if (out_control) *out_control = st.j;
    if (st.j < 0)
        return pt__error(PT_E_INFEASIBLE, "pt_dp_policy: no control at stage %d, x = %.17g reaches a feasible state", stage,
                        x);
    if (out_mode) *out_mode = st.e;
    if (out_value) *out_value = st.value;
    return PT_OK;
}

pt_status pt_dp_policy(int32_t *out_control, int32_t *out_mode, double *out_value, pt_dp *dp, int32_t stage,
                       int32_t mode, double x)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_policy: dp is NULL");
    if (out_control) *out_control = -1;
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_policy");
    return pt__busy_give(&dp->busy, dp_policy_(out_control, out_mode, out_value, dp, stage, mode, x));
}

static pt_status dp_forward_from_(double *out_state, int32_t *out_control, double *out_stage_cost, int32_t *out_mode,
                                  size_t cap, size_t *needed, double *out_cost, pt_dp *dp, double x0, int32_t mode0)
{
    pt_status s = query_model(dp, "pt_dp_forward_from", mode0, x0);
    if (s == PT_OK) s = check_cap(cap, needed, dp);
    if (s != PT_OK) return s;
    if (!(x0 >= dp->x_min && x0 <= dp->x_max))
        return pt__error(PT_E_RANGE, "pt_dp_forward_from: x0 = %.6g is outside the state bounds [%.6g, %.6g]", x0,
                        dp->x_min, dp->x_max);
    if (!(ctg(dp, 0, mode0, x0) < (dp->handling == PT_DP_PENALTY ? dp->penalty : HUGE_VAL))) {
        bool lines = dp->handling == PT_DP_BOUNDARY_LINE;
        return pt__error(PT_E_INFEASIBLE,
                        "pt_dp_forward_from: from x0 = %.6g the final window cannot be reached (reachable initial "
                        "states: [%.6g, %.6g])",
                        x0, lines ? dp->b_lo[0] : dp->x_min, lines ? dp->b_hi[0] : dp->x_max);
    }
    size_t S = (size_t)dp->stages + 1;
    double *xs = malloc(S * sizeof *xs), *cs = malloc(S * sizeof *cs), *nodes = malloc((size_t)dp->n_x * sizeof *nodes);
    int32_t *us = malloc(S * sizeof *us), *ds = malloc(S * sizeof *ds);
    pt_pool *pool = NULL;
    s = xs && cs && nodes && us && ds ? pt__pool_new(&pool, 1) : pt__error(PT_E_NOMEM, "pt_dp_forward_from: out of memory");
    double total = 0.0;
    if (s == PT_OK) {
        for (int32_t i = 0; i < dp->n_x; ++i) nodes[i] = dp->x_min + i * dp->dx;
        dp->plan_k = -1;
        s = forward_from(dp, x0, mode0, pool, nodes, xs, us, cs, ds, &total);
    }
    if (s == PT_OK) {
        if (out_state) memcpy(out_state, xs, S * sizeof *xs);
        if (out_control) memcpy(out_control, us, (S - 1) * sizeof *us);
        if (out_stage_cost) memcpy(out_stage_cost, cs, (S - 1) * sizeof *cs);
        if (out_mode) memcpy(out_mode, ds, S * sizeof *ds);
        if (out_cost) *out_cost = total;
    }
    pt__pool_free(pool);
    free(xs);
    free(cs);
    free(nodes);
    free(us);
    free(ds);
    return s;
}

pt_status pt_dp_forward_from(double *out_state, int32_t *out_control, double *out_stage_cost, int32_t *out_mode,
                             size_t cap, size_t *needed, double *out_cost, pt_dp *dp, double x0, int32_t mode0)
{
    if (!dp) return pt__error(PT_E_INVALID_ARG, "pt_dp_forward_from: dp is NULL");
    if (!pt__busy_take(&dp->busy)) return pt__busy_error("pt_dp_forward_from");
    return pt__busy_give(&dp->busy, dp_forward_from_(out_state, out_control, out_stage_cost, out_mode, cap, needed,
                                                    out_cost, dp, x0, mode0));
}

void pt__dp_force_scalar_(pt_dp *dp, bool scalar) { dp->scalar = scalar; }

size_t pt__dp_allocations_(const pt_dp *dp) { return dp->allocs; }
