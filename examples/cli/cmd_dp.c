/* powertrain dp VEHICLE.json --cycle NAME|FILE [options]: the optimal
 * energy management by dynamic programming (pt_dpmodel), or ECMS with
 * --ecms. Progress goes to stderr when it is a terminal. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <powertrain.h>

#include "charts.h"
#include "commands.h"
#include "usage.h"
#include "load.h"
#include "out.h"

static void dp_usage(void) { cli_usage(stderr, "dp"); }

static int progress_tty(int32_t done, int32_t total, void *ud)
{
    cli_progress_update(ud, done, total);
    return 0;
}

static int parse_num(const char *opt, const char *text, double *out)
{
    char *end = NULL;
    double v = text ? strtod(text, &end) : (double)NAN;
    if (!text || end == text || *end != '\0' || !isfinite(v)) {
        fprintf(stderr, "powertrain dp: %s: expected a number, got '%s'\n", opt, text ? text : "");
        return 0;
    }
    *out = v;
    return 1;
}

static void json_series(cli_json *j, const pt_dpmodel *m, const char *key, int32_t which, size_t n)
{
    double *v = malloc(n * sizeof *v);
    size_t needed;
    if (!v || pt_dpmodel_series(v, n, &needed, m, which) != PT_OK) {
        free(v);
        return;
    }
    cli_json_open(j, key, '[');
    for (size_t k = 0; k < needed; ++k) {
        char buf[32];
        for (int p = 15; p <= 17; ++p) {
            snprintf(buf, sizeof buf, "%.*g", p, v[k]);
            if (strtod(buf, NULL) == v[k]) break;
        }
        cli_json_raw_value(j, buf);
    }
    cli_json_close(j, ']');
    free(v);
}

/* The optimal trajectory: speed of the cycle, SOC and modes (paper 002 Fig. 9-10). */
static int write_chart(const char *path, const pt_dpmodel *m, const pt_cycle *c, const char *vehicle, bool ecms)
{
    size_t n = pt_cycle_sample_count(c), needed;
    if (n < 2) return -1;
    double *t = malloc(n * sizeof *t), *v = malloc(n * sizeof *v), *soc = malloc(n * sizeof *soc),
           *mode = malloc(n * sizeof *mode);
    int rc = (t && v && soc && mode) ? 0 : -1;
    if (rc == 0 && (pt_cycle_column(t, n, &needed, c, PT_CYCLE_COL_TIME_S) != PT_OK ||
                    pt_cycle_column(v, n, &needed, c, PT_CYCLE_COL_MEAN_SPEED_M_S) != PT_OK ||
                    pt_dpmodel_series(soc, n, &needed, m, PT_DPM_SERIES_SOC) != PT_OK ||
                    pt_dpmodel_series(mode, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_MODE) != PT_OK))
        rc = -1;
    if (rc == 0) {
        char title[200];
        snprintf(title, sizeof title, "%s on %s (%s)", vehicle, pt_cycle_name(c), ecms ? "ECMS" : "DP");
        rc = chart_cycle(path, title, t, v, soc, mode, n - 1); /* one value per step */
    }
    free(t);
    free(v);
    free(soc);
    free(mode);
    return rc;
}

static int write_engine_chart(const char *path, const pt_dpmodel *m, const pt_powertrain *p, const pt_cycle *c,
                              const char *vehicle)
{
    size_t n = pt_cycle_sample_count(c), needed;
    double *w = malloc(n * sizeof *w), *t = malloc(n * sizeof *t), *on = malloc(n * sizeof *on);
    int rc = (w && t && on && pt_dpmodel_series(w, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_SPEED) == PT_OK &&
              pt_dpmodel_series(t, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_TORQUE) == PT_OK &&
              pt_dpmodel_series(on, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_ENGINE_ON) == PT_OK)
                 ? 0
                 : -1;
    if (rc == 0) {
        char title[200];
        snprintf(title, sizeof title, "%s on %s: engine operating points (DP)", vehicle, pt_cycle_name(c));
        rc = chart_engine(path, title, p, w, t, on, n - 1);
    }
    free(w);
    free(t);
    free(on);
    return rc;
}

enum { ECMS_ONLY = 1, DP_ONLY = 2 };

int cmd_dp(const cli_opts *o, int argc, char **argv)
{
    const char *vehicle = NULL, *cycle_spec = NULL;
    bool ecms = false, trajectory = false;
    const char *svg = NULL, *svg_engine = NULL;
    struct {
        const char *opt;
        pt_dpmodel_param param;
        int only; /* 0: both methods; ECMS_ONLY, DP_ONLY: the other refuses it */
        double value;
        bool set;
    } nums[] = {
        {"--soc-points", PT_DPM_SOC_POINTS, 0, 0, false},
        {"--split-points", PT_DPM_SPLIT_POINTS, 0, 0, false},
        {"--soc0", PT_DPM_SOC_INITIAL, 0, 0, false},
        {"--soc-min", PT_DPM_SOC_MIN, 0, 0, false},
        {"--soc-max", PT_DPM_SOC_MAX, 0, 0, false},
        {"--final-min", PT_DPM_FINAL_MIN, DP_ONLY, 0, false},   /* ECMS aims at SOC_0 (--ecms-tolerance) */
        {"--final-max", PT_DPM_FINAL_MAX, DP_ONLY, 0, false},
        {"--final-tolerance", PT_DPM_FINAL_TOLERANCE, DP_ONLY, 0, false},
        {"--soc-correction-eff", PT_DPM_SOC_CORRECTION_EFF, 0, 0, false},
        {"--gear", PT_DPM_GEAR, 0, 0, false},
        {"--threads", PT_DPM_THREADS, 0, 0, false},
        {"--start-fuel", PT_DPM_START_FUEL_G, 0, 0, false},
        {"--shift-cost", PT_DPM_SHIFT_COST_G, DP_ONLY, 0, false}, /* ECMS, step by step, cannot price a shift */
        {"--ecms-tolerance", PT_DPM_ECMS_TOLERANCE, ECMS_ONLY, 0, false},
        {"--ecms-s-max", PT_DPM_ECMS_S_MAX, ECMS_ONLY, 0, false},
        {"--ecms-feedback", PT_DPM_ECMS_FEEDBACK, ECMS_ONLY, 0, false},
    };
    const size_t n_nums = sizeof nums / sizeof *nums;
    for (int i = 0; i < argc; ++i) {
        const char *a = argv[i];
        bool matched = false;
        for (size_t q = 0; q < n_nums && !matched; ++q)
            if (strcmp(a, nums[q].opt) == 0) {
                matched = true;
                if (!parse_num(a, i + 1 < argc ? argv[i + 1] : NULL, &nums[q].value)) {
                    dp_usage();
                    return 2;
                }
                nums[q].set = true;
                ++i;
            }
        if (matched) continue;
        if (strcmp(a, "--cycle") == 0) {
            if (i + 1 >= argc) {
                dp_usage();
                return 2;
            }
            cycle_spec = argv[++i];
        } else if (strcmp(a, "--ecms") == 0) {
            ecms = true;
        } else if (strcmp(a, "--trajectory") == 0) {
            trajectory = true;
        } else if (strcmp(a, "--svg") == 0 && i + 1 < argc) {
            svg = argv[++i];
        } else if (strcmp(a, "--svg-engine") == 0 && i + 1 < argc) {
            svg_engine = argv[++i];
        } else if (a[0] == '-' && a[1] == '-') {
            fprintf(stderr, "powertrain dp: unknown option '%s'\n", a);
            dp_usage();
            return 2;
        } else if (!vehicle) {
            vehicle = a;
        } else {
            fprintf(stderr, "powertrain dp: unexpected argument '%s'\n", a);
            dp_usage();
            return 2;
        }
    }
    if (!vehicle || !cycle_spec) {
        dp_usage();
        return 2;
    }
    for (size_t q = 0; q < n_nums; ++q)
        if (nums[q].set && nums[q].only == (ecms ? DP_ONLY : ECMS_ONLY)) {
            fprintf(stderr, "powertrain dp: %s: %s\n", nums[q].opt, ecms ? "not with --ecms (the DP's only)" : "only with --ecms");
            dp_usage();
            return 2;
        }
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    pt_dpmodel *m = NULL;
    pt_status s = cli_load_powertrain(&p, vehicle);
    if (s != PT_OK) return cli_fail(o, s, NULL);
    s = cli_load_cycle(&c, cycle_spec);
    if (s != PT_OK) {
        pt_powertrain_free(p);
        return cli_fail(o, s, NULL);
    }
    s = pt_dpmodel_new(&m, p, c);
    for (size_t q = 0; q < n_nums && s == PT_OK; ++q)
        if (nums[q].set) s = pt_dpmodel_set_param(m, nums[q].param, nums[q].value);
    cli_progress bar;
    cli_progress_begin(&bar, "dp: backward pass");
    if (s == PT_OK && !ecms && cli_progress_wanted(o->json)) pt_dpmodel_set_progress(m, progress_tty, &bar);
    double eq = (double)NAN;
    if (s == PT_OK) s = ecms ? pt_dpmodel_ecms(&eq, m, (double)NAN) : pt_dpmodel_solve(m);
    if (s != PT_OK) {
        int rc = cli_fail(o, s, NULL);
        pt_dpmodel_free(m);
        pt_cycle_free(c);
        pt_powertrain_free(p);
        return rc;
    }
    double f[PT_DPM_FIGURE_COUNT];
    for (int i = 0; i < PT_DPM_FIGURE_COUNT; ++i) pt_dpmodel_figure(&f[i], m, (pt_dpmodel_figure_id)i);
    double nx, ns, gear, final_tol;
    pt_dpmodel_get_param(&final_tol, m, PT_DPM_FINAL_TOLERANCE);
    pt_dpmodel_get_param(&nx, m, PT_DPM_SOC_POINTS);
    pt_dpmodel_get_param(&ns, m, PT_DPM_SPLIT_POINTS);
    pt_dpmodel_get_param(&gear, m, PT_DPM_GEAR);
    double ecms_tol = (double)NAN, ecms_smax = (double)NAN, ecms_kp = (double)NAN; /* null for DP */
    if (ecms) {
        pt_dpmodel_get_param(&ecms_tol, m, PT_DPM_ECMS_TOLERANCE);
        pt_dpmodel_get_param(&ecms_smax, m, PT_DPM_ECMS_S_MAX);
        pt_dpmodel_get_param(&ecms_kp, m, PT_DPM_ECMS_FEEDBACK);
    }
    if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "vehicle", vehicle);
        cli_json_str(&j, "cycle", cycle_spec);
        cli_json_str(&j, "method", ecms ? "ecms" : "dp");
        for (size_t q = 0; q < n_nums; ++q) /* the options given, by their names without "--" */
            if (nums[q].set) cli_json_num(&j, nums[q].opt + 2, nums[q].value);
        cli_json_bool(&j, "trajectory", trajectory);
        cli_envelope_result(&j);
        cli_json_str(&j, "method", ecms ? "ecms" : "dp");
        cli_json_str(&j, "cycle", pt_cycle_name(c));
        cli_json_int(&j, "stages", (long long)f[PT_DPM_STAGES]);
        cli_json_int(&j, "soc_points", (long long)nx);
        cli_json_int(&j, "split_points", (long long)ns);
        cli_json_int(&j, "gear_mode", (long long)gear);
        cli_json_int(&j, "controls", (long long)f[PT_DPM_CONTROLS]);
        cli_json_num(&j, "active_controls", f[PT_DPM_ACTIVE_CONTROLS]);
        cli_json_num(&j, "fuel_g", f[PT_DPM_FUEL_G]);
        cli_json_num(&j, "fuel_corrected_g", f[PT_DPM_FUEL_CORRECTED_G]);
        cli_json_num(&j, "soc_final", f[PT_DPM_SOC_FINAL]);
        cli_json_num(&j, "soc_initial", f[PT_DPM_SOC_INITIAL_USED]);
        cli_json_num(&j, "final_tolerance", final_tol);
        cli_json_num(&j, "battery_stored_change_j", f[PT_DPM_BATTERY_STORED_CHANGE_J]);
        cli_json_num(&j, "soc_correction_efficiency", f[PT_DPM_CORRECTION_EFFICIENCY]);
        cli_json_num(&j, "fuel_kg", f[PT_DPM_FUEL_KG]);
        cli_json_num(&j, "fuel_l_per_100km", cli_fuel_l_per_100km(p, f[PT_DPM_FUEL_G], f[PT_DPM_DISTANCE_M]));
        cli_json_num(&j, "fuel_corrected_l_per_100km",
                     cli_fuel_l_per_100km(p, f[PT_DPM_FUEL_CORRECTED_G], f[PT_DPM_DISTANCE_M]));
        cli_json_num(&j, "distance_m", f[PT_DPM_DISTANCE_M]);
        cli_json_num(&j, "backward_cost_g", f[PT_DPM_BACKWARD_COST]);
        cli_json_int(&j, "engine_starts", (long long)f[PT_DPM_ENGINE_STARTS]);
        cli_json_num(&j, "start_fuel_g", f[PT_DPM_START_FUEL_USED_G]);
        cli_json_int(&j, "gear_shifts", (long long)f[PT_DPM_GEAR_SHIFTS]);
        cli_json_int(&j, "dp_modes", (long long)f[PT_DPM_MODES]);
        cli_json_num(&j, "equivalence_factor", f[PT_DPM_EQUIVALENCE_FACTOR]);
        cli_json_int(&j, "ecms_runs", (long long)f[PT_DPM_ECMS_ITERATIONS]);
        cli_json_num(&j, "ecms_tolerance", ecms_tol);
        cli_json_num(&j, "ecms_s_max", ecms_smax);
        cli_json_num(&j, "ecms_feedback", ecms_kp);
        cli_json_num(&j, "solve_time_s", f[PT_DPM_SOLVE_TIME_S]);
        cli_json_num(&j, "precompute_time_s", f[PT_DPM_PRECOMPUTE_TIME_S]);
        cli_json_int(&j, "threads_used", (long long)f[PT_DPM_THREADS_USED]);
        cli_json_int(&j, "memory_bytes", (long long)f[PT_DPM_MEMORY_BYTES]);
        if (trajectory) {
            size_t n = (size_t)f[PT_DPM_STAGES] + 1;
            json_series(&j, m, "soc", PT_DPM_SERIES_SOC, n);
            json_series(&j, m, "split", PT_DPM_SERIES_SPLIT, n);
            json_series(&j, m, "gear", PT_DPM_SERIES_GEAR, n);
            json_series(&j, m, "step_fuel_g", PT_DPM_SERIES_FUEL_G, n);
            json_series(&j, m, "battery_power_w", PT_DPM_SERIES_OP + PT_OP_BATTERY_POWER, n);
            json_series(&j, m, "mode", PT_DPM_SERIES_OP + PT_OP_MODE, n);
        }
        cli_envelope_end(&j);
    } else {
        printf("%s on %s (%s): %.0f stages, %.0f SOC points x %.0f controls (%.1f feasible per stage)\n",
               ecms ? "ECMS" : "DP", pt_cycle_name(c), vehicle, f[PT_DPM_STAGES], nx, f[PT_DPM_CONTROLS],
               f[PT_DPM_ACTIVE_CONTROLS]);
        printf("  %-20s %.6g g (%.3f L/100 km over %.3f km)\n", "fuel", f[PT_DPM_FUEL_G],
               cli_fuel_l_per_100km(p, f[PT_DPM_FUEL_G], f[PT_DPM_DISTANCE_M]), f[PT_DPM_DISTANCE_M] / 1000);
        printf("  %-20s %.6g g, %.3f L/100 km (stored energy %+.6g kJ at efficiency %.4g)\n", "fuel SOC-corrected",
               f[PT_DPM_FUEL_CORRECTED_G], cli_fuel_l_per_100km(p, f[PT_DPM_FUEL_CORRECTED_G], f[PT_DPM_DISTANCE_M]),
               f[PT_DPM_BATTERY_STORED_CHANGE_J] / 1e3, f[PT_DPM_CORRECTION_EFFICIENCY]);
        printf("  %-20s %.0f (%.3g g each%s), %.0f gear changes\n", "engine starts", f[PT_DPM_ENGINE_STARTS],
               f[PT_DPM_START_FUEL_USED_G], f[PT_DPM_MODES] > 1 && !ecms ? ", priced by the DP" : "",
               f[PT_DPM_GEAR_SHIFTS]);
        printf("  %-20s %.6f -> %.6f (final window tolerance %.4g)\n", "SOC", f[PT_DPM_SOC_INITIAL_USED],
               f[PT_DPM_SOC_FINAL], final_tol);
        if (ecms) {
            printf("  %-20s %.6g (%.0f runs)\n", "equivalence factor", eq, f[PT_DPM_ECMS_ITERATIONS]);
            printf("  %-20s kp %.6g (tolerance %.6g, s max %.6g)\n", "SOC feedback", ecms_kp, ecms_tol, ecms_smax);
        } else printf("  %-20s %.6g g\n", "backward cost", f[PT_DPM_BACKWARD_COST]);
        printf("  %-20s %.3f ms (precompute %.3f ms, %.0f thread%s)\n", "solve time", 1e3 * f[PT_DPM_SOLVE_TIME_S],
               1e3 * f[PT_DPM_PRECOMPUTE_TIME_S], f[PT_DPM_THREADS_USED], f[PT_DPM_THREADS_USED] > 1 ? "s" : "");
        printf("  %-20s %.2f MB\n", "memory", f[PT_DPM_MEMORY_BYTES] / 1e6);
    }
    int rc = 0;
    if (svg && write_chart(svg, m, c, vehicle, ecms) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg);
        rc = 1;
    }
    if (svg_engine && write_engine_chart(svg_engine, m, p, c, vehicle) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the chart (does the powertrain have an engine?)\n", svg_engine);
        rc = 1;
    }
    pt_dpmodel_free(m);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return rc;
}
