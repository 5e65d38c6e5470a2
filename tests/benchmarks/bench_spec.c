/* A car from its spec sheet to its FTP (UDDS, bags 1+2) and HWFET results:
 * milliseconds per car for pt_powertrain_new_from_spec_json + pt_backward_new
 * + two pt_backward_run, on examples/vehicles/spec_acura_ilx_2022.json
 * (thread CPU time; best and median of 30; the cycles are built once, as a
 * validation over many cars does). Also the parts. Aim (issue 13): at most
 * 2 ms per car. */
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
        fputs("usage: bench_spec SPEC.json\n", stderr);
        return 2;
    }
    static char text[16384];
    size_t len = bench_read(argv[1], text, sizeof text);
    pt_cycle *udds = NULL, *hwy = NULL;
    if (pt_cycle_new_builtin(&udds, "UDDS") != PT_OK || pt_cycle_new_builtin(&hwy, "HWFET") != PT_OK) return 1;
    double total[RUNS], build[RUNS], ftp = 0.0, hw = 0.0;
    for (int r = 0; r < RUNS; ++r) {
        double t0 = bench_now();
        pt_powertrain *p = NULL;
        pt_backward *b = NULL;
        if (pt_powertrain_new_from_spec_json(&p, text, len) != PT_OK || pt_backward_new(&b, p) != PT_OK) {
            fprintf(stderr, "%s: %s\n", argv[1], pt_last_error());
            return 1;
        }
        double t1 = bench_now();
        pt_backward_run(b, udds, -1.0, 0);
        pt_backward_figure(&ftp, b, PT_BWF_CO2_G_PER_KM);
        pt_backward_run(b, hwy, -1.0, 0);
        pt_backward_figure(&hw, b, PT_BWF_CO2_G_PER_KM);
        double t2 = bench_now();
        pt_backward_free(b);
        pt_powertrain_free(p);
        build[r] = 1e3 * (t1 - t0);
        total[r] = 1e3 * (t2 - t0);
    }
    qsort(total, RUNS, sizeof total[0], bench_cmp);
    qsort(build, RUNS, sizeof build[0], bench_cmp);
    printf("spec sheet -> FTP + HWFET, one car: best %.3f ms, median %.3f ms (build %.3f ms, runs %.3f ms); "
           "aim <= 2 ms\n", total[0], total[RUNS / 2], build[RUNS / 2], total[RUNS / 2] - build[RUNS / 2]);
    printf("  UDDS %.1f g/mi, HWFET %.1f g/mi CO2\n", ftp * 1.609344, hw * 1.609344);
    pt_cycle_free(udds);
    pt_cycle_free(hwy);
    return 0;
}
