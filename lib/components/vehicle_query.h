/* Internal: what the analyses may ask of a vehicle without its struct
 * (vehicle.h: the struct and the same road-load forms inline, for the
 * powertrain layer's hot loops). Not API. Inputs are not validated: speed
 * >= 0 and finite, grade finite (the public functions check them). */
#ifndef PT_COMPONENTS_VEHICLE_QUERY_H
#define PT_COMPONENTS_VEHICLE_QUERY_H

#include <powertrain/vehicle.h>

/* Acceleration (m/s^2) of the vehicle at speed v on a grade under a
 * tractive force (N): (F - F_road(v, 0, grade)) / m_eq (paper 002 eq. 2). */
double pt__vehicle_accel_(const pt_vehicle *v, double force, double speed, double grade);

/* The road-load terms of vehicle.h (straight running, terrain 0), N:
 * weight m g; rolling (roll_a + roll_b v + roll_c v^2) cos(alpha) +
 * roll_const; the part of it that does not scale with cos(alpha)
 * (roll_const, 2 (R_c + R_b) of a tracked vehicle); aerodynamic aero_k v^2;
 * the total demand F_roll + F_aero + W sin(alpha) + m_eq a; and the level-road
 * load at constant speed F_roll(cos 0) + F_aero. */
double pt__vehicle_weight_n(const pt_vehicle *v);
double pt__vehicle_rolling_n(const pt_vehicle *v, double speed, double cos_a);
double pt__vehicle_rolling_const_n(const pt_vehicle *v);
double pt__vehicle_aero_n(const pt_vehicle *v, double speed);
double pt__vehicle_road_force_n(const pt_vehicle *v, double speed, double accel, double grade);
double pt__vehicle_level_road_n(const pt_vehicle *v, double speed);

/* The mass (kg) and the mass in the inertia force m_eq a (kg: the mass with
 * the rotating-mass factor or the wheel and driveline inertias). */
double pt__vehicle_mass_kg_(const pt_vehicle *v);
double pt__vehicle_equivalent_mass_kg_(const pt_vehicle *v);

/* Adhesion-limited tractive force (>= 0). */
double pt__vehicle_max_force_(const pt_vehicle *v, double speed, double grade);

#endif
