/* The DP with a discrete state: paper 001's plug-in hybrid on UDDS and
 * WLTC 3b, 61 SOC points x 21 splits x 6 gears, without modes, with the
 * engine state (starts priced at the vehicle's 0.3 g) and with engine state
 * x gear (shifts priced at 0.5 g). Prints the best of five solves (stage
 * tables reused), ns per (stage x state x control), memory, fuel, starts
 * and shifts, on one thread and on two.
 *
 *   bench_dp_modes [SOURCE_ROOT] */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include <powertrain.h>

static double fig(const pt_dpmodel *m, pt_dpmodel_figure_id f)
{
    double v = (double)NAN;
    pt_dpmodel_figure(&v, m, f);
    return v;
}

static void run(const pt_powertrain *p, const char *cycle, double start_fuel, double shift_cost, int threads)
{
    pt_cycle *c = NULL;
    pt_dpmodel *m = NULL;
    if (pt_cycle_new_builtin(&c, cycle) != PT_OK || pt_dpmodel_new(&m, p, c) != PT_OK) {
        fprintf(stderr, "bench_dp_modes: %s\n", pt_last_error());
        exit(1);
    }
    pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 61);
    pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 21);
    pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, 0.5);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MIN, 0.49);
    pt_dpmodel_set_param(m, PT_DPM_FINAL_MAX, 0.51);
    pt_dpmodel_set_param(m, PT_DPM_START_FUEL_G, start_fuel);
    pt_dpmodel_set_param(m, PT_DPM_SHIFT_COST_G, shift_cost);
    pt_dpmodel_set_param(m, PT_DPM_THREADS, threads);
    double best = HUGE_VAL;
    for (int r = 0; r < 5; ++r) {
        if (pt_dpmodel_solve(m) != PT_OK) {
            fprintf(stderr, "bench_dp_modes: %s\n", pt_last_error());
            exit(1);
        }
        double t = fig(m, PT_DPM_SOLVE_TIME_S);
        best = t < best ? t : best;
    }
    double evals = fig(m, PT_DPM_STAGES) * 61 * fig(m, PT_DPM_ACTIVE_CONTROLS);
    printf("%-8s modes %2.0f  %d thread%s  %8.2f ms  %5.2f ns/eval  %6.1f MB  fuel %7.2f g  starts %3.0f  shifts %4.0f\n",
           cycle, fig(m, PT_DPM_MODES), threads, threads > 1 ? "s" : " ", 1e3 * best, 1e9 * best / evals,
           fig(m, PT_DPM_MEMORY_BYTES) / 1e6, fig(m, PT_DPM_FUEL_G), fig(m, PT_DPM_ENGINE_STARTS),
           fig(m, PT_DPM_GEAR_SHIFTS));
    pt_dpmodel_free(m);
    pt_cycle_free(c);
}

int main(int argc, char **argv)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/examples/vehicles/paper001_tmed_phev.json", argc > 1 ? argv[1] : ".");
    pt_powertrain *p = NULL;
    if (pt_powertrain_new_from_file(&p, path) != PT_OK) {
        fprintf(stderr, "bench_dp_modes: %s\n", pt_last_error());
        return 1;
    }
    const char *cycles[2] = {"UDDS", "WLTC_3b"};
    for (int c = 0; c < 2; ++c)
        for (int threads = 1; threads <= 2; ++threads) {
            run(p, cycles[c], 0.0, 0.0, threads);
            run(p, cycles[c], 0.3, 0.0, threads);
            run(p, cycles[c], 0.3, 0.5, threads);
        }
    pt_powertrain_free(p);
    return 0;
}
