/* The performance targets of a powertrain document ("targets",
 * docs/json.md), read strictly when the powertrain is built: top speed,
 * gradeability at a speed, acceleration time (paper 000's design targets,
 * the matching's inputs). */
#include "powertrain/targets.h"

#include <string.h>

#include "core/error.h"

pt_status pt__targets_parse(pt_perf_targets *t, const cJSON *node, const char *at)
{
    memset(t, 0, sizeof *t);
    t->accel_to_kmh = 100.0;
    if (!node) return PT_OK;
    t->present = true;
    pt_jobj o;
    char path[PT_JSON_PATH_MAX], a[32], b[32];
    pt_status s = pt__jobj_open(&o, node, at);
    if (s != PT_OK) return s;
    t->has_top = pt__jobj_peek(&o, "top_speed_kmh") != NULL;
    t->has_grade = pt__jobj_peek(&o, "max_grade_pct") != NULL;
    t->has_grade_speed = pt__jobj_peek(&o, "grade_speed_kmh") != NULL;
    t->has_accel = pt__jobj_peek(&o, "accel_0_100_s") != NULL;
    s = pt__jnum_opt(&o, "top_speed_kmh", PT_IN_OC(0.0, 1000.0), 0.0, &t->top_speed_kmh);
    if (s == PT_OK) s = pt__jnum_opt(&o, "max_grade_pct", PT_IN_OC(0.0, 1000.0), 0.0, &t->max_grade_pct);
    if (s == PT_OK) s = pt__jnum_opt(&o, "grade_speed_kmh", PT_IN_CO(0.0, 1000.0), 0.0, &t->grade_speed_kmh);
    if (s == PT_OK) s = pt__jnum_opt(&o, "accel_0_100_s", PT_IN_OC(0.0, 1000.0), 0.0, &t->accel_s);
    if (s == PT_OK) s = pt__jnum_opt(&o, "accel_from_kmh", PT_IN_CO(0.0, 1000.0), 0.0, &t->accel_from_kmh);
    if (s == PT_OK) s = pt__jnum_opt(&o, "accel_to_kmh", PT_IN_OC(0.0, 1000.0), 100.0, &t->accel_to_kmh);
    if (s == PT_OK) s = pt__jnum_opt(&o, "shift_time_s", PT_IN(0.0, 10.0), 0.0, &t->shift_time_s);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    if (s != PT_OK) return s;
    if (!(t->accel_to_kmh > t->accel_from_kmh))
        return pt__error(PT_E_RANGE, "%s: expected a number > accel_from_kmh (%s), got %s",
                        pt__json_path(path, at, "accel_to_kmh"), pt__fmt_double(a, t->accel_from_kmh),
                        pt__fmt_double(b, t->accel_to_kmh));
    if (t->has_grade_speed && !t->has_grade)
        return pt__error(PT_E_SCHEMA, "%s: only with max_grade_pct (the grade to hold at that speed)",
                        pt__json_path(path, at, "grade_speed_kmh"));
    return PT_OK;
}

