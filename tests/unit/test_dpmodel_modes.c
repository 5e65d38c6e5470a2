/* The built-in DP model with its discrete states: engine starts priced by
 * their fuel (the engine state as a mode) and gear changes priced by an
 * equivalent fuel (the gear as a mode), on paper 001's plug-in hybrid.
 * Checks: pricing never loses against the unpriced optimum with its starts
 * paid (optimality), starts and shifts fall as their price rises, the
 * figures add up from the trajectory's own operating points, both model
 * routes and both thread counts agree bit for bit, ECMS and the cycle
 * simulation's rules count the same start fuel and DP beats them. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "example_docs.h"
#include "pt_test.h"

#include "analysis/dpmodel_route.h"

static double fig(const pt_dpmodel *m, pt_dpmodel_figure_id f)
{
    double v = (double)NAN;
    CHECK_OK(pt_dpmodel_figure(&v, m, f));
    return v;
}

static pt_dpmodel *problem(const pt_powertrain *p, const pt_cycle *c)
{
    pt_dpmodel *m = NULL;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 81));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 11));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.5));
    return m;
}

/* Starts of the trajectory counted from its operating points (the engine-on
 * channel), independently of the DP's modes. */
static int count_starts(const pt_dpmodel *m, int on0, double *step_fuel_sum)
{
    size_t n = (size_t)fig(m, PT_DPM_STAGES), needed;
    double *on = malloc(n * sizeof *on), *f = malloc(n * sizeof *f);
    CHECK_OK(pt_dpmodel_series(on, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_ON));
    CHECK_OK(pt_dpmodel_series(f, n, &needed, m, PT_DPM_SERIES_FUEL_G));
    int starts = 0;
    double prev = on0, sum = 0.0;
    for (size_t k = 0; k < n; ++k) {
        starts += on[k] > 0.5 && prev < 0.5;
        prev = on[k];
        sum += f[k];
    }
    *step_fuel_sum = sum;
    free(on);
    free(f);
    return starts;
}

static int count_shifts(const pt_dpmodel *m, int gear0)
{
    size_t n = (size_t)fig(m, PT_DPM_STAGES), needed;
    double *g = malloc(n * sizeof *g);
    CHECK_OK(pt_dpmodel_series(g, n, &needed, m, PT_DPM_SERIES_GEAR));
    int shifts = 0;
    double prev = gear0;
    for (size_t k = 0; k < n; ++k) {
        shifts += g[k] != prev;
        prev = g[k];
    }
    free(g);
    return shifts;
}

static void test_start_pricing(void)
{
    pt_powertrain *p = example_powertrain("paper001_tmed_phev.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_dpmodel *m = problem(p, c);
    double sf = (double)NAN;
    CHECK_OK(pt_dpmodel_get_param(&sf, m, PT_DPM_START_FUEL_G));
    CHECK(sf == 0.3); /* the vehicle's engine_start_fuel_g */
    const double prices[3] = {0.0, 0.3, 1.0};
    double fuel[3], starts[3];
    for (int i = 0; i < 3; ++i) {
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, prices[i]));
        CHECK_OK(pt_dpmodel_solve(m));
        fuel[i] = fig(m, PT_DPM_FUEL_G);
        starts[i] = fig(m, PT_DPM_ENGINE_STARTS);
        CHECK(fig(m, PT_DPM_MODES) == (prices[i] > 0 ? 2 : 1));
        CHECK(fig(m, PT_DPM_START_FUEL_USED_G) == prices[i]);
        /* the figures from the trajectory's own operating points */
        double sum = 0.0;
        CHECK(count_starts(m, 0, &sum) == (int)starts[i]);
        CHECK_NEAR(sum, fuel[i], 1e-9 * fuel[i]);
        /* the objective: the fuel with its starts (the interpolation gap of
         * the backward value is a fraction of a per cent here) */
        CHECK(fabs(fig(m, PT_DPM_BACKWARD_COST) - fuel[i]) < 0.02 * fuel[i]);
    }
    printf("PHEV on UDDS, 81 SOC points: start price 0 g: %.0f starts, %.2f g; 0.3 g: %.0f starts, %.2f g; "
           "1 g: %.0f starts, %.2f g\n", starts[0], fuel[0], starts[1], fuel[1], starts[2], fuel[2]);
    /* the unpriced optimum pays for its starts at the priced rate: pricing
     * finds a trajectory at most as dear (up to the grid, 0.5 %) */
    for (int i = 1; i < 3; ++i) CHECK(fuel[i] <= (fuel[0] + prices[i] * starts[0]) * 1.005);
    CHECK(starts[1] < starts[0] && starts[2] <= starts[1]);
    CHECK(fuel[2] >= fuel[1] && fuel[1] >= fuel[0]);
    /* a running engine before the first step: the first start is not paid */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, 0.3));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_ENGINE_INITIAL, 1));
    CHECK_OK(pt_dpmodel_solve(m));
    double sum = 0.0;
    CHECK(count_starts(m, 1, &sum) == (int)fig(m, PT_DPM_ENGINE_STARTS));
    CHECK(fig(m, PT_DPM_FUEL_G) <= fuel[1] + 1e-9);
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_ENGINE_INITIAL, 2), PT_E_RANGE,
              "PT_DPM_ENGINE_INITIAL: expected an integer in [0, 1], got 2");
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, -1), PT_E_RANGE,
              "PT_DPM_START_FUEL_G: expected a number in [0, 1000000] or NaN (default), got -1");
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void test_shift_pricing(void)
{
    pt_powertrain *p = example_powertrain("paper001_tmed_phev.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_dpmodel *m = problem(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, 0.0));
    CHECK_OK(pt_dpmodel_solve(m));
    double fuel0 = fig(m, PT_DPM_FUEL_G), shifts0 = fig(m, PT_DPM_GEAR_SHIFTS);
    CHECK(count_shifts(m, 1) == (int)shifts0);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, 0.5));
    CHECK_OK(pt_dpmodel_solve(m));
    double fuel1 = fig(m, PT_DPM_FUEL_G), shifts1 = fig(m, PT_DPM_GEAR_SHIFTS);
    CHECK(count_shifts(m, 1) == (int)shifts1);
    CHECK(fig(m, PT_DPM_MODES) == 6); /* six gears */
    printf("PHEV on UDDS: shift price 0: %.0f gear changes, %.2f g; 0.5 g: %.0f changes, %.2f g fuel\n", shifts0,
           fuel0, shifts1, fuel1);
    CHECK(shifts1 < 0.5 * shifts0);
    CHECK(fuel1 >= fuel0 * 0.995);
    /* the objective (backward value) pays the shifts: fuel + 0.5 g a shift,
     * at most the unpriced trajectory with its shifts paid */
    CHECK(fabs(fig(m, PT_DPM_BACKWARD_COST) - (fuel1 + 0.5 * shifts1)) < 0.03 * fuel1); /* SOC-grid interpolation: 2.5 % */
    CHECK(fuel1 + 0.5 * shifts1 <= (fuel0 + 0.5 * shifts0) * 1.005);
    /* starts and shifts together: 2 x 6 modes */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, 0.3));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_MODES) == 12);
    double sum = 0.0;
    CHECK(count_starts(m, 0, &sum) == (int)fig(m, PT_DPM_ENGINE_STARTS));
    CHECK(count_shifts(m, 1) == (int)fig(m, PT_DPM_GEAR_SHIFTS));
    /* a fixed gear has no shifts to price */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GEAR, 3));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_MODES) == 2 && fig(m, PT_DPM_GEAR_SHIFTS) == 0);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Both model routes and one or two threads: the same trajectory, bit for bit. */
static void test_routes_and_threads(void)
{
    pt_powertrain *p = example_powertrain("paper001_tmed_phev.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_dpmodel *m = problem(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 161));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, 0.2));
    enum { RUNS = 3 };
    const int route[RUNS] = {0, 1, 0}, threads[RUNS] = {1, 1, 2};
    size_t n = 0;
    double *ctl[RUNS], cost[RUNS], fuel[RUNS];
    for (int r = 0; r < RUNS; ++r) {
        CHECK_OK(pt__dpmodel_set_route(m, route[r]));
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_THREADS, threads[r]));
        CHECK_OK(pt_dpmodel_solve(m));
        n = (size_t)fig(m, PT_DPM_STAGES);
        ctl[r] = malloc(n * sizeof(double));
        size_t needed;
        CHECK_OK(pt_dpmodel_series(ctl[r], n, &needed, m, PT_DPM_SERIES_CONTROL_INDEX));
        cost[r] = fig(m, PT_DPM_BACKWARD_COST);
        fuel[r] = fig(m, PT_DPM_FUEL_G);
    }
    for (int r = 1; r < RUNS; ++r) {
        CHECK(cost[r] == cost[0] && fuel[r] == fuel[0]);
        CHECK(memcmp(ctl[r], ctl[0], n * sizeof(double)) == 0);
    }
    for (int r = 0; r < RUNS; ++r) free(ctl[r]);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* A memory limit below what every cost-to-go row needs: the solver keeps
 * checkpoints and recomputes, with the same trajectory bit for bit; a limit
 * below the stage tables is refused. */
static void test_memory_limit(void)
{
    pt_powertrain *p = example_powertrain("paper001_tmed_phev.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "WLTC_3b"));
    pt_dpmodel *m = problem(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 201));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, 0.5)); /* 12 modes: 1801 x 12 x 201 rows, 35 MB */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_MEMORY_LIMIT, 0));
    CHECK_OK(pt_dpmodel_solve(m));
    const size_t n = (size_t)fig(m, PT_DPM_STAGES);
    double *ctl0 = malloc(n * sizeof *ctl0), *ctl1 = malloc(n * sizeof *ctl1);
    size_t needed;
    CHECK_OK(pt_dpmodel_series(ctl0, n, &needed, m, PT_DPM_SERIES_CONTROL_INDEX));
    const double fuel0 = fig(m, PT_DPM_FUEL_G), back0 = fig(m, PT_DPM_BACKWARD_COST), mem0 = fig(m, PT_DPM_MEMORY_BYTES);
    CHECK(mem0 > 1801.0 * 12 * 201 * 8);
    const double limit = floor(0.5 * mem0);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_MEMORY_LIMIT, limit));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK_OK(pt_dpmodel_series(ctl1, n, &needed, m, PT_DPM_SERIES_CONTROL_INDEX));
    const double mem1 = fig(m, PT_DPM_MEMORY_BYTES);
    printf("PHEV on WLTC, 201 SOC points, 12 modes: %.1f MB with every row, %.1f MB with checkpoints, "
           "solve %.0f ms\n", mem0 / 1e6, mem1 / 1e6, 1e3 * fig(m, PT_DPM_SOLVE_TIME_S));
    CHECK(mem1 <= limit);
    CHECK(fig(m, PT_DPM_FUEL_G) == fuel0 && fig(m, PT_DPM_BACKWARD_COST) == back0);
    CHECK(memcmp(ctl0, ctl1, n * sizeof *ctl0) == 0);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_MEMORY_LIMIT, 1e6));
    CHECK(pt_dpmodel_solve(m) == PT_E_LIMIT);
    CHECK(strstr(pt_last_error(), "above PT_DPM_MEMORY_LIMIT = 1000000") != NULL);
    free(ctl0);
    free(ctl1);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* DP with starts priced against the cycle simulation's own rule (paper
 * 001's HCU, which pays the same start fuel) and against ECMS, on the same
 * final SOC. */
static void test_beats_rules_with_starts(void)
{
    pt_powertrain *p = example_powertrain("paper001_tmed_phev.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_backward *bw;
    CHECK_OK(pt_backward_new(&bw, p));
    CHECK_OK(pt_backward_run(bw, c, 0.5, PT_BACKWARD_CHARGE_SUSTAINING));
    double rule = 0, x0 = 0, xf = 0, rule_starts = 0;
    CHECK_OK(pt_backward_figure(&rule, bw, PT_BWF_FUEL_G));
    CHECK_OK(pt_backward_figure(&x0, bw, PT_BWF_SOC_INITIAL));
    CHECK_OK(pt_backward_figure(&xf, bw, PT_BWF_SOC_FINAL));
    CHECK_OK(pt_backward_figure(&rule_starts, bw, PT_BWF_ENGINE_STARTS));
    pt_dpmodel *m = problem(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, x0));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, xf - 0.002));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, xf + 0.002));
    CHECK_OK(pt_dpmodel_solve(m));
    double dp = fig(m, PT_DPM_FUEL_G), dp_starts = fig(m, PT_DPM_ENGINE_STARTS);
    CHECK(dp <= rule);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_ECMS_TOLERANCE, 0.002));
    CHECK_OK(pt_dpmodel_ecms(NULL, m, (double)NAN));
    double ecms = fig(m, PT_DPM_FUEL_G), ecms_starts = fig(m, PT_DPM_ENGINE_STARTS);
    double sum = 0.0;
    CHECK(count_starts(m, 0, &sum) == (int)ecms_starts);
    CHECK_NEAR(sum, ecms, 1e-9 * ecms);
    CHECK(dp <= ecms);
    printf("PHEV on UDDS, charge-sustaining at SOC %.4f -> %.4f, starts at 0.3 g: rule %.2f g (%.0f starts), "
           "ECMS %.2f g (%.0f starts), DP %.2f g (%.0f starts)\n", x0, xf, rule, rule_starts, ecms, ecms_starts, dp,
           dp_starts);
    pt_dpmodel_free(m);
    pt_backward_free(bw);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Paper 002's tracked hybrid: starts priced (its engine-off control), and shifts. */
static void test_planetary(void)
{
    pt_powertrain *p = example_powertrain("paper002_hetv.json"); /* feasible on the cycle (test_dp_planetary) */
    pt_cycle *c = hetv_cycle();
    pt_dpmodel *m = hetv_dpmodel(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, 0.0));
    CHECK_OK(pt_dpmodel_solve(m));
    double s0 = fig(m, PT_DPM_ENGINE_STARTS), f0 = fig(m, PT_DPM_FUEL_G);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, 2.0));
    CHECK_OK(pt_dpmodel_solve(m));
    double s1 = fig(m, PT_DPM_ENGINE_STARTS), f1 = fig(m, PT_DPM_FUEL_G), sum = 0.0;
    CHECK(count_starts(m, 0, &sum) == (int)s1);
    printf("paper 002 HETV: start price 0: %.0f starts, %.1f g; 2 g: %.0f starts, %.1f g\n", s0, f0, s1, f1);
    CHECK(s1 <= s0);
    CHECK(f1 <= (f0 + 2.0 * s0) * 1.005);
    /* shifts priced: the engine-off control is listed once per gear, so the
     * engine can stop without a change of the selected gear */
    const double controls0 = fig(m, PT_DPM_CONTROLS), shifts0 = fig(m, PT_DPM_GEAR_SHIFTS);
    CHECK(count_shifts(m, 1) == (int)shifts0);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, 1.0));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_CONTROLS) == controls0 + 4); /* 5 gears */
    CHECK(fig(m, PT_DPM_MODES) == 10);
    const double shifts1 = fig(m, PT_DPM_GEAR_SHIFTS), f2 = fig(m, PT_DPM_FUEL_G);
    CHECK(count_shifts(m, 1) == (int)shifts1);
    printf("paper 002 HETV: shift price 0: %.0f changes; 1 g: %.0f changes, %.1f g fuel\n", shifts0, shifts1, f2);
    CHECK(shifts1 < shifts0);
    CHECK(f2 + 1.0 * shifts1 <= (f1 + 1.0 * shifts0) * 1.005);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GEAR, -1));
    CHECK_ERR(pt_dpmodel_solve(m), PT_E_UNSUPPORTED,
              "PT_DPM_SHIFT_COST_G: on the planetary architecture shifts are priced with every gear a control "
              "(PT_DPM_GEAR = 0), not with preselected gears");
    /* back to no shift price: one engine-off control again */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GEAR, 0));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, 0.0));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_CONTROLS) == controls0 && fig(m, PT_DPM_FUEL_G) == f1);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

int main(void)
{
    test_start_pricing();
    test_shift_pricing();
    test_routes_and_threads();
    test_memory_limit();
    test_beats_rules_with_starts();
    test_planetary();
    return pt_test_done("test_dpmodel_modes");
}
