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
#include "usage.h"
#include "svg.h"
#include "out.h"

static void sweep_usage(void) { cli_usage(stderr, "sweep"); }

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

/* Fuel against HF per sweep, relative to each sweep's best candidate
 * (paper 002 Fig. 7); the points that are not candidates are left out. */
static int write_hf_chart(const char *path, const double *rows, size_t n, size_t w, const char *study)
{
    static const char *const names[] = {"whole cycle", "terrain 0", "terrain 1", "terrain 2", "terrain 3"};
    double x[5][64], y[5][64];
    svg_series s[5];
    size_t ns = 0;
    for (size_t i = 0; i < n && ns < 5;) {
        size_t j = i, k = 0;
        int terrain = (int)rows[i * w];
        double best = HUGE_VAL;
        while (j < n && (int)rows[j * w] == terrain) {
            const double *f = rows + j * w + 1;
            if (f[PT_SZF_CANDIDATE] == 1.0 && f[PT_SZF_FUEL_G] < best) best = f[PT_SZF_FUEL_G];
            ++j;
        }
        for (size_t q = i; q < j && k < 64; ++q) {
            const double *f = rows + q * w + 1;
            if (f[PT_SZF_CANDIDATE] != 1.0 || !(best < HUGE_VAL)) continue;
            x[ns][k] = f[PT_SZF_HF];
            y[ns][k++] = 100.0 * (f[PT_SZF_FUEL_G] / best - 1.0);
        }
        s[ns] = (svg_series){names[terrain + 1 >= 0 && terrain + 1 < 5 ? terrain + 1 : 0], x[ns], y[ns], k, 0, 0, 0, 0};
        ++ns;
        i = j;
    }
    char title[200];
    snprintf(title, sizeof title, "%s: fuel against hybridization factor (paper 002 Fig. 7)", study);
    svg_chart c = {title, "hybridization factor", "fuel above the sweep's best (%)", s, ns, NULL, 0, NULL, 0, NULL};
    return svg_write_chart(path, &c);
}

static int32_t sweep_progress(int32_t done, int32_t total, void *ud)
{
    cli_progress_update(ud, done, total);
    return 0;
}

int cmd_sweep(const cli_opts *o, int argc, char **argv)
{
    const char *file = NULL, *svg_hf = NULL, *svg_sens = NULL;
    double threads = 0;
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--svg-hf") == 0 && i + 1 < argc) {
            svg_hf = argv[++i];
        } else if (strcmp(argv[i], "--svg-sensitivity") == 0 && i + 1 < argc) {
            svg_sens = argv[++i];
        } else if (strcmp(argv[i], "--threads") == 0) {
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
    cli_progress bar;
    cli_progress_begin(&bar, "sweep: configurations");
    if (cli_progress_wanted(o->json)) pt_sizing_set_progress(s, sweep_progress, &bar);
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
            cli_json j;
            cli_envelope_begin(&j, o->command);
            cli_json_str(&j, "study", file);
            if (threads > 0) cli_json_int(&j, "threads", (long long)threads);
            cli_envelope_result(&j);
            cli_json_members(&j, text);
            cli_envelope_end(&j);
        }
        free(text);
        pt_sizing_free(s);
        return st == PT_OK ? 0 : cli_fail(o, st, file);
    }
    int rc = 0;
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
            if (f[PT_SZF_CANDIDATE] == 1.0 && (best == j || f[PT_SZF_FUEL_G] < rows[best * w + 1 + PT_SZF_FUEL_G]))
                best = q;
        }
        for (size_t q = i; q < j; ++q) {
            const double *f = rows + q * w + 1;
            int fl = (int)f[PT_SZF_FLAGS];
            char flags[96];
            flag_text(flags, sizeof flags, fl);
            const int dps = (int)f[PT_SZF_DP_STATUS];
            if ((fl & PT_SZ_FLAG_INFEASIBLE) && dps != PT_E_INFEASIBLE) /* not built or refused, not infeasible */
                printf("  %6.3f %6.0f%% %9.1f %9.1f %9s %10s  refused (%s: %s)\n", f[PT_SZF_HF],
                       100 * f[PT_SZF_DISPLACEMENT_FACTOR], f[PT_SZF_ENGINE_POWER_W] / 1e3,
                       f[PT_SZF_MOTOR_POWER_W] / 1e3, "-", "-", pt_status_name((pt_status)dps),
                       pt_status_description((pt_status)dps));
            else if (fl & PT_SZ_FLAG_INFEASIBLE)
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
        else printf("  optimum: none (no configuration is a candidate)\n");
        i = j;
    }
    if (svg_hf && write_hf_chart(svg_hf, rows, n, w, file) != 0) {
        fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg_hf);
        rc = 1;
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
            if (svg_sens) {
                const char *labels[8];
                double vals[8];
                size_t nb = 0;
                for (size_t r = 0; r < ns / sw && nb < 8; ++r, ++nb) {
                    int p = (int)sr[r * sw];
                    labels[nb] = p >= 0 && p < 4 ? param_names[p] : "?";
                    vals[nb] = sr[r * sw + 1];
                }
                if (svg_write_bars(svg_sens, "Average fuel change per 10 % parameter change (paper 002 Fig. 14)",
                                   "fuel change (%)", labels, vals, nb) != 0) {
                    fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg_sens);
                    rc = 1;
                }
            }
        }
        free(ch);
        free(sr);
    }
    pt_sizing_free(s);
    return rc;
}
