/* Forward simulation: one WLTC (class 3b, 1800 s) at 10 ms steps (180 000
 * steps) with the built-in driver, for the P2 hybrid and the BEV of
 * tests/data/powertrains; best of 7 runs (thread CPU time). Aim: at most
 * 50 ms per run. (bev_simple's own 1.9 kWh pack runs flat within the
 * cycle, hence its speed error: see tests/unit/test_sim.c.) Usage: bench_sim DATA_DIR (tests/data). */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <powertrain.h>

enum { RUNS = 7 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int bench(const char *dir, const char *file, const pt_cycle *c)
{
    char path[512];
    snprintf(path, sizeof path, "%s/powertrains/%s", dir, file);
    pt_powertrain *p = NULL;
    if (pt_powertrain_new_from_file(&p, path) != PT_OK) {
        fprintf(stderr, "bench_sim: %s\n", pt_last_error());
        return 1;
    }
    double best = 1e30, sum[PT_SIM_SUM_COUNT];
    for (int r = 0; r < RUNS; ++r) {
        pt_sim *s = NULL;
        if (pt_sim_new(&s, p) || pt_sim_setup(s) || pt_sim_initialise(s)) return 1;
        double t0 = now();
        if (pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, c, 1) != PT_OK) return 1;
        double t = now() - t0;
        if (t < best) best = t;
        pt_sim_free(s);
    }
    printf("forward WLTC_3b %-16s %7.2f ms per run (%.0f ns per 10 ms step), RMS error %.3f km/h, fuel %.1f g, final SOC %.3f\n",
           file, best * 1e3, best * 1e9 / sum[PT_SIM_SUM_STEPS], sum[PT_SIM_SUM_RMS_ERROR_KMH],
           sum[PT_SIM_SUM_FUEL_KG] * 1e3, sum[PT_SIM_SUM_FINAL_SOC]);
    pt_powertrain_free(p);
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    pt_cycle *c = NULL;
    if (pt_cycle_new_builtin(&c, "WLTC_3b") != PT_OK) return 1;
    int rc = bench(dir, "p2_simple.json", c) | bench(dir, "bev_simple.json", c) |
             bench(dir, "conventional_simple.json", c);
    pt_cycle_free(c);
    return rc;
}
