/* Internal: building a powertrain from a parsed JSON value, and the one
 * opener of "a file, a built-in name or an inline document" (open.c). */
#ifndef PT_POWERTRAIN_OPEN_H
#define PT_POWERTRAIN_OPEN_H

#include <powertrain/powertrain.h>

#include "core/json.h"

/* A powertrain from a JSON value: an object with the powertrain's keys, a
 * built-in name, or {"builtin": NAME, ...patch} (component.h); messages
 * carry `path`. */
pt_status pt__powertrain_from_item(pt_powertrain **out, const cJSON *item, const char *path);

/* The powertrain a spec-sheet object builds (spec_sheet.c). */
pt_status pt__spec_powertrain_from_item(pt_powertrain **out, const cJSON *item, const char *path);

/* As pt__powertrain_from_item, and a {"type": "spec_sheet"} object is built
 * through its spec sheet. */
pt_status pt__powertrain_or_spec_from_item(pt_powertrain **out, const cJSON *item, const char *path);

/* "dir/name" for a relative name and a directory (NULL or "": name as it
 * is); false if it does not fit. */
bool pt__path_join(char *buf, size_t cap, const char *dir, const char *name);

#endif
