/* The vehicle body: each force against a hand calculation (paper 000
 * Table 1, paper 001 Table I, paper 002 Table 1), coast-down equivalence,
 * exact grade trigonometry, inertias, adhesion limit with load transfer,
 * dynamic factor, tracked forces (hand calculation at a turning point,
 * symmetry, straight-running limit, feasibility), JSON round trip, bad
 * inputs with their exact messages. */
#include <stdlib.h>

#include "components/vehicle.h"
#include "pt_test.h"

#define G0 9.80665

/* Paper 000 Table 1 body (default air density 1.2041 kg/m^3). */
static const char *paper000 = "{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                              " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                              " \"wheel_radius_m\": 0.32}";

/* Paper 002 Table 1 HETV; h, s_o, delta and the terrains are not in the
 * paper: assumed here (h 1.0 m, s_o 0.1 m, delta 1.2). */
static const char *hetv =
    "{\"type\": \"vehicle\", \"body\": \"tracked\", \"mass_kg\": 13850, \"track_contact_length_m\": 3.3,"
    " \"frontal_area_m2\": 5.5, \"sprocket_radius_m\": 0.26, \"tread_m\": 2.5,"
    " \"rolling_resistance_coefficient\": 0.07, \"air_density_kg_m3\": 1.2258, \"drag_coefficient\": 1.1,"
    " \"cg_height_m\": 1.0, \"turning_centre_offset_m\": 0.1, \"rotating_mass_factor\": 1.2,"
    " \"terrains\": [{\"name\": \"hard\", \"lateral_resistance_max\": 0.5},"
    "  {\"name\": \"soft\", \"compaction_resistance_n\": 1500, \"bulldozing_resistance_n\": 500,"
    "   \"lateral_resistance_max\": 0.5},"
    "  {\"name\": \"grip\", \"lateral_resistance_max\": 2.0, \"rolling_resistance_coefficient\": 0.1}]}";

static pt_vehicle *make(const char *json)
{
    pt_vehicle *v = NULL;
    CHECK_OK(pt_vehicle_new_from_json(&v, json, strlen(json)));
    return v;
}

static void test_paper000_forces(void)
{
    pt_vehicle *v = make(paper000);
    if (!v) return;
    double roll, aero, grade, inertia, f, p;
    double u = 100.0 / 3.6; /* 100 km/h */
    CHECK_OK(pt_vehicle_forces(&roll, &aero, &grade, &inertia, v, u, 0.0, 0.0));
    /* m g f = 1500 * 9.80665 * 0.015 */
    CHECK_REL(roll, 220.649625, 1e-12);
    /* 0.5 rho Cd A u^2 = 0.397353 * 27.777...^2 */
    CHECK_REL(aero, 306.59953703703707, 1e-12);
    CHECK(grade == 0.0 && inertia == 0.0);
    CHECK_OK(pt_vehicle_tractive_force(&f, &p, v, u, 0.0, 0.0));
    CHECK_REL(f, 220.649625 + 306.59953703703707, 1e-12);
    CHECK_REL(p, f * u, 1e-15); /* P = F v, 14.65 kW */
    CHECK_NEAR(p, 14645.81, 0.01);

    /* 10 % grade: alpha = atan(0.1), sin = 0.1/sqrt(1.01), cos = 1/sqrt(1.01) */
    CHECK_OK(pt_vehicle_forces(&roll, &aero, &grade, &inertia, v, u, 0.0, 0.1));
    CHECK_REL(grade, 1463.6972192059186, 1e-12);
    CHECK_REL(roll, 219.55458288088775, 1e-12);
    CHECK_REL(aero, 306.59953703703707, 1e-12); /* drag does not depend on the grade */
    /* the small-angle form m g * 0.1 = 1471.0 N is 0.5 % too high at 10 % */
    CHECK(fabs(grade - 1470.9975) > 7.0);
    CHECK_REL(grade / (1500 * G0), 0.1 / sqrt(1.01), 1e-15);
    /* 100 % grade is 45 degrees */
    CHECK_OK(pt_vehicle_forces(&roll, NULL, &grade, NULL, v, u, 0.0, 1.0));
    CHECK_REL(grade, 1500 * G0 * sqrt(0.5), 1e-15);
    CHECK_REL(roll, 220.649625 * sqrt(0.5), 1e-15);
    /* downhill: the grade force changes sign, rolling does not */
    double roll_dn, grade_dn;
    CHECK_OK(pt_vehicle_forces(&roll_dn, NULL, &grade_dn, NULL, v, u, 0.0, -1.0));
    CHECK(grade_dn == -grade && roll_dn == roll);

    /* paper 000 writes F_w = C_D A u^2 / 21.15 (u in km/h): the same as
     * 0.5 rho Cd A v^2 with rho = 1.2258 kg/m^3 (21.15 = 2 * 3.6^2 / rho). */
    pt_vehicle *w = make("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                         " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                         " \"wheel_radius_m\": 0.32, \"air_density_kg_m3\": 1.2258}");
    if (w) {
        CHECK_OK(pt_vehicle_forces(NULL, &aero, NULL, NULL, w, u, 0.0, 0.0));
        CHECK_REL(aero, 0.30 * 2.2 * 100.0 * 100.0 / 21.15, 3e-4);
    }
    pt_vehicle_free(w);
    pt_vehicle_free(v);
}

static void test_paper001_inertia(void)
{
    /* Paper 001 Table I (Cd 0.33; the paper prints 3.3). Wheel inertia of
     * the four wheels 4 x 0.9 kg m^2, driveline 0.5 kg m^2 at the axle. */
    pt_vehicle *v = make("{\"type\": \"vehicle\", \"mass_kg\": 1400, \"drag_coefficient\": 0.33,"
                         " \"frontal_area_m2\": 2.6, \"wheel_radius_m\": 0.33,"
                         " \"rolling_resistance_coefficient\": 0.01, \"wheel_inertia_kg_m2\": 3.6,"
                         " \"driveline_inertia_kg_m2\": 0.5}");
    if (!v) return;
    double meq, inertia, f;
    /* m + (4 J_w + J_d)/R_t^2 (paper 001 eq. 1-2) = 1400 + 4.1/0.1089 */
    double want = 1400.0 + 4.1 / (0.33 * 0.33);
    CHECK_OK(pt_vehicle_param(&meq, v, "equivalent_mass_kg"));
    CHECK_REL(meq, want, 1e-15);
    CHECK_NEAR(meq, 1437.649, 1e-3);
    CHECK_OK(pt_vehicle_equivalent_mass(&meq, v, 2.0)); /* e.g. a motor J i^2 = 2 kg m^2 */
    CHECK_REL(meq, want + 2.0 / 0.1089, 1e-15);
    CHECK_OK(pt_vehicle_forces(NULL, NULL, NULL, &inertia, v, 10.0, 1.5, 0.0));
    CHECK_REL(inertia, 1.5 * want, 1e-15);
    /* 50 km/h at 1 m/s^2 on the flat: 137.29 + 1.2041/2*0.858*13.889^2 + m_eq */
    double u = 50.0 / 3.6;
    CHECK_OK(pt_vehicle_tractive_force(&f, NULL, v, u, 1.0, 0.0));
    CHECK_REL(f, 1400 * G0 * 0.01 + 0.5 * 1.2041 * 0.33 * 2.6 * u * u + want, 1e-14);
    CHECK_NEAR(f, 137.2931 + 99.6448 + 1437.6492, 1e-3);
    CHECK_ERR(pt_vehicle_equivalent_mass(&meq, v, -1.0), PT_E_RANGE,
              "vehicle: extra inertia = -1 kg m^2 (expected a finite number >= 0)");
    pt_vehicle_free(v);

    /* the rotating-mass factor form already counts every rotating part */
    v = make("{\"type\": \"vehicle\", \"mass_kg\": 1400, \"drag_coefficient\": 0.33, \"frontal_area_m2\": 2.6,"
             " \"wheel_radius_m\": 0.33, \"rolling_resistance_coefficient\": 0.01, \"rotating_mass_factor\": 1.1}");
    if (!v) return;
    CHECK_OK(pt_vehicle_equivalent_mass(&meq, v, 0.0));
    CHECK_REL(meq, 1540.0, 1e-15);
    CHECK_ERR(pt_vehicle_equivalent_mass(&meq, v, 1.0), PT_E_UNSUPPORTED,
              "vehicle: rotating_mass_factor already includes every rotating mass; give wheel_inertia_kg_m2 "
              "and driveline_inertia_kg_m2 instead to add reflected inertia");
    pt_vehicle_free(v);
}

static void test_coast_down_equivalence(void)
{
    /* A = m g f, B = 0, C = 0.5 rho Cd A: the same force everywhere. */
    char json[512];
    snprintf(json, sizeof json,
             "{\"type\": \"vehicle\", \"mass_kg\": 1500, \"wheel_radius_m\": 0.32,"
             " \"coast_down\": {\"a_n\": %.17g, \"b_n_s_m\": 0, \"c_n_s2_m2\": %.17g}}",
             1500 * G0 * 0.015, 0.5 * 1.2041 * 0.30 * 2.2);
    pt_vehicle *a = make(paper000), *b = make(json);
    if (a && b) {
        double worst = 0.0;
        for (int i = 0; i <= 40; ++i)
            for (int j = -2; j <= 2; ++j) {
                double sp = 1.5 * i, acc = 0.7 * j, gr = 0.05 * j, fa, fb;
                pt_vehicle_tractive_force(&fa, NULL, a, sp, acc, gr);
                pt_vehicle_tractive_force(&fb, NULL, b, sp, acc, gr);
                double rel = fabs(fa - fb) / fabs(fa);
                if (rel > worst) worst = rel;
            }
        CHECK(worst < 1e-13);
        /* a speed-linear term: B v, with f1 = B / (m g) the same */
        pt_vehicle *c = make("{\"type\": \"vehicle\", \"mass_kg\": 1000, \"wheel_radius_m\": 0.3,"
                             " \"coast_down\": {\"a_n\": 100, \"b_n_s_m\": 2.5, \"c_n_s2_m2\": 0.4}}");
        double roll, aero;
        if (c) {
            CHECK_OK(pt_vehicle_forces(&roll, &aero, NULL, NULL, c, 20.0, 0.0, 0.0));
            CHECK_REL(roll, 100.0 + 2.5 * 20.0, 1e-15);
            CHECK_REL(aero, 0.4 * 400.0, 1e-15);
        }
        pt_vehicle_free(c);
    }
    pt_vehicle_free(a);
    pt_vehicle_free(b);
}

/* Coast-down of any sign and in EPA's units (1 lbf = 4.4482216152605 N,
 * 1 mph = 0.44704 m/s, both exact). Hand values: the Acura ILX of EPA's 2022
 * test car list, A = 25.35 lbf, B = 0.1063 lbf/mph, C = 0.01905 lbf/mph^2,
 * at 60 mph F = 25.35 + 6.378 + 68.58 = 100.308 lbf = 446.19 N. */
static void test_coast_down_any_sign_and_epa_units(void)
{
    const double lbf = 4.4482216152605, mph = 0.44704;
    pt_vehicle *a = make("{\"type\": \"vehicle\", \"mass_kg\": 1531, \"wheel_radius_m\": 0.33,"
                         " \"coast_down\": {\"a_lbf\": 25.35, \"b_lbf_per_mph\": 0.1063, \"c_lbf_per_mph2\": 0.01905}}");
    if (a) {
        double roll, aero;
        CHECK_OK(pt_vehicle_forces(&roll, &aero, NULL, NULL, a, 60.0 * mph, 0.0, 0.0));
        CHECK_REL(roll + aero, (25.35 + 0.1063 * 60.0 + 0.01905 * 3600.0) * lbf, 1e-14);
        CHECK_REL(roll + aero, 446.19, 1e-4); /* the rounded hand value */
        CHECK_REL(aero, 0.01905 * 3600.0 * lbf, 1e-14);
        char buf[1024];
        size_t needed;
        CHECK_OK(pt_vehicle_to_json(buf, sizeof buf, &needed, a));
        CHECK(strstr(buf, "\"a_n\"") && strstr(buf, "\"valid_to_kmh\"") && !strstr(buf, "lbf"));
        pt_vehicle *b = make(buf); /* the SI output rebuilds the same force */
        if (b) {
            double r2, a2;
            CHECK_OK(pt_vehicle_forces(&r2, &a2, NULL, NULL, b, 60.0 * mph, 0.0, 0.0));
            CHECK_REL(r2 + a2, roll + aero, 1e-15);
        }
        pt_vehicle_free(b);
    }
    pt_vehicle_free(a);
    /* B < 0 (26 % of EPA's curves): accepted while F > 0; the minimum
     * A - B^2/(4C) = 100 - 64/2 = 68 N at v* = 8 m/s */
    pt_vehicle *c = make("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"wheel_radius_m\": 0.32,"
                         " \"coast_down\": {\"a_n\": 100, \"b_n_s_m\": -8, \"c_n_s2_m2\": 0.5}}");
    if (c) {
        double roll, aero;
        CHECK_OK(pt_vehicle_forces(&roll, &aero, NULL, NULL, c, 8.0, 0.0, 0.0));
        CHECK_REL(roll + aero, 68.0, 1e-15);
        CHECK_REL(roll, 100.0 - 64.0, 1e-15);
    }
    pt_vehicle_free(c);
}

static void test_speed_dependent_rolling(void)
{
    pt_vehicle *v = make("{\"type\": \"vehicle\", \"mass_kg\": 1000, \"wheel_radius_m\": 0.3,"
                         " \"drag_coefficient\": 0, \"frontal_area_m2\": 2,"
                         " \"rolling_resistance_coefficient\": 0.01, \"rolling_resistance_f1_s_m\": 1e-4,"
                         " \"rolling_resistance_f2_s2_m2\": 2e-6}");
    if (!v) return;
    double roll, aero;
    CHECK_OK(pt_vehicle_forces(&roll, &aero, NULL, NULL, v, 30.0, 0.0, 0.2));
    /* m g (f0 + f1 v + f2 v^2) cos(alpha) = 9806.65 * 0.0148 / sqrt(1.04) */
    CHECK_REL(roll, 1000 * G0 * (0.01 + 0.003 + 0.0018) / sqrt(1.04), 1e-14);
    CHECK(aero == 0.0);
    pt_vehicle_free(v);
}

static void test_dynamic_factor(void)
{
    /* D = (F_t - F_w)/(m g) = f cos(alpha) + sin(alpha) + delta a / g
     * (paper 000) when F_t is the demand at (v, a, alpha). */
    pt_vehicle *v = make("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                         " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                         " \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.08}");
    if (!v) return;
    const double sp[] = {0.0, 10.0, 25.0, 40.0}, acc[] = {2.0, 1.0, 0.0, -0.5}, gr[] = {0.0, 0.3, 0.05, -0.02};
    double f[4], d[4], d1;
    CHECK_OK(pt_vehicle_tractive_force_array(f, NULL, v, sp, acc, gr, 4));
    CHECK_OK(pt_vehicle_dynamic_factor_array(d, v, sp, f, 4));
    for (int k = 0; k < 4; ++k) {
        double c = 1.0 / sqrt(1.0 + gr[k] * gr[k]), s = gr[k] * c;
        CHECK_NEAR(d[k], 0.015 * c + s + 1.08 * acc[k] / G0, 1e-14);
        CHECK_OK(pt_vehicle_dynamic_factor(&d1, v, sp[k], f[k]));
        CHECK(d1 == d[k]);
    }
    /* hand value: F_t = 4000 N at 20 m/s: (4000 - 0.397353 * 400)/14709.975 */
    CHECK_OK(pt_vehicle_dynamic_factor(&d1, v, 20.0, 4000.0));
    CHECK_REL(d1, (4000.0 - 158.9412) / 14709.975, 1e-12);
    CHECK_ERR(pt_vehicle_dynamic_factor(&d1, v, 20.0, NAN), PT_E_RANGE,
              "vehicle: tractive force = nan N (expected a finite number)");
    CHECK(d1 == 0.0);
    pt_vehicle_free(v);
}

static void test_adhesion(void)
{
    /* Paper 000's bound phi m g b/L: front drive, b/L = 0.6, phi = 0.8. */
    pt_vehicle *v = make("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                         " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                         " \"wheel_radius_m\": 0.32, \"driven_axle\": \"front\","
                         " \"driven_axle_load_fraction\": 0.6}");
    double fmax;
    if (v) {
        CHECK_OK(pt_vehicle_max_tractive_force(&fmax, v, 10.0, 0.0));
        CHECK_REL(fmax, 0.8 * 0.6 * 1500 * G0, 1e-15); /* 7060.788 N */
        CHECK_OK(pt_vehicle_max_tractive_force(&fmax, v, 10.0, 0.3));
        CHECK_REL(fmax, 0.8 * 0.6 * 1500 * G0 / sqrt(1.09), 1e-15);
    }
    pt_vehicle_free(v);

    /* With load transfer: F_max = phi W_f and the front load from the pitch
     * moment balance W_f = W cos(a) b/L - (h/L)(F - f W cos(a)) (aero at the
     * CG height). Check the closed form satisfies it, front and rear. */
    for (int rear = 0; rear <= 1; ++rear) {
        char json[512];
        snprintf(json, sizeof json,
                 "{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                 " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                 " \"wheel_radius_m\": 0.32, \"driven_axle\": \"%s\", \"driven_axle_load_fraction\": %s,"
                 " \"cg_height_m\": 0.55, \"wheelbase_m\": 2.6, \"adhesion_coefficient\": 0.9}",
                 rear ? "rear" : "front", rear ? "0.4" : "0.6");
        v = make(json);
        if (!v) continue;
        for (int j = 0; j < 3; ++j) {
            double gr = 0.1 * j, c = 1.0 / sqrt(1.0 + gr * gr), w = 1500 * G0, f = 0.015;
            CHECK_OK(pt_vehicle_max_tractive_force(&fmax, v, 15.0, gr));
            double w_front = w * c * 0.6 - 0.55 / 2.6 * (fmax - f * w * c);
            double w_driven = rear ? w * c - w_front : w_front;
            CHECK_REL(fmax, 0.9 * w_driven, 1e-13);
        }
        double fstatic = 0.9 * (rear ? 0.4 : 0.6) * 1500 * G0;
        CHECK_OK(pt_vehicle_max_tractive_force(&fmax, v, 15.0, 0.0));
        /* load moves to the rear when pulling: front drive loses, rear gains */
        CHECK(rear ? fmax > fstatic * 1.15 : fmax < fstatic * 0.9);
        pt_vehicle_free(v);
    }
    /* all wheels driven (default) */
    v = make(paper000);
    if (v) {
        const double sp[] = {0.0, 30.0}, gr[] = {0.0, 0.5};
        double out[2];
        CHECK_OK(pt_vehicle_max_tractive_force_array(out, v, sp, gr, 2));
        CHECK_REL(out[0], 0.8 * 1500 * G0, 1e-15);
        CHECK_REL(out[1], 0.8 * 1500 * G0 / sqrt(1.25), 1e-15);
    }
    pt_vehicle_free(v);
}

static void test_arrays_match_points(void)
{
    pt_vehicle *v = make(paper000);
    if (!v) return;
    enum { N = 7 };
    const double sp[N] = {0.0, 3.0, 8.5, 15.0, 22.2, 30.0, 55.0};
    const double acc[N] = {2.5, 1.0, -1.0, 0.0, 0.4, -3.0, 0.1};
    const double gr[N] = {0.0, 0.12, -0.05, 0.0, 0.02, 0.0, -0.3};
    double r[N], a[N], g[N], in[N], f[N], p[N];
    CHECK_OK(pt_vehicle_forces_array(r, a, g, in, v, sp, acc, gr, N));
    CHECK_OK(pt_vehicle_tractive_force_array(f, p, v, sp, acc, gr, N));
    for (int k = 0; k < N; ++k) {
        double r1, a1, g1, i1, f1, p1;
        CHECK_OK(pt_vehicle_forces(&r1, &a1, &g1, &i1, v, sp[k], acc[k], gr[k]));
        CHECK_OK(pt_vehicle_tractive_force(&f1, &p1, v, sp[k], acc[k], gr[k]));
        CHECK(r[k] == r1 && a[k] == a1 && g[k] == g1 && in[k] == i1 && f[k] == f1 && p[k] == p1);
        CHECK_REL(f1, r1 + a1 + g1 + i1, 1e-15);
        /* the inline evaluator the powertrain layer uses */
        CHECK(pt__vehicle_force_(v, sp[k], acc[k], gr[k]) == f1);
    }
    /* NULL acceleration = 0, NULL grade = the default grade */
    pt_vehicle *h = make("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
                         " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015,"
                         " \"wheel_radius_m\": 0.32, \"grade\": 0.04}");
    if (h) {
        CHECK_OK(pt_vehicle_tractive_force_array(f, NULL, h, sp, NULL, NULL, N));
        for (int k = 0; k < N; ++k) {
            double f1;
            pt_vehicle_tractive_force(&f1, NULL, h, sp[k], 0.0, 0.04);
            CHECK(f[k] == f1);
        }
    }
    pt_vehicle_free(h);
    /* a bad point: message names the first bad index, outputs stay finite */
    const double bad_sp[3] = {10.0, -1.0, NAN};
    CHECK_ERR(pt_vehicle_tractive_force_array(f, p, v, bad_sp, NULL, NULL, 3), PT_E_RANGE,
              "vehicle: speed[1] = -1 m/s (expected a finite number >= 0)");
    CHECK(f[1] == 0.0 && p[1] == 0.0 && f[2] == 0.0 && p[2] == 0.0 && f[0] > 0.0);
    const double bad_gr[2] = {0.0, INFINITY};
    CHECK_ERR(pt_vehicle_forces_array(r, NULL, NULL, NULL, v, sp, NULL, bad_gr, 2), PT_E_RANGE,
              "vehicle: grade[1] = inf (expected a finite number)");
    CHECK(r[1] == 0.0);
    double f1 = 1.0;
    CHECK_ERR(pt_vehicle_tractive_force(&f1, NULL, v, 10.0, NAN, 0.0), PT_E_RANGE,
              "vehicle: acceleration = nan m/s^2 (expected a finite number)");
    CHECK(f1 == 0.0);
    CHECK_ERR(pt_vehicle_tractive_force(&f1, NULL, NULL, 10.0, 0.0, 0.0), PT_E_INVALID_ARG,
              "vehicle: vehicle is NULL");
    CHECK_ERR(pt_vehicle_track_forces(&f1, NULL, NULL, NULL, v, 1.0, 0.0, 0.0, 0.0, 0), PT_E_UNSUPPORTED,
              "vehicle: track forces need \"body\": \"tracked\"");
    pt_vehicle_free(v);
}

/* ---- tracked ------------------------------------------------------------ */

static void test_tracked_hand_calculation(void)
{
    pt_vehicle *v = make(hetv);
    if (!v) return;
    double fo, fi, sum, p;
    /* V = 5 m/s, a = 0.2 m/s^2, R = 20 m, hard terrain (paper 002 eq. 2-3):
     *   G = 135822.1025 N, V^2/(gR) = 0.127465, mu = 0.5/(0.925+0.075*8.5) = 0.32
     *   load transfer (h/B) G V^2/(gR) = 6925 N
     *   offset G V^2 s_o/(2 g R^2) = 43.28125 N
     *   drag Cd rho A V^2/4 = 46.3505625 N, inertia delta m a/2 = 1662 N
     *   moment mu G l/(4B) [1 - (0.127465/0.32)^2] = 12067.1241 N */
    CHECK_OK(pt_vehicle_track_forces(&fo, &fi, &sum, &p, v, 5.0, 0.2, 0.0, 20.0, 0));
    CHECK_REL(fo, (135822.1025 / 2 + 6925) * 0.07 + 43.28125 + 46.3505625 + 1662 + 12067.124106316589, 1e-12);
    CHECK_REL(fi, (135822.1025 / 2 - 6925) * 0.07 - 43.28125 + 46.3505625 + 1662 - 12067.124106316589, 1e-12);
    CHECK_NEAR(fo, 19057.2795, 1e-3);
    CHECK_NEAR(fi, -6133.0312, 1e-3); /* the inner track brakes */
    CHECK_REL(sum, fo + fi, 1e-15);
    /* sprocket power, track speeds V (1 +- B/(2R)) = 5.3125, 4.6875 m/s */
    CHECK_REL(p, fo * 5.3125 + fi * 4.6875, 1e-14);
    CHECK_NEAR(p, 72493.2136, 1e-3);
    /* the turn costs power: more than the straight-running power */
    double fs, ps;
    CHECK_OK(pt_vehicle_track_forces(NULL, NULL, &fs, &ps, v, 5.0, 0.2, 0.0, 0.0, 0));
    CHECK_REL(fs, sum, 1e-14); /* the sum does not depend on the turn */
    CHECK_REL(p - ps, (fo - fi) * 5.0 * 2.5 / 40.0, 1e-12);
    CHECK(p > ps * 1.1);
    /* turning direction does not matter */
    double fo2, fi2;
    CHECK_OK(pt_vehicle_track_forces(&fo2, &fi2, NULL, NULL, v, 5.0, 0.2, 0.0, -20.0, 0));
    CHECK(fo2 == fo && fi2 == fi);
    /* straight running equals the wheeled-style queries (terrain 0) */
    double f, roll, aero;
    CHECK_OK(pt_vehicle_tractive_force(&f, NULL, v, 5.0, 0.2, 0.0));
    CHECK_REL(f, fs, 1e-14);
    CHECK_OK(pt_vehicle_forces(&roll, &aero, NULL, NULL, v, 5.0, 0.0, 0.0));
    CHECK_REL(roll, 0.07 * 135822.1025, 1e-14);
    CHECK_REL(aero, 2 * 46.3505625, 1e-14);
    pt_vehicle_free(v);
}

static void test_tracked_symmetry_and_limits(void)
{
    pt_vehicle *v = make(hetv);
    if (!v) return;
    int32_t soft;
    CHECK_OK(pt_vehicle_terrain_id(&soft, v, "soft"));
    CHECK(soft == 1);
    /* F_o - F_i depends only on the turning terms: not on acceleration, drag
     * or the terrain resistances R_c, R_b (hard and soft differ only there) */
    double fo, fi, d0 = 0.0;
    for (int k = 0; k < 4; ++k) {
        double a = -1.0 + 0.8 * k;
        CHECK_OK(pt_vehicle_track_forces(&fo, &fi, NULL, NULL, v, 4.0, a, 0.0, 15.0, k % 2));
        if (k == 0) d0 = fo - fi;
        CHECK_REL(fo - fi, d0, 1e-12);
        double so, si;
        CHECK_OK(pt_vehicle_track_forces(&so, &si, NULL, NULL, v, 4.0, a, 0.0, INFINITY, k % 2));
        CHECK(so == si);
        CHECK_REL(fo + fi, so + si, 1e-13);
        /* soft terrain adds 2 (R_c + R_b) = 4000 N */
        if (k % 2) {
            double ho, hi;
            pt_vehicle_track_forces(&ho, &hi, NULL, NULL, v, 4.0, a, 0.0, 15.0, 0);
            CHECK_REL(fo - ho, 2000.0, 1e-9);
            CHECK_REL(fi - hi, 2000.0, 1e-9);
        }
    }
    /* at rest the turning terms vanish except the lateral moment (pivot) */
    CHECK_OK(pt_vehicle_track_forces(&fo, &fi, NULL, NULL, v, 0.0, 0.0, 0.0, 1.25, 0));
    CHECK_REL(fo - fi, 2 * 0.5 * 135822.1025 * 3.3 / (4 * 2.5), 1e-13); /* mu(B/2) = mu_max */

    /* straight running is the limit R -> infinity: the deviation falls ~1/R */
    double so, si, sp;
    CHECK_OK(pt_vehicle_track_forces(&so, &si, NULL, &sp, v, 8.0, 0.3, 0.0, 0.0, 0));
    double prev = HUGE_VAL;
    for (double r = 1e3; r <= 1e9; r *= 100.0) {
        double p;
        CHECK_OK(pt_vehicle_track_forces(&fo, &fi, NULL, &p, v, 8.0, 0.3, 0.0, r, 0));
        double dev = fmax(fabs(fo - so), fabs(fi - si));
        CHECK(dev < prev * 0.05);
        prev = dev;
        /* the lateral-moment term falls as mu ~ B/R: 0.07 N left at 10^7 m */
        double tol = r >= 1e9 ? 2e-7 : r >= 1e7 ? 2e-5 : 1.0;
        CHECK_REL(fo, so, tol);
        CHECK_REL(fi, si, tol);
        CHECK_REL(p, sp, tol);
    }
    double io, ii;
    CHECK_OK(pt_vehicle_track_forces(&io, &ii, NULL, NULL, v, 8.0, 0.3, 0.0, -INFINITY, 0));
    CHECK(io == so && ii == si);

    /* grade extension: half the grade force on each track */
    double go, gi;
    CHECK_OK(pt_vehicle_track_forces(&go, &gi, NULL, NULL, v, 3.0, 0.0, 0.2, 0.0, 0));
    CHECK_OK(pt_vehicle_track_forces(&so, &si, NULL, NULL, v, 3.0, 0.0, 0.0, 0.0, 0));
    double c = 1.0 / sqrt(1.04);
    CHECK_REL(go - so, 0.5 * 135822.1025 * (0.2 * c) + 0.035 * 135822.1025 * (c - 1.0), 1e-12);

    /* the terrain's own rolling resistance coefficient */
    int32_t grip;
    CHECK_OK(pt_vehicle_terrain_id(&grip, v, "grip"));
    CHECK_OK(pt_vehicle_track_forces(&go, &gi, NULL, NULL, v, 0.0, 0.0, 0.0, 0.0, grip));
    CHECK_REL(go + gi, 0.1 * 135822.1025, 1e-14);
    pt_vehicle_free(v);
}

static void test_tracked_straight_matches_inline(void)
{
    /* the inline straight-running evaluator (powertrain/DP fast path) on a
     * vehicle whose terrain 0 has compaction and bulldozing resistance */
    pt_vehicle *v = make("{\"type\": \"vehicle\", \"body\": \"tracked\", \"mass_kg\": 13850,"
                         " \"sprocket_radius_m\": 0.26, \"drag_coefficient\": 1.1, \"frontal_area_m2\": 5.5,"
                         " \"rolling_resistance_coefficient\": 0.07, \"tread_m\": 2.5,"
                         " \"track_contact_length_m\": 3.3, \"cg_height_m\": 1, \"wheel_inertia_kg_m2\": 40,"
                         " \"terrains\": [{\"name\": \"soft\", \"compaction_resistance_n\": 1500,"
                         " \"bulldozing_resistance_n\": 500, \"lateral_resistance_max\": 0.7}]}");
    if (!v) return;
    for (int k = 0; k < 5; ++k) {
        double sp = 2.0 * k, acc = 0.2 * k - 0.4, gr = 0.03 * k - 0.06, sum, f, roll;
        CHECK_OK(pt_vehicle_track_forces(NULL, NULL, &sum, NULL, v, sp, acc, gr, 0.0, 0));
        CHECK_OK(pt_vehicle_tractive_force(&f, NULL, v, sp, acc, gr));
        CHECK_REL(f, sum, 1e-13);
        CHECK_REL(pt__vehicle_force_(v, sp, acc, gr), sum, 1e-13);
        CHECK_OK(pt_vehicle_forces(&roll, NULL, NULL, NULL, v, sp, acc, gr));
        CHECK_REL(roll, 0.07 * 13850 * G0 / sqrt(1.0 + gr * gr) + 4000.0, 1e-14);
    }
    double meq;
    CHECK_OK(pt_vehicle_param(&meq, v, "equivalent_mass_kg"));
    CHECK_REL(meq, 13850 + 40 / (0.26 * 0.26), 1e-15);
    pt_vehicle_free(v);
}

static void test_tracked_feasibility(void)
{
    pt_vehicle *v = make(hetv);
    if (!v) return;
    double fo = -1, fi = -1, sum, p;
    /* 10 m/s on R = 10 m: V^2/R = 10 m/s^2 > mu_max g = 4.9 m/s^2 */
    CHECK_ERR(pt_vehicle_track_forces(&fo, &fi, &sum, &p, v, 10.0, 0.0, 0.0, 10.0, 0), PT_E_INFEASIBLE,
              "vehicle: point: lateral acceleration v^2/R = 10 m/s^2 exceeds mu_max g = 4.903325 m/s^2 on "
              "terrain \"hard\": the vehicle skids");
    CHECK(isfinite(fo) && isfinite(fi) && isfinite(p));
    /* on "grip" (mu_max 2) 12 m/s on R = 10 m lifts the inner track:
     * V^2/R = 14.4 > g B/(2h) = 12.258 m/s^2 */
    CHECK_ERR(pt_vehicle_track_forces(&fo, &fi, &sum, &p, v, 12.0, 0.0, 0.0, 10.0, 2), PT_E_INFEASIBLE,
              "vehicle: point: lateral acceleration v^2/R = 14.4 m/s^2 would unload the inner track (limit g B "
              "cos(alpha)/(2h) = 12.258312499999999 m/s^2): the vehicle rolls over");
    CHECK(isfinite(fo) && isfinite(fi) && isfinite(p));
    CHECK_ERR(pt_vehicle_track_forces(&fo, &fi, &sum, &p, v, 1.0, 0.0, 0.0, 1.0, 0), PT_E_RANGE,
              "vehicle: radius = 1 m (expected 0 or +-inf for straight running, or |R| >= B/2 = 1.25 m)");
    CHECK(fo == 0.0 && fi == 0.0 && sum == 0.0 && p == 0.0);
    CHECK_ERR(pt_vehicle_track_forces(&fo, &fi, &sum, &p, v, 1.0, 0.0, 0.0, 0.0, 3), PT_E_INVALID_ARG,
              "vehicle: terrain = 3 (expected a terrain id from 0 to 2)");
    int32_t id;
    CHECK_ERR(pt_vehicle_terrain_id(&id, v, "ice"), PT_E_NOT_FOUND,
              "vehicle: no terrain named \"ice\" (available: \"hard\", \"soft\", \"grip\")");
    CHECK(id == -1);

    /* the array form: per-step terrain and radius, first failure reported */
    const double sp[4] = {5.0, 5.0, 10.0, 4.0}, rad[4] = {20.0, 0.0, 10.0, 30.0};
    const int32_t ter[4] = {0, 1, 0, 1};
    double ao[4], ai[4], as[4], ap[4];
    CHECK_ERR(pt_vehicle_track_forces_array(ao, ai, as, ap, v, sp, NULL, NULL, rad, ter, 4), PT_E_INFEASIBLE,
              "vehicle: point[2]: lateral acceleration v^2/R = 10 m/s^2 exceeds mu_max g = 4.903325 m/s^2 on "
              "terrain \"hard\": the vehicle skids");
    for (int k = 0; k < 4; ++k) {
        double o1, i1, s1, p1;
        pt_vehicle_track_forces(&o1, &i1, &s1, &p1, v, sp[k], 0.0, 0.0, rad[k], ter[k]);
        CHECK(ao[k] == o1 && ai[k] == i1 && as[k] == s1 && ap[k] == p1);
    }
    /* NULL radius and terrain: straight running on terrain 0 */
    CHECK_OK(pt_vehicle_track_forces_array(ao, ai, NULL, ap, v, sp, NULL, NULL, NULL, NULL, 4));
    for (int k = 0; k < 4; ++k) {
        double o1, p1;
        pt_vehicle_track_forces(&o1, NULL, NULL, &p1, v, sp[k], 0.0, 0.0, INFINITY, 0);
        CHECK(ao[k] == o1 && ai[k] == o1 && ap[k] == p1);
    }
    pt_vehicle_free(v);
}

/* ---- JSON --------------------------------------------------------------- */

static void round_trip(const char *json)
{
    pt_vehicle *a = make(json), *b = NULL;
    if (!a) return;
    size_t needed;
    char t1[4096], t2[4096];
    CHECK_OK(pt_vehicle_to_json(t1, sizeof t1, &needed, a));
    CHECK_OK(pt_vehicle_new_from_json(&b, t1, strlen(t1)));
    if (b) {
        CHECK_OK(pt_vehicle_to_json(t2, sizeof t2, &needed, b));
        CHECK(strcmp(t1, t2) == 0);
        pt_vehicle_body body;
        CHECK_OK(pt_vehicle_get_body(&body, a));
        for (int k = 0; k < 20; ++k) {
            double sp = 1.7 * k, acc = 0.3 * (k % 5) - 0.6, gr = 0.01 * (k % 7) - 0.03, fa, fb, ma, mb;
            pt_vehicle_tractive_force(&fa, NULL, a, sp, acc, gr);
            pt_vehicle_tractive_force(&fb, NULL, b, sp, acc, gr);
            CHECK(fa == fb);
            pt_vehicle_max_tractive_force(&ma, a, sp, gr);
            pt_vehicle_max_tractive_force(&mb, b, sp, gr);
            CHECK(ma == mb);
            if (body == PT_VEHICLE_TRACKED) {
                double oa, ob, ia, ib;
                pt_vehicle_track_forces(&oa, &ia, NULL, NULL, a, 0.2 * k, acc, gr, 10.0 + k, k % 3);
                pt_vehicle_track_forces(&ob, &ib, NULL, NULL, b, 0.2 * k, acc, gr, 10.0 + k, k % 3);
                CHECK(oa == ob && ia == ib);
            }
        }
    }
    char msg[128];
    snprintf(msg, sizeof msg, "buffer of 10 bytes is too small: %zu needed", strlen(t1) + 1);
    CHECK_ERR(pt_vehicle_to_json(t2, 10, &needed, a), PT_E_BUFFER_TOO_SMALL, msg);
    CHECK(needed == strlen(t1) + 1);
    pt_vehicle_free(a);
    pt_vehicle_free(b);
}

static void test_round_trip(void)
{
    round_trip(paper000);
    round_trip(hetv);
    round_trip("{\"type\": \"vehicle\", \"mass_kg\": 1000, \"wheel_radius_m\": 0.3, \"grade\": 0.01,"
               " \"coast_down\": {\"a_n\": 100, \"b_n_s_m\": 2.5, \"c_n_s2_m2\": 0.4}, \"rotating_mass_factor\": 1.05}");
    round_trip("{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30,"
               " \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015, \"wheel_radius_m\": 0.32,"
               " \"driven_axle\": \"rear\", \"driven_axle_load_fraction\": 0.45, \"cg_height_m\": 0.5,"
               " \"wheelbase_m\": 2.7, \"adhesion_coefficient\": 0.7, \"wheel_inertia_kg_m2\": 3}");
    char line[512];
    size_t needed;
    CHECK_OK(pt_check_json(line, sizeof line, &needed, paper000, strlen(paper000)));
    CHECK(strcmp(line, "vehicle: wheeled, 1500 kg (equivalent 1500 kg), wheel radius 0.32 m, road load "
                       "220.65 + 0.397353 v^2 N (C_D 0.3, A 2.2 m^2, f 0.015), adhesion 0.8 on all wheels") == 0);
    CHECK_OK(pt_check_json(line, sizeof line, &needed, hetv, strlen(hetv)));
    CHECK(strcmp(line, "vehicle: tracked, 13850 kg (equivalent 16620 kg), tread 2.5 m, track length 3.3 m, "
                       "sprocket radius 0.26 m, drag 3.70805 N/(m/s)^2 (C_D 1.1, A 5.5 m^2, f 0.07), 3 terrains (hard, soft, grip)") == 0);
}

static void bad(const char *json, pt_status status, const char *msg)
{
    pt_vehicle *v = (pt_vehicle *)&v; /* must come back NULL */
    CHECK_ERR(pt_vehicle_new_from_json(&v, json, strlen(json)), status, msg);
    CHECK(v == NULL);
}

#define WHEELED_BASE "\"type\": \"vehicle\", \"mass_kg\": 1500, \"wheel_radius_m\": 0.32"
#define CDAF "\"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015"

static void test_bad_inputs(void)
{
    bad("{" WHEELED_BASE ", " CDAF ", \"coast_down\": {\"a_n\": 1, \"c_n_s2_m2\": 0.4}}", PT_E_SCHEMA,
        "/coast_down: give either coast_down or drag_coefficient, frontal_area_m2 and "
        "rolling_resistance_coefficient, not both (found \"drag_coefficient\")");
    bad("{" WHEELED_BASE ", \"coast_down\": {\"a_n\": 1}}", PT_E_SCHEMA,
        "/coast_down/c_n_s2_m2: required key is missing (or give c_lbf_per_mph2)");
    bad("{" WHEELED_BASE ", \"coast_down\": {\"a_n\": 1, \"a_lbf\": 1, \"c_n_s2_m2\": 0.4}}", PT_E_SCHEMA,
        "/coast_down/a_lbf: give either a_n or a_lbf, not both");
    /* B < 0 deep enough that the force dips below 0: A - B^2/(4C) at v* = -B/(2C) */
    bad("{" WHEELED_BASE ", \"coast_down\": {\"a_n\": 100, \"b_n_s_m\": -20, \"c_n_s2_m2\": 0.5}}", PT_E_RANGE,
        "/coast_down: the road load A + B v + C v^2 must be positive from 0 to 250 km/h (valid_to_kmh), but it is "
        "-100 N at 72 km/h");
    /* C < 0: negative at the top of the stated speed range, 100 - 0.1 * 50^2 = -150 N at 180 km/h */
    bad("{" WHEELED_BASE ", \"coast_down\": {\"a_n\": 100, \"c_n_s2_m2\": -0.1, \"valid_to_kmh\": 180}}",
        PT_E_RANGE,
        "/coast_down: the road load A + B v + C v^2 must be positive from 0 to 180 km/h (valid_to_kmh), but it is "
        "-150 N at 180 km/h");
    bad("{" WHEELED_BASE ", \"coast_down\": {\"a_n\": 0, \"c_n_s2_m2\": 0.4}}", PT_E_RANGE,
        "/coast_down: the road load A + B v + C v^2 must be positive from 0 to 250 km/h (valid_to_kmh), but it is "
        "0 N at 0 km/h");
    bad("{\"type\": \"vehicle\", \"mass_kg\": 0, \"wheel_radius_m\": 0.32, " CDAF "}", PT_E_RANGE,
        "/mass_kg: expected a number in (0, 1000000], got 0");
    bad("{\"type\": \"vehicle\", \"mass_kg\": 1500, " CDAF "}", PT_E_SCHEMA,
        "/wheel_radius_m: required key is missing (expected a number in [0.05, 5])");
    bad("{" WHEELED_BASE ", " CDAF ", \"rotating_mass_factor\": 1.1, \"wheel_inertia_kg_m2\": 2}", PT_E_SCHEMA,
        "/rotating_mass_factor: give either rotating_mass_factor or wheel/driveline inertias, not both (found "
        "\"wheel_inertia_kg_m2\")");
    bad("{" WHEELED_BASE ", " CDAF ", \"rotating_mass_factor\": 0.9}", PT_E_RANGE,
        "/rotating_mass_factor: expected a number in [1, 3], got 0.9");
    bad("{" WHEELED_BASE ", " CDAF ", \"driven_axle_load_fraction\": 0.6}", PT_E_SCHEMA,
        "/driven_axle_load_fraction: only with \"driven_axle\": \"front\" or \"rear\" (with all wheels driven "
        "the whole weight is on driven wheels)");
    bad("{" WHEELED_BASE ", " CDAF ", \"driven_axle\": \"front\"}", PT_E_SCHEMA,
        "/driven_axle_load_fraction: required key is missing (expected a number in (0, 1))");
    bad("{" WHEELED_BASE ", " CDAF ", \"driven_axle\": \"front\", \"driven_axle_load_fraction\": 0.6,"
        " \"cg_height_m\": 0.5}",
        PT_E_SCHEMA, "/wheelbase_m: required key is missing (cg_height_m and wheelbase_m come together)");
    bad("{" WHEELED_BASE ", " CDAF ", \"driven_axle\": \"rear\", \"driven_axle_load_fraction\": 0.5,"
        " \"cg_height_m\": 2, \"wheelbase_m\": 2, \"adhesion_coefficient\": 1.2}",
        PT_E_RANGE, "/cg_height_m: adhesion_coefficient * cg_height_m / wheelbase_m must be < 1 for rear-wheel "
                    "drive, got 1.2");
    bad("{" WHEELED_BASE ", " CDAF ", \"body\": \"hover\"}", PT_E_RANGE,
        "/body: expected one of \"wheeled\", \"tracked\", got \"hover\"");
    bad("{" WHEELED_BASE ", " CDAF ", \"type\": \"engine\"}", PT_E_SCHEMA, "/type: duplicate key");
    bad("{\"type\": \"engine\", \"mass_kg\": 1500, \"wheel_radius_m\": 0.32, " CDAF "}", PT_E_SCHEMA,
        "/type: expected \"vehicle\", got \"engine\"");
    bad("{" WHEELED_BASE ", " CDAF ", \"drag_coefficent\": 0.3}", PT_E_SCHEMA,
        "/drag_coefficent: unknown key (did you mean \"drag_coefficient\"?)");
    bad("{" WHEELED_BASE ", " CDAF ", \"grade\": 2}", PT_E_RANGE, "/grade: expected a number in [-1, 1], got 2");
    /* tracked */
    const char *tb = "\"type\": \"vehicle\", \"body\": \"tracked\", \"mass_kg\": 13850, \"sprocket_radius_m\": 0.26,"
                     " \"drag_coefficient\": 1.1, \"frontal_area_m2\": 5.5, \"rolling_resistance_coefficient\": 0.07,"
                     " \"tread_m\": 2.5, \"track_contact_length_m\": 3.3, \"cg_height_m\": 1";
    char json[1024];
    snprintf(json, sizeof json, "{%s}", tb);
    bad(json, PT_E_SCHEMA, "/terrains: required key is missing (expected an array of 1 to 16 terrain objects)");
    snprintf(json, sizeof json, "{%s, \"terrains\": []}", tb);
    bad(json, PT_E_RANGE, "/terrains: expected an array of 1 to 16 terrain objects, got 0");
    snprintf(json, sizeof json,
             "{%s, \"terrains\": [{\"name\": \"a\", \"lateral_resistance_max\": 0.5},"
             " {\"name\": \"a\", \"lateral_resistance_max\": 0.6}]}",
             tb);
    bad(json, PT_E_SCHEMA, "/terrains/1/name: duplicate terrain name \"a\" (also terrain 0)");
    snprintf(json, sizeof json, "{%s, \"terrains\": [{\"name\": \"a\", \"compaction_resistance_n\": -5}]}", tb);
    bad(json, PT_E_RANGE, "/terrains/0/compaction_resistance_n: expected a number >= 0, got -5");
    snprintf(json, sizeof json, "{%s, \"terrains\": [{\"name\": \"a\"}]}", tb);
    bad(json, PT_E_SCHEMA, "/terrains/0/lateral_resistance_max: required key is missing (expected a number in (0, 2])");
    snprintf(json, sizeof json,
             "{%s, \"coast_down\": {\"a_n\": 1, \"c_n_s2_m2\": 1}, \"terrains\": [{\"name\": \"a\","
             " \"lateral_resistance_max\": 0.5}]}",
             tb);
    bad(json, PT_E_SCHEMA,
        "/coast_down: not available for a tracked body (give drag_coefficient, frontal_area_m2, "
        "rolling_resistance_coefficient and terrains)");
    bad("{\"type\": \"vehicle\", \"body\": \"tracked\", \"mass_kg\": 13850, \"wheel_radius_m\": 0.3}", PT_E_SCHEMA,
        "/sprocket_radius_m: required key is missing (expected a number in [0.05, 5])");
    double x;
    pt_vehicle *v = make(paper000);
    CHECK_ERR(pt_vehicle_param(&x, v, "mass"), PT_E_NOT_FOUND,
              "vehicle: no parameter named \"mass\" (available: \"mass_kg\", \"equivalent_mass_kg\", "
              "\"drive_radius_m\", \"grade\", \"adhesion_coefficient\", \"aero_n_s2_m2\", \"roll_a_n\", "
              "\"roll_b_n_s_m\", \"roll_c_n_s2_m2\", \"terrain_count\")");
    /* the id form reads the same property as the name of its list entry */
    for (size_t k = 0; k < pt_param_count(PT_FAMILY_VEHICLE_PARAM); ++k) {
        double by_id = -1.0, by_name = -2.0;
        CHECK_OK(pt_vehicle_param_of(&by_id, v, (pt_vehicle_param_id)k));
        CHECK_OK(pt_vehicle_param(&by_name, v, pt_param_name(PT_FAMILY_VEHICLE_PARAM, k)));
        CHECK(by_id == by_name);
    }
    CHECK(pt_param_count(PT_FAMILY_VEHICLE_PARAM) == PT_VEHICLE_PARAM_COUNT);
    double m_kg = 0.0;
    CHECK_OK(pt_vehicle_param_of(&m_kg, v, PT_VEHICLE_MASS_KG));
    CHECK(m_kg == 1500.0); /* paper000: "mass_kg": 1500 */
    CHECK_ERR(pt_vehicle_param_of(&x, v, PT_VEHICLE_PARAM_COUNT), PT_E_INVALID_ARG, "vehicle: no parameter with id 10");
    int32_t id;
    CHECK_ERR(pt_vehicle_terrain_id(&id, v, "hard"), PT_E_UNSUPPORTED, "vehicle: terrains need \"body\": \"tracked\"");
    pt_vehicle_free(v);
    pt_vehicle_free(NULL);
    v = (pt_vehicle *)&v;
    CHECK_ERR(pt_vehicle_new_from_file(&v, "/nonexistent/car.json"), PT_E_IO,
              "/nonexistent/car.json: cannot open: No such file or directory");
    CHECK(v == NULL);
    CHECK_ERR(pt_vehicle_new_from_json(NULL, "{}", 2), PT_E_INVALID_ARG, "vehicle: out is NULL");
}

int main(void)
{
    test_paper000_forces();
    test_paper001_inertia();
    test_coast_down_equivalence();
    test_coast_down_any_sign_and_epa_units();
    test_speed_dependent_rolling();
    test_dynamic_factor();
    test_adhesion();
    test_arrays_match_points();
    test_tracked_hand_calculation();
    test_tracked_symmetry_and_limits();
    test_tracked_straight_matches_inline();
    test_tracked_feasibility();
    test_round_trip();
    test_bad_inputs();
    return pt_test_done("vehicle");
}
