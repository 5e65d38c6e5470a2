/* Batch runs (pt_batch_run): runs per second for 1,000 and 10,000 backward
 * UDDS runs of 100 varied vehicles (five architectures of
 * tests/data/powertrains at 20 masses each, 0.8-1.2 x the file's) on 1 and
 * 2 threads, wall time (best of 3), against the same runs one by one
 * (pt_backward_run in a loop, thread CPU time). The aim: 10,000
 * runs on 2 cores in <= 1 s, the cost linear in the runs. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

enum { NVEH = 100, REPEAT = 3 };

static double clock_s(clockid_t id)
{
    struct timespec ts;
    clock_gettime(id, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall(void) { return clock_s(CLOCK_MONOTONIC); }
/* CPU time of all threads: on a shared machine it counts only this
 * process's time slices (the wall time counts the others' too) */
static double cpu(void) { return clock_s(CLOCK_PROCESS_CPUTIME_ID); }

/* vehicle i: file i % 5 with its "mass_kg" scaled */
static pt_powertrain *vehicle(const char *dir, int i)
{
    static const char *files[5] = {"p2_simple.json", "conventional_simple.json", "bev_simple.json",
                                   "series_simple.json", "coupled_simple.json"};
    char path[1024], doc[65536], out[66000];
    snprintf(path, sizeof path, "%s/%s", dir, files[i % 5]);
    FILE *f = fopen(path, "r");
    size_t len = f ? fread(doc, 1, sizeof doc - 1, f) : 0;
    if (f) fclose(f);
    doc[len] = 0;
    char *m = strstr(doc, "\"mass_kg\":");
    if (!m) return NULL;
    char *end;
    double mass = strtod(m + 10, &end) * (0.8 + 0.4 * (i / 5) / 19.0);
    snprintf(out, sizeof out, "%.*s\"mass_kg\": %.6g%s", (int)(m - doc), doc, mass, end);
    pt_powertrain *p = NULL;
    if (pt_powertrain_new_from_json(&p, out, strlen(out)) != PT_OK) fprintf(stderr, "%s: %s\n", path, pt_last_error());
    return p;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data/powertrains";
    pt_powertrain *p[NVEH];
    pt_cycle *udds;
    double t0 = wall();
    for (int i = 0; i < NVEH; ++i)
        if (!(p[i] = vehicle(dir, i))) return 1;
    double tb = wall() - t0;
    if (pt_cycle_new_builtin(&udds, "UDDS") != PT_OK) return 1;
    printf("%d vehicles built in %.1f ms (%.0f us each; not in the figures below)\n", NVEH, tb * 1e3, tb * 1e6 / NVEH);
    /* one by one, for reference */
    {
        double best = 1e30;
        for (int r = 0; r < REPEAT; ++r) {
            double s = wall();
            for (int i = 0; i < NVEH; ++i) {
                pt_backward *sim;
                if (pt_backward_new(&sim, p[i]) != PT_OK || pt_backward_run(sim, udds, -1.0, 0) != PT_OK) return 1;
                pt_backward_free(sim);
            }
            double dt = wall() - s;
            if (dt < best) best = dt;
        }
        printf("one by one (pt_backward_new + run): %6.1f us per UDDS run (%d runs, best of %d)\n", best * 1e6 / NVEH,
               NVEH, REPEAT);
    }
    int sizes[2] = {1000, 10000};
    for (int si = 0; si < 2; ++si) {
        pt_batch *b;
        if (pt_batch_new(&b) != PT_OK) return 1;
        for (int i = 0; i < NVEH; ++i) pt_batch_add_powertrain(NULL, b, p[i], NULL);
        for (int k = 0; k < sizes[si] / NVEH; ++k) pt_batch_add_cycle(NULL, b, udds, "UDDS");
        for (int threads = 1; threads <= 2; ++threads) {
            double best = 1e30, best_cpu = 1e30;
            for (int r = 0; r < REPEAT; ++r) {
                double s = wall(), c = cpu();
                if (pt_batch_run(b, threads, NULL, NULL) != PT_OK) {
                    fprintf(stderr, "%s\n", pt_last_error());
                    return 1;
                }
                double dt = wall() - s, dc = cpu() - c;
                if (dt < best) best = dt;
                if (dc < best_cpu) best_cpu = dc;
            }
            printf("batch %5d runs, %d thread%s: %7.3f s, %8.0f runs/s, %6.1f us per run (wall, best of %d); "
                   "CPU %6.1f us per run\n",
                   sizes[si], threads, threads > 1 ? "s" : " ", best, sizes[si] / best, best * 1e6 / sizes[si], REPEAT,
                   best_cpu * 1e6 / sizes[si]);
        }
        pt_batch_free(b);
    }
    for (int i = 0; i < NVEH; ++i) pt_powertrain_free(p[i]);
    pt_cycle_free(udds);
    return 0;
}
