/* Engine fuel-rate array form: ns per point over 10^6 feasible points
 * (random speed in [minimum running, max speed], torque in [drag, full
 * load]), best of 7 runs (thread CPU time), for the two built-in maps and a Willans engine. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

enum { N = 1000000, RUNS = 7 };

/* CPU time of this thread: the machine is shared, so wall time would count
 * other processes' time slices. */
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int bench(const char *label, pt_engine *e, double *w, double *t, double *f)
{
    double lo, hi;
    pt_engine_speed_limits(NULL, &lo, NULL, &hi, e);
    unsigned long long x = 88172645463325252ULL; /* xorshift64, fixed seed */
    for (size_t k = 0; k < N; ++k) {
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        double u = (double)(x >> 11) / 9007199254740992.0;
        x ^= x << 13, x ^= x >> 7, x ^= x << 17;
        double v = (double)(x >> 11) / 9007199254740992.0;
        double tm, td;
        w[k] = lo + (hi - lo) * u;
        pt_engine_max_torque(&tm, e, w[k]);
        pt_engine_drag_torque(&td, e, w[k]);
        t[k] = td + (tm - td) * v;
    }
    double best = 1e30, sum = 0.0;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = now();
        pt_status s = pt_engine_fuel_rate_array(f, e, w, t, N);
        double dt = now() - t0;
        if (s != PT_OK) {
            fprintf(stderr, "%s: %s\n", label, pt_last_error());
            return 1;
        }
        if (dt < best) best = dt;
        sum += f[r * 1000];
    }
    printf("%-28s %6.2f ns/point (fuel rate array, %d points, best of %d; checksum %.6g)\n", label,
           best * 1e9 / N, N, RUNS, sum);
    return 0;
}

int main(void)
{
    double *w = malloc(N * sizeof *w), *t = malloc(N * sizeof *t), *f = malloc(N * sizeof *f);
    if (!w || !t || !f) return 1;
    int rc = 0;
    const char *names[] = {"engine_si41_geo_1l", "engine_ci60_mercedes_1p7l"};
    for (int i = 0; i < 2; ++i) {
        pt_engine *e;
        if (pt_engine_new_builtin(&e, names[i]) != PT_OK) return 1;
        rc |= bench(names[i], e, w, t, f);
        if (i == 1) {
            pt_engine *fit;
            if (pt_engine_fit_willans(&fit, NULL, NULL, e, 0.0, 0.084, 4) != PT_OK) return 1;
            rc |= bench("Willans fit of CI60", fit, w, t, f);
            pt_engine_free(fit);
        }
        pt_engine_free(e);
    }
    free(w);
    free(t);
    free(f);
    return rc;
}
