/* Internal: the document types pt_check_json() dispatches on. */
#ifndef PT_CHECK_REGISTRY_H
#define PT_CHECK_REGISTRY_H

#include <stddef.h>

#include "core/json.h"

typedef pt_status (*pt_describe_fn)(char *line, size_t cap, const cJSON *doc);

typedef struct pt_check_entry {
    const char *type;
    pt_describe_fn describe;
} pt_check_entry;

extern const pt_check_entry pt__check_entries[];
extern const size_t pt__check_entry_count;

#endif
