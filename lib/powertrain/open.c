/* The one opener of "a file, a built-in name or an inline document" for
 * powertrains and cycles (powertrain.h, cycle.h: pt_powertrain_open,
 * pt_cycle_open). The CLI, the Python bindings and sizing studies all use
 * it, so a name means the same thing everywhere:
 *   1. text starting with '{' (after blanks) is an inline JSON document;
 *   2. otherwise a file, if one exists at that path (relative paths under
 *      base_dir when it is given);
 *   3. otherwise a built-in entry of that name;
 *   4. otherwise an error: PT_E_IO naming the file when the text looks like
 *      a path (has '/' or a '.json'/'.csv' ending), else PT_E_NOT_FOUND
 *      listing the built-ins. */
#include <powertrain/cycle.h>
#include <powertrain/powertrain.h>

#include <ctype.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "core/error.h"
#include "core/json.h"
#include "core/warning.h"
#include "powertrain/open.h"

bool pt__path_join(char *buf, size_t cap, const char *dir, const char *name)
{
    int n = !dir || !dir[0] || name[0] == '/' ? snprintf(buf, cap, "%s", name) : snprintf(buf, cap, "%s/%s", dir, name);
    return n >= 0 && (size_t)n < cap;
}

pt_status pt__powertrain_or_spec_from_item(pt_powertrain **out, const cJSON *item, const char *path)
{
    const cJSON *type = cJSON_IsObject(item) ? cJSON_GetObjectItemCaseSensitive(item, "type") : NULL;
    if (cJSON_IsString(type) && strcmp(type->valuestring, "spec_sheet") == 0)
        return pt__spec_powertrain_from_item(out, item, path);
    return pt__powertrain_from_item(out, item, path);
}

static bool is_inline(const char *what)
{
    while (isspace((unsigned char)*what)) ++what;
    return *what == '{';
}

static bool is_file(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0 && S_ISREG(st.st_mode);
}

static bool ends_with(const char *s, const char *suffix)
{
    size_t n = strlen(s), m = strlen(suffix);
    return n >= m && strcmp(s + n - m, suffix) == 0;
}

static bool looks_like_path(const char *what)
{
    return strchr(what, '/') || ends_with(what, ".json") || ends_with(what, ".csv") || ends_with(what, ".CSV");
}

/* Where `what` is a file: its path (joined to base_dir) in buf; else false,
 * with buf holding the joined path for a message. */
static pt_status locate(char *buf, size_t cap, const char *what, const char *base_dir, bool *found)
{
    if (!pt__path_join(buf, cap, base_dir, what))
        return pt__error(PT_E_RANGE, "%.80s...: path longer than %zu bytes", what, cap - 1);
    *found = is_file(buf);
    return PT_OK;
}

static pt_status powertrain_file(pt_powertrain **out, const char *file)
{
    cJSON *doc;
    pt_status s = pt__json_parse_file(&doc, file);
    if (s != PT_OK) return s;
    s = pt__powertrain_or_spec_from_item(out, doc, "");
    cJSON_Delete(doc);
    return s == PT_OK ? s : pt__error_prefix(s, file);
}

static pt_status open_powertrain(pt_powertrain **out, const char *what, const char *base_dir)
{
    if (is_inline(what)) {
        cJSON *doc;
        pt_status s = pt__json_parse(&doc, what, strlen(what));
        if (s != PT_OK) return s;
        s = pt__powertrain_or_spec_from_item(out, doc, "");
        cJSON_Delete(doc);
        return s;
    }
    char file[4096];
    bool found;
    pt_status s = locate(file, sizeof file, what, base_dir, &found);
    if (s != PT_OK) return s;
    if (found || looks_like_path(what)) return powertrain_file(out, file); /* a missing file: "cannot open" names it */
    return pt_powertrain_new_builtin(out, what);
}

pt_status pt_powertrain_open(pt_powertrain **out, const char *what, const char *base_dir)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_open: out is NULL");
    *out = NULL;
    if (!what) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_open: what is NULL");
    pt__warning_enter();
    return pt__warning_leave(open_powertrain(out, what, base_dir));
}

pt_status pt_cycle_open(pt_cycle **out, const char *what, const char *base_dir)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_cycle_open: out is NULL");
    *out = NULL;
    if (!what) return pt__error(PT_E_INVALID_ARG, "pt_cycle_open: what is NULL");
    if (is_inline(what)) return pt_cycle_new_from_json(out, what, strlen(what));
    char file[4096];
    bool found;
    pt_status s = locate(file, sizeof file, what, base_dir, &found);
    if (s != PT_OK) return s;
    if (found || looks_like_path(what)) return pt_cycle_new_from_file(out, file); /* CSV by its extension */
    return pt_cycle_new_builtin(out, what);
}
