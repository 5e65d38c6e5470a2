/* Internal: the tracked part of the vehicle (vehicle_tracked.c) and the
 * point validation shared by both files. */
#ifndef PT_COMPONENTS_VEHICLE_TRACKED_H
#define PT_COMPONENTS_VEHICLE_TRACKED_H

#include "components/vehicle.h"

/* Read the tracked keys (road load, geometry, terrains) of a vehicle whose
 * common keys are read. */
pt_status pt__vehicle_read_tracked(pt_vehicle *v, pt_jobj *o);
/* Write them; false on allocation failure. */
bool pt__vehicle_write_tracked(cJSON *root, const pt_vehicle *v);
/* The terrain resistances of both tracks, 2 (R_c + R_b), N. */
static inline double pt__vehicle_terrain_const(const pt_vehicle *v, const pt_terrain *t)
{
    (void)v;
    return 2.0 * (t->r_c + t->r_b);
}
/* PT_E_RANGE with a message for a bad speed, acceleration or grade; idx is
 * "" or "[k]" (the array index in the message). */
pt_status pt__vehicle_check_point(const char *idx, double speed, double accel, double grade);

#endif
