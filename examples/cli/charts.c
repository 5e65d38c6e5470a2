/* The charts written with --svg (see charts.h). */
#include "charts.h"

#include <math.h>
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
        s[ns] = (svg_series){labels[ns], v[ns], f[ns], needed, 0, 0, 0, 0};
        ++ns;
    }
    if (pt_perf_curve(v[ns], f[ns], CURVE_POINTS, &needed, p, mode, PT_PERF_CURVE_ROAD_LOAD, gears, CURVE_POINTS, 0) !=
        PT_OK)
        return -1;
    for (size_t i = 0; i < needed; ++i) v[ns][i] *= 3.6;
    s[ns] = (svg_series){"road load (level)", v[ns], f[ns], needed, 1, 0, 0, 0};
    ++ns;
    svg_chart c = {title, "speed (km/h)", "force at the wheels (N)", s, ns, NULL, 0, NULL, 0, NULL};
    return svg_write_chart(path, &c);
}

/* Contours of brake efficiency over the engine's map (ADVISOR's BSFC map
 * view): efficiency on a grid of NG speeds over w[] x NG torques up to the
 * full load at each, then marching squares (each cell's edges crossed by a
 * level joined by a segment; a saddle's two pairs taken in edge order),
 * speeds in rpm. seg[k] holds up to MAX_SEG points of level k. */
#define NG 60
#define NLEV 6
#define MAX_SEG (4 * NG * NG)
typedef struct contour_buf {
    double x[MAX_SEG], y[MAX_SEG];
} contour_buf;

static int efficiency_contours(const pt_engine *e, const double *w, size_t nw, const double *levels,
                               int nlev, contour_buf *seg, size_t *segn)
{
    static double gw[NG * NG], gt[NG * NG], eta[NG * NG];
    double ws[NG], tfull[NG];
    for (int i = 0; i < NG; ++i) ws[i] = w[0] + (w[nw - 1] - w[0]) * i / (NG - 1);
    if (pt_engine_max_torque_array(tfull, e, ws, NG) != PT_OK) return -1;
    /* a curvilinear grid: at each speed, torques from near 0 to the full load */
    for (int i = 0; i < NG; ++i)
        for (int j = 0; j < NG; ++j) {
            gw[i * NG + j] = ws[i];
            gt[i * NG + j] = tfull[i] * (j + 0.5) / NG;
        }
    if (pt_engine_efficiency_array(eta, e, gw, gt, NG * NG) != PT_OK) return -1;
    for (int l = 0; l < nlev; ++l) {
        segn[l] = 0;
        for (int i = 0; i + 1 < NG; ++i)
            for (int j = 0; j + 1 < NG; ++j) {
                /* corners counter-clockwise: (i,j) (i+1,j) (i+1,j+1) (i,j+1) */
                const int ci[4] = {i, i + 1, i + 1, i}, cj[4] = {j, j, j + 1, j + 1};
                double px[4], py[4];
                int m = 0;
                for (int k = 0; k < 4; ++k) {
                    double a = eta[ci[k] * NG + cj[k]], b = eta[ci[(k + 1) % 4] * NG + cj[(k + 1) % 4]];
                    if (!isfinite(a) || !isfinite(b) || (a < levels[l]) == (b < levels[l])) continue;
                    double u = (levels[l] - a) / (b - a);
                    size_t ia = (size_t)(ci[k] * NG + cj[k]), ib = (size_t)(ci[(k + 1) % 4] * NG + cj[(k + 1) % 4]);
                    px[m] = (gw[ia] + u * (gw[ib] - gw[ia])) * 30.0 / 3.14159265358979323846;
                    py[m++] = gt[ia] + u * (gt[ib] - gt[ia]);
                }
                for (int k = 0; k + 1 < m && segn[l] + 2 <= MAX_SEG; k += 2) {
                    seg[l].x[segn[l]] = px[k];
                    seg[l].y[segn[l]++] = py[k];
                    seg[l].x[segn[l]] = px[k + 1];
                    seg[l].y[segn[l]++] = py[k + 1];
                }
            }
    }
    return 0;
}

int chart_engine(const char *path, const char *title, const pt_powertrain *p, const double *speed, const double *torque,
                 const double *on, size_t n)
{
    static contour_buf seg[NLEV];
    size_t segn[NLEV] = {0};
    const double levels[NLEV] = {0.20, 0.25, 0.28, 0.31, 0.34, 0.37};
    const pt_engine *e = NULL;
    if (pt_powertrain_components(NULL, &e, NULL, NULL, NULL, p) != PT_OK || !e) return -1;
    double stall, min_run, idle, wmax;
    if (pt_engine_speed_limits(&stall, &min_run, &idle, &wmax, e) != PT_OK) return -1;
    enum { NF = 120 };
    double w[NF], rpm[NF], tf[NF];
    for (int i = 0; i < NF; ++i) w[i] = min_run + (wmax - min_run) * i / (NF - 1) * (1 - 1e-9);
    if (pt_engine_max_torque_array(tf, e, w, NF) != PT_OK) return -1;
    for (int i = 0; i < NF; ++i) rpm[i] = w[i] * 30.0 / 3.14159265358979323846;
    size_t nl = 0;
    pt_engine_optimal_line(NULL, NULL, NULL, NULL, 0, &nl, e);
    double *lw = malloc((nl + 1) * sizeof *lw), *lt = malloc((nl + 1) * sizeof *lt);
    double *px = malloc((n + 1) * sizeof *px), *py = malloc((n + 1) * sizeof *py);
    int rc = (lw && lt && px && py && pt_engine_optimal_line(NULL, lw, lt, NULL, nl, &nl, e) == PT_OK) ? 0 : -1;
    size_t np = 0;
    if (rc == 0) {
        for (size_t i = 0; i < nl; ++i) lw[i] *= 30.0 / 3.14159265358979323846;
        for (size_t i = 0; i < n; ++i)
            if (on[i] != 0.0 && speed[i] > 0.0) {
                px[np] = speed[i] * 30.0 / 3.14159265358979323846;
                py[np++] = torque[i];
            }
        rc = efficiency_contours(e, w, NF, levels, NLEV, seg, segn);
        svg_series s[3 + NLEV] = {{"full load", rpm, tf, NF, 0, 0, 0, 0},
                                  {"best-efficiency line", lw, lt, nl, 1, 0, 0, 0},
                                  {"operating points", px, py, np, 0, 1, 0, 0}};
        char names[NLEV][32];
        size_t ns = 3;
        for (int k = 0; k < NLEV; ++k)
            if (segn[k] > 0) {
                snprintf(names[k], sizeof names[k], "%.0f %%", 100.0 * levels[k]);
                s[ns++] = (svg_series){names[k], seg[k].x, seg[k].y, segn[k], 0, 0, 0, 1};
            }
        svg_chart c = {title, "engine speed (rpm)", "engine torque (N m)", s, ns, NULL, 0, NULL, 0, NULL};
        rc = svg_write_chart(path, &c);
    }
    free(lw);
    free(lt);
    free(px);
    free(py);
    return rc;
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
    for (size_t i = 0; i < n; ++i) {
        kmh[i] = speed_m_s[i] * 3.6;
        socs[i] = soc ? soc[i] : 0.0;
    }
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
    /* SOC on its own (right-hand) axis; the legend lists the modes that occur */
    svg_series s[2] = {{"speed (km/h)", time_s, kmh, n, 0, 0, 0, 0}, {"SOC (right axis)", time_s, socs, n, 1, 0, 1, 0}};
    svg_chart c = {title, "time (s)", "speed (km/h)", s, soc ? 2 : 1, bands, nb, mode_labels + 1, mode ? 6 : 0, "SOC"};
    int rc = svg_write_chart(path, &c);
    free(kmh);
    free(socs);
    free(bands);
    return rc;
}
