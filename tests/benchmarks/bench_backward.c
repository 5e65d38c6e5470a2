/* Backward drive-cycle simulation: microseconds per run of UDDS (1369 steps)
 * for the parallel hybrid tests/data/powertrains/p2_simple.json (rule-based
 * strategy, gear of least cost among 5: every gear, and the descent search),
 * best of 50 runs (thread CPU time); also per step and the other
 * architectures for comparison. The aim for the p2 run is at most 100 us. */
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

enum { RUNS = 50 };

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* control: NULL, or a "control" object added to the file's document */
static int bench(const char *dir, const char *file, const char *control, const pt_cycle *cycle)
{
    char path[1024], doc[65536];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    pt_powertrain *p = NULL;
    pt_backward *sim = NULL;
    pt_status s0;
    if (control) {
        FILE *f = fopen(path, "r");
        size_t len = f ? fread(doc, 1, sizeof doc - 256, f) : 0;
        if (f) fclose(f);
        while (len > 0 && doc[len - 1] != '}') --len; /* drop the closing brace, add the control object */
        snprintf(doc + len - 1, sizeof doc - len, ", \"control\": %s}", control);
        s0 = pt_powertrain_new_from_json(&p, doc, strlen(doc));
    } else {
        s0 = pt_powertrain_new_from_file(&p, path);
    }
    if (s0 != PT_OK || pt_backward_new(&sim, p) != PT_OK) {
        fprintf(stderr, "%s: %s\n", path, pt_last_error());
        pt_powertrain_free(p);
        return 1;
    }
    double best = 1e30, fuel = 0.0;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = now();
        pt_status s = pt_backward_run(sim, cycle, -1.0, 0);
        double dt = now() - t0;
        if (s != PT_OK) {
            fprintf(stderr, "%s: %s\n", path, pt_last_error());
            return 1;
        }
        if (dt < best) best = dt;
    }
    pt_backward_figure(&fuel, sim, PT_BWF_FUEL_G);
    size_t steps = pt_cycle_sample_count(cycle) - 1;
    printf("%-26s %-22s UDDS %8.1f us/run %7.1f ns/step (best of %d; fuel %.2f g)\n", file,
           control ? control : "", best * 1e6, best * 1e9 / (double)steps, RUNS, fuel);
    pt_backward_free(sim);
    pt_powertrain_free(p);
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data/powertrains";
    pt_cycle *udds = NULL;
    if (pt_cycle_new_builtin(&udds, "UDDS") != PT_OK) {
        fprintf(stderr, "%s\n", pt_last_error());
        return 1;
    }
    int rc = bench(dir, "p2_simple.json", NULL, udds);
    rc |= bench(dir, "p2_simple.json", "{\"gear_search\": \"descent\"}", udds);
    rc |= bench(dir, "conventional_simple.json", NULL, udds);
    rc |= bench(dir, "bev_simple.json", NULL, udds);
    rc |= bench(dir, "series_simple.json", NULL, udds);
    pt_cycle_free(udds);
    return rc;
}
