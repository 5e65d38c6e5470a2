/* The runs and properties of fuzz_run.h. */
#include "fuzz_run.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

void pt_fuzz_fail(const char *file, int line)
{
    fprintf(stderr, "%s:%d: property failed (last message: %s)\n", file, line, pt_last_error());
    abort();
}

void pt_fuzz_refused_with_message(pt_status s)
{
    need(s == PT_OK || pt_last_error()[0] != '\0');
}

/* |a - b| within rel of the larger magnitude (and 1e-9 absolute) */
static int close_to(double a, double b, double rel)
{
    return fabs(a - b) <= rel * fmax(fabs(a), fabs(b)) + 1e-9;
}

static void run_backward(const pt_powertrain *p, const pt_cycle *c)
{
    pt_backward *b = NULL;
    pt_status s = pt_backward_new(&b, p); /* PT_E_UNSUPPORTED for the planetary */
    pt_fuzz_refused_with_message(s);
    if (s == PT_OK) s = pt_backward_run(b, c, -1.0, 0);
    pt_fuzz_refused_with_message(s);
    if (s == PT_OK) {
        double f[PT_BWF_FIGURE_COUNT], dist;
        static const int needed[] = {PT_BWF_AUDIT_REL_ERROR, PT_BWF_FUEL_G, PT_BWF_FUEL_ENERGY_J, PT_BWF_SOC_FINAL,
                                     PT_BWF_DISTANCE_M};
        for (int i = 0; i < PT_BWF_FIGURE_COUNT; ++i) {
            /* a figure may be refused with a message (CO2 of an unknown fuel), never be non-finite */
            const pt_status fs = pt_backward_figure(&f[i], b, (pt_backward_figure_id)i);
            pt_fuzz_refused_with_message(fs);
            if (fs == PT_OK) need(isfinite(f[i]));
        }
        for (size_t i = 0; i < sizeof needed / sizeof *needed; ++i)
            need(pt_backward_figure(&f[needed[i]], b, (pt_backward_figure_id)needed[i]) == PT_OK);
        need(f[PT_BWF_AUDIT_REL_ERROR] <= 1e-6); /* the energy audit closes (backward.h) */
        need(f[PT_BWF_FUEL_G] >= 0.0 && f[PT_BWF_FUEL_ENERGY_J] >= 0.0);
        need(f[PT_BWF_SOC_FINAL] >= 0.0 && f[PT_BWF_SOC_FINAL] <= 1.0);
        need(pt_cycle_figure(&dist, c, PT_CYCLE_DISTANCE_M) == PT_OK);
        need(close_to(f[PT_BWF_DISTANCE_M], dist, 1e-9)); /* the trace is followed, met or missed */
    }
    pt_backward_free(b);
}

static void run_forward(const pt_powertrain *p, const pt_cycle *c)
{
    pt_sim *f = NULL;
    pt_status s = pt_sim_new(&f, p);
    pt_fuzz_refused_with_message(s);
    if (s != PT_OK) return;
    const double dt = 0.1;
    need(pt_sim_setup(f) == PT_OK && pt_sim_set_param(f, PT_SIM_P_DT, dt) == PT_OK);
    s = pt_sim_initialise(f);
    pt_fuzz_refused_with_message(s);
    double sum[PT_SIM_SUM_COUNT], duration;
    if (s == PT_OK && (s = pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, f, c, 1)) == PT_OK) {
        for (int i = 0; i < PT_SIM_SUM_COUNT; ++i) need(isfinite(sum[i]));
        need(sum[PT_SIM_SUM_FUEL_KG] >= 0.0 && sum[PT_SIM_SUM_DISTANCE_M] >= 0.0);
        need(sum[PT_SIM_SUM_FINAL_SOC] >= 0.0 && sum[PT_SIM_SUM_FINAL_SOC] <= 1.0);
        need(pt_cycle_figure(&duration, c, PT_CYCLE_DURATION_S) == PT_OK);
        /* the whole cycle is driven unless the tank ran dry */
        if (sum[PT_SIM_SUM_FUEL_EMPTY] == 0.0) need(fabs(sum[PT_SIM_SUM_STEPS] * dt - duration) <= dt + 1e-9);
    }
    pt_fuzz_refused_with_message(s);
    pt_sim_free(f);
}

static void run_dp(const pt_powertrain *p, const pt_cycle *c)
{
    pt_dpmodel *m = NULL;
    if (pt_dpmodel_new(&m, p, c) != PT_OK) return; /* no battery: no DP */
    need(pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, 11) == PT_OK);
    need(pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, 5) == PT_OK);
    pt_status s = pt_dpmodel_solve(m);
    pt_fuzz_refused_with_message(s);
    if (s == PT_OK) {
        double fuel, soc, stages;
        need(pt_dpmodel_figure(&fuel, m, PT_DPM_FUEL_G) == PT_OK && isfinite(fuel) && fuel >= 0.0);
        need(pt_dpmodel_figure(&soc, m, PT_DPM_SOC_FINAL) == PT_OK && soc >= 0.0 && soc <= 1.0);
        need(pt_dpmodel_figure(&stages, m, PT_DPM_STAGES) == PT_OK && stages >= 1.0 && stages < 4096.0);
        double series[4096], total = 0.0;
        size_t n = 0;
        need(pt_dpmodel_series(series, 4096, &n, m, PT_DPM_SERIES_FUEL_G) == PT_OK && n == (size_t)stages);
        for (size_t k = 0; k < n; ++k) need(isfinite(series[k]) && series[k] >= 0.0), total += series[k];
        need(close_to(total, fuel, 1e-9)); /* the trajectory's fuel is its total */
        need(pt_dpmodel_series(series, 4096, &n, m, PT_DPM_SERIES_SOC) == PT_OK && n == (size_t)stages + 1);
        need(series[n - 1] == soc);
    }
    pt_dpmodel_free(m);
}

void pt_fuzz_run(const pt_powertrain *p, const pt_cycle *c)
{
    for (int mode = PT_DRIVE_ELECTRIC; mode <= PT_DRIVE_HYBRID; ++mode) {
        double v;
        int32_t gear, lim;
        if (pt_perf_top_speed(&v, &gear, &lim, p, (pt_drive_mode)mode) == PT_OK) need(isfinite(v) && v >= 0.0);
    }
    run_backward(p, c);
    run_forward(p, c);
    run_dp(p, c);
}

pt_cycle *pt_fuzz_trapezoid(double peak)
{
    double t[21], v[21];
    for (int k = 0; k <= 20; ++k) t[k] = k, v[k] = peak * (k < 5 ? k / 5.0 : k > 15 ? (20 - k) / 5.0 : 1.0);
    pt_cycle *c = NULL;
    need(pt_cycle_new_from_arrays(&c, t, v, NULL, 21, 1.0) == PT_OK);
    return c;
}
