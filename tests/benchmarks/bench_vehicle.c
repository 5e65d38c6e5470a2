/* Vehicle array queries: ns per point of the tractive force demand (wheeled)
 * and of the track forces with turning (tracked), over 1e6 points. */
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
    const char *car = "{\"type\": \"vehicle\", \"mass_kg\": 1500, \"drag_coefficient\": 0.30, \"frontal_area_m2\": 2.2,"
                      " \"rolling_resistance_coefficient\": 0.015, \"wheel_radius_m\": 0.32}";
    const char *hetv = "{\"type\": \"vehicle\", \"body\": \"tracked\", \"mass_kg\": 13850, \"sprocket_radius_m\": 0.26,"
                       " \"drag_coefficient\": 1.1, \"frontal_area_m2\": 5.5, \"rolling_resistance_coefficient\": 0.07,"
                       " \"tread_m\": 2.5, \"track_contact_length_m\": 3.3, \"cg_height_m\": 1,"
                       " \"terrains\": [{\"name\": \"hard\", \"lateral_resistance_max\": 0.5},"
                       " {\"name\": \"soft\", \"compaction_resistance_n\": 1500, \"lateral_resistance_max\": 0.7}]}";
    double *v = malloc(N * sizeof *v), *a = malloc(N * sizeof *a), *g = malloc(N * sizeof *g);
    double *r = malloc(N * sizeof *r), *f = malloc(N * sizeof *f), *p = malloc(N * sizeof *p);
    double *o = malloc(N * sizeof *o), *in = malloc(N * sizeof *in);
    int32_t *t = malloc(N * sizeof *t);
    if (!v || !a || !g || !r || !f || !p || !o || !in || !t) return 1;
    for (int k = 0; k < N; ++k) {
        v[k] = (k % 400) * 0.01;
        a[k] = (k % 7) * 0.1 - 0.3;
        g[k] = (k % 11) * 0.01 - 0.05;
        r[k] = (k % 5) ? 20.0 + (k % 50) : 0.0;
        t[k] = k % 2;
    }
    pt_vehicle *w, *tr;
    if (pt_vehicle_new_from_json(&w, car, strlen(car)) != PT_OK ||
        pt_vehicle_new_from_json(&tr, hetv, strlen(hetv)) != PT_OK) {
        fprintf(stderr, "%s\n", pt_last_error());
        return 1;
    }
    double best = 1e30, sum = 0.0;
    for (int rep = 0; rep < REPS; ++rep) {
        double t0 = now();
        pt_vehicle_tractive_force_array(f, p, w, v, a, g, N);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += f[N / 2];
    }
    printf("vehicle tractive_force_array: %.2f ns/point\n", best / N * 1e9);
    best = 1e30;
    for (int rep = 0; rep < REPS; ++rep) {
        double t0 = now();
        pt_vehicle_track_forces_array(o, in, NULL, p, tr, v, a, g, r, t, N);
        double dt = now() - t0;
        if (dt < best) best = dt;
        sum += o[N / 2];
    }
    printf("vehicle track_forces_array: %.2f ns/point\n", best / N * 1e9);
    printf("(checksum %g)\n", sum);
    pt_vehicle_free(w);
    pt_vehicle_free(tr);
    free(v); free(a); free(g); free(r); free(f); free(p); free(o); free(in); free(t);
    return 0;
}
