/* Internal: what the other layers may ask of an engine, without its struct
 * (engine.h, private to the engine's files and the powertrain layer): its
 * fuel and its rating. Not API. */
#ifndef PT_COMPONENTS_ENGINE_QUERY_H
#define PT_COMPONENTS_ENGINE_QUERY_H

#include <stdbool.h>

#include <powertrain/engine.h>

/* The fuel: lower heating value (J/g), density (g/l), name ("" or NULL if not given). */
double pt_engine_lhv_j_g(const pt_engine *e);
double pt_engine_density_g_l(const pt_engine *e);
const char *pt_engine_fuel_name(const pt_engine *e);
/* Rated power (W), displacement (m^3; 0: not given), and whether it is a
 * Willans-line engine (else a map). */
double pt_engine_rated_power_w_(const pt_engine *e);
double pt_engine_displacement_m3_(const pt_engine *e);
bool pt_engine_is_willans(const pt_engine *e);

#endif
