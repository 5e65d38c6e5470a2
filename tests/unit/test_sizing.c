/* The sizing study (paper 002 Sec. 2.3, 3) on the paper 002 HETV:
 * - HF (eq. 1) by hand from the components' own figures;
 * - the scaling laws of the built configurations: engine + motors = the
 *   total power (1e-9), rated power x d^(2/3) and displacement x d as the
 *   engine component states, battery capacity x the motor torque factor;
 * - a 3-point sweep on a short cycle: identical with 1 and 2 threads, the
 *   optimum is the least fuel of the unflagged points, an infeasible point
 *   is flagged, not dropped;
 * - segments, sensitivity, and bad arguments / study documents with their
 *   exact messages. */
#include <stdint.h>
#include <stdlib.h>

#include "example_docs.h"
#include "pt_test.h"

#include "components/battery.h"
#include "components/cycle.h"
#include "components/engine.h"
#include "powertrain/model.h"

#define HETV PT_SOURCE_ROOT "/examples/vehicles/paper002_hetv.json"

static pt_powertrain *hetv(void) { return example_powertrain("paper002_hetv.json"); }

/* The first `steps` steps of the paper002 cycle, straight on hard terrain. */
static pt_cycle *short_cycle(size_t steps)
{
    pt_cycle *full = hetv_cycle(), *c = NULL;
    double *t = malloc((steps + 1) * sizeof *t), *v = malloc((steps + 1) * sizeof *v);
    for (size_t k = 0; k <= steps; ++k) CHECK_OK(pt_cycle_sample(&t[k], &v[k], NULL, full, k));
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, NULL, steps + 1, 1.0));
    free(t);
    free(v);
    pt_cycle_free(full);
    return c;
}

static void test_hf_and_scaling(void)
{
    pt_powertrain *p = hetv();
    pt_cycle *c = short_cycle(50);
    pt_sizing *s = NULL;
    CHECK_OK(pt_sizing_new(&s, p, c));
    double pe0 = 0, pm = 0, f[PT_SZF_COUNT];
    CHECK_OK(pt_engine_rated_power(&pe0, NULL, p->engine));
    CHECK_OK(pt_motor_param(&pm, p->motor, PT_MOTOR_PEAK_POWER_W));
    /* eq. 1 by hand for the base: two motors on the two planetary sets */
    CHECK_OK(pt_sizing_configuration(f, PT_SZF_COUNT, s, 1.0, NAN));
    CHECK_REL(f[PT_SZF_HF], 2 * pm / (2 * pm + pe0), 1e-12);
    CHECK_NEAR(f[PT_SZF_HF], 55.0 / 290.0, 1e-3); /* the example: 235 kW + 2 x 27.5 kW */
    CHECK_REL(f[PT_SZF_MOTOR_TORQUE_FACTOR], 1.0, 1e-12);
    double total = 0;
    CHECK_OK(pt_sizing_get_param(&total, s, PT_SZ_TOTAL_POWER_W));
    CHECK_REL(total, pe0 + 2 * pm, 1e-15);
    const double ds[] = {0.95, 0.8, 0.65, 0.5};
    for (int i = 0; i < 4; ++i) {
        double d = ds[i];
        CHECK_OK(pt_sizing_configuration(f, PT_SZF_COUNT, s, d, NAN));
        /* constant total power (paper 002 Sec. 2.3) */
        CHECK_NEAR(f[PT_SZF_ENGINE_POWER_W] + f[PT_SZF_MOTOR_POWER_W], total, 1e-9 * total);
        /* pt_engine_scale_displacement: power x d^(2/3), displacement x d */
        CHECK_REL(f[PT_SZF_ENGINE_POWER_W], pe0 * pow(d, 2.0 / 3.0), 1e-9);
        CHECK_REL(f[PT_SZF_DISPLACEMENT_M3], d * p->engine->displacement_m3, 1e-12);
        /* motor peak power linear in the torque factor; battery capacity follows */
        CHECK_REL(f[PT_SZF_MOTOR_POWER_W], 2 * pm * f[PT_SZF_MOTOR_TORQUE_FACTOR], 1e-12);
        CHECK_REL(f[PT_SZF_BATTERY_CAPACITY_AH], p->battery->q_ah * f[PT_SZF_MOTOR_TORQUE_FACTOR], 1e-12);
        CHECK_REL(f[PT_SZF_HF], f[PT_SZF_MOTOR_POWER_W] / total, 1e-12);
    }
    /* another total power: 300 kW */
    CHECK_OK(pt_sizing_set_param(s, PT_SZ_TOTAL_POWER_W, 300e3));
    CHECK_OK(pt_sizing_configuration(f, PT_SZF_COUNT, s, 0.7, NAN));
    CHECK_NEAR(f[PT_SZF_ENGINE_POWER_W] + f[PT_SZF_MOTOR_POWER_W], 300e3, 300e3 * 1e-9);
    /* an explicit torque factor does not keep the total */
    CHECK_OK(pt_sizing_configuration(f, PT_SZF_COUNT, s, 1.0, 2.0));
    CHECK_REL(f[PT_SZF_MOTOR_POWER_W], 4 * pm, 1e-12);
    /* errors */
    CHECK_ERR(pt_sizing_set_param(s, PT_SZ_TOTAL_POWER_W, 200e3), PT_OK, "");
    CHECK_ERR(pt_sizing_configuration(f, PT_SZF_COUNT, s, 1.0, NAN), PT_E_RANGE,
              "sizing: the total power 200000 W leaves no motor power beside the engine's 234994.6 W (displacement "
              "factor 1)");
    CHECK_ERR(pt_sizing_configuration(f, PT_SZF_COUNT, s, 0.0, NAN), PT_E_RANGE,
              "sizing: displacement factor: expected a number in (0, 10], got 0");
    CHECK_ERR(pt_sizing_configuration(f, 3, s, 1.0, NAN), PT_E_INVALID_ARG,
              "pt_sizing_configuration: 26 values needed, capacity 3");
    CHECK_ERR(pt_sizing_set_param(s, PT_SZ_THREADS, 0), PT_E_RANGE,
              "PT_SZ_THREADS: expected an integer in [1, 64], got 0");
    CHECK_ERR(pt_sizing_set_param(s, PT_SZ_TOTAL_POWER_W, -1), PT_E_RANGE,
              "PT_SZ_TOTAL_POWER_W: expected a number in [1, 1000000000] or NaN (default), got -1");
    pt_sizing_free(s);
    pt_sizing_free(NULL);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void test_sweep_threads(void)
{
    pt_powertrain *p = hetv();
    pt_cycle *c = short_cycle(300);
    const double factors[] = {1.0, 0.75, 0.3};
    double pts[2][3][PT_SZF_COUNT];
    size_t opt[2] = {0, 0};
    for (int run = 0; run < 2; ++run) {
        pt_sizing *s = NULL;
        CHECK_OK(pt_sizing_new(&s, p, c));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_POINTS, 41));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SPLIT_POINTS, 11));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_INITIAL, 0.65));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_THREADS, run + 1));
        CHECK_ERR(pt_sizing_optimum(&opt[run], s), PT_E_STATE, "pt_sizing_optimum: no sweep yet");
        CHECK_OK(pt_sizing_sweep(s, factors, 3, -1));
        CHECK(pt_sizing_point_count(s) == 3);
        for (size_t i = 0; i < 3; ++i) CHECK_OK(pt_sizing_point(pts[run][i], PT_SZF_COUNT, s, i));
        CHECK_OK(pt_sizing_optimum(&opt[run], s));
        /* the optimum is the least fuel of the unflagged points */
        for (size_t i = 0; i < 3; ++i)
            if ((int)pts[run][i][PT_SZF_FLAGS] == 0)
                CHECK(pts[run][opt[run]][PT_SZF_FUEL_G] <= pts[run][i][PT_SZF_FUEL_G]);
        CHECK((int)pts[run][opt[run]][PT_SZF_FLAGS] == 0);
        double x[PT_SZF_COUNT];
        CHECK_ERR(pt_sizing_point(x, PT_SZF_COUNT, s, 3), PT_E_RANGE,
                  "pt_sizing_point: index 3 out of range (3 points)");
        CHECK_ERR(pt_sizing_sweep(s, factors, 3, 4), PT_E_RANGE,
                  "sizing: no step of cycle \"(unnamed)\" is on terrain 4");
        /* a DP failure other than infeasibility is the sweep's error, the
         * previous results kept */
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_INITIAL, 0.95));
        CHECK(pt_sizing_sweep(s, factors, 3, -1) == PT_E_RANGE);
        static const char sweep_prefix[] = "sizing: configuration 0 (displacement factor 1): dpmodel: SOC_0 = 0.95";
        CHECK(strncmp(pt_last_error(), sweep_prefix, sizeof sweep_prefix - 1) == 0);
        printf("%s\n", pt_last_error());
        CHECK(pt_sizing_point_count(s) == 3);
        CHECK(pt_sizing_sensitivity(x, NULL, &x[3], s, PT_SZP_DISPLACEMENT, factors, 1, 1.0) == PT_E_RANGE);
        static const char sens_prefix[] = "sizing: the reference configuration: dpmodel: SOC_0 = 0.95";
        CHECK(strncmp(pt_last_error(), sens_prefix, sizeof sens_prefix - 1) == 0);
        pt_sizing_free(s);
    }
    for (size_t i = 0; i < 3; ++i) {
        pts[0][i][PT_SZF_DP_TIME_S] = pts[1][i][PT_SZF_DP_TIME_S] = 0; /* wall time */
        CHECK(memcmp(pts[0][i], pts[1][i], sizeof pts[0][i]) == 0);
    }
    CHECK(opt[0] == opt[1]);
    /* 1.0 and 0.75 run the short cycle; at 0.3 the 84 kW engine cannot carry the
     * sprocket torque of the launch: flagged, kept, with its stage and reason */
    CHECK((int)pts[0][0][PT_SZF_FLAGS] == 0 && !((int)pts[0][1][PT_SZF_FLAGS] & PT_SZ_FLAG_INFEASIBLE));
    /* the performance of each configuration (hybrid mode): the base's is that of
     * pt_perf_*; at 0.75 the smaller engine loses gradeability although the total
     * power is the same: in the speed coupling the ring torque is k/(1+k) of the
     * engine's carrier torque (paper 002 eq. 19-20), the motors add speed, not
     * torque; flagged against the base (no targets document) */
    double top = 0, grade = 0;
    CHECK_OK(pt_perf_top_speed(&top, NULL, NULL, p, PT_DRIVE_HYBRID));
    CHECK_OK(pt_perf_max_grade(&grade, NULL, NULL, NULL, NULL, p, PT_DRIVE_HYBRID, 0));
    CHECK_REL(pts[0][0][PT_SZF_TOP_SPEED_M_S], top, 1e-9);
    CHECK_REL(pts[0][0][PT_SZF_MAX_GRADE], grade, 1e-9);
    CHECK(top > 0.0 && grade > 0.0);
    CHECK(pts[0][1][PT_SZF_MAX_GRADE] < grade * 0.95 && pts[0][2][PT_SZF_MAX_GRADE] < pts[0][1][PT_SZF_MAX_GRADE]);
    CHECK((int)pts[0][1][PT_SZF_FLAGS] & PT_SZ_FLAG_GRADE);
    CHECK((int)pts[0][2][PT_SZF_FLAGS] & PT_SZ_FLAG_INFEASIBLE);
    CHECK(pts[0][2][PT_SZF_FUEL_G] == 0.0 && pts[0][2][PT_SZF_INFEASIBLE_STAGE] >= 0);
    CHECK(pts[0][2][PT_SZF_DISPLACEMENT_FACTOR] == 0.3 && pts[0][2][PT_SZF_HF] > 0.6);
    /* the fuel of a point is that of a DP of the same configuration: at d = 1
     * the configuration is the base itself (to rounding of the scale factors) */
    pt_dpmodel *dm = NULL;
    CHECK_OK(pt_dpmodel_new(&dm, p, c));
    CHECK_OK(pt_dpmodel_set_param(dm, PT_DPM_SOC_POINTS, 41));
    CHECK_OK(pt_dpmodel_set_param(dm, PT_DPM_SPLIT_POINTS, 11));
    CHECK_OK(pt_dpmodel_set_param(dm, PT_DPM_SOC_INITIAL, 0.65));
    CHECK_OK(pt_dpmodel_solve(dm));
    double direct = 0;
    CHECK_OK(pt_dpmodel_figure(&direct, dm, PT_DPM_FUEL_G));
    CHECK_REL(pts[0][0][PT_SZF_FUEL_G], direct, 1e-9);
    pt_dpmodel_free(dm);
    double sum = 0;
    for (int m = 0; m < 7; ++m) sum += pts[0][0][PT_SZF_MODE_STEPS + m];
    CHECK(sum == 300);
    /* candidates: with the performance flags excluding (the default) only the
     * base competes; with them reported only, the DP-feasible points do, and
     * the optimum is the one of least fuel */
    CHECK(opt[0] == 0);
    CHECK(pts[0][0][PT_SZF_CANDIDATE] == 1.0 && pts[0][1][PT_SZF_CANDIDATE] == 0.0 &&
          pts[0][2][PT_SZF_CANDIDATE] == 0.0);
    {
        pt_sizing *s = NULL;
        CHECK_OK(pt_sizing_new(&s, p, c));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_POINTS, 41));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SPLIT_POINTS, 11));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_INITIAL, 0.65));
        CHECK_OK(pt_sizing_set_param(s, PT_SZ_PERFORMANCE_EXCLUDES, 0));
        CHECK_OK(pt_sizing_sweep(s, factors, 3, -1));
        double q[3][PT_SZF_COUNT];
        for (size_t i = 0; i < 3; ++i) CHECK_OK(pt_sizing_point(q[i], PT_SZF_COUNT, s, i));
        CHECK(q[0][PT_SZF_CANDIDATE] == 1.0 && q[1][PT_SZF_CANDIDATE] == 1.0 && q[2][PT_SZF_CANDIDATE] == 0.0);
        CHECK((int)q[1][PT_SZF_FLAGS] == (int)pts[0][1][PT_SZF_FLAGS]); /* still flagged, only reported */
        size_t o = 9;
        CHECK_OK(pt_sizing_optimum(&o, s));
        CHECK(o == (q[1][PT_SZF_FUEL_G] < q[0][PT_SZF_FUEL_G] ? 1u : 0u));
        CHECK(o == 0); /* the base uses less fuel on this part (printed below): 1292.8 against 1314.6 g */
        CHECK_ERR(pt_sizing_set_param(s, PT_SZ_PERFORMANCE_EXCLUDES, 2), PT_E_RANGE,
                  "PT_SZ_PERFORMANCE_EXCLUDES: expected an integer in [0, 1], got 2");
        pt_sizing_free(s);
    }
    printf("short sweep: fuel %.2f / %.2f g at HF %.3f / %.3f, HF %.3f flagged (stage %d, reason %d)\n",
           pts[0][0][PT_SZF_FUEL_G], pts[0][1][PT_SZF_FUEL_G], pts[0][0][PT_SZF_HF], pts[0][1][PT_SZF_HF],
           pts[0][2][PT_SZF_HF], (int)pts[0][2][PT_SZF_INFEASIBLE_STAGE], (int)pts[0][2][PT_SZF_INFEASIBLE_REASON]);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void test_segments_and_sensitivity(void)
{
    pt_powertrain *p = hetv();
    pt_cycle *full = hetv_cycle();
    pt_sizing *s = NULL;
    CHECK_OK(pt_sizing_new(&s, p, full));
    CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_POINTS, 31));
    CHECK_OK(pt_sizing_set_param(s, PT_SZ_SPLIT_POINTS, 11));
    CHECK_OK(pt_sizing_set_param(s, PT_SZ_SOC_INITIAL, 0.65));
    CHECK_OK(pt_sizing_set_param(s, PT_SZ_THREADS, 2));
    const double d1[] = {1.0};
    double whole[PT_SZF_COUNT], seg[2][PT_SZF_COUNT];
    CHECK_OK(pt_sizing_sweep(s, d1, 1, -1));
    CHECK_OK(pt_sizing_point(whole, PT_SZF_COUNT, s, 0));
    for (int t = 0; t < 2; ++t) {
        CHECK_OK(pt_sizing_sweep(s, d1, 1, t));
        CHECK_OK(pt_sizing_point(seg[t], PT_SZF_COUNT, s, 0));
        CHECK((int)seg[t][PT_SZF_FLAGS] == 0);
    }
    /* the segments partition the cycle's steps and distance */
    CHECK_REL(seg[0][PT_SZF_DISTANCE_M] + seg[1][PT_SZF_DISTANCE_M], whole[PT_SZF_DISTANCE_M], 1e-12);
    double steps[3] = {0, 0, 0};
    for (int m = 0; m < 7; ++m) {
        steps[0] += whole[PT_SZF_MODE_STEPS + m];
        steps[1] += seg[0][PT_SZF_MODE_STEPS + m];
        steps[2] += seg[1][PT_SZF_MODE_STEPS + m];
    }
    CHECK(steps[1] + steps[2] == steps[0] && steps[0] == (double)pt__cycle_steps(full));
    /* the whole cycle is one charge-sustaining problem, the segments two: its
     * optimum cannot be worse than the two segments' joined (same start and end
     * SOC; the grids are the same), within the SOC window tolerance */
    printf("d = 1: whole %.1f g, hard %.1f g + soft %.1f g = %.1f g\n", whole[PT_SZF_FUEL_G], seg[0][PT_SZF_FUEL_G],
           seg[1][PT_SZF_FUEL_G], seg[0][PT_SZF_FUEL_G] + seg[1][PT_SZF_FUEL_G]);
    CHECK(whole[PT_SZF_FUEL_G] <= (seg[0][PT_SZF_FUEL_G] + seg[1][PT_SZF_FUEL_G]) * 1.01);
    /* sensitivity: c = 0 is the reference itself */
    const double ch[] = {-0.1, 0.0, 0.1};
    double fc[3], avg = -1;
    int32_t ok[3];
    const char *names[4] = {"battery capacity", "bore-to-stroke", "displacement", "motor torque"};
    for (int w = 0; w < 4; ++w) {
        CHECK_OK(pt_sizing_sensitivity(fc, ok, &avg, s, (pt_sizing_parameter)w, ch, 3, 1.0));
        CHECK(ok[1] == 1 && fc[1] == 0.0);
        CHECK(ok[0] && ok[2] && fc[0] != 0.0 && fc[2] != 0.0); /* each parameter moves the fuel */
        /* the average: |fuel change| in % per 10 % of change, over the feasible nonzero changes */
        double sum = 0.0;
        int cnt = 0;
        for (int i = 0; i < 3; ++i)
            if (ok[i] && ch[i] != 0.0) {
                sum += 100.0 * fabs(fc[i]) / (fabs(ch[i]) / 0.1);
                ++cnt;
            }
        CHECK(cnt == 2);
        CHECK_REL(avg, sum / cnt, 1e-12);
        CHECK(isfinite(avg) && avg > 0.0 && avg < 20.0);
        printf("sensitivity (31 x 11 grid) to %s: %+.4f / %+.4f, average %.3f %% per 10 %%\n", names[w], fc[0],
               fc[2], avg);
    }
    CHECK_ERR(pt_sizing_sensitivity(fc, ok, &avg, s, (pt_sizing_parameter)7, ch, 3, 1.0), PT_E_INVALID_ARG,
              "pt_sizing_sensitivity: unknown parameter 7");
    const double bad[] = {-1.0};
    CHECK_ERR(pt_sizing_sensitivity(fc, ok, &avg, s, PT_SZP_BORE_TO_STROKE, bad, 1, 1.0), PT_E_RANGE,
              "pt_sizing_sensitivity: changes[0]: expected a number in (-1, 10], got -1");
    pt_sizing_free(s);
    pt_cycle_free(full);
    pt_powertrain_free(p);
}

static void test_documents(void)
{
    pt_sizing *s = NULL;
    const char *ok = "{\"type\": \"study\", \"vehicle\": \"" HETV "\", \"cycle\": \"" PT_SOURCE_ROOT
                     "/examples/cycles/paper002_hetv.csv\", \"sweep\": {\"displacement_factors\": [1.0, 0.9]},"
                     " \"dp\": {\"soc_points\": 21, \"split_points\": 5}}";
    CHECK_OK(pt_sizing_new_from_json(&s, ok, strlen(ok)));
    double v = 0;
    CHECK_OK(pt_sizing_get_param(&v, s, PT_SZ_SOC_POINTS));
    CHECK(v == 21);
    pt_sizing_free(s);
    struct {
        const char *doc, *msg;
        pt_status st;
    } bad[] = {
        {"{\"type\": \"studie\", \"vehicle\": \"x\", \"cycle\": \"UDDS\"}", "/type: expected \"study\", got \"studie\"",
         PT_E_SCHEMA},
        {"{\"type\": \"study\", \"cycle\": \"UDDS\"}", "/vehicle: required key missing", PT_E_SCHEMA},
        {"{\"type\": \"study\", \"vehicle\": 3, \"cycle\": \"UDDS\"}",
         "/vehicle: expected a file name, a built-in name or a powertrain object, got a number", PT_E_SCHEMA},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; ++i) {
        CHECK_ERR(pt_sizing_new_from_json(&s, bad[i].doc, strlen(bad[i].doc)), bad[i].st, bad[i].msg);
        CHECK(s == NULL);
    }
}

/* pt_sizing_set_progress: counts over the study, on the calling thread,
 * ending at total; a non-zero return cancels with PT_E_CANCELLED */
typedef struct progress_log {
    int calls, last_done, last_total, monotone, cancel_at;
} progress_log;

static int32_t log_progress(int32_t done, int32_t total, void *ud)
{
    progress_log *l = ud;
    if (done < l->last_done || total <= 0 || done > total) l->monotone = 0;
    l->last_done = done;
    l->last_total = total;
    ++l->calls;
    return l->cancel_at > 0 && done >= l->cancel_at;
}

static void test_progress(void)
{
    const char *doc = "{\"type\": \"study\", \"vehicle\": \"" HETV "\", \"cycle\": \"" PT_SOURCE_ROOT
                      "/examples/cycles/paper002_hetv.csv\", \"sweep\": {\"displacement_factors\": [1.0, 0.9, 0.8]},"
                      " \"dp\": {\"soc_points\": 21, \"split_points\": 5, \"threads\": 2}}";
    for (int cancel = 0; cancel <= 1; ++cancel) {
        pt_sizing *s = NULL;
        CHECK_OK(pt_sizing_new_from_json(&s, doc, strlen(doc)));
        progress_log l = {0, 0, 0, 1, cancel ? 1 : 0};
        CHECK_OK(pt_sizing_set_progress(s, log_progress, &l));
        size_t needed = 0;
        pt_status st = pt_sizing_study_json(NULL, 0, &needed, s);
        if (!cancel) {
            CHECK(st == PT_E_BUFFER_TOO_SMALL);
            CHECK(l.monotone && l.calls >= 3);
            CHECK(l.last_total == 3 && l.last_done == 3); /* the three configurations of the sweep */
        } else {
            CHECK_ERR(pt_sizing_study_json(NULL, 0, &needed, s), PT_E_CANCELLED,
                      "sizing: cancelled by the progress callback");
            CHECK(l.last_done < l.last_total);
        }
        CHECK(pt_sizing_set_progress(NULL, NULL, NULL) == PT_E_INVALID_ARG);
        pt_sizing_free(s);
    }
}

int main(void)
{
    test_progress();
    test_hf_and_scaling();
    test_sweep_threads();
    test_segments_and_sensitivity();
    test_documents();
    return pt_test_done("sizing");
}
