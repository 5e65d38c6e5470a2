/* Internal: what the analyses may know of a gearbox without its struct
 * (gearbox.h: the struct and its inline evaluators, for the gearbox's file
 * and the powertrain layer). Not API. */
#ifndef PT_COMPONENTS_GEARBOX_QUERY_H
#define PT_COMPONENTS_GEARBOX_QUERY_H

#define PT_GEARBOX_MAX_GEARS 32 /* most gears a gearbox may have */

#endif
