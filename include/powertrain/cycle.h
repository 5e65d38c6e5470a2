/**
 * @file powertrain/cycle.h
 * @brief Drive cycles: speed (and optional grade, gear, turning radius and
 *        terrain) over time on a uniform time grid.
 *
 * A cycle is n >= 2 samples at t_k = t0 + k*dt. Between samples the speed is
 * linear, so step k = [t_k, t_k+1] has the mean speed (v_k + v_k+1)/2 and the
 * constant acceleration (v_k+1 - v_k)/dt; a backward-facing simulation
 * evaluates each step there. The grade of a step is the mean of its two
 * samples; gear, turning radius and terrain are those of sample k, held over
 * the step. Input on an uneven time grid is resampled to the uniform step by
 * linear interpolation (speed, grade) and by holding the last value (gear,
 * turning radius, terrain). See docs/cycles.md (CSV format), docs/json.md
 * (JSON) and docs/models.md (discretisation and figures).
 *
 * Built-in cycles by name: "UDDS", "FTP75", "HWFET", "US06", "NEDC",
 * "WLTC_3b", "JC08", "CLTC_P" (provenance in lib/components/data/README.md).
 * Cycles are immutable and may be shared read-only between threads.
 */
#ifndef POWERTRAIN_CYCLE_H
#define POWERTRAIN_CYCLE_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque drive cycle. @since 0.1 */
typedef struct pt_cycle pt_cycle;

/** Key figures of a cycle, for pt_cycle_figure(). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_CYCLE_FIGURE_LIST(X)                                                                     \
    X(PT_CYCLE_DURATION_S, 0, "duration_s", "s", "t_last - t0, s")                                  \
    X(PT_CYCLE_DISTANCE_M, 1, "distance_m", "m", "trapezoidal integral of speed, m")                \
    X(PT_CYCLE_MAX_SPEED_M_S, 2, "max_speed_m_s", "m/s", "largest sample speed, m/s")               \
    X(PT_CYCLE_MEAN_SPEED_M_S, 3, "mean_speed_m_s", "m/s", "distance / duration, m/s")              \
    X(PT_CYCLE_MEAN_MOVING_SPEED_M_S, 4, "mean_moving_speed_m_s", "m/s",                            \
      "distance / (duration - idle time), m/s (0 if never moving)")                                 \
    X(PT_CYCLE_IDLE_SHARE, 5, "idle_share", "", "fraction of the samples with speed exactly 0")     \
    X(PT_CYCLE_IDLE_TIME_S, 6, "idle_time_s", "s", "time in steps with both samples at 0, s")       \
    X(PT_CYCLE_STOPS, 7, "stops", "",                                                               \
      "times the speed falls to 0 from motion (the initial standstill is not a stop)")              \
    X(PT_CYCLE_MAX_ACCEL_M_S2, 8, "max_accel_m_s2", "m/s2",                                         \
      "largest step acceleration, m/s^2 (0 if none is positive)")                                   \
    X(PT_CYCLE_MAX_DECEL_M_S2, 9, "max_decel_m_s2", "m/s2",                                         \
      "largest step deceleration as a positive number, m/s^2 (0 if none)")                          \
    X(PT_CYCLE_PKE_M_S2, 10, "pke_m_s2", "m/s2",                                                    \
      "positive kinetic energy per distance, sum of max(0, v_k+1^2 - v_k^2) / distance, m/s^2 "     \
      "(0 if distance 0)")                                                                          \
    X(PT_CYCLE_STEP_S, 11, "dt_s", "s", "the uniform time step dt, s")                              \
    X(PT_CYCLE_START_S, 12, "start_s", "s", "t0, time of the first sample, s")

/** The enum of PT_CYCLE_FIGURE_LIST. @since 0.1 */
typedef enum pt_cycle_figure_id {
#define PT_CYCLE_FIGURE_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_CYCLE_FIGURE_LIST(PT_CYCLE_FIGURE_LIST_ENUM_)
#undef PT_CYCLE_FIGURE_LIST_ENUM_
} pt_cycle_figure_id;

/** Columns of a cycle, for pt_cycle_column(). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_CYCLE_COLUMN_LIST(X)                                                                            \
    X(PT_CYCLE_COL_TIME_S, 0, "time_s", "s", "per sample (n values), s")                                   \
    X(PT_CYCLE_COL_SPEED_M_S, 1, "speed_m_s", "m/s", "per sample, m/s")                                    \
    X(PT_CYCLE_COL_GRADE, 2, "grade", "", "per sample, rise over run (fraction); zeros if none was given") \
    X(PT_CYCLE_COL_GEAR, 3, "gear", "", "per sample, gear number (0 = neutral); optional")                 \
    X(PT_CYCLE_COL_TURN_RADIUS_M, 4, "turn_radius_m", "m",                                                 \
      "per sample, turning radius, m (0 = straight ahead); optional")                                      \
    X(PT_CYCLE_COL_TERRAIN, 5, "terrain", "", "per sample, terrain id; optional")                          \
    X(PT_CYCLE_COL_MEAN_SPEED_M_S, 6, "mean_speed_m_s", "m/s",                                             \
      "per step (n-1 values): (v_k + v_k+1)/2, m/s")                                                       \
    X(PT_CYCLE_COL_ACCEL_M_S2, 7, "accel_m_s2", "m/s2", "per step: (v_k+1 - v_k)/dt, m/s^2")               \
    X(PT_CYCLE_COL_MEAN_GRADE, 8, "mean_grade", "", "per step: (grade_k + grade_k+1)/2")

/** The enum of PT_CYCLE_COLUMN_LIST. @since 0.1 */
typedef enum pt_cycle_column_id {
#define PT_CYCLE_COLUMN_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_CYCLE_COLUMN_LIST(PT_CYCLE_COLUMN_LIST_ENUM_)
#undef PT_CYCLE_COLUMN_LIST_ENUM_
} pt_cycle_column_id;

/**
 * A built-in cycle by name.
 * @param[out] out  the new cycle, or NULL on failure
 * @param[in]  name "UDDS", "FTP75", "HWFET", "US06", "NEDC", "WLTC_3b", "JC08" or "CLTC_P"
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_NOT_FOUND for an unknown
 *         name (the message lists the built-in cycles); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_builtin(pt_cycle **out, const char *name);

/**
 * A cycle from a JSON document `{"type": "cycle", ...}` (arrays, a built-in
 * name, a constant speed or segments; see docs/json.md), or a JSON string
 * naming a built-in cycle.
 * @param[in] json,len  UTF-8 text (need not be NUL-terminated)
 * @return PT_OK; PT_E_PARSE, PT_E_SCHEMA, PT_E_RANGE with the JSON pointer of
 *         the bad value; PT_E_NOT_FOUND for an unknown built-in; PT_E_LIMIT
 *         for more than 4 Mi samples; PT_E_INVALID_ARG for NULL; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_from_json(pt_cycle **out, const char *json, size_t len);

/**
 * A cycle from a file: read as CSV (pt_cycle_new_from_csv_file() with the
 * default 1 s step) when its name ends in ".csv" (any case), else as JSON.
 * @param[out] out   the new cycle, or NULL on failure
 * @param[in]  path  file path (UTF-8 text, at most 64 MiB)
 * @return as pt_cycle_new_from_json() or pt_cycle_new_from_csv(), the message
 *         prefixed with the path; PT_E_IO if the file cannot be read.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_from_file(pt_cycle **out, const char *path);

/**
 * The one opener of a cycle by what a user names, with the rules of
 * pt_powertrain_open(): inline JSON (starts with '{'), else an existing file
 * (pt_cycle_new_from_file(); relative paths under `base_dir` when it is not
 * NULL or ""), else a built-in name (pt_cycle_new_builtin()).
 * @return as those; PT_E_IO when `what` looks like a path (a '/', or ends in
 *         ".json" or ".csv") and cannot be read; PT_E_NOT_FOUND when it is
 *         neither a file nor a built-in name; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_cycle_open(pt_cycle **out, const char *what, const char *base_dir);

/**
 * A cycle from CSV text (format: docs/cycles.md): a header row naming the
 * columns (time_s; one of speed_kmh, speed_m_s, speed_mph; optional grade_pct
 * or grade, gear, turn_radius_m, terrain), comma-separated rows, '#' comment
 * lines and blank lines ignored, a UTF-8 byte-order mark and CRLF accepted.
 * Numbers are read in the C locale whatever the process locale. Uneven time
 * steps are resampled to dt_s (see the file comment).
 * @param[in] text,len  the CSV text (at most 64 MiB; need not be NUL-terminated)
 * @param[in] source    name used in messages and as the cycle's name (its
 *                      file stem), e.g. "cycle.csv"; NULL gives "csv"
 * @param[in] dt_s      resampling step in s, > 0; 0 means 1 s
 * @return PT_OK; PT_E_PARSE (malformed row, non-numeric cell, NUL byte),
 *         PT_E_SCHEMA (unknown, duplicate or missing column, empty cell),
 *         PT_E_RANGE (negative or non-finite speed, time not increasing,
 *         value out of range, fewer than 2 rows, bad dt_s), each message
 *         "SOURCE:LINE: COLUMN: expected ..., got ..."; PT_E_LIMIT for a text
 *         over 64 MiB or more than 4 Mi samples; PT_E_INVALID_ARG; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_from_csv(pt_cycle **out, const char *text, size_t len, const char *source,
                                       double dt_s);

/**
 * A cycle from a CSV file; messages name the path as given.
 * @param[out] out   the new cycle, or NULL on failure
 * @param[in]  path  file path; its stem becomes the cycle's name
 * @param[in]  dt_s  resampling step in s, > 0; 0 means 1 s
 * @return as pt_cycle_new_from_csv(); PT_E_IO if the file cannot be read.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_from_csv_file(pt_cycle **out, const char *path, double dt_s);

/**
 * A cycle from arrays (copied).
 * @param[in] time_s     n finite, strictly increasing times, s
 * @param[in] speed_m_s  n finite speeds >= 0, m/s
 * @param[in] grade      n grades in [-1, 1] (rise over run), or NULL for level road
 * @param[in] n          at least 2
 * @param[in] dt_s       resampling step, s (> 0; 0 means 1 s)
 * @return PT_OK; PT_E_INVALID_ARG for a NULL array; PT_E_RANGE naming the
 *         first bad index (e.g. "speed_m_s[3]: expected a finite number >= 0,
 *         got -1"); PT_E_LIMIT; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_from_arrays(pt_cycle **out, const double *time_s, const double *speed_m_s,
                                          const double *grade, size_t n, double dt_s);

/**
 * A constant-speed cycle on level road: samples at 0, dt, ..., duration_s,
 * all at speed_m_s (no acceleration phase).
 * @param[in] speed_m_s   finite, >= 0
 * @param[in] duration_s  finite, > 0, a whole multiple of dt_s (to 1e-9)
 * @param[in] dt_s        > 0; 0 means 1 s
 * @return PT_OK; PT_E_RANGE for a bad value; PT_E_LIMIT; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_constant(pt_cycle **out, double speed_m_s, double duration_s, double dt_s);

/**
 * Concatenate cycles of the same time step. Part i+1 starts where part i
 * ends; when its first speed equals the last speed of part i the two samples
 * are merged (the merged sample takes part i+1's values), otherwise one step
 * of dt joins them linearly. Times of the result start at part 0's t0.
 * @param[in] parts    nparts cycles (not modified)
 * @param[in] nparts   at least 1
 * @param[in] terrain  NULL, or nparts terrain ids in [0, 255] that replace the
 *                     terrain of every sample of each part (-1 keeps the
 *                     part's own; a part without terrain then has 0 if any
 *                     other part has terrain)
 * @return PT_OK; PT_E_INVALID_ARG for NULL or nparts 0; PT_E_RANGE for parts
 *         of different steps or a terrain id out of range; PT_E_LIMIT; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_concat(pt_cycle **out, const pt_cycle *const *parts, size_t nparts,
                                     const int32_t *terrain);

/**
 * A cycle repeated `count` times (as pt_cycle_new_concat() of count copies),
 * e.g. WLTC for a charge-depleting test.
 * @param[out] out   the new cycle (named as `cycle`), or NULL on failure
 * @param[in] cycle  the cycle to repeat
 * @param[in] count  1 to 1000
 * @return as pt_cycle_new_concat(); PT_E_RANGE for count out of range.
 * @since 0.1
 */
PT_API pt_status pt_cycle_new_repeat(pt_cycle **out, const pt_cycle *cycle, int32_t count);

/** Free a cycle; NULL is accepted. @since 0.1 */
PT_API void pt_cycle_free(pt_cycle *cycle);

/**
 * The cycle as a JSON document (arrays form, speed in m/s) that
 * pt_cycle_new_from_json() reads back into an identical cycle.
 * @param[out] buf,cap,needed  caller buffer for the text (needed counts the NUL)
 * @param[in]  cycle           the cycle
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_cycle_to_json(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle);

/**
 * The cycle as CSV text (header time_s,speed_m_s and the optional columns it
 * has) that pt_cycle_new_from_csv() reads back into an identical cycle
 * (with the same dt_s).
 * @param[out] buf,cap,needed  caller buffer for the text (needed counts the NUL)
 * @param[in]  cycle           the cycle
 * @return as pt_cycle_to_json().
 * @since 0.1
 */
PT_API pt_status pt_cycle_to_csv(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle);

/**
 * One line describing the cycle, as `powertrain check` prints it, e.g.
 * "cycle \"UDDS\": 1370 samples at 1 s, 1369 s, 11.9902 km, max 91.25 km/h,
 * mean 31.53 km/h, idle 18.9 %" (figures rounded; C locale).
 * @param[out] buf,cap,needed  caller buffer for the line
 * @param[in]  cycle           the cycle
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with *needed set.
 * @since 0.1
 */
PT_API pt_status pt_cycle_describe(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle);

/**
 * The cycle's name (built-in name, CSV file stem or JSON "name"; "" if none).
 * @return a string owned by the cycle; "" for NULL.
 * @since 0.1
 */
PT_API const char *pt_cycle_name(const pt_cycle *cycle);

/** Number of samples n (>= 2); 0 for NULL. The number of steps is n - 1. @since 0.1 */
PT_API size_t pt_cycle_sample_count(const pt_cycle *cycle);

/**
 * One key figure (definitions at ::pt_cycle_figure_id and in docs/models.md).
 * @param[out] out    the value (stops as a whole number)
 * @param[in]  cycle  the cycle
 * @param[in]  which  the figure
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown id.
 * @since 0.1
 */
PT_API pt_status pt_cycle_figure(double *out, const pt_cycle *cycle, pt_cycle_figure_id which);

/**
 * Copy a column into a caller buffer of cap doubles: n values for a
 * per-sample column, n - 1 for a per-step column (gear and terrain ids as
 * whole numbers).
 * @param[out] buf,cap,needed  caller buffer (cap in doubles); *needed = length
 * @param[in]  cycle           the cycle
 * @param[in]  which           the column
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown id; PT_E_NOT_FOUND
 *         for an optional column the cycle does not have (*needed = 0);
 *         PT_E_BUFFER_TOO_SMALL with *needed set.
 * @since 0.1
 */
PT_API pt_status pt_cycle_column(double *buf, size_t cap, size_t *needed, const pt_cycle *cycle,
                                 pt_cycle_column_id which);

/**
 * Sample k (0 <= k < n). Any output pointer may be NULL.
 * @param[out] out_time_s,out_speed_m_s,out_grade  time (s), speed (m/s), grade (fraction)
 * @param[in]  cycle, k                              the cycle and the sample index
 * @return PT_OK; PT_E_INVALID_ARG for a NULL cycle; PT_E_RANGE for k >= n.
 * @since 0.1
 */
PT_API pt_status pt_cycle_sample(double *out_time_s, double *out_speed_m_s, double *out_grade,
                                 const pt_cycle *cycle, size_t k);

/**
 * Step k = [t_k, t_k+1] (0 <= k < n-1) as a backward simulation uses it:
 * mean speed, acceleration, mean grade. Any output pointer may be NULL.
 * @param[out] out_mean_speed_m_s,out_accel_m_s2,out_grade  (v_k + v_k+1)/2, (v_k+1 - v_k)/dt, mean grade
 * @param[in]  cycle, k                                       the cycle and the step index
 * @return PT_OK; PT_E_INVALID_ARG for a NULL cycle; PT_E_RANGE for k >= n-1.
 * @since 0.1
 */
PT_API pt_status pt_cycle_step(double *out_mean_speed_m_s, double *out_accel_m_s2, double *out_grade,
                               const pt_cycle *cycle, size_t k);

/**
 * Speed at any time, linear between samples (for a forward driver model).
 * @param[out] out_speed_m_s  the speed; outside [t0, t_last] the edge speed
 * @param[in]  cycle          the cycle
 * @param[in]  time_s         the time, s
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a time that is
 *         not finite (*out is then 0) or outside the cycle (*out clamped).
 * @since 0.1
 */
PT_API pt_status pt_cycle_speed_at(double *out_speed_m_s, const pt_cycle *cycle, double time_s);

PT_END_DECLS

#endif /* POWERTRAIN_CYCLE_H */
