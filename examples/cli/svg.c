/* SVG charts for the command-line tool (see svg.h). */
#include "svg.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#define W 800
#define H 480
#define ML 80
#define MR 60
#define MT 50
#define MB 60

static const char *const palette[] = {"#222222", "#7b3294", "#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                      "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
#define NPAL (sizeof palette / sizeof *palette)
/* bands: paper 002 Fig. 9's colours (engine only red, motor only green,
 * hybrid magenta, charging yellow, regeneration blue), then grey */
static const char *const band_palette[] = {"#e41a1c", "#4daf4a", "#e7298a", "#ffd92f", "#377eb8", "#999999"};
#define NBAND (sizeof band_palette / sizeof *band_palette)

static void esc(FILE *f, const char *s)
{
    for (; s && *s; ++s) {
        if (*s == '<') fputs("&lt;", f);
        else if (*s == '>') fputs("&gt;", f);
        else if (*s == '&') fputs("&amp;", f);
        else fputc(*s, f);
    }
}

/* A "nice" tick step for a span: 1, 2 or 5 times a power of ten, about 6 ticks. */
static double nice_step(double span)
{
    if (!(span > 0)) return 1.0;
    double raw = span / 6.0, mag = pow(10.0, floor(log10(raw))), r = raw / mag;
    return (r < 1.5 ? 1.0 : r < 3.5 ? 2.0 : r < 7.5 ? 5.0 : 10.0) * mag;
}

/* axis 0: x of every series; 1: y of the left axis' series; 2: y of the right's */
static void range_of(const svg_chart *c, int axis, double *lo, double *hi)
{
    *lo = HUGE_VAL;
    *hi = -HUGE_VAL;
    for (size_t s = 0; s < c->nseries; ++s) {
        if (axis && (c->series[s].right != 0) != (axis == 2)) continue;
        for (size_t i = 0; i < c->series[s].n; ++i) {
            double v = axis ? c->series[s].y[i] : c->series[s].x[i];
            if (!isfinite(v)) continue;
            if (v < *lo) *lo = v;
            if (v > *hi) *hi = v;
        }
    }
    if (!(*lo <= *hi)) {
        *lo = 0;
        *hi = 1;
    }
    if (*hi == *lo) {
        *lo -= 1;
        *hi += 1;
    }
    double step = nice_step(*hi - *lo);
    *lo = floor(*lo / step) * step;
    *hi = ceil(*hi / step) * step;
}

static void text_at(FILE *f, double x, double y, const char *anchor, const char *s)
{
    fprintf(f, "<text x=\"%.1f\" y=\"%.1f\" text-anchor=\"%s\">", x, y, anchor);
    esc(f, s);
    fputs("</text>\n", f);
}

static void axes(FILE *f, double x0, double x1, double y0, double y1, const char *xl, const char *yl)
{
    double sx = nice_step(x1 - x0), sy = nice_step(y1 - y0);
    fprintf(f, "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">\n");
    for (double v = x0; v <= x1 + 1e-9 * sx; v += sx) {
        double px = ML + (v - x0) / (x1 - x0) * (W - ML - MR);
        fprintf(f, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#ddd\"/>\n", px, MT, px, H - MB);
        fprintf(f, "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%g</text>\n", px, H - MB + 18, fabs(v) < 1e-12 * sx ? 0.0 : v);
    }
    for (double v = y0; v <= y1 + 1e-9 * sy; v += sy) {
        double py = H - MB - (v - y0) / (y1 - y0) * (H - MT - MB);
        fprintf(f, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"#ddd\"/>\n", ML, py, W - MR, py);
        fprintf(f, "<text x=\"%d\" y=\"%.1f\" text-anchor=\"end\">%g</text>\n", ML - 6, py + 4, fabs(v) < 1e-12 * sy ? 0.0 : v);
    }
    fprintf(f, "<rect x=\"%d\" y=\"%d\" width=\"%d\" height=\"%d\" fill=\"none\" stroke=\"#333\"/>\n", ML, MT,
            W - ML - MR, H - MT - MB);
    text_at(f, (ML + W - MR) / 2.0, H - MB + 38, "middle", xl);
    fprintf(f, "<text transform=\"translate(20,%d) rotate(-90)\" text-anchor=\"middle\">", (MT + H - MB) / 2);
    esc(f, yl);
    fprintf(f, "</text>\n</g>\n");
}

/* the right-hand axis: ticks and label, in the colour of its series */
static void right_axis(FILE *f, double y0, double y1, const char *label, const char *col)
{
    double sy = nice_step(y1 - y0);
    fprintf(f, "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"%s\">\n", col);
    for (double v = y0; v <= y1 + 1e-9 * sy; v += sy) {
        double py = H - MB - (v - y0) / (y1 - y0) * (H - MT - MB);
        fprintf(f, "<line x1=\"%d\" y1=\"%.1f\" x2=\"%d\" y2=\"%.1f\" stroke=\"%s\"/>\n", W - MR, py, W - MR + 5, py, col);
        fprintf(f, "<text x=\"%d\" y=\"%.1f\">%g</text>\n", W - MR + 7, py + 4, fabs(v) < 1e-12 * sy ? 0.0 : v);
    }
    fprintf(f, "<text transform=\"translate(%d,%d) rotate(90)\" text-anchor=\"middle\">", W - 12, (MT + H - MB) / 2);
    esc(f, label);
    fprintf(f, "</text>\n</g>\n");
}

/* The legend below the plot, in rows: one entry per series (a line or dot
 * swatch as drawn) and per band colour in use (a swatch as the bands). */
static void legend(FILE *f, const svg_chart *c, const int *band_used)
{
    double x = ML, y = H - MB + 62;
    fprintf(f, "<g font-family=\"sans-serif\" font-size=\"12\" fill=\"#333\">\n");
    for (size_t k = 0; k < c->nseries + c->nband_labels; ++k) {
        const char *label;
        if (k < c->nseries) {
            if (c->series[k].segments) continue;
            label = c->series[k].label;
        } else {
            if (!band_used[k - c->nseries]) continue;
            label = c->band_labels[k - c->nseries];
        }
        double w = 30.0 + 6.6 * (double)strlen(label);
        if (x + w > W - MR) {
            x = ML;
            y += 18;
        }
        if (k < c->nseries && c->series[k].markers)
            fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"3\" fill=\"%s\"/>", x + 8, y - 4, palette[k % NPAL]);
        else if (k < c->nseries)
            fprintf(f, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"2\"%s/>", x,
                    y - 4, x + 18, y - 4, palette[k % NPAL], c->series[k].dashed ? " stroke-dasharray=\"6,4\"" : "");
        else
            fprintf(f, "<rect x=\"%.1f\" y=\"%.1f\" width=\"18\" height=\"12\" fill=\"%s\" fill-opacity=\"0.25\"/>", x,
                    y - 11, band_palette[(k - c->nseries) % NBAND]);
        text_at(f, x + 24, y, "start", label);
        x += w;
    }
    fprintf(f, "</g>\n");
}

int svg_write_chart(const char *path, const svg_chart *c)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    double x0, x1, y0, y1, r0 = 0, r1 = 1;
    int has_right = 0, band_used[NBAND] = {0};
    for (size_t s = 0; s < c->nseries; ++s) has_right |= c->series[s].right;
    for (size_t b = 0; b < c->nbands; ++b) band_used[(size_t)c->bands[b].color % NBAND] = 1;
    range_of(c, 0, &x0, &x1);
    range_of(c, 1, &y0, &y1);
    if (has_right) range_of(c, 2, &r0, &r1);
    /* the canvas grows with the legend's rows (about 4 entries a row) */
    size_t entries = 0;
    for (size_t s = 0; s < c->nseries; ++s) entries += !c->series[s].segments;
    for (size_t b = 0; b < c->nband_labels && b < NBAND; ++b) entries += (size_t)band_used[b];
    int height = H + 30 + 18 * (int)((entries + 3) / 4);
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\" viewBox=\"0 0 %d %d\">\n", W, height,
            W, height);
    fprintf(f, "<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n");
    fprintf(f, "<text x=\"%d\" y=\"28\" font-family=\"sans-serif\" font-size=\"16\" text-anchor=\"middle\">", W / 2);
    esc(f, c->title);
    fprintf(f, "</text>\n");
    for (size_t b = 0; b < c->nbands; ++b) {
        double a = ML + (c->bands[b].x0 - x0) / (x1 - x0) * (W - ML - MR);
        double e = ML + (c->bands[b].x1 - x0) / (x1 - x0) * (W - ML - MR);
        fprintf(f, "<rect x=\"%.2f\" y=\"%d\" width=\"%.2f\" height=\"%d\" fill=\"%s\" fill-opacity=\"0.25\"/>\n", a, MT,
                e - a, H - MT - MB, band_palette[(size_t)c->bands[b].color % NBAND]);
    }
    axes(f, x0, x1, y0, y1, c->xlabel, c->ylabel);
    for (size_t s = 0; s < c->nseries; ++s) {
        const svg_series *sr = &c->series[s];
        const char *col = palette[s % NPAL];
        double lo = sr->right ? r0 : y0, hi = sr->right ? r1 : y1;
#define PX(v) (ML + ((v) - x0) / (x1 - x0) * (W - ML - MR))
#define PY(v) (H - MB - ((v) - lo) / (hi - lo) * (H - MT - MB))
        if (sr->right) right_axis(f, r0, r1, c->y2label ? c->y2label : sr->label, col);
        if (sr->segments) {
            fprintf(f, "<path fill=\"none\" stroke=\"#888\" stroke-width=\"0.9\" d=\"");
            for (size_t i = 0; i + 1 < sr->n; i += 2)
                fprintf(f, "M%.1f,%.1fL%.1f,%.1f", PX(sr->x[i]), PY(sr->y[i]), PX(sr->x[i + 1]), PY(sr->y[i + 1]));
            fprintf(f, "\"/>\n");
            if (sr->n >= 2) { /* the label on the segment nearest the middle of the list */
                size_t m = (sr->n / 4) * 2;
                fprintf(f, "<g font-family=\"sans-serif\" font-size=\"10\" fill=\"#555\">");
                text_at(f, PX(sr->x[m]), PY(sr->y[m]) - 2, "middle", sr->label);
                fprintf(f, "</g>\n");
            }
        } else if (sr->markers) {
            for (size_t i = 0; i < sr->n; ++i) {
                if (!isfinite(sr->x[i]) || !isfinite(sr->y[i])) continue;
                fprintf(f, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"2\" fill=\"%s\" fill-opacity=\"0.6\"/>\n", PX(sr->x[i]),
                        PY(sr->y[i]), col);
            }
        } else {
            fprintf(f, "<polyline fill=\"none\" stroke=\"%s\" stroke-width=\"1.6\"%s points=\"", col,
                    sr->dashed ? " stroke-dasharray=\"6,4\"" : "");
            for (size_t i = 0; i < sr->n; ++i) {
                if (!isfinite(sr->x[i]) || !isfinite(sr->y[i])) continue;
                fprintf(f, "%.1f,%.1f ", PX(sr->x[i]), PY(sr->y[i]));
            }
            fprintf(f, "\"/>\n");
        }
#undef PX
#undef PY
    }
    legend(f, c, band_used);
    fprintf(f, "</svg>\n");
    return fclose(f) == 0 ? 0 : -1;
}

int svg_write_bars(const char *path, const char *title, const char *xlabel, const char *const *labels,
                   const double *values, size_t n)
{
    FILE *f = fopen(path, "w");
    if (!f) return -1;
    double lo = 0, hi = 0;
    for (size_t i = 0; i < n; ++i) {
        if (values[i] < lo) lo = values[i];
        if (values[i] > hi) hi = values[i];
    }
    if (hi == lo) hi = lo + 1;
    double step = nice_step(hi - lo);
    lo = floor(lo / step) * step;
    hi = ceil(hi / step) * step;
    int left = 220, bar = n ? (H - MT - MB) / (int)n : 0;
    fprintf(f, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%d\" height=\"%d\">\n<rect width=\"100%%\" height=\"100%%\" fill=\"white\"/>\n", W, H);
    fprintf(f, "<text x=\"%d\" y=\"28\" font-family=\"sans-serif\" font-size=\"16\" text-anchor=\"middle\">", W / 2);
    esc(f, title);
    fprintf(f, "</text>\n<g font-family=\"sans-serif\" font-size=\"12\">\n");
    double zero = left + (0 - lo) / (hi - lo) * (W - left - MR);
    for (size_t i = 0; i < n; ++i) {
        double x = left + (values[i] - lo) / (hi - lo) * (W - left - MR);
        int y = MT + (int)i * bar + bar / 6;
        fprintf(f, "<rect x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\" fill=\"%s\"/>\n", x < zero ? x : zero, y,
                fabs(x - zero), bar * 2 / 3, palette[i % NPAL]);
        fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"end\">", left - 8, y + bar / 3 + 4);
        esc(f, labels[i]);
        fprintf(f, "</text><text x=\"%.1f\" y=\"%d\">%.3g</text>\n", (x > zero ? x : zero) + 4, y + bar / 3 + 4, values[i]);
    }
    for (double v = lo; v <= hi + 1e-9 * step; v += step) {
        double px = left + (v - lo) / (hi - lo) * (W - left - MR);
        fprintf(f, "<text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">%g</text>\n", px, H - MB + 18, fabs(v) < 1e-12 * step ? 0.0 : v);
    }
    fprintf(f, "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#333\"/>\n", zero, MT, zero, H - MB);
    fprintf(f, "<text x=\"%d\" y=\"%d\" text-anchor=\"middle\">", (left + W - MR) / 2, H - 18);
    esc(f, xlabel);
    fprintf(f, "</text>\n</g>\n</svg>\n");
    return fclose(f) == 0 ? 0 : -1;
}
