/* Internal: the JSON plumbing every component constructor shares.
 *
 * A component kind supplies build(out, obj), which reads its keys from an
 * open pt_jobj (the caller runs pt_jobj_finish afterwards), and destroy().
 * These helpers turn text, files, built-in names and nested JSON values into
 * a built component, so no constructor repeats the parse/validate/cleanup
 * sequence. A JSON value naming a component may be:
 *   - an object with the component's keys ("type" optional, must match);
 *   - a string: the name of a built-in entry of that kind;
 *   - an object {"builtin": NAME, ...more keys}: the built-in entry with the
 *     given keys replacing its own (RFC 7386 merge patch), e.g. to scale it. */
#ifndef PT_COMPONENTS_COMPONENT_H
#define PT_COMPONENTS_COMPONENT_H

#include "core/json.h"

typedef struct pt_component_kind {
    const char *kind;                        /* "engine", "motor", ... */
    pt_status (*build)(void **out, pt_jobj *o);
    void (*destroy)(void *obj);
} pt_component_kind;

/* Validate the optional "type" key of o against `type`. */
pt_status pt_jtype(pt_jobj *o, const char *type);

pt_status pt_component_from_json(void **out, const pt_component_kind *k, const char *json, size_t len);
pt_status pt_component_from_file(void **out, const pt_component_kind *k, const char *path);
pt_status pt_component_from_item(void **out, const pt_component_kind *k, const cJSON *item, const char *path);
/* o[key] as a component (required). */
pt_status pt_component_from_key(void **out, const pt_component_kind *k, pt_jobj *o, const char *key);
/* Built-in entry `name` of kind k. */
pt_status pt_component_builtin(void **out, const pt_component_kind *k, const char *name);

#endif
