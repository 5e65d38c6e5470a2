/* Internal: the describe function of the "study" document (pt_check_json). */
#ifndef PT_ANALYSIS_SIZING_INTERNAL_H
#define PT_ANALYSIS_SIZING_INTERNAL_H

#include <stddef.h>

#include <powertrain/status.h>

#include "core/json.h"

pt_status pt__sizing_describe(char *line, size_t cap, const cJSON *doc);

#endif
