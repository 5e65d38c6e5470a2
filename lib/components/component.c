/* Shared construction of components from JSON text, files, built-in names
 * and merge-patched built-ins (see component.h). */
#include "components/component.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/builtin.h"
#include "components/plausibility.h"
#include "core/error.h"
#include "core/warning.h"

pt_status pt__jtype(pt_jobj *o, const char *type)
{
    const cJSON *t = pt__jobj_take(o, "type");
    if (!t) return PT_OK;
    char path[PT_JSON_PATH_MAX];
    pt__json_path(path, o->path, "type");
    if (!cJSON_IsString(t))
        return pt__error(PT_E_SCHEMA, "%s: expected \"%s\", got %s", path, type, pt__json_kind(t));
    if (strcmp(t->valuestring, type) != 0)
        return pt__error(PT_E_SCHEMA, "%s: expected \"%s\", got \"%.40s\"", path, type, t->valuestring);
    return PT_OK;
}

/* Build from a parsed object (no builtin indirection). */
static pt_status build_object(void **out, const pt_component_kind *k, const cJSON *node, const char *path)
{
    pt_jobj o;
    pt_status s = pt__jobj_open(&o, node, path);
    if (s != PT_OK) return s;
    void *obj = NULL;
    s = k->build(&obj, &o);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    if (s != PT_OK) {
        if (obj) k->destroy(obj);
        return s;
    }
    pt__plausibility_check(k->kind, obj, node, path);
    *out = obj;
    return PT_OK;
}

/* RFC 7386 merge patch of `patch` onto a copy of `target` (patch keys win;
 * a null value removes the key). */
static cJSON *merge_patch(cJSON *target, const cJSON *patch)
{
    if (!cJSON_IsObject(patch)) {
        cJSON_Delete(target);
        return cJSON_Duplicate(patch, true);
    }
    if (!cJSON_IsObject(target)) {
        cJSON_Delete(target);
        target = cJSON_CreateObject();
        if (!target) return NULL;
    }
    for (const cJSON *p = patch->child; p; p = p->next) {
        if (cJSON_IsNull(p)) {
            cJSON_DeleteItemFromObjectCaseSensitive(target, p->string);
            continue;
        }
        cJSON *old = cJSON_DetachItemFromObjectCaseSensitive(target, p->string);
        cJSON *merged = merge_patch(old, p);
        if (!merged || !cJSON_AddItemToObject(target, p->string, merged)) {
            cJSON_Delete(merged);
            cJSON_Delete(target);
            return NULL;
        }
    }
    return target;
}

static pt_status parse_builtin(cJSON **out, const pt_component_kind *k, const char *name, const char *path)
{
    *out = NULL;
    const pt_builtin_entry *e = pt__builtin_find(k->kind, name);
    if (!e) {
        char list[600] = "";
        size_t used = 0;
        for (size_t i = 0; i < pt__builtin_entry_count && used < sizeof list - 80; ++i)
            if (strcmp(pt__builtin_entries[i].kind, k->kind) == 0)
                used += (size_t)snprintf(list + used, sizeof list - used, "%s\"%s\"", used ? ", " : "",
                                         pt__builtin_entries[i].name);
        return pt__error(PT_E_NOT_FOUND, "%s: no built-in %s named \"%.60s\" (available: %s)",
                        path[0] ? path : "(root)", k->kind, name, used ? list : "none");
    }
    pt_status s = pt__json_parse(out, e->text, e->len);
    if (s != PT_OK) return pt__error_prefix(PT_E_INTERNAL, e->name);
    return PT_OK;
}

pt_status pt__component_from_item(void **out, const pt_component_kind *k, const cJSON *item, const char *path)
{
    *out = NULL;
    if (cJSON_IsString(item)) {
        cJSON *doc;
        pt_status s = parse_builtin(&doc, k, item->valuestring, path);
        if (s != PT_OK) return s;
        s = build_object(out, k, doc, path);
        cJSON_Delete(doc);
        return s;
    }
    const cJSON *name = cJSON_IsObject(item) ? cJSON_GetObjectItemCaseSensitive(item, "builtin") : NULL;
    if (!name) return build_object(out, k, item, path);
    char bpath[PT_JSON_PATH_MAX];
    pt__json_path(bpath, path, "builtin");
    if (!cJSON_IsString(name))
        return pt__error(PT_E_SCHEMA, "%s: expected the name of a built-in %s, got %s", bpath, k->kind,
                        pt__json_kind(name));
    cJSON *doc;
    pt_status s = parse_builtin(&doc, k, name->valuestring, bpath);
    if (s != PT_OK) return s;
    cJSON *patch = cJSON_Duplicate(item, true);
    if (patch) cJSON_DeleteItemFromObjectCaseSensitive(patch, "builtin");
    cJSON *merged = patch ? merge_patch(doc, patch) : NULL;
    cJSON_Delete(patch);
    if (!merged) {
        if (!patch) cJSON_Delete(doc);
        return pt__error(PT_E_NOMEM, "%s: out of memory", path);
    }
    s = build_object(out, k, merged, path);
    cJSON_Delete(merged);
    return s;
}

pt_status pt__component_from_key(void **out, const pt_component_kind *k, pt_jobj *o, const char *key)
{
    char path[PT_JSON_PATH_MAX];
    *out = NULL;
    const cJSON *item = pt__jobj_take(o, key);
    pt__json_path(path, o->path, key);
    if (!item)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected a %s object or the name of a built-in %s)",
                        path, k->kind, k->kind);
    return pt__component_from_item(out, k, item, path);
}

pt_status pt__component_from_json(void **out, const pt_component_kind *k, const char *json, size_t len)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", k->kind);
    *out = NULL;
    pt__warning_enter();
    cJSON *doc;
    pt_status s = pt__json_parse(&doc, json, len);
    if (s != PT_OK) return pt__warning_leave(s);
    s = pt__component_from_item(out, k, doc, "");
    cJSON_Delete(doc);
    return pt__warning_leave(s);
}

pt_status pt__component_from_file(void **out, const pt_component_kind *k, const char *path)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", k->kind);
    *out = NULL;
    pt__warning_enter();
    char *text;
    size_t len;
    pt_status s = pt__file_read(&text, &len, path, PT_JSON_FILE_MAX);
    if (s != PT_OK) return pt__warning_leave(s);
    s = pt__component_from_json(out, k, text, len);
    free(text);
    return pt__warning_leave(s == PT_OK ? s : pt__error_prefix(s, path));
}

pt_status pt__component_builtin(void **out, const pt_component_kind *k, const char *name)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", k->kind);
    *out = NULL;
    if (!name) return pt__error(PT_E_INVALID_ARG, "%s: name is NULL", k->kind);
    pt__warning_enter();
    cJSON *doc;
    pt_status s = parse_builtin(&doc, k, name, "");
    if (s != PT_OK) return pt__warning_leave(s);
    s = build_object(out, k, doc, "");
    cJSON_Delete(doc);
    return pt__warning_leave(s);
}
