/* Internal: what the other layers may ask of an engine, without its struct
 * (engine.h, private to the engine's files and the powertrain layer): its
 * fuel and its rating. Not API. */
#ifndef PT_COMPONENTS_ENGINE_QUERY_H
#define PT_COMPONENTS_ENGINE_QUERY_H

#include <stdbool.h>

#include <powertrain/engine.h>

/* The fuel: lower heating value (J/g), density (g/l), name ("" or NULL if not given). */
double pt__engine_lhv_j_g(const pt_engine *e);
double pt__engine_density_g_l(const pt_engine *e);
const char *pt__engine_fuel_name(const pt_engine *e);
/* Rated power (W), displacement (m^3; 0: not given), and whether it is a
 * Willans-line engine (else a map). */
double pt__engine_rated_power_w_(const pt_engine *e);
double pt__engine_displacement_m3_(const pt_engine *e);
bool pt__engine_is_willans(const pt_engine *e);

/* Speeds (rad/s): stall (below it the engine stops), idle, maximum; the
 * rotating inertia (kg m^2, 0: not given); the largest full-load torque of
 * the speed axis's nodes (N m, >= 0). */
double pt__engine_stall_speed_(const pt_engine *e);
double pt__engine_idle_speed_(const pt_engine *e);
double pt__engine_max_speed_(const pt_engine *e);
double pt__engine_inertia_(const pt_engine *e);
double pt__engine_peak_torque_(const pt_engine *e);

/* The inline evaluators of engine.h, out of line for the analyses: the
 * full-load and drag (closed-throttle) torques at w (clamped to the speed
 * axis), the fuel rate (g/s) at (w, T) without checks, and the optimal
 * operating line's speed for a brake power pe. */
double pt__engine_full_load_(const pt_engine *e, double w);
double pt__engine_drag_(const pt_engine *e, double w);
double pt__engine_fuel_rate_(const pt_engine *e, double w, double T);
double pt__engine_line_speed_(const pt_engine *e, double pe);

#endif
