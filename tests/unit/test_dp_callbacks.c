/* The fast model interface (pt_dp_set_callbacks) and the policy queries:
 * the call layout and its indices, stage pruning, bit-identity with the
 * per-pair callback (routes), the scalar kernels (AVX2 twins) and thread
 * counts, the policy u*(k, x), the forward pass from another state against
 * a solve from that state, the boundary lines' costs, buffer reuse, the
 * workers used and bad calls. */
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/dp_internal.h"
#include "pt_test.h"

/* ---- a small hybrid: SOC state, the battery's share of a demand ---------- *
 * Stage k has a demand d_k (W); control j (u_j in [-1, 1]) puts u_j d_k + 200
 * W on a Rint battery (Voc = 250 + 40 x V, R = 0.2 ohm, 2 Ah; Guzzella &
 * Sciarretta eq. 4.37) and the rest on an engine of Willans fuel
 * (P_e / 0.35 + 800 W) / 42.7 kJ/g per 1 s step. An engine power above
 * 25 kW, or u < 0 while braking, is infeasible at every state of the stage;
 * a current above 60 A at the state's own pair. */
enum { N = 120, NU = 9 };
static double demand[N], ctl[NU];
static int32_t g_stages = N; /* stages of problem(): the first of the N demands */

static double pb_of(int32_t k, int32_t j) { return ctl[j] * demand[k] + 200.0; }
static int stage_ok(int32_t k, int32_t j)
{
    double pe = demand[k] - ctl[j] * demand[k];
    return pe <= 25e3 && !(demand[k] < 0 && ctl[j] < 0);
}
static double fuel_of(int32_t k, int32_t j)
{
    double pe = demand[k] - ctl[j] * demand[k];
    return pe > 0 ? (pe / 0.35 + 800.0) / 42.7e3 : 0.0;
}
/* next state of control j from x, 0 or the code (1: current, 2: stage);
 * an infeasible pair gets a decoy next state x (the solver must not read
 * it, dp.h) */
static int32_t step(double *xn, int32_t k, int32_t j, double x)
{
    *xn = x;
    if (!stage_ok(k, j)) return 2;
    double voc = 250.0 + 40.0 * x, r = 0.2, p = pb_of(k, j);
    double disc = voc * voc - 4.0 * r * p;
    if (disc < 0) return 1;
    double cur = (voc - sqrt(disc)) / (2.0 * r);
    if (fabs(cur) > 60.0) return 1;
    *xn = x - cur / 7200.0;
    return 0;
}
/* a state-dependent cost (for the per-pair-cost routes): fuel + a small SOC term */
static double pair_cost(int32_t k, int32_t j, double x) { return fuel_of(k, j) + 1e-3 * (x - 0.55) * (x - 0.55); }

static int32_t per_pair(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                        void *ud)
{
    const int state_cost = ud != NULL;
    for (size_t i = 0; i < n; ++i) {
        int32_t j = (int32_t)lround((u[i] + 1.0) * 0.5 * (NU - 1));
        inf[i] = step(&xn[i], k, j, x[i]);
        c[i] = state_cost ? pair_cost(k, j, x[i]) : fuel_of(k, j);
    }
    return 0;
}

/* ---- the fast interface, recording its calls ------------------------------ */

typedef struct rec {
    int state_cost, prune, fail;   /* the model's variant; fail: a contract broken */
    int record, has_stage;         /* record the calls (one thread only); the stage call is set */
    int lines;                     /* PT_DP_GRID_LINES: no node0, so no per-node visits to check */
    int32_t n_x;
    double x_min, dx;
    int32_t stage_now;             /* the last stage call */
    long runs, run_pairs, points, pruned_calls, stage_calls, node_runs; /* node_runs: with node0 >= 0 */
    int32_t last_ctl, last_node0, last_n;
    int32_t *seen;                 /* backward-pass (node, control) visits of the current stage */
    int cancel_at;                 /* cancel at this stage's stage call (-1 never) */
} rec;

static int32_t cb_stage(int32_t *feasible, double *cost, int32_t *fixed, int32_t k, int32_t nu, void *ud)
{
    rec *r = ud;
    int bad = nu != NU || *fixed != 0;
    for (int32_t j = 0; j < nu; ++j) {
        bad |= feasible[j] != 1;
        if (r->prune) feasible[j] = stage_ok(k, j);
        cost[j] = fuel_of(k, j);
    }
    *fixed = !r->state_cost;
    if (!r->record) return 0;
    r->fail |= bad;
    r->stage_calls++;
    /* the backward pass of the stage before (k + 1) visited every feasible
     * (node, control) once, the pruned ones never */
    if (k == r->stage_now - 1 && !r->lines)
        for (int32_t i = 0; i < r->n_x; ++i)
            for (int32_t j = 0; j < NU; ++j)
                if (r->seen[(size_t)i * NU + j] != (!r->prune || stage_ok(r->stage_now, j))) r->fail = 1;
    r->stage_now = k;
    memset(r->seen, 0, (size_t)r->n_x * NU * sizeof *r->seen);
    r->last_ctl = -1;
    return k == r->cancel_at;
}

static int32_t cb_run(double *xn, double *cost, int32_t *inf, int32_t k, int32_t j, const double *u, const double *x,
                      int32_t node0, int32_t n, void *ud)
{
    rec *r = ud;
    const int rec_ = r->record;
    if (rec_) {
        r->runs++;
        r->run_pairs += n;
        r->node_runs += node0 >= 0;
        if ((r->has_stage && k != r->stage_now) || u[0] != ctl[j] || (cost == NULL) != (r->has_stage && !r->state_cost))
            r->fail = 1;
        if (r->prune && !stage_ok(k, j)) r->pruned_calls++;
        /* per sub-block the controls ascend; a sub-block has at most 4096 / m nodes */
        if (node0 >= 0 && node0 == r->last_node0 && n == r->last_n && j <= r->last_ctl) r->fail = 1;
        if (node0 >= 0 && n > 4096 / 4) r->fail = 1;
        r->last_ctl = j;
        r->last_node0 = node0;
        r->last_n = n;
    }
    for (int32_t i = 0; i < n; ++i) {
        if (rec_) {
            if (inf[i] != 0) r->fail = 1; /* zeroed before the call */
            if (node0 >= 0) {
                if (x[i] != r->x_min + (node0 + i) * r->dx) r->fail = 1; /* exactly the node */
                r->seen[(size_t)(node0 + i) * NU + j]++;
            }
        }
        inf[i] = step(&xn[i], k, j, x[i]);
        if (cost) cost[i] = r->state_cost ? pair_cost(k, j, x[i]) : fuel_of(k, j);
    }
    return 0;
}

static int32_t cb_points(double *xn, double *cost, int32_t *inf, int32_t k, const int32_t *c, const double *x,
                         int32_t n, void *ud)
{
    rec *r = ud; /* on the solving thread only */
    r->points++;
    if (k != r->stage_now) r->fail = 1;
    for (int32_t i = 0; i < n; ++i) {
        if (inf[i] != 0 || (i > 0 && c[i] < c[i - 1])) r->fail = 1;
        if (r->prune && !stage_ok(k, c[i])) r->pruned_calls++;
        inf[i] = step(&xn[i], k, c[i], x[i]);
        if (cost) cost[i] = r->state_cost ? pair_cost(k, c[i], x[i]) : fuel_of(k, c[i]);
    }
    return 0;
}

static void setup(void)
{
    for (int32_t j = 0; j < NU; ++j) ctl[j] = -1.0 + 2.0 * j / (NU - 1);
    for (int32_t k = 0; k < N; ++k) demand[k] = 14000.0 * sin(0.11 * k) + 6000.0 * sin(0.031 * k + 1.0) + 2000.0;
}

static void rec_init(rec *r, int32_t nx)
{
    memset(r, 0, sizeof *r);
    r->n_x = nx;
    r->x_min = 0.3;
    r->dx = (0.8 - 0.3) / (nx - 1);
    r->seen = calloc((size_t)nx * NU, sizeof *r->seen);
    r->cancel_at = -1;
    r->stage_now = -1;
    r->record = 1;
    r->has_stage = 1;
}

/* route: 0 per pair, 1 fast interface with run only, 2 with stage and points */
static pt_dp *problem(int route, rec *r, int32_t nx, int32_t threads, int modes)
{
    pt_dp *dp = NULL;
    CHECK_OK(pt_dp_new(&dp, g_stages, NU, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, NU));
    if (r) r->has_stage = route == 2;
    if (route == 0) CHECK_OK(pt_dp_set_model(dp, per_pair, r && r->state_cost ? (void *)r : NULL));
    else CHECK_OK(pt_dp_set_callbacks(dp, route == 2 ? cb_stage : NULL, cb_run, route == 2 ? cb_points : NULL, r));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_POINTS, nx));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_MIN, 0.3));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_MAX, 0.8));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.55));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.55));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.56));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_THREADS, threads));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, threads > 1));
    if (modes) { /* engine off (mode 0: u = 1) / on, a start costs 0.05 g */
        int32_t cm[NU];
        for (int32_t j = 0; j < NU; ++j) cm[j] = j == NU - 1 ? 0 : 1;
        const double t[4] = {0.0, 0.05, 0.0, 0.0};
        CHECK_OK(pt_dp_set_modes(dp, 2, cm, NU, t, 4));
    }
    return dp;
}

/* everything a solve gives, for bitwise comparison */
typedef struct outcome {
    double cost, back, xs[N + 1], sc[N + 1], lo[N + 1], hi[N + 1], J[N + 1][64];
    int32_t us[N + 1], ds[N + 1];
} outcome;

static void collect(outcome *o, pt_dp *dp)
{
    size_t needed;
    memset(o, 0, sizeof *o);
    CHECK_OK(pt_dp_optimal_cost(&o->cost, &o->back, dp));
    CHECK_OK(pt_dp_trajectory(o->xs, o->us, o->sc, N + 1, &needed, dp));
    CHECK_OK(pt_dp_mode_trajectory(o->ds, N + 1, &needed, dp));
    CHECK_OK(pt_dp_boundary(o->lo, o->hi, N + 1, &needed, dp));
    for (int32_t k = 0; k <= g_stages; ++k) /* the cost-to-go at 64 points across the grid */
        for (int i = 0; i < 64; ++i) CHECK_OK(pt_dp_cost_to_go(&o->J[k][i], dp, k, 0.3 + 0.5 * i / 63.0));
}

static int same(const outcome *a, const outcome *b) { return memcmp(a, b, sizeof *a) == 0; }

/* The layout of the calls: the stage call first, every feasible (node,
 * control) of the backward pass exactly once per stage in runs of grid
 * nodes with the controls ascending per sub-block, the infeasible output
 * zeroed, pruned controls never called. */
static void test_layout_and_pruning(void)
{
    rec r;
    rec_init(&r, 61);
    r.prune = 1;
    pt_dp *dp = problem(2, &r, 61, 1, 0);
    /* the visits of the last stage's backward calls are checked from the
     * recorder once the solve is done: solve, then count stage 0's */
    CHECK_OK(pt_dp_solve(dp));
    CHECK(!r.fail);
    CHECK(r.pruned_calls == 0);
    CHECK(r.points > 0);
    /* one stage call per stage of the backward and of the forward pass */
    /* once per stage of the backward and of the forward pass, whose stage 0
     * follows the backward pass's stage 0 (the plan is still current) */
    CHECK(r.stage_calls == 2 * N - 1);
    /* the backward calls cover the feasible controls at every node exactly
     * once: the run pairs add up to nodes x feasible controls per stage */
    long want = 0;
    for (int32_t k = 0; k < N; ++k)
        for (int32_t j = 0; j < NU; ++j) want += stage_ok(k, j) ? 61 : 0;
    CHECK(r.run_pairs == want);
    pt_dp_free(dp);
    /* the same model without the stage call: every control evaluated,
     * the same results to the bit */
    rec r2;
    rec_init(&r2, 61);
    pt_dp *dp2 = problem(1, &r2, 61, 1, 0);
    free(r.seen);
    rec_init(&r, 61);
    r.prune = 1;
    dp = problem(2, &r, 61, 1, 0);
    CHECK_OK(pt_dp_solve(dp));
    CHECK_OK(pt_dp_solve(dp2));
    CHECK(r2.run_pairs > r.run_pairs);
    outcome *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    collect(a, dp);
    collect(b, dp2);
    CHECK(same(a, b));
    free(a);
    free(b);
    pt_dp_free(dp);
    pt_dp_free(dp2);
    free(r.seen);
    free(r2.seen);
}

/* On PT_DP_GRID_LINES the run call never gets node0 >= 0 (its states are no
 * fixed nodes), not even in the infeasible stage's search for the most
 * frequent code; the fixed grid's backward calls always do. The backward
 * pass still covers every feasible control of every node once per stage. */
static void test_lines_grid_node0(void)
{
    for (int grid = 0; grid <= 1; ++grid) {
        rec r;
        rec_init(&r, 61);
        r.prune = 1;
        r.lines = grid;
        pt_dp *dp = problem(2, &r, 61, 1, 0);
        CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
        CHECK_OK(pt_dp_solve(dp));
        CHECK(!r.fail && r.pruned_calls == 0);
        long want = 0; /* the backward pass's pairs: every feasible control at every node */
        for (int32_t k = 0; k < N; ++k)
            for (int32_t j = 0; j < NU; ++j) want += stage_ok(k, j) ? 61 : 0;
        CHECK(r.run_pairs == want);
        CHECK(grid ? r.node_runs == 0 : r.node_runs == r.runs);
        pt_dp_free(dp);
        /* infeasible: 10 stages move the state by 0.083 at most (60 A) */
        g_stages = 10;
        memset(r.seen, 0, (size_t)61 * NU * sizeof *r.seen);
        r.node_runs = 0;
        r.stage_now = -1;
        dp = problem(2, &r, 61, 1, 0);
        CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.3));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.31));
        CHECK(pt_dp_solve(dp) == PT_E_INFEASIBLE);
        int32_t stage = -1, reason = -1;
        CHECK_OK(pt_dp_infeasibility(&stage, &reason, dp));
        CHECK(stage >= 0 && stage < 10);
        CHECK(grid ? r.node_runs == 0 : r.node_runs > 0);
        g_stages = N;
        pt_dp_free(dp);
        free(r.seen);
    }
}

/* The per-pair callback, the fast interface (costs fixed or per pair), the
 * scalar kernels and two threads give the same bits. */
static void test_bit_identity(void)
{
    const int32_t grids[2] = {61, 1001};
    outcome *ref = malloc(sizeof *ref), *o = malloc(sizeof *o);
    for (int g = 0; g < 2; ++g)
        for (int state_cost = 0; state_cost <= 1; ++state_cost)
            for (int modes = 0; modes <= 3; ++modes) { /* 2: no modes, DPM's penalty; 3: modes, PT_DP_GRID_LINES */
                /* the large grid (two workers) on the first 12 stages, in
                 * two variants: the test stays short under valgrind */
                if (g == 1 && state_cost != modes % 2) continue;
                if (modes == 3 && state_cost != g) continue; /* the lines' grid in two variants */
                g_stages = g == 1 ? 12 : N;
                rec r; /* read by the model on every thread, written by none */
                rec_init(&r, grids[g]);
                r.state_cost = state_cost;
                r.prune = 1;
                r.record = 0;
                for (int route = 0; route <= 2; ++route)
                    for (int threads = 1; threads <= 2; ++threads)
                        for (int scalar = 0; scalar <= 1; ++scalar) {
                            pt_dp *dp = problem(route, &r, grids[g], threads, modes == 1 || modes == 3);
                            if (modes == 3) CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, PT_DP_GRID_LINES));
                            if (modes == 2) {
                                CHECK_OK(pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, PT_DP_PENALTY));
                                CHECK_OK(pt_dp_set_param(dp, PT_DP_PENALTY_COST, 50.0));
                            }
                            pt__dp_force_scalar_(dp, scalar);
                            CHECK_OK(pt_dp_solve(dp));
                            collect(route + threads + scalar == 1 ? ref : o, dp);
                            if (route + threads + scalar > 1) CHECK(same(ref, o));
                            int32_t w = 0;
                            CHECK_OK(pt_dp_workers_used(&w, dp));
                            /* 1001 states pay for a second worker (200 states or 4000
                             * pairs a worker), 61 do not */
                            CHECK(w == (threads == 2 && grids[g] == 1001 ? 2 : 1));
                            pt_dp_free(dp);
                        }
                free(r.seen);
            }
    g_stages = N;
    free(ref);
    free(o);
}

/* An independent check of the solver's own part: a plain DP written here
 * (DPM's penalty method: the penalty outside the window and the bounds,
 * every node capped at it, the cost-to-go linear between nodes) on the same
 * model must give the library's backward cost under PT_DP_PENALTY to the
 * last bit, through both interfaces, both kernels and at 61 and 241 nodes. */
static double plain_interp(const double *J, int32_t nx, double dx, double pen, double x)
{
    const double x_min = 0.3, x_max = 0.8, eps = 1e-9 * dx;
    if (!(x >= x_min - eps && x <= x_max + eps)) return pen;
    double p = (x - x_min) * (1.0 / dx);
    int32_t i = (int32_t)p;
    i = i < 0 ? 0 : (i > nx - 2 ? nx - 2 : i);
    double t = p - i;
    return J[i] + t * (J[i + 1] - J[i]);
}

static void test_against_plain_dp(void)
{
    const double pen = 50.0;
    for (int g = 0; g < 2; ++g) {
        const int32_t nx = g ? 241 : 61;
        const double dx = (0.8 - 0.3) / (nx - 1);
        double *J = malloc((size_t)nx * sizeof *J), *Jn = malloc((size_t)nx * sizeof *Jn);
        for (int32_t i = 0; i < nx; ++i) {
            double x = 0.3 + i * dx;
            Jn[i] = x >= 0.55 - 1e-9 * dx && x <= 0.56 + 1e-9 * dx ? 0.0 : pen;
        }
        for (int32_t k = N - 1; k >= 0; --k) {
            for (int32_t i = 0; i < nx; ++i) {
                double best = HUGE_VAL, xn;
                for (int32_t j = 0; j < NU; ++j) {
                    if (step(&xn, k, j, 0.3 + i * dx) != 0) continue;
                    double c = fuel_of(k, j) + plain_interp(Jn, nx, dx, pen, xn);
                    best = c < best ? c : best;
                }
                J[i] = best < pen ? best : pen;
            }
            memcpy(Jn, J, (size_t)nx * sizeof *J);
        }
        const double want = plain_interp(Jn, nx, dx, pen, 0.55);
        CHECK(want < pen);
        for (int route = 0; route <= 2; ++route)
            for (int scalar = 0; scalar <= 1; ++scalar) {
                rec r;
                rec_init(&r, nx);
                r.record = 0;
                r.prune = 1;
                pt_dp *dp = problem(route, &r, nx, 1, 0);
                CHECK_OK(pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, PT_DP_PENALTY));
                CHECK_OK(pt_dp_set_param(dp, PT_DP_PENALTY_COST, pen));
                pt__dp_force_scalar_(dp, scalar);
                CHECK_OK(pt_dp_solve(dp));
                double back;
                CHECK_OK(pt_dp_optimal_cost(NULL, &back, dp));
                CHECK(back == want);
                pt_dp_free(dp);
                free(r.seen);
            }
        free(J);
        free(Jn);
    }
}

/* The policy at the trajectory's states is the trajectory's control; its
 * value at x_0 is the backward cost to the interpolation's accuracy; the
 * forward pass from another state is the trajectory of a solve from that
 * state (the backward pass does not depend on x_0), bit for bit. */
static void test_policy_and_forward(void)
{
    rec r;
    rec_init(&r, 121);
    r.prune = 1;
    pt_dp *dp = problem(2, &r, 121, 1, 1);
    CHECK_OK(pt_dp_solve(dp));
    outcome *a = malloc(sizeof *a), *b = malloc(sizeof *b);
    collect(a, dp);
    for (int32_t k = 0; k < N; k += 7) {
        int32_t j = -2, e = -2;
        double v = 0;
        CHECK_OK(pt_dp_policy(&j, &e, &v, dp, k, a->ds[k], a->xs[k]));
        CHECK(j == a->us[k] && e == a->ds[k + 1]);
    }
    /* outside the boundary lines no control reaches a feasible state */
    int32_t j = 0;
    CHECK(pt_dp_policy(&j, NULL, NULL, dp, 0, 0, a->lo[0] > 0.32 ? a->lo[0] - 0.01 : a->hi[0] + 0.01) ==
          PT_E_INFEASIBLE);
    CHECK(j == -1 && strstr(pt_last_error(), "no control at stage 0"));
    CHECK_ERR(pt_dp_policy(&j, NULL, NULL, dp, N, 0, 0.5), PT_E_RANGE, "pt_dp_policy: stage 120 outside [0, 119]");
    CHECK_ERR(pt_dp_policy(&j, NULL, NULL, dp, 0, 2, 0.5), PT_E_RANGE, "pt_dp_policy: mode 2 outside [0, 1]");
    CHECK_ERR(pt_dp_policy(&j, NULL, NULL, dp, 0, 0, NAN), PT_E_RANGE, "pt_dp_policy: x is not finite");

    const double x1 = 0.47;
    double xs[N + 1], sc[N + 1], cost = 0;
    int32_t us[N + 1], ds[N + 1];
    size_t needed;
    CHECK_OK(pt_dp_forward_from(xs, us, sc, ds, N + 1, &needed, &cost, dp, x1, 1));
    collect(b, dp); /* the solve's own results are kept */
    CHECK(same(a, b));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, x1));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, 1));
    CHECK_OK(pt_dp_solve(dp));
    collect(b, dp);
    CHECK(b->cost == cost);
    CHECK(memcmp(b->xs, xs, sizeof xs) == 0 && memcmp(b->us, us, N * sizeof *us) == 0);
    CHECK(memcmp(b->ds, ds, sizeof ds) == 0 && memcmp(b->sc, sc, N * sizeof *sc) == 0);
    CHECK(xs[N] >= 0.55 - 1e-12 && xs[N] <= 0.56 + 1e-12);
    CHECK_ERR(pt_dp_forward_from(xs, us, sc, ds, N, &needed, &cost, dp, x1, 0), PT_E_BUFFER_TOO_SMALL,
              "dp: arrays of 121 values needed, capacity 120");
    CHECK_ERR(pt_dp_forward_from(xs, us, sc, ds, N + 1, &needed, &cost, dp, 0.9, 0), PT_E_RANGE,
              "pt_dp_forward_from: x0 = 0.9 is outside the state bounds [0.3, 0.8]");
    CHECK(!r.fail);
    free(a);
    free(b);
    pt_dp_free(dp);
    /* over 10 stages the window is reached from a band of states only */
    g_stages = 10;
    dp = problem(2, &r, 121, 1, 0);
    CHECK_OK(pt_dp_solve(dp));
    double lo[11], hi[11];
    CHECK_OK(pt_dp_boundary(lo, hi, 11, &needed, dp));
    CHECK(lo[0] > 0.32 && hi[0] < 0.78);
    CHECK(pt_dp_forward_from(xs, us, sc, ds, N + 1, &needed, &cost, dp, lo[0] - 0.01, 0) == PT_E_INFEASIBLE);
    CHECK(strstr(pt_last_error(), "the final window cannot be reached (reachable initial states: [") != NULL);
    CHECK_OK(pt_dp_forward_from(xs, us, sc, ds, N + 1, &needed, &cost, dp, lo[0] + 0.001, 0));
    CHECK(xs[10] >= 0.55 - 1e-12 && xs[10] <= 0.56 + 1e-12);
    g_stages = N;
    pt_dp_free(dp);
    free(r.seen);
}

/* Without modes, the policy's value at a grid node is the node's
 * cost-to-go itself (the same minimum, the same arithmetic; the query
 * pt_dp_cost_to_go interpolates at the node, to rounding). */
static void test_policy_at_nodes(void)
{
    rec r;
    rec_init(&r, 61);
    r.prune = 1;
    pt_dp *dp = problem(2, &r, 61, 1, 0);
    CHECK_OK(pt_dp_solve(dp));
    int n = 0;
    for (int32_t k = 0; k < N; k += 3)
        for (int32_t i = 0; i < 61; i += 2) {
            double x = pt__dp_node_(dp, i), J, v;
            int32_t j;
            CHECK_OK(pt_dp_cost_to_go(&J, dp, k, x));
            pt_status s = pt_dp_policy(&j, NULL, &v, dp, k, 0, x);
            if (J == HUGE_VAL) {
                CHECK(s == PT_E_INFEASIBLE && j == -1);
                continue;
            }
            CHECK(s == PT_OK);
            CHECK_NEAR(v, J, 1e-13 * (1.0 + fabs(J))); /* J: the query's interpolation at the node, to rounding */
            n++;
        }
    CHECK(n > 500);
    CHECK(!r.fail);
    pt_dp_free(dp);
    free(r.seen);
}

/* The lines' costs are the cost-to-go on the lines; 0 at the end. */
static void test_boundary_cost(void)
{
    pt_dp *dp = problem(0, NULL, 61, 1, 0);
    CHECK_OK(pt_dp_solve(dp));
    double lo[N + 1], hi[N + 1], clo[N + 1], chi[N + 1];
    size_t needed;
    CHECK_OK(pt_dp_boundary(lo, hi, N + 1, &needed, dp));
    CHECK_OK(pt_dp_boundary_cost(clo, chi, N + 1, &needed, dp, 0));
    CHECK(clo[N] == 0.0 && chi[N] == 0.0);
    int active = 0;
    for (int32_t k = 0; k < N; ++k) {
        double v;
        CHECK_OK(pt_dp_cost_to_go(&v, dp, k, lo[k]));
        CHECK(v == clo[k]);
        CHECK_OK(pt_dp_cost_to_go(&v, dp, k, hi[k]));
        CHECK_NEAR(v, chi[k], 1e-14 * (1.0 + fabs(chi[k]))); /* J[ih] + 1 * (J_hi - J[ih]) */
        active += lo[k] > 0.3 || hi[k] < 0.8;
    }
    CHECK(active > N / 4); /* the lines matter on this problem */
    CHECK_ERR(pt_dp_boundary_cost(clo, chi, N + 1, &needed, dp, 1), PT_E_RANGE, "pt_dp_boundary_cost: mode 1 outside [0, 0]");
    CHECK_OK(pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, PT_DP_PENALTY));
    CHECK_OK(pt_dp_solve(dp));
    CHECK_ERR(pt_dp_boundary_cost(clo, chi, N + 1, &needed, dp, 0), PT_E_STATE,
              "pt_dp_boundary_cost: the lines are computed under PT_DP_BOUNDARY_LINE only");
    pt_dp_free(dp);
}

/* Solves of the same sizes reuse the storage; a new grid size allocates. */
static void test_reuse_and_errors(void)
{
    rec r;
    rec_init(&r, 61);
    pt_dp *dp = problem(2, &r, 61, 1, 0);
    int32_t w;
    CHECK_ERR(pt_dp_workers_used(&w, dp), PT_E_STATE, "pt_dp_workers_used: no solve yet");
    CHECK_OK(pt_dp_solve(dp));
    double c1, c2;
    CHECK_OK(pt_dp_optimal_cost(&c1, NULL, dp));
    CHECK_OK(pt_dp_solve(dp));
    CHECK_OK(pt_dp_optimal_cost(&c2, NULL, dp));
    CHECK(pt__dp_allocations_(dp) == 1 && c1 == c2);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_POINTS, 81));
    free(r.seen);
    rec_init(&r, 81);
    CHECK_OK(pt_dp_solve(dp));
    CHECK(pt__dp_allocations_(dp) == 2);
    /* cancelling from the stage call */
    r.cancel_at = 50;
    CHECK_ERR(pt_dp_solve(dp), PT_E_CANCELLED, "dp: cancelled by the model's stage call at stage 50");
    CHECK_ERR(pt_dp_set_callbacks(dp, cb_stage, NULL, NULL, &r), PT_E_INVALID_ARG, "pt_dp_set_callbacks: run is NULL");
    CHECK_ERR(pt_dp_set_callbacks(NULL, cb_stage, cb_run, NULL, &r), PT_E_INVALID_ARG,
              "pt_dp_set_callbacks: dp is NULL");
    CHECK_ERR(pt_dp_policy(NULL, NULL, NULL, dp, 0, 0, 0.5), PT_E_STATE, "pt_dp_policy: no successful solve yet");
    pt_dp_free(dp);
    free(r.seen);
}

int main(void)
{
    setup();
    test_lines_grid_node0();
    test_layout_and_pruning();
    test_bit_identity();
    test_against_plain_dp();
    test_policy_and_forward();
    test_policy_at_nodes();
    test_boundary_cost();
    test_reuse_and_errors();
    return pt_test_done("test_dp_callbacks");
}
