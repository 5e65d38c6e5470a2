/* EPA's FTP-75 with its cold start (pt_backward_ftp75: the cold UDDS of
 * bags 1-2 and bag 3 after the soak; the first call on a simulator also
 * builds the built-in UDDS) against one hot UDDS run, and a cold UDDS run against a hot one (the cost of the
 * engine's thermal state per step), on the spec sheet of
 * examples/vehicles/spec_acura_ilx_2022.json. Thread CPU time, best and
 * median of 30. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain.h>

#include "bench_util.h"

enum { RUNS = 30 };

int main(int argc, char **argv)
{
    if (argc < 2) {
        fputs("usage: bench_ftp75 SPEC.json\n", stderr);
        return 2;
    }
    static char text[16384];
    size_t len = bench_read(argv[1], text, sizeof text);
    pt_cycle *udds = NULL;
    pt_powertrain *p = NULL;
    pt_backward *b = NULL;
    if (pt_cycle_new_builtin(&udds, "UDDS") != PT_OK || pt_powertrain_new_from_spec_json(&p, text, len) != PT_OK ||
        pt_backward_new(&b, p) != PT_OK) {
        fprintf(stderr, "%s: %s\n", argv[1], pt_last_error());
        return 1;
    }
    double hot[RUNS], cold[RUNS], ftp[RUNS];
    for (int r = 0; r < RUNS; ++r) {
        double t0 = bench_now();
        pt_backward_set_param(b, PT_BWP_ENGINE_THERMAL, 0.0);
        pt_backward_run(b, udds, -1.0, 0);
        double t1 = bench_now();
        pt_backward_set_param(b, PT_BWP_ENGINE_THERMAL, 1.0);
        pt_backward_run(b, udds, -1.0, 0);
        double t2 = bench_now();
        pt_backward_set_param(b, PT_BWP_ENGINE_THERMAL, 0.0);
        if (pt_backward_ftp75(b, -1.0) != PT_OK) {
            fprintf(stderr, "%s\n", pt_last_error());
            return 1;
        }
        double t3 = bench_now();
        hot[r] = 1e3 * (t1 - t0);
        cold[r] = 1e3 * (t2 - t1);
        ftp[r] = 1e3 * (t3 - t2);
    }
    qsort(hot, RUNS, sizeof hot[0], bench_cmp);
    qsort(cold, RUNS, sizeof cold[0], bench_cmp);
    qsort(ftp, RUNS, sizeof ftp[0], bench_cmp);
    double co2 = 0.0, share = 0.0;
    pt_backward_ftp_figure(&co2, b, PT_FTP_COMPOSITE_CO2_G_PER_KM);
    pt_backward_ftp_figure(&share, b, PT_FTP_COLD_START_SHARE);
    printf("UDDS hot: best %.3f ms, median %.3f ms; UDDS from 25 C: best %.3f ms, median %.3f ms (thermal state "
           "+%.1f %%)\n", hot[0], hot[RUNS / 2], cold[0], cold[RUNS / 2], 100.0 * (cold[RUNS / 2] / hot[RUNS / 2] - 1.0));
    printf("FTP-75 with cold start (cold UDDS + bag 3): best %.3f ms, median %.3f ms (%.2f hot UDDS runs)\n",
           ftp[0], ftp[RUNS / 2], ftp[RUNS / 2] / hot[RUNS / 2]);
    double first[RUNS];
    for (int r = 0; r < RUNS; ++r) { /* a new simulator each time: its first FTP builds the UDDS */
        pt_backward *nb = NULL;
        double t0 = bench_now();
        if (pt_backward_new(&nb, p) != PT_OK || pt_backward_ftp75(nb, -1.0) != PT_OK) return 1;
        first[r] = 1e3 * (bench_now() - t0);
        pt_backward_free(nb);
    }
    qsort(first, RUNS, sizeof first[0], bench_cmp);
    printf("  the first FTP-75 of a new simulator (the UDDS built): best %.3f ms, median %.3f ms\n", first[0],
           first[RUNS / 2]);
    printf("  composite CO2 %.1f g/mi, cold start +%.2f %%\n", co2 * 1.609344, 100.0 * share);
    pt_backward_free(b);
    pt_powertrain_free(p);
    pt_cycle_free(udds);
    return 0;
}
