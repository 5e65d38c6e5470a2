/* powertrain perf FILE [--mode electric|engine|hybrid] [--ignore-adhesion]: top speed,
 * gradeability and acceleration per drive mode (paper 000), the component
 * matching and the check against the file's targets. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "charts.h"
#include "commands.h"
#include "usage.h"
#include "load.h"
#include "out.h"

static const char *const mode_names[] = {"electric", "engine", "hybrid"};

static int32_t flags = 0;

static int print_mode(const pt_powertrain *p, pt_drive_mode m)
{
    double v, grade, angle, gv, t, dist, meq, shifts[64];
    int32_t gear, lim, ggear, glim;
    size_t ns = 0;
    if (pt_perf_top_speed(&v, &gear, &lim, p, m) != PT_OK) return 1;
    if (pt_perf_max_grade(&grade, &angle, &gv, &ggear, &glim, p, m, flags) != PT_OK) return 1;
    printf("%s mode\n", mode_names[m]);
    printf("  %-22s %9.2f km/h   gear %d, limit %s\n", "top speed", v * 3.6, gear, pt_perf_limit_name(lim));
    if (glim == PT_PERF_LIMIT_NONE)
        printf("  %-22s %9s        any grade (nothing bounds it)\n", "maximum grade", "-");
    else
        printf("  %-22s %9.2f %%      %.2f deg at %.1f km/h, gear %d, limit %s\n", "maximum grade", 100.0 * grade,
               angle * 180.0 / 3.14159265358979323846, gv * 3.6, ggear, pt_perf_limit_name(glim));
    pt_status s = pt_perf_accel_time(&t, &dist, shifts, 64, &ns, p, m, 0.0, 100.0 / 3.6, 0.0, flags);
    if (s == PT_OK) {
        printf("  %-22s %9.2f s      %.1f m", "0-100 km/h", t, dist);
        for (size_t k = 0; k < ns && k < 64; ++k) printf("%s%.1f", k ? ", " : ", shifts at ", shifts[k] * 3.6);
        printf("%s\n", ns ? " km/h" : "");
    } else {
        printf("  %-22s %9s        %s\n", "0-100 km/h", "-", pt_last_error());
    }
    int32_t ng = 0;
    pt_powertrain_info(NULL, &ng, p);
    printf("  %-22s", "equivalent mass (kg)");
    for (int32_t g = 1; g <= ng; ++g)
        if (pt_perf_equivalent_mass(&meq, p, m, g) == PT_OK) printf(" %s%.1f", g > 1 ? "/ " : "", meq);
    printf("\n");
    return 0;
}

int cmd_perf(const cli_opts *o, int argc, char **argv)
{
    const char *file = NULL, *svg = NULL;
    int32_t mode = -1;
    for (int i = 0; i < argc; ++i) {
        if (strcmp(argv[i], "--svg") == 0 && i + 1 < argc) {
            svg = argv[++i];
        } else if (strcmp(argv[i], "--ignore-adhesion") == 0) {
            flags |= PT_PERF_IGNORE_ADHESION;
        } else if (strcmp(argv[i], "--mode") == 0) {
            if (i + 1 >= argc) {
                cli_usage(stderr, "perf");
                return 2;
            }
            ++i;
            mode = -2;
            for (int k = 0; k < 3; ++k)
                if (strcmp(argv[i], mode_names[k]) == 0) mode = k;
            if (mode == -2) {
                fprintf(stderr, "powertrain perf: unknown mode '%s' (electric, engine or hybrid)\n", argv[i]);
                return 2;
            }
        } else if (!file) {
            file = argv[i];
        } else {
            cli_usage(stderr, "perf");
            return 2;
        }
    }
    if (!file) {
        cli_usage(stderr, "perf");
        return 2;
    }
    pt_powertrain *p;
    pt_status s = cli_load_powertrain(&p, file);
    if (s != PT_OK) return cli_fail(o, s, file);
    if (mode >= 0) {
        int32_t avail = 0;
        pt_powertrain_has_mode(&avail, p, (pt_drive_mode)mode);
        if (!avail) {
            pt_perf_top_speed(&(double){0}, NULL, NULL, p, (pt_drive_mode)mode); /* sets the message */
            pt_powertrain_free(p);
            return cli_fail(o, PT_E_UNSUPPORTED, file);
        }
    }
    if (svg) { /* the traction chart of the chosen mode, else the richest one the powertrain has */
        int32_t chart_mode = mode, avail = 0;
        for (int k = 2; chart_mode < 0 && k >= 0; --k)
            if (pt_powertrain_has_mode(&avail, p, (pt_drive_mode)k) == PT_OK && avail) chart_mode = k;
        char title[160];
        snprintf(title, sizeof title, "%s: driving force and resistance, %s mode", file, mode_names[chart_mode]);
        if (chart_mode < 0 || chart_traction(svg, p, (pt_drive_mode)chart_mode, title) != 0) {
            fprintf(stderr, "powertrain: %s: cannot write the chart\n", svg);
            pt_powertrain_free(p);
            return 1;
        }
    }
    size_t needed = 0;
    int32_t failures = 0;
    s = pt_perf_report_json(NULL, 0, &needed, &failures, p, mode, flags);
    if (s != PT_OK && s != PT_E_BUFFER_TOO_SMALL) {
        pt_powertrain_free(p);
        return cli_fail(o, s, file);
    }
    if (o->json) {
        char *buf = malloc(needed);
        s = buf ? pt_perf_report_json(buf, needed, &needed, &failures, p, mode, flags) : PT_E_NOMEM;
        if (s == PT_OK) {
            cli_json j;
            cli_envelope_begin(&j, o->command);
            cli_json_str(&j, "vehicle", file);
            if (mode >= 0) cli_json_str(&j, "mode", mode_names[mode]);
            cli_json_bool(&j, "ignore_adhesion", flags & PT_PERF_IGNORE_ADHESION);
            cli_envelope_result(&j);
            cli_json_members(&j, buf);
            cli_envelope_end(&j);
        }
        free(buf);
        pt_powertrain_free(p);
        return s == PT_OK ? 0 : cli_fail(o, s, file);
    }
    printf("%s\n", file);
    for (int k = 0; k < 3; ++k) {
        int32_t avail = 0;
        pt_powertrain_has_mode(&avail, p, (pt_drive_mode)k);
        if (avail && (mode < 0 || mode == k) && print_mode(p, (pt_drive_mode)k) != 0) {
            pt_powertrain_free(p);
            return cli_fail(o, pt_last_status(), file);
        }
    }
    double m[PT_MATCH_COUNT];
    if (pt_perf_match(m, PT_MATCH_COUNT, p) == PT_OK) {
        printf("matching (paper 000)\n");
        printf("  P1 %.1f kW, P2 %.1f kW, P3 %.1f kW; rated %.1f kW, peak %.1f kW\n", m[PT_MATCH_P1_W] / 1e3,
               m[PT_MATCH_P2_W] / 1e3, m[PT_MATCH_P3_W] / 1e3, m[PT_MATCH_RATED_POWER_W] / 1e3,
               m[PT_MATCH_PEAK_POWER_W] / 1e3);
        printf("  speed need %.0f rpm (max %.0f), torque need %.1f N m (peak %.1f)\n",
               m[PT_MATCH_MAX_SPEED_NEED_RAD_S] * 30.0 / 3.14159265358979323846,
               m[PT_MATCH_MAX_SPEED_RAD_S] * 30.0 / 3.14159265358979323846, m[PT_MATCH_MAX_TORQUE_NEED_NM],
               m[PT_MATCH_MAX_TORQUE_NM]);
        printf("  i1 %.3f in [%.3f, %.3f], i2 %.3f in [%.3f, %.3f], n_emax/n_e %.3f\n", m[PT_MATCH_I1],
               m[PT_MATCH_I1_MIN], m[PT_MATCH_I1_MAX], m[PT_MATCH_I2], m[PT_MATCH_I2_MIN], m[PT_MATCH_I2_MAX],
               m[PT_MATCH_SPEED_RATIO]);
    }
    s = pt_perf_check_text(NULL, 0, &needed, &failures, p, flags);
    if (s == PT_E_BUFFER_TOO_SMALL && needed > 1) {
        char *buf = malloc(needed);
        if (buf && pt_perf_check_text(buf, needed, &needed, &failures, p, flags) == PT_OK) {
            int hints = 0; /* the estimates missed: lines starting "hint" */
            for (const char *l = buf; l; l = strchr(l, '\n') ? strchr(l, '\n') + 1 : NULL) hints += strncmp(l, "hint", 4) == 0;
            if (hints > 0)
                printf("checks against the targets (%d failed; %d of paper 000's estimates missed, hints only)\n",
                       (int)failures, hints);
            else
                printf("checks against the targets (%d failed)\n", (int)failures);
            fputs(buf, stdout);
        }
        free(buf);
    }
    pt_powertrain_free(p);
    return 0;
}
