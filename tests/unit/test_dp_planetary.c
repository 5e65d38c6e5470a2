/* The built-in DP on paper 002's speed-coupled tracked hybrid (planetary):
 * - the controls are the motor-speed grid in [-1, 1] per gear plus the
 *   engine-off control u = -2 (listed once);
 * - on the constructed paper 002 cycle (hard then soft terrain, turns) the
 *   DP is feasible, charge-sustaining, and its modes are paper 002's five;
 * - the stage demand carries the turn and the terrain: the trajectory's
 *   wheel torque is the public track-force sum times the sprocket radius;
 * - on a straight hard-terrain part the built-in route gives, bit for bit,
 *   the optimum of the same model written independently through the public
 *   callback (public operating point + Rint battery step). */
#include <stdint.h>
#include <stdlib.h>

#include "indep_model.h"
#include "example_docs.h"
#include "pt_test.h"

#include "analysis/dpmodel_route.h"

#include "components/battery.h"
#include "components/cycle.h"
#include "components/gearbox.h"
#include "components/planetary.h"
#include "powertrain/model.h"

/* Paper 002's vehicle without a final drive (infeasible on its cycle), and
 * the example with the 4:1 final drive after the rings. */
static pt_powertrain *hetv_no_final_drive(void) { return example_powertrain("paper002_hetv_no_final_drive.json"); }
static pt_powertrain *hetv(void) { return example_powertrain("paper002_hetv.json"); }

/* The example with both motors and the battery scaled by f (torque factor,
 * capacity factor): at f = 3.14 the motors give 2 x 86 kW (HF 0.42 with the
 * 235 kW engine), the configuration of the sizing sweep at 50 % displacement
 * with the base engine kept. The base example (HF 0.19) is infeasible on the
 * constructed cycle: at low speed the speed-coupled engine cannot run
 * (eq. 18 puts it under its minimum running speed in gear 1) and the
 * 2 x 27.5 kW motors with the 29 kW battery cannot launch 13.85 t alone. */
static void scale_electric(pt_powertrain *p, double f)
{
    pt_motor *m = NULL;
    pt_battery *b = NULL;
    CHECK_OK(pt_motor_scale(&m, p->motor, f, 1.0));
    CHECK_OK(pt_battery_scale_capacity(&b, p->battery, f));
    pt_motor_free(p->motor);
    pt_battery_free(p->battery);
    p->motor = m;
    p->battery = b;
}

static double fig(const pt_dpmodel *m, pt_dpmodel_figure_id id)
{
    double v = NAN;
    CHECK_OK(pt_dpmodel_figure(&v, m, id));
    return v;
}

static void test_controls(void)
{
    pt_powertrain *p = hetv_no_final_drive();
    pt_cycle *c = hetv_cycle();
    pt_dpmodel *m = NULL;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 5));
    size_t needed = 0;
    CHECK_OK(pt_dpmodel_precompute(NULL, 0, &needed, m));
    CHECK(needed == 3 * (5 * 5 + 1)); /* 5 speeds x 5 gears + engine off */
    double buf[78];
    CHECK_OK(pt_dpmodel_precompute(buf, 78, &needed, m));
    CHECK(buf[0] == -1.0 && buf[1] == -0.5 && buf[2] == 0.0 && buf[4] == 1.0); /* u grid, gear 1 */
    CHECK(buf[26 + 4] == 1.0 && buf[26 + 5] == 2.0 && buf[26 + 24] == 5.0); /* gears */
    CHECK(buf[25] == -2.0 && buf[26 + 25] == 1.0 && buf[52 + 25] == 25.0); /* engine off, listed in gear 1 */
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void test_base_infeasible(void)
{
    pt_powertrain *p = hetv_no_final_drive();
    pt_cycle *c = hetv_cycle();
    pt_dpmodel *m = NULL;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 41));
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.65));
    CHECK(pt_dpmodel_solve(m) == PT_E_INFEASIBLE);
    int32_t stage = -1, reason = -1;
    CHECK_OK(pt_dpmodel_infeasibility(&stage, &reason, m));
    CHECK(stage > 0 && stage < (int32_t)pt__cycle_steps(c) && reason == PT_OP_ENGINE_SPEED_LIMIT);
    printf("base example (HF 0.19): infeasible at stage %d, reason %d\n", stage, reason);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void test_cycle_modes(pt_powertrain *p, const char *what)
{
    pt_cycle *c = hetv_cycle();
    pt_dpmodel *m = hetv_dpmodel(p, c);
    CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_THREADS, 2));
    CHECK_OK(pt_dpmodel_solve(m));
    const size_t N = pt__cycle_steps(c);
    double tol = 0;
    CHECK_OK(pt_dpmodel_get_param(&tol, m, PT_DPM_FINAL_TOLERANCE));
    CHECK_NEAR(fig(m, PT_DPM_SOC_FINAL), 0.65, tol + 1e-12); /* charge-sustaining (eq. 16) */
    double *mode = malloc(N * sizeof *mode), *wt = malloc(N * sizeof *wt), *soc = malloc((N + 1) * sizeof *soc);
    double *fuel = malloc(N * sizeof *fuel);
    size_t needed;
    CHECK_OK(pt_dpmodel_series(mode, N, &needed, m, PT_DPM_SERIES_OP + PT_OP_MODE));
    CHECK_OK(pt_dpmodel_series(wt, N, &needed, m, PT_DPM_SERIES_OP + PT_OP_WHEEL_TORQUE));
    CHECK_OK(pt_dpmodel_series(soc, N + 1, &needed, m, PT_DPM_SERIES_SOC));
    CHECK_OK(pt_dpmodel_series(fuel, N, &needed, m, PT_DPM_SERIES_FUEL_G));
    int count[8] = {0};
    double sum = 0, smin = 1, smax = 0;
    for (size_t k = 0; k < N; ++k) {
        int md = (int)mode[k];
        if (md >= 0 && md < 8) ++count[md];
        sum += fuel[k];
        if (soc[k] < smin) smin = soc[k];
        if (soc[k] > smax) smax = soc[k];
    }
    CHECK_REL(sum, fig(m, PT_DPM_FUEL_G), 1e-12);
    CHECK(smin >= 0.5 - 1e-12 && smax <= 0.8 + 1e-12);
    /* paper 002's five modes all occur */
    for (int md = PT_MODE_ENGINE_ONLY; md <= PT_MODE_REGEN; ++md) CHECK(count[md] > 0);
    printf("%s on the paper002 cycle, DP 61 x (21 x 5 + 1): fuel %.1f g over %.2f km, SOC %.4f -> %.4f (range %.3f-%.3f); "
           "modes: engine only %d, motor only %d, hybrid %d, charging %d, regen %d, braking %d, standstill %d; "
           "precompute %.3f s, solve %.3f s\n",
           what, fig(m, PT_DPM_FUEL_G), fig(m, PT_DPM_DISTANCE_M) / 1e3, soc[0], soc[N], smin, smax,
           count[PT_MODE_ENGINE_ONLY], count[PT_MODE_MOTOR_ONLY], count[PT_MODE_HYBRID], count[PT_MODE_CHARGING],
           count[PT_MODE_REGEN], count[PT_MODE_BRAKING], count[PT_MODE_STANDSTILL],
           fig(m, PT_DPM_PRECOMPUTE_TIME_S), fig(m, PT_DPM_SOLVE_TIME_S));
    /* the demand of every moving step: the public track forces (turn, terrain) x sprocket radius */
    double r = 0;
    CHECK_OK(pt_vehicle_param(&r, p->vehicle, "drive_radius_m"));
    int turns = 0, soft = 0, bad = 0;
    for (size_t k = 0; k < N; ++k) {
        double v, a, g, sum_n, pw;
        pt_cycle_step(&v, &a, &g, c, k);
        if (v == 0.0 && a <= 0.0) continue; /* standstill: the brakes hold it */
        double R = pt__cycle_turn_radius_at(c, k);
        int32_t ter = pt__cycle_terrain_at(c, k);
        CHECK_OK(pt_vehicle_track_forces(NULL, NULL, &sum_n, &pw, p->vehicle, v, a, g, R, ter));
        turns += R != 0.0;
        soft += ter == 1;
        /* the public track power (steering included) at the drive speed v/r */
        double want = v > 0.0 ? pw / v * r : sum_n * r;
        if (v == 0.0 && R != 0.0) ++bad; /* the cycle does not turn on the spot */
        if (fabs(wt[k] - want) > 1e-9 * fabs(want) + 1e-9) ++bad;
    }
    CHECK(bad == 0);
    CHECK(turns > 100 && soft > 300);
    free(mode);
    free(wt);
    free(soc);
    free(fuel);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- the turn's steering power in the demand (issue 12 item 5) ------------ */

/* The sprocket demand of a turn is the whole track power of paper 002 eq.
 * 2-3, F_o V_o + F_i V_i, as a torque at the drive speed. Hand values: the
 * turning point of test_vehicle (the same vehicle). */
static void test_turn_demand(void)
{
    pt_powertrain *p = hetv();
    if (!p) return;
    double r = 0, w, t, dw, fo, fi, pw;
    CHECK_OK(pt_vehicle_param(&r, p->vehicle, "drive_radius_m"));
    CHECK(r == 0.26); /* paper 002 Table 1 sprocket radius */
    /* V = 5 m/s, a = 0.2 m/s^2, R = 20 m, hard terrain, B = 2.5 m:
     * F_o = 19057.2795 N, F_i = -6133.0312 N; track speeds 5 (1 +- 2.5/40) =
     * 5.3125 and 4.6875 m/s; P = 72493.2136 W, so P/V = 14498.6427 N: the sum
     * F_o + F_i = 12924.2483 N plus the steering (F_o - F_i) B/(2R) = 1574.3944 N */
    CHECK_OK(pt_powertrain_wheel_turn(p, 5.0, 0.2, 0.0, 20.0, 0, &w, &t, &dw));
    CHECK_REL(w, 5.0 / 0.26, 1e-15);
    CHECK_NEAR(t / r, 14498.6427, 1e-3);
    CHECK_OK(pt_vehicle_track_forces(&fo, &fi, NULL, &pw, p->vehicle, 5.0, 0.2, 0.0, 20.0, 0));
    CHECK_REL(t * w, pw, 1e-14); /* the demand delivers the public track power */
    CHECK_REL(t / r - (fo + fi), (fo - fi) * 2.5 / 40.0, 1e-12);
    CHECK(t / r > 1.12 * (fo + fi)); /* the steering share: +12 % here */
    /* R -> infinity: F_o + F_i, the straight-running demand */
    double ts, t9;
    CHECK_OK(pt_powertrain_wheel_turn(p, 5.0, 0.2, 0.0, 0.0, 0, &w, &ts, &dw));
    CHECK_REL(ts / r, fo + fi, 1e-14);
    CHECK_OK(pt_powertrain_wheel_turn(p, 5.0, 0.2, 0.0, 1e9, 0, &w, &t9, &dw));
    CHECK_REL(t9, ts, 1e-6);
    /* V -> 0 in the turn: a finite torque, continuous */
    double t0, te;
    CHECK_OK(pt_powertrain_wheel_turn(p, 0.0, 0.2, 0.0, 20.0, 0, &w, &t0, &dw));
    CHECK_OK(pt_powertrain_wheel_turn(p, 1e-6, 0.2, 0.0, 20.0, 0, &w, &te, &dw));
    CHECK(isfinite(t0) && t0 > 0.0);
    CHECK_REL(te, t0, 1e-9);
    pt_powertrain_free(p);
}

/* examples/cycles/paper002_hetv.csv with its turns removed */
static pt_cycle *hetv_cycle_straight(void)
{
    FILE *f = fopen(PT_SOURCE_ROOT "/examples/cycles/paper002_hetv.csv", "r");
    CHECK(f != NULL);
    if (!f) return NULL;
    size_t cap = 1 << 17, len = 0;
    char *text = malloc(cap), line[256];
    len += (size_t)snprintf(text, cap, "time_s,speed_kmh,terrain,turn_radius_m\n");
    double tm, v, rad;
    int ter;
    while (fgets(line, sizeof line, f))
        if (sscanf(line, "%lf,%lf,%d,%lf", &tm, &v, &ter, &rad) == 4)
            len += (size_t)snprintf(text + len, cap - len, "%.17g,%.17g,%d,0\n", tm, v, ter);
    fclose(f);
    CHECK(len < cap - 1);
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_csv(&c, text, len, "straight", 1.0));
    free(text);
    return c;
}

/* The turns of the paper 002 cycle cost fuel now that their steering power
 * reaches the powertrain (they cost none when the demand was F_o + F_i). */
static void test_turns_cost_fuel(void)
{
    pt_powertrain *p = hetv();
    pt_cycle *c = hetv_cycle(), *s = hetv_cycle_straight();
    if (!p || !c || !s) return;
    double fuel[2];
    for (int i = 0; i < 2; ++i) {
        pt_dpmodel *m = hetv_dpmodel(p, i ? s : c);
        CHECK_OK(pt_dpmodel_set_param(m, PT_DPM_THREADS, 2));
        CHECK_OK(pt_dpmodel_solve(m));
        fuel[i] = fig(m, PT_DPM_FUEL_G);
        pt_dpmodel_free(m);
    }
    printf("paper002_hetv, DP: %.1f g with the turns, %.1f g straight (+%.2f %%)\n", fuel[0], fuel[1],
           100.0 * (fuel[0] / fuel[1] - 1.0));
    CHECK(fuel[0] > 1.002 * fuel[1]);
    pt_cycle_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* ---- the same model through the public callback, written from the docs --- */


static void test_same_as_public_callback(void)
{
    pt_powertrain *p = hetv_no_final_drive();
    scale_electric(p, 3.14);
    pt_cycle *full = hetv_cycle();
    /* the first 180 s: the first hard-terrain leg, straight (no labels) */
    enum { STEPS = 180, NS = 11, NX = 41 };
    double t[STEPS + 1], v[STEPS + 1];
    for (int k = 0; k <= STEPS; ++k) CHECK_OK(pt_cycle_sample(&t[k], &v[k], NULL, full, (size_t)k));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, NULL, STEPS + 1, 1.0));
    int32_t ng = 0;
    pt_powertrain_info(NULL, &ng, p);
    int nu = NS * ng + 1;
    double *ctl = malloc(2 * (size_t)nu * sizeof *ctl);
    for (int g = 0; g < ng; ++g)
        for (int s = 0; s < NS; ++s) {
            ctl[g * NS + s] = s == NS - 1 ? 1.0 : -1.0 + 2.0 * s / (NS - 1);
            ctl[nu + g * NS + s] = g + 1;
        }
    ctl[nu - 1] = -2.0; /* engine off */
    ctl[2 * nu - 1] = 1;
    indep_base d = {p, c, p->battery};
    pt_dp *dp;
    CHECK_OK(pt_dp_new(&dp, STEPS, nu, 2));
    CHECK_OK(pt_dp_set_controls(dp, ctl, 2 * (size_t)nu));
    CHECK_OK(pt_dp_set_model(dp, indep_model, &d));
    pt_dp_set_param(dp, PT_DP_STATE_POINTS, NX);
    pt_dp_set_param(dp, PT_DP_STATE_MIN, 0.5);
    pt_dp_set_param(dp, PT_DP_STATE_MAX, 0.8);
    pt_dp_set_param(dp, PT_DP_STATE_INITIAL, 0.65);
    pt_dp_set_param(dp, PT_DP_FINAL_MIN, 0.65);
    pt_dp_set_param(dp, PT_DP_FINAL_MAX, 0.65);
    pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, 0.004);
    CHECK_OK(pt_dp_solve(dp));
    double ref = 0, ref_back = 0, ref_x[STEPS + 1];
    int32_t ref_u[STEPS + 1];
    size_t needed;
    pt_dp_optimal_cost(&ref, &ref_back, dp);
    pt_dp_trajectory(ref_x, ref_u, NULL, STEPS + 1, &needed, dp);

    pt_dpmodel *m;
    CHECK_OK(pt_dpmodel_new(&m, p, c));
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, NX);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, NS);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.5);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8);
    pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.65);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_TOLERANCE, 0.004);
    for (int route = 0; route <= 1; ++route) {
        CHECK_OK(pt__dpmodel_set_route(m, route));
        CHECK_OK(pt_dpmodel_solve(m));
        double xs[STEPS + 1], ci[STEPS];
        CHECK_OK(pt_dpmodel_series(xs, STEPS + 1, &needed, m, PT_DPM_SERIES_SOC));
        CHECK_OK(pt_dpmodel_series(ci, STEPS, &needed, m, PT_DPM_SERIES_CONTROL_INDEX));
        CHECK(fig(m, PT_DPM_FUEL_G) == ref); /* bit-identical */
        CHECK(fig(m, PT_DPM_BACKWARD_COST) == ref_back);
        CHECK(memcmp(xs, ref_x, sizeof xs) == 0);
        int same_u = 1;
        for (int k = 0; k < STEPS; ++k) same_u &= (int32_t)ci[k] == ref_u[k];
        CHECK(same_u);
    }
    CHECK(ref > 0);
    printf("straight hard leg (180 s): public callback %.12f g, built-in %.12f g (both routes)\n", ref,
           fig(m, PT_DPM_FUEL_G));
    pt_dpmodel_free(m);
    pt_dp_free(dp);
    free(ctl);
    pt_cycle_free(c);
    pt_cycle_free(full);
    pt_powertrain_free(p);
}

/* The final drive after the rings (output_ratio r): with the motor at rest
 * (u = 0, w_s = 0) eq. 18 gives w_c = k/(1 + k) w_ring, w_ring = r v / R, and
 * w_e = i_1 w_c; eq. 19-20 give T_e = T_ring (1 + k)/k / (i_1 eta_gb) with
 * the sprocket torque T = F R shared by the sides and divided by r. */
static void test_output_ratio(void)
{
    pt_powertrain *p = hetv();
    CHECK(p->output_ratio == 4.0);
    const double v = 5.0, k = p->planetary->k, R = p->radius, i1 = p->gearbox->ratio[0];
    double op[PT_OP_CHANNEL_COUNT];
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, v, 0.0, 0.0, 1, 0.0));
    CHECK_REL(op[PT_OP_ENGINE_SPEED], i1 * k / (1.0 + k) * 4.0 * v / R, 1e-12);
    double F = 0;
    CHECK_OK(pt_vehicle_tractive_force(&F, NULL, p->vehicle, v, 0.0, 0.0));
    double te = F * R / 4.0 * (1.0 + k) / k / (i1 * p->gearbox->eta_fwd[0]);
    CHECK_REL(op[PT_OP_ENGINE_TORQUE], te, 1e-9);
    CHECK(op[PT_OP_MODE] == PT_MODE_ENGINE_ONLY);
    pt_powertrain_free(p);
}

int main(void)
{
    test_output_ratio();
    test_controls();
    test_base_infeasible();
    test_turn_demand();
    test_turns_cost_fuel();
    pt_powertrain *p = hetv_no_final_drive();
    scale_electric(p, 3.14);
    test_cycle_modes(p, "motors and battery x 3.14, no final drive");
    test_cycle_modes(hetv(), "paper002_hetv");
    test_same_as_public_callback();
    return pt_test_done("dp_planetary");
}
