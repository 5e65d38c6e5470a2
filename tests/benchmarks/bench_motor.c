/* Benchmark: ns per point of the array fast paths used by DP:
 *   pt_motor_electric_power_array on the ADVISOR PM25 map (bilinear loss
 *   lookup + envelope check per point), and pt_battery_current_array on the
 *   NiMH Insight pack (SOC lookup + eq. 11 per point), 10^6 points each,
 *   best of 15 runs. Points are pseudo-random inside the envelope so the
 *   branch predictor sees a realistic mix. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include <powertrain.h>

#define N 1000000
#define RUNS 15

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts); /* CPU time: the machine may be shared */
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static uint64_t rng = 88172645463325252ull;
static double uniform(void) /* xorshift64, in [0, 1) */
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return (double)(rng >> 11) * (1.0 / 9007199254740992.0);
}

int main(void)
{
    double *a = malloc(N * sizeof *a), *b = malloc(N * sizeof *b), *out = malloc(N * sizeof *out);
    int32_t *flags = malloc(N * sizeof *flags);
    if (!a || !b || !out || !flags) return 1;
    pt_motor *m = NULL;
    pt_battery *bat = NULL;
    if (pt_motor_new_builtin(&m, "motor_pm25_mannesmann_sachs") != PT_OK ||
        pt_battery_new_builtin(&bat, "battery_nimh6_insight") != PT_OK) {
        fprintf(stderr, "bench_motor: %s\n", pt_last_error());
        return 1;
    }
    double wmax;
    pt_motor_param(&wmax, m, PT_MOTOR_MAX_SPEED_RAD_S);
    for (size_t k = 0; k < N; ++k) {
        double w = wmax * uniform(), tmax;
        pt_motor_max_torque(&tmax, m, w, PT_MOTOR_PEAK);
        a[k] = w;
        b[k] = tmax * (2.0 * uniform() - 1.0);
    }
    double best = 1e30, sum = 0.0;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = now();
        if (pt_motor_electric_power_array(out, flags, m, a, b, N, PT_MOTOR_PEAK) != PT_OK) {
            fprintf(stderr, "bench_motor: %s\n", pt_last_error());
            return 1;
        }
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += out[r];
    }
    printf("motor electric power (PM25 map, flags): %.2f ns/point over %d points\n", best * 1e9 / N, N);
    best = 1e30;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = now();
        pt_motor_electric_power_array(out, NULL, m, a, b, N, PT_MOTOR_PEAK);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += out[r];
    }
    printf("motor electric power (PM25 map, no flags): %.2f ns/point\n", best * 1e9 / N);

    double pmax, pmin;
    for (size_t k = 0; k < N; ++k) {
        a[k] = uniform();
        pt_battery_power_limits(&pmax, &pmin, bat, a[k]);
        double u = uniform();
        b[k] = u < 0.5 ? pmin * (1.0 - 2.0 * u) : pmax * (2.0 * u - 1.0);
    }
    best = 1e30;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = now();
        if (pt_battery_current_array(out, flags, bat, a, b, N) != PT_OK) {
            fprintf(stderr, "bench_motor: %s\n", pt_last_error());
            return 1;
        }
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += out[r];
    }
    printf("battery current (NiMH Insight, flags): %.2f ns/point over %d points\n", best * 1e9 / N, N);
    printf("(checksum %.6g)\n", sum);
    pt_motor_free(m);
    pt_battery_free(bat);
    free(a);
    free(b);
    free(out);
    free(flags);
    return 0;
}
