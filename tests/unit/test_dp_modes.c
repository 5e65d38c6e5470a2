/* The DP solver's discrete state (modes): brute force over every control
 * sequence with the transition costs, the limit of zero transition costs
 * (the solution without modes, bit for bit), a start-cost problem whose
 * optimum is known by hand, threads, and the refusals. */
#include <stdbool.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "dp_test_models.h"
#include "pt_test.h"

/* ---- brute force (bf_model: dp_test_models.h) ------------------------------ */

enum { BF_N = 6, BF_NU = 5, BF_MODES = 3 };
static int32_t bf_mode[BF_N * BF_NU];       /* mode of control j at stage k */
static double bf_move[BF_MODES * BF_MODES]; /* T(d, e) */
static double bf_best;

static void brute(int k, double x, int32_t d, double cost, const double *ctl)
{
    if (k == BF_N) {
        if (x >= BF_FINAL_LO - 1e-12 && x <= BF_FINAL_HI + 1e-12 && cost < bf_best) bf_best = cost;
        return;
    }
    for (int j = 0; j < BF_NU; ++j) {
        double xn, c;
        int32_t inf;
        bf_model(&xn, &c, &inf, k, &x, &ctl[j], 1, NULL);
        if (xn < -1e-12 || xn > 1.0 + 1e-12) continue;
        int32_t e = bf_mode[k * BF_NU + j];
        brute(k + 1, xn, e, cost + c + bf_move[d * BF_MODES + e], ctl);
    }
}

static pt_dp *bf_solver(int handling, int32_t d0)
{
    pt_dp *dp = bf_problem(BF_N, handling);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, d0));
    CHECK_OK(pt_dp_set_modes(dp, BF_MODES, bf_mode, BF_N * BF_NU, bf_move, BF_MODES * BF_MODES));
    return dp;
}

static void test_brute_force(void)
{
    const double *ctl = bf_controls;
    for (int k = 0; k < BF_N; ++k)
        for (int j = 0; j < BF_NU; ++j) bf_mode[k * BF_NU + j] = (j + k) % BF_MODES;
    for (int d = 0; d < BF_MODES; ++d)
        for (int e = 0; e < BF_MODES; ++e) /* dearer upwards, a special price for 0 -> 2 */
            bf_move[d * BF_MODES + e] = e > d ? 0.02 * (e - d) + (d == 0 && e == 2 ? 0.03 : 0.0) : 0.005 * (d - e);
    for (int handling = 0; handling <= 1; ++handling)
        for (int32_t d0 = -1; d0 < BF_MODES; ++d0) {
            pt_dp *dp = bf_solver(handling, d0);
            CHECK_OK(pt_dp_solve(dp));
            double cost, back;
            CHECK_OK(pt_dp_optimal_cost(&cost, &back, dp));
            bf_best = HUGE_VAL;
            if (d0 >= 0) {
                brute(0, BF_X0, d0, 0.0, ctl);
            } else { /* a free initial mode: the best of all */
                for (int32_t d = 0; d < BF_MODES; ++d) brute(0, BF_X0, d, 0.0, ctl);
            }
            CHECK_NEAR(cost, bf_best, 1e-12);
            CHECK_NEAR(back, bf_best, 1e-12);
            /* the trajectory: modes follow the controls, stage costs carry the moves */
            double xs[BF_N + 1], cs[BF_N + 1];
            int32_t us[BF_N + 1], ds[BF_N + 1];
            size_t needed;
            CHECK_OK(pt_dp_trajectory(xs, us, cs, BF_N + 1, &needed, dp));
            CHECK_OK(pt_dp_mode_trajectory(ds, BF_N + 1, &needed, dp));
            CHECK(needed == BF_N + 1);
            if (d0 >= 0) CHECK(ds[0] == d0);
            double sum = 0.0;
            for (int k = 0; k < BF_N; ++k) {
                CHECK(ds[k + 1] == bf_mode[k * BF_NU + us[k]]);
                double xn, c;
                int32_t inf;
                bf_model(&xn, &c, &inf, k, &xs[k], &ctl[us[k]], 1, NULL);
                CHECK_NEAR(cs[k], c + bf_move[ds[k] * BF_MODES + ds[k + 1]], 1e-15);
                sum += cs[k];
            }
            CHECK_NEAR(sum, cost, 1e-12);
            /* the cost-to-go per mode at x_0: the initial mode's is the optimum,
             * the least over the modes is what pt_dp_cost_to_go gives */
            double jm[BF_MODES], jmin;
            for (int32_t d = 0; d < BF_MODES; ++d) CHECK_OK(pt_dp_cost_to_go_mode(&jm[d], dp, 0, d, 0.2));
            CHECK_OK(pt_dp_cost_to_go(&jmin, dp, 0, 0.2));
            CHECK(jm[ds[0]] == back);
            CHECK(jmin == fmin(jm[0], fmin(jm[1], jm[2])));
            if (d0 < 0) CHECK(back == jmin);
            pt_dp_free(dp);
        }
}

/* ---- zero transition costs: the solution without modes -------------------- */

/* Rint battery (paper 002 eq. 11-13) and a convex fuel curve; the battery
 * share of the demand is the control; the last control is "engine off"
 * (the battery takes the whole demand, no idle fuel). */
enum { HV_N = 200, HV_NU = 22 };
static double hv_demand[HV_N];
static int32_t hv_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                        void *ud)
{
    (void)ud;
    for (size_t i = 0; i < n; ++i) {
        double share = u[i] > 1.5 ? 1.0 : u[i];
        double p_b = share * hv_demand[k], p_e = hv_demand[k] - p_b;
        inf[i] = hv_battery_step(x[i], p_b, p_e, &xn[i]);
        /* engine on: idle fuel 0.1 g even at no load; off: none */
        c[i] = u[i] > 1.5 ? 0.0 : (p_e > 0 ? hv_fuel(p_e) : 0.1 + 2e-10 * p_e * p_e);
    }
    return 0;
}

static void hv_init(void)
{
    for (int k = 0; k < HV_N; ++k) {
        double v = 12.0 * fabs(sin(k * 0.031)) + 2.0 * sin(k * 0.13);
        double a = 12.0 * 0.031 * cos(k * 0.031) * (sin(k * 0.031) >= 0 ? 1 : -1);
        hv_demand[k] = v * (1500.0 * a + 150.0 + 0.4 * v * v);
    }
}

typedef struct hv_result {
    double cost, back;
    double x[HV_N + 1], c[HV_N + 1];
    int32_t u[HV_N + 1], d[HV_N + 1];
    int32_t starts;
} hv_result;

/* Bellman's equation on the boundary lines, through the public API: the
 * cost-to-go of each mode there is the best control's stage cost, move
 * cost and next cost-to-go (the lines' own costs carry the move costs). */
static void check_lines(const pt_dp *dp, const double *ctl, const int32_t *mode, const double *move)
{
    double lo[HV_N + 1], hi[HV_N + 1];
    size_t needed;
    CHECK_OK(pt_dp_boundary(lo, hi, HV_N + 1, &needed, dp));
    int bad = 0;
    for (int k = 0; k < HV_N; ++k)
        for (int side = 0; side < 2; ++side) {
            double x[HV_NU], xn[HV_NU], c[HV_NU];
            int32_t inf[HV_NU];
            for (int j = 0; j < HV_NU; ++j) x[j] = side ? hi[k] : lo[k];
            hv_model(xn, c, inf, k, x, ctl, HV_NU, NULL);
            for (int32_t d = 0; d < 2; ++d) {
                double best = HUGE_VAL, v;
                for (int j = 0; j < HV_NU; ++j) {
                    if (inf[j] || pt_dp_cost_to_go_mode(&v, dp, k + 1, mode[j], xn[j]) != PT_OK) continue;
                    best = fmin(best, c[j] + move[d * 2 + mode[j]] + v);
                }
                CHECK_OK(pt_dp_cost_to_go_mode(&v, dp, k, d, x[0]));
                if (!(fabs(v - best) <= 1e-9 * fabs(best)) && bad++ < 3)
                    printf("stage %d line %d mode %d: cost-to-go %.17g, Bellman %.17g\n", k, side, d, v, best);
            }
        }
    CHECK(bad == 0);
}

/* modes 0: none; 2: engine off/on with a start cost; threads 1 or 2 */
static pt_status hv_solve(int modes, double start_cost, int threads, int32_t d0, hv_result *r)
{
    double ctl[HV_NU];
    for (int j = 0; j < HV_NU - 1; ++j) ctl[j] = -1.0 + 0.1 * j;
    ctl[HV_NU - 1] = 2.0; /* engine off */
    int32_t mode[HV_NU];
    for (int j = 0; j < HV_NU; ++j) mode[j] = j < HV_NU - 1; /* 1: engine on */
    const double move[4] = {0.0, start_cost, 0.0, 0.0};    /* off -> on costs a start */
    pt_dp *dp = NULL;
    CHECK_OK(pt_dp_new(&dp, HV_N, HV_NU, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, HV_NU));
    CHECK_OK(pt_dp_set_model(dp, hv_model, NULL));
    dp_test_grid(dp, 201, 0.6, 0.6);
    CHECK_OK(pt_dp_set_param(dp, PT_DP_THREADS, threads));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1));
    if (modes == 2) {
        CHECK_OK(pt_dp_set_modes(dp, 2, mode, HV_NU, move, 4));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, d0));
    }
    pt_status s = pt_dp_solve(dp);
    if (s == PT_OK) {
        size_t needed;
        CHECK_OK(pt_dp_optimal_cost(&r->cost, &r->back, dp));
        CHECK_OK(pt_dp_trajectory(r->x, r->u, r->c, HV_N + 1, &needed, dp));
        CHECK_OK(pt_dp_mode_trajectory(r->d, HV_N + 1, &needed, dp));
        r->starts = 0;
        for (int k = 0; k < HV_N; ++k) r->starts += r->d[k] == 0 && r->d[k + 1] == 1;
        size_t bytes0 = 0;
        CHECK_OK(pt_dp_memory_bytes(&bytes0, dp));
        CHECK(bytes0 > (size_t)(HV_N + 1) * 201 * (size_t)(modes == 2 ? 2 : 1) * sizeof(double));
        if (modes == 2) check_lines(dp, ctl, mode, move);
    }
    pt_dp_free(dp);
    return s;
}

static void test_zero_cost_and_threads(void)
{
    hv_init();
    static hv_result none, zero, one, two;
    CHECK_OK(hv_solve(0, 0.0, 1, 0, &none));
    CHECK_OK(hv_solve(2, 0.0, 1, -1, &zero));
    /* free moves: the same optimum, the same trajectory, bit for bit */
    CHECK(zero.cost == none.cost && zero.back == none.back);
    CHECK(memcmp(zero.x, none.x, sizeof none.x) == 0);
    CHECK(memcmp(zero.u, none.u, HV_N * sizeof(int32_t)) == 0);
    /* with a start price, one and two threads agree bit for bit */
    CHECK_OK(hv_solve(2, 0.5, 1, 0, &one));
    CHECK_OK(hv_solve(2, 0.5, 2, 0, &two));
    CHECK(one.cost == two.cost && one.back == two.back);
    CHECK(memcmp(one.x, two.x, sizeof one.x) == 0 && memcmp(one.u, two.u, HV_N * sizeof(int32_t)) == 0 &&
          memcmp(one.d, two.d, sizeof one.d) == 0);
    /* pricing starts: fewer starts; the priced optimum costs at least the
     * free one, and at most the free trajectory with its starts paid */
    printf("engine on/off: free starts %d (cost %.4f); at 0.5 a start %d (cost %.4f)\n", zero.starts, zero.cost,
           one.starts, one.cost);
    CHECK(zero.starts > 2);
    CHECK(one.starts < zero.starts);
    CHECK(one.cost >= zero.cost - 1e-9);
    CHECK(one.cost <= zero.cost + 0.5 * zero.starts + 1e-9);
    /* the stage costs of the priced run add up to its cost with its starts */
    double fuel = 0.0;
    for (int k = 0; k < HV_N; ++k) fuel += one.c[k];
    CHECK_NEAR(fuel, one.cost, 1e-9 * one.cost);
}

/* ---- a start price with a known optimum ----------------------------------- */

/* Demand on/off: the engine must run on stages 0-1, 4-5 and 8-9 (u = 1:
 * cost 1 each) and may be off or idle between (off: free; idle: 0.2 a
 * stage). A start costs s; the engine starts on. Idling through a gap of 2
 * stages costs 0.4, a stop and restart s: the optimum is 6 + 2 min(0.4, s). */
static int32_t gap_model(double *xn, double *c, int32_t *inf, int32_t k, const double *x, const double *u, size_t n,
                         void *ud)
{
    (void)ud;
    bool need = (k % 4) < 2;
    for (size_t i = 0; i < n; ++i) {
        xn[i] = x[i];
        inf[i] = need && u[i] < 1.5; /* the engine must drive */
        c[i] = u[i] > 1.5 ? 1.0 : (u[i] > 0.5 ? 0.2 : 0.0);
    }
    return 0;
}

static void test_start_price(void)
{
    const double ctl[3] = {0.0, 1.0, 2.0}; /* off, idle, drive */
    int32_t mode[3 * 10];
    for (int k = 0; k < 10; ++k) { /* per stage (the same at each): off 0, idle and drive 1 */
        mode[k * 3 + 0] = 0;
        mode[k * 3 + 1] = 1;
        mode[k * 3 + 2] = 1;
    }
    const double prices[3] = {0.1, 0.3, 0.7};
    for (int p = 0; p < 3; ++p) {
        const double s = prices[p], move[4] = {0.0, s, 0.0, 0.0};
        pt_dp *dp;
        CHECK_OK(pt_dp_new(&dp, 10, 3, 1));
        CHECK_OK(pt_dp_set_controls(dp, ctl, 3));
        CHECK_OK(pt_dp_set_model(dp, gap_model, NULL));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_STATE_POINTS, 3));
        CHECK_OK(pt_dp_set_modes(dp, 2, mode, 30, move, 4));
        CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, 1));
        CHECK_OK(pt_dp_solve(dp));
        double cost;
        CHECK_OK(pt_dp_optimal_cost(&cost, NULL, dp));
        /* stages 0-1, 4-5, 8-9 drive (6); two gaps of two stages */
        CHECK_NEAR(cost, 6.0 + 2.0 * fmin(0.4, s), 1e-12);
        int32_t ds[11];
        size_t needed;
        CHECK_OK(pt_dp_mode_trajectory(ds, 11, &needed, dp));
        CHECK(ds[3] == (s < 0.4 ? 0 : 1)); /* off in the gap only when a start is cheaper than idling */
        pt_dp_free(dp);
    }
}

/* ---- refusals ------------------------------------------------------------- */

static void test_refusals(void)
{
    const double ctl[2] = {0.0, 2.0}; /* off, drive */
    const int32_t mode[2] = {0, 1}, bad_mode[2] = {0, 2};
    const double move[4] = {0, 1, 0, 0}, neg[4] = {0, -1, 0, 0}, nan4[4] = {0, (double)NAN, 0, 0};
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, 4, 2, 1));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 2));
    CHECK_OK(pt_dp_set_model(dp, gap_model, NULL));
    CHECK_ERR(pt_dp_set_modes(NULL, 2, mode, 2, move, 4), PT_E_INVALID_ARG, "pt_dp_set_modes: dp is NULL");
    CHECK_ERR(pt_dp_set_modes(dp, 0, mode, 2, move, 4), PT_E_RANGE,
              "pt_dp_set_modes: modes: expected an integer in [1, 64], got 0");
    CHECK_ERR(pt_dp_set_modes(dp, 65, mode, 2, move, 4), PT_E_RANGE,
              "pt_dp_set_modes: modes: expected an integer in [1, 64], got 65");
    CHECK_ERR(pt_dp_set_modes(dp, 2, NULL, 2, move, 4), PT_E_INVALID_ARG, "pt_dp_set_modes: NULL argument");
    CHECK_ERR(pt_dp_set_modes(dp, 2, mode, 3, move, 4), PT_E_INVALID_ARG,
              "pt_dp_set_modes: control_mode: expected 2 values (controls) or 8 (stages x controls), got 3");
    CHECK_ERR(pt_dp_set_modes(dp, 2, mode, 2, move, 3), PT_E_INVALID_ARG,
              "pt_dp_set_modes: transition_cost: expected 4 values (modes x modes), got 3");
    CHECK_ERR(pt_dp_set_modes(dp, 2, bad_mode, 2, move, 4), PT_E_RANGE,
              "pt_dp_set_modes: control_mode[1]: expected a mode in [0, 1], got 2");
    CHECK_ERR(pt_dp_set_modes(dp, 2, mode, 2, neg, 4), PT_E_RANGE,
              "pt_dp_set_modes: transition_cost[1]: expected a finite value >= 0, got -1");
    CHECK_ERR(pt_dp_set_modes(dp, 2, mode, 2, nan4, 4), PT_E_RANGE,
              "pt_dp_set_modes: transition_cost[1]: expected a finite value >= 0, got nan");
    CHECK_ERR(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, -2), PT_E_RANGE,
              "PT_DP_MODE_INITIAL: expected an integer in [-1, 63], got -2");
    /* an initial mode beyond the modes is refused at the solve */
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, 2));
    CHECK_OK(pt_dp_set_modes(dp, 2, mode, 2, move, 4));
    CHECK_ERR(pt_dp_solve(dp), PT_E_RANGE, "dp: PT_DP_MODE_INITIAL = 2 is not a mode (modes 0..1, or -1: free)");
    /* one mode removes the discrete state (NULL arrays allowed) */
    CHECK_OK(pt_dp_set_modes(dp, 1, NULL, 0, NULL, 0));
    CHECK_OK(pt_dp_set_param(dp, PT_DP_MODE_INITIAL, 0));
    CHECK_OK(pt_dp_solve(dp));
    int32_t ds[5];
    size_t needed;
    CHECK_ERR(pt_dp_mode_trajectory(ds, 4, &needed, dp), PT_E_BUFFER_TOO_SMALL,
              "dp: arrays of 5 values needed, capacity 4");
    CHECK_OK(pt_dp_mode_trajectory(ds, 5, &needed, dp));
    CHECK(ds[0] == 0 && ds[4] == 0);
    double v;
    CHECK_ERR(pt_dp_cost_to_go_mode(&v, dp, 0, 1, 0.5), PT_E_RANGE, "pt_dp_cost_to_go_mode: mode 1 outside [0, 0]");
    pt_dp_free(dp);
}

int main(void)
{
    test_brute_force();
    test_zero_cost_and_threads();
    test_start_price();
    test_refusals();
    return pt_test_done("test_dp_modes");
}
