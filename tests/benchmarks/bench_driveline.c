/* Driveline array queries: ns per point of the gearbox input (backward)
 * conversion, the coupler torque split and the planetary engine point over
 * a motor-speed grid (the DP's inner loops), over 1e6 points. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void)
{
    enum { N = 1000000, REPS = 5 };
    const char *gb = "{\"ratios\": [4.428, 2.087, 1.406, 0.944, 0.647], \"efficiency\": 0.95}";
    const char *cp = "{\"ratio_1\": 1.8, \"ratio_2\": 7.38, \"efficiency_1\": 0.96, \"efficiency_2\": 0.97}";
    const char *pg = "{\"ring_to_sun_ratio\": 2.546, \"engine\": \"carrier\", \"motor\": \"sun\", \"output\": \"ring\","
                     " \"speed_limit_rad_s\": {\"sun\": 1000, \"carrier\": 400}}";
    double *w = malloc(N * sizeof *w), *t = malloc(N * sizeof *t), *a = malloc(N * sizeof *a);
    double *b = malloc(N * sizeof *b), *c = malloc(N * sizeof *c);
    int32_t *gears = malloc(N * sizeof *gears), *ok = malloc(N * sizeof *ok);
    if (!w || !t || !a || !b || !c || !gears || !ok) return 1;
    for (int k = 0; k < N; ++k) {
        w[k] = (k % 400) * 0.5 - 20.0;
        t[k] = (k % 13) * 100.0 - 500.0;
        gears[k] = 1 + k % 5;
    }
    pt_gearbox *g;
    pt_coupler *cpl;
    pt_planetary *p;
    if (pt_gearbox_new_from_json(&g, gb, strlen(gb)) != PT_OK || pt_coupler_new_from_json(&cpl, cp, strlen(cp)) != PT_OK ||
        pt_planetary_new_from_json(&p, pg, strlen(pg)) != PT_OK) {
        fprintf(stderr, "%s\n", pt_last_error());
        return 1;
    }
    double best = 1e30, sum = 0.0;
    for (int rep = 0; rep < REPS; ++rep) {
        double t0 = now();
        pt_gearbox_input_array(a, b, g, gears, w, t, N);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += b[N / 2];
    }
    printf("gearbox input_array: %.2f ns/point\n", best / N * 1e9);
    for (int k = 0; k < N; ++k) c[k] = (k % 201) * 0.01 - 0.5; /* shares */
    best = 1e30;
    for (int rep = 0; rep < REPS; ++rep) {
        double t0 = now();
        pt_coupler_split_array(a, b, cpl, 800.0, 35.0, c, N);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += a[N / 2];
    }
    printf("coupler split_array: %.2f ns/point\n", best / N * 1e9);
    for (int k = 0; k < N; ++k) c[k] = -1000.0 + 2000.0 * (k % 261) / 260.0; /* motor grid */
    best = 1e30;
    for (int rep = 0; rep < REPS; ++rep) {
        double t0 = now();
        pt_planetary_engine_points(a, b, w, ok, p, 120.0, 800.0, c, N);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += a[N / 2] + ok[N / 3];
    }
    printf("planetary engine_points: %.2f ns/point\n", best / N * 1e9);
    printf("(checksum %g)\n", sum);
    pt_gearbox_free(g);
    pt_coupler_free(cpl);
    pt_planetary_free(p);
    free(w); free(t); free(a); free(b); free(c); free(gears); free(ok);
    return 0;
}
