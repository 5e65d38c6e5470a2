/* Paper 000's workflow on its Table 1 vehicle: component matching against
 * the targets, then the three modes (pure electric, engine only, hybrid),
 * printed in the form of its Table 2 beside the paper's figures.
 *
 *   perf_paper000 [DIR]   DIR holds paper000_{ev,ice,hev}.json
 *                         (default examples/vehicles)
 *
 * Exit status 0 when every figure was computed and the hand checks hold
 * (the motor's 8000 rpm in 2nd gear bounds the EV; first gear slips). Why
 * the figures differ from the paper's: docs/validation.md. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <powertrain.h>

static int load(pt_powertrain **p, const char *dir, const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    if (pt_powertrain_new_from_file(p, path) != PT_OK) {
        fprintf(stderr, "perf_paper000: %s: %s\n", path, pt_last_error());
        return 1;
    }
    return 0;
}

typedef struct figures {
    double top, grade, t100;
    int32_t top_gear, top_limit, grade_limit;
} figures;

static int evaluate(figures *f, const pt_powertrain *p, pt_drive_mode m)
{
    double ang, v;
    int32_t gear;
    if (pt_perf_top_speed(&f->top, &f->top_gear, &f->top_limit, p, m) != PT_OK) return 1;
    if (pt_perf_max_grade(&f->grade, &ang, &v, &gear, &f->grade_limit, p, m, 0) != PT_OK) return 1;
    if (pt_perf_accel_time(&f->t100, NULL, NULL, 0, NULL, p, m, 0.0, 100.0 / 3.6, 0.0, 0) != PT_OK) return 1;
    return 0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "examples/vehicles";
    pt_powertrain *ev = NULL, *ice = NULL, *hev = NULL;
    int rc = load(&ev, dir, "paper000_ev.json") || load(&ice, dir, "paper000_ice.json") ||
             load(&hev, dir, "paper000_hev.json");
    if (rc) goto done;

    /* 1. matching (paper 000): motor and gear ratios against the targets */
    double m[PT_MATCH_COUNT];
    if (pt_perf_match(m, PT_MATCH_COUNT, ev) != PT_OK) {
        fprintf(stderr, "perf_paper000: matching: %s\n", pt_last_error());
        rc = 1;
        goto done;
    }
    printf("Component matching (paper 000) of the Table 1 EV\n");
    printf("  P1 = %.1f kW  P2 = %.1f kW  P3 = %.1f kW  (motor %.0f kW rated, %.0f kW peak)\n",
           m[PT_MATCH_P1_W] / 1e3, m[PT_MATCH_P2_W] / 1e3, m[PT_MATCH_P3_W] / 1e3,
           m[PT_MATCH_RATED_POWER_W] / 1e3, m[PT_MATCH_PEAK_POWER_W] / 1e3);
    printf("  n_emax need %.0f rpm (has %.0f)  T_emax need %.1f N m (has %.1f)\n",
           m[PT_MATCH_MAX_SPEED_NEED_RAD_S] * 30.0 / 3.14159265358979323846,
           m[PT_MATCH_MAX_SPEED_RAD_S] * 30.0 / 3.14159265358979323846, m[PT_MATCH_MAX_TORQUE_NEED_NM],
           m[PT_MATCH_MAX_TORQUE_NM]);
    printf("  i1 = %.2f, bounds [%.3f, %.3f] (grade, adhesion)\n", m[PT_MATCH_I1], m[PT_MATCH_I1_MIN],
           m[PT_MATCH_I1_MAX]);
    printf("  i2 = %.2f, bounds [%.3f, %.3f] (resistance, speed)\n", m[PT_MATCH_I2], m[PT_MATCH_I2_MIN],
           m[PT_MATCH_I2_MAX]);
    printf("  i2/i1 = %.3f, i1/i2 = %.3f, n_emax/n_e = %.3f\n", m[PT_MATCH_I2] / m[PT_MATCH_I1],
           m[PT_MATCH_I1] / m[PT_MATCH_I2], m[PT_MATCH_SPEED_RATIO]);

    /* 2. the three modes */
    figures f[3];
    const pt_powertrain *which[3] = {ev, ice, hev};
    const pt_drive_mode mode[3] = {PT_DRIVE_ELECTRIC, PT_DRIVE_ENGINE, PT_DRIVE_HYBRID};
    for (int k = 0; k < 3; ++k)
        if (evaluate(&f[k], which[k], mode[k]) != 0) {
            fprintf(stderr, "perf_paper000: %s mode: %s\n", k == 0 ? "electric" : k == 1 ? "engine" : "hybrid",
                    pt_last_error());
            rc = 1;
            goto done;
        }
    static const double paper[3][3] = {{180.87, 198.80, 198.00}, {21.08, 15.60, 44.66}, {7.14, 12.16, 6.09}};
    printf("\nTable 2: Dynamic performance (libpowertrain | paper 000)\n");
    printf("%-24s %-17s %-17s %-17s\n", "Performance metric", "Pure electric", "Engine-only", "Hybrid");
    printf("%-24s", "Maximum speed (km/h)");
    for (int k = 0; k < 3; ++k) printf(" %7.2f | %6.2f ", f[k].top * 3.6, paper[0][k]);
    printf("\n%-24s", "Maximum grade (%)");
    for (int k = 0; k < 3; ++k) printf(" %7.2f | %6.2f ", 100.0 * f[k].grade, paper[1][k]);
    printf("\n%-24s", "0-100 km/h time (s)");
    for (int k = 0; k < 3; ++k) printf(" %7.2f | %6.2f ", f[k].t100, paper[2][k]);
    printf("\n%-24s", "top speed bound");
    for (int k = 0; k < 3; ++k) printf(" %-17s", pt_perf_limit_name(f[k].top_limit));
    printf("\n%-24s", "grade bound");
    for (int k = 0; k < 3; ++k) printf(" %-17s", pt_perf_limit_name(f[k].grade_limit));
    printf("\n");

    /* 3. the hand checks of docs/validation.md */
    double v8000 = 8000.0 * 3.14159265358979323846 / 30.0 * 0.32 / (4.1 * 1.8);
    int ok = fabs(f[0].top - v8000) < 1e-9 * v8000 && f[0].top_limit == PT_PERF_LIMIT_MOTOR_SPEED;
    ok = ok && fabs(f[0].grade - (0.8 * 0.6 - 0.015)) < 1e-9 && f[0].grade_limit == PT_PERF_LIMIT_ADHESION;
    ok = ok && f[1].top > f[0].top && f[2].t100 < f[0].t100 && f[2].t100 < f[1].t100;
    printf("\nhand checks: %s (EV top speed = 8000 rpm in 2nd gear = %.2f km/h; first gear slips: tan a = "
           "0.8 x 0.6 - 0.015)\n",
           ok ? "ok" : "FAILED", v8000 * 3.6);
    rc = ok ? 0 : 1;
done:
    pt_powertrain_free(ev);
    pt_powertrain_free(ice);
    pt_powertrain_free(hev);
    return rc;
}
