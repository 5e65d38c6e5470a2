/* powertrain cycle VEHICLE.json --cycle NAME|FILE [--csv SERIES.csv]
 *                  [--charge-sustaining] [--range] [--soc0 X]
 * Backward drive-cycle simulation (powertrain/backward.h). */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "charts.h"
#include "commands.h"
#include "usage.h"
#include "load.h"
#include "out.h"

static int usage_cycle(void)
{
    cli_usage(stderr, "cycle");
    return 2;
}

static double fig(const pt_backward *sim, pt_backward_figure_id f)
{
    double v = 0.0;
    pt_backward_figure(&v, sim, f);
    return v;
}

/* A text from a (buf, cap, needed) function of the simulator, malloc'd. */
static char *text_of(pt_status (*fn)(char *, size_t, size_t *, const pt_backward *), const pt_backward *sim)
{
    size_t needed = 0;
    fn(NULL, 0, &needed, sim);
    char *t = needed ? malloc(needed) : NULL;
    if (t && fn(t, needed, &needed, sim) != PT_OK) {
        free(t);
        t = NULL;
    }
    return t;
}

/* Speed, SOC and operating modes over the cycle. */
static int write_chart(const char *path, const pt_backward *sim, const char *vehicle, const char *cycle)
{
    size_t n = 0;
    pt_backward_channel(NULL, 0, &n, sim, PT_BW_TIME);
    double *ch[4] = {malloc(n * sizeof(double)), malloc(n * sizeof(double)), malloc(n * sizeof(double)),
                     malloc(n * sizeof(double))};
    const pt_backward_channel_id ids[4] = {PT_BW_TIME, PT_BW_SPEED, PT_BW_SOC, PT_BW_MODE};
    int rc = n > 0 ? 0 : -1;
    for (int k = 0; k < 4 && rc == 0; ++k)
        if (!ch[k] || pt_backward_channel(ch[k], n, &n, sim, ids[k]) != PT_OK) rc = -1;
    if (rc == 0) {
        char title[200];
        snprintf(title, sizeof title, "%s on %s (backward simulation)", vehicle, cycle);
        rc = chart_cycle(path, title, ch[0], ch[1], ch[2], ch[3], n);
    }
    for (int k = 0; k < 4; ++k) free(ch[k]);
    return rc;
}

int cmd_cycle(const cli_opts *o, int argc, char **argv)
{
    const char *vehicle = NULL, *cycle_arg = NULL, *csv = NULL, *svg = NULL;
    double soc0 = -1.0;
    int32_t flags = PT_BACKWARD_DEFAULT, reps = 0;
    bool want_range = false;
    double range_m = 0.0;
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--cycle") == 0 && i + 1 < argc) cycle_arg = argv[++i];
        else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc) csv = argv[++i];
        else if (strcmp(argv[i], "--svg") == 0 && i + 1 < argc) svg = argv[++i];
        else if (strcmp(argv[i], "--charge-sustaining") == 0) flags |= PT_BACKWARD_CHARGE_SUSTAINING;
        else if (strcmp(argv[i], "--range") == 0) want_range = true;
        else if (strcmp(argv[i], "--soc0") == 0 && i + 1 < argc) {
            char *end;
            soc0 = strtod(argv[++i], &end);
            if (*end || end == argv[i] || !(soc0 >= 0.0 && soc0 <= 1.0)) {
                fprintf(stderr, "powertrain: --soc0 %s: expected a number in [0, 1]\n", argv[i]);
                return 2;
            }
        } else if (argv[i][0] == '-') {
            fprintf(stderr, "powertrain cycle: unknown option '%s'\n", argv[i]);
            return usage_cycle();
        } else if (vehicle) {
            fprintf(stderr, "powertrain cycle: unexpected argument '%s'\n", argv[i]);
            return usage_cycle();
        }
        else vehicle = argv[i];
    }
    if (!vehicle || !cycle_arg) return usage_cycle();
    pt_powertrain *p = NULL;
    pt_cycle *cy = NULL;
    pt_backward *sim = NULL;
    int rc = 0;
    pt_status s = cli_load_powertrain(&p, vehicle);
    if (s != PT_OK) return cli_fail(o, s, vehicle);
    s = cli_load_cycle(&cy, cycle_arg);
    if (s != PT_OK) {
        rc = cli_fail(o, s, cycle_arg);
        goto done;
    }
    s = pt_backward_new(&sim, p);
    if (s != PT_OK) {
        rc = cli_fail(o, s, vehicle);
        goto done;
    }
    s = want_range ? pt_backward_range(&range_m, &reps, sim, cy, soc0) : pt_backward_run(sim, cy, soc0, flags);
    if (s != PT_OK) {
        rc = cli_fail(o, s, vehicle);
        goto done;
    }
    if (csv) {
        char *t = text_of(pt_backward_to_csv, sim);
        FILE *f = t ? fopen(csv, "w") : NULL;
        if (!f || fputs(t, f) < 0) {
            fprintf(stderr, "powertrain: %s: cannot write the time series\n", csv);
            if (f) fclose(f);
            free(t);
            rc = 1;
            goto done;
        }
        fclose(f);
        free(t);
    }
    if (svg && write_chart(svg, sim, vehicle, pt_cycle_name(cy)) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg);
        rc = 1;
        goto done;
    }
    if (o->json) {
        char *t = text_of(pt_backward_summary_json, sim);
        if (!t) {
            rc = cli_fail(o, pt_last_status(), vehicle);
            goto done;
        }
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "vehicle", vehicle);
        cli_json_str(&j, "cycle", cycle_arg);
        if (soc0 >= 0.0) cli_json_num(&j, "soc0", soc0);
        else cli_json_raw(&j, "soc0", "null");
        cli_json_bool(&j, "charge_sustaining", flags & PT_BACKWARD_CHARGE_SUSTAINING);
        cli_json_bool(&j, "range", want_range);
        cli_envelope_result(&j);
        cli_json_str(&j, "cycle", pt_cycle_name(cy));
        if (want_range) {
            cli_json_num(&j, "range_m", range_m);
            cli_json_int(&j, "range_repetitions", (long long)reps);
        }
        cli_json_members(&j, t);
        cli_envelope_end(&j);
        free(t);
    } else {
        printf("cycle %s: %.3f km in %.0f s, gears: %s\n", pt_cycle_name(cy), fig(sim, PT_BWF_DISTANCE_M) / 1000.0,
               fig(sim, PT_BWF_DURATION_S), pt_backward_gear_strategy(sim));
        printf("  %-28s %12.4f kg  (%.3f L/100 km, corrected %.3f L/100 km)\n", "fuel", fig(sim, PT_BWF_FUEL_KG),
               fig(sim, PT_BWF_FUEL_L_PER_100KM), fig(sim, PT_BWF_FUEL_CORRECTED_L_PER_100KM));
        double co2;
        if (pt_backward_figure(&co2, sim, PT_BWF_CO2_G_PER_KM) == PT_OK) printf("  %-28s %12.2f g/km\n", "CO2", co2);
        else printf("  %-28s %12s      (the engine names no known fuel: set engine \"fuel\" or control "
                    "\"co2_g_per_g_fuel\")\n", "CO2", "n/a");
        printf("  %-28s %12.3f kWh/100 km\n", "electric energy (battery)", fig(sim, PT_BWF_ELECTRIC_KWH_PER_100KM));
        printf("  %-28s %12.4f -> %.4f\n", "SOC", fig(sim, PT_BWF_SOC_INITIAL), fig(sim, PT_BWF_SOC_FINAL));
        printf("  %-28s %12.0f\n", "engine starts", fig(sim, PT_BWF_ENGINE_STARTS));
        printf("  %-28s %12.3f km\n", "electric range", fig(sim, PT_BWF_ELECTRIC_RANGE_M) / 1000.0);
        if (flags & PT_BACKWARD_CHARGE_SUSTAINING)
            printf("  %-28s %12.0f\n", "charge-sustaining runs", fig(sim, PT_BWF_CS_ITERATIONS));
        if (want_range)
            printf("  %-28s %12.3f km (%d repetitions of the cycle; results below: the last)\n", "range", range_m / 1000.0,
                   (int)reps);
        printf("  %-28s %12.0f (largest shortfall %.1f N)\n", "missed steps", fig(sim, PT_BWF_MISSES),
               fig(sim, PT_BWF_MAX_SHORTFALL_N));
        if (fig(sim, PT_BWF_BATTERY_LIMITED) > 0.0)
            printf("  %-28s %12.0f  << the battery could not supply these steps (%.0f of them empty, the rest at its "
                   "power limit)\n",
                   "battery-limited steps", fig(sim, PT_BWF_BATTERY_LIMITED), fig(sim, PT_BWF_ENERGY_LIMITED));
        static const char *const modes[] = {"standstill", "engine only", "motor only", "hybrid",
                                            "charging",   "regen",       "braking"};
        printf("  mode shares:");
        for (int m = 0; m < 7; ++m) printf(" %s %.1f %%%s", modes[m], 100.0 * fig(sim, PT_BWF_SHARE_STANDSTILL + m),
                                           m < 6 ? "," : "\n");
        printf("  energy audit (kJ):\n");
        for (int f = PT_BWF_WHEEL_TRACTION_J; f <= PT_BWF_AUDIT_RESIDUAL_J; ++f)
            printf("    %-26s %14.3f\n", pt_backward_figure_name(f), fig(sim, f) / 1000.0);
        printf("    %-26s %14.3g\n", "audit_rel_error", fig(sim, PT_BWF_AUDIT_REL_ERROR));
    }
done:
    pt_backward_free(sim);
    pt_cycle_free(cy);
    pt_powertrain_free(p);
    return rc;
}
