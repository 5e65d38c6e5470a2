/* Internal: plausibility checks of built components (warnings, never
 * refusals; see core/warning.h). After a component is built from a JSON
 * object, pt__plausibility_check() runs the check of its kind, which appends
 * to the thread's warnings, naming the JSON pointer (path + key) and the
 * likely cause. Thresholds and their reasons: docs/json.md, "Plausibility
 * warnings". Each check is at the end of its component's file. */
#ifndef PT_COMPONENTS_PLAUSIBILITY_H
#define PT_COMPONENTS_PLAUSIBILITY_H

#include "core/json.h"

/* obj: the built component; node: the JSON object it was built from (to
 * name the key actually given where two spellings exist); path: its JSON
 * pointer ("" for the root). */
typedef void (*pt_plausibility_fn)(const void *obj, const cJSON *node, const char *path);

/* Run the check registered for kind (a pt_component_kind's name), if any. */
void pt__plausibility_check(const char *kind, const void *obj, const cJSON *node, const char *path);

void pt__engine_plausibility(const void *obj, const cJSON *node, const char *path);
void pt__motor_plausibility(const void *obj, const cJSON *node, const char *path);
void pt__battery_plausibility(const void *obj, const cJSON *node, const char *path);
void pt__vehicle_plausibility(const void *obj, const cJSON *node, const char *path);
void pt__gearbox_plausibility(const void *obj, const cJSON *node, const char *path);

#endif
