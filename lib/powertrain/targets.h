/* Internal: the performance targets of a powertrain document (targets.c),
 * read with the powertrain; the performance analysis checks them. */
#ifndef PT_POWERTRAIN_TARGETS_H
#define PT_POWERTRAIN_TARGETS_H

#include <stdbool.h>

#include <powertrain/status.h>

#include "core/json.h"

/* The "targets" object of a powertrain file (docs/json.md), validated. */
typedef struct pt_perf_targets {
    bool present;
    bool has_top, has_grade, has_grade_speed, has_accel;
    double top_speed_kmh, max_grade_pct, grade_speed_kmh, accel_s;
    double accel_from_kmh, accel_to_kmh, shift_time_s;
} pt_perf_targets;

/* Read a "targets" object (NULL: none) with messages under the JSON
 * pointer `at`. */
pt_status pt__targets_parse(pt_perf_targets *t, const cJSON *node, const char *at);

#endif
