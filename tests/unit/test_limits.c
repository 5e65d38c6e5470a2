/* Physical ranges, finiteness and bounded work (issue 20 items 5-8, 12):
 * each case is refused with a message that names the value, the parameter
 * and the range or limit. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pt_test.h"

#include "analysis/sim.h"
#include "sim_seal.h"

#define DATA PT_SOURCE_ROOT "/tests/data/powertrains/"

static pt_powertrain *load(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s%s", DATA, name);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

/* item 5: a cycle of 1e300 km/h is refused in every form; 200 m/s is the edge */
static void test_cycle_speed_range(void)
{
    pt_cycle *c = NULL;
    const char *csv = "time_s,speed_kmh\n0,0\n1,1e300\n";
    CHECK_ERR(pt_cycle_new_from_csv(&c, csv, strlen(csv), "fast.csv", 0), PT_E_RANGE,
              "fast.csv:3: speed_kmh: expected a number in [0, 720], got 1e300");
    const char *json = "{\"type\": \"cycle\", \"time_s\": [0, 1], \"speed_kmh\": [0, 1e300]}";
    CHECK_ERR(pt_cycle_new_from_json(&c, json, strlen(json)), PT_E_RANGE,
              "/speed_kmh/1: expected a number in [0, 720], got 1e+300");
    const double t[2] = {0, 1}, fast[2] = {0, 200.0000001}, edge[2] = {0, 200};
    CHECK_ERR(pt_cycle_new_from_arrays(&c, t, fast, NULL, 2, 0), PT_E_RANGE,
              "speed_m_s[1]: expected a number in [0, 200], got 200.0000001");
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, edge, NULL, 2, 0));
    pt_cycle_free(c);
    CHECK_ERR(pt_cycle_new_constant(&c, 1e300, 10, 1), PT_E_RANGE,
              "cycle: speed_m_s: expected a number in [0, 200], got 1e+300");
    /* item 11: a time of 1e16 s */
    const char *late = "time_s,speed_kmh\n1e16,0\n10000000000000001,0\n";
    CHECK_ERR(pt_cycle_new_from_csv(&c, late, strlen(late), "late.csv", 0), PT_E_RANGE,
              "late.csv:2: time_s: expected a number in [-1e9, 1e9], got 1e16");
}

/* items 6, 8: more steps than PT_SIM_MAX_CYCLE_STEPS (dt 1e-300: no
 * float-to-integer overflow) are refused before any step */
static void test_sim_step_cap(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_DT, 1e-300));
    CHECK_OK(pt_sim_initialise(s));
    double sum[PT_SIM_SUM_COUNT];
    CHECK_ERR(pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, c, 1), PT_E_LIMIT,
              "pt_sim_run_cycle: 1.369e+303 steps (a cycle of 1369 s at dt_s = 1e-300) exceed the limit of 100000000 steps");
    CHECK_OK(pt_sim_reset(s));
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_DT, 1e-9));
    CHECK_OK(pt_sim_initialise(s));
    CHECK_ERR(pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, c, 1), PT_E_LIMIT,
              "pt_sim_run_cycle: 1369000000000 steps (a cycle of 1369 s at dt_s = 1e-09) exceed the limit of "
              "100000000 steps");
    int32_t phase = -1;
    CHECK_OK(pt_sim_phase_of(&phase, s));
    CHECK(phase == PT_SIM_INITIALISED); /* nothing run */
    pt_sim_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* item 7: a scaled engine satisfies its constructor's ranges, and its JSON reads back */
static void test_engine_scale_ranges(void)
{
    pt_engine *e = NULL, *s = (pt_engine *)1;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    CHECK_ERR(pt_engine_scale_power(&s, e, 1e300), PT_E_RANGE,
              "pt_engine_scale_power: the scaled engine: /inertia_kg_m2: expected a number in [0, 10000], got "
              "2.4386062584878742e+294");
    CHECK(s == NULL);
    CHECK_OK(pt_engine_scale_power(&s, e, 60e3));
    char buf[8192];
    size_t needed;
    CHECK_OK(pt_engine_to_json(buf, sizeof buf, &needed, s));
    pt_engine *back = NULL;
    CHECK_OK(pt_engine_new_from_json(&back, buf, strlen(buf)));
    pt_engine_free(back);
    pt_engine_free(s);
    pt_engine_free(e);
}

static void test_snapshot_integrity(void)
{
    pt_powertrain *p = load("p2_simple.json");
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.4));
    for (int k = 0; k < 200; ++k) CHECK_OK(pt_sim_step(s));
    size_t n = 0;
    CHECK(pt_sim_snapshot(NULL, 0, &n, s) == PT_E_BUFFER_TOO_SMALL);
    char *snap = malloc(n), *bad = malloc(n), *after = malloc(n);
    CHECK_OK(pt_sim_snapshot(snap, n, &n, s));
    /* every single-byte corruption (three values a byte) is refused, the state unchanged */
    size_t accepted = 0;
    for (size_t k = 0; k < n; ++k)
        for (int x = 1; x <= 3; ++x) {
            memcpy(bad, snap, n);
            bad[k] = (char)(bad[k] ^ (x == 1 ? 0x01 : x == 2 ? 0x80 : 0xff));
            accepted += pt_sim_restore(s, bad, n) == PT_OK;
        }
    CHECK(accepted == 0);
    CHECK_OK(pt_sim_snapshot(after, n, &n, s));
    CHECK(memcmp(snap, after, n) == 0);
    /* a forged record with a valid checksum: each field is range-checked */
    struct {
        size_t off;
        double v;
        const char *msg;
    } forged[] = {
        {offsetof(pt_sim_state, input) + PT_SIM_IN_ACCEL_PEDAL * sizeof(double), 1e300,
         "pt_sim_restore: the snapshot: simulation: input accel_pedal: expected a number in [0, 1], got 1e+300"},
        {offsetof(pt_sim_state, fuel_g), -1.0, "pt_sim_restore: the snapshot's fuel_g = -1: expected a number in [0, 1000000000000]"},
        {offsetof(pt_sim_state, steps), -3.0,
         "pt_sim_restore: the snapshot's steps = -3: expected a number in [0, 9007199254740992]"},
    };
    for (size_t k = 0; k < sizeof forged / sizeof *forged; ++k) {
        memcpy(bad, snap, n);
        memcpy(bad + 40 + forged[k].off, &forged[k].v, sizeof(double));
        pt_test_reseal(bad, n);
        CHECK_ERR(pt_sim_restore(s, bad, n), PT_E_RANGE, forged[k].msg);
    }
    memcpy(bad, snap, n);
    pt_test_reseal(bad, n);
    CHECK_OK(pt_sim_restore(s, bad, n)); /* the resealing is the library's checksum */
    /* another vehicle, another version, another size: said so */
    pt_powertrain *q = load("series_simple.json");
    pt_sim *o = NULL;
    CHECK_OK(pt_sim_new(&o, q));
    CHECK_OK(pt_sim_setup(o));
    CHECK_OK(pt_sim_initialise(o));
    CHECK_ERR(pt_sim_restore(o, snap, n), PT_E_INVALID_ARG,
              "pt_sim_restore: the snapshot is of another powertrain (vehicle)");
    memcpy(bad, snap, n);
    bad[4] = 7;
    CHECK_ERR(pt_sim_restore(s, bad, n), PT_E_INVALID_ARG,
              "pt_sim_restore: the snapshot is of another version (7), this library reads version 3");
    memcpy(bad, snap, n);
    bad[8] = (char)(bad[8] + 1);
    char msg[200];
    snprintf(msg, sizeof msg,
             "pt_sim_restore: the snapshot's header gives %zu bytes (a state of %zu), this library's are %zu (%zu): "
             "corrupted, or of another build", n + 1, n - 40, n, n - 40);
    CHECK_ERR(pt_sim_restore(s, bad, n), PT_E_INVALID_ARG, msg);
    pt_sim_free(o);
    pt_powertrain_free(q);
    free(snap);
    free(bad);
    free(after);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* item 9: 200,000 documentation keys are checked in O(n log n) (quadratic:
 * 77 s, beyond this test's timeout) */
static void test_many_note_keys(void)
{
    const size_t n = 200000;
    char *doc = malloc(32 * n + 64);
    size_t len = (size_t)sprintf(doc, "{\"type\": \"table1d\", \"x\": [0, 1], \"y\": [2, 3]");
    for (size_t k = 0; k < n; ++k) len += (size_t)sprintf(doc + len, ", \"k%zu_note\": 0", k);
    len += (size_t)sprintf(doc + len, "}");
    char out[256];
    size_t needed;
    CHECK_OK(pt_check_json(out, sizeof out, &needed, doc, len));
    /* a duplicate among them is still found, the first repeated one */
    len -= 1;
    len += (size_t)sprintf(doc + len, ", \"k7_note\": 1, \"k3_note\": 1}");
    CHECK_ERR(pt_check_json(out, sizeof out, &needed, doc, len), PT_E_SCHEMA, "/k7_note: duplicate key");
    free(doc);
}

/* A JSON document of n values: a table1d (9 values) and a description
 * array of n - 9 zeros. */
static char *doc_of_values(size_t n, size_t *len)
{
    char *doc = malloc(2 * n + 128);
    size_t k = (size_t)sprintf(doc, "{\"type\": \"table1d\", \"x\": [0, 1], \"y\": [2, 3], \"description\": [");
    for (size_t i = 0; i < n - 9; ++i) {
        doc[k++] = '0';
        doc[k++] = ',';
    }
    doc[k - 1] = ']';
    doc[k++] = '}';
    *len = k;
    return doc;
}

/* item 10: the number of values of a JSON document, at its edge */
static void test_json_values_limit(void)
{
    size_t len;
    char out[256];
    size_t needed;
    char *doc = doc_of_values((size_t)1 << 22, &len);
    CHECK_OK(pt_check_json(out, sizeof out, &needed, doc, len));
    free(doc);
    doc = doc_of_values(((size_t)1 << 22) + 1, &len);
    CHECK_ERR(pt_check_json(out, sizeof out, &needed, doc, len), PT_E_LIMIT,
              "JSON: document of 4194305 values, more than the limit of 4194304");
    free(doc);
}

/* item 11: resampling expands a trace at most 16 times a row, or to
 * 100,000 samples; what the library writes it reads back */
static void test_resampling_bound(void)
{
    pt_cycle *c = NULL, *back = NULL;
    const char *edge = "time_s,speed_kmh\n0,0\n99999,0\n", *over = "time_s,speed_kmh\n0,0\n100000,0\n";
    CHECK_OK(pt_cycle_new_from_csv(&c, edge, strlen(edge), "edge.csv", 1.0));
    CHECK(pt_cycle_sample_count(c) == 100000);
    pt_cycle_free(c);
    CHECK_ERR(pt_cycle_new_from_csv(&c, over, strlen(over), "over.csv", 1.0), PT_E_LIMIT,
              "over.csv: 100001 samples at dt_s = 1 from 2 rows: resampling gives at most 100000 samples (16 a row, "
              "or 100000)");
    /* 16 a row beyond the floor: 10,000 rows at 0.0625 s from 1 s steps */
    const size_t rows = 10000;
    double *t = malloc(rows * sizeof *t), *v = calloc(rows, sizeof *v);
    for (size_t k = 0; k < rows; ++k) t[k] = (double)k;
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, NULL, rows, 0.0625));
    CHECK(pt_cycle_sample_count(c) == 16 * (rows - 1) + 1);
    pt_cycle_free(c);
    CHECK(pt_cycle_new_from_arrays(&c, t, v, NULL, rows, 0.0624) == PT_E_LIMIT);
    /* late and fine: the export of 1000 samples from t = 999 999 000 s at
     * 0.1 s reads back with its sample count (rounding of the times) */
    for (double t0 = 999999000.0; t0 < 999999000.5; t0 += 0.1) {
        double tt[2] = {t0, t0 + 99.9}, vv[2] = {0, 0};
        CHECK_OK(pt_cycle_new_from_arrays(&c, tt, vv, NULL, 2, 0.1));
        size_t nb = 0;
        pt_cycle_to_csv(NULL, 0, &nb, c);
        char *text = malloc(nb);
        CHECK_OK(pt_cycle_to_csv(text, nb, &nb, c));
        CHECK_OK(pt_cycle_new_from_csv(&back, text, strlen(text), "late.csv", 0.1));
        CHECK(back && pt_cycle_sample_count(back) == pt_cycle_sample_count(c));
        free(text);
        pt_cycle_free(back);
        pt_cycle_free(c);
        back = NULL;
    }
    /* the CSV export of a cycle reads back */
    CHECK_OK(pt_cycle_new_builtin(&c, "WLTC_3b"));
    size_t needed = 0;
    CHECK(pt_cycle_to_csv(NULL, 0, &needed, c) == PT_E_BUFFER_TOO_SMALL);
    char *csv = malloc(needed);
    CHECK_OK(pt_cycle_to_csv(csv, needed, &needed, c));
    CHECK_OK(pt_cycle_new_from_csv(&back, csv, strlen(csv), "back.csv", 0));
    CHECK(pt_cycle_sample_count(back) == pt_cycle_sample_count(c));
    free(csv);
    free(t);
    free(v);
    pt_cycle_free(back);
    pt_cycle_free(c);
}

int main(void)
{
    test_many_note_keys();
    test_json_values_limit();
    test_resampling_bound();
    test_snapshot_integrity();
    test_engine_scale_ranges();
    test_cycle_speed_range();
    test_sim_step_cap();
    return pt_test_done("limits");
}
