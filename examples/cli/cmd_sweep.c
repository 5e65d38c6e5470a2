/* powertrain sweep STUDY.json [--json] [--threads N]: the sizing study of a
 * study document (pt_sizing, paper 002): the hybridization-factor sweep on
 * the whole cycle and on its terrain segments, with the optimum, and the
 * parameter sensitivity. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "commands.h"
#include "out.h"

static void sweep_usage(void)
{
    fputs("usage: powertrain sweep STUDY.json [--json] [--threads N]\n"
          "  STUDY.json  a study document (docs/json.md \"study\")\n"
          "  --threads   configurations solved at a time (default: the document's dp.threads, else 1)\n",
          stderr);
}

static const char *const param_names[] = {"battery capacity", "bore-to-stroke", "displacement", "motor torque"};

static void flag_text(char *buf, size_t cap, int flags)
{
    buf[0] = '\0';
    if (!flags) {
        snprintf(buf, cap, "ok");
        return;
    }
    if (flags & PT_SZ_FLAG_INFEASIBLE) strncat(buf, "dp-infeasible ", cap - strlen(buf) - 1);
    if (flags & PT_SZ_FLAG_TOP_SPEED) strncat(buf, "top-speed ", cap - strlen(buf) - 1);
    if (flags & PT_SZ_FLAG_GRADE) strncat(buf, "gradeability ", cap - strlen(buf) - 1);
    if (flags & PT_SZ_FLAG_TARGETS) strncat(buf, "targets ", cap - strlen(buf) - 1);
    size_t n = strlen(buf);
    if (n && buf[n - 1] == ' ') buf[n - 1] = '\0';
}

int cmd_sweep(const cli_opts *o, int argc, char **argv)
{
    const char *file = NULL;
    double threads = 0;
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--threads") == 0) {
            char *end = NULL;
            threads = i + 1 < argc ? strtod(argv[i + 1], &end) : (double)NAN;
            if (i + 1 >= argc || end == argv[i + 1] || *end != '\0' || !(threads >= 1)) {
                fprintf(stderr, "powertrain sweep: --threads: expected an integer >= 1, got '%s'\n",
                        i + 1 < argc ? argv[i + 1] : "");
                sweep_usage();
                return 2;
            }
            ++i;
        } else if (argv[i][0] == '-' && argv[i][1] == '-') {
            fprintf(stderr, "powertrain sweep: unknown option '%s'\n", argv[i]);
            sweep_usage();
            return 2;
        } else if (!file) {
            file = argv[i];
        } else {
            fprintf(stderr, "powertrain sweep: unexpected argument '%s'\n", argv[i]);
            sweep_usage();
            return 2;
        }
    }
    if (!file) {
        sweep_usage();
        return 2;
    }
    pt_sizing *s = NULL;
    pt_status st = pt_sizing_new_from_file(&s, file);
    if (st != PT_OK) return cli_fail(o, st, file);
    if (threads > 0 && (st = pt_sizing_set_param(s, PT_SZ_THREADS, threads)) != PT_OK) {
        pt_sizing_free(s);
        return cli_fail(o, st, "--threads");
    }
    size_t needed = 0;
    st = pt_sizing_study_json(NULL, 0, &needed, s);
    if (st != PT_OK && st != PT_E_BUFFER_TOO_SMALL) {
        pt_sizing_free(s);
        return cli_fail(o, st, file);
    }
    if (o->json) {
        char *text = malloc(needed);
        st = text ? pt_sizing_study_json(text, needed, &needed, s) : PT_E_NOMEM;
        if (st == PT_OK) {
            /* the report with "ok": true in front */
            printf("{\"ok\":true,%s\n", text + 1);
        }
        free(text);
        pt_sizing_free(s);
        return st == PT_OK ? 0 : cli_fail(o, st, file);
    }
    const size_t w = 1 + PT_SZF_COUNT;
    size_t nv = 0;
    pt_sizing_study_points(NULL, 0, &nv, s);
    double *rows = malloc((nv ? nv : 1) * sizeof *rows);
    if (!rows || pt_sizing_study_points(rows, nv, &nv, s) != PT_OK) {
        free(rows);
        pt_sizing_free(s);
        return cli_fail(o, PT_E_NOMEM, file);
    }
    size_t n = nv / w;
    for (size_t i = 0; i < n;) {
        int terrain = (int)rows[i * w];
        size_t j = i;
        while (j < n && (int)rows[j * w] == terrain) ++j;
        if (terrain < 0) printf("whole cycle:\n");
        else printf("terrain %d segment:\n", terrain);
        printf("  %6s %7s %9s %9s %9s %10s  %s\n", "HF", "displ.", "engine kW", "motor kW", "fuel kg", "L/100 km",
               "flags");
        size_t best = j;
        for (size_t q = i; q < j; ++q) {
            const double *f = rows + q * w + 1;
            int fl = (int)f[PT_SZF_FLAGS];
            if (!fl && (best == j || f[PT_SZF_FUEL_G] < rows[best * w + 1 + PT_SZF_FUEL_G])) best = q;
        }
        for (size_t q = i; q < j; ++q) {
            const double *f = rows + q * w + 1;
            int fl = (int)f[PT_SZF_FLAGS];
            char flags[96];
            flag_text(flags, sizeof flags, fl);
            if (fl & PT_SZ_FLAG_INFEASIBLE)
                printf("  %6.3f %6.0f%% %9.1f %9.1f %9s %10s  %s (stage %d, reason %d)%s\n", f[PT_SZF_HF],
                       100 * f[PT_SZF_DISPLACEMENT_FACTOR], f[PT_SZF_ENGINE_POWER_W] / 1e3,
                       f[PT_SZF_MOTOR_POWER_W] / 1e3, "-", "-", flags, (int)f[PT_SZF_INFEASIBLE_STAGE],
                       (int)f[PT_SZF_INFEASIBLE_REASON], "");
            else
                printf("  %6.3f %6.0f%% %9.1f %9.1f %9.3f %10.2f  %s%s\n", f[PT_SZF_HF],
                       100 * f[PT_SZF_DISPLACEMENT_FACTOR], f[PT_SZF_ENGINE_POWER_W] / 1e3,
                       f[PT_SZF_MOTOR_POWER_W] / 1e3, f[PT_SZF_FUEL_G] / 1e3, f[PT_SZF_FUEL_L_100KM], flags,
                       q == best ? "  <- optimum" : "");
        }
        if (best < j)
            printf("  optimum: HF %.3f (displacement %.0f %%), %.3f kg\n", rows[best * w + 1 + PT_SZF_HF],
                   100 * rows[best * w + 1 + PT_SZF_DISPLACEMENT_FACTOR], rows[best * w + 1 + PT_SZF_FUEL_G] / 1e3);
        else printf("  optimum: none (every configuration is flagged)\n");
        i = j;
    }
    free(rows);
    size_t nc = 0, ns = 0;
    pt_sizing_study_changes(NULL, 0, &nc, s);
    pt_sizing_study_sensitivity(NULL, 0, &ns, s);
    if (nc && ns) {
        double *ch = malloc(nc * sizeof *ch), *sr = malloc(ns * sizeof *sr);
        if (ch && sr && pt_sizing_study_changes(ch, nc, &nc, s) == PT_OK &&
            pt_sizing_study_sensitivity(sr, ns, &ns, s) == PT_OK) {
            size_t sw = 2 + 2 * nc;
            printf("sensitivity at the whole-cycle optimum (fuel change, %%):\n  %-17s", "parameter");
            for (size_t i = 0; i < nc; ++i) printf(" %+6.0f%%", 100 * ch[i]);
            printf("   avg per 10 %%\n");
            for (size_t r = 0; r < ns / sw; ++r) {
                const double *row = sr + r * sw;
                int p = (int)row[0];
                printf("  %-17s", p >= 0 && p < 4 ? param_names[p] : "?");
                for (size_t i = 0; i < nc; ++i) {
                    if (row[2 + nc + i] != 0.0) printf(" %+7.2f", 100 * row[2 + i]);
                    else printf(" %7s", "-");
                }
                printf("   %+.2f\n", row[1]);
            }
        }
        free(ch);
        free(sr);
    }
    pt_sizing_free(s);
    return 0;
}
