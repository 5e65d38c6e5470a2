/* Engine fuel-rate array form: ns per point over 10^6 feasible points
 * (random speed in [minimum running, max speed], torque in [drag, full
 * load]), best of 7 runs (thread CPU time), for the two built-in maps and a Willans engine.
 *
 * Then the build of an engine (pt_engine_new_builtin: parsing, checks, the
 * optimal line), best of 50 (thread CPU time), for the two maps and a
 * generic (Willans) engine. With an argument, the path of another build of
 * libpowertrain.so (e.g. the previous commit's), its builds are timed too,
 * interleaved with this one's, and the ratio printed: before and after in
 * one run on the same machine and load. */
#include <dlfcn.h>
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

typedef pt_status (*new_builtin_fn)(pt_engine **, const char *);
typedef void (*free_fn)(pt_engine *);

typedef struct engine_api {
    new_builtin_fn make;
    free_fn destroy;
} engine_api;

/* the symbols of another libpowertrain (a function pointer copied from
 * dlsym's object pointer, as POSIX allows) */
static int load_api(engine_api *a, const char *path)
{
    void *h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        fprintf(stderr, "%s: %s\n", path, dlerror());
        return 1;
    }
    void *m = dlsym(h, "pt_engine_new_builtin"), *f = dlsym(h, "pt_engine_free");
    if (!m || !f) return 1;
    memcpy(&a->make, &m, sizeof m);
    memcpy(&a->destroy, &f, sizeof f);
    return 0;
}

static double build_once(const engine_api *a, const char *name)
{
    pt_engine *e = NULL;
    double t0 = now();
    pt_status s = a->make(&e, name);
    double dt = now() - t0;
    a->destroy(e);
    return s == PT_OK ? dt : 1e30;
}

static int bench_build(const char *other)
{
    engine_api mine = {pt_engine_new_builtin, pt_engine_free}, old = {0};
    if (other && load_api(&old, other)) return 1;
    const char *names[] = {"engine_si41_geo_1l", "engine_ci60_mercedes_1p7l", "engine_generic_na_si"};
    for (int i = 0; i < 3; ++i) {
        double best = 1e30, best_old = 1e30;
        for (int r = 0; r < 50; ++r) {
            double t = build_once(&mine, names[i]);
            if (t < best) best = t;
            if (!other) continue;
            t = build_once(&old, names[i]);
            if (t < best_old) best_old = t;
        }
        if (best >= 1e30) return 1;
        if (other)
            printf("build %-26s %7.1f us (the other library: %7.1f us, %.1fx faster; best of 50, interleaved)\n",
                   names[i], best * 1e6, best_old * 1e6, best_old / best);
        else
            printf("build %-26s %7.1f us (best of 50)\n", names[i], best * 1e6);
    }
    return 0;
}

int main(int argc, char **argv)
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
    /* reference on the same machine and load: the core bilinear table (no
     * envelope checks) on the SI41 axes, at the same speeds */
    {
        static const double sx[] = {104.5, 149.2, 220.9, 292.5, 364.1, 435.7, 507.4, 552.2, 596.9};
        static const double sy[] = {6.8, 13.6, 20.4, 27.2, 33.8, 40.6, 47.4, 54.2, 61, 67.8, 74.6, 81.4};
        double z[9 * 12];
        for (int i = 0; i < 9 * 12; ++i) z[i] = 0.1 + 0.01 * i;
        pt_table2d *tb;
        if (pt_table2d_new(&tb, sx, 9, sy, 12, z, PT_EXTRAP_CLAMP) != PT_OK) return 1;
        for (size_t k = 0; k < N; ++k) t[k] = 6.8 + 74.6 * (double)((k * 2654435761u) % 1000) / 1000.0;
        double best = 1e30;
        for (int r = 0; r < RUNS; ++r) {
            double t0 = now();
            pt_table2d_eval_array(f, tb, w, t, N);
            double dt = now() - t0;
            if (dt < best) best = dt;
        }
        printf("%-28s %6.2f ns/point (reference: core pt_table2d_eval_array, 9 x 12 non-uniform)\n", "table2d",
               best * 1e9 / N);
        pt_table2d_free(tb);
    }
    free(w);
    free(t);
    free(f);
    rc |= bench_build(argc > 1 ? argv[1] : NULL);
    return rc;
}
