/* Batch runs (powertrain/batch.h): every row against its own single
 * pt_backward run (the same bits), a vehicle the backward model refuses (the
 * planetary of paper 002) reported in its rows while the others run, the same
 * table on 1, 2 and 3 threads, the progress callback's counts, cancelling,
 * and the CSV and JSON tables. */
#include <stdlib.h>

#include "pt_test.h"

#define NV 8
#define NC 3

static const char *files[NV] = {
    "tests/data/powertrains/p2_simple.json",          "tests/data/powertrains/conventional_simple.json",
    "examples/vehicles/paper002_hetv.json",           "tests/data/powertrains/bev_simple.json",
    "tests/data/powertrains/series_simple.json",      "tests/data/powertrains/coupled_simple.json",
    "tests/data/powertrains/bev_small_pack.json",     "examples/vehicles/paper001_tmed_phev.json"};
static const char *cycles[NC] = {"UDDS", "HWFET", "US06"};

typedef struct progress_log {
    int calls, last, total, monotone, stop_at;
} progress_log;

static int32_t on_progress(int32_t done, int32_t total, void *user)
{
    progress_log *l = user;
    ++l->calls;
    if (done < l->last || done > total) l->monotone = 0;
    l->last = done, l->total = total;
    return l->stop_at > 0 && l->calls >= l->stop_at;
}

static pt_batch *make_batch(pt_powertrain **p, pt_cycle **c)
{
    pt_batch *b;
    CHECK_OK(pt_batch_new(&b));
    for (int i = 0; i < NV; ++i) {
        size_t k;
        CHECK_OK(pt_batch_add_powertrain(&k, b, p[i], i == 1 ? NULL : files[i]));
        CHECK(k == (size_t)i);
    }
    for (int j = 0; j < NC; ++j) CHECK_OK(pt_batch_add_cycle(NULL, b, c[j], cycles[j]));
    return b;
}

int main(void)
{
    pt_powertrain *p[NV];
    pt_cycle *c[NC];
    char path[1024];
    for (int i = 0; i < NV; ++i) {
        snprintf(path, sizeof path, "%s/%s", PT_SOURCE_ROOT, files[i]);
        CHECK_OK(pt_powertrain_new_from_file(&p[i], path));
    }
    for (int j = 0; j < NC; ++j) CHECK_OK(pt_cycle_new_builtin(&c[j], cycles[j]));

    /* the reference: one simulator per run */
    double ref[NV][NC][PT_BATCH_COLUMN_COUNT];
    pt_status ref_st[NV];
    char ref_msg[NV][PT_BATCH_MESSAGE_MAX];
    for (int i = 0; i < NV; ++i) {
        pt_backward *sim = NULL;
        ref_st[i] = pt_backward_new(&sim, p[i]);
        snprintf(ref_msg[i], sizeof ref_msg[i], "%s", ref_st[i] == PT_OK ? "" : pt_last_error());
        for (int j = 0; j < NC && sim; ++j) {
            double F[6];
            CHECK_OK(pt_backward_run(sim, c[j], -1.0, 0));
            pt_backward_figure_id ids[6] = {PT_BWF_FUEL_G, PT_BWF_ELECTRIC_KWH_PER_100KM, PT_BWF_SOC_FINAL,
                                            PT_BWF_MISSES, PT_BWF_DISTANCE_M, PT_BWF_FUEL_CORRECTED_G};
            for (int k = 0; k < 6; ++k) CHECK_OK(pt_backward_figure(&F[k], sim, ids[k]));
            double *r = ref[i][j];
            r[PT_BATCH_FUEL_G] = F[0], r[PT_BATCH_ELECTRIC_KWH] = F[1] * F[4] / 1e5, r[PT_BATCH_SOC_FINAL] = F[2];
            r[PT_BATCH_MISSES] = F[3], r[PT_BATCH_DISTANCE_M] = F[4], r[PT_BATCH_FUEL_CORRECTED_G] = F[5];
        }
        pt_backward_free(sim);
    }
    CHECK(ref_st[2] == PT_E_UNSUPPORTED); /* the planetary: its energy management is the DP */

    pt_batch *b = make_batch(p, c);
    size_t n = 99;
    CHECK_OK(pt_batch_run_count(&n, b));
    CHECK(n == 0);
    CHECK_ERR(pt_batch_result(NULL, 0, NULL, NULL, NULL, b, 0), PT_E_STATE,
              "pt_batch_result: no results (run the batch first)");
    CHECK_ERR(pt_batch_run(b, -1, NULL, NULL), PT_E_RANGE, "pt_batch_run: threads -1: expected an integer in [0, 64]");

    double table[3][NV * NC][PT_BATCH_COLUMN_COUNT];
    int32_t st[3][NV * NC];
    char msg[3][NV * NC][PT_BATCH_MESSAGE_MAX];
    int threads[3] = {1, 2, 3};
    for (int t = 0; t < 3; ++t) {
        progress_log log = {0, 0, 0, 1, 0};
        CHECK_OK(pt_batch_run(b, threads[t], on_progress, &log));
        CHECK_OK(pt_batch_run_count(&n, b));
        CHECK(n == NV * NC);
        CHECK(log.calls >= 1 && log.calls <= NV * NC);
        CHECK(log.last == NV * NC && log.total == NV * NC && log.monotone);
        for (size_t r = 0; r < n; ++r) {
            size_t v, cy;
            CHECK_OK(pt_batch_result(table[t][r], PT_BATCH_COLUMN_COUNT, &v, &cy, &st[t][r], b, r));
            CHECK_OK(pt_batch_message(msg[t][r], PT_BATCH_MESSAGE_MAX, NULL, b, r));
            CHECK(v == r / NC && cy == r % NC);
            if (ref_st[v] == PT_OK) {
                CHECK(st[t][r] == PT_OK && msg[t][r][0] == 0);
                CHECK(memcmp(table[t][r], ref[v][cy], sizeof ref[v][cy]) == 0); /* the same bits */
            } else {
                char want[2 * PT_BATCH_MESSAGE_MAX];
                snprintf(want, sizeof want, "%s on %s: %s", files[v], cycles[cy], ref_msg[v]);
                CHECK(st[t][r] == (int32_t)ref_st[v]);
                CHECK(strcmp(msg[t][r], want) == 0);
            }
        }
        if (t > 0) {
            CHECK(memcmp(table[t], table[0], sizeof table[0]) == 0);
            CHECK(memcmp(st[t], st[0], sizeof st[0]) == 0);
            for (size_t r = 0; r < n; ++r) CHECK(strcmp(msg[t][r], msg[0][r]) == 0);
        }
    }
    /* the runs did something: the p2 burns fuel on UDDS, the BEV uses energy */
    CHECK(table[0][0][PT_BATCH_FUEL_G] > 100.0);
    CHECK(table[0][3 * NC][PT_BATCH_FUEL_G] == 0.0 && table[0][3 * NC][PT_BATCH_ELECTRIC_KWH] > 0.5);
    CHECK_NEAR(table[0][0][PT_BATCH_DISTANCE_M], 11990.0, 30.0); /* UDDS: 7.45 mi */

    /* cancelling at the first report: the call says so, rows not run say so */
    for (int t = 1; t <= 2; ++t) {
        progress_log log = {0, 0, 0, 1, 1};
        CHECK_ERR(pt_batch_run(b, t, on_progress, &log), PT_E_CANCELLED,
                  "pt_batch_run: cancelled by the progress callback");
        CHECK(log.calls == 1);
        int32_t s;
        CHECK_OK(pt_batch_result(NULL, 0, NULL, NULL, &s, b, NV * NC - 1));
        if (t == 1) CHECK(s == PT_E_CANCELLED);
    }

    /* the tables */
    CHECK_OK(pt_batch_run(b, 2, NULL, NULL));
    size_t need = 0;
    CHECK(pt_batch_to_csv(NULL, 0, &need, b) == PT_E_BUFFER_TOO_SMALL);
    char *csv = malloc(need);
    CHECK_OK(pt_batch_to_csv(csv, need, NULL, b));
    const char *head = "vehicle,cycle,fuel_g,electric_kwh,soc_final,misses,distance_m,fuel_corrected_g,status,message\n";
    CHECK(strncmp(csv, head, strlen(head)) == 0);
    int lines = 0;
    for (const char *q = csv; *q; ++q) lines += *q == '\n';
    CHECK(lines == 1 + NV * NC);
    CHECK(strstr(csv, ",PT_E_UNSUPPORTED,\"examples/vehicles/paper002_hetv.json on UDDS: ") != NULL);
    CHECK(strstr(csv, "\n\"vehicle 1\",\"UDDS\",") != NULL);
    free(csv);
    CHECK(pt_batch_to_json(NULL, 0, &need, b) == PT_E_BUFFER_TOO_SMALL);
    char *js = malloc(need);
    CHECK_OK(pt_batch_to_json(js, need, NULL, b));
    CHECK(strstr(js, "\"status\":\t\"PT_E_UNSUPPORTED\"") || strstr(js, "\"status\": \"PT_E_UNSUPPORTED\""));
    free(js);
    CHECK(strcmp(pt_batch_column_name(PT_BATCH_SOC_FINAL), "soc_final") == 0 && !pt_batch_column_name(6));
    CHECK_ERR(pt_batch_add_powertrain(NULL, b, NULL, "x"), PT_E_INVALID_ARG,
              "pt_batch_add_powertrain: powertrain is NULL");
    /* an addition clears the table (its layout changes) */
    CHECK_OK(pt_batch_add_cycle(NULL, b, c[0], "again"));
    CHECK_OK(pt_batch_run_count(&n, b));
    CHECK(n == 0);
    CHECK_ERR(pt_batch_message(NULL, 0, NULL, b, 0), PT_E_STATE, "pt_batch_message: no results (run the batch first)");
    pt_batch_free(b);
    pt_batch *e;
    CHECK_OK(pt_batch_new(&e));
    CHECK_ERR(pt_batch_run(e, 1, NULL, NULL), PT_E_STATE, "pt_batch_run: no powertrain added");
    pt_batch_free(e);
    pt_batch_free(NULL);
    for (int i = 0; i < NV; ++i) pt_powertrain_free(p[i]);
    for (int j = 0; j < NC; ++j) pt_cycle_free(c[j]);
    return pt_test_done("batch");
}
