/* A full performance evaluation of one vehicle (paper 000's HEV, hybrid
 * mode, and its ICE with 5 gears, engine mode): top speed, maximum grade,
 * 0-100 km/h and the five curves (101 points, best gear, and per gear for
 * the tractive force); the best of 15 runs, in microseconds. Aim: < 1 ms. */
#include <stdio.h>
#include <time.h>

#include <powertrain.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double sink;

static int evaluate(const pt_powertrain *p, pt_drive_mode m)
{
    enum { N = 101 };
    double v, gr, ang, sp[N], y[N], t;
    int32_t gear, lim, ng = 0;
    if (pt_perf_top_speed(&v, &gear, &lim, p, m) != PT_OK) return 1;
    sink += v;
    if (pt_perf_max_grade(&gr, &ang, &v, &gear, &lim, p, m, 0) != PT_OK) return 1;
    sink += gr;
    if (pt_perf_accel_time(&t, NULL, NULL, 0, NULL, p, m, 0.0, 100.0 / 3.6, 0.0, 0) != PT_OK) return 1;
    sink += t;
    pt_powertrain_info(NULL, &ng, p);
    for (int k = 0; k <= PT_PERF_CURVE_GRADE_ANGLE; ++k) {
        if (pt_perf_curve(sp, y, N, NULL, p, m, (pt_perf_curve_kind)k, 0, N, 0) != PT_OK) return 1;
        sink += y[N / 2];
    }
    for (int32_t g = 1; g <= ng; ++g) {
        if (pt_perf_curve(sp, y, N, NULL, p, m, PT_PERF_CURVE_TRACTIVE_FORCE, g, N, 0) != PT_OK) return 1;
        sink += y[N / 2];
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "examples/vehicles";
    const char *files[2] = {"paper000_hev.json", "paper000_ice.json"};
    const pt_drive_mode modes[2] = {PT_DRIVE_HYBRID, PT_DRIVE_ENGINE};
    for (int f = 0; f < 2; ++f) {
        char path[1024];
        snprintf(path, sizeof path, "%s/%s", dir, files[f]);
        pt_powertrain *p;
        if (pt_powertrain_new_from_file(&p, path) != PT_OK) {
            fprintf(stderr, "bench_perf: %s\n", pt_last_error());
            return 1;
        }
        double best = 1e30;
        for (int r = 0; r < 15; ++r) {
            double t0 = now();
            if (evaluate(p, modes[f]) != 0) {
                fprintf(stderr, "bench_perf: %s\n", pt_last_error());
                pt_powertrain_free(p);
                return 1;
            }
            double dt = now() - t0;
            if (dt < best) best = dt;
        }
        printf("full performance evaluation, %s (%s mode): %.0f us (aim < 1000 us)\n", files[f],
               modes[f] == PT_DRIVE_HYBRID ? "hybrid" : "engine", best * 1e6);
        pt_powertrain_free(p);
    }
    return sink == 0.0;
}
