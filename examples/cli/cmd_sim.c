/* powertrain sim VEHICLE.json --cycle NAME|FILE [--dt S] [--soc0 X] [--csv F]
 * [--svg F]: the forward (dynamic) simulation of a whole drive cycle with the
 * built-in driver; the time series (every output, every 0.1 s or every step
 * when dt is longer) as CSV, and the cycle chart of `cycle --svg`. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "charts.h"
#include "commands.h"
#include "usage.h"
#include "load.h"
#include "out.h"

static int usage_sim(void)
{
    cli_usage(stderr, "sim");
    return 2;
}

/* rows of PT_SIM_OUT_COUNT outputs as CSV, a header of the output names */
static int write_csv(const char *path, const double *rows, size_t n)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    for (int k = 0; k < PT_SIM_OUT_COUNT; ++k) fprintf(f, "%s%s", k ? "," : "", pt_sim_output_name(k));
    fputc('\n', f);
    for (size_t i = 0; i < n; ++i)
        for (int k = 0; k < PT_SIM_OUT_COUNT; ++k)
            fprintf(f, "%.10g%c", rows[i * PT_SIM_OUT_COUNT + (size_t)k], k + 1 < PT_SIM_OUT_COUNT ? ',' : '\n');
    return fclose(f) == 0 ? 0 : -1;
}

/* the cycle chart (speed, modes as bands, SOC) of the series */
static int write_svg(const char *path, const double *rows, size_t n, const char *vehicle, const char *cycle)
{
    double *col = malloc(4 * (n ? n : 1) * sizeof *col);
    if (!col) return -1;
    const int ids[4] = {PT_SIM_OUT_TIME, PT_SIM_OUT_SPEED, PT_SIM_OUT_SOC, PT_SIM_OUT_MODE};
    for (int k = 0; k < 4; ++k)
        for (size_t i = 0; i < n; ++i) col[(size_t)k * n + i] = rows[i * PT_SIM_OUT_COUNT + (size_t)ids[k]];
    char title[200];
    snprintf(title, sizeof title, "%s on %s (forward simulation)", vehicle, cycle);
    int rc = chart_cycle(path, title, col, col + n, col + 2 * n, col + 3 * n, n);
    free(col);
    return rc;
}

int cmd_sim(const cli_opts *o, int argc, char **argv)
{
    const char *vehicle = NULL, *cycle_arg = NULL, *csv = NULL, *svg = NULL;
    double dt = 0.01, soc0 = -1.0; /* < 0: the strategy's default, as `cycle` */
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--cycle") == 0 && i + 1 < argc) {
            cycle_arg = argv[++i];
        } else if (strcmp(argv[i], "--csv") == 0 && i + 1 < argc) {
            csv = argv[++i];
        } else if (strcmp(argv[i], "--svg") == 0 && i + 1 < argc) {
            svg = argv[++i];
        } else if (strcmp(argv[i], "--soc0") == 0 && i + 1 < argc) {
            char *end;
            soc0 = strtod(argv[++i], &end);
            if (*end || end == argv[i] || !(soc0 >= 0.0 && soc0 <= 1.0)) {
                fprintf(stderr, "powertrain: --soc0 %s: expected a number in [0, 1]\n", argv[i]);
                return 2;
            }
        } else if (strcmp(argv[i], "--dt") == 0 && i + 1 < argc) {
            char *end;
            dt = strtod(argv[++i], &end);
            if (*end || end == argv[i]) {
                fprintf(stderr, "powertrain: --dt: expected a number, got '%s'\n", argv[i]);
                return 2;
            }
        } else if (!vehicle && argv[i][0] != '-') {
            vehicle = argv[i];
        } else {
            fprintf(stderr, "powertrain sim: %s '%s'\n", argv[i][0] == '-' ? "unknown option" : "unexpected argument",
                    argv[i]);
            return usage_sim();
        }
    }
    if (!vehicle || !cycle_arg) return usage_sim();
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    pt_sim *s = NULL;
    int rc = 0;
    pt_status st = cli_load_powertrain(&p, vehicle);
    if (st != PT_OK) return cli_fail(o, st, vehicle);
    st = cli_load_cycle(&c, cycle_arg);
    if (st != PT_OK) {
        rc = cli_fail(o, st, cycle_arg);
        goto done;
    }
    st = pt_sim_new(&s, p);
    if (st == PT_OK) st = pt_sim_setup(s);
    if (st == PT_OK) st = pt_sim_set_param(s, PT_SIM_P_DT, dt);
    if (st == PT_OK && soc0 >= 0.0) st = pt_sim_set_param(s, PT_SIM_P_INITIAL_SOC, soc0);
    if (st == PT_OK) st = pt_sim_initialise(s);
    double sum[PT_SIM_SUM_COUNT], *series = NULL;
    size_t rows = 0;
    /* a row every 0.1 s (every step when dt is longer) for --csv and --svg */
    int32_t decimation = dt < 0.1 ? (int32_t)(0.1 / dt + 0.5) : 1;
    if (st == PT_OK && (csv || svg)) {
        double probe[1];
        st = pt_sim_run_cycle(NULL, 0, probe, 0, &rows, s, c, decimation); /* only the rows needed */
        if (st == PT_E_BUFFER_TOO_SMALL) {
            series = malloc((rows ? rows : 1) * PT_SIM_OUT_COUNT * sizeof *series);
            st = series ? PT_OK : PT_E_NOMEM;
        }
    }
    if (st == PT_OK)
        st = pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, series, series ? rows * PT_SIM_OUT_COUNT : 0, series ? &rows : NULL,
                              s, c, series ? decimation : 1);
    if (st != PT_OK) {
        free(series);
        rc = cli_fail(o, st, vehicle);
        goto done;
    }
    if (csv && write_csv(csv, series, rows) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the time series\n", csv);
        rc = 1;
    }
    if (rc == 0 && svg && write_svg(svg, series, rows, vehicle, pt_cycle_name(c)) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg);
        rc = 1;
    }
    free(series);
    if (rc != 0) goto done;
    double dist_km = sum[PT_SIM_SUM_DISTANCE_M] / 1000.0, fuel_g = sum[PT_SIM_SUM_FUEL_KG] * 1000.0;
    double soc_initial = 0.0;
    pt_sim_get_param(&soc_initial, s, PT_SIM_P_INITIAL_SOC);
    if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "vehicle", vehicle);
        cli_json_str(&j, "cycle", cycle_arg);
        cli_json_num(&j, "dt_s", dt);
        if (soc0 >= 0.0) cli_json_num(&j, "soc0", soc0);
        else cli_json_raw(&j, "soc0", "null");
        if (csv) cli_json_str(&j, "csv", csv);
        if (svg) cli_json_str(&j, "svg", svg);
        cli_envelope_result(&j);
        cli_json_str(&j, "cycle", pt_cycle_name(c));
        cli_json_num(&j, "distance_m", sum[PT_SIM_SUM_DISTANCE_M]);
        cli_json_num(&j, "duration_s", sum[PT_SIM_SUM_DURATION_S]);
        cli_json_num(&j, "fuel_g", fuel_g);
        cli_json_num(&j, "fuel_kg", sum[PT_SIM_SUM_FUEL_KG]);
        cli_json_num(&j, "fuel_g_per_km", dist_km > 0 ? fuel_g / dist_km : 0.0);
        cli_json_num(&j, "fuel_l_per_100km", cli_fuel_l_per_100km(p, fuel_g, sum[PT_SIM_SUM_DISTANCE_M]));
        cli_json_num(&j, "soc_initial", soc_initial);
        cli_json_num(&j, "soc_final", sum[PT_SIM_SUM_FINAL_SOC]);
        cli_json_num(&j, "speed_rms_error_kmh", sum[PT_SIM_SUM_RMS_ERROR_KMH]);
        cli_json_num(&j, "speed_max_error_kmh", sum[PT_SIM_SUM_MAX_ERROR_KMH]);
        cli_json_bool(&j, "fuel_tank_empty", sum[PT_SIM_SUM_FUEL_EMPTY] != 0.0);
        cli_json_int(&j, "steps", (long long)sum[PT_SIM_SUM_STEPS]);
        cli_envelope_end(&j);
    } else {
        printf("forward simulation of %s on %s (dt %g s)\n", vehicle, pt_cycle_name(c), dt);
        printf("  %-24s %12.4f kg (%.2f g/km, %.3f L/100 km)\n", "fuel", sum[PT_SIM_SUM_FUEL_KG],
               dist_km > 0 ? fuel_g / dist_km : 0.0, cli_fuel_l_per_100km(p, fuel_g, sum[PT_SIM_SUM_DISTANCE_M]));
        printf("  %-24s %12.3f km/h (max %.3f km/h)\n", "speed error (RMS)", sum[PT_SIM_SUM_RMS_ERROR_KMH],
               sum[PT_SIM_SUM_MAX_ERROR_KMH]);
        printf("  %-24s %12.3f km\n", "distance", dist_km);
        printf("  %-24s %12.4f -> %.4f\n", "SOC", soc_initial, sum[PT_SIM_SUM_FINAL_SOC]);
        printf("  %-24s %12s\n", "fuel tank", sum[PT_SIM_SUM_FUEL_EMPTY] != 0.0 ? "EMPTY (run stopped)" : "ok");
        printf("  %-24s %12.2f s (%.0f steps)\n", "duration", sum[PT_SIM_SUM_DURATION_S], sum[PT_SIM_SUM_STEPS]);
    }
done:
    pt_sim_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return rc;
}
