/* The built-in DP model of a hybrid powertrain (pt_dpmodel) and ECMS:
 * - the built-in route gives the optimum of the same model written
 *   independently through the public callback (public operating point +
 *   the Rint battery step), bit for bit;
 * - DP fuel is at most that of a rule-based thermostat strategy and of
 *   ECMS ending in the same final SOC window;
 * - convergence as the SOC grid is refined (61, 201, 801 nodes);
 * - infeasible problems name the stage and the reason;
 * - threads and routes give identical results; the channels of the
 *   optimal trajectory are consistent (energy, fuel, SOC steps). */
#include <stdint.h>
#include <stdlib.h>

#include "indep_model.h"
#include "dp_test_models.h"
#include "pt_test.h"

#include "analysis/dpmodel_route.h"

#include "components/battery.h"
#include "components/cycle.h"
#include "powertrain/model.h"

#define DATA "tests/data/powertrains/"

static pt_powertrain *load(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s%s", PT_SOURCE_ROOT, DATA, name);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

/* The tests' SOC bounds [0.4, 0.8], from SOC 0.6. */
static void soc_window(pt_dpmodel *m)
{
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.4));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6));
}

static pt_cycle *head(const char *name, size_t steps) { return dp_test_cycle_head(name, steps); }

static double fig(const pt_dpmodel *m, pt_dpmodel_figure_id id)
{
    double v = NAN;
    CHECK_OK(pt_dpmodel_figure(&v, m, id));
    return v;
}

/* ---- the same model through the public callback, written from the docs --- */

typedef struct indep {
    indep_base m; /* the model (indep_model.h) */
    int n_s, n_g;
    double u0, u1;
} indep;

/* Control j = split s + n_s * gear index; (u, gear) as pt_dpmodel's order. */
static double indep_u(const indep *d, int s)
{
    return s == d->n_s - 1 ? d->u1 : d->u0 + (d->u1 - d->u0) * s / (d->n_s - 1);
}

static void test_same_as_public_callback(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = head("UDDS", 300);
    const int NS = 11, NX = 41;
    int32_t ng = 0;
    pt_powertrain_info(NULL, &ng, p);
    indep d = {{p, c, p->battery}, NS, ng, -1.0, 1.0};
    int nu = NS * ng;
    double *ctl = malloc(2 * (size_t)nu * sizeof *ctl);
    for (int g = 0; g < ng; ++g)
        for (int s = 0; s < NS; ++s) {
            ctl[g * NS + s] = indep_u(&d, s);
            ctl[nu + g * NS + s] = g + 1;
        }
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, 300, nu, 2));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 2 * (size_t)nu));
    CHECK_OK(pt_dp_set_model(dp, indep_model, &d.m));
    dp_test_grid(dp, NX, 0.6, 0.6);
    pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.003);
    CHECK_OK(pt_dp_solve(dp));
    double ref = 0, ref_back = 0, ref_x[301];
    int32_t ref_u[301];
    size_t needed;
    pt_dp_optimal_cost(&ref, &ref_back, dp);
    pt_dp_trajectory(ref_x, ref_u, NULL, 301, &needed, dp);

    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, NX);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, NS);
    soc_window(m);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_TOLERANCE, 0.003);
    /* the route is a test switch, not API: its old parameter slot is refused */
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_RESERVED_14, 1), PT_E_INVALID_ARG, "pt_dpmodel_set_param: unknown parameter 14");
    CHECK(pt__dpmodel_set_route(m, 2) == PT_E_RANGE);
    for (int route = 0; route <= 1; ++route) {
        CHECK_OK(pt__dpmodel_set_route(m, route));
        CHECK_OK(pt_dpmodel_solve(m));
        double xs[301], ci[300];
        CHECK_OK(pt_dpmodel_series(xs, 301, &needed, m, PT_DPM_SERIES_SOC));
        CHECK_OK(pt_dpmodel_series(ci, 300, &needed, m, PT_DPM_SERIES_CONTROL_INDEX));
        CHECK(fig(m, PT_DPM_FUEL_G) == ref); /* bit-identical */
        CHECK_REL(fig(m, PT_DPM_FUEL_G), ref, 1e-12);
        CHECK(fig(m, PT_DPM_BACKWARD_COST) == ref_back);
        CHECK(memcmp(xs, ref_x, sizeof xs) == 0);
        int same_u = 1;
        for (int k = 0; k < 300; ++k) same_u &= (int32_t)ci[k] == ref_u[k];
        CHECK(same_u);
    }
    printf("public callback %.12f g, built-in %.12f g (both routes)\n", ref, fig(m, PT_DPM_FUEL_G));
    pt_dpmodel_free(m);
    pt_dp_free(dp);
    free(ctl);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- DP against a thermostat strategy and ECMS ------------------------------ */

/* Thermostat with hysteresis on the same controls: the engine off (u = 1)
 * once SOC > 0.62 until SOC < 0.58, then the engine on, charging (u =
 * -0.4) until SOC > 0.62; braking regenerates fully (u = 1); where the
 * wanted u is infeasible the next one towards engine-only is taken; the
 * gear of least fuel among the feasible ones. Returns the fuel, the final
 * SOC in *xf. */
static double thermostat(const indep *d, double x0, double *xf)
{
    double x = x0, fuel = 0;
    int engine_on = 0;
    size_t steps = pt_cycle_sample_count(d->m.c) - 1;
    for (size_t k = 0; k < steps; ++k) {
        double v, a, g;
        pt_cycle_step(&v, &a, &g, d->m.c, k);
        double op[PT_OP_CHANNEL_COUNT];
        pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, d->m.p, v, a, g, 1, 0.0);
        if (x > 0.62) engine_on = 0;
        if (x < 0.58) engine_on = 1;
        int braking = op[PT_OP_WHEEL_TORQUE] < 0;
        int s_want = braking || !engine_on ? d->n_s - 1 : 3; /* u = 1 or -0.4 (11 splits) */
        double best_c = HUGE_VAL, best_x = x;
        /* from the wanted split towards u = 0 (engine only), first feasible */
        int step = s_want > 5 ? -1 : 1;
        for (int s = s_want; best_c == HUGE_VAL && s >= 0 && s < d->n_s; s += step) {
            for (int gear = 1; gear <= d->n_g; ++gear) {
                double xn, c;
                if (indep_step(&d->m, (int32_t)k, x, indep_u(d, s), gear, &xn, &c) != 0) continue;
                if (xn < 0.4 || xn > 0.8) continue;
                if (c < best_c) {
                    best_c = c;
                    best_x = xn;
                }
            }
            if (s == 5 && best_c == HUGE_VAL) step = -step; /* past engine only: try the other side */
        }
        if (best_c == HUGE_VAL) return HUGE_VAL;
        fuel += best_c;
        x = best_x;
    }
    *xf = x;
    return fuel;
}

static void test_dp_beats_rules_and_ecms(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    int32_t ng = 0;
    pt_powertrain_info(NULL, &ng, p);
    indep d = {{p, c, p->battery}, 11, ng, -1.0, 1.0};
    double xf = 0, rule = thermostat(&d, 0.6, &xf);
    CHECK(rule < HUGE_VAL);
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 201);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 11);
    soc_window(m);
    /* the rule's own final SOC, +- 0.002 */
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, xf - 0.002);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, xf + 0.002);
    CHECK_OK(pt_dpmodel_solve(m));
    double dp_rule = fig(m, PT_DPM_FUEL_G);
    CHECK(dp_rule <= rule);
    CHECK(fig(m, PT_DPM_SOC_FINAL) >= xf - 0.002 - 1e-12 && fig(m, PT_DPM_SOC_FINAL) <= xf + 0.002 + 1e-12);
    /* ECMS, charge-sustaining to 0.6 +- 0.002; DP in the same window */
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.598);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.602);
    pt_dpmodel_set_param(m, PT_DPM_ECMS_TOLERANCE, 0.002);
    double s = NAN;
    CHECK_OK(pt_dpmodel_ecms(&s, m, NAN));
    double ecms = fig(m, PT_DPM_FUEL_G), ecms_xf = fig(m, PT_DPM_SOC_FINAL);
    CHECK(fabs(ecms_xf - 0.6) <= 0.002);
    CHECK(s > 1.0 && s < 5.0); /* a physical equivalence factor: about 1/(eta_engine eta_electric) */
    CHECK(s == fig(m, PT_DPM_EQUIVALENCE_FACTOR) && fig(m, PT_DPM_ECMS_ITERATIONS) >= 2);
    CHECK_OK(pt_dpmodel_solve(m));
    double dp_cs = fig(m, PT_DPM_FUEL_G);
    CHECK(dp_cs <= ecms);
    printf("UDDS: thermostat %.2f g (SOC_N %.4f), DP %.2f g; ECMS %.2f g (s %.4f, SOC_N %.4f), DP %.2f g (gap %.2f %%)\n",
           rule, xf, dp_rule, ecms, s, ecms_xf, dp_cs, 100 * (ecms - dp_cs) / dp_cs);
    /* ECMS with a fixed s: a dearer battery ends with more charge */
    double x_lo, x_hi;
    CHECK_OK(pt_dpmodel_ecms(NULL, m, 2.7));
    x_lo = fig(m, PT_DPM_SOC_FINAL);
    CHECK_OK(pt_dpmodel_ecms(NULL, m, 3.0));
    x_hi = fig(m, PT_DPM_SOC_FINAL);
    CHECK(x_hi > x_lo);
    CHECK_ERR(pt_dpmodel_ecms(NULL, m, -1.0), PT_E_RANGE,
              "pt_dpmodel_ecms: s: expected a finite number >= 0 or NaN (search), got -1");
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* NEDC's repeated ECE segments flip many decisions at one equivalence
 * factor: SOC_N(s) jumps across the window, and the error says so with
 * figures a rerun at that s reproduces; SOC feedback then sustains. */
static void test_ecms_jump(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "NEDC"));
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 201);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 41);
    soc_window(m);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_TOLERANCE, 0.002);
    pt_dpmodel_set_param(m, PT_DPM_ECMS_TOLERANCE, 0.002);
    CHECK(pt_dpmodel_ecms(NULL, m, NAN) == PT_E_INFEASIBLE);
    double x_lo = NAN, x_hi = NAN, s = NAN;
    const char *msg = strstr(pt_last_error(), "the final SOC jumps from");
    CHECK(msg && sscanf(msg, "the final SOC jumps from %lf to %lf at s = %lf", &x_lo, &x_hi, &s) == 3);
    CHECK(x_lo < 0.598 && x_hi > 0.602 && s > 1.0 && s < 5.0);
    CHECK(strstr(pt_last_error(), "PT_DPM_ECMS_FEEDBACK") != NULL);
    CHECK_OK(pt_dpmodel_ecms(NULL, m, s)); /* the low side, as reported */
    CHECK_NEAR(fig(m, PT_DPM_SOC_FINAL), x_lo, 1e-12 + 1e-9 * x_lo);
    pt_dpmodel_set_param(m, PT_DPM_ECMS_FEEDBACK, 10.0);
    CHECK_OK(pt_dpmodel_ecms(&s, m, NAN));
    CHECK(fabs(fig(m, PT_DPM_SOC_FINAL) - 0.6) <= 0.002);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- convergence under grid refinement ----------------------------------- */

static void test_convergence(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = head("UDDS", 661);
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 21);
    pt_dpmodel_set_param(m, PT_DPM_GEAR, -1);
    soc_window(m);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_TOLERANCE, 0.003); /* the same window on every grid */
    const int grids[4] = {61, 201, 801, 3201};
    double f[4], back[4];
    for (int i = 0; i < 4; ++i) {
        pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, grids[i]);
        CHECK_OK(pt_dpmodel_solve(m));
        f[i] = fig(m, PT_DPM_FUEL_G);
        back[i] = fig(m, PT_DPM_BACKWARD_COST);
    }
    printf("convergence (UDDS 661 s): 61 nodes %.4f g (backward %.4f), 201 %.4f (%.4f), 801 %.4f (%.4f), 3201 %.4f (%.4f)\n",
           f[0], back[0], f[1], back[1], f[2], back[2], f[3], back[3]);
    /* measured: see the printout; the stated bounds leave a margin */
    CHECK(fabs(f[0] - f[3]) / f[3] < 3e-2);
    CHECK(fabs(f[1] - f[3]) / f[3] < 1e-2);
    CHECK(fabs(f[2] - f[3]) / f[3] < 3e-3);
    CHECK(fabs(f[2] - f[3]) <= fabs(f[0] - f[3]));
    /* the backward value approaches the trajectory's cost as the grid is refined */
    CHECK(fabs(back[3] - f[3]) < fabs(back[0] - f[0]));
    CHECK(fabs(back[2] - f[2]) / f[2] < 1e-2);
    /* PT_DP_GRID_LINES (the nodes re-spread between the boundary lines per
     * stage): 61 nodes within 0.1 % of the 3201-node fixed grid, and the
     * built-in route (the model's eval at the stage's states) gives the bits
     * of the public callback route */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GRID, PT_DP_GRID_LINES));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 61);
    double g = -1;
    CHECK_OK(pt_dpmodel_get_param(&g, m, PT_DPM_GRID));
    CHECK(g == PT_DP_GRID_LINES);
    CHECK_OK(pt_dpmodel_solve(m));
    const double fl = fig(m, PT_DPM_FUEL_G), bl = fig(m, PT_DPM_BACKWARD_COST);
    CHECK_OK(pt__dpmodel_set_route(m, PT_DPM_ROUTE_CALLBACK));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_FUEL_G) == fl && fig(m, PT_DPM_BACKWARD_COST) == bl);
    CHECK_OK(pt__dpmodel_set_route(m, PT_DPM_ROUTE_BUILTIN));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_THREADS, 2));
    CHECK_OK(pt_dpmodel_solve(m));
    CHECK(fig(m, PT_DPM_FUEL_G) == fl && fig(m, PT_DPM_BACKWARD_COST) == bl);
    printf("lines' grid (UDDS 661 s): 61 nodes %.4f g, %+.3f %% against 3201 fixed nodes (fixed 61: %+.3f %%)\n", fl,
           100 * (fl / f[3] - 1), 100 * (f[0] / f[3] - 1));
    CHECK(fabs(fl / f[3] - 1) < 1e-3);
    CHECK(fabs(fl - f[3]) < fabs(f[0] - f[3]) / 4);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* A second powertrain (the speed-coupled planetary) on UDDS with a terminal
 * window, SOC 0.6 into [0.59, 0.61]: 61 nodes on PT_DP_GRID_LINES within
 * 0.1 % of the 2401-node fixed grid's optimum, the window met. */
static void test_lines_grid_coupled(void)
{
    pt_powertrain *p = load("coupled_simple.json");
    pt_cycle *c = head("UDDS", 661);
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    soc_window(m);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.59));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.61));
    double f[3], soc[3];
    const int nx[3] = {61, 61, 2401}, grid[3] = {PT_DP_GRID_FIXED, PT_DP_GRID_LINES, PT_DP_GRID_FIXED};
    for (int i = 0; i < 3; ++i) {
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, nx[i]));
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GRID, grid[i]));
        CHECK_OK(pt_dpmodel_solve(m));
        f[i] = fig(m, PT_DPM_FUEL_G);
        soc[i] = fig(m, PT_DPM_SOC_FINAL);
        CHECK(soc[i] >= 0.59 - 1e-9 && soc[i] <= 0.61 + 1e-9);
    }
    printf("lines' grid, coupled_simple (UDDS): 61 nodes %.4f g (%+.3f %%), fixed 61 %.4f g (%+.3f %%), against "
           "fixed 2401 %.4f g\n",
           f[1], 100 * (f[1] / f[2] - 1), f[0], 100 * (f[0] / f[2] - 1), f[2]);
    CHECK(fabs(f[1] / f[2] - 1) < 1e-3);
    CHECK(f[0] / f[2] - 1 > 2e-3); /* the fixed grid's 61 nodes are not */
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- infeasible problems ----------------------------------------------------- */

static void test_infeasible(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = head("UDDS", 120);
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.4);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8);
    pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.45);
    /* 120 s cannot charge from 0.45 to 0.79 */
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.79);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.8);
    CHECK(pt_dpmodel_solve(m) == PT_E_INFEASIBLE);
    CHECK(strstr(pt_last_error(), "dpmodel: dp: infeasible: from x_0 = 0.45 the final window cannot be reached") ==
          pt_last_error());
    CHECK(strstr(pt_last_error(), "; stage 0 (t = 0 s), reason 0 (no model limit there: the final window is out of reach)") != NULL);
    int32_t stage = -1, reason = -1;
    CHECK_OK(pt_dpmodel_infeasibility(&stage, &reason, m));
    CHECK(stage == 0 && reason == 0);
    double v;
    CHECK_ERR(pt_dpmodel_figure(&v, m, PT_DPM_FUEL_G), PT_E_STATE, "pt_dpmodel_figure: no successful run yet");
    pt_dpmodel_free(m);
    pt_cycle_free(c);

    /* a demand no control meets: 0 -> 40 m/s in one second at step 5 */
    double t[10], sp[10];
    for (int i = 0; i < 10; ++i) {
        t[i] = i;
        sp[i] = i < 6 ? 2.0 * i : 40.0;
    }
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, sp, NULL, 10, 1.0));
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    CHECK(pt_dpmodel_solve(m) == PT_E_INFEASIBLE);
    CHECK_OK(pt_dpmodel_infeasibility(&stage, &reason, m));
    CHECK(stage == 5);
    CHECK(reason == PT_OP_ENGINE_TORQUE_LIMIT || reason == PT_OP_MOTOR_TORQUE_LIMIT);
    printf("impossible demand: %s\n", pt_last_error());
    CHECK(strstr(pt_last_error(), "; stage 5 (t = 5 s), reason ") != NULL);
    /* ECMS names the same stage */
    CHECK(pt_dpmodel_ecms(NULL, m, 2.5) == PT_E_INFEASIBLE);
    CHECK_OK(pt_dpmodel_infeasibility(&stage, &reason, m));
    CHECK(stage == 5 && (reason == PT_OP_ENGINE_TORQUE_LIMIT || reason == PT_OP_MOTOR_TORQUE_LIMIT));
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- threads, progress, channels, parameters ----------------------------------- */

static int32_t cancel_at(int32_t done, int32_t total, void *ud)
{
    (void)total;
    ++*(int *)ud;
    return done >= 3;
}

static void test_threads_channels_params(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = head("WLTC_3b", 400);
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 201);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 41);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.4);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8);
    double xs1[401], xs2[401], f1 = 0, f2 = 0;
    size_t needed;
    for (int th = 1; th <= 2; ++th) {
        pt_dpmodel_set_param(m, PT_DPM_THREADS, th);
        CHECK_OK(pt_dpmodel_solve(m));
        CHECK_OK(pt_dpmodel_series(th == 1 ? xs1 : xs2, 401, &needed, m, PT_DPM_SERIES_SOC));
        *(th == 1 ? &f1 : &f2) = fig(m, PT_DPM_FUEL_G);
        if (th == 2) CHECK(fig(m, PT_DPM_THREADS_USED) == 2);
    }
    CHECK(f1 == f2 && memcmp(xs1, xs2, sizeof xs1) == 0);
    CHECK_NEAR(xs1[0], 0.6, 1e-15); /* default SOC_0: the middle of the bounds */
    /* channels: fuel per step = fuel rate x dt, their sum = the total; the
     * SOC step = Rint current of the battery power x the eq. 12-13 factor */
    double fuel[400], rate[400], pb[400], cur[400], gear[400], mode[400], inf[400];
    CHECK_OK(pt_dpmodel_series(fuel, 400, &needed, m, PT_DPM_SERIES_FUEL_G));
    CHECK_OK(pt_dpmodel_series(rate, 400, &needed, m, PT_DPM_SERIES_OP + PT_OP_FUEL_RATE));
    CHECK_OK(pt_dpmodel_series(pb, 400, &needed, m, PT_DPM_SERIES_OP + PT_OP_BATTERY_POWER));
    CHECK_OK(pt_dpmodel_series(cur, 400, &needed, m, PT_DPM_SERIES_BATTERY_CURRENT));
    CHECK_OK(pt_dpmodel_series(gear, 400, &needed, m, PT_DPM_SERIES_GEAR));
    CHECK_OK(pt_dpmodel_series(mode, 400, &needed, m, PT_DPM_SERIES_OP + PT_OP_MODE));
    CHECK_OK(pt_dpmodel_series(inf, 400, &needed, m, PT_DPM_SERIES_OP + PT_OP_INFEASIBLE));
    double sum = 0, worst_soc = 0, worst_p = 0;
    int ok_gear = 1, ok_inf = 1, modes[8] = {0};
    const pt_battery *b = p->battery;
    for (int k = 0; k < 400; ++k) {
        sum += fuel[k];
        CHECK_NEAR(fuel[k], rate[k] * 1.0, 1e-12);
        double ds = cur[k] * (cur[k] >= 0 ? -1.0 : -b->eta_c) / (3600.0 * b->q_ah);
        double e = fabs(xs1[k + 1] - xs1[k] - ds);
        if (e > worst_soc) worst_soc = e;
        /* terminal power = (Voc - R I) I at the step's SOC */
        double voc, rd, rc;
        pt__battery_state(b, xs1[k], &voc, &rd, &rc);
        double pe = fabs((voc - (pb[k] >= 0 ? rd : rc) * cur[k]) * cur[k] - pb[k]);
        if (pe > worst_p) worst_p = pe;
        ok_gear &= gear[k] >= 1 && gear[k] <= 5;
        ok_inf &= inf[k] == 0;
        if (mode[k] >= 0 && mode[k] < 8) ++modes[(int)mode[k]];
    }
    CHECK_REL(sum, f1, 1e-12);
    CHECK(worst_soc < 1e-14); /* the same formula up to rounding */
    CHECK(worst_p < 1e-6);    /* W */
    CHECK(ok_gear && ok_inf);
    CHECK(modes[PT_MODE_MOTOR_ONLY] > 0 && modes[PT_MODE_REGEN] > 0 && modes[PT_MODE_STANDSTILL] > 0);
    printf("WLTC 400 s modes: standstill %d, engine %d, motor %d, hybrid %d, charging %d, regen %d, braking %d\n",
           modes[0], modes[1], modes[2], modes[3], modes[4], modes[5], modes[6]);
    CHECK(fig(m, PT_DPM_MEMORY_BYTES) > 400.0 * 205 * 40);
    CHECK(fig(m, PT_DPM_CONTROLS) == 205 && fig(m, PT_DPM_STAGES) == 400);
    /* progress and cancel */
    int calls = 0;
    CHECK_OK(pt_dpmodel_set_progress(m, cancel_at, &calls));
    CHECK_ERR(pt_dpmodel_solve(m), PT_E_CANCELLED, "dp: cancelled by the progress callback at stage 397");
    CHECK(calls == 3);
    CHECK_OK(pt_dpmodel_set_progress(m, NULL, NULL));
    /* parameters */
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 1), PT_E_RANGE,
              "PT_DPM_SOC_POINTS: expected an integer in [2, 100000], got 1");
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 1.5), PT_E_RANGE,
              "PT_DPM_SOC_MIN: expected a number in [0, 1] or NaN (default), got 1.5");
    CHECK_ERR(pt_dpmodel_set_param(m, (pt_dpmodel_param)99, 1), PT_E_INVALID_ARG,
              "pt_dpmodel_set_param: unknown parameter 99");
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GEAR, 7));
    CHECK_ERR(pt_dpmodel_solve(m), PT_E_RANGE, "PT_DPM_GEAR: gear 7 requested, the gearbox has 5");
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_GEAR, 0));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.9));
    CHECK_ERR(pt_dpmodel_solve(m), PT_E_RANGE, "dpmodel: SOC_0 = 0.9 is outside the SOC bounds [0.4, 0.8]");
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.7));
    CHECK_ERR(pt_dpmodel_solve(m), PT_E_RANGE,
              "dpmodel: the final window [0.7, 0.6] is empty (PT_DPM_FINAL_MIN above PT_DPM_FINAL_MAX)");
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, NAN));
    {   /* bounds beyond the battery's own window (paper 001's PHEV: [0.2, 0.9]) */
        pt_powertrain *phev = NULL;
        pt_dpmodel *mp = NULL;
        CHECK_OK(pt_powertrain_new_from_file(&phev, PT_SOURCE_ROOT "/examples/vehicles/paper001_tmed_phev.json"));
        CHECK_OK(pt_dpmodel_new(&mp, phev, c));
        CHECK_OK(pt_dpmodel_set_param(mp, PT_DPM_SOC_MIN, 0.0));
        CHECK_ERR(pt_dpmodel_solve(mp), PT_E_RANGE,
                  "dpmodel: the SOC bounds [0, 0.9] go beyond the battery's window [0.2, 0.9] (its soc_min and "
                  "soc_max: widen those to widen the DP's)");
        CHECK_ERR(pt_dpmodel_ecms(NULL, mp, NAN), PT_E_RANGE,
                  "dpmodel: the SOC bounds [0, 0.9] go beyond the battery's window [0.2, 0.9] (its soc_min and "
                  "soc_max: widen those to widen the DP's)");
        pt_dpmodel_free(mp);
        pt_powertrain_free(phev);
    }
    double v;
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, NAN));
    CHECK_OK(pt_dpmodel_get_param(&v, m, PT_DPM_SOC_INITIAL));
    CHECK_NEAR(v, 0.6, 1e-15);
    CHECK_OK(pt_dpmodel_get_param(&v, m, PT_DPM_FINAL_TOLERANCE));
    CHECK_NEAR(v, 0.001, 1e-15); /* the default, whatever the grid */
    /* the failed runs above kept the last successful one (issue 20 item 13) */
    CHECK_ERR(pt_dpmodel_series(xs1, 10, &needed, m, PT_DPM_SERIES_SOC), PT_E_BUFFER_TOO_SMALL,
              "pt_dpmodel_series: 401 values needed, capacity 10");
    pt_dpmodel_free(m);
    pt_dpmodel_free(NULL);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    /* a powertrain without a battery */
    pt_powertrain *conv = load("conventional_simple.json");
    pt_cycle *u;
    pt_cycle_new_builtin(&u, "UDDS");
    pt_dpmodel *bad = (pt_dpmodel *)1;
    CHECK_ERR(pt_dpmodel_new(&bad, conv, u), PT_E_UNSUPPORTED,
              "pt_dpmodel_new: the powertrain has no battery: its SOC is the DP state");
    CHECK(bad == NULL);
    pt_powertrain_free(conv);
    pt_cycle_free(u);
}

/* ---- the other architectures ------------------------------------------------ */

static void test_architectures(void)
{
    const char *files[3] = {"series_simple.json", "coupled_simple.json", "bev_small_pack.json"};
    pt_cycle *c = head("UDDS", 500), *short_c = NULL;
    CHECK_OK(pt_cycle_new_constant(&short_c, 10.0, 200.0, 1.0));
    for (int i = 0; i < 3; ++i) {
        pt_powertrain *p = load(files[i]);
        pt_dpmodel *m;
        CHECK_OK(pt_dpmodel_new(&m, p, c));
        pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.3);
        pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.9);
        pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6);
        if (i == 2) { /* a BEV: no fuel, the SOC only falls */
            pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.3);
            pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.6);
            /* its 1.9 kWh NiMH pack cannot give the motor's power in the
             * accelerations of UDDS: infeasible, a battery limit */
            CHECK(pt_dpmodel_solve(m) == PT_E_INFEASIBLE);
            int32_t st = -1, r = -1;
            CHECK_OK(pt_dpmodel_infeasibility(&st, &r, m));
            CHECK(st > 0 && st < 500 && r == PT_OP_BATTERY_LIMIT);
            printf("bev_simple on 500 s of UDDS: %s\n", pt_last_error());
            pt_dpmodel_free(m);
            CHECK_OK(pt_dpmodel_new(&m, p, short_c));
            pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.3);
            pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.9);
            pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6);
            /* without an engine the default final window is the bounds (free) */
            double w_lo = 0, w_hi = 0;
            CHECK_OK(pt_dpmodel_get_param(&w_lo, m, PT_DPM_FINAL_MIN));
            CHECK_OK(pt_dpmodel_get_param(&w_hi, m, PT_DPM_FINAL_MAX));
            CHECK(w_lo == 0.3 && w_hi == 0.9);
        }
        pt_status s = pt_dpmodel_solve(m);
        CHECK_OK(s);
        if (s == PT_OK) {
            double f = fig(m, PT_DPM_FUEL_G), xf = fig(m, PT_DPM_SOC_FINAL);
            printf("%s: fuel %.3f g, SOC_N %.4f\n", files[i], f, xf);
            if (i == 2) CHECK(f == 0 && xf < 0.6);
            else CHECK(f > 0 && fabs(xf - 0.6) <= 0.5 * 0.6 / 60 + 1e-12);
        }
        pt_dpmodel_free(m);
        pt_powertrain_free(p);
    }
    pt_cycle_free(c);
    pt_cycle_free(short_c);
}

/* ---- the terminal condition and the SOC-corrected fuel ------------------------- */

/* Stored energy between two SOCs by composite Simpson over Voc(SOC) from the
 * battery's public open-circuit voltage (not the library's table ecum):
 * E = 3600 Q * integral of Voc ds, J. Voc is piecewise linear, so 4000
 * panels leave an error far below the tolerances used (the kinks only). */
static double stored_energy_simpson(const pt_battery *b, double s0, double s1)
{
    double q = 0.0;
    CHECK_OK(pt_battery_param(&q, b, PT_BATTERY_CAPACITY_AH));
    const int n = 4000; /* even */
    const double h = (s1 - s0) / n;
    double sum = 0.0;
    for (int i = 0; i <= n; ++i) {
        double v = 0.0;
        CHECK_OK(pt_battery_open_circuit(&v, NULL, NULL, b, s0 + i * h));
        sum += (i == 0 || i == n ? 1.0 : (i % 2 ? 4.0 : 2.0)) * v;
    }
    return 3600.0 * q * sum * h / 3.0;
}

/* The run's mean engine efficiency from its own series: shaft work (engine
 * torque x speed x dt while it runs) over fuel energy (with the starts). */
static double mean_engine_efficiency(const pt_dpmodel *m, const pt_cycle *c, double lhv)
{
    const size_t N = pt__cycle_steps(c);
    double *te = malloc(N * sizeof *te), *we = malloc(N * sizeof *we), *on = malloc(N * sizeof *on), dt = c->dt_s;
    size_t needed;
    CHECK_OK(pt_dpmodel_series(te, N, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_TORQUE));
    CHECK_OK(pt_dpmodel_series(we, N, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_SPEED));
    CHECK_OK(pt_dpmodel_series(on, N, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_ON));
    double w = 0.0;
    for (size_t k = 0; k < N; ++k) w += on[k] > 0.5 ? te[k] * we[k] * dt : 0.0;
    free(te);
    free(we);
    free(on);
    return w / (fig(m, PT_DPM_FUEL_G) * lhv);
}

/* The default final window SOC_N = SOC_0 +- 0.001 does not depend on the
 * grid: raw fuel at 5, 61 and 201 SOC points agrees (before, the window was
 * half a grid step wide, and the 5-point DP ended at its low edge, SOC 0.4625
 * from 0.55, with 7 % less fuel on this problem). Measured: 820.98, 813.51,
 * 812.87 g, SOC_N 0.549001, 0.549001, 0.549000 (paper 001's P2 on WLTC). */
static void test_grid_independent_terminal(void)
{
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_builtin(&p, "paper001_tmed_phev"));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "WLTC_3b"));
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    const int grids[3] = {5, 61, 201};
    double f[3], fc[3], tol = 0.0, x0 = 0.0;
    CHECK_OK(pt_dpmodel_get_param(&x0, m, PT_DPM_SOC_INITIAL));
    for (int i = 0; i < 3; ++i) {
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, grids[i]));
        CHECK_OK(pt_dpmodel_get_param(&tol, m, PT_DPM_FINAL_TOLERANCE));
        CHECK(tol == 0.001); /* the default, whatever the grid */
        CHECK_OK(pt_dpmodel_solve(m));
        f[i] = fig(m, PT_DPM_FUEL_G);
        fc[i] = fig(m, PT_DPM_FUEL_CORRECTED_G);
        CHECK_NEAR(fig(m, PT_DPM_SOC_FINAL), x0, 0.001 + 1e-9);
    }
    printf("terminal window SOC_0 +- 0.001 (paper001_tmed_phev, WLTC_3b): raw fuel 5 / 61 / 201 SOC points "
           "%.3f / %.3f / %.3f g, corrected %.3f / %.3f / %.3f g\n",
           f[0], f[1], f[2], fc[0], fc[1], fc[2]);
    /* raw fuel within 2 % of the finest grid (5 points), 0.5 % (61 points) */
    CHECK_REL(f[0], f[2], 0.02);
    CHECK_REL(f[1], f[2], 0.005);
    CHECK_REL(fc[0], fc[2], 0.02);
    CHECK_REL(fc[1], fc[2], 0.005);
    /* the plain methods need a node in the window: half a grid step when wider */
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 5));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_INFEASIBLE_HANDLING, PT_DP_INFINITY));
    CHECK_OK(pt_dpmodel_get_param(&tol, m, PT_DPM_FINAL_TOLERANCE));
    double lo = 0.0, hi = 0.0;
    CHECK_OK(pt_dpmodel_get_param(&lo, m, PT_DPM_SOC_MIN));
    CHECK_OK(pt_dpmodel_get_param(&hi, m, PT_DPM_SOC_MAX));
    CHECK_NEAR(tol, 0.5 * (hi - lo) / 4, 1e-15);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Runs that end away from SOC_0: DP with an explicit window [0.55, 0.65]
 * from 0.6 (it ends at the low edge), ECMS with a fixed s = 3 (the engine
 * charges: 0.6 -> 0.685, the correction lowers the fuel). Corrected fuel =
 * raw - dE / (eta LHV) with dE = E_oc(SOC_N) - E_oc(SOC_0) by Simpson over
 * the battery's Voc, eta given (0.35) or the run's mean engine efficiency
 * recomputed from its series. Tolerance 1e-6 g (Simpson on a piecewise-
 * linear Voc; rounding). */
static void test_soc_corrected_fuel(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = head("WLTC_3b", 400);
    const pt_engine *eng = NULL;
    const pt_battery *bat = NULL;
    CHECK_OK(pt_powertrain_components(NULL, &eng, NULL, &bat, NULL, p));
    double lhv = 0.0;
    CHECK_OK(pt_engine_properties(NULL, NULL, &lhv, NULL, NULL, eng));
    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    soc_window(m);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.55));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.65));
    for (int run = 0; run < 3; ++run) { /* DP with eta given, DP and ECMS with the mean efficiency */
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_CORRECTION_EFF, run == 0 ? 0.35 : NAN));
        if (run < 2) CHECK_OK(pt_dpmodel_solve(m));
        else {
            CHECK_OK(pt_dpmodel_ecms(NULL, m, 3.0)); /* a dear battery: the engine charges it */
        }
        const double x0 = fig(m, PT_DPM_SOC_INITIAL_USED), xn = fig(m, PT_DPM_SOC_FINAL);
        CHECK(fabs(xn - x0) > 0.01); /* the correction matters */
        const double de = stored_energy_simpson(bat, x0, xn);
        const double eta = run == 0 ? 0.35 : mean_engine_efficiency(m, c, lhv);
        CHECK(eta > 0.2 && eta < 0.45);
        CHECK_NEAR(fig(m, PT_DPM_CORRECTION_EFFICIENCY), eta, 1e-12);
        CHECK_REL(fig(m, PT_DPM_BATTERY_STORED_CHANGE_J), de, 1e-9);
        const double raw = fig(m, PT_DPM_FUEL_G), want = raw - de / (eta * lhv);
        CHECK_NEAR(fig(m, PT_DPM_FUEL_CORRECTED_G), want, 1e-6);
        printf("SOC correction (%s): SOC %.4f -> %.4f, raw %.3f g, dE %.1f kJ, eta %.4f, corrected %.3f g\n",
               run == 2 ? "ECMS s = 3" : "DP", x0, xn, raw, de / 1e3, eta, fig(m, PT_DPM_FUEL_CORRECTED_G));
    }
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

int main(void)
{
    test_same_as_public_callback();
    test_dp_beats_rules_and_ecms();
    test_ecms_jump();
    test_convergence();
    test_lines_grid_coupled();
    test_infeasible();
    test_threads_channels_params();
    test_architectures();
    test_grid_independent_terminal();
    test_soc_corrected_fuel();
    return pt_test_done("test_dpmodel");
}
