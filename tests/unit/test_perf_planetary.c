/* Full-load performance of the planetary (speed-coupled) architecture,
 * paper 002 (lib/powertrain/operating_point.c pg_max_force, lib/analysis/perf.c):
 * - hand calculations on a test vehicle with a flat engine curve and a
 *   power-form motor: the electric force T_peak k rm n ro / r and its
 *   constant-power branch n P / v, the hybrid force bounded by the engine
 *   (T_max i eta_g eta k/(1+k) ro / r, eq. 19-20) or by the motor's reaction
 *   torque (n ro k rm eta T_peak / r), the sides and the speed windows;
 * - the independent check: at the force found the operating point of
 *   pt__powertrain_eval is feasible with the control found, 3 % more is
 *   feasible at no control of a fine grid (both example vehicles);
 * - top speed against a root of an independent full-load force (bisection on
 *   the feasibility of pt__powertrain_eval over a control grid) and a
 *   closed-form root of n P / v = F_road;
 * - the modes (no engine-only mode), the perf context (gear speed limits,
 *   equivalent mass) and the report. */
#include <stdlib.h>

#include <cjson/cJSON.h>

#include "example_docs.h"
#include "pt_test.h"

#include "components/gearbox.h"
#include "components/motor.h"
#include "components/planetary.h"
#include "components/vehicle.h"
#include "powertrain/model.h"

#define G0 9.80665

/* The test vehicle: 10 t, r = 0.3 m; flat engine T_max from 60 to 250 rad/s
 * (min running 60); motor of peak power pm with base speed 300 rad/s and
 * maximum 1000 rad/s; gears 3 / 1.5 / 0.5 (eta 0.95); k = 2.5, eta_pg 0.98,
 * motor ratio 4, output ratio 3, `sides` sides. */
static const double K = 2.5, ETA_PG = 0.98, RM = 4.0, RO = 3.0, R = 0.3, ETA_GB = 0.95, TMAX = 1000.0;
static const double WB = 300.0, WMAX = 1000.0, WE_MIN = 60.0, WE_MAX = 250.0, MASS = 10000.0;
static const double RATIOS[3] = {3.0, 1.5, 0.5};

static pt_powertrain *test_vehicle_m(const char *motor, double f, int sides, const char *targets)
{
    char json[4096];
    snprintf(json, sizeof json,
             "{\"type\": \"powertrain\", \"architecture\": \"planetary\","
             " \"vehicle\": {\"mass_kg\": 10000, \"wheel_radius_m\": 0.3, \"rotating_mass_factor\": 1.1,"
             "  \"drag_coefficient\": 0.8, \"frontal_area_m2\": 5.0, \"air_density_kg_m3\": 1.2,"
             "  \"rolling_resistance_coefficient\": %.17g, \"adhesion_coefficient\": 2.0},"
             " \"engine\": {\"model\": \"willans\", \"speed_rad_s\": [60, 250], \"max_torque_nm\": [1000, 1000],"
             "  \"e00\": 0.42, \"p_mloss0_pa\": 1.2e5, \"cylinders\": 6, \"stroke_m\": 0.12,"
             "  \"displacement_m3\": 0.01, \"fuel_lhv_j_g\": 42800, \"fuel_density_g_l\": 835,"
             "  \"inertia_kg_m2\": 1.0, \"stall_speed_rad_s\": 30, \"min_running_speed_rad_s\": 60},"
             " \"motor\": %s,"
             " \"battery\": {\"builtin\": \"battery_nimh6_insight\", \"modules_in_series\": 40},"
             " \"gearbox\": {\"ratios\": [3, 1.5, 0.5], \"efficiency\": 0.95},"
             " \"planetary\": {\"ring_to_sun_ratio\": 2.5, \"engine\": \"carrier\", \"motor\": \"sun\","
             "  \"output\": \"ring\", \"efficiency\": 0.98},"
             " \"sides\": %d, \"motor_ratio\": 4, \"output_ratio\": 3%s}",
             f, motor, sides, targets);
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "test_vehicle: %s\n", pt_last_error());
    return p;
}

static pt_powertrain *test_vehicle_t(double pm, double f, int sides, const char *targets)
{
    char motor[256];
    snprintf(motor, sizeof motor,
             "{\"rated_power_w\": %.17g, \"peak_power_w\": %.17g, \"base_speed_rad_s\": 300,"
             " \"max_speed_rad_s\": 1000, \"efficiency\": 0.9}",
             pm, pm);
    return test_vehicle_m(motor, f, sides, targets);
}

static pt_powertrain *test_vehicle(double pm, double f, int sides) { return test_vehicle_t(pm, f, sides, ""); }

/* A motor whose generating curve is 0.4 x its motoring curve: 200 N m
 * motoring, 80 N m generating up to 300 rad/s. */
static const char ASYM_MOTOR[] = "{\"speed_rad_s\": [0, 300, 1000], \"max_torque_nm\": [200, 200, 60],"
                                 " \"max_gen_torque_nm\": [-80, -80, -24], \"efficiency\": 0.9}";

static double force(const pt_powertrain *p, pt_drive_mode mode, int32_t gear, double v, int32_t *limit)
{
    double f = -1.0;
    CHECK_OK(pt_powertrain_max_tractive_force(&f, limit, p, mode, gear, v));
    return f;
}

/* Feasibility of the sprocket force f at v in gear index g with control u. */
static bool feasible(const pt_powertrain *p, double v, double f, int g, double u)
{
    pt_op op;
    /* at v = 0 a positive wheel acceleration keeps the point off the brakes */
    pt__powertrain_eval(p, v / p->radius, f * p->radius, v == 0.0 ? 1e-3 : 0.0, g, u, &op);
    return op.v[PT_OP_INFEASIBLE] == PT_OP_FEASIBLE;
}

static void test_modes(void)
{
    pt_powertrain *p = example_powertrain("paper002_hetv.json");
    int32_t a[3] = {-1, -1, -1};
    for (int m = 0; m < 3; ++m) CHECK_OK(pt_powertrain_has_mode(&a[m], p, (pt_drive_mode)m));
    /* electric (carrier locked) and hybrid; no engine-only mode: the ring
     * carries torque only against the motor's reaction (eq. 19) */
    CHECK(a[PT_DRIVE_ELECTRIC] == 1 && a[PT_DRIVE_ENGINE] == 0 && a[PT_DRIVE_HYBRID] == 1);
    double v = -1;
    CHECK_ERR(pt_perf_top_speed(&v, NULL, NULL, p, PT_DRIVE_ENGINE), PT_E_UNSUPPORTED,
              "pt_perf_top_speed: this powertrain has no engine mode");
    CHECK(v == 0.0);
    double f = -1;
    int32_t lim;
    CHECK_ERR(pt_powertrain_max_tractive_force(&f, &lim, p, PT_DRIVE_ENGINE, 1, 1.0), PT_E_UNSUPPORTED,
              "pt_powertrain_max_tractive_force: architecture \"planetary\" has no engine mode");
    pt_powertrain_free(p);
}

/* Electric mode: engine off, carrier locked, w_m = -k rm ro w (eq. 18), the
 * ring torque k rm T_m per side (eq. 19, lossless as eval_planetary). */
static void test_electric_hand(void)
{
    const double pm = 60e3, tpk = pm / WB;
    pt_powertrain *p = test_vehicle(pm, 0.03, 2);
    int32_t lim = -1;
    /* constant torque up to the base speed: |w_m| = k rm ro v / r = 100 v */
    double f0 = 2.0 * RO * K * RM * tpk / R;
    for (int32_t g = 1; g <= 3; ++g) {
        CHECK_REL(force(p, PT_DRIVE_ELECTRIC, g, 0.0, &lim), f0, 1e-12); /* 40 kN, every gear */
        CHECK(lim == PT_OP_FEASIBLE);
        CHECK_REL(force(p, PT_DRIVE_ELECTRIC, g, 2.5, &lim), f0, 1e-12);
    }
    /* constant power above it: F = n P / v (the motors' power at the sprockets) */
    for (double v = 3.5; v < 10.0; v += 1.5) CHECK_REL(force(p, PT_DRIVE_ELECTRIC, 2, v, &lim), 2.0 * pm / v, 1e-12);
    /* the motor's maximum speed at v = w_max r / (k rm ro) = 10 m/s */
    double vmax = WMAX * R / (K * RM * RO);
    CHECK(force(p, PT_DRIVE_ELECTRIC, 1, vmax * (1.0 - 1e-9), &lim) > 0.0 && lim == PT_OP_FEASIBLE);
    CHECK(force(p, PT_DRIVE_ELECTRIC, 1, vmax * (1.0 + 1e-9), &lim) == 0.0 && lim == PT_OP_MOTOR_SPEED_LIMIT);
    /* top speed with little road load: the motor speed limit */
    double top = 0;
    int32_t gear = 0;
    CHECK_OK(pt_perf_top_speed(&top, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(top, vmax, 1e-12);
    CHECK(lim == PT_PERF_LIMIT_MOTOR_SPEED && gear == 1);
    pt_powertrain_free(p);
    /* with f = 0.15 the root of n P / v = m g f + rho Cd A v^2 / 2 lies in the
     * constant-power range: solved here by Newton from the limit */
    p = test_vehicle(pm, 0.15, 2);
    double x = vmax;
    for (int it = 0; it < 50; ++it) {
        double h = 2.0 * pm - x * (MASS * G0 * 0.15 + 0.5 * 1.2 * 0.8 * 5.0 * x * x);
        double dh = -(MASS * G0 * 0.15 + 1.5 * 1.2 * 0.8 * 5.0 * x * x);
        x -= h / dh;
    }
    CHECK(x > WB * R / (K * RM * RO) && x < vmax);
    CHECK_OK(pt_perf_top_speed(&top, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(top, x, 1e-9);
    CHECK(lim == PT_PERF_LIMIT_POWER);
    printf("electric top speed: %.6f m/s (root %.6f)\n", top, x);
    pt_powertrain_free(p);
}

/* Hybrid mode: the engine drives the carriers through the gearbox (eq. 20),
 * the ring torque per side is k/(1+k) of the carrier torque (eq. 19); the
 * engine serves both sides, so its bound on the sprocket force is
 * T_max i eta_g eta_pg k/(1+k) ro / r whatever the number of sides, while
 * each motor holds T_r / (k eta rm). */
static void test_hybrid_hand(void)
{
    int32_t lim = -1;
    for (int sides = 1; sides <= 2; ++sides) {
        /* a strong motor (120 kW, 400 N m: 98 x 400 N per side): the engine bounds */
        pt_powertrain *p = test_vehicle(120e3, 0.03, sides);
        for (int g = 0; g < 2; ++g) {
            double fe = TMAX * RATIOS[g] * ETA_GB * ETA_PG * K / (1.0 + K) * RO / R;
            /* at 5 m/s the window of motor speeds holds |w_m| <= base in gears 1, 2 */
            CHECK_REL(force(p, PT_DRIVE_HYBRID, g + 1, 5.0, &lim), fe, 1e-12);
            CHECK(lim == PT_OP_FEASIBLE);
        }
        pt_powertrain_free(p);
        /* a weak motor (6 kW: 20 N m): its reaction torque bounds, n times per side */
        p = test_vehicle(6e3, 0.03, sides);
        double fm = sides * RO * K * RM * ETA_PG * (6e3 / WB) / R;
        CHECK_REL(force(p, PT_DRIVE_HYBRID, 1, 5.0, &lim), fm, 1e-12);
        pt_powertrain_free(p);
    }
    /* the speeds a gear covers (eq. 18, 20): w_e = i (w_m / rm + k w_r)/(1 + k)
     * in [60, 250] for some |w_m| <= 1000, w_r = ro v / r */
    pt_powertrain *p = test_vehicle(60e3, 0.03, 2);
    for (int g = 0; g < 3; ++g) {
        double i = RATIOS[g];
        double vmax = R / RO * ((1.0 + K) * WE_MAX / i + WMAX / RM) / K;
        double vmin = R / RO * ((1.0 + K) * WE_MIN / i - WMAX / RM) / K;
        CHECK(force(p, PT_DRIVE_HYBRID, g + 1, vmax * (1.0 - 1e-6), &lim) > 0.0);
        CHECK(force(p, PT_DRIVE_HYBRID, g + 1, vmax * (1.0 + 1e-6), &lim) == 0.0);
        CHECK(lim == PT_OP_ENGINE_SPEED_LIMIT);
        if (vmin > 0.0) { /* only the 0.5 gear: vmin = 6.8 m/s */
            CHECK(g == 2);
            CHECK_REL(vmin, 6.8, 1e-12);
            CHECK(force(p, PT_DRIVE_HYBRID, g + 1, vmin * (1.0 - 1e-6), &lim) == 0.0);
            CHECK(lim == PT_OP_ENGINE_SPEED_LIMIT);
            CHECK(force(p, PT_DRIVE_HYBRID, g + 1, vmin * (1.0 + 1e-6), &lim) > 0.0);
        } else {
            CHECK(g < 2 && force(p, PT_DRIVE_HYBRID, g + 1, 0.0, &lim) > 0.0); /* launch in gears 1, 2 */
        }
    }
    /* the perf context: the equivalent mass is the vehicle's (no component
     * inertias in the planetary model), the gear limits as above */
    double meq = 0;
    CHECK_OK(pt_perf_equivalent_mass(&meq, p, PT_DRIVE_HYBRID, 2));
    CHECK_REL(meq, MASS * 1.1, 1e-12);
    size_t needed = 0;
    CHECK(pt_perf_report_json(NULL, 0, &needed, NULL, p, PT_DRIVE_HYBRID, 0) == PT_E_BUFFER_TOO_SMALL);
    char *buf = malloc(needed);
    CHECK_OK(pt_perf_report_json(buf, needed, &needed, NULL, p, PT_DRIVE_HYBRID, 0));
    cJSON *doc = cJSON_Parse(buf);
    CHECK(doc != NULL);
    const cJSON *arch = cJSON_GetObjectItemCaseSensitive(doc, "architecture");
    CHECK(cJSON_IsString(arch) && strcmp(arch->valuestring, "planetary") == 0);
    const cJSON *mode = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(doc, "modes"), 0);
    const cJSON *gl = cJSON_GetObjectItemCaseSensitive(mode, "gear_speed_limit_kmh");
    CHECK(cJSON_GetArraySize(gl) == 3);
    for (int g = 0; g < 3; ++g)
        CHECK_REL(cJSON_GetArrayItem(gl, g)->valuedouble,
                  3.6 * R / RO * ((1.0 + K) * WE_MAX / RATIOS[g] + WMAX / RM) / K, 1e-12);
    cJSON_Delete(doc);
    free(buf);
    /* maximum grade with the engine bound (constant force fe in gear 1 over
     * the speeds where the motor can sit within its base speed): the steady
     * balance fe = m g (f cos a + sin a) + drag(v); at low v the drag is
     * small, the maximum is at the lowest such speed */
    double grade = 0, angle = 0, gv = -1;
    int32_t gg = 0;
    CHECK_OK(pt_perf_max_grade(&grade, &angle, &gv, &gg, &lim, p, PT_DRIVE_HYBRID, PT_PERF_IGNORE_ADHESION));
    double fe = TMAX * RATIOS[0] * ETA_GB * ETA_PG * K / (1.0 + K) * RO / R;
    double W = MASS * G0, drag = 0.5 * 1.2 * 0.8 * 5.0 * gv * gv;
    double D = (fe - drag) / W, fr = 0.03, a_exp = asin(D / sqrt(1.0 + fr * fr)) - atan(fr);
    CHECK(gg == 1 && lim == PT_PERF_LIMIT_POWER);
    CHECK_NEAR(angle, a_exp, 1e-9);
    printf("hybrid maximum grade %.4f (%.3f deg) at %.3f m/s, gear %d\n", grade, angle * 180.0 / 3.14159265358979,
           gv, (int)gg);
    pt_powertrain_free(p);
}

/* At the force found the operating point is feasible with the control
 * found; 3 % more is feasible at no control of a fine grid. */
static void check_feasibility(const pt_powertrain *p, const char *what)
{
    int ng = pt__powertrain_gears(p), points = 0, zero = 0;
    for (int m = 0; m < 3; m += 2) {
        pt_drive_mode mode = (pt_drive_mode)m;
        for (int g = 0; g < ng; ++g) {
            double vmax;
            int32_t why;
            pt__powertrain_speed_range(p, mode, g, &vmax, &why);
            for (int j = 0; j <= 24; ++j) {
                double v = vmax * 1.1 * j / 24.0, u = 0.0;
                int32_t lim;
                double f = pt__powertrain_max_force_u(p, mode, g, v, &lim, &u);
                CHECK(isfinite(f) && f >= 0.0);
                if (f > 0.0) {
                    CHECK(feasible(p, v, f, g, u));
                    CHECK(mode == PT_DRIVE_ELECTRIC ? u == -2.0 : (u >= -1.0 && u <= 1.0));
                    ++points;
                } else {
                    ++zero;
                    CHECK(lim != PT_OP_FEASIBLE);
                }
                /* independent: 3 % more (or 1 N where there is none) at no control */
                double more = f > 0.0 ? 1.03 * f : 1.0;
                if (mode == PT_DRIVE_ELECTRIC) {
                    CHECK(!feasible(p, v, more, g, -2.0));
                } else {
                    /* the hybrid mode is engine on, u in [-1, 1] (the carrier
                     * lock is the electric mode's own control) */
                    bool any = false;
                    for (int q = 0; q <= 4000 && !any; ++q) any = feasible(p, v, more, g, -1.0 + q / 2000.0);
                    CHECK(!any);
                    if (any) fprintf(stderr, "%s: gear %d, %.3f m/s, F %.1f N: 3 %% more feasible\n", what, g + 1, v, f);
                }
            }
        }
    }
    printf("%s: %d points feasible at the force found, %d without force\n", what, points, zero);
}

static void test_feasibility(void)
{
    const char *files[2] = {"paper002_hetv.json", "paper002_hetv_no_final_drive.json"};
    for (int k = 0; k < 2; ++k) {
        pt_powertrain *p = example_powertrain(files[k]);
        check_feasibility(p, files[k]);
        pt_powertrain_free(p);
    }
    pt_powertrain *p = test_vehicle(60e3, 0.03, 2);
    check_feasibility(p, "test vehicle");
    pt_powertrain_free(p);
    p = test_vehicle(6e3, 0.03, 1);
    check_feasibility(p, "test vehicle, weak motor, one side");
    pt_powertrain_free(p);
    p = test_vehicle_m(ASYM_MOTOR, 0.03, 2, "");
    check_feasibility(p, "test vehicle, asymmetric motor");
    pt_powertrain_free(p);
}

/* The motor's quadrant: with the carrier locked the sun turns backwards
 * (w_m < 0) under a negative torque, i.e. motoring: the motoring curve
 * (200 N m) bounds, not the generating one (80 N m). In the hybrid mode at
 * 5 m/s in gear 1 the best motor speeds include backward ones (motoring, the
 * weak motor's full 200 N m: n ro k rm eta 200 / r) rather than forward ones
 * (generating, 80 N m). */
static void test_motor_quadrant(void)
{
    pt_powertrain *p = test_vehicle_m(ASYM_MOTOR, 0.03, 2, "");
    int32_t lim;
    CHECK_REL(force(p, PT_DRIVE_ELECTRIC, 1, 1.0, &lim), 2.0 * RO * K * RM * 200.0 / R, 1e-12);
    double fe = TMAX * RATIOS[0] * ETA_GB * ETA_PG * K / (1.0 + K) * RO / R; /* 19.95 kN */
    double fm = 2.0 * RO * K * RM * ETA_PG * 200.0 / R;                          /* 39.2 kN */
    double u = 0.0;
    double f = pt__powertrain_max_force_u(p, PT_DRIVE_HYBRID, 0, 5.0, &lim, &u);
    CHECK_REL(f, fe < fm ? fe : fm, 1e-12);
    /* with 80 N m generating the forward motor speeds would give only
     * 2 ro k rm eta 80 / r = 15.7 kN < fe: the optimum turns the motor backwards */
    CHECK(u < 0.0);
    pt_powertrain_free(p);
}

/* Independent full-load force at v: the largest sprocket force pt__powertrain_eval
 * finds feasible, bisected per control of a grid (engine on), best gear. */
static double indep_force(const pt_powertrain *p, double v)
{
    double best = 0.0;
    for (int g = 0; g < pt__powertrain_gears(p); ++g)
        for (int q = 0; q <= 400; ++q) {
            double u = -1.0 + q / 200.0;
            if (!feasible(p, v, 1.0, g, u)) continue;
            double lo = 1.0, hi = 1e6;
            for (int it = 0; it < 50; ++it) {
                double mid = 0.5 * (lo + hi);
                if (feasible(p, v, mid, g, u)) lo = mid;
                else hi = mid;
            }
            if (lo > best) best = lo;
        }
    return best;
}

/* Level road load of paper 002's tracked body on hard terrain:
 * f m g + rho Cd A v^2 / 2 (paper 002 eq. 2). */
static double hetv_road(double v) { return 0.07 * 13850 * G0 + 0.5 * 1.2258 * 1.1 * 5.5 * v * v; }

static void test_top_speed_independent(void)
{
    pt_powertrain *p = example_powertrain("paper002_hetv.json");
    double w, t, dw, v0 = 15.0;
    pt__powertrain_wheel(p, v0, 0.0, 0.0, &w, &t, &dw);
    CHECK_REL(t / p->radius, hetv_road(v0), 1e-12);
    double top = 0;
    int32_t gear = 0, lim = 0;
    CHECK_OK(pt_perf_top_speed(&top, &gear, &lim, p, PT_DRIVE_HYBRID));
    /* the independent root: bracket, then bisection on indep_force - road */
    double lo = 0.9 * top, hi = 1.05 * top;
    CHECK(indep_force(p, lo) > hetv_road(lo) && indep_force(p, hi) < hetv_road(hi));
    for (int it = 0; it < 24; ++it) {
        double mid = 0.5 * (lo + hi);
        if (indep_force(p, mid) >= hetv_road(mid)) lo = mid;
        else hi = mid;
    }
    /* the grid force cannot exceed the maximum: its root is at most the top
     * speed (to the bisection's 1e-7), and within the grid's resolution below */
    CHECK(lo <= top * (1.0 + 1e-6));
    CHECK_REL(lo, top, 2e-3);
    CHECK(lim == PT_PERF_LIMIT_POWER);
    printf("paper002_hetv hybrid top speed %.4f km/h (gear %d), independent root %.4f km/h\n", top * 3.6,
           (int)gear, lo * 3.6);
    pt_powertrain_free(p);
}

/* Targets: checked in the hybrid mode; paper 000's matching does not apply. */
static void test_targets(void)
{
    pt_powertrain *p = test_vehicle_t(60e3, 0.03, 2, ", \"targets\": {\"top_speed_kmh\": 70, \"max_grade_pct\": 10,"
                                                     " \"grade_speed_kmh\": 10, \"accel_0_100_s\": 60,"
                                                     " \"accel_to_kmh\": 40}");
    double m[PT_MATCH_COUNT];
    CHECK_ERR(pt_perf_match(m, PT_MATCH_COUNT, p), PT_E_UNSUPPORTED,
              "pt_perf_match: component matching (paper 000) does not apply to the planetary architecture");
    size_t needed = 0;
    int32_t fails = -1;
    CHECK(pt_perf_report_json(NULL, 0, &needed, &fails, p, -1, 0) == PT_E_BUFFER_TOO_SMALL);
    char *buf = malloc(needed);
    CHECK_OK(pt_perf_report_json(buf, needed, &needed, &fails, p, -1, 0));
    cJSON *doc = cJSON_Parse(buf);
    CHECK(doc && !cJSON_GetObjectItemCaseSensitive(doc, "matching"));
    const cJSON *t = cJSON_GetObjectItemCaseSensitive(doc, "targets");
    CHECK(t && strcmp(cJSON_GetObjectItemCaseSensitive(t, "mode")->valuestring, "hybrid") == 0);
    /* the report's hybrid top speed is pt_perf_top_speed's, and its check
     * against 70 km/h follows from it */
    const cJSON *hyb = cJSON_GetArrayItem(cJSON_GetObjectItemCaseSensitive(doc, "modes"), 1);
    double top = cJSON_GetObjectItemCaseSensitive(hyb, "top_speed_kmh")->valuedouble, top_ms = 0;
    int32_t top_gear = 0, top_lim = 0;
    CHECK_OK(pt_perf_top_speed(&top_ms, &top_gear, &top_lim, p, PT_DRIVE_HYBRID));
    CHECK_REL(top, top_ms * 3.6, 1e-9);
    const cJSON *checks = cJSON_GetObjectItemCaseSensitive(doc, "checks");
    const cJSON *c0 = cJSON_GetArrayItem(checks, 0);
    CHECK(strcmp(cJSON_GetObjectItemCaseSensitive(c0, "condition")->valuestring, "hybrid: top speed") == 0);
    CHECK(cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(c0, "ok")) == (top >= 70.0));
    /* three checks (top speed, grade, acceleration); fails counts those not met */
    CHECK(cJSON_GetArraySize(checks) == 3);
    int32_t not_met = 0;
    for (const cJSON *c = checks ? checks->child : NULL; c; c = c->next)
        not_met += !cJSON_IsTrue(cJSON_GetObjectItemCaseSensitive(c, "ok"));
    CHECK(fails == not_met);
    cJSON_Delete(doc);
    free(buf);
    pt_powertrain_free(p);
}

int main(void)
{
    test_targets();
    test_modes();
    test_electric_hand();
    test_hybrid_hand();
    test_feasibility();
    test_motor_quadrant();
    test_top_speed_independent();
    return pt_test_done("perf_planetary");
}
