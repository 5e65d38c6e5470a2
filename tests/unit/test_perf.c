/* Performance analyses (lib/analysis/perf.c, perf_match.c): closed-form
 * cases, limit attribution, gear choice, curves, matching, targets. */
#include <stdlib.h>

#include "pt_test.h"

#define PI 3.14159265358979323846

static pt_powertrain *build(const char *json)
{
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "build: %s\n", pt_last_error());
    return p;
}

/* A BEV of one gear (ratio 1 x final 5, efficiency eta) on a vehicle of
 * 1500 kg, r = 0.3 m, delta = 1, all wheels driven with adhesion phi. */
static pt_powertrain *bev(double cd, double f, double eta, double p_w, double base, double wmax, double phi)
{
    char json[2048];
    snprintf(json, sizeof json,
             "{\"type\": \"powertrain\", \"architecture\": \"bev\","
             " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.3, \"rotating_mass_factor\": 1.0,"
             "  \"drag_coefficient\": %.17g, \"frontal_area_m2\": 2.0, \"air_density_kg_m3\": 1.2,"
             "  \"rolling_resistance_coefficient\": %.17g, \"adhesion_coefficient\": %.17g},"
             " \"motor\": {\"rated_power_w\": %.17g, \"peak_power_w\": %.17g, \"base_speed_rad_s\": %.17g,"
             "  \"max_speed_rad_s\": %.17g, \"efficiency\": 0.9},"
             " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
             " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 5.0, \"efficiency\": %.17g}}",
             cd, f, phi, p_w, p_w, base, wmax, eta);
    return build(json);
}

static double g_weight(void) { return 1500.0 * 9.80665; }

static void test_constant_force(void)
{
    /* constant torque 200 N m up to 1000 rad/s: F = 200 * 5 / 0.3; no road load */
    pt_powertrain *p = bev(0.0, 0.0, 1.0, 200000.0, 1000.0, 1100.0, 2.0);
    CHECK(p != NULL);
    double F = 200.0 * 5.0 / 0.3, v1 = 100.0 / 3.6, t, x;
    size_t n = 7;
    CHECK_OK(pt_perf_accel_time(&t, &x, NULL, 0, &n, p, PT_DRIVE_ELECTRIC, 0.0, v1, 0.0, 0));
    CHECK_REL(t, 1500.0 * v1 / F, 1e-12);             /* t = m dv / F */
    CHECK_REL(x, 1500.0 * v1 * v1 / (2.0 * F), 1e-12); /* x = m v^2 / (2F) */
    CHECK(n == 0);
    /* from a rolling start */
    CHECK_OK(pt_perf_accel_time(&t, NULL, NULL, 0, NULL, p, PT_DRIVE_ELECTRIC, 10.0, 20.0, 0.0, 0));
    CHECK_REL(t, 1500.0 * 10.0 / F, 1e-12);
    /* acceleration curve: a = F/m flat */
    double sp[11], val[11];
    CHECK_OK(pt_perf_curve(sp, val, 11, &n, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ACCELERATION, 1, 11, 0));
    CHECK(n == 11);
    CHECK_REL(val[3], F / 1500.0, 1e-12);
    CHECK_NEAR(sp[10], 1100.0 / 5.0 * 0.3, 1e-9); /* up to the motor's speed limit */
    pt_powertrain_free(p);
}

static void test_drag_atanh(void)
{
    /* F - k v^2 with k = 0.5 rho Cd A = 1.2 (constant torque up to 60 m/s): t = m/sqrt(F k) atanh(v sqrt(k/F)),
     * x = -m/(2k) ln(1 - k v^2/F) */
    pt_powertrain *p = bev(1.0, 0.0, 1.0, 200000.0, 1000.0, 1100.0, 2.0);
    double F = 200.0 * 5.0 / 0.3, k = 0.5 * 1.2 * 1.0 * 2.0, m = 1500.0, v1 = 25.0, t, x;
    CHECK_OK(pt_perf_accel_time(&t, &x, NULL, 0, NULL, p, PT_DRIVE_ELECTRIC, 0.0, v1, 0.0, 0));
    CHECK_REL(t, m / sqrt(F * k) * atanh(v1 * sqrt(k / F)), 1e-9);
    CHECK_REL(x, -m / (2.0 * k) * log(1.0 - k * v1 * v1 / F), 1e-9);
    /* top speed: F = k v^2 = 52.7 m/s (force-limited, below the speed limit 66 m/s) */
    double v;
    int32_t gear, lim;
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(v, sqrt(F / k), 1e-12);
    CHECK(gear == 1 && lim == PT_PERF_LIMIT_POWER);
    /* beyond the top speed: refused with the speed reached */
    CHECK_ERR(pt_perf_accel_time(&t, NULL, NULL, 0, NULL, p, PT_DRIVE_ELECTRIC, 0.0, 60.0, 0.0, 0), PT_E_INFEASIBLE,
              "pt_perf_accel_time: no acceleration beyond 189.74 km/h in electric mode (cannot reach 216 km/h)");
    pt_powertrain_free(p);
}

/* The power-balance cubic eta P = v (W f + k v^2), Cardano's real root. */
static double cubic_root(double etaP, double Wf, double k)
{
    double pp = Wf / k, q = -etaP / k; /* v^3 + pp v + q = 0 */
    double d = sqrt(q * q / 4.0 + pp * pp * pp / 27.0);
    return cbrt(-q / 2.0 + d) + cbrt(-q / 2.0 - d);
}

static void test_top_speed_cubic(void)
{
    /* constant power 80 kW above 50 rad/s (the top speed is far above it) */
    pt_powertrain *p = bev(0.3, 0.015, 0.95, 80000.0, 50.0, 5000.0, 0.8);
    double v, k = 0.5 * 1.2 * 0.3 * 2.0;
    int32_t gear, lim;
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(v, cubic_root(0.95 * 80000.0, g_weight() * 0.015, k), 1e-11);
    CHECK(lim == PT_PERF_LIMIT_POWER);
    pt_powertrain_free(p);
    /* the same motor held to 600 rad/s: the speed limit binds, at 600/5*0.3 m/s */
    p = bev(0.3, 0.015, 0.95, 80000.0, 50.0, 600.0, 0.8);
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(v, 600.0 / 5.0 * 0.3, 1e-14);
    CHECK(lim == PT_PERF_LIMIT_MOTOR_SPEED);
    pt_powertrain_free(p);
}

static void test_grade_exact(void)
{
    /* constant force F at v = 0 (no drag there): D = F / W; f = 0.015 */
    pt_powertrain *p = bev(0.3, 0.015, 1.0, 200000.0, 1000.0, 1100.0, 2.0);
    double W = g_weight(), F = 200.0 * 5.0 / 0.3, D = F / W, f = 0.015;
    double gr, ang, v;
    int32_t gear, lim;
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, 0));
    double exact = asin(D / sqrt(1.0 + f * f)) - atan(f);
    CHECK_NEAR(ang, exact, 1e-14);
    CHECK_NEAR(f * cos(ang) + sin(ang), D, 1e-14); /* the balance itself */
    CHECK(lim == PT_PERF_LIMIT_POWER && gear == 1);
    /* paper 000's closed form tan a = D - f sets cos a = 1 and sin a = tan a:
     * with D = 0.22660 it gives 21.16 %, the exact balance 21.69 % */
    double paper = D - f;
    CHECK_NEAR(100.0 * paper, 21.160, 5e-3);
    CHECK_NEAR(100.0 * gr, 21.687, 5e-3);
    CHECK_NEAR(gr, tan(exact), 1e-13);
    /* at speed, with drag: D = (F - k v^2)/W */
    double k = 0.36, vs = 20.0;
    CHECK_OK(pt_perf_grade_at(&gr, &ang, NULL, &lim, p, PT_DRIVE_ELECTRIC, vs, 1, 0));
    double D2 = (F - k * vs * vs) / W;
    CHECK_NEAR(ang, asin(D2 / sqrt(1.0 + f * f)) - atan(f), 1e-14);
    /* maximum grade at standstill (drag grows with speed) */
    CHECK_OK(pt_perf_max_grade(&gr, &ang, &v, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0));
    CHECK_NEAR(ang, exact, 1e-12);
    CHECK_NEAR(v, 0.0, 1e-6);
    pt_powertrain_free(p);
}

static void test_grade_adhesion(void)
{
    /* 12 kN of torque-limited force: D = 0.82 > phi = 0.5 on all wheels:
     * phi W cos a = W (f cos a + sin a) at v = 0, so tan a = phi - f exactly */
    pt_powertrain *p = bev(0.3, 0.015, 1.0, 720000.0, 1000.0, 1100.0, 0.5);
    double gr, ang;
    int32_t gear, lim;
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, 0));
    CHECK_NEAR(gr, 0.5 - 0.015, 1e-12);
    CHECK(lim == PT_PERF_LIMIT_ADHESION);
    /* ignoring adhesion: the exact form with D = 0.82 */
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, PT_PERF_IGNORE_ADHESION));
    double D = 720.0 * 5.0 / 0.3 / g_weight();
    CHECK_NEAR(ang, asin(D / sqrt(1.0 + 0.015 * 0.015)) - atan(0.015), 1e-14);
    CHECK(lim == PT_PERF_LIMIT_POWER);
    pt_powertrain_free(p);
    /* a force above any grade's need (D >= sqrt(1 + f^2)): adhesion bounds it,
     * or, when ignored, nothing: grade 0, angle 90 deg, limit NONE (never inf/NaN) */
    p = bev(0.3, 0.015, 1.0, 2000000.0, 1000.0, 1100.0, 0.8); /* 2000 N m: D = 0.45e4/... */
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, 0));
    CHECK_NEAR(gr, 0.8 - 0.015, 1e-12);
    CHECK(lim == PT_PERF_LIMIT_ADHESION);
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, PT_PERF_IGNORE_ADHESION));
    CHECK(lim == PT_PERF_LIMIT_NONE);
    CHECK(gr == 0.0);
    CHECK_NEAR(ang, PI / 2.0, 1e-15);
    /* adhesion-bound at speed, with drag: phi W cos a = W f cos a + W sin a + k v^2 */
    double W = g_weight(), k = 0.36, vs = 30.0;
    CHECK_OK(pt_perf_grade_at(&gr, &ang, &gear, &lim, p, PT_DRIVE_ELECTRIC, vs, 0, 0));
    CHECK(lim == PT_PERF_LIMIT_ADHESION);
    CHECK_NEAR(0.8 * W * cos(ang), W * 0.015 * cos(ang) + W * sin(ang) + k * vs * vs, 1e-9 * W);
    double ang0;
    CHECK_OK(pt_perf_grade_at(&gr, &ang0, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0.0, 0, 0));
    CHECK(ang < ang0);
    /* the acceleration is bounded by adhesion too: (phi W - W f)/m at v = 0 */
    double sp[3], a[3];
    CHECK_OK(pt_perf_curve(sp, a, 3, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ACCELERATION, 1, 3, 0));
    CHECK_NEAR(a[0], (0.8 - 0.015) * 9.80665, 1e-9);
    pt_powertrain_free(p);
}

static const char *paper_ev =
    "{\"type\": \"powertrain\", \"architecture\": \"bev\","
    " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.1,"
    "  \"drag_coefficient\": 0.30, \"frontal_area_m2\": 2.2, \"air_density_kg_m3\": 1.2258,"
    "  \"rolling_resistance_coefficient\": 0.015, \"adhesion_coefficient\": 0.8, \"driven_axle\": \"front\","
    "  \"driven_axle_load_fraction\": 0.6},"
    " \"motor\": {\"rated_power_w\": 70000, \"peak_power_w\": 120000, \"base_speed_rad_s\": 314.1592653589793,"
    "  \"max_speed_rad_s\": 837.7580409572781, \"efficiency\": 0.9},"
    " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
    " \"gearbox\": {\"builtin\": \"gearbox_2speed_paper000\", \"efficiency\": 0.92}";

static pt_powertrain *paper(const char *extra)
{
    char json[4096];
    snprintf(json, sizeof json, "%s%s}", paper_ev, extra);
    return build(json);
}

static void test_paper_ev(void)
{
    pt_powertrain *p = paper("");
    double v, gr, ang, t, shifts[4];
    int32_t gear, lim;
    size_t n = 0;
    /* 8000 rpm in 2nd gear: 0.377 * 8000 * 0.32 / (4.1 * 1.8) km/h */
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK_REL(v, 837.7580409572781 / (4.1 * 1.8) * 0.32, 1e-12);
    CHECK(gear == 2 && lim == PT_PERF_LIMIT_MOTOR_SPEED);
    /* first gear: D near 1 (382 N m x 14.35 x 0.92 / 0.32 / (m g)), far above
     * the 0.6 x 0.8 adhesion share: tan a = 0.48 - 0.015 */
    double D;
    double sp[2], dv[2];
    CHECK_OK(pt_perf_curve(sp, dv, 2, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_DYNAMIC_FACTOR, 1, 2, 0));
    D = 120000.0 / 314.1592653589793 * 4.1 * 3.5 * 0.92 / 0.32 / (1500.0 * 9.80665);
    CHECK_REL(dv[0], D, 1e-12);
    CHECK(D > 1.0);
    CHECK_OK(pt_perf_max_grade(&gr, &ang, &v, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0));
    CHECK_NEAR(gr, 0.48 - 0.015, 1e-12);
    CHECK(lim == PT_PERF_LIMIT_ADHESION && gear == 1);
    /* 0-100: one shift, at the motor's 8000 rpm in 1st gear (both gears give
     * the same constant-power force above 49 km/h, the lower gear is kept) */
    CHECK_OK(pt_perf_accel_time(&t, NULL, shifts, 4, &n, p, PT_DRIVE_ELECTRIC, 0.0, 100.0 / 3.6, 0.0, 0));
    CHECK(n == 1);
    CHECK_REL(shifts[0], 837.7580409572781 / (4.1 * 3.5) * 0.32, 1e-9);
    CHECK(t > 5.0 && t < 12.0);
    /* a shift time adds at least itself and never less */
    double t2;
    CHECK_OK(pt_perf_accel_time(&t2, NULL, NULL, 0, &n, p, PT_DRIVE_ELECTRIC, 0.0, 100.0 / 3.6, 0.5, 0));
    CHECK(t2 > t + 0.5 && t2 < t + 0.6);
    CHECK_ERR(pt_perf_accel_time(&t2, NULL, shifts, 0, &n, p, PT_DRIVE_ELECTRIC, 0.0, 100.0 / 3.6, 0.0, 0),
              PT_E_BUFFER_TOO_SMALL, "pt_perf_accel_time: 1 shift speeds, room for 0");
    CHECK_NEAR(t2, t, 1e-12);
    /* equivalent mass: delta m in every gear */
    double meq;
    CHECK_OK(pt_perf_equivalent_mass(&meq, p, PT_DRIVE_ELECTRIC, 2));
    CHECK_NEAR(meq, 1650.0, 1e-9);
    pt_powertrain_free(p);
}

static void test_monotone_curves(void)
{
    pt_powertrain *p = paper("");
    enum { N = 200 };
    double sp[N], y[N];
    /* road load increases, tractive force per gear does not */
    CHECK_OK(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ROAD_LOAD, 0, N, 0));
    int bad = 0;
    for (int k = 1; k < N; ++k) bad += !(y[k] > y[k - 1]) || !(sp[k] > sp[k - 1]);
    CHECK(bad == 0);
    for (int g = 0; g <= 2; ++g) {
        CHECK_OK(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_TRACTIVE_FORCE, g, N, 0));
        bad = 0;
        for (int k = 1; k < N; ++k) bad += y[k] > y[k - 1] * (1.0 + 1e-12);
        CHECK(bad == 0);
        CHECK_OK(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_GRADE_ANGLE, g, N, 0));
        bad = 0;
        for (int k = 1; k < N; ++k) bad += y[k] > y[k - 1] + 1e-9;
        CHECK(bad == 0);
        CHECK_OK(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ACCELERATION, g, N, 0));
        bad = 0;
        for (int k = 1; k < N; ++k) bad += y[k] > y[k - 1] + 1e-9;
        CHECK(bad == 0);
    }
    /* best-gear envelope at least each gear */
    double y1[N], y0[N];
    CHECK_OK(pt_perf_curve(sp, y0, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_DYNAMIC_FACTOR, 0, N, 0));
    CHECK_OK(pt_perf_curve(sp, y1, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_DYNAMIC_FACTOR, 2, N, 0));
    CHECK(y0[N / 2] >= y1[N / 2] - 1e-15);
    size_t needed = 0;
    CHECK_ERR(pt_perf_curve(sp, y, 5, &needed, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ROAD_LOAD, 0, 10, 0),
              PT_E_BUFFER_TOO_SMALL, "pt_perf_curve: 10 points, room for 5");
    CHECK(needed == 10);
    CHECK_ERR(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ROAD_LOAD, 3, 10, 0), PT_E_RANGE,
              "pt_perf_curve: gear 3 outside [0, 2] (0: best gear)");
    CHECK_ERR(pt_perf_curve(sp, y, N, NULL, p, PT_DRIVE_ELECTRIC, PT_PERF_CURVE_ROAD_LOAD, 0, 1, 0), PT_E_RANGE,
              "pt_perf_curve: points must be in [2, 100000], got 1");
    pt_powertrain_free(p);
}

static void test_gear_choice_and_inertia(void)
{
    /* conventional, 5 gears, inertias instead of delta: m_eq per gear
     * = m + J_w/r^2 + (J_gb + J_e) i^2 / r^2 */
    const char *json =
        "{\"type\": \"powertrain\", \"architecture\": \"conventional\","
        " \"vehicle\": {\"mass_kg\": 1200, \"wheel_radius_m\": 0.3, \"wheel_inertia_kg_m2\": 3.0,"
        "  \"drag_coefficient\": 0.32, \"frontal_area_m2\": 2.1, \"rolling_resistance_coefficient\": 0.012},"
        " \"engine\": {\"builtin\": \"engine_si41_geo_1l\", \"inertia_kg_m2\": 0.1},"
        " \"gearbox\": {\"ratios\": [3.5, 2.0, 1.3, 1.0, 0.8], \"final_drive_ratio\": 4.0, \"efficiency\": 0.95,"
        "  \"inertia_kg_m2\": 0.02}}";
    pt_powertrain *p = build(json);
    CHECK(p != NULL);
    double meq;
    CHECK_OK(pt_perf_equivalent_mass(&meq, p, PT_DRIVE_ENGINE, 1));
    double i = 3.5 * 4.0;
    CHECK_REL(meq, 1200.0 + 3.0 / 0.09 + (0.02 + 0.1) * i * i / 0.09, 1e-13);
    CHECK_ERR(pt_perf_equivalent_mass(&meq, p, PT_DRIVE_ENGINE, 6), PT_E_RANGE,
              "pt_perf_equivalent_mass: gear 6 outside [1, 5]");
    /* with a clutch, its inertia turns with the gearbox input too (one list
     * of what turns there, pt__powertrain_input_inertia, shared with the
     * forward simulation) */
    {
        char with_clutch[2048];
        snprintf(with_clutch, sizeof with_clutch, "%.*s, \"clutch\": {\"torque_capacity_nm\": 300, \"inertia_kg_m2\": 0.05}}",
                 (int)(strlen(json) - 1), json);
        pt_powertrain *pc = build(with_clutch);
        CHECK(pc != NULL);
        double meq_c = 0.0;
        CHECK_OK(pt_perf_equivalent_mass(&meq_c, pc, PT_DRIVE_ENGINE, 1));
        CHECK_REL(meq_c, 1200.0 + 3.0 / 0.09 + (0.02 + 0.05 + 0.1) * i * i / 0.09, 1e-13);
        pt_powertrain_free(pc);
    }
    CHECK_ERR(pt_perf_top_speed(&meq, NULL, NULL, p, PT_DRIVE_ELECTRIC), PT_E_UNSUPPORTED,
              "pt_perf_top_speed: this powertrain has no electric mode");
    /* the grade is steepest in 1st gear, the top speed in a high gear */
    double v, gr, ang;
    int32_t gear, lim;
    CHECK_OK(pt_perf_max_grade(&gr, &ang, &v, &gear, &lim, p, PT_DRIVE_ENGINE, 0));
    CHECK(gear == 1);
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ENGINE));
    CHECK(gear >= 4);
    /* the top speed is a root of F(v) = F_road(v) in that gear */
    double F;
    int32_t l2;
    CHECK_OK(pt_powertrain_max_tractive_force(&F, &l2, p, PT_DRIVE_ENGINE, gear, v));
    double k = 0.5 * 1.2041 * 0.32 * 2.1, road = 1200.0 * 9.80665 * 0.012 + k * v * v;
    if (lim == PT_PERF_LIMIT_POWER) CHECK_NEAR(F, road, 1e-6 * road);
    else CHECK(lim == PT_PERF_LIMIT_ENGINE_SPEED && F >= road);
    /* acceleration through the gears: shift speeds increase */
    double t, shifts[8];
    size_t n = 0;
    CHECK_OK(pt_perf_accel_time(&t, NULL, shifts, 8, &n, p, PT_DRIVE_ENGINE, 0.0, 100.0 / 3.6, 0.0, 0));
    CHECK(n >= 2);
    for (size_t q = 1; q < n; ++q) CHECK(shifts[q] > shifts[q - 1]);
    pt_powertrain_free(p);
}

static void test_matching(void)
{
    pt_powertrain *p = paper(", \"targets\": {\"top_speed_kmh\": 130, \"max_grade_pct\": 30, \"grade_speed_kmh\": 20,"
                             " \"accel_0_100_s\": 10}");
    double m[PT_MATCH_COUNT];
    CHECK_OK(pt_perf_match(m, PT_MATCH_COUNT, p));
    double W = 1500.0 * 9.80665, k = 0.5 * 1.2258 * 0.3 * 2.2, um = 130.0 / 3.6, up = 20.0 / 3.6;
    double a = atan(0.3), eta = 0.92, T = 120000.0 / 314.1592653589793;
    /* P1 = u_max (m g f + C_D A u^2/21.15) / eta_t, in SI */
    CHECK_REL(m[PT_MATCH_P1_W], um * (W * 0.015 + k * um * um) / eta, 1e-12);
    CHECK_REL(m[PT_MATCH_P2_W], up * (W * 0.015 * cos(a) + W * sin(a) + k * up * up) / eta, 1e-12);
    CHECK_REL(m[PT_MATCH_P3_W], 100.0 / 3.6 * (W * 0.015 + k * pow(100.0 / 3.6, 2) + 1650.0 * 100.0 / 36.0) / eta, 1e-12);
    CHECK_REL(m[PT_MATCH_MAX_TORQUE_NEED_NM], 0.32 * (W * 0.015 * cos(a) + W * sin(a)) / (eta * 4.1 * 3.5), 1e-12);
    CHECK_REL(m[PT_MATCH_I1_MAX], 0.32 * 0.8 * 0.6 * W / (eta * T * 4.1), 1e-12);
    CHECK_REL(m[PT_MATCH_I2_MAX], 837.7580409572781 * 0.32 / (um * 4.1), 1e-12);
    CHECK_REL(m[PT_MATCH_SPEED_RATIO], 8.0 / 3.0, 1e-12);
    /* the check: Table 1's i1 = 3.5 slips (i1 > adhesion bound 1.57) and the peak power is below paper
     * 000's P3 estimate, yet the simulated figures meet every target (top speed 130.8 km/h, 46 % at
     * 20 km/h, 0-100 km/h in 8.1 s): the simulation is the verdict, the two estimates are hints */
    char buf[8192];
    size_t needed;
    int32_t failures = -1;
    CHECK_OK(pt_perf_check_text(buf, sizeof buf, &needed, &failures, p, 0));
    CHECK(strstr(buf, "hint estimate, i1 <= adhesion bound: 3.5 <= 1.5682 -, margin -1.9318 -") != NULL);
    CHECK(strstr(buf, "hint estimate, peak power >= max(P1, P2 for the grade, P3 for the acceleration): 120000 >= "
                      "154471.8586 W") != NULL);
    CHECK(strstr(buf, "ok   electric: top speed: 130.772 >= 130 km/h") != NULL);
    CHECK(strstr(buf, "ok   electric: acceleration 0-100 km/h: 8.1122 <= 10 s") != NULL);
    CHECK(strstr(buf, "FAIL") == NULL);
    CHECK(failures == 0);
    CHECK(needed == strlen(buf) + 1);
    CHECK_OK(pt_perf_report_json(buf, sizeof buf, &needed, &failures, p, -1, 0));
    CHECK(strstr(buf, "\"top_speed_limit\":\t\"motor_speed\"") != NULL);
    CHECK(strstr(buf, "\"failures\":\t0") != NULL);
    CHECK(strstr(buf, "\"estimate_failures\":\t2") != NULL);
    CHECK(strstr(buf, "\"kind\":\t\"estimate\"") != NULL && strstr(buf, "\"kind\":\t\"simulated\"") != NULL);
    pt_powertrain_free(p);
}

static void test_unreachable_in_report(void)
{
    /* the motor's 400 rad/s hold the car to 400/5 x 0.3 = 24 m/s (86.4 km/h) */
    pt_powertrain *p = bev(0.3, 0.015, 0.95, 80000.0, 50.0, 400.0, 0.8);
    char buf[8192];
    size_t needed;
    double v;
    CHECK_ERR(pt_perf_top_speed(&v, NULL, NULL, p, PT_DRIVE_ENGINE), PT_E_UNSUPPORTED,
              "pt_perf_top_speed: this powertrain has no engine mode");
    CHECK_OK(pt_perf_report_json(buf, sizeof buf, &needed, NULL, p, -1, 0));
    CHECK(strstr(buf, "\"accel_0_100_s\":\tnull") != NULL);
    CHECK(strstr(buf, "no acceleration beyond 86.4 km/h in electric mode (cannot reach 100 km/h)") != NULL);
    /* a successful call leaves the earlier message as it was */
    CHECK(strcmp(pt_last_error(), "pt_perf_top_speed: this powertrain has no engine mode") == 0);
    CHECK(pt_last_status() == PT_E_UNSUPPORTED);
    pt_powertrain_free(p);
}

static void test_engine_mode_motor_speed(void)
{
    /* torque coupler: the motor turns at S2 x the gearbox input speed in
     * engine mode too; beyond its maximum speed the operating point is
     * infeasible, and the full-load force must agree (model fix) */
    const char *json =
        "{\"type\": \"powertrain\", \"architecture\": \"torque_coupled\","
        " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.1,"
        "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015},"
        " \"engine\": {\"builtin\": \"engine_si41_geo_1l\"},"
        " \"motor\": {\"rated_power_w\": 70000, \"peak_power_w\": 120000, \"base_speed_rad_s\": 314.159,"
        "  \"max_speed_rad_s\": 837.758, \"efficiency\": 0.9},"
        " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
        " \"coupler\": {\"ratio_1\": 0.7, \"ratio_2\": 1.0, \"efficiency_1\": 0.97, \"efficiency_2\": 0.98},"
        " \"gearbox\": {\"builtin\": \"gearbox_2speed_paper000\", \"efficiency\": 0.92}}";
    pt_powertrain *p = build(json);
    double vm = 837.758 / (4.1 * 1.8) * 0.32, F, op[PT_OP_CHANNEL_COUNT];
    int32_t lim;
    /* just above the motor's limit (the engine, at 0.7 x, is still below its own) */
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, vm * 1.001, 0.0, 0.0, 2, 0.0));
    CHECK(op[PT_OP_INFEASIBLE] == PT_OP_MOTOR_SPEED_LIMIT);
    CHECK_OK(pt_powertrain_max_tractive_force(&F, &lim, p, PT_DRIVE_ENGINE, 2, vm * 1.001));
    CHECK(F == 0.0 && lim == PT_OP_MOTOR_SPEED_LIMIT);
    CHECK_OK(pt_powertrain_max_tractive_force(&F, &lim, p, PT_DRIVE_ENGINE, 2, vm * 0.999));
    CHECK(F > 0.0 && lim == PT_OP_FEASIBLE);
    double v;
    CHECK_OK(pt_perf_top_speed(&v, NULL, &lim, p, PT_DRIVE_ENGINE));
    CHECK(v <= vm * (1.0 + 1e-12));
    pt_powertrain_free(p);
}

static void test_cannot_move(void)
{
    /* 10 N m x 5 / 0.3 = 167 N at most, under the 221 N of rolling resistance */
    pt_powertrain *p = bev(0.3, 0.015, 1.0, 10.0, 1.0, 1100.0, 0.8);
    double v = -1, gr, ang, t;
    int32_t gear, lim;
    CHECK_OK(pt_perf_top_speed(&v, &gear, &lim, p, PT_DRIVE_ELECTRIC));
    CHECK(v == 0.0 && gear == 1 && lim == PT_PERF_LIMIT_POWER);
    /* the steepest "grade" is a downhill one: D - f < 0, exact form */
    CHECK_OK(pt_perf_max_grade(&gr, &ang, &v, &gear, &lim, p, PT_DRIVE_ELECTRIC, 0));
    double D = 50.0 / 0.3 / g_weight();
    CHECK_NEAR(ang, asin(D / sqrt(1.0 + 0.015 * 0.015)) - atan(0.015), 1e-12);
    CHECK(gr < 0.0 && isfinite(gr));
    CHECK_ERR(pt_perf_accel_time(&t, NULL, NULL, 0, NULL, p, PT_DRIVE_ELECTRIC, 0.0, 10.0, 0.0, 0), PT_E_INFEASIBLE,
              "pt_perf_accel_time: no acceleration beyond 0 km/h in electric mode (cannot reach 36 km/h)");
    pt_powertrain_free(p);
}

static void bad_targets(const char *targets, pt_status st, const char *msg)
{
    char extra[512];
    snprintf(extra, sizeof extra, ", \"targets\": %s", targets);
    char json[4096], line[512], expect[600];
    snprintf(json, sizeof json, "%s%s}", paper_ev, extra);
    snprintf(expect, sizeof expect, "%s", msg);
    if (strstr(msg, "required for component matching") != NULL) { /* valid targets the matching cannot use */
        pt_powertrain *p = paper(extra);
        CHECK(p != NULL);
        double m[PT_MATCH_COUNT];
        CHECK_ERR(pt_perf_match(m, PT_MATCH_COUNT, p), st, msg);
        pt_powertrain_free(p);
        return;
    }
    /* bad targets are refused with the powertrain, and by pt_check_json */
    pt_powertrain *p = (pt_powertrain *)1;
    CHECK_ERR(pt_powertrain_new_from_json(&p, json, strlen(json)), st, expect);
    CHECK(p == NULL);
    size_t needed;
    CHECK_ERR(pt_check_json(line, sizeof line, &needed, json, strlen(json)), st, expect);
}

static void test_bad_targets(void)
{
    bad_targets("{\"top_speed_kmh\": -5}", PT_E_RANGE, "/targets/top_speed_kmh: expected a number in (0, 1000], got -5");
    bad_targets("{\"top_speed_kph\": 150}", PT_E_SCHEMA,
                "/targets/top_speed_kph: unknown key (did you mean \"top_speed_kmh\"?)");
    bad_targets("{\"max_grade_pct\": \"30\"}", PT_E_SCHEMA,
                "/targets/max_grade_pct: expected a number in (0, 1000], got a string");
    bad_targets("{\"accel_from_kmh\": 80, \"accel_to_kmh\": 60}", PT_E_RANGE,
                "/targets/accel_to_kmh: expected a number > accel_from_kmh (80), got 60");
    bad_targets("{\"grade_speed_kmh\": 20}", PT_E_SCHEMA,
                "/targets/grade_speed_kmh: only with max_grade_pct (the grade to hold at that speed)");
    bad_targets("{\"shift_time_s\": 11}", PT_E_RANGE, "/targets/shift_time_s: expected a number in [0, 10], got 11");
    bad_targets("{\"top_speed_kmh\": 150, \"max_grade_pct\": 30, \"grade_speed_kmh\": 20}", PT_E_SCHEMA,
                "/targets/accel_0_100_s: required for component matching (paper 000)");
    /* a bad vehicle file is refused by the powertrain constructor, with its pointer */
    pt_powertrain *bad = NULL;
    const char *nov = "{\"type\": \"powertrain\", \"architecture\": \"bev\", \"vehicle\": {\"mass_kg\": 1500,"
                      " \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015},"
                      " \"motor\": {\"rated_power_w\": 1, \"peak_power_w\": 1, \"base_speed_rad_s\": 1, \"max_speed_rad_s\": 2},"
                      " \"battery\": \"battery_li7_saft\", \"gearbox\": \"gearbox_2speed_paper000\"}";
    CHECK_ERR(pt_powertrain_new_from_json(&bad, nov, strlen(nov)), PT_E_SCHEMA,
              "/vehicle/wheel_radius_m: required key is missing (expected a number in [0.05, 5])");
    CHECK(bad == NULL);
    pt_powertrain *p = paper("");
    double m[PT_MATCH_COUNT];
    CHECK_ERR(pt_perf_match(m, PT_MATCH_COUNT, p), PT_E_SCHEMA, "/targets: required for component matching (paper 000)");
    double v;
    CHECK_ERR(pt_perf_accel_time(&v, NULL, NULL, 0, NULL, p, PT_DRIVE_ELECTRIC, 10.0, 5.0, 0.0, 0), PT_E_RANGE,
              "pt_perf_accel_time: expected 0 <= from < to (finite), got from 10 m/s, to 5 m/s");
    CHECK_ERR(pt_perf_grade_at(&v, NULL, NULL, NULL, p, PT_DRIVE_ELECTRIC, -1.0, 0, 0), PT_E_RANGE,
              "pt_perf_grade_at: speed must be finite and >= 0");
    CHECK_ERR(pt_perf_top_speed(&v, NULL, NULL, p, (pt_drive_mode)7), PT_E_INVALID_ARG,
              "pt_perf_top_speed: unknown drive mode 7");
    CHECK_ERR(pt_perf_top_speed(&v, NULL, NULL, NULL, PT_DRIVE_ELECTRIC), PT_E_INVALID_ARG,
              "pt_perf_top_speed: powertrain is NULL");
    pt_powertrain_free(p);
    CHECK(strcmp(pt_perf_limit_name(PT_PERF_LIMIT_ADHESION), "adhesion") == 0);
    CHECK(strcmp(pt_perf_limit_name(99), "unknown") == 0);
}

int main(void)
{
    test_constant_force();
    test_drag_atanh();
    test_top_speed_cubic();
    test_grade_exact();
    test_grade_adhesion();
    test_paper_ev();
    test_monotone_curves();
    test_gear_choice_and_inertia();
    test_matching();
    test_unreachable_in_report();
    test_engine_mode_motor_speed();
    test_cannot_move();
    test_bad_targets();
    return pt_test_done("perf");
}
