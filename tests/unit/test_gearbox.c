/* Gearbox: paper 000 and paper 002 hand calculations, power conservation in
 * both power-flow directions, round trips, the shift map's hysteresis, JSON
 * round trip and bad inputs with their exact messages. */
#include <stdlib.h>

#include "components/gearbox.h"
#include "pt_test.h"

#define PI 3.14159265358979323846

static pt_gearbox *make(const char *json)
{
    pt_gearbox *g = NULL;
    pt_status s = pt_gearbox_new_from_json(&g, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "make: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK && g != NULL);
    return g;
}

/* Paper 000 Table 1: i1 = 3.5, i2 = 1.8, i0 = 4.1, r = 0.32 m. */
static void test_paper000_two_speed(void)
{
    pt_gearbox *g = make("{\"type\": \"gearbox\", \"ratios\": [3.5, 1.8], \"final_drive_ratio\": 4.1}");
    if (!g) return;
    CHECK(pt_gearbox_gear_count(g) == 2);
    double i1, i2;
    CHECK_OK(pt_gearbox_ratio(&i1, g, 1));
    CHECK_OK(pt_gearbox_ratio(&i2, g, 2));
    CHECK_REL(i1, 14.35, 1e-15); /* 3.5 * 4.1 */
    CHECK_REL(i2, 7.38, 1e-15);  /* 1.8 * 4.1 */
    /* 100 km/h on 0.32 m wheels: w_wheel = 27.777.../0.32 = 86.8056 rad/s;
     * motor: 86.8056 * 14.35 = 1245.66 rad/s (11895.17 rpm) in 1st,
     * 86.8056 * 7.38 = 640.625 rad/s (6117.5 rpm) in 2nd. */
    double w_wheel = 100.0 / 3.6 / 0.32, w, t;
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, w_wheel, 0.0));
    CHECK_NEAR(w, 1245.6597222222222, 1e-9);
    CHECK_NEAR(w * 60.0 / (2.0 * PI), 11895.17, 0.01);
    CHECK_OK(pt_gearbox_input(&w, &t, g, 2, w_wheel, 0.0));
    CHECK_NEAR(w, 640.625, 1e-9);
    CHECK_NEAR(w * 60.0 / (2.0 * PI), 6117.5, 0.05);
    /* The README's note on paper 000 Table 2: the motor's 8000 rpm in 2nd
     * gear is 837.76 rad/s / 7.38 * 0.32 m = 36.33 m/s = 130.77 km/h, not 180.87. */
    double w_out;
    CHECK_OK(pt_gearbox_output(&w_out, &t, g, 2, 8000.0 * 2.0 * PI / 60.0, 0.0));
    CHECK_NEAR(w_out * 0.32 * 3.6, 130.77, 0.01);
    /* efficiency defaults to 1: torque scales with the ratio exactly */
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 10.0, 1435.0));
    CHECK_NEAR(t, 100.0, 1e-12);
    pt_gearbox_free(g);
}

/* Paper 002: 5 gears 4.428/2.087/1.406/0.944/0.647 at a constant 0.95. */
static void test_paper002_five_speed(void)
{
    pt_gearbox *g = make("{\"type\": \"gearbox\", \"ratios\": [4.428, 2.087, 1.406, 0.944, 0.647],"
                         " \"efficiency\": 0.95}");
    if (!g) return;
    const double r[5] = {4.428, 2.087, 1.406, 0.944, 0.647};
    CHECK(pt_gearbox_gear_count(g) == 5);
    for (int k = 0; k < 5; ++k) {
        double w_in, t_in, ef, er;
        CHECK_OK(pt_gearbox_efficiency(&ef, &er, g, k + 1));
        CHECK(ef == 0.95 && er == 0.95);
        /* driving: carrier at 100 rad/s needing 1000 N m (eq. 20) */
        CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, k + 1, 100.0, 1000.0));
        CHECK_REL(w_in, 100.0 * r[k], 1e-15);
        CHECK_REL(t_in, 1000.0 / (r[k] * 0.95), 1e-15);
        CHECK_REL(t_in * w_in * 0.95, 1000.0 * 100.0, 1e-12); /* P_out = eta P_in */
        /* braking through the gearbox: the input receives eta P_out */
        CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, k + 1, 100.0, -1000.0));
        CHECK_REL(t_in, -1000.0 * 0.95 / r[k], 1e-15);
        CHECK_REL(t_in * w_in, 0.95 * -1000.0 * 100.0, 1e-12);
    }
    /* 3rd gear by hand: w_in = 140.6 rad/s, T_in = 1000/(1.406*0.95) = 748.67 N m */
    double w_in, t_in;
    CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, 3, 100.0, 1000.0));
    CHECK_NEAR(w_in, 140.6, 1e-12);
    CHECK_NEAR(t_in, 748.6712, 1e-4);
    pt_gearbox_free(g);
}

/* Loss = P_in - P_out >= 0 in all four quadrants, with a separate reverse
 * efficiency and a final drive efficiency; round trips are exact to 1e-12. */
static void test_power_flow_and_round_trip(void)
{
    pt_gearbox *g = make("{\"ratios\": [3, 2, 1], \"final_drive_ratio\": 3.5, \"efficiency\": [0.9, 0.95, 0.97],"
                         " \"efficiency_reverse\": [0.85, 0.9, 0.93], \"final_drive_efficiency\": 0.98}");
    if (!g) return;
    const double ef[3] = {0.9 * 0.98, 0.95 * 0.98, 0.97 * 0.98}, er[3] = {0.85 * 0.98, 0.9 * 0.98, 0.93 * 0.98};
    const double ws[4] = {50.0, 50.0, -50.0, -50.0}, ts[4] = {200.0, -200.0, -200.0, 200.0};
    for (int k = 0; k < 3; ++k)
        for (int q = 0; q < 4; ++q) {
            double w_in, t_in, w_out, t_out;
            CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, k + 1, ws[q], ts[q]));
            double p_out = ws[q] * ts[q], p_in = w_in * t_in;
            CHECK(p_in - p_out >= 0.0);                          /* never creates energy */
            if (p_out > 0.0) CHECK_REL(p_out, ef[k] * p_in, 1e-12); /* input drives */
            else CHECK_REL(p_in, er[k] * p_out, 1e-12);          /* output drives */
            CHECK_OK(pt_gearbox_output(&w_out, &t_out, g, k + 1, w_in, t_in));
            CHECK_REL(w_out, ws[q], 1e-12);
            CHECK_REL(t_out, ts[q], 1e-12);
        }
    /* standing start: zero speed with positive torque counts as driving */
    double w_in, t_in;
    CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, 1, 0.0, 100.0));
    CHECK(w_in == 0.0);
    CHECK_REL(t_in, 100.0 / (10.5 * ef[0]), 1e-15);
    CHECK_OK(pt_gearbox_input(&w_in, &t_in, g, 1, 0.0, -100.0));
    CHECK_REL(t_in, -100.0 * er[0] / 10.5, 1e-15);
    double in;
    CHECK_OK(pt_gearbox_inertia(&in, g, 2));
    CHECK(in == 0.0);
    pt_gearbox_free(g);
}

static void test_arrays(void)
{
    pt_gearbox *g = make("{\"ratios\": [4.428, 2.087, 1.406, 0.944, 0.647], \"efficiency\": 0.95,"
                         " \"inertia_kg_m2\": [0.5, 0.4, 0.3, 0.2, 0.1]}");
    if (!g) return;
    enum { N = 7 };
    const int32_t gears[N] = {1, 2, 3, 4, 5, 3, 1};
    const double w[N] = {10, 20, 30, 40, 50, -30, 0}, t[N] = {100, -50, 300, 0, 12.5, 300, -7};
    double wi[N], ti[N], wo[N], to[N];
    CHECK_OK(pt_gearbox_input_array(wi, ti, g, gears, w, t, N));
    CHECK_OK(pt_gearbox_output_array(wo, to, g, gears, wi, ti, N));
    for (int k = 0; k < N; ++k) {
        double a, b;
        CHECK_OK(pt_gearbox_input(&a, &b, g, gears[k], w[k], t[k]));
        CHECK(a == wi[k] && b == ti[k]); /* the same code path */
        CHECK_NEAR(wo[k], w[k], 1e-12 * fabs(w[k]));
        CHECK_NEAR(to[k], t[k], 1e-12 * fabs(t[k]));
    }
    double in;
    CHECK_OK(pt_gearbox_inertia(&in, g, 4));
    CHECK(in == 0.2);
    /* a bad point is reported by index, the others are still computed */
    const int32_t bad_gears[3] = {1, 6, 2};
    const double w3[3] = {10, 10, NAN}, t3[3] = {1, 1, 1};
    CHECK_ERR(pt_gearbox_input_array(wi, ti, g, bad_gears, w3, t3, 3), PT_E_RANGE,
              "gearbox: point 1: gear 6 does not exist (gears 1 to 5)");
    CHECK(wi[0] == 10 * 4.428 && wi[1] == 0.0 && wi[2] == 0.0 && ti[2] == 0.0);
    const int32_t ok_gears[3] = {1, 1, 2};
    CHECK_ERR(pt_gearbox_output_array(wi, ti, g, ok_gears, w3, t3, 3), PT_E_RANGE,
              "gearbox: point 2: w_in = nan is not finite");
    CHECK_OK(pt_gearbox_input_array(NULL, NULL, g, NULL, NULL, NULL, 0));
    pt_gearbox_free(g);
}

/* Shift map with lines in output speed: up 1->2 at 20 (load 0) .. 40 rad/s
 * (load 1), down 2->1 at 15 .. 25; up 2->3 at 40 .. 70, down 3->2 at 30 .. 45. */
static const char *shift_json =
    "{\"type\": \"gearbox\", \"ratios\": [3, 2, 1.2], \"final_drive_ratio\": 4,"
    " \"shift_map\": {\"speed\": \"output\", \"load\": [0, 1],"
    " \"upshift_rad_s\": [[20, 40], [40, 70]], \"downshift_rad_s\": [[15, 25], [30, 45]]}}";

static void test_shift_map(void)
{
    pt_gearbox *g = make(shift_json);
    if (!g) return;
    int32_t gear;
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 19.9, 0.0));
    CHECK(gear == 1);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 20.1, 0.0));
    CHECK(gear == 2);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 29.9, 0.5)); /* up line at load 0.5: 30 */
    CHECK(gear == 1);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 30.1, 0.5));
    CHECK(gear == 2);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 80.0, 0.5)); /* skips to 3rd (up 2->3 at 55) */
    CHECK(gear == 3);
    CHECK_OK(pt_gearbox_shift(&gear, g, 3, 10.0, 0.0)); /* and back down to 1st */
    CHECK(gear == 1);
    CHECK_OK(pt_gearbox_shift(&gear, g, 2, 17.0, 0.0)); /* between the lines: hold */
    CHECK(gear == 2);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 17.0, 0.0));
    CHECK(gear == 1);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, -25.0, 0.0)); /* reversing: |w| */
    CHECK(gear == 2);
    CHECK_OK(pt_gearbox_shift(&gear, g, 1, 25.0, 7.0)); /* load clamped to 1: up at 40 */
    CHECK(gear == 1);

    /* No hunting: at any constant speed and load, the selected gear is a
     * fixed point of the map, from every starting gear. */
    int moved = 0;
    for (int i = 0; i <= 400; ++i)
        for (int j = 0; j <= 10; ++j)
            for (int32_t g0 = 1; g0 <= 3; ++g0) {
                double w = 0.25 * i, load = 0.1 * j;
                int32_t g1, g2;
                pt_gearbox_shift(&g1, g, g0, w, load);
                pt_gearbox_shift(&g2, g, g1, w, load);
                if (g2 != g1) ++moved;
            }
    CHECK(moved == 0);

    /* A slow ramp up and down at load 0: exactly 2 upshifts at 20 and 40
     * rad/s and 2 downshifts at 30 and 15 rad/s (hysteresis band). */
    int32_t cur = 1;
    int ups = 0, downs = 0;
    double up_at[2] = {0, 0}, down_at[2] = {0, 0};
    for (int i = 0; i <= 1000; ++i) {
        double w = i / 20.0;
        int32_t next;
        pt_gearbox_shift(&next, g, cur, w, 0.0);
        if (next > cur && ups < 2) up_at[ups++] = w;
        cur = next;
    }
    for (int i = 1000; i >= 0; --i) {
        double w = i / 20.0;
        int32_t next;
        pt_gearbox_shift(&next, g, cur, w, 0.0);
        if (next < cur && downs < 2) down_at[downs++] = w;
        cur = next;
    }
    CHECK(ups == 2 && downs == 2 && cur == 1);
    CHECK_NEAR(up_at[0], 20.05, 1e-9);
    CHECK_NEAR(up_at[1], 40.05, 1e-9);
    CHECK_NEAR(down_at[0], 29.95, 1e-9);
    CHECK_NEAR(down_at[1], 14.95, 1e-9);

    CHECK_ERR(pt_gearbox_shift(&gear, g, 4, 10.0, 0.0), PT_E_RANGE, "gearbox: gear 4 does not exist (gears 1 to 3)");
    CHECK(gear == 3);
    CHECK_ERR(pt_gearbox_shift(&gear, g, 2, NAN, 0.0), PT_E_RANGE, "gearbox: w_out = nan is not finite");
    CHECK_ERR(pt_gearbox_shift(&gear, g, 2, 1.0, INFINITY), PT_E_RANGE, "gearbox: load = inf is not finite");
    pt_gearbox_free(g);

    g = make("{\"ratios\": [2, 1]}");
    CHECK_ERR(pt_gearbox_shift(&gear, g, 1, 10.0, 0.5), PT_E_UNSUPPORTED, "gearbox: no shift_map was given");
    CHECK(gear == 1);
    pt_gearbox_free(g);
}

/* Lines given in input speed are the same map as output-speed lines
 * divided by the total ratio of the gear they are read in. */
static void test_shift_map_input_speed(void)
{
    /* total ratios 12, 8, 4.8: up 1->2 at 240..480 rad/s of input = 20..40
     * output; down 2->1 at 120..200 input in 2nd = 15..25 output, ... */
    pt_gearbox *a = make(shift_json);
    pt_gearbox *b = make("{\"ratios\": [3, 2, 1.2], \"final_drive_ratio\": 4,"
                         " \"shift_map\": {\"speed\": \"input\", \"load\": [0, 1],"
                         " \"upshift_rad_s\": [[240, 480], [320, 560]],"
                         " \"downshift_rad_s\": [[120, 200], [144, 216]]}}");
    if (!a || !b) return;
    int diff = 0;
    for (int i = 0; i <= 300; ++i)
        for (int j = 0; j <= 4; ++j)
            for (int32_t g0 = 1; g0 <= 3; ++g0) {
                int32_t ga, gb;
                double w = 0.3 * i + 0.01, load = 0.25 * j;
                pt_gearbox_shift(&ga, a, g0, w, load);
                pt_gearbox_shift(&gb, b, g0, w, load);
                if (ga != gb) ++diff;
            }
    CHECK(diff == 0);
    pt_gearbox_free(a);
    pt_gearbox_free(b);
}

static void test_json_round_trip(void)
{
    const char *docs[] = {
        shift_json,
        "{\"ratios\": [3, 2, 1], \"final_drive_ratio\": 3.5, \"efficiency\": [0.9, 0.95, 0.97],"
        " \"efficiency_reverse\": 0.9, \"final_drive_efficiency\": 0.98, \"inertia_kg_m2\": [0.1, 0.2, 0.3],"
        " \"notes\": \"documentation keys are ignored\"}",
        "{\"ratios\": [1]}",
    };
    for (size_t d = 0; d < sizeof docs / sizeof docs[0]; ++d) {
        pt_gearbox *g = make(docs[d]), *h = NULL;
        if (!g) continue;
        char a[4096], b[4096];
        size_t na, nb;
        CHECK_OK(pt_gearbox_to_json(a, sizeof a, &na, g));
        CHECK_OK(pt_gearbox_new_from_json(&h, a, strlen(a)));
        CHECK_OK(pt_gearbox_to_json(b, sizeof b, &nb, h));
        CHECK(strcmp(a, b) == 0 && na == nb);
        for (int32_t k = 1; k <= pt_gearbox_gear_count(g); ++k) {
            double w1, t1, w2, t2;
            pt_gearbox_input(&w1, &t1, g, k, 33.3, -123.4);
            pt_gearbox_input(&w2, &t2, h, k, 33.3, -123.4);
            CHECK(w1 == w2 && t1 == t2);
        }
        char small[8];
        CHECK(pt_gearbox_to_json(small, sizeof small, &nb, g) == PT_E_BUFFER_TOO_SMALL && nb == na);
        pt_gearbox_free(g);
        pt_gearbox_free(h);
    }
}

static void test_check_and_builtin(void)
{
    char line[256];
    size_t needed;
    const char *doc = "{\"type\": \"gearbox\", \"ratios\": [4.428, 2.087, 1.406, 0.944, 0.647], \"efficiency\": 0.95}";
    CHECK_OK(pt_check_json(line, sizeof line, &needed, doc, strlen(doc)));
    CHECK(strcmp(line, "gearbox: 5 gears, ratios 4.428 to 0.647, final drive 1 (top gear overall 0.647), efficiency 0.95") == 0);
    pt_gearbox *g = NULL;
    CHECK_OK(pt_gearbox_new_builtin(&g, "gearbox_5speed_paper002"));
    double ratio;
    if (g) {
        CHECK_OK(pt_gearbox_ratio(&ratio, g, 5));
        CHECK(ratio == 0.647);
    }
    pt_gearbox_free(g);
    CHECK_OK(pt_gearbox_new_builtin(&g, "gearbox_2speed_paper000"));
    if (g) {
        CHECK_OK(pt_gearbox_ratio(&ratio, g, 1));
        CHECK_REL(ratio, 14.35, 1e-15);
    }
    pt_gearbox_free(g);
}

static void expect_bad(const char *json, pt_status status, const char *msg)
{
    pt_gearbox *g = (pt_gearbox *)1;
    CHECK_ERR(pt_gearbox_new_from_json(&g, json, strlen(json)), status, msg);
    CHECK(g == NULL);
}

static void test_bad_inputs(void)
{
    expect_bad("{\"type\": \"gearbox\"}", PT_E_SCHEMA, "/ratios: required key is missing (expected an array of numbers)");
    expect_bad("{\"ratios\": [3.5, 4]}", PT_E_RANGE,
               "/ratios/1: expected a number < 3.5 (ratios from 1st gear must be strictly decreasing), got 4");
    expect_bad("{\"ratios\": [3.5, -1]}", PT_E_RANGE, "/ratios/1: expected a number in (0, 1000], got -1");
    expect_bad("{\"ratios\": []}", PT_E_RANGE, "/ratios: expected at least 1 number, got 0");
    expect_bad("{\"ratios\": [3, 2], \"efficiency\": 1.2}", PT_E_RANGE, "/efficiency: expected a number in (0, 1], got 1.2");
    expect_bad("{\"ratios\": [3, 2], \"efficiency\": [0.9]}", PT_E_SCHEMA,
               "/efficiency: expected 2 numbers (one per gear), got 1");
    expect_bad("{\"ratios\": [3, 2], \"efficiency\": \"high\"}", PT_E_SCHEMA,
               "/efficiency: expected a number in (0, 1] or an array of 2 (one per gear), got a string");
    expect_bad("{\"ratios\": [3, 2], \"final_drive\": 4}", PT_E_SCHEMA,
               "/final_drive: unknown key (expected one of: type, ratios, final_drive_ratio, final_drive_efficiency, "
               "efficiency, efficiency_reverse, inertia_kg_m2, drag_torque_nm, drag_torque_nm_per_rad_s, torque_converter, cvt, shift_map)");
    expect_bad("{\"type\": \"clutch\", \"ratios\": [3, 2]}", PT_E_SCHEMA, "/type: expected \"gearbox\", got \"clutch\"");
    expect_bad("{\"ratios\": [3], \"shift_map\": {}}", PT_E_SCHEMA, "/shift_map: a gearbox with 1 gear has no shifts");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"wheel\"}}", PT_E_RANGE,
               "/shift_map/speed: expected one of \"input\", \"output\", got \"wheel\"");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"output\", \"load\": [0, 1],"
               " \"upshift_rad_s\": [[20, 40]], \"downshift_rad_s\": [[15, 45]]}}",
               PT_E_RANGE,
               "/shift_map/downshift_rad_s/0/1: expected a number < 40 (the downshift 2->1 must lie below the "
               "upshift 1->2 at load 1), got 45");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"input\", \"load\": [0, 1],"
               " \"upshift_rad_s\": [[300, 600]], \"downshift_rad_s\": [[150, 400]]}}",
               PT_E_RANGE,
               "/shift_map/downshift_rad_s/0/1: expected a number < 400 (the downshift 2->1 must lie below the "
               "upshift 1->2 at load 1), got 400");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"output\", \"load\": [0, 1],"
               " \"upshift_rad_s\": [[20, 40], [50, 60]], \"downshift_rad_s\": [[15, 25]]}}",
               PT_E_SCHEMA, "/shift_map/upshift_rad_s: expected 1 rows (one per gear change point), got 2");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"output\", \"load\": [0, 1.5],"
               " \"upshift_rad_s\": [[20, 40]], \"downshift_rad_s\": [[15, 25]]}}",
               PT_E_RANGE, "/shift_map/load/1: expected a number in [0, 1], got 1.5");
    expect_bad("{\"ratios\": [3, 2], \"shift_map\": {\"speed\": \"output\", \"load\": [0, 1],"
               " \"upshift_rad_s\": [[20, 40]], \"downshift_rad_s\": [[15, 25]], \"extra\": 1}}",
               PT_E_SCHEMA, "/shift_map/extra: unknown key (expected one of: speed, load, upshift_rad_s, downshift_rad_s)");

    pt_gearbox *g = make("{\"ratios\": [3, 2]}");
    double a, b;
    CHECK_ERR(pt_gearbox_ratio(&a, g, 0), PT_E_RANGE, "gearbox: gear 0 does not exist (gears 1 to 2)");
    CHECK(a == 0.0);
    CHECK_ERR(pt_gearbox_input(&a, &b, g, 1, INFINITY, 1.0), PT_E_RANGE, "gearbox: w_out = inf is not finite");
    CHECK(a == 0.0 && b == 0.0);
    CHECK_ERR(pt_gearbox_output(&a, &b, g, 2, 1.0, NAN), PT_E_RANGE, "gearbox: t_in = nan is not finite");
    CHECK_ERR(pt_gearbox_input(NULL, &b, g, 1, 1.0, 1.0), PT_E_INVALID_ARG, "pt_gearbox_input: NULL argument");
    CHECK(pt_gearbox_gear_count(NULL) == 0);
    pt_gearbox_free(g);
    pt_gearbox_free(NULL);
    CHECK_ERR(pt_gearbox_new_from_json(NULL, "{}", 2), PT_E_INVALID_ARG, "gearbox: out is NULL");
}

int main(void)
{
    test_paper000_two_speed();
    test_paper002_five_speed();
    test_power_flow_and_round_trip();
    test_arrays();
    test_shift_map();
    test_shift_map_input_speed();
    test_json_round_trip();
    test_check_and_builtin();
    test_bad_inputs();
    return pt_test_done("gearbox");
}
