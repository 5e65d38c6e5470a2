/* Built-in component data and cycles, looked up by name. */
#include "components/builtin.h"

#include <powertrain/builtin.h>
#include <stdio.h>
#include <string.h>

#include "core/error.h"
#include "core/json.h"

const pt_builtin_entry *pt__builtin_find(const char *kind, const char *name)
{
    if (!name) return NULL;
    for (size_t i = 0; i < pt__builtin_entry_count; ++i) {
        const pt_builtin_entry *e = &pt__builtin_entries[i];
        if ((!kind || strcmp(kind, e->kind) == 0) && strcmp(name, e->name) == 0) return e;
    }
    return NULL;
}

size_t pt_builtin_count(void) { return pt__builtin_entry_count; }

pt_status pt_builtin_info(const char **out_kind, const char **out_name, const char **out_summary, size_t index)
{
    if (index >= pt__builtin_entry_count)
        return pt__error(PT_E_NOT_FOUND, "built-in index %zu out of range (there are %zu)", index,
                        pt__builtin_entry_count);
    const pt_builtin_entry *e = &pt__builtin_entries[index];
    if (out_kind) *out_kind = e->kind;
    if (out_name) *out_name = e->name;
    if (out_summary) *out_summary = e->summary;
    return PT_OK;
}

pt_status pt_builtin_text(char *buf, size_t cap, size_t *needed, const char *kind, const char *name)
{
    if (needed) *needed = 0;
    if (!name) return pt__error(PT_E_INVALID_ARG, "pt_builtin_text: name is NULL");
    const pt_builtin_entry *e = pt__builtin_find(kind, name);
    if (!e) {
        char list[600] = "";
        size_t used = 0;
        for (size_t i = 0; i < pt__builtin_entry_count && used < sizeof list - 80; ++i)
            if (!kind || strcmp(kind, pt__builtin_entries[i].kind) == 0)
                used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", used ? ", " : "",
                                         pt__builtin_entries[i].name);
        return pt__error(PT_E_NOT_FOUND, "no built-in %s named \"%.60s\" (available: %s)", kind ? kind : "entry",
                        name, used ? list : "none");
    }
    return pt__copy_out(e->text, buf, cap, needed);
}
