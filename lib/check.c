/* Validate any JSON document by its "type" and describe it (top layer: it
 * knows every constructor). Each model provides a describe function
 * `pt_status f(char *line, size_t cap, const cJSON *doc)` that builds the
 * model from the parsed document, writes one line and frees the model. */
#include <powertrain/check.h>

#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "check_registry.h"
#include "components/builtin.h"
#include "core/error.h"
#include "core/json.h"
#include "core/warning.h"

/* a powertrain's description has one line per component */
#define PT_CHECK_LINE 2048

pt_status pt_check_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len)
{
    if (needed) *needed = 0;
    pt__warning_enter();
    cJSON *doc;
    pt_status s = pt__json_parse(&doc, json, len);
    if (s != PT_OK) return pt__warning_leave(s);
    const cJSON *type = cJSON_GetObjectItemCaseSensitive(doc, "type");
    /* {"builtin": NAME, ...patch} without "type": the built-in entry's kind */
    const cJSON *bname = cJSON_IsObject(doc) ? cJSON_GetObjectItemCaseSensitive(doc, "builtin") : NULL;
    const pt_builtin_entry *be = !type && cJSON_IsString(bname) ? pt__builtin_find(NULL, bname->valuestring) : NULL;
    cJSON *kind = be ? cJSON_CreateString(be->kind) : NULL;
    if (kind) type = kind;
    if (!cJSON_IsObject(doc)) {
        s = pt__error(PT_E_SCHEMA, "(root): expected an object, got %s", pt__json_kind(doc));
    } else if (!type) {
        s = pt__error(PT_E_SCHEMA, "/type: required key is missing (expected one of %s)", pt_check_types());
    } else if (!cJSON_IsString(type)) {
        s = pt__error(PT_E_SCHEMA, "/type: expected one of %s, got %s", pt_check_types(), pt__json_kind(type));
    } else {
        const pt_check_entry *e = NULL;
        for (size_t i = 0; i < pt__check_entry_count; ++i)
            if (strcmp(pt__check_entries[i].type, type->valuestring) == 0) e = &pt__check_entries[i];
        if (!e) {
            s = pt__error(PT_E_SCHEMA, "/type: expected one of %s, got \"%.40s\"", pt_check_types(),
                         type->valuestring);
        } else {
            char line[PT_CHECK_LINE];
            s = e->describe(line, sizeof line, doc);
            if (s == PT_OK) s = pt__copy_out(line, buf, cap, needed);
        }
    }
    cJSON_Delete(kind);
    cJSON_Delete(doc);
    return pt__warning_leave(s);
}

pt_status pt_check_file(char *buf, size_t cap, size_t *needed, const char *path)
{
    if (needed) *needed = 0;
    pt__warning_enter();
    char *text;
    size_t len;
    pt_status s = pt__file_read(&text, &len, path, PT_JSON_FILE_MAX);
    if (s != PT_OK) return pt__warning_leave(s);
    s = pt_check_json(buf, cap, needed, text, len);
    free(text);
    if (s != PT_OK && s != PT_E_BUFFER_TOO_SMALL) s = pt__error_prefix(s, path);
    return pt__warning_leave(s);
}

pt_status pt_check_json_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *json, size_t len)
{
    pt_status s = pt_check_json(buf, cap, needed, json, len);
    if (out_warnings) *out_warnings = pt_warning_count();
    return s;
}

pt_status pt_check_file_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *path)
{
    pt_status s = pt_check_file(buf, cap, needed, path);
    if (out_warnings) *out_warnings = pt_warning_count();
    return s;
}

/* The list is built once from the registry and only read afterwards. */
static char type_list[512];
static pthread_once_t type_list_once = PTHREAD_ONCE_INIT;

static void build_type_list(void)
{
    size_t used = 0;
    for (size_t i = 0; i < pt__check_entry_count && used + 40 < sizeof type_list; ++i)
        used += (size_t)snprintf(type_list + used, sizeof type_list - used, "%s\"%s\"", i ? ", " : "",
                                 pt__check_entries[i].type);
}

const char *pt_check_types(void)
{
    pthread_once(&type_list_once, build_type_list);
    return type_list;
}
