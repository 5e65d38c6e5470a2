/* Internal: what the analyses may know of a gearbox without its struct
 * (gearbox.h: the struct and its inline evaluators, for the gearbox's file
 * and the powertrain layer). Not API. */
#ifndef PT_COMPONENTS_GEARBOX_QUERY_H
#define PT_COMPONENTS_GEARBOX_QUERY_H

#include <stdbool.h>

#include <powertrain/gearbox.h>

#define PT_GEARBOX_MAX_GEARS 32 /* most gears a gearbox may have */

/* The final drive ratio; gear index idx's ratio as given (without the
 * final drive); its efficiency input driving, final drive included. */
double pt__gearbox_final_drive_(const pt_gearbox *g);
double pt__gearbox_gear_ratio_(const pt_gearbox *g, int idx);
double pt__gearbox_eta_forward_(const pt_gearbox *g, int idx);
/* Gear index idx's total ratio (gear x final drive) and its efficiency
 * output driving (final drive included). */
double pt__gearbox_total_ratio_(const pt_gearbox *g, int idx);
double pt__gearbox_eta_reverse_(const pt_gearbox *g, int idx);
/* Has it a torque converter, a continuously variable ratio, a drag torque? */
bool pt__gearbox_has_converter_(const pt_gearbox *g);
bool pt__gearbox_is_cvt_(const pt_gearbox *g);
bool pt__gearbox_has_drag_(const pt_gearbox *g);

#endif
