/* Internal: one line of key figures per component, for the descriptions of
 * pt_check_json (a component document, and one line per component of a
 * powertrain): rated power and speed in rpm and rad/s, peak torque, pack
 * energy and nominal voltage, mass, top gear ratio, so that a glance catches
 * a value in the wrong unit. Each is defined next to its component's
 * describe function; the text is cut at cap (always NUL-terminated). */
#ifndef PT_COMPONENTS_SUMMARY_H
#define PT_COMPONENTS_SUMMARY_H

#include <stddef.h>

#include <powertrain/battery.h>
#include <powertrain/engine.h>
#include <powertrain/gearbox.h>
#include <powertrain/motor.h>
#include <powertrain/vehicle.h>

void pt__engine_summary(char *line, size_t cap, const pt_engine *e);
void pt__motor_summary(char *line, size_t cap, const pt_motor *m);
void pt__battery_summary(char *line, size_t cap, const pt_battery *b);
void pt__gearbox_summary(char *line, size_t cap, const pt_gearbox *g);
void pt__vehicle_summary(char *line, size_t cap, const pt_vehicle *v);

#endif
