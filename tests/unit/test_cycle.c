/* Drive cycles: the figures of the eight built-in cycles against the shared
 * data README (to its stated digits), resampling of an uneven trace against
 * hand values, BOM/CRLF/comments, every refusal with its exact message,
 * concatenation and repetition, energy consistency of the discretisation,
 * access functions, locale independence and JSON/CSV round trips. */
#include <locale.h>
#include <stdlib.h>

#include "pt_test.h"

#include "components/cycle.h"

static double fig(const pt_cycle *c, pt_cycle_figure_id id)
{
    double x = NAN;
    CHECK_OK(pt_cycle_figure(&x, c, id));
    return x;
}

static pt_cycle *builtin(const char *name)
{
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, name));
    return c;
}

/* Tolerances are half a unit of the last digit the README states (plus
 * 1e-9 for the decimal conversion). */
typedef struct expected {
    const char *name;
    double duration_s, distance_km, max_kmh, mean_kmh;
    size_t samples;
} expected;

static void test_builtin_figures(void)
{
    static const expected table[] = {
        {"UDDS", 1369, 11.9902, 91.25, 31.53, 1370},   {"FTP75", 1874, 17.7694, 91.25, 34.14, 1875},
        {"HWFET", 765, 16.5065, 96.40, 77.68, 766},    {"US06", 600, 12.8876, 129.23, 77.33, 601},
        {"NEDC", 1180, 11.0132, 120.00, 33.60, 1181},  {"WLTC_3b", 1800, 23.2663, 131.30, 46.53, 1801},
        {"JC08", 1204, 8.1594, 81.60, 24.40, 1205},    {"CLTC_P", 1800, 14.4797, 114.00, 28.96, 1801},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; ++i) {
        const expected *e = &table[i];
        pt_cycle *c = builtin(e->name);
        if (!c) continue;
        CHECK(strcmp(pt_cycle_name(c), e->name) == 0);
        CHECK(pt_cycle_sample_count(c) == e->samples);
        CHECK(fig(c, PT_CYCLE_DURATION_S) == e->duration_s);
        CHECK(fig(c, PT_CYCLE_STEP_S) == 1.0);
        CHECK(fig(c, PT_CYCLE_START_S) == 0.0);
        /* CLTC_P: 14479.75 m exactly; the README's 14.4797 is that value
         * truncated, so the half-unit tolerance is met with equality. */
        CHECK_NEAR(fig(c, PT_CYCLE_DISTANCE_M) / 1000.0, e->distance_km, 0.5e-4 + 1e-9);
        CHECK_NEAR(fig(c, PT_CYCLE_MAX_SPEED_M_S) * 3.6, e->max_kmh, 0.005 + 1e-9);
        CHECK_NEAR(fig(c, PT_CYCLE_MEAN_SPEED_M_S) * 3.6, e->mean_kmh, 0.005 + 1e-9);
        /* Kinetic energy per mass is exact over the steps:
         * sum a_k * vmean_k * dt = (v_end^2 - v_0^2)/2 = 0 (rest to rest). */
        double w = 0.0;
        for (size_t k = 0; k + 1 < c->n; ++k) w += c->accel_m_s2[k] * c->v_mean_m_s[k] * c->dt_s;
        CHECK_NEAR(w, 0.0, 1e-9);
        CHECK(c->speed_m_s[0] == 0.0 && c->speed_m_s[c->n - 1] == 0.0);
        pt_cycle_free(c);
    }

    /* EPA cycles: defined in 0.1 mph steps; the mph values come back exactly. */
    static const char *const epa[] = {"UDDS", "FTP75", "HWFET", "US06"};
    for (size_t i = 0; i < 4; ++i) {
        pt_cycle *c = builtin(epa[i]);
        if (!c) continue;
        double worst = 0.0;
        for (size_t k = 0; k < c->n; ++k) {
            double mph10 = c->speed_m_s[k] / 0.44704 * 10.0;
            double err = fabs(mph10 - round(mph10));
            worst = err > worst ? err : worst;
        }
        CHECK(worst < 1e-3); /* 4-decimal km/h rounding is < 3e-4 of 0.1 mph */
        pt_cycle_free(c);
    }

    /* README: UDDS 7.450 mi, 19.59 mph; US06 max 80.3 mph; HWFET max 59.9 mph. */
    pt_cycle *c = builtin("UDDS");
    CHECK_NEAR(fig(c, PT_CYCLE_DISTANCE_M) / 1609.344, 7.450, 0.0005);
    CHECK_NEAR(fig(c, PT_CYCLE_MEAN_SPEED_M_S) / 0.44704, 19.59, 0.005);
    CHECK_NEAR(fig(c, PT_CYCLE_MAX_SPEED_M_S) / 0.44704, 56.7, 5e-5 / 1.609344); /* km/h to 4 decimals */
    pt_cycle_free(c);
    c = builtin("US06");
    CHECK_NEAR(fig(c, PT_CYCLE_MAX_SPEED_M_S) / 0.44704, 80.3, 5e-5 / 1.609344);
    pt_cycle_free(c);

    /* JC08: idle 358 of 1205 samples = 29.7 % */
    c = builtin("JC08");
    CHECK_NEAR(fig(c, PT_CYCLE_IDLE_SHARE), 358.0 / 1205.0, 1e-15);
    CHECK_NEAR(fig(c, PT_CYCLE_IDLE_SHARE) * 100.0, 29.7, 0.05);
    pt_cycle_free(c);

    /* CLTC_P: 420 samples at 0 km/h, 408 one-second intervals at rest, 12
     * standstill periods of which 11 follow motion (the first is the start). */
    c = builtin("CLTC_P");
    CHECK_NEAR(fig(c, PT_CYCLE_IDLE_SHARE) * 1801.0, 420.0, 1e-9);
    CHECK(fig(c, PT_CYCLE_IDLE_TIME_S) == 408.0);
    CHECK(fig(c, PT_CYCLE_STOPS) == 11.0);
    /* mean speed while moving = distance / (1800 - 408) s */
    CHECK_NEAR(fig(c, PT_CYCLE_MEAN_MOVING_SPEED_M_S), 14479.75 / 1392.0, 1e-12);
    /* phases of GB/T 38146.1 (README): 2.4516 / 5.9054 / 6.1227 km */
    CHECK_NEAR(pt__cycle_distance_to(c, 674) / 1000.0, 2.4516, 0.5e-4);
    CHECK_NEAR((pt__cycle_distance_to(c, 1367) - pt__cycle_distance_to(c, 674)) / 1000.0, 5.9054, 0.5e-4);
    CHECK_NEAR((fig(c, PT_CYCLE_DISTANCE_M) - pt__cycle_distance_to(c, 1367)) / 1000.0, 6.1227, 0.5e-4);
    pt_cycle_free(c);

    /* WLTC_3b phases (README): 3.0945 / 4.7559 / 7.1617 / 8.2541 km */
    c = builtin("WLTC_3b");
    const size_t ends[] = {0, 589, 1022, 1477, 1800};
    const double km[] = {3.0945, 4.7559, 7.1617, 8.2541};
    for (int p = 0; p < 4; ++p)
        CHECK_NEAR((pt__cycle_distance_to(c, ends[p + 1]) - pt__cycle_distance_to(c, ends[p])) / 1000.0, km[p], 0.5e-4);
    pt_cycle_free(c);

    /* FTP75 bags (README): 5.7792 / 6.2110 / 5.7792 km */
    c = builtin("FTP75");
    CHECK_NEAR(pt__cycle_distance_to(c, 505) / 1000.0, 5.7792, 0.5e-4);
    CHECK_NEAR((pt__cycle_distance_to(c, 1369) - pt__cycle_distance_to(c, 505)) / 1000.0, 6.2110, 0.5e-4);
    CHECK_NEAR((pt__cycle_distance_to(c, 1874) - pt__cycle_distance_to(c, 1369)) / 1000.0, 5.7792, 0.5e-4);
    pt_cycle_free(c);

    /* NEDC: ECE x 4 = 4.0583 km, EUDC 6.9549 km, 62.59 km/h */
    c = builtin("NEDC");
    CHECK_NEAR(pt__cycle_distance_to(c, 780) / 1000.0, 4.0583, 0.5e-4);
    CHECK_NEAR((fig(c, PT_CYCLE_DISTANCE_M) - pt__cycle_distance_to(c, 780)) / 400.0 * 3.6, 62.59, 0.005);
    pt_cycle_free(c);

    CHECK_ERR(pt_cycle_new_builtin(&c, "WLTC"), PT_E_NOT_FOUND,
              "(root): no built-in cycle named \"WLTC\" (available: \"CLTC_P\", \"FTP75\", \"HWFET\", \"JC08\", "
              "\"NEDC\", \"UDDS\", \"US06\", \"WLTC_3b\")");
    CHECK(c == NULL);
}

static void round_trip(const pt_cycle *c);

static pt_cycle *csv(const char *text, double dt)
{
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_csv(&c, text, strlen(text), "test.csv", dt));
    return c;
}

static void test_resampling(void)
{
    /* Uneven times: grid t = 0..4 s. Hand values by linear interpolation:
     * t=1 on [0.5, 2]: f = 1/3, v = 1 + 3/3 = 2, grade 2 %, gear held 1;
     * t=3 on [2, 3.5]: f = 2/3, v = 4 - 3*2/3 = 2, grade 2 % * 1/3, gear 2. */
    const char *text = "time_s,speed_m_s,grade_pct,gear,terrain\n"
                       "0,0,0,1,0\n0.5,1,2,1,0\n2,4,2,2,1\n3.5,1,0,3,1\n4,0,0,3,2\n";
    pt_cycle *c = csv(text, 0);
    if (!c) return;
    CHECK(c->n == 5 && c->dt_s == 1.0 && strcmp(c->name, "test") == 0);
    const double v[] = {0, 2, 4, 2, 0}, g[] = {0, 0.02, 0.02, 0.02 / 3.0, 0};
    const int32_t gear[] = {1, 1, 2, 2, 3}, terr[] = {0, 0, 1, 1, 2};
    for (size_t k = 0; k < 5; ++k) {
        CHECK(c->time_s[k] == (double)k);
        CHECK_NEAR(c->speed_m_s[k], v[k], 1e-15);
        CHECK_NEAR(c->grade[k], g[k], 1e-17);
        CHECK(c->gear[k] == gear[k]);
        CHECK(c->terrain[k] == terr[k]);
    }
    /* steps: mean speeds 1, 3, 3, 1; accelerations 2, 2, -2, -2 */
    const double vm[] = {1, 3, 3, 1}, a[] = {2, 2, -2, -2};
    for (size_t k = 0; k < 4; ++k) {
        CHECK_NEAR(c->v_mean_m_s[k], vm[k], 1e-15);
        CHECK_NEAR(c->accel_m_s2[k], a[k], 1e-15);
        CHECK_NEAR(c->grade_mean[k], 0.5 * (g[k] + g[k + 1]), 1e-17);
    }
    CHECK_NEAR(fig(c, PT_CYCLE_DISTANCE_M), 8.0, 1e-14);
    CHECK_NEAR(fig(c, PT_CYCLE_MEAN_SPEED_M_S), 2.0, 1e-15);
    CHECK_NEAR(fig(c, PT_CYCLE_MAX_ACCEL_M_S2), 2.0, 1e-15);
    CHECK_NEAR(fig(c, PT_CYCLE_MAX_DECEL_M_S2), 2.0, 1e-15);
    /* PKE: (2^2 - 0) + (4^2 - 2^2) = 16 m^2/s^2 over 8 m */
    CHECK_NEAR(fig(c, PT_CYCLE_PKE_M_S2), 2.0, 1e-15);
    CHECK(fig(c, PT_CYCLE_STOPS) == 1.0);
    CHECK_NEAR(fig(c, PT_CYCLE_IDLE_SHARE), 0.4, 1e-15);
    CHECK(fig(c, PT_CYCLE_IDLE_TIME_S) == 0.0);
    CHECK_NEAR(fig(c, PT_CYCLE_MEAN_MOVING_SPEED_M_S), 2.0, 1e-15);
    pt_cycle_free(c);

    /* the same at dt = 0.5 s: t = 1.5 on [0.5, 2]: f = 2/3, v = 3 */
    c = csv(text, 0.5);
    if (c) {
        CHECK(c->n == 9);
        CHECK_NEAR(c->speed_m_s[3], 3.0, 1e-15);
        CHECK(c->speed_m_s[1] == 1.0); /* a node is reproduced exactly */
        CHECK(c->gear[3] == 1 && c->gear[4] == 2);
        pt_cycle_free(c);
    }

    /* a remainder shorter than dt is dropped: 0, 1, 2.5 -> grid 0, 1, 2 */
    c = csv("time_s,speed_m_s\n0,0\n1,2\n2.5,5\n", 1.0);
    if (c) {
        CHECK(c->n == 3);
        CHECK_NEAR(c->speed_m_s[2], 4.0, 1e-15);
        pt_cycle_free(c);
    }
    /* a start time other than 0 is kept */
    c = csv("time_s,speed_m_s\n10,0\n12,2\n", 1.0);
    if (c) {
        CHECK(c->n == 3 && c->time_s[0] == 10.0 && c->time_s[2] == 12.0);
        CHECK_NEAR(c->speed_m_s[1], 1.0, 1e-15);
        pt_cycle_free(c);
    }
}

static void test_csv_forms(void)
{
    /* BOM, CRLF, comments, blank lines, spaces around cells */
    pt_cycle *c = csv("\xEF\xBB\xBF# comment\r\ntime_s , speed_kmh\r\n\r\n0,0\r\n# inside\r\n1, 36\r\n2,0\r\n", 0);
    if (c) {
        CHECK(c->n == 3);
        CHECK_NEAR(c->speed_m_s[1], 10.0, 1e-14);
        CHECK(!c->has_grade && !c->gear && !c->terrain && !c->turn_radius_m);
        pt_cycle_free(c);
    }
    /* mph by the international mile, exact; grade as a fraction; turning radius */
    c = csv("time_s,speed_mph,grade,turn_radius_m\n0,0,0.01,0\n1,1,-0.02,12.5\n", 0);
    if (c) {
        CHECK(c->speed_m_s[1] == 0.44704);
        CHECK(c->grade[1] == -0.02 && c->has_grade);
        CHECK(c->turn_radius_m[1] == 12.5);
        pt_cycle_free(c);
    }
    /* numbers: signs, exponents, leading/trailing dot, quoted header names */
    c = csv("\"time_s\",\"speed_m_s\"\n+0,.5e1\n1.,5\n2,0\n", 0);
    if (c) {
        CHECK(c->speed_m_s[0] == 5.0 && c->speed_m_s[1] == 5.0);
        pt_cycle_free(c);
    }
    /* the built-in files carry a "# summary" first line that the loader skips */
    char text[256];
    size_t needed = 0;
    CHECK(pt_builtin_text(text, sizeof text, &needed, "cycle", "UDDS") == PT_E_BUFFER_TOO_SMALL);
    CHECK(needed > 10000);
}

static void test_locale(void)
{
    /* Under a decimal-comma locale (if installed) numbers still read with '.' */
    const char *loc = setlocale(LC_ALL, "de_DE.UTF-8");
    if (!loc) loc = setlocale(LC_ALL, "fr_FR.UTF-8");
    pt_cycle *c = csv("time_s,speed_m_s\n0,0.5\n1,1.25\n", 0);
    if (c) {
        CHECK(c->speed_m_s[0] == 0.5 && c->speed_m_s[1] == 1.25);
        char buf[256];
        size_t needed;
        CHECK_OK(pt_cycle_to_csv(buf, sizeof buf, &needed, c));
        CHECK(strstr(buf, "\n1,1.25\n") != NULL);
        pt_cycle_free(c);
    }
    if (loc) setlocale(LC_ALL, "C");
}

#define CSV_ERR(text, status, msg)                                                            \
    do {                                                                                      \
        pt_cycle *c_ = (pt_cycle *)1;                                                         \
        CHECK_ERR(pt_cycle_new_from_csv(&c_, text, sizeof text - 1, "cycle.csv", 0), status, msg); \
        CHECK(c_ == NULL);                                                                    \
    } while (0)

static void test_csv_refusals(void)
{
    CSV_ERR("time_s,speed_kmh\n0,0\n1,5\n2,-3\n", PT_E_RANGE, "cycle.csv:4: speed_kmh: expected a number in [0, 720], got -3");
    CSV_ERR("time_s,speed_kmh\n0,0\n1,5\n1,3\n", PT_E_RANGE, "cycle.csv:4: time_s: expected a number > 1 (time must increase), got 1");
    CSV_ERR("time_s,speed_kmh\n0,0\n2,5\n1.5,3\n", PT_E_RANGE, "cycle.csv:4: time_s: expected a number > 2 (time must increase), got 1.5");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,nan\n", PT_E_RANGE, "cycle.csv:3: speed_m_s: expected a number in [0, 200], got nan");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,1e999\n", PT_E_RANGE, "cycle.csv:3: speed_m_s: expected a number in [0, 200], got 1e999");
    CSV_ERR("time_s,speed_m_s\n0,0\ninf,1\n", PT_E_RANGE, "cycle.csv:3: time_s: expected a number in [-1e9, 1e9], got inf");
    CSV_ERR("time_s,speed_m_s\n0,0\n,1\n", PT_E_SCHEMA, "cycle.csv:3: time_s: missing value");
    CSV_ERR("time_s,speed_m_s\n0,0\n1\n", PT_E_PARSE, "cycle.csv:3: expected 2 cells (time_s, speed_m_s), got 1");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,2,3\n", PT_E_PARSE, "cycle.csv:3: expected 2 cells (time_s, speed_m_s), got 3");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,abc\n", PT_E_PARSE, "cycle.csv:3: speed_m_s: expected a number, got \"abc\"");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,1.5.2\n", PT_E_PARSE, "cycle.csv:3: speed_m_s: expected a number, got \"1.5.2\"");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,0x10\n", PT_E_PARSE, "cycle.csv:3: speed_m_s: expected a number, got \"0x10\"");
    CSV_ERR("# c\ntime_s,speed,x\n0,0,0\n", PT_E_SCHEMA,
            "cycle.csv:2: unknown column \"speed\" (expected one of: time_s, speed_kmh, speed_m_s, speed_mph, grade_pct, "
            "grade, gear, turn_radius_m, terrain)");
    CSV_ERR("time_s,speed_m_s,time_s\n", PT_E_SCHEMA, "cycle.csv:1: duplicate column \"time_s\"");
    CSV_ERR("speed_m_s\n1\n2\n", PT_E_SCHEMA, "cycle.csv:1: missing column \"time_s\"");
    CSV_ERR("time_s,gear\n1,1\n2,1\n", PT_E_SCHEMA,
            "cycle.csv:1: missing speed column (expected one of speed_kmh, speed_m_s, speed_mph)");
    CSV_ERR("time_s,speed_m_s,speed_kmh\n", PT_E_SCHEMA,
            "cycle.csv:1: more than one speed column (expected one of speed_kmh, speed_m_s, speed_mph)");
    CSV_ERR("time_s,speed_m_s,grade,grade_pct\n", PT_E_SCHEMA, "cycle.csv:1: both grade and grade_pct given (expected one of them)");
    CSV_ERR("time_s,speed_m_s,grade_pct\n0,0,0\n1,1,150\n", PT_E_RANGE, "cycle.csv:3: grade_pct: expected a number in [-100, 100], got 150");
    CSV_ERR("time_s,speed_m_s,grade\n0,0,0\n1,1,-1.5\n", PT_E_RANGE, "cycle.csv:3: grade: expected a number in [-1, 1], got -1.5");
    CSV_ERR("time_s,speed_m_s,gear\n0,0,1\n1,1,2.5\n", PT_E_RANGE, "cycle.csv:3: gear: expected an integer in [0, 30], got 2.5");
    CSV_ERR("time_s,speed_m_s,terrain\n0,0,1\n1,1,300\n", PT_E_RANGE, "cycle.csv:3: terrain: expected an integer in [0, 255], got 300");
    CSV_ERR("time_s,speed_m_s,turn_radius_m\n0,0,1\n1,1,-5\n", PT_E_RANGE,
            "cycle.csv:3: turn_radius_m: expected a finite number >= 0 (0 = straight ahead), got -5");
    CSV_ERR("# only a comment\n\n", PT_E_PARSE,
            "cycle.csv: no header row (expected a line naming the columns, e.g. time_s,speed_kmh)");
    CSV_ERR("time_s,speed_m_s\n0,0\n", PT_E_RANGE, "cycle.csv: expected at least 2 data rows, got 1");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,\0\n", PT_E_PARSE, "cycle.csv: NUL byte at offset 23");
    CSV_ERR("time_s,speed_m_s\n0,0\n1,abcdefghijklmnopqrstuvwxyzabcdefghij\n", PT_E_PARSE,
            "cycle.csv:3: speed_m_s: expected a number, got \"abcdefghijklmnopqrstuvwxyzabcdef...\"");
    CSV_ERR("time_s,speed_m_s\n0,0\n1;2\n", PT_E_PARSE, "cycle.csv:3: expected 2 cells (time_s, speed_m_s), got 1");
    CSV_ERR("time_s,speed_m_s\n0,0\n0.5,1\n", PT_E_RANGE, "cycle.csv: dt_s = 1 is longer than the cycle (0.5 s)");

    pt_cycle *c = (pt_cycle *)1;
    CHECK_ERR(pt_cycle_new_from_csv(&c, "time_s,speed_m_s\n0,0\n1,1\n", 24, "x.csv", -1), PT_E_RANGE,
              "x.csv: dt_s: expected a number in (0, 3600] (0 for the default 1 s), got -1");
    CHECK(c == NULL);
    CHECK_ERR(pt_cycle_new_from_csv(&c, "time_s,speed_m_s\n0,0\n1e9,1\n", 26, "x.csv", 1e-3), PT_E_LIMIT,
              "x.csv: 1000000000 s at dt_s = 0.001 would exceed 4194304 samples");
    CHECK_ERR(pt_cycle_new_from_csv(&c, NULL, 0, "x.csv", 0), PT_E_INVALID_ARG, "cycle: text is NULL");
    CHECK_ERR(pt_cycle_new_from_csv_file(&c, "/nonexistent/x.csv", 0), PT_E_IO,
              "/nonexistent/x.csv: cannot open: No such file or directory");
    /* default source name */
    CHECK_ERR(pt_cycle_new_from_csv(&c, "t\n", 2, NULL, 0), PT_E_SCHEMA,
              "csv:1: unknown column \"t\" (expected one of: time_s, speed_kmh, speed_m_s, speed_mph, grade_pct, grade, "
              "gear, turn_radius_m, terrain)");
}

static void test_arrays_and_constant(void)
{
    const double t[] = {0, 1, 2, 4}, v[] = {0, 2, 4, 0}, g[] = {0, 0.1, 0.1, 0};
    pt_cycle *c;
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, g, 4, 0));
    if (c) {
        CHECK(c->n == 5 && c->has_grade);
        CHECK_NEAR(c->speed_m_s[3], 2.0, 1e-15); /* t = 3 halfway down from 4 to 0 */
        CHECK_NEAR(c->grade[3], 0.05, 1e-16);
        pt_cycle_free(c);
    }
    const double bad_t[] = {0, 1, 1}, bad_v[] = {0, 1, -1}, bad_g[] = {0, 2, 0};
    CHECK_ERR(pt_cycle_new_from_arrays(&c, bad_t, v, NULL, 3, 0), PT_E_RANGE,
              "time_s[2]: expected a number > 1 (time must increase), got 1");
    CHECK(c == NULL);
    CHECK_ERR(pt_cycle_new_from_arrays(&c, t, bad_v, NULL, 3, 0), PT_E_RANGE,
              "speed_m_s[2]: expected a number in [0, 200], got -1");
    CHECK_ERR(pt_cycle_new_from_arrays(&c, t, v, bad_g, 3, 0), PT_E_RANGE, "grade[1]: expected a number in [-1, 1], got 2");
    CHECK_ERR(pt_cycle_new_from_arrays(&c, t, v, NULL, 1, 0), PT_E_RANGE, "cycle: expected at least 2 samples, got 1");
    CHECK_ERR(pt_cycle_new_from_arrays(&c, NULL, v, NULL, 3, 0), PT_E_INVALID_ARG, "cycle: time_s or speed_m_s is NULL");
    const double nan_t[] = {0, NAN};
    CHECK_ERR(pt_cycle_new_from_arrays(&c, nan_t, v, NULL, 2, 0), PT_E_RANGE, "time_s[1]: expected a number in [-1e9, 1e9], got nan");

    /* constant speed: distance v*T exactly, no idle, no acceleration */
    CHECK_OK(pt_cycle_new_constant(&c, 20.0, 100.0, 0.5));
    if (c) {
        CHECK(c->n == 201);
        CHECK(fig(c, PT_CYCLE_DISTANCE_M) == 2000.0);
        CHECK(fig(c, PT_CYCLE_MEAN_MOVING_SPEED_M_S) == 20.0);
        CHECK(fig(c, PT_CYCLE_IDLE_SHARE) == 0.0 && fig(c, PT_CYCLE_STOPS) == 0.0);
        CHECK(fig(c, PT_CYCLE_MAX_ACCEL_M_S2) == 0.0 && fig(c, PT_CYCLE_PKE_M_S2) == 0.0);
        char line[256];
        size_t needed;
        CHECK_OK(pt_cycle_describe(line, sizeof line, &needed, c));
        CHECK(strcmp(line, "cycle: 201 samples at 0.5 s, 100 s, 2 km, max 72 km/h, mean 72 km/h, idle 0 %") == 0);
        pt_cycle_free(c);
    }
    /* standing still: mean moving speed 0 and PKE 0 (no division by zero) */
    CHECK_OK(pt_cycle_new_constant(&c, 0.0, 10.0, 0));
    if (c) {
        CHECK(fig(c, PT_CYCLE_MEAN_MOVING_SPEED_M_S) == 0.0 && fig(c, PT_CYCLE_PKE_M_S2) == 0.0);
        CHECK(fig(c, PT_CYCLE_IDLE_SHARE) == 1.0 && fig(c, PT_CYCLE_IDLE_TIME_S) == 10.0);
        pt_cycle_free(c);
    }
    CHECK_ERR(pt_cycle_new_constant(&c, 10.0, 10.5, 1.0), PT_E_RANGE,
              "cycle: duration_s = 10.5 is not a whole multiple of dt_s = 1");
    CHECK_ERR(pt_cycle_new_constant(&c, -1.0, 10.0, 1.0), PT_E_RANGE,
              "cycle: speed_m_s: expected a number in [0, 200], got -1");
    CHECK_ERR(pt_cycle_new_constant(&c, 1.0, INFINITY, 1.0), PT_E_RANGE,
              "cycle: duration_s: expected a number in (0, 1e9], got inf");
}

static void test_concat_and_repeat(void)
{
    pt_cycle *w = builtin("WLTC_3b"), *r;
    if (!w) return;
    /* rest-to-rest repetition merges the joining samples: 3 x 1800 s */
    CHECK_OK(pt_cycle_new_repeat(&r, w, 3));
    if (r) {
        CHECK(r->n == 3 * 1800 + 1);
        CHECK(fig(r, PT_CYCLE_DURATION_S) == 5400.0);
        CHECK_REL(fig(r, PT_CYCLE_DISTANCE_M), 3.0 * fig(w, PT_CYCLE_DISTANCE_M), 1e-14);
        CHECK(fig(r, PT_CYCLE_STOPS) == 3.0 * fig(w, PT_CYCLE_STOPS));
        CHECK(r->speed_m_s[1800 + 700] == w->speed_m_s[700]);
        CHECK(strcmp(r->name, "WLTC_3b") == 0);
        pt_cycle_free(r);
    }
    CHECK_ERR(pt_cycle_new_repeat(&r, w, 0), PT_E_RANGE, "cycle: count: expected a whole number in [1, 1000], got 0");
    CHECK(r == NULL);

    /* hard terrain at 10 m/s for 100 s, then soft terrain at 5 m/s for 50 s
     * (paper 002's segments): the speeds differ, so one step joins them. */
    pt_cycle *a, *b;
    CHECK_OK(pt_cycle_new_constant(&a, 10.0, 100.0, 1.0));
    CHECK_OK(pt_cycle_new_constant(&b, 5.0, 50.0, 1.0));
    const pt_cycle *parts[] = {a, b};
    const int32_t terrain[] = {0, 1};
    CHECK_OK(pt_cycle_new_concat(&r, parts, 2, terrain));
    if (r) {
        CHECK(r->n == 152);
        CHECK(fig(r, PT_CYCLE_DURATION_S) == 151.0);
        CHECK(r->terrain[100] == 0 && r->terrain[101] == 1);
        CHECK(r->accel_m_s2[100] == -5.0);
        CHECK(pt__cycle_terrain_at(r, 100) == 0 && pt__cycle_terrain_at(r, 101) == 1);
        CHECK(pt__cycle_gear_at(r, 5) == -1 && pt__cycle_turn_radius_at(r, 5) == 0.0);
        /* 10*100 + (10 + 5)/2 * 1 + 5*50 */
        CHECK(fig(r, PT_CYCLE_DISTANCE_M) == 1257.5);
        pt_cycle_free(r);
    }
    /* different steps are refused */
    pt_cycle *h;
    CHECK_OK(pt_cycle_new_constant(&h, 5.0, 50.0, 0.5));
    const pt_cycle *mixed[] = {a, h};
    CHECK_ERR(pt_cycle_new_concat(&r, mixed, 2, NULL), PT_E_RANGE,
              "parts[1]: time step 0.5 s differs from the first part's 1 s");
    const int32_t bad_terrain[] = {0, 256};
    CHECK_ERR(pt_cycle_new_concat(&r, parts, 2, bad_terrain), PT_E_RANGE,
              "terrain[1]: expected -1 (keep) or an integer in [0, 255], got 256");
    CHECK_ERR(pt_cycle_new_concat(&r, parts, 0, NULL), PT_E_INVALID_ARG, "cycle: no parts to concatenate");
    pt_cycle_free(h);
    pt_cycle_free(a);
    pt_cycle_free(b);
    pt_cycle_free(w);
}

static void test_access(void)
{
    pt_cycle *c = builtin("UDDS");
    if (!c) return;
    double t, v, g, a;
    CHECK_OK(pt_cycle_sample(&t, &v, &g, c, 20));
    CHECK(t == 20.0 && v == c->speed_m_s[20] && g == 0.0);
    CHECK_ERR(pt_cycle_sample(&t, NULL, NULL, c, 1370), PT_E_RANGE, "cycle: sample 1370 out of range (there are 1370)");
    CHECK_OK(pt_cycle_step(&v, &a, &g, c, 20));
    CHECK(v == 0.5 * (c->speed_m_s[20] + c->speed_m_s[21]));
    CHECK(a == c->speed_m_s[21] - c->speed_m_s[20]);
    CHECK_ERR(pt_cycle_step(&v, NULL, NULL, c, 1369), PT_E_RANGE, "cycle: step 1369 out of range (there are 1369)");
    CHECK_OK(pt_cycle_speed_at(&v, c, 20.25));
    CHECK_NEAR(v, 0.75 * c->speed_m_s[20] + 0.25 * c->speed_m_s[21], 1e-14);
    CHECK_OK(pt_cycle_speed_at(&v, c, 1369.0));
    CHECK(v == 0.0);
    CHECK_ERR(pt_cycle_speed_at(&v, c, 1400.0), PT_E_RANGE, "cycle: time 1400 s is outside the cycle [0, 1369]");
    CHECK(v == 0.0);
    CHECK_ERR(pt_cycle_speed_at(&v, c, NAN), PT_E_RANGE, "cycle: time nan is not finite");
    CHECK(v == 0.0);

    double buf[1370];
    size_t needed = 0;
    CHECK_OK(pt_cycle_column(buf, 1370, &needed, c, PT_CYCLE_COL_SPEED_M_S));
    CHECK(needed == 1370 && buf[100] == c->speed_m_s[100]);
    CHECK_OK(pt_cycle_column(buf, 1370, &needed, c, PT_CYCLE_COL_ACCEL_M_S2));
    CHECK(needed == 1369 && buf[100] == c->accel_m_s2[100]);
    CHECK_ERR(pt_cycle_column(buf, 10, &needed, c, PT_CYCLE_COL_TIME_S), PT_E_BUFFER_TOO_SMALL,
              "buffer of 10 values is too small: 1370 needed");
    CHECK(needed == 1370);
    CHECK_ERR(pt_cycle_column(buf, 1370, &needed, c, PT_CYCLE_COL_GEAR), PT_E_NOT_FOUND,
              "cycle \"UDDS\" has no gear column");
    CHECK(needed == 0);
    CHECK_ERR(pt_cycle_column(buf, 1370, &needed, c, (pt_cycle_column_id)99), PT_E_INVALID_ARG,
              "cycle: unknown column id 99");
    CHECK_ERR(pt_cycle_figure(&v, c, (pt_cycle_figure_id)99), PT_E_INVALID_ARG, "cycle: unknown figure id 99");
    char line[256];
    CHECK_OK(pt_cycle_describe(line, sizeof line, &needed, c));
    CHECK(strcmp(line, "cycle \"UDDS\": 1370 samples at 1 s, 1369 s, 11.9902 km, max 91.25 km/h, mean 31.53 km/h, "
                       "idle 18.9 %") == 0);
    CHECK(pt_cycle_sample_count(NULL) == 0 && strcmp(pt_cycle_name(NULL), "") == 0);
    pt_cycle_free(NULL);
    pt_cycle_free(c);
}

#define JSON_ERR(text, status, msg)                                                  \
    do {                                                                             \
        pt_cycle *c_ = (pt_cycle *)1;                                                \
        CHECK_ERR(pt_cycle_new_from_json(&c_, text, strlen(text)), status, msg);     \
        CHECK(c_ == NULL);                                                           \
    } while (0)

static pt_cycle *json(const char *text)
{
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_json(&c, text, strlen(text)));
    return c;
}

static void test_json(void)
{
    pt_cycle *c = json("{\"type\": \"cycle\", \"name\": \"ramp\", \"time_s\": [0, 2, 4], \"speed_kmh\": [0, 36, 0],"
                       " \"grade_pct\": [0, 5, 0], \"terrain\": 3}");
    if (c) {
        CHECK(c->n == 5 && strcmp(c->name, "ramp") == 0);
        CHECK_NEAR(c->speed_m_s[1], 5.0, 1e-14);
        CHECK_NEAR(c->grade[2], 0.05, 1e-17);
        CHECK(c->terrain && c->terrain[4] == 3);
        pt_cycle_free(c);
    }
    /* names are one line without control characters (issue 20: they reach terminals) */
    JSON_ERR("{\"name\": \"two\\nlines\", \"constant_speed_m_s\": 1, \"duration_s\": 2}", PT_E_RANGE,
             "/name: expected a string without control characters, got U+000A at byte 3");
    c = json("\"HWFET\"");
    if (c) {
        CHECK(c->n == 766);
        pt_cycle_free(c);
    }
    c = json("{\"builtin\": \"JC08\", \"repeat\": 2, \"dt_s\": 0.5}");
    if (c) {
        CHECK(c->n == 2 * 2408 + 1 && c->dt_s == 0.5);
        CHECK_REL(fig(c, PT_CYCLE_DISTANCE_M), 2 * 8159.41666666, 1e-9);
        pt_cycle_free(c);
    }
    c = json("{\"type\": \"cycle\", \"segments\": [{\"constant_speed_m_s\": 2, \"duration_s\": 10, \"terrain\": 0},"
             " {\"builtin\": \"UDDS\", \"terrain\": 1}]}");
    if (c) {
        CHECK(c->n == 11 + 1370 && c->terrain[10] == 0 && c->terrain[11] == 1);
        pt_cycle_free(c);
    }
    JSON_ERR("{\"type\": \"cycle\"}", PT_E_SCHEMA,
             "(root): expected exactly one of \"time_s\" (with a speed array), \"builtin\", \"segments\", "
             "\"constant_speed_m_s\"");
    JSON_ERR("{\"builtin\": \"UDDS\", \"time_s\": [0, 1]}", PT_E_SCHEMA,
             "(root): expected exactly one of \"time_s\" (with a speed array), \"builtin\", \"segments\", "
             "\"constant_speed_m_s\", got several");
    JSON_ERR("{\"type\": \"engine\", \"builtin\": \"UDDS\"}", PT_E_SCHEMA, "/type: expected \"cycle\", got \"engine\"");
    JSON_ERR("{\"builtin\": \"UDDS\", \"sped\": 1}", PT_E_SCHEMA, "/sped: unknown key (expected one of: type, name, dt_s, repeat, builtin)");
    JSON_ERR("{\"builtin\": \"X\"}", PT_E_NOT_FOUND,
             "/builtin: no built-in cycle named \"X\" (available: \"CLTC_P\", \"FTP75\", \"HWFET\", \"JC08\", "
             "\"NEDC\", \"UDDS\", \"US06\", \"WLTC_3b\")");
    JSON_ERR("{\"time_s\": [0, 1, 1], \"speed_m_s\": [0, 1, 2]}", PT_E_RANGE,
             "/time_s/2: expected a number > 1 (time must increase), got 1");
    JSON_ERR("{\"time_s\": [0, 1, 2], \"speed_m_s\": [0, 1]}", PT_E_SCHEMA,
             "/speed_m_s: expected 3 numbers (one per time_s point), got 2");
    JSON_ERR("{\"time_s\": [0, 1, 2], \"speed_m_s\": [0, -1, 0]}", PT_E_RANGE,
             "/speed_m_s/1: expected a number in [0, 200], got -1");
    JSON_ERR("{\"time_s\": [0, 1], \"speed_m_s\": [0, 1], \"speed_kmh\": [0, 1]}", PT_E_SCHEMA,
             "(root): expected exactly one of \"speed_m_s\", \"speed_kmh\", \"speed_mph\", got several");
    JSON_ERR("{\"time_s\": [0, 1]}", PT_E_SCHEMA,
             "(root): expected exactly one of \"speed_m_s\", \"speed_kmh\", \"speed_mph\" (required with \"time_s\")");
    JSON_ERR("{\"time_s\": [0, 1], \"speed_m_s\": [0, 1], \"gear\": [1, 1.5]}", PT_E_RANGE,
             "/gear/1: expected an integer in [0, 30], got 1.5");
    JSON_ERR("{\"builtin\": \"UDDS\", \"terrain\": [0, 1]}", PT_E_SCHEMA,
             "/terrain: expected a terrain id (a per-sample array needs \"time_s\"), got an array");
    JSON_ERR("{\"segments\": [\"UDDS\", {\"builtin\": \"US06\", \"dt_s\": 0.5}]}", PT_E_RANGE,
             "/segments/1: time step 0.5 s differs from the first part's 1 s");
    JSON_ERR("{\"segments\": [\"UDDS\", 3]}", PT_E_SCHEMA,
             "/segments/1: expected a cycle object or the name of a built-in cycle, got a number");
    JSON_ERR("{\"segments\": []}", PT_E_RANGE, "/segments: expected an array of 1 to 1000 cycles, got an empty array");
    JSON_ERR("{\"constant_speed_m_s\": 3, \"duration_s\": 2.5}", PT_E_RANGE,
             "(root): duration_s = 2.5 is not a whole multiple of dt_s = 1");
    JSON_ERR("{\"constant_speed_m_s\": 3}", PT_E_SCHEMA, "/duration_s: required key is missing (expected a number in (0, 1000000000])");
    JSON_ERR("{\"builtin\": \"UDDS\", \"repeat\": 0}", PT_E_RANGE, "/repeat: expected an integer in [1, 1000], got 0");
    JSON_ERR("[1]", PT_E_SCHEMA, "(root): expected a cycle object or the name of a built-in cycle, got an array");
}

static char *to_json(const pt_cycle *c)
{
    size_t needed = 0;
    CHECK(pt_cycle_to_json(NULL, 0, &needed, c) == PT_E_BUFFER_TOO_SMALL);
    char *buf = malloc(needed);
    CHECK_OK(pt_cycle_to_json(buf, needed, &needed, c));
    return buf;
}

static void round_trip(const pt_cycle *c)
{
    char *j1 = to_json(c);
    pt_cycle *c2 = json(j1);
    if (c2) {
        char *j2 = to_json(c2);
        CHECK(strcmp(j1, j2) == 0);
        free(j2);
        for (int id = 0; id <= PT_CYCLE_START_S; ++id) CHECK(fig(c, (pt_cycle_figure_id)id) == fig(c2, (pt_cycle_figure_id)id));
        pt_cycle_free(c2);
    }
    /* CSV: same samples back with the same step and source name */
    size_t needed = 0;
    CHECK(pt_cycle_to_csv(NULL, 0, &needed, c) == PT_E_BUFFER_TOO_SMALL);
    char *text = malloc(needed);
    CHECK_OK(pt_cycle_to_csv(text, needed, &needed, c));
    char src[80];
    snprintf(src, sizeof src, "%s.csv", c->name);
    pt_cycle *c3 = NULL;
    CHECK_OK(pt_cycle_new_from_csv(&c3, text, needed - 1, src, c->dt_s));
    if (c3) {
        c3->t0_s = c->t0_s; /* (kept: the CSV's first time) */
        char *j3 = to_json(c3);
        CHECK(strcmp(j1, j3) == 0);
        free(j3);
        pt_cycle_free(c3);
    }
    free(text);
    free(j1);
}

static void test_round_trip(void)
{
    static const char *const names[] = {"UDDS", "FTP75", "HWFET", "US06", "NEDC", "WLTC_3b", "JC08", "CLTC_P"};
    for (size_t i = 0; i < 8; ++i) {
        pt_cycle *c = builtin(names[i]);
        if (c) round_trip(c);
        pt_cycle_free(c);
    }
    /* every optional column, an uneven source, a step of 0.1 s and t0 != 0 */
    pt_cycle *c = NULL;
    const char *text = "time_s,speed_kmh,grade_pct,gear,turn_radius_m,terrain\n"
                       "3,0,1,1,0,0\n3.7,10,2,2,15,1\n5,20,-3,3,0,2\n";
    CHECK_OK(pt_cycle_new_from_csv(&c, text, strlen(text), "all.csv", 0.1));
    if (c) {
        CHECK(c->n == 21 && c->time_s[0] == 3.0);
        round_trip(c);
        pt_cycle_free(c);
    }
}

int main(void)
{
    test_builtin_figures();
    test_resampling();
    test_csv_forms();
    test_locale();
    test_csv_refusals();
    test_arrays_and_constant();
    test_concat_and_repeat();
    test_access();
    test_json();
    test_round_trip();
    return pt_test_done("test_cycle");
}
