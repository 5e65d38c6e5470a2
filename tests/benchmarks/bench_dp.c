/* The DP solver through a user's own model against a hand-written C solver
 * of the same problem (dp_reference.c), on the parallel hybrid of
 * dp_ref_model.h: 661 stages of UDDS, SOC in [0.4, 0.8] from 0.6 into
 * [0.59, 0.61], 21 torque splits. Runs interleaved (reference, then each
 * route, per repetition; the best of each is printed):
 *
 *   reference        the hand-written solver (DPM's plain method: a finite
 *                    penalty of 1e3 g outside, fixed grid)
 *   fast, pen        pt_dp_set_callbacks() under PT_DP_PENALTY = 1e3: the
 *                    reference's own method, so its backward cost must be
 *                    the reference's to the last bit (printed "same")
 *   fast             pt_dp_set_callbacks(), boundary lines (the default)
 *   fast, lines      the same on PT_DP_GRID_LINES (nodes re-spread between
 *                    each stage's lines, as DPM's boundary-line method; the
 *                    run call gets node0 = -1, so no per-node tables)
 *   per-pair         pt_dp_set_model(), the DPM-style per-pair model
 *
 * and the solver's own share of the fast route: its time less that of the
 * model's own calls replayed alone (every stage, feasible control and
 * sub-block of nodes, as the backward pass makes them), per
 * (stage x state x control). One and two threads; the workers the solver
 * used are printed. Then the accuracy on both grids: the forward fuel at
 * 61 .. 2401 SOC points against the 2401-point fixed grid's.
 *
 *   bench_dp [REPS]                       all cases
 *   bench_dp --one ROUTE NX THREADS REPS  one case (callgrind): ROUTE ref|fast|pen|pair|lines
 *   bench_dp --accuracy                   the accuracy table only
 *   bench_dp --threads [REPS]             one against two threads only */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

#include "dp_reference.h"

static ref_problem P;
static const double PENALTY = 1e3; /* g, as DPM's default */
static const double X_MIN = 0.4, X_MAX = 0.8, X0 = 0.6, F_LO = 0.59, F_HI = 0.61;

/* ---- the model as a user writes it for the fast interface ---------------- */

typedef struct hev {
    ref_cell *node; /* per grid node */
    int32_t nx;
} hev;

static int32_t hev_stage(int32_t *feasible, double *cost, int32_t *cost_fixed, int32_t k, int32_t nu, void *ud)
{
    (void)ud;
    for (int32_t j = 0; j < nu; ++j) {
        double pb = P.p_b[(size_t)k * nu + j];
        feasible[j] = pb == pb;
        cost[j] = P.fuel[(size_t)k * nu + j];
    }
    *cost_fixed = 1;
    return 0;
}

static int32_t hev_run(double *xn, double *cost, int32_t *inf, int32_t k, int32_t j, const double *u,
                       const double *x, int32_t node0, int32_t n, void *ud)
{
    (void)cost;
    (void)u;
    (void)inf; /* NaN next states mark the infeasible pairs */
    const hev *h = ud;
    const double pb = P.p_b[(size_t)k * P.nu + j];
    if (node0 >= 0) {
        const ref_cell *c = h->node + node0;
        for (int32_t i = 0; i < n; ++i) xn[i] = ref_step(&c[i], x[i], pb, P.dtq, P.i_max);
    } else {
        for (int32_t i = 0; i < n; ++i) {
            ref_cell c = ref_cell_at(x[i]);
            xn[i] = ref_step(&c, x[i], pb, P.dtq, P.i_max);
        }
    }
    return 0;
}

static int32_t hev_points(double *xn, double *cost, int32_t *inf, int32_t k, const int32_t *ctl, const double *x,
                          int32_t n, void *ud)
{
    (void)cost;
    (void)inf;
    (void)ud;
    for (int32_t i = 0; i < n; ++i) {
        ref_cell c = ref_cell_at(x[i]);
        xn[i] = ref_step(&c, x[i], P.p_b[(size_t)k * P.nu + ctl[i]], P.dtq, P.i_max);
    }
    return 0;
}

/* ---- the same model per pair, as a DPM model function is ported ---------- */

static int32_t hev_pairs(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                         void *ud)
{
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        int32_t j = (int32_t)lround((u[i] + 1.0) * 0.5 * (P.nu - 1)); /* the split back to its index */
        double pb = P.p_b[(size_t)k * P.nu + j];
        ref_cell cell = ref_cell_at(x[i]);
        xn[i] = pb == pb ? ref_step(&cell, x[i], pb, P.dtq, P.i_max) : (double)NAN;
        c[i] = P.fuel[(size_t)k * P.nu + j];
        inf[i] = xn[i] == xn[i] ? 0 : 1;
    }
    return 0;
}

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

enum route { REF, FAST_PEN, FAST, PAIR, FAST_LINES, ROUTES };
static const char *const route_name[ROUTES] = {"reference", "fast, pen", "fast", "per-pair", "fast, lines"};

typedef struct runner {
    int32_t nx, threads;
    hev h;
    pt_dp *dp[ROUTES];
    double *J;
    double best[ROUTES], cost[ROUTES], back[ROUTES], final_soc[ROUTES];
    int32_t workers[ROUTES];
    int ok[ROUTES];
} runner;

static pt_dp *make(runner *r, int route)
{
    pt_dp *dp;
    pt_dp_new(&dp, P.N, P.nu, 1);
    pt_dp_set_controls(dp, P.u, (size_t)P.nu);
    if (route == PAIR) pt_dp_set_model(dp, hev_pairs, NULL);
    else pt_dp_set_callbacks(dp, hev_stage, hev_run, hev_points, &r->h);
    pt_dp_set_param(dp, PT_DP_STATE_POINTS, r->nx);
    pt_dp_set_param(dp, PT_DP_STATE_MIN, X_MIN);
    pt_dp_set_param(dp, PT_DP_STATE_MAX, X_MAX);
    pt_dp_set_param(dp, PT_DP_STATE_INITIAL, X0);
    pt_dp_set_param(dp, PT_DP_FINAL_MIN, F_LO);
    pt_dp_set_param(dp, PT_DP_FINAL_MAX, F_HI);
    pt_dp_set_param(dp, PT_DP_THREADS, r->threads);
    pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1);
    if (route == FAST_LINES) pt_dp_set_param(dp, PT_DP_GRID, PT_DP_GRID_LINES);
    if (route == FAST_PEN) {
        pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, PT_DP_PENALTY);
        pt_dp_set_param(dp, PT_DP_PENALTY_COST, PENALTY);
    }
    return dp;
}

static void runner_init(runner *r, int32_t nx, int32_t threads)
{
    memset(r, 0, sizeof *r);
    r->nx = nx;
    r->threads = threads;
    r->h.nx = nx;
    r->h.node = malloc((size_t)nx * sizeof *r->h.node);
    for (int32_t i = 0; i < nx; ++i) {
        double dx = (X_MAX - X_MIN) / (nx - 1);
        r->h.node[i] = ref_cell_at(X_MIN + i * dx); /* the solver's node formula */
    }
    r->J = malloc((size_t)(P.N + 1) * (size_t)nx * sizeof *r->J);
    for (int q = 0; q < ROUTES; ++q) {
        r->dp[q] = q == REF ? NULL : make(r, q);
        r->best[q] = HUGE_VAL;
        r->ok[q] = 1;
    }
}

static void runner_free(runner *r)
{
    for (int q = 0; q < ROUTES; ++q) pt_dp_free(r->dp[q]);
    free(r->h.node);
    free(r->J);
}

static void run_once(runner *r, int q)
{
    double t0 = now();
    if (q == REF) {
        ref_result res;
        r->ok[q] = ref_solve(&res, &P, r->nx, X_MIN, X_MAX, X0, F_LO, F_HI, PENALTY, r->J) == 0;
        r->cost[q] = res.cost;
        r->back[q] = res.backward_cost;
        r->final_soc[q] = res.soc_final;
    } else if (pt_dp_solve(r->dp[q]) != PT_OK) {
        printf("  %s: solve failed: %s\n", route_name[q], pt_last_error());
        r->ok[q] = 0;
    }
    double t = now() - t0;
    if (t < r->best[q]) r->best[q] = t;
    if (q != REF && r->ok[q]) {
        size_t cap = (size_t)P.N + 1, needed;
        double *xs = malloc(cap * sizeof *xs);
        pt_dp_optimal_cost(&r->cost[q], &r->back[q], r->dp[q]);
        pt_dp_trajectory(xs, NULL, NULL, cap, &needed, r->dp[q]);
        r->final_soc[q] = xs[P.N];
        pt_dp_workers_used(&r->workers[q], r->dp[q]);
        free(xs);
    }
}

/* The model's own calls of one backward pass of the fast route, alone. */
static double model_alone(runner *r)
{
    int32_t feas[REF_CONTROLS], fixed, m, idx[REF_CONTROLS];
    double cost[REF_CONTROLS];
    double *xs = malloc((size_t)r->nx * sizeof *xs), *xn = malloc(4096 * sizeof *xn);
    int32_t *inf = calloc(4096, sizeof *inf);
    double dx = (X_MAX - X_MIN) / (r->nx - 1), sink = 0, t0 = now();
    for (int32_t i = 0; i < r->nx; ++i) xs[i] = X_MIN + i * dx;
    for (int32_t k = P.N - 1; k >= 0; --k) {
        hev_stage(feas, cost, &fixed, k, P.nu, NULL);
        m = 0;
        for (int32_t j = 0; j < P.nu; ++j)
            if (feas[j]) idx[m++] = j;
        int32_t bs = m > 0 ? (4096 / m) & ~3 : r->nx;
        bs = bs < 4 ? 4 : bs;
        for (int32_t b0 = 0; b0 < r->nx; b0 += bs) {
            int32_t n = b0 + bs <= r->nx ? bs : r->nx - b0;
            for (int32_t a = 0; a < m; ++a) {
                hev_run(xn, NULL, inf, k, idx[a], NULL, xs + b0, b0, n, &r->h);
                sink += xn[0];
            }
        }
    }
    double t = now() - t0;
    free(xs);
    free(xn);
    free(inf);
    return sink == 12345.678 ? -t : t; /* keep the work */
}

static void report(runner *r)
{
    double evals = (double)P.N * r->nx * P.nu;
    printf("%4d SOC x %d splits x %d stages, %d thread%s:\n", r->nx, P.nu, P.N, r->threads, r->threads > 1 ? "s" : "");
    for (int q = 0; q < ROUTES; ++q) {
        if (!r->ok[q]) {
            printf("  %-11s infeasible or failed\n", route_name[q]);
            continue;
        }
        printf("  %-11s %8.3f ms  %5.2fx ref  %5.2f ns/eval  fuel %.4f g (backward %.6f)  SOC_N %.5f", route_name[q],
               r->best[q] * 1e3, r->best[q] / r->best[REF], r->best[q] * 1e9 / evals, r->cost[q], r->back[q],
               r->final_soc[q]);
        if (q != REF) printf("  workers %d", r->workers[q]);
        if (q == FAST_PEN) printf("  backward cost %s the reference's", r->back[q] == r->back[REF] ? "same as" : "DIFFERS from");
        printf("\n");
    }
    if (r->threads == 1 && r->ok[FAST]) {
        double tm = HUGE_VAL;
        for (int i = 0; i < 5; ++i) {
            double t = model_alone(r);
            tm = t < tm ? t : tm;
        }
        printf("  fast route: model's backward calls alone %.3f ms, the solver's own part %.3f ms = %.2f ns per "
               "(stage x state x control)\n",
               tm * 1e3, (r->best[FAST] - tm) * 1e3, (r->best[FAST] - tm) * 1e9 / evals);
    }
}

/* The forward fuel of one solve of the fast route on grid `grid`. */
static double fuel_at(int32_t nx, int grid, double *soc_n)
{
    runner r;
    runner_init(&r, nx, 1);
    int q = grid == PT_DP_GRID_LINES ? FAST_LINES : FAST;
    run_once(&r, q);
    double f = r.ok[q] ? r.cost[q] : (double)NAN;
    *soc_n = r.final_soc[q];
    runner_free(&r);
    return f;
}

static void accuracy(void)
{
    const int32_t grids[] = {61, 121, 201, 401, 1201, 2401};
    const int ng = (int)(sizeof grids / sizeof *grids);
    double fuel[2][6], soc[2][6];
    for (int g = 0; g < ng; ++g)
        for (int k = 0; k < 2; ++k) fuel[k][g] = fuel_at(grids[g], k, &soc[k][g]);
    const double ref = fuel[0][ng - 1];
    printf("accuracy: forward fuel against the 2401-point fixed grid's %.4f g (SOC_N in [0.59, 0.61])\n", ref);
    for (int k = 0; k < 2; ++k) {
        printf("  %-6s", k ? "lines" : "fixed");
        for (int g = 0; g < ng; ++g)
            printf("  %d: %.4f g %+.3f %% (SOC_N %.5f)", grids[g], fuel[k][g], 100 * (fuel[k][g] / ref - 1), soc[k][g]);
        printf("\n");
    }
}

/* One and two threads of the fast route, interleaved solve by solve (the
 * machine's load shifts between separate runs), best of reps each. */
static void threads_speedup(int32_t nx, int reps)
{
    runner r1, r2;
    runner_init(&r1, nx, 1);
    runner_init(&r2, nx, 2);
    for (int i = 0; i < reps; ++i) {
        run_once(&r1, FAST);
        run_once(&r2, FAST);
    }
    printf("  %4d x %d: 1 thread %8.3f ms, 2 threads %8.3f ms (%d workers): %.2fx\n", nx, P.nu, r1.best[FAST] * 1e3,
           r2.best[FAST] * 1e3, r2.workers[FAST], r1.best[FAST] / r2.best[FAST]);
    runner_free(&r1);
    runner_free(&r2);
}

static void bench(int32_t nx, int32_t threads, int reps)
{
    runner r;
    runner_init(&r, nx, threads);
    for (int i = 0; i < reps; ++i)
        for (int q = 0; q < ROUTES; ++q)
            if (r.ok[q]) run_once(&r, q);
    report(&r);
    runner_free(&r);
}

int main(int argc, char **argv)
{
    if (ref_build(&P) != 0) {
        fprintf(stderr, "bench_dp: %s\n", pt_last_error());
        return 1;
    }
    if (argc == 6 && strcmp(argv[1], "--one") == 0) {
        int q = strcmp(argv[2], "ref") == 0     ? REF
                : strcmp(argv[2], "pair") == 0  ? PAIR
                : strcmp(argv[2], "pen") == 0   ? FAST_PEN
                : strcmp(argv[2], "lines") == 0 ? FAST_LINES
                                                : FAST;
        runner r;
        runner_init(&r, atoi(argv[3]), atoi(argv[4]));
        for (int i = 0; i < atoi(argv[5]); ++i) run_once(&r, q);
        printf("%s %d: best %.3f ms, fuel %.6f g\n", route_name[q], r.nx, r.best[q] * 1e3, r.cost[q]);
        runner_free(&r);
        ref_free(&P);
        return 0;
    }
    if (argc >= 2 && strcmp(argv[1], "--threads") == 0) {
        int reps = argc > 2 ? atoi(argv[2]) : 10;
        printf("threads (fast route, interleaved, best of %d):\n", reps);
        for (int32_t nx = 401; nx <= 1201; nx += 400) threads_speedup(nx, reps);
        ref_free(&P);
        return 0;
    }
    if (argc == 2 && strcmp(argv[1], "--accuracy") == 0) {
        accuracy();
        ref_free(&P);
        return 0;
    }
    int reps = argc > 1 ? atoi(argv[1]) : 10;
    bench(61, 1, reps);
    bench(61, 2, reps);
    bench(1201, 1, reps / 2 + 1);
    bench(1201, 2, reps / 2 + 1);
    printf("threads (fast route, interleaved, best of %d):\n", reps);
    for (int32_t nx = 401; nx <= 1201; nx += 400) threads_speedup(nx, reps);
    accuracy();
    ref_free(&P);
    return 0;
}
