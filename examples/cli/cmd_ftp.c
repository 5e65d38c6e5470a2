/* powertrain ftp VEHICLE [--engine-temp C] [--ambient C] [--soak S] [--soc0 X] [--json]
 * EPA's FTP-75 with its cold start: bags 1-3 and the 0.43/0.57 composite
 * (pt_backward_ftp75, powertrain/backward.h). */
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "commands.h"
#include "load.h"
#include "out.h"
#include "usage.h"

static int usage_ftp(void)
{
    cli_usage(stderr, "ftp");
    return 2;
}

static double ffig(const pt_backward *sim, pt_backward_ftp_id f)
{
    double v = 0.0;
    pt_backward_ftp_figure(&v, sim, f);
    return v;
}

/* A number option: its value into *x, or a usage error naming it. */
static bool number_arg(const char *opt, const char *text, double *x)
{
    char *end;
    *x = strtod(text, &end);
    if (*end || end == text) {
        fprintf(stderr, "powertrain ftp: %s %s: expected a number\n", opt, text);
        return false;
    }
    return true;
}

int cmd_ftp(const cli_opts *o, int argc, char **argv)
{
    static const struct {
        const char *opt;
        pt_backward_param param;
    } opts[] = {{"--engine-temp", PT_BWP_ENGINE_TEMP_INITIAL_C}, {"--ambient", PT_BWP_AMBIENT_C},
                {"--soak", PT_BWP_FTP_SOAK_S}};
    enum { N_OPTS = sizeof opts / sizeof *opts };
    const char *vehicle = NULL;
    double value[N_OPTS], soc0 = -1.0;
    bool given[N_OPTS] = {false};
    for (int i = 0; i < argc; ++i) {
        int k = 0;
        while (k < N_OPTS && strcmp(argv[i], opts[k].opt) != 0) ++k;
        if (k < N_OPTS && i + 1 < argc) {
            if (!number_arg(argv[i], argv[i + 1], &value[k])) return 2;
            given[k] = true;
            ++i;
        } else if (strcmp(argv[i], "--soc0") == 0 && i + 1 < argc) {
            ++i;
            if (!number_arg("--soc0", argv[i], &soc0) || !(soc0 >= 0.0 && soc0 <= 1.0)) {
                fprintf(stderr, "powertrain: --soc0 %s: expected a number in [0, 1]\n", argv[i]);
                return 2;
            }
        } else if (argv[i][0] == '-') {
            fprintf(stderr, "powertrain ftp: unknown option '%s'\n", argv[i]);
            return usage_ftp();
        } else if (vehicle) {
            fprintf(stderr, "powertrain ftp: unexpected argument '%s'\n", argv[i]);
            return usage_ftp();
        } else {
            vehicle = argv[i];
        }
    }
    if (!vehicle) return usage_ftp();
    pt_powertrain *p = NULL;
    pt_backward *sim = NULL;
    int rc = 0;
    pt_status s = cli_load_powertrain(&p, vehicle);
    if (s != PT_OK) return cli_fail(o, s, vehicle);
    s = pt_backward_new(&sim, p);
    for (int k = 0; s == PT_OK && k < N_OPTS; ++k)
        if (given[k]) s = pt_backward_set_param(sim, opts[k].param, value[k]);
    if (s == PT_OK) s = pt_backward_ftp75(sim, soc0);
    if (s != PT_OK) {
        rc = cli_fail(o, s, vehicle);
        goto done;
    }
    double par[3];
    for (int k = 0; k < 3; ++k) pt_backward_get_param(&par[k], sim, opts[k].param);
    double co2 = 0.0;
    bool has_co2 = pt_backward_ftp_figure(&co2, sim, PT_FTP_COMPOSITE_CO2_G_PER_KM) == PT_OK;
    if (o->json) {
        cli_json j;
        cli_envelope_begin(&j, o->command);
        cli_json_str(&j, "vehicle", vehicle);
        cli_json_num(&j, "engine_temp_c", par[0]);
        cli_json_num(&j, "ambient_c", par[1]);
        cli_json_num(&j, "soak_s", par[2]);
        if (soc0 >= 0.0) cli_json_num(&j, "soc0", soc0);
        else cli_json_raw(&j, "soc0", "null");
        cli_envelope_result(&j);
        for (int f = 0; f < PT_FTP_FIGURE_COUNT; ++f) {
            if (f == PT_FTP_COMPOSITE_CO2_G_PER_KM && !has_co2) cli_json_raw(&j, pt_backward_ftp_figure_name(f), "null");
            else cli_json_num(&j, pt_backward_ftp_figure_name(f), ffig(sim, f));
        }
        cli_envelope_end(&j);
    } else {
        printf("FTP-75 (EPA): cold start at %.1f C, ambient %.1f C, soak %.0f s before bag 3\n", par[0], par[1], par[2]);
        static const char *const bags[3] = {"bag 1 (cold, 0-505 s)", "bag 2 (505-1369 s)", "bag 3 (hot, after soak)"};
        for (int b = 0; b < 3; ++b) {
            double g = ffig(sim, PT_FTP_BAG1_FUEL_G + b), m = ffig(sim, PT_FTP_BAG1_DISTANCE_M + b);
            printf("  %-28s %10.1f g fuel over %.3f km (%.2f g/km)\n", bags[b], g, m / 1000.0, g / m * 1000.0);
        }
        printf("  %-28s %10.1f g (bag 1 driven warm)\n", "bag 1 hot", ffig(sim, PT_FTP_BAG1_HOT_FUEL_G));
        printf("  %-28s %10.2f g/km  (%.3f L/100 km)\n", "composite fuel (0.43/0.57)",
               ffig(sim, PT_FTP_COMPOSITE_FUEL_G_PER_KM), ffig(sim, PT_FTP_COMPOSITE_FUEL_L_PER_100KM));
        if (has_co2) printf("  %-28s %10.2f g/km\n", "composite CO2", co2);
        else printf("  %-28s %10s       (the engine names no known fuel)\n", "composite CO2", "n/a");
        printf("  %-28s %10.2f g/km  (cold start +%.2f %%)\n", "hot-start composite",
               ffig(sim, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM), 100.0 * ffig(sim, PT_FTP_COLD_START_SHARE));
        double w = ffig(sim, PT_FTP_WARMUP_S);
        if (w >= 0.0) printf("  %-28s %10.0f s\n", "thermostat opens after", w);
        else printf("  %-28s %10s       (not within bags 1-2)\n", "thermostat opens after", "-");
        printf("  %-28s %10.1f C at the end of bag 2, %.1f C at the start of bag 3\n", "engine temperature",
               ffig(sim, PT_FTP_TEMP_BAG2_END_C), ffig(sim, PT_FTP_TEMP_BAG3_START_C));
        printf("  %-28s %10.0f\n", "missed steps", ffig(sim, PT_FTP_MISSES));
    }
done:
    pt_backward_free(sim);
    pt_powertrain_free(p);
    return rc;
}
