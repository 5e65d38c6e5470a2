/* Internal: shared state of the performance analyses (perf.c, perf_match.c).
 * Not API; see include/powertrain/perf.h. */
#ifndef PT_ANALYSIS_PERF_INTERNAL_H
#define PT_ANALYSIS_PERF_INTERNAL_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <powertrain/perf.h>

#include "components/gearbox_query.h"
#include "core/units.h"
#include "powertrain/model.h"

typedef struct pt_perf_ctx {
    const pt_powertrain *p;
    const pt_vehicle *v;
    pt_drive_mode mode;
    int ng;
    bool adhesion;                           /* bound the usable force by adhesion */
    double vlim[PT_GEARBOX_MAX_GEARS];       /* speed limit of each gear, m/s (inf: none) */
    int32_t vlim_limit[PT_GEARBOX_MAX_GEARS];/* which source binds it (pt_perf_limit) */
    double meq[PT_GEARBOX_MAX_GEARS];        /* equivalent mass per gear, kg */
    double weight, roll_const;               /* the vehicle's m g and cos-free rolling term, N */
} pt_perf_ctx;

/* Checks the powertrain and mode (messages start with fn). */
pt_status pt__perf_ctx_init(pt_perf_ctx *c, const pt_powertrain *p, pt_drive_mode mode, int32_t flags,
                           const char *fn);
const char *pt__perf_mode_name(pt_drive_mode m);
/* Level-road resistance, full-load force in gear g (0-based), acceleration. */
double pt__perf_road(const pt_perf_ctx *c, double v);
double pt__perf_force(const pt_perf_ctx *c, int g, double v);
double pt__perf_accel(const pt_perf_ctx *c, int g, double v);
/* Highest steady speed in gear g, -1 if none. */
double pt__perf_gear_top(const pt_perf_ctx *c, int g, int32_t *limit);
/* Top speed over the gears (the highest pt__perf_gear_top, 0 if none),
 * its 1-based gear and limit. */
double pt__perf_top_ctx(const pt_perf_ctx *c, int32_t *gear, int32_t *limit);
/* Steepest grade angle with force ft at v; in gear g (< 0: best). */
double pt__perf_grade_force(const pt_perf_ctx *c, double v, double ft, int32_t *limit);
double pt__perf_grade_angle(const pt_perf_ctx *c, double v, int g, int *gear_used, int32_t *limit);
double pt__perf_max_grade_ctx(const pt_perf_ctx *c, double *speed, int *gear, int32_t *limit);
pt_status pt__perf_accel_ctx(const pt_perf_ctx *c, double from, double to, double shift_time, double *time,
                            double *dist, double *shifts, size_t cap, size_t *nshift);
double pt__perf_vmax_all(const pt_perf_ctx *c);

/* The powertrain's targets (read with it: lib/powertrain/targets.c). */
pt_status pt__perf_read_targets(pt_perf_targets *t, const pt_powertrain *p);

#endif
