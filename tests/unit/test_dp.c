/* The DP solver against problems with known optima: brute force over every
 * control sequence, a linear-quadratic problem solved by the Riccati
 * recursion, and a terminal-constrained quadratic problem solved in closed
 * form (Lagrange), where the boundary-line method must be accurate on a
 * coarse grid. Also: infeasibility diagnostics, cancellation, threads. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "dp_test_models.h"
#include "pt_test.h"

/* ---- a grid-aligned problem for brute force ------------------------------ */

static double bf_best;
static void brute(int k, int N, double x, double cost, const double *ctl, int nu, double lo, double hi, double flo,
                  double fhi)
{
    if (k == N) {
        if (x >= flo - 1e-12 && x <= fhi + 1e-12 && cost < bf_best) bf_best = cost;
        return;
    }
    for (int j = 0; j < nu; ++j) {
        double xn, c;
        int32_t inf;
        bf_model(&xn, &c, &inf, k, &x, &ctl[j], 1, NULL);
        if (xn < lo - 1e-12 || xn > hi + 1e-12) continue;
        brute(k + 1, N, xn, cost + c, ctl, nu, lo, hi, flo, fhi);
    }
}

static void test_brute_force(void)
{
    enum { N = 7, NU = 5 };
    for (int handling = 0; handling <= 1; ++handling) {
        pt_dp *dp = bf_problem(N, handling);
        CHECK_OK(pt_dp_solve(dp));
        double cost, back;
        CHECK_OK(pt_dp_optimal_cost(&cost, &back, dp));
        bf_best = HUGE_VAL;
        brute(0, N, BF_X0, 0.0, bf_controls, NU, 0.0, 1.0, BF_FINAL_LO, BF_FINAL_HI);
        CHECK_NEAR(cost, bf_best, 1e-12);
        CHECK_NEAR(back, bf_best, 1e-12);
        double xs[N + 1];
        size_t needed;
        CHECK_OK(pt_dp_trajectory(xs, NULL, NULL, N + 1, &needed, dp));
        CHECK(needed == N + 1);
        CHECK(xs[0] == BF_X0 && xs[N] >= BF_FINAL_LO - 1e-12 && xs[N] <= BF_FINAL_HI + 1e-12);
        pt_dp_free(dp);
    }
}

/* Controls off the grid: next states fall between nodes and the cost-to-go
 * is interpolated. The forward pass applies the policy to the real model,
 * so its cost is that of a real control sequence: never below the brute
 * force optimum over all sequences; 21 nodes miss it by about 1 %, 201
 * and 2001 find the optimal sequence itself. */
enum { BFI_N = 7, BFI_NU = 5 };
static const double bfi_ctl[BFI_NU] = {-0.083, -0.037, 0.0, 0.041, 0.09};

/* The off-grid problem from 0.2 into [0.45, 0.55] on nx nodes of `grid`:
 * the forward cost above the brute-force optimum bf_best, relative (the
 * window met, never below the optimum: a real sequence cannot beat it). */
static double bfi_gap(int nx, int grid)
{
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, BFI_N, BFI_NU, 1));
    CHECK_OK(pt_dp_set_controls(dp, bfi_ctl, BFI_NU));
    CHECK_OK(pt_dp_set_model(dp, bf_model, NULL));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_POINTS, nx));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.2));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.45));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.55));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
    CHECK_OK(pt_dp_solve(dp));
    double cost = HUGE_VAL, xs[BFI_N + 1];
    size_t needed;
    CHECK_OK(pt_dp_optimal_cost(&cost, NULL, dp));
    CHECK_OK(pt_dp_trajectory(xs, NULL, NULL, BFI_N + 1, &needed, dp));
    CHECK(xs[BFI_N] >= 0.45 - 1e-12 && xs[BFI_N] <= 0.55 + 1e-12);
    pt_dp_free(dp);
    const double gap = (cost - bf_best) / bf_best;
    CHECK(gap >= -1e-12);
    return gap;
}

static void test_brute_force_interpolated(void)
{
    bf_best = HUGE_VAL;
    brute(0, BFI_N, 0.2, 0.0, bfi_ctl, BFI_NU, 0.0, 1.0, 0.45, 0.55);
    CHECK(bf_best < HUGE_VAL);
    const int grids[3] = {21, 201, 2001};
    double gap[3];
    for (int g = 0; g < 3; ++g) gap[g] = bfi_gap(grids[g], PT_DP_GRID_FIXED);
    CHECK(gap[0] > 1e-3);                     /* the coarse grid's interpolation error is real */
    CHECK(gap[1] < 1e-12 && gap[2] < 1e-12); /* the fine grids find the optimal sequence */
    printf("brute force with interpolation: optimum %.9f; DP above it by %.3g %% (21 nodes), %.3g %% (201), %.3g %% "
           "(2001)\n",
           bf_best, 100 * gap[0], 100 * gap[1], 100 * gap[2]);
}

/* ---- linear-quadratic: Riccati ------------------------------------------- */

/* x' = x + u, cost = x^2 + u^2, free final state. */
static int32_t lq_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                        void *ud)
{
    (void)k;
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        xn[i] = x[i] + u[i];
        c[i] = x[i] * x[i] + u[i] * u[i];
        inf[i] = 0;
    }
    return 0;
}

static double lq_error(int nx, int nu)
{
    enum { N = 10 };
    double P = 0.0; /* Riccati: P_k = 1 + P - P^2 / (1 + P) */
    for (int k = 0; k < N; ++k) P = 1.0 + P - P * P / (1.0 + P);
    double exact = P * 1.0 * 1.0;
    double *ctl = malloc((size_t)nu * sizeof *ctl);
    for (int j = 0; j < nu; ++j) ctl[j] = -1.0 + 1.2 * j / (nu - 1);
    pt_dp *dp;
    pt_dp_new(&dp, N, nu, 1);
    pt_dp_set_controls(dp, ctl, (size_t)nu);
    pt_dp_set_model(dp, lq_model, NULL);
    pt_dp_set_param(dp, PT_DP_STATE_POINTS, nx);
    pt_dp_set_param(dp, PT_DP_STATE_MIN, -0.5);
    pt_dp_set_param(dp, PT_DP_STATE_MAX, 1.5);
    pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 1.0);
    double cost = HUGE_VAL;
    if (pt_dp_solve(dp) == PT_OK) pt_dp_optimal_cost(&cost, NULL, dp);
    pt_dp_free(dp);
    free(ctl);
    return fabs(cost - exact) / exact;
}

static void test_linear_quadratic(void)
{
    double e1 = lq_error(41, 61), e2 = lq_error(201, 301), e3 = lq_error(801, 1201);
    CHECK(e1 < 2e-2);
    CHECK(e2 < 2e-3);
    CHECK(e3 < 2e-4);
    CHECK(e3 < e2 && e2 < e1); /* converges as both grids are refined */
}

/* ---- terminal-constrained quadratic: closed form ------------------------- */

/* x' = x - u * 0.01 (a battery: u is the power drawn), cost = (u - d_k)^2
 * (fuel grows away from the demand), x_N = x_0 within the default tolerance
 * (half a grid step). Lagrange: u_k = d_k + mu with mu = (100 (x_0 - x_N) -
 * sum d) / N, cost = N mu^2, minimised over the final window. The demand is
 * chosen so that the state stays within its bounds. */
enum { TQ_N = 120 };
static double tq_demand[TQ_N];
static int32_t tq_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                        void *ud)
{
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        xn[i] = x[i] - 0.01 * u[i];
        c[i] = (u[i] - tq_demand[k]) * (u[i] - tq_demand[k]);
        inf[i] = 0;
    }
    return 0;
}

static double tq_solve(int handling, int nx, int nu, double *final_x)
{
    double *ctl = malloc((size_t)nu * sizeof *ctl);
    for (int j = 0; j < nu; ++j) ctl[j] = -3.0 + 6.0 * j / (nu - 1);
    pt_dp *dp;
    pt_dp_new(&dp, TQ_N, nu, 1);
    pt_dp_set_controls(dp, ctl, (size_t)nu);
    pt_dp_set_model(dp, tq_model, NULL);
    dp_test_grid(dp, nx, 0.6, 0.6);
    pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, handling);
    pt_dp_set_param(dp, PT_DP_PENALTY_COST, 1e3);
    double cost = HUGE_VAL;
    if (pt_dp_solve(dp) == PT_OK) {
        pt_dp_optimal_cost(&cost, NULL, dp);
        double xs[TQ_N + 1];
        size_t needed;
        pt_dp_trajectory(xs, NULL, NULL, TQ_N + 1, &needed, dp);
        *final_x = xs[TQ_N];
    }
    pt_dp_free(dp);
    free(ctl);
    return cost;
}

static void test_terminal_constraint(void)
{
    double sum = 0.0;
    for (int k = 0; k < TQ_N; ++k) {
        tq_demand[k] = 0.8 * sin(0.15 * k) + 0.3;
        sum += tq_demand[k];
    }
    /* the optimum over final states in [0.6 - tol, 0.6 + tol]: sum d > 0, so
     * the cost falls as x_N falls: the lower edge */
    double tol61 = 0.5 * 0.4 / 60, tol401 = 0.5 * 0.4 / 400;
    double mu61 = (100.0 * tol61 - sum) / TQ_N, mu401 = (100.0 * tol401 - sum) / TQ_N;
    double exact = TQ_N * mu61 * mu61, exact401 = TQ_N * mu401 * mu401;
    double xf;
    /* boundary lines, 61 nodes: within 0.5 %, on the window's edge */
    double c61 = tq_solve(PT_DP_BOUNDARY_LINE, 61, 601, &xf);
    CHECK(fabs(c61 - exact) / exact < 5e-3);
    CHECK_NEAR(xf, 0.6 - tol61, 1e-4); /* the control grid moves x by steps of 1e-4 */
    double c401 = tq_solve(PT_DP_BOUNDARY_LINE, 401, 601, &xf);
    CHECK(fabs(c401 - exact401) / exact401 < 1e-3);
    CHECK_NEAR(xf, 0.6 - tol401, 1e-4);
    /* the plain penalty interpolated like a cost leaks into feasible costs:
     * its answer is worse than the boundary line's at the same grid */
    double xp = 0.0;
    double cp = tq_solve(PT_DP_PENALTY, 61, 601, &xp);
    CHECK(cp < HUGE_VAL);                    /* it solves (the penalty caps the cost-to-go) */
    CHECK(cp - exact > 5.0 * (c61 - exact)); /* 6.2 % above the optimum against 0.26 % */
    printf("terminal-constrained quadratic: exact %.6f, boundary line 61 nodes %.6f (%.3f %%), 401 nodes %.6f (%.4f %%),"
           " penalty 61 nodes %.6f with final state %.6f\n",
           exact, c61, 100 * (c61 - exact) / exact, c401, 100 * (c401 - exact401) / exact401, cp, xp);
}

/* ---- infeasible, cancel, threads, parameters ----------------------------- */

/* x' = x + u with |u| <= 0.01: a final window far from x_0 is unreachable.
 * States above 0.9 are infeasible with reason 3. */
static int32_t slow_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                          void *ud)
{
    (void)k;
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        xn[i] = x[i] + u[i];
        c[i] = fabs(u[i]);
        inf[i] = x[i] > 0.9 ? 3 : 0;
    }
    return 0;
}

static int32_t cancel_at_3(int32_t done, int32_t total, void *ud)
{
    (void)total;
    ++*(int *)ud;
    return done >= 3;
}

/* The infeasible cases on `grid` (the lines' grid must give the same
 * stage, reason and reachable states): x_0 outside the lines, then a window
 * inside the infeasible region. */
static void infeasible_cases(pt_dp *dp, int grid)
{
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.1));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.5));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.6));
    CHECK_ERR(pt_dp_solve(dp), PT_E_INFEASIBLE,
              "dp: infeasible: from x_0 = 0.1 the final window cannot be reached (reachable initial states: [0.4, 0.7])");
    int32_t stage = -1, reason = -1;
    CHECK_OK(pt_dp_infeasibility(&stage, &reason, dp));
    CHECK(stage == 0 && reason == 0);
    /* a window inside the infeasible region: lost at the last stage, reason 3 */
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.95));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.96));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 1.0));
    CHECK(pt_dp_solve(dp) == PT_E_INFEASIBLE);
    CHECK_OK(pt_dp_infeasibility(&stage, &reason, dp));
    CHECK(stage == 9 && reason == 3);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, PT_DP_GRID_FIXED));
}

static void test_infeasible_and_cancel(void)
{
    const double ctl[3] = {-0.01, 0.0, 0.01};
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, 10, 3, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 3));
    CHECK_ERR(pt_dp_solve(dp), PT_E_STATE, "dp: no model set (pt_dp_set_model)");
    CHECK_OK(pt_dp_set_model(dp, slow_model, NULL));
    infeasible_cases(dp, PT_DP_GRID_FIXED);
    infeasible_cases(dp, PT_DP_GRID_LINES);
    double v;
    CHECK_ERR(pt_dp_optimal_cost(&v, NULL, dp), PT_E_STATE, "pt_dp_optimal_cost: no successful solve yet");
    /* cancellation */
    int calls = 0;
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.5));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.45));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.55));
    CHECK_OK(pt_dp_set_progress(dp, cancel_at_3, &calls));
    CHECK_ERR(pt_dp_solve(dp), PT_E_CANCELLED, "dp: cancelled by the progress callback at stage 7");
    CHECK(calls == 3);
    CHECK_OK(pt_dp_set_progress(dp, NULL, NULL));
    CHECK_OK(pt_dp_solve(dp));
    /* parameters */
    CHECK_ERR(pt_dp_set_param(dp, PT_DP_STATE_POINTS, 1.5), PT_E_RANGE,
              "PT_DP_STATE_POINTS: expected an integer in [2, 100000], got 1.5");
    CHECK_ERR(pt_dp_set_param(dp, PT_DP_THREADS, 0), PT_E_RANGE, "PT_DP_THREADS: expected an integer in [1, 64], got 0");
    CHECK_ERR(pt_dp_set_param(dp, (pt_dp_param)99, 1), PT_E_INVALID_ARG, "pt_dp_set_param: unknown parameter 99");
    CHECK_ERR(pt_dp_set_controls(dp, ctl, 2), PT_E_INVALID_ARG,
              "pt_dp_set_controls: expected 3 values (controls x control_dims), got 2");
    double lo, hi;
    CHECK_OK(pt_dp_param_bounds(&lo, &hi, PT_DP_STATE_POINTS));
    CHECK(lo == 2 && hi == 100000);
    pt_dp_free(dp);
    pt_dp_free(NULL);
    pt_dp *bad = (pt_dp *)1;
    CHECK_ERR(pt_dp_new(&bad, 0, 3, 1), PT_E_RANGE, "pt_dp_new: stages: expected an integer >= 1, got 0");
    CHECK(bad == NULL);
}

static void test_threads_bit_identical(void)
{
    double ref_x[TQ_N + 1], x2[TQ_N + 1], ref_c, c2;
    int32_t ref_u[TQ_N + 1], u2[TQ_N + 1];
    for (int threads = 1; threads <= 2; ++threads) {
        double ctl[201];
        for (int j = 0; j < 201; ++j) ctl[j] = -3.0 + 6.0 * j / 200;
        pt_dp *dp;
        pt_dp_new(&dp, TQ_N, 201, 1);
        pt_dp_set_controls(dp, ctl, 201);
        pt_dp_set_model(dp, tq_model, NULL);
        dp_test_grid(dp, 301, 0.59, 0.61);
        pt_dp_set_param(dp, PT_DP_THREADS, threads);
        pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1);
        CHECK_OK(pt_dp_solve(dp));
        size_t needed;
        pt_dp_trajectory(threads == 1 ? ref_x : x2, threads == 1 ? ref_u : u2, NULL, TQ_N + 1, &needed, dp);
        pt_dp_optimal_cost(threads == 1 ? &ref_c : &c2, NULL, dp);
        pt_dp_free(dp);
    }
    CHECK(ref_c == c2);
    CHECK(memcmp(ref_x, x2, sizeof ref_x) == 0);
    CHECK(memcmp(ref_u, u2, TQ_N * sizeof(int32_t)) == 0);
}

/* ---- a hybrid-like model: convergence under grid refinement ------------- */

enum { HV_N = 300 };
static double hv_demand[HV_N];

/* Rint battery (paper 002 eq. 11-13) and a convex fuel curve; the battery
 * share of the demand is the control. */
static int32_t hv_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                        void *ud)
{
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        double p_b = u[i] * hv_demand[k], p_e = hv_demand[k] - p_b;
        inf[i] = hv_battery_step(x[i], p_b, p_e, &xn[i]);
        c[i] = hv_fuel(p_e);
    }
    return 0;
}

static double hv_solve(int nx, double *gap)
{
    double ctl[21];
    for (int j = 0; j < 21; ++j) ctl[j] = -1.0 + 0.1 * j;
    pt_dp *dp;
    pt_dp_new(&dp, HV_N, 21, 1);
    pt_dp_set_controls(dp, ctl, 21);
    pt_dp_set_model(dp, hv_model, NULL);
    dp_test_grid(dp, nx, 0.6, 0.6);
    pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.004); /* the same window on every grid */
    double cost = HUGE_VAL, back = HUGE_VAL;
    CHECK_OK(pt_dp_solve(dp));
    pt_dp_optimal_cost(&cost, &back, dp);
    /* linear interpolation overestimates a convex cost-to-go, so the backward
     * value lies above the cost of the trajectory the forward pass finds */
    CHECK(back >= cost - 1e-9);
    pt_dp_free(dp);
    *gap = (back - cost) / cost;
    return cost;
}

static void test_hybrid_convergence(void)
{
    for (int k = 0; k < HV_N; ++k) {
        double v = 12.0 * fabs(sin(k * 0.021)) + 2.0 * sin(k * 0.13);
        double a = 12.0 * 0.021 * cos(k * 0.021) * (sin(k * 0.021) >= 0 ? 1 : -1);
        hv_demand[k] = v * (1500.0 * a + 150.0 + 0.4 * v * v);
    }
    /* The SOC moves by at most 0.002 a stage, less than a 61-node cell
     * (0.0067): the interpolation error of each stage accumulates (about
     * N J'' dx^2 / 8) and the coarse grids are a few per cent high. Measured:
     * 61 nodes +3.1 %, 201 +1.2 %, 801 -0.07 % against 3201 nodes. */
    double g61, g201, g801, g3201;
    double c61 = hv_solve(61, &g61), c201 = hv_solve(201, &g201), c801 = hv_solve(801, &g801),
           c3201 = hv_solve(3201, &g3201);
    printf("hybrid-like model: 61 nodes %.4f (backward +%.2f %%), 201 %.4f (+%.2f %%), 801 %.4f (+%.2f %%),"
           " 3201 %.4f (+%.2f %%)\n", c61, 100 * g61, c201, 100 * g201, c801, 100 * g801, c3201, 100 * g3201);
    CHECK(fabs(c61 - c3201) / c3201 < 5e-2);
    CHECK(fabs(c201 - c3201) / c3201 < 2e-2);
    CHECK(fabs(c801 - c3201) / c3201 < 3e-3);
    CHECK(g3201 < g801 && g801 < g201 && g201 < g61); /* the backward value converges from above */
}

/* ---- memory bounded by checkpoints --------------------------------------- */

typedef struct hv_run {
    double cost, back, x[HV_N + 1];
    int32_t u[HV_N + 1];
    size_t bytes;
} hv_run;

static pt_status hv_limited(double limit, int threads, hv_run *r, pt_dp **keep)
{
    double ctl[21];
    for (int j = 0; j < 21; ++j) ctl[j] = -1.0 + 0.1 * j;
    pt_dp *dp;
    pt_dp_new(&dp, HV_N, 21, 1);
    pt_dp_set_controls(dp, ctl, 21);
    pt_dp_set_model(dp, hv_model, NULL);
    dp_test_grid(dp, 201, 0.6, 0.6);
    pt_dp_set_param(dp, PT_DP_THREADS, threads);
    pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MEMORY_LIMIT, limit));
    pt_status s = pt_dp_solve(dp);
    if (s == PT_OK) {
        size_t needed;
        pt_dp_optimal_cost(&r->cost, &r->back, dp);
        pt_dp_trajectory(r->x, r->u, NULL, HV_N + 1, &needed, dp);
        pt_dp_memory_bytes(&r->bytes, dp);
    }
    if (keep) *keep = dp;
    else pt_dp_free(dp);
    return s;
}

static void test_memory_limit(void)
{
    static hv_run full, part, part2;
    CHECK_OK(hv_limited(0, 1, &full, NULL)); /* no limit: every row kept */
    CHECK(full.bytes > (size_t)(HV_N + 1) * 201 * sizeof(double));
    /* half the memory: rows at checkpoints every ceil(sqrt(300)) = 18 stages */
    pt_dp *dp = NULL;
    CHECK_OK(hv_limited((double)(full.bytes / 2), 1, &part, &dp));
    CHECK(part.bytes <= full.bytes / 2);
    CHECK(part.cost == full.cost && part.back == full.back);
    CHECK(memcmp(part.x, full.x, sizeof full.x) == 0 && memcmp(part.u, full.u, HV_N * sizeof(int32_t)) == 0);
    printf("memory limit: every row %zu bytes, checkpoints %zu bytes, the same trajectory\n", full.bytes, part.bytes);
    double v0, v18;
    CHECK_OK(pt_dp_cost_to_go(&v0, dp, 0, 0.6));
    CHECK(v0 == full.back);
    CHECK_OK(pt_dp_cost_to_go(&v18, dp, 18, full.x[18])); /* a checkpoint */
    CHECK_ERR(pt_dp_cost_to_go(&v18, dp, 17, 0.6), PT_E_LIMIT,
              "pt_dp_cost_to_go: the cost-to-go of stage 17 was not kept (PT_DP_MEMORY_LIMIT: rows kept every 18 "
              "stages, and those of stages 289..299)");
    pt_dp_free(dp);
    CHECK_OK(hv_limited((double)(full.bytes / 2), 2, &part2, NULL)); /* two threads */
    CHECK(part2.cost == full.cost && memcmp(part2.u, full.u, HV_N * sizeof(int32_t)) == 0);
    /* too small even with checkpoints: refused before anything is allocated */
    CHECK(hv_limited(20000, 1, &part, NULL) == PT_E_LIMIT);
    CHECK(strstr(pt_last_error(), "even with checkpoints, above PT_DP_MEMORY_LIMIT = 20000") != NULL);
    double lim = 0;
    pt_dp_new(&dp, 3, 1, 1);
    CHECK_OK(pt_dp_get_param(&lim, dp, PT_DP_MEMORY_LIMIT));
    CHECK(lim == 1073741824.0); /* 1 GiB by default */
    pt_dp_free(dp);
}

/* ---- a final window narrower than a grid step ----------------------------- */

/* x' = x + u, except that the last stage cannot move the state (a stop):
 * the window [0.515, 0.525] holds no node of the 0.1 grid, so the states
 * that reach it at the last stage lie strictly inside one cell; both
 * boundary lines fall there and the optimum (stay: cost 0) is found. */
static int32_t stop_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                          void *ud)
{
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        xn[i] = k == 4 ? x[i] : x[i] + u[i];
        c[i] = fabs(u[i]) + (k == 4 ? 0.0 : 0.1 * x[i]);
        inf[i] = 0;
    }
    return 0;
}

static void narrow_window(int grid)
{
    const double ctl[3] = {-0.004, 0.0, 0.004};
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, 5, 3, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 3));
    CHECK_OK(pt_dp_set_model(dp, stop_model, NULL));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_POINTS, 11));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.524));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.515));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.525));
    CHECK_OK(pt_dp_solve(dp));
    double cost, xs[6], lo[6], hi[6];
    size_t needed;
    CHECK_OK(pt_dp_optimal_cost(&cost, NULL, dp));
    CHECK_OK(pt_dp_trajectory(xs, NULL, NULL, 6, &needed, dp));
    CHECK_OK(pt_dp_boundary(lo, hi, 6, &needed, dp));
    CHECK(xs[5] >= 0.515 - 1e-12 && xs[5] <= 0.525 + 1e-12);
    CHECK_NEAR(lo[4], 0.515, 1e-9); /* the stop keeps the state: the lines at stage 4 are the window */
    CHECK_NEAR(hi[4], 0.525, 1e-9);
    /* a move costs 0.004 and saves at most 3 x 0.0004 of state cost: the
     * optimum stays at 0.524 (inside the window), cost 0.1 x 4 x 0.524 */
    CHECK_NEAR(cost, 0.1 * 4 * 0.524, 1e-12);
    CHECK_NEAR(xs[5], 0.524, 1e-15);
    pt_dp_free(dp);
}


/* ---- PT_DP_GRID_LINES: the grid re-spread between the lines --------------- */

/* hv_solve's problem on either grid, with its trajectory and lines. */
static double hv_grid_solve(int nx, int grid, double limit, hv_run *r, double *lo, double *hi)
{
    double ctl[21];
    for (int j = 0; j < 21; ++j) ctl[j] = -1.0 + 0.1 * j;
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, HV_N, 21, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 21));
    CHECK_OK(pt_dp_set_model(dp, hv_model, NULL));
    dp_test_grid(dp, nx, 0.6, 0.6);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.004));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MEMORY_LIMIT, limit));
    CHECK_OK(pt_dp_solve(dp));
    size_t needed;
    CHECK_OK(pt_dp_optimal_cost(&r->cost, &r->back, dp));
    CHECK_OK(pt_dp_trajectory(r->x, r->u, NULL, HV_N + 1, &needed, dp));
    CHECK_OK(pt_dp_memory_bytes(&r->bytes, dp));
    if (lo) CHECK_OK(pt_dp_boundary(lo, hi, HV_N + 1, &needed, dp));
    if (lo) { /* the lines' own costs are the cost-to-go at the lines (both are nodes) */
        double jl[HV_N + 1], jh[HV_N + 1], v;
        CHECK_OK(pt_dp_boundary_cost(jl, jh, HV_N + 1, &needed, dp, 0));
        for (int k = 0; k <= HV_N; k += 37) {
            CHECK_OK(pt_dp_cost_to_go(&v, dp, k, lo[k]));
            CHECK(fabs(v - jl[k]) <= 1e-12 * (1.0 + fabs(v)));
            CHECK_OK(pt_dp_cost_to_go(&v, dp, k, hi[k]));
            CHECK(fabs(v - jh[k]) <= 1e-12 * (1.0 + fabs(v))); /* the last node within ulps of the line */
        }
    }
    pt_dp_free(dp);
    return r->cost;
}

/* The hybrid-like model of test_hybrid_convergence, whose coarse fixed grid
 * is a few per cent high and converges slowly (measured: 61 nodes 37.2182,
 * 801 36.0801, 3201 36.1043, 12801 36.0778). The lines' grid converges
 * from above and faster (61 nodes 36.1043, 201 36.0801, 801 36.0790, 3201
 * 36.0588, 12801 36.0516 with a backward gap of 0.008 %): 61 nodes are
 * 0.13 % above its 3201 nodes and 0.15 % above 12801, against 3.2 % on the
 * fixed grid. The terminal window is met, the trajectory stays between the
 * lines, and checkpoints (PT_DP_MEMORY_LIMIT) give the same bits. */
static void test_lines_grid(void)
{
    static hv_run f61, l61, l201, f3201, l3201, lck;
    static double lo[HV_N + 1], hi[HV_N + 1];
    hv_grid_solve(61, PT_DP_GRID_FIXED, 0, &f61, NULL, NULL);
    hv_grid_solve(61, PT_DP_GRID_LINES, 0, &l61, lo, hi);
    hv_grid_solve(201, PT_DP_GRID_LINES, 0, &l201, NULL, NULL);
    hv_grid_solve(3201, PT_DP_GRID_FIXED, 0, &f3201, NULL, NULL);
    hv_grid_solve(3201, PT_DP_GRID_LINES, 0, &l3201, NULL, NULL);
    CHECK(l61.back >= l61.cost && l201.back >= l201.cost); /* the interpolation stays an upper bound */
    const double ref = f3201.cost;
    printf("lines' grid, hybrid-like model, against its 3201 nodes (%.4f): lines 61 %+.3f %%, 201 %+.3f %%; fixed "
           "61 %+.3f %%, 3201 %+.3f %%\n",
           l3201.cost, 100 * (l61.cost / l3201.cost - 1), 100 * (l201.cost / l3201.cost - 1),
           100 * (f61.cost / l3201.cost - 1), 100 * (ref / l3201.cost - 1));
    const double conv = l3201.cost;
    CHECK(l61.cost >= l201.cost && l201.cost >= conv);        /* from above */
    CHECK(l61.cost / conv - 1 < 2e-3 && f61.cost / conv - 1 > 2e-2); /* 0.13 % against 3.2 % */
    CHECK(conv < ref && l201.cost < f61.cost);                /* below the fixed grid of as many nodes */
    CHECK((l3201.back - conv) / conv < 1e-3);                 /* converged: backward value near the trajectory's */
    CHECK(l61.x[HV_N] >= 0.596 - 1e-9 && l61.x[HV_N] <= 0.604 + 1e-9);
    int inside = 1, narrowed = 0;
    for (int k = 0; k <= HV_N; ++k) {
        inside &= l61.x[k] >= lo[k] - 1e-9 && l61.x[k] <= hi[k] + 1e-9;
        narrowed += hi[k] - lo[k] < 0.2; /* half the state range: nodes twice as dense there */
    }
    CHECK(inside);
    CHECK(narrowed > HV_N / 10);
    /* checkpoints: the rows between them recomputed on the same grids */
    hv_grid_solve(61, PT_DP_GRID_LINES, (double)(l61.bytes / 2), &lck, NULL, NULL);
    CHECK(lck.bytes <= l61.bytes / 2);
    CHECK(lck.cost == l61.cost && lck.back == l61.back);
    CHECK(memcmp(lck.x, l61.x, sizeof lck.x) == 0 && memcmp(lck.u, l61.u, HV_N * sizeof(int32_t)) == 0);
    /* the forward pass from another state is a new solve from there, bit for bit */
    {
        double ctl[21];
        for (int j = 0; j < 21; ++j) ctl[j] = -1.0 + 0.1 * j;
        pt_dp *a, *b;
        static double xa[HV_N + 1], xb[HV_N + 1];
        int32_t ua[HV_N + 1], ub[HV_N + 1];
        double ca = 0, cb = 0;
        size_t needed;
        for (int q = 0; q < 2; ++q) {
            pt_dp **h = q ? &b : &a;
            CHECK_OK(pt_dp_new(h, HV_N, 21, 1));
            CHECK_OK(pt_dp_set_controls(*h, ctl, 21));
            CHECK_OK(pt_dp_set_model(*h, hv_model, NULL));
            dp_test_grid(*h, 61, 0.6, 0.6);
            CHECK_OK(pt_dp_set_param(*h, PT_DP_FINAL_TOLERANCE, 0.004));
            CHECK_OK(pt_dp_set_param(*h, PT_DP_GRID, PT_DP_GRID_LINES));
            if (q) CHECK_OK(pt_dp_set_param(*h, PT_DP_STATE_INITIAL, 0.63));
            CHECK_OK(pt_dp_solve(*h));
        }
        CHECK_OK(pt_dp_forward_from(xa, ua, NULL, NULL, HV_N + 1, &needed, &ca, a, 0.63, 0));
        CHECK_OK(pt_dp_optimal_cost(&cb, NULL, b));
        CHECK_OK(pt_dp_trajectory(xb, ub, NULL, HV_N + 1, &needed, b));
        CHECK(ca == cb && memcmp(xa, xb, sizeof xa) == 0 && memcmp(ua, ub, HV_N * sizeof(int32_t)) == 0);
        pt_dp_free(a);
        pt_dp_free(b);
    }
    /* it follows lines, so it needs them */
    pt_dp *dp = bf_problem(4, PT_DP_PENALTY);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, PT_DP_GRID_LINES));
    CHECK_ERR(pt_dp_solve(dp), PT_E_RANGE,
              "dp: PT_DP_GRID = PT_DP_GRID_LINES follows the boundary lines and needs PT_DP_INFEASIBLE_HANDLING = "
              "PT_DP_BOUNDARY_LINE (0), got 2 (pt_dpmodel: PT_DPM_GRID, PT_DPM_INFEASIBLE_HANDLING)");
    CHECK(pt_dp_set_param(dp, PT_DP_GRID, 2) == PT_E_RANGE);
    double g = -1;
    CHECK_OK(pt_dp_get_param(&g, dp, PT_DP_GRID));
    CHECK(g == PT_DP_GRID_LINES);
    pt_dp_free(dp);
    CHECK_OK(pt_dp_new(&dp, 3, 1, 1));
    CHECK_OK(pt_dp_get_param(&g, dp, PT_DP_GRID));
    CHECK(g == PT_DP_GRID_FIXED); /* the default */
    pt_dp_free(dp);
}

/* Brute force over every control sequence (test_brute_force_interpolated's
 * problem): the lines' grid's forward cost is that of a real sequence, so
 * never below the optimum; measured, it finds the optimal sequence from 11
 * nodes on, where the fixed grid is 4.1 % (11) and 1.2 % (21) above. */
static void test_lines_grid_brute_force(void)
{
    bf_best = HUGE_VAL;
    brute(0, BFI_N, 0.2, 0.0, bfi_ctl, BFI_NU, 0.0, 1.0, 0.45, 0.55);
    double gap[2][3];
    const int grids[3] = {11, 21, 201};
    for (int grid = 0; grid <= 1; ++grid)
        for (int g = 0; g < 3; ++g) gap[grid][g] = bfi_gap(grids[g], grid);
    printf("brute force, lines' grid: above the optimum by %.3g / %.3g / %.3g %% (11 / 21 / 201 nodes; fixed grid "
           "%.3g / %.3g / %.3g %%)\n",
           100 * gap[1][0], 100 * gap[1][1], 100 * gap[1][2], 100 * gap[0][0], 100 * gap[0][1], 100 * gap[0][2]);
    CHECK(gap[0][0] > 1e-2 && gap[0][1] > 1e-3); /* the fixed grid misses it at 11 and 21 nodes */
    CHECK(gap[1][0] < 1e-12 && gap[1][1] < 1e-12 && gap[1][2] < 1e-12); /* the lines' grid finds the optimal sequence */
}


/* The lines' grid at an edge: an exact final state (the infeasible cases
 * and a window narrower than a grid step: infeasible_cases, narrow_window). */
static void test_lines_grid_edges(void)
{
    for (int grid = 0; grid <= 1; ++grid) {
        double cost, xs[8];
        size_t needed;
        pt_dp *dp;
        /* x_N = 0.5 exactly (bf_model, grid-aligned controls): the states
         * that reach it are isolated points (0.5 + multiples of 0.05), which
         * the fixed grid's nodes are and the lines' grid's interior nodes
         * are not: refused there (a zero width), infeasible with a hint
         * at a tolerance of 1e-3; at 0.03, wider than a control step, the
         * states between the lines all reach it and the brute force of
         * that window is found */
        dp = bf_problem(7, PT_DP_BOUNDARY_LINE);
        CHECK_OK(pt_dp_set_param(dp, PT_DP_GRID, grid));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.5));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.5));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.0));
        if (grid) {
            CHECK_ERR(pt_dp_solve(dp), PT_E_RANGE,
                      "dp: PT_DP_GRID = PT_DP_GRID_LINES needs a final window of positive width, got the single state "
                      "0.5 (PT_DP_FINAL_TOLERANCE > 0 widens an equality window)");
            CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 1e-3));
            CHECK(pt_dp_solve(dp) == PT_E_INFEASIBLE);
            CHECK(strstr(pt_last_error(), "PT_DP_GRID_LINES: some nodes between the next stage's lines cannot reach it") !=
                  NULL);
            CHECK_OK(pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.03)); /* wider than a control step */
        }
        CHECK_OK(pt_dp_solve(dp));
        CHECK_OK(pt_dp_optimal_cost(&cost, NULL, dp));
        CHECK_OK(pt_dp_trajectory(xs, NULL, NULL, 8, &needed, dp));
        bf_best = HUGE_VAL;
        brute(0, 7, BF_X0, 0.0, bf_controls, 5, 0.0, 1.0, 0.5 - 0.03 * grid, 0.5 + 0.03 * grid);
        printf("exact final state, %s grid: %.12f, brute force %.12f, x_N %.6f\n", grid ? "lines'" : "fixed", cost,
               bf_best, xs[7]);
        CHECK_NEAR(cost, bf_best, 1e-12);
        CHECK(fabs(xs[7] - 0.5) <= 0.03 * grid + 1e-12);
        pt_dp_free(dp);
    }
}

int main(void)
{
    test_brute_force();
    test_brute_force_interpolated();
    test_linear_quadratic();
    test_terminal_constraint();
    test_infeasible_and_cancel();
    test_threads_bit_identical();
    test_hybrid_convergence();
    narrow_window(PT_DP_GRID_FIXED);
    narrow_window(PT_DP_GRID_LINES); /* the same lines and optimum on the lines' grid */
    test_memory_limit();
    test_lines_grid();
    test_lines_grid_brute_force();
    test_lines_grid_edges();
    return pt_test_done("test_dp");
}
