/* The built-in DP model (pt_dpmodel) against the speed targets, and
 * ECMS against DP on the standard cycles. Prints, per case, the best of
 * several solves (the stage tables are built once and reused: the
 * precomputation time is printed apart), ns per (stage x state x control)
 * evaluation, the memory, and the fuel; both routes (the solver's built-in
 * model route and the same model through the public callback) and one and
 * two threads, which must agree bit for bit.
 *
 *   bench_dpmodel [POWERTRAIN_DIR]   (default: tests/data/powertrains of the source tree)
 *
 * One case, built-in route, one thread, for profiling (callgrind):
 *   bench_dpmodel POWERTRAIN_DIR --one udds|wltc|wltc6 SOC_POINTS SPLITS GEAR SOLVES
 * prints the best solve time, the fuel and a checksum of the SOC trajectory. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "analysis/dpmodel_route.h"

static const char *dir = "tests/data/powertrains";

static pt_powertrain *load(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    pt_powertrain *p = NULL;
    if (pt_powertrain_new_from_file(&p, path) != PT_OK) {
        fprintf(stderr, "bench_dpmodel: %s\n", pt_last_error());
        exit(1);
    }
    return p;
}

/* The first `steps` steps of a built-in cycle. */
static pt_cycle *head(const char *name, size_t steps)
{
    pt_cycle *c = NULL, *h = NULL;
    pt_cycle_new_builtin(&c, name);
    size_t all = pt_cycle_sample_count(c), n = steps + 1, needed;
    double *t = malloc(all * sizeof *t), *v = malloc(all * sizeof *v);
    pt_cycle_column(t, all, &needed, c, PT_CYCLE_COL_TIME_S);
    pt_cycle_column(v, all, &needed, c, PT_CYCLE_COL_SPEED_M_S);
    if (pt_cycle_new_from_arrays(&h, t, v, NULL, n, 1.0) != PT_OK) {
        fprintf(stderr, "bench_dpmodel: %s\n", pt_last_error());
        exit(1);
    }
    pt_cycle_free(c);
    free(t);
    free(v);
    return h;
}

/* the 6-gear case: p2_simple with a 6-speed gearbox */
static const char *const six = "{\"type\": \"powertrain\", \"architecture\": \"p2\","
                               "\"vehicle\": {\"mass_kg\": 1400, \"wheel_radius_m\": 0.33, \"wheel_inertia_kg_m2\": 3.0,"
                               "\"drag_coefficient\": 0.33, \"frontal_area_m2\": 2.6, \"rolling_resistance_coefficient\": 0.01},"
                               "\"engine\": {\"builtin\": \"engine_ci60_mercedes_1p7l\"},"
                               "\"motor\": {\"rated_power_w\": 30000, \"peak_power_w\": 50000, \"base_speed_rad_s\": 200,"
                               "\"max_speed_rad_s\": 700, \"efficiency\": 0.92, \"inertia_kg_m2\": 0.05},"
                               "\"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
                               "\"clutch\": {\"torque_capacity_nm\": 400},"
                               "\"gearbox\": {\"ratios\": [3.6, 2.2, 1.5, 1.15, 0.9, 0.75], \"final_drive_ratio\": 3.9,"
                               "\"efficiency\": 0.96}, \"accessories\": {\"mechanical_w\": 500, \"electrical_w\": 200}}";

typedef struct result {
    double fuel, best_s, pre_s, mem, evals;
    double *soc;
    int threads_used;
} result;

static int solve(result *r, pt_dpmodel *m, int route, int threads, int reps)
{
    pt__dpmodel_set_route(m, route);
    pt_dpmodel_set_param(m, PT_DPM_THREADS, threads);
    r->best_s = HUGE_VAL;
    r->pre_s = 0;
    for (int i = 0; i < reps; ++i) {
        if (pt_dpmodel_solve(m) != PT_OK) {
            printf("  solve failed: %s\n", pt_last_error());
            return 0;
        }
        double t, pre;
        pt_dpmodel_figure(&t, m, PT_DPM_SOLVE_TIME_S);
        pt_dpmodel_figure(&pre, m, PT_DPM_PRECOMPUTE_TIME_S);
        if (t < r->best_s) r->best_s = t;
        if (pre > 0) r->pre_s = pre;
    }
    double st, nx, act, tu;
    pt_dpmodel_figure(&r->fuel, m, PT_DPM_FUEL_G);
    pt_dpmodel_figure(&r->mem, m, PT_DPM_MEMORY_BYTES);
    pt_dpmodel_figure(&st, m, PT_DPM_STAGES);
    pt_dpmodel_figure(&act, m, PT_DPM_ACTIVE_CONTROLS);
    pt_dpmodel_figure(&tu, m, PT_DPM_THREADS_USED);
    pt_dpmodel_get_param(&nx, m, PT_DPM_SOC_POINTS);
    r->threads_used = (int)tu;
    r->evals = st * nx * act;
    size_t n = (size_t)st + 1, needed;
    free(r->soc);
    r->soc = malloc(n * sizeof(double));
    pt_dpmodel_series(r->soc, n, &needed, m, PT_DPM_SERIES_SOC);
    return 1;
}

static void report(const char *label, const result *r, double target_ms)
{
    printf("  %-26s %9.3f ms  %5.2f ns/eval  (precompute %.2f ms, %d worker%s, fuel %.4f g, %.1f MB)%s\n", label,
           r->best_s * 1e3, r->best_s * 1e9 / r->evals, r->pre_s * 1e3, r->threads_used, r->threads_used > 1 ? "s" : "",
           r->fuel, r->mem / 1e6,
           target_ms > 0 ? (r->best_s * 1e3 <= target_ms ? "  [target met]" : "  [TARGET MISSED]") : "");
}

static void same(const result *a, const result *b, size_t n, const char *what)
{
    int ok = a->fuel == b->fuel && memcmp(a->soc, b->soc, n * sizeof(double)) == 0;
    printf("  %s: %s\n", what, ok ? "bit-identical" : "DIFFERENT");
}

/* The benchmark's DP: nx SOC points in [0.4, 0.8] from 0.6, ns splits,
 * gear mode `gear`. */
static pt_dpmodel *new_case(pt_powertrain *p, pt_cycle *c, int nx, int ns, int gear)
{
    pt_dpmodel *m = NULL;
    pt_dpmodel_new(&m, p, c);
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, nx);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, ns);
    pt_dpmodel_set_param(m, PT_DPM_GEAR, gear);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.4);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8);
    pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6);
    return m;
}

static void case_run(const char *title, pt_powertrain *p, pt_cycle *c, int nx, int ns, int gear, double t_fast,
                     double t_cb, int reps)
{
    pt_dpmodel *m = new_case(p, c, nx, ns, gear);
    double nu, act;
    result f1 = {0}, f2 = {0}, c1 = {0};
    printf("%s\n", title);
    if (!solve(&f1, m, 0, 1, reps)) goto done;
    pt_dpmodel_figure(&nu, m, PT_DPM_CONTROLS);
    pt_dpmodel_figure(&act, m, PT_DPM_ACTIVE_CONTROLS);
    printf("  %d SOC x %.0f controls (%.1f feasible somewhere per stage on average) x %zu stages\n", nx, nu, act,
           pt_cycle_sample_count(c) - 1);
    report("built-in route, 1 thread", &f1, t_fast);
    if (!solve(&f2, m, 0, 2, reps)) goto done;
    report("built-in route, 2 threads", &f2, 0);
    if (!solve(&c1, m, 1, 1, reps > 3 ? reps / 2 : reps)) goto done;
    report("callback route, 1 thread", &c1, t_cb);
    size_t n = pt_cycle_sample_count(c);
    same(&f1, &f2, n, "1 vs 2 threads");
    same(&f1, &c1, n, "built-in vs callback route");
done:
    free(f1.soc);
    free(f2.soc);
    free(c1.soc);
    pt_dpmodel_free(m);
}

static void ecms_compare(pt_powertrain *p, const char *cycle, double kp)
{
    pt_cycle *c;
    pt_cycle_new_builtin(&c, cycle);
    pt_dpmodel *m;
    pt_dpmodel_new(&m, p, c);
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 201);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 41);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MIN, 0.4);
    pt_dpmodel_set_param(m, PT_DPM_SOC_MAX, 0.8);
    pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.6);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_TOLERANCE, 0.002);
    pt_dpmodel_set_param(m, PT_DPM_ECMS_TOLERANCE, 0.002);
    pt_dpmodel_set_param(m, PT_DPM_THREADS, 2);
    pt_dpmodel_set_param(m, PT_DPM_ECMS_FEEDBACK, kp);
    double fd = NAN, fe = NAN, sd = NAN, se = NAN, s = NAN, td = NAN, te = NAN;
    if (pt_dpmodel_solve(m) == PT_OK) {
        pt_dpmodel_figure(&fd, m, PT_DPM_FUEL_G);
        pt_dpmodel_figure(&sd, m, PT_DPM_SOC_FINAL);
        pt_dpmodel_figure(&td, m, PT_DPM_SOLVE_TIME_S);
    } else {
        printf("  %s DP: %s\n", cycle, pt_last_error());
    }
    if (pt_dpmodel_ecms(&s, m, NAN) == PT_OK) {
        pt_dpmodel_figure(&fe, m, PT_DPM_FUEL_G);
        pt_dpmodel_figure(&se, m, PT_DPM_SOC_FINAL);
        pt_dpmodel_figure(&te, m, PT_DPM_SOLVE_TIME_S);
    } else {
        printf("  %s ECMS: %s\n", cycle, pt_last_error());
    }
    printf("  %-8s DP %9.2f g (SOC_N %.4f, %6.1f ms)  ECMS%s %9.2f g (s = %.4f, SOC_N %.4f, %5.1f ms)  gap %+6.2f %%\n",
           cycle, fd, sd, td * 1e3, kp > 0 ? " kp=10" : "      ", fe, s, se, te * 1e3, 100 * (fe - fd) / fd);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
}

/* --one: a single case on the built-in route, one thread. */
static int one_case(char **argv)
{
    const char *cyc = argv[0];
    int nx = atoi(argv[1]), ns = atoi(argv[2]), gear = atoi(argv[3]), reps = atoi(argv[4]);
    pt_powertrain *p = NULL;
    if (strcmp(cyc, "wltc6") == 0) {
        if (pt_powertrain_new_from_json(&p, six, strlen(six)) != PT_OK) {
            fprintf(stderr, "bench_dpmodel: %s\n", pt_last_error());
            return 1;
        }
    } else {
        p = load("p2_simple.json");
    }
    pt_cycle *c = NULL;
    if (strcmp(cyc, "udds") == 0) c = head("UDDS", 661);
    else pt_cycle_new_builtin(&c, "WLTC_3b");
    pt_dpmodel *m = new_case(p, c, nx, ns, gear);
    result r = {0};
    int ok = solve(&r, m, 0, 1, reps);
    if (ok) {
        size_t n = pt_cycle_sample_count(c);
        unsigned long long h = 1469598103934665603ull;
        for (size_t i = 0; i < n; ++i) {
            unsigned long long b;
            memcpy(&b, &r.soc[i], sizeof b);
            h = (h ^ b) * 1099511628211ull;
        }
        printf("%s %d x %d gear %d: %.3f ms  %.2f ns/eval  fuel %.17g g  soc checksum %016llx\n", cyc, nx, ns, gear,
               r.best_s * 1e3, r.best_s * 1e9 / r.evals, r.fuel, h);
    }
    free(r.soc);
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return ok ? 0 : 1;
}

int main(int argc, char **argv)
{
    if (argc > 1) dir = argv[1];
    if (argc > 2 && strcmp(argv[2], "--one") == 0) {
        if (argc != 8) {
            fprintf(stderr, "usage: bench_dpmodel DIR --one udds|wltc|wltc6 SOC_POINTS SPLITS GEAR SOLVES\n");
            return 2;
        }
        return one_case(argv + 3);
    }
    pt_powertrain *p2 = load("p2_simple.json");
    pt_cycle *u661 = head("UDDS", 661), *wltc;
    pt_cycle_new_builtin(&wltc, "WLTC_3b");
    case_run("p2_simple, UDDS first 661 s, gear preselected per split (PT_DPM_GEAR = -1)", p2, u661, 61, 21, -1, 5,
             20, 15);
    case_run("p2_simple, UDDS first 661 s, 1201 SOC points", p2, u661, 1201, 21, -1, 50, 0, 5);
    case_run("p2_simple, UDDS first 661 s, gear 4 fixed", p2, u661, 61, 21, 4, 5, 20, 15);
    case_run("p2_simple, WLTC 3b, 201 SOC x 41 splits x every gear (PT_DPM_GEAR = 0)", p2, wltc, 201, 41, 0, 1000,
             0, 3);
    pt_powertrain *p6 = NULL;
    if (pt_powertrain_new_from_json(&p6, six, strlen(six)) != PT_OK) {
        fprintf(stderr, "bench_dpmodel: %s\n", pt_last_error());
        return 1;
    }
    case_run("p2_simple with 6 gears, WLTC 3b, 201 SOC x 41 splits x 6 gears", p6, wltc, 201, 41, 0, 1000, 0, 3);
    pt_powertrain_free(p6);
    printf("ECMS vs DP (p2_simple, 201 SOC x 41 splits x every gear, SOC 0.6 -> 0.6 +- 0.002)\n");
    const char *cycles[] = {"UDDS", "HWFET", "NEDC", "WLTC_3b", "FTP75", "US06", "JC08"};
    for (size_t i = 0; i < sizeof cycles / sizeof *cycles; ++i) ecms_compare(p2, cycles[i], 0.0);
    printf("adaptive ECMS (SOC feedback kp = 10: s_k = s + 10 (0.6 - SOC_k))\n");
    for (size_t i = 0; i < sizeof cycles / sizeof *cycles; ++i) ecms_compare(p2, cycles[i], 10.0);
    pt_cycle_free(u661);
    pt_cycle_free(wltc);
    pt_powertrain_free(p2);
    return 0;
}
