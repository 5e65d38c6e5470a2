/* Internal: the drive cycle struct and its per-step accessors, for the
 * powertrain and DP layers. Not API (see include/powertrain/cycle.h).
 *
 * A cycle is n >= 2 samples on a uniform time grid t_k = t0 + k*dt. The
 * speed between samples is linear, so step k = [t_k, t_k+1] (k = 0..n-2) has
 *   mean speed    v_mean[k] = (v[k] + v[k+1]) / 2
 *   acceleration  accel[k]  = (v[k+1] - v[k]) / dt     (constant on the step)
 *   grade         grade_mean[k] = (grade[k] + grade[k+1]) / 2
 *   gear, turn radius, terrain: the values of sample k (held over the step).
 * A backward-facing simulation evaluates step k at v_mean[k] and accel[k];
 * the distance of step k is v_mean[k]*dt exactly (trapezoidal rule).
 * Per-sample arrays have n entries, per-step arrays n-1. All arrays are
 * contiguous and immutable after construction. */
#ifndef PT_COMPONENTS_CYCLE_H
#define PT_COMPONENTS_CYCLE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <powertrain/cycle.h>

#include "components/cycle_query.h"
#include "core/json.h"

#define PT_CYCLE_NAME_MAX 64
/* At most this many samples after resampling (as PT_JSON_ARRAY_MAX). */
#define PT_CYCLE_MAX_SAMPLES ((size_t)1 << 22)
/* Resampling makes at most PT_CYCLE_RESAMPLE_FACTOR samples a row read,
 * or PT_CYCLE_RESAMPLE_FLOOR samples whatever the rows (issue 20: memory a
 * bounded multiple of the input). */
#define PT_CYCLE_RESAMPLE_FACTOR 16
#define PT_CYCLE_RESAMPLE_FLOOR 100000
/* A CSV text of at most this many bytes. */
#define PT_CYCLE_CSV_MAX ((size_t)64 << 20)
/* Physical ranges of a sample (issue 20): speeds in [0, 200] m/s (720 km/h,
 * the forward simulation's initial speed bound), times within +-1e9 s. */
#define PT_CYCLE_SPEED_MAX_M_S 200.0
#define PT_CYCLE_TIME_MAX_S 1e9
#define PT_CYCLE_GEAR_MAX 30
#define PT_CYCLE_TERRAIN_MAX 255

struct pt_cycle {
    size_t n;         /* samples, >= 2 */
    double t0_s;      /* time of sample 0 */
    double dt_s;      /* uniform step, > 0 */
    double *time_s;   /* [n] t0 + k*dt */
    double *speed_m_s; /* [n] >= 0 */
    double *grade;    /* [n] rise over run (fraction), zeros if the source had none */
    double *v_mean_m_s;  /* [n-1] mean speed of step k */
    double *accel_m_s2;  /* [n-1] acceleration over step k */
    double *grade_mean;  /* [n-1] mean grade of step k */
    int32_t *gear;       /* [n] or NULL: prescribed gear (0 = neutral) */
    double *turn_radius_m; /* [n] or NULL: turning radius, 0 = straight ahead */
    int32_t *terrain;    /* [n] or NULL: terrain id (index into the vehicle's terrain list) */
    bool has_grade;      /* the source gave a grade column (written back by to_json/to_csv) */
    char name[PT_CYCLE_NAME_MAX];
};

static inline size_t pt__cycle_steps(const pt_cycle *c) { return c->n - 1; }

/* Step k (k < n-1, unchecked) as a backward simulation evaluates it. */
static inline void pt__cycle_step_values(const pt_cycle *c, size_t k, double *v_mean_m_s, double *accel_m_s2,
                                        double *grade)
{
    *v_mean_m_s = c->v_mean_m_s[k];
    *accel_m_s2 = c->accel_m_s2[k];
    *grade = c->grade_mean[k];
}

/* Labels held over step k (sample k's values); defaults when absent:
 * gear -1 (free choice), straight ahead (0), terrain 0. */
static inline int32_t pt__cycle_gear_at(const pt_cycle *c, size_t k) { return c->gear ? c->gear[k] : -1; }
static inline double pt__cycle_turn_radius_at(const pt_cycle *c, size_t k)
{
    return c->turn_radius_m ? c->turn_radius_m[k] : 0.0;
}
static inline int32_t pt__cycle_terrain_at(const pt_cycle *c, size_t k) { return c->terrain ? c->terrain[k] : 0; }

/* Distance from t0 to sample k, trapezoidal (O(k); callers that need many
 * should accumulate v_mean*dt themselves). */
double pt__cycle_distance_to(const pt_cycle *c, size_t k);

/* A cycle from a parsed JSON value at JSON pointer `path`: a string (the name
 * of a built-in cycle) or an object (see docs/json.md). This is what a
 * vehicle or simulation document calls for its "cycle" key: the generic
 * pt__component_from_item() cannot be used because built-in cycles are CSV. */
pt_status pt__cycle_from_item(pt_cycle **out, const cJSON *item, const char *path);
/* o[key] as a cycle (required). */
pt_status pt__cycle_from_key(pt_cycle **out, pt_jobj *o, const char *key);

/* describe function for pt_check_json ("cycle") */
pt_status pt__cycle_check_describe(char *line, size_t cap, const cJSON *doc);

#endif
