/* SVG charts written by the command-line tool (no Python needed): line and
 * scatter series over linear axes with "nice" ticks, an optional second y
 * axis on the right, coloured bands along x (operating modes), contour
 * segments labelled in place, a legend below the plot (never over the data),
 * and horizontal bar charts. */
#ifndef PT_CLI_SVG_H
#define PT_CLI_SVG_H

#include <stddef.h>

typedef struct svg_series {
    const char *label;
    const double *x, *y;
    size_t n;
    int dashed;  /* 1: dashed line */
    int markers; /* 1: dots instead of a line */
    int right;   /* 1: on the right-hand y axis (svg_chart.y2label) */
    int segments; /* 1: separate segments (x[2k], y[2k]) - (x[2k+1], y[2k+1]), grey, labelled in place, not in the legend */
} svg_series;

/* A band [x0, x1) of colour index c (into the palette), drawn behind the series. */
typedef struct svg_band {
    double x0, x1;
    int color;
} svg_band;

typedef struct svg_chart {
    const char *title, *xlabel, *ylabel;
    const svg_series *series;
    size_t nseries;
    const svg_band *bands; /* may be NULL */
    size_t nbands;
    const char *const *band_labels; /* legend names of the band colours, may be NULL; only the colours a band uses are listed */
    size_t nband_labels;
    const char *y2label; /* the right-hand axis (when a series is on it) */
} svg_chart;

/* Write the chart to path; returns 0 on success, -1 if the file cannot be written. */
int svg_write_chart(const char *path, const svg_chart *chart);

/* Horizontal bars (e.g. sensitivities): values[i] labelled labels[i]. */
int svg_write_bars(const char *path, const char *title, const char *xlabel, const char *const *labels,
                   const double *values, size_t n);

#endif
