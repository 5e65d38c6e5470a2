/* Internal: the built-in component data and cycles (generated table). */
#ifndef PT_COMPONENTS_BUILTIN_H
#define PT_COMPONENTS_BUILTIN_H

#include <stddef.h>

typedef struct pt_builtin_entry {
    const char *kind;    /* "engine", "motor", "battery", "cycle", ... */
    const char *name;    /* file stem, e.g. "engine_si41_geo_1l" */
    const char *summary; /* one line */
    const char *text;    /* the JSON or CSV text, NUL-terminated */
    size_t len;
} pt_builtin_entry;

extern const pt_builtin_entry pt__builtin_entries[];
extern const size_t pt__builtin_entry_count;

/* Entry of that kind and name, or NULL (kind NULL matches any kind). */
const pt_builtin_entry *pt__builtin_find(const char *kind, const char *name);

#endif
