/**
 * @file powertrain/table.h
 * @brief Lookup tables: 1-D piecewise linear and 2-D bilinear interpolation.
 *
 * These are the tables every component map is made of, exposed for users who
 * want to evaluate their own maps with the same semantics. Axes must be
 * finite and strictly increasing with at least two points; values must be
 * finite. Evaluation outside the axes follows the table's ::pt_extrapolation.
 */
#ifndef POWERTRAIN_TABLE_H
#define POWERTRAIN_TABLE_H

#include <stddef.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** What a table does with a point outside its axes. @since 0.1 */
typedef enum pt_extrapolation {
    PT_EXTRAP_CLAMP = 0,  /**< hold the value at the nearest edge */
    PT_EXTRAP_LINEAR = 1, /**< extend the first/last segment linearly */
    PT_EXTRAP_REFUSE = 2  /**< return PT_E_RANGE */
} pt_extrapolation;

/** Opaque 1-D table y(x). @since 0.1 */
typedef struct pt_table1d pt_table1d;
/** Opaque 2-D table z(x, y), z given row-major: z[i*ny + j] at (x[i], y[j]). @since 0.1 */
typedef struct pt_table2d pt_table2d;

/**
 * Build a 1-D table; the arrays are copied.
 * @param[out] out    the new table, or NULL on failure
 * @param[in]  x      axis, n finite strictly increasing values
 * @param[in]  y      n finite values
 * @param[in]  n      number of points, at least 2
 * @param[in]  policy extrapolation policy
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer or unknown policy;
 *         PT_E_RANGE for n < 2, a non-finite value or an axis that is not
 *         strictly increasing (the message names the index); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_table1d_new(pt_table1d **out, const double *x, const double *y, size_t n,
                                pt_extrapolation policy);

/** Free a table; NULL is accepted. @since 0.1 */
PT_API void pt_table1d_free(pt_table1d *table);

/**
 * Evaluate at one point.
 * @param[out] out_y  the value
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE if x is not finite,
 *         or lies outside the axis under PT_EXTRAP_REFUSE (*out_y is then the
 *         clamped value).
 * @since 0.1
 */
PT_API pt_status pt_table1d_eval(double *out_y, const pt_table1d *table, double x);

/**
 * Evaluate at n points: out_y[k] = y(x[k]). The fast path for many points.
 * @return as pt_table1d_eval(); on PT_E_RANGE the message names the first bad
 *         index, every output is still finite (non-finite inputs give the
 *         value at the lower edge).
 * @since 0.1
 */
PT_API pt_status pt_table1d_eval_array(double *out_y, const pt_table1d *table, const double *x,
                                       size_t n);

/**
 * Build a 2-D table; the arrays are copied.
 * @param[out] out  the new table, or NULL on failure
 * @param[in]  x    first axis, nx >= 2 values, strictly increasing
 * @param[in]  y    second axis, ny >= 2 values, strictly increasing
 * @param[in]  z    nx*ny finite values, z[i*ny + j] at (x[i], y[j])
 * @return as pt_table1d_new().
 * @since 0.1
 */
PT_API pt_status pt_table2d_new(pt_table2d **out, const double *x, size_t nx, const double *y,
                                size_t ny, const double *z, pt_extrapolation policy);

/** Free a table; NULL is accepted. @since 0.1 */
PT_API void pt_table2d_free(pt_table2d *table);

/** Evaluate z(x, y) by bilinear interpolation; statuses as pt_table1d_eval(). @since 0.1 */
PT_API pt_status pt_table2d_eval(double *out_z, const pt_table2d *table, double x, double y);

/** Evaluate at n points (x[k], y[k]); statuses as pt_table1d_eval_array(). @since 0.1 */
PT_API pt_status pt_table2d_eval_array(double *out_z, const pt_table2d *table, const double *x,
                                       const double *y, size_t n);

/**
 * Build a 1-D table from JSON:
 * `{"type": "table1d", "x": [...], "y": [...], "extrapolation": "clamp"}`
 * ("type" optional; "extrapolation" one of "clamp" (default), "linear",
 * "refuse").
 * @return PT_OK; PT_E_PARSE, PT_E_SCHEMA, PT_E_RANGE with the JSON pointer of
 *         the bad value in the message; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_table1d_new_from_json(pt_table1d **out, const char *json, size_t len);

/**
 * Build a 2-D table from JSON: `{"type": "table2d", "x": [...], "y": [...],
 * "z": [[...], ...], "extrapolation": "clamp"}` with z[i][j] at (x[i], y[j]).
 * @return as pt_table1d_new_from_json().
 * @since 0.1
 */
PT_API pt_status pt_table2d_new_from_json(pt_table2d **out, const char *json, size_t len);

PT_END_DECLS

#endif /* POWERTRAIN_TABLE_H */
