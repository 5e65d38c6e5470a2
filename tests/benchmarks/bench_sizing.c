/* The sizing study of paper 002 (pt_sizing): one sweep point (the DP of one
 * configuration on the whole paper002 cycle at 61 SOC x (41 motor speeds x 5
 * gears + engine off)), split into the DP model's precomputation and solve,
 * and the whole 11-point sweep with 1 and 2 threads (best of a few runs). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <powertrain.h>

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int ok(pt_status s, const char *what)
{
    if (s == PT_OK) return 1;
    fprintf(stderr, "bench_sizing: %s: %s\n", what, pt_last_error());
    return 0;
}

int main(int argc, char **argv)
{
    const char *root = argc > 1 ? argv[1] : ".";
    char vp[1024], cp[1024];
    snprintf(vp, sizeof vp, "%s/examples/vehicles/paper002_hetv.json", root);
    snprintf(cp, sizeof cp, "%s/examples/cycles/paper002_hetv.csv", root);
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    if (!ok(pt_powertrain_new_from_file(&p, vp), vp) || !ok(pt_cycle_new_from_csv_file(&c, cp, 1.0), cp)) return 1;
    /* one point: the base configuration's DP, as the sweep runs it (1 thread) */
    double pre = 1e9, sol = 1e9, fuel = 0;
    for (int r = 0; r < 5; ++r) {
        pt_dpmodel *m = NULL;
        if (!ok(pt_dpmodel_new(&m, p, c), "dpmodel")) return 1;
        pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 61);
        pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 41);
        pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.65);
        if (!ok(pt_dpmodel_solve(m), "solve")) return 1;
        double a, b;
        pt_dpmodel_figure(&a, m, PT_DPM_PRECOMPUTE_TIME_S);
        pt_dpmodel_figure(&b, m, PT_DPM_SOLVE_TIME_S);
        pt_dpmodel_figure(&fuel, m, PT_DPM_FUEL_G);
        if (a < pre) pre = a;
        if (b < sol) sol = b;
        pt_dpmodel_free(m);
    }
    size_t steps = pt_cycle_sample_count(c) - 1;
    printf("sweep point: %zu stages x 61 SOC x (41 x 5 + 1) controls: precompute %.1f ms, solve %.1f ms, "
           "%.1f ns per (stage, state, control); fuel %.1f g\n",
           steps, 1e3 * pre, 1e3 * sol, 1e9 * sol / ((double)steps * 61 * 206), fuel);
    double f[11];
    for (int i = 0; i < 11; ++i) f[i] = 1.0 - 0.05 * i;
    for (int th = 1; th <= 2; ++th) {
        double best = 1e9;
        for (int r = 0; r < 3; ++r) {
            pt_sizing *s = NULL;
            if (!ok(pt_sizing_new(&s, p, c), "sizing")) return 1;
            pt_sizing_set_param(s, PT_SZ_SOC_INITIAL, 0.65);
            pt_sizing_set_param(s, PT_SZ_THREADS, th);
            double t0 = now_s();
            if (!ok(pt_sizing_sweep(s, f, 11, -1), "sweep")) return 1;
            double t = now_s() - t0;
            if (t < best) best = t;
            pt_sizing_free(s);
        }
        printf("whole sweep (11 configurations, build + performance check + DP each), %d thread%s: %.0f ms "
               "(%.1f ms per configuration)\n",
               th, th > 1 ? "s" : "", 1e3 * best, 1e3 * best / 11);
    }
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return 0;
}
