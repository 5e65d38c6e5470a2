/* The charts written with --svg (see charts.h). */
#include "charts.h"

#include <stdio.h>
#include <stdlib.h>

#include "svg.h"

#define CURVE_POINTS 200

int chart_traction(const char *path, const pt_powertrain *p, pt_drive_mode mode, const char *title)
{
    int32_t gears = 0;
    pt_powertrain_info(NULL, &gears, p);
    if (gears < 1 || gears > 16) return -1;
    static double v[17][CURVE_POINTS], f[17][CURVE_POINTS];
    char labels[17][32];
    svg_series s[17];
    size_t ns = 0, needed;
    for (int g = 1; g <= gears; ++g) {
        if (pt_perf_curve(v[ns], f[ns], CURVE_POINTS, &needed, p, mode, PT_PERF_CURVE_TRACTIVE_FORCE, g,
                          CURVE_POINTS, 0) != PT_OK)
            return -1;
        for (size_t i = 0; i < needed; ++i) v[ns][i] *= 3.6;
        snprintf(labels[ns], sizeof labels[ns], "gear %d", g);
        s[ns] = (svg_series){labels[ns], v[ns], f[ns], needed, 0, 0};
        ++ns;
    }
    if (pt_perf_curve(v[ns], f[ns], CURVE_POINTS, &needed, p, mode, PT_PERF_CURVE_ROAD_LOAD, gears, CURVE_POINTS, 0) !=
        PT_OK)
        return -1;
    for (size_t i = 0; i < needed; ++i) v[ns][i] *= 3.6;
    s[ns] = (svg_series){"road load (level)", v[ns], f[ns], needed, 1, 0};
    ++ns;
    svg_chart c = {title, "speed (km/h)", "force at the wheels (N)", s, ns, NULL, 0, NULL, 0};
    return svg_write_chart(path, &c);
}

static const char *const mode_labels[] = {"standstill", "engine only", "motor only", "hybrid", "charging",
                                          "regenerative braking", "friction braking"};

int chart_cycle(const char *path, const char *title, const double *time_s, const double *speed_m_s,
                const double *soc, const double *mode, size_t n)
{
    double *kmh = malloc(n * sizeof *kmh), *socs = malloc(n * sizeof *socs);
    svg_band *bands = malloc(n * sizeof *bands);
    if (!kmh || !socs || !bands) {
        free(kmh);
        free(socs);
        free(bands);
        return -1;
    }
    double vmax = 1.0;
    for (size_t i = 0; i < n; ++i) {
        kmh[i] = speed_m_s[i] * 3.6;
        if (kmh[i] > vmax) vmax = kmh[i];
    }
    for (size_t i = 0; i < n; ++i) socs[i] = soc ? soc[i] * vmax : 0.0;
    size_t nb = 0;
    for (size_t i = 0; mode && i < n;) {
        size_t j = i;
        while (j < n && mode[j] == mode[i]) ++j;
        int m = (int)mode[i];
        if (m > 0 && m < 7) /* colour m-1: the legend's order */
            bands[nb++] = (svg_band){time_s[i], j < n ? time_s[j] : time_s[n - 1] + (time_s[n - 1] - time_s[0]) / (double)n,
                                     m - 1};
        i = j;
    }
    char soc_label[64];
    snprintf(soc_label, sizeof soc_label, "SOC (0..1 = 0..%.0f km/h)", vmax);
    svg_series s[2] = {{"speed (km/h)", time_s, kmh, n, 0, 0}, {soc_label, time_s, socs, n, 1, 0}};
    svg_chart c = {title, "time (s)", "speed (km/h)", s, soc ? 2 : 1, bands, nb, mode_labels + 1, mode ? 6 : 0};
    int rc = svg_write_chart(path, &c);
    free(kmh);
    free(socs);
    free(bands);
    return rc;
}
