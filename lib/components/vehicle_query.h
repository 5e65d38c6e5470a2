/* Internal: what the analyses may ask of a vehicle without its struct
 * (vehicle.h: the road-load evaluators inline, for the powertrain layer and
 * the performance analyses' scans). Not API. */
#ifndef PT_COMPONENTS_VEHICLE_QUERY_H
#define PT_COMPONENTS_VEHICLE_QUERY_H

#include <powertrain/vehicle.h>

/* Acceleration (m/s^2) of the vehicle at speed v on a grade under a
 * tractive force (N): (F - F_road(v, 0, grade)) / m_eq (paper 002 eq. 2). */
double pt_vehicle_accel_(const pt_vehicle *v, double force, double speed, double grade);

#endif
