/* powertrain with no arguments: the built-in default study, the README demo.
 * Paper 001's diesel plug-in hybrid (built in as "paper001_tmed_phev"):
 * performance in each drive mode, then WLTC 3b twice from a full battery
 * with the rule-based strategy (charge depleting, then sustaining). */
#include <stdio.h>

#include <powertrain.h>

#include "commands.h"
#include "usage.h"
#include "out.h"

#define DEMO_VEHICLE "paper001_tmed_phev"
#define DEMO_CYCLE "WLTC_3b"

static const char *const mode_names[] = {"electric", "engine", "hybrid"};

typedef struct perf_row {
    int available;
    double top_kmh, grade_pct, accel_s;
    const char *top_limit, *grade_limit;
} perf_row;

static void perf_mode(perf_row *r, const pt_powertrain *p, pt_drive_mode mode)
{
    int32_t avail = 0, gear, limit;
    double v, grade, t;
    r->available = pt_powertrain_has_mode(&avail, p, mode) == PT_OK && avail;
    if (!r->available) return;
    r->top_kmh = pt_perf_top_speed(&v, &gear, &limit, p, mode) == PT_OK ? v * 3.6 : 0.0;
    r->top_limit = pt_perf_limit_name(limit);
    r->grade_pct = pt_perf_max_grade(&grade, NULL, NULL, NULL, &limit, p, mode, 0) == PT_OK ? 100.0 * grade : 0.0;
    r->grade_limit = pt_perf_limit_name(limit);
    r->accel_s = pt_perf_accel_time(&t, NULL, NULL, 0, NULL, p, mode, 0.0, 100.0 / 3.6, 0.0, 0) == PT_OK ? t : -1.0;
}

typedef struct cycle_row {
    double fuel_l100, kwh100, soc0, soc1, ev_km;
} cycle_row;

static pt_status run_cycle(cycle_row *r, pt_backward *b, const pt_cycle *c, double soc0)
{
    pt_status s = pt_backward_run(b, c, soc0, 0);
    if (s != PT_OK) return s;
    r->soc0 = soc0;
    pt_backward_figure(&r->fuel_l100, b, PT_BWF_FUEL_L_PER_100KM);
    pt_backward_figure(&r->kwh100, b, PT_BWF_ELECTRIC_KWH_PER_100KM);
    pt_backward_figure(&r->soc1, b, PT_BWF_SOC_FINAL);
    pt_backward_figure(&r->ev_km, b, PT_BWF_ELECTRIC_RANGE_M);
    r->ev_km /= 1000.0;
    return PT_OK;
}

int cmd_demo(const cli_opts *o)
{
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    pt_backward *b = NULL;
    pt_status s = pt_powertrain_new_builtin(&p, DEMO_VEHICLE);
    if (s == PT_OK) s = pt_cycle_new_builtin(&c, DEMO_CYCLE);
    if (s == PT_OK) s = pt_backward_new(&b, p);
    perf_row perf[3] = {{0}};
    cycle_row cyc[2] = {{0}};
    if (s == PT_OK) {
        for (int m = 0; m < 3; ++m) perf_mode(&perf[m], p, (pt_drive_mode)m);
        s = run_cycle(&cyc[0], b, c, 0.9);
        if (s == PT_OK) s = run_cycle(&cyc[1], b, c, cyc[0].soc1);
    }
    int rc = 0;
    if (s != PT_OK) {
        rc = cli_fail(o, s, "default study");
    } else if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_envelope_result(&j);
        cli_json_str(&j, "version", pt_version_string());
        cli_json_str(&j, "vehicle", DEMO_VEHICLE);
        cli_json_open(&j, "performance", '{');
        for (int m = 0; m < 3; ++m) {
            if (!perf[m].available) continue;
            cli_json_open(&j, mode_names[m], '{');
            cli_json_num(&j, "top_speed_kmh", perf[m].top_kmh);
            cli_json_str(&j, "top_speed_limit", perf[m].top_limit);
            cli_json_num(&j, "max_grade_pct", perf[m].grade_pct);
            cli_json_str(&j, "max_grade_limit", perf[m].grade_limit);
            cli_json_num(&j, "accel_0_100_s", perf[m].accel_s);
            cli_json_close(&j, '}');
        }
        cli_json_close(&j, '}');
        cli_json_str(&j, "cycle", DEMO_CYCLE);
        cli_json_open(&j, "runs", '[');
        for (int k = 0; k < 2; ++k) {
            cli_json_open(&j, NULL, '{');
            cli_json_num(&j, "soc_initial", cyc[k].soc0);
            cli_json_num(&j, "soc_final", cyc[k].soc1);
            cli_json_num(&j, "fuel_l_per_100km", cyc[k].fuel_l100);
            cli_json_num(&j, "electric_kwh_per_100km", cyc[k].kwh100);
            cli_json_num(&j, "electric_range_km", cyc[k].ev_km);
            cli_json_close(&j, '}');
        }
        cli_json_close(&j, ']');
        cli_envelope_end(&j);
    } else {
        printf("libpowertrain %s: vehicle powertrain simulation and hybrid energy management\n\n", pt_version_string());
        printf("Default study: paper 001's diesel plug-in hybrid (built-in \"%s\"; examples/vehicles/).\n\n", DEMO_VEHICLE);
        printf("Performance (paper 000's method)\n");
        printf("  %-9s %14s %-14s %14s %-10s %10s\n", "mode", "top speed", "", "max grade", "", "0-100 km/h");
        for (int m = 0; m < 3; ++m)
            if (perf[m].available)
                printf("  %-9s %9.1f km/h %-14s %12.1f %% %-10s %8.2f s\n", mode_names[m], perf[m].top_kmh,
                       perf[m].top_limit, perf[m].grade_pct, perf[m].grade_limit, perf[m].accel_s);
        printf("\n%s, backward simulation, rule-based energy management (paper 001's control unit)\n", DEMO_CYCLE);
        printf("  %-22s %9s %9s %12s %14s %12s\n", "run", "SOC from", "SOC to", "fuel", "electricity", "EV range");
        const char *names[2] = {"1 (charge depleting)", "2 (continued)"};
        for (int k = 0; k < 2; ++k)
            printf("  %-22s %9.3f %9.3f %6.2f L/100km %7.2f kWh/100km %7.1f km\n", names[k], cyc[k].soc0,
                   cyc[k].soc1, cyc[k].fuel_l100, cyc[k].kwh100, cyc[k].ev_km);
        printf("\nMore: powertrain ");
        cli_print_commands(stdout);
        printf("\n      (powertrain COMMAND --help for each; VEHICLE is a JSON file or a built-in name;\n"
               "      every command takes --json; docs/cli.md)\n");
    }
    pt_backward_free(b);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return rc;
}
