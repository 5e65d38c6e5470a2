/* Internal: the JSON plumbing every component constructor shares.
 *
 * A component kind supplies build(out, obj), which reads its keys from an
 * open pt_jobj (the caller runs pt__jobj_finish afterwards), and destroy().
 * These helpers turn text, files, built-in names and nested JSON values into
 * a built component, so no constructor repeats the parse/validate/cleanup
 * sequence. A JSON value naming a component may be:
 *   - an object with the component's keys ("type" optional, must match);
 *   - a string: the name of a built-in entry of that kind;
 *   - an object {"builtin": NAME, ...more keys}: the built-in entry with the
 *     given keys replacing its own (RFC 7386 merge patch), e.g. to scale it. */
#ifndef PT_COMPONENTS_COMPONENT_H
#define PT_COMPONENTS_COMPONENT_H

#include "core/error.h"
#include "core/json.h"

typedef struct pt_component_kind {
    const char *kind;                        /* "engine", "motor", ... */
    pt_status (*build)(void **out, pt_jobj *o);
    void (*destroy)(void *obj);
} pt_component_kind;

/* Validate the optional "type" key of o against `type`. */
pt_status pt__jtype(pt_jobj *o, const char *type);

pt_status pt__component_from_json(void **out, const pt_component_kind *k, const char *json, size_t len);
pt_status pt__component_from_file(void **out, const pt_component_kind *k, const char *path);
pt_status pt__component_from_item(void **out, const pt_component_kind *k, const cJSON *item, const char *path);
/* o[key] as a component (required). */
pt_status pt__component_from_key(void **out, const pt_component_kind *k, pt_jobj *o, const char *key);
/* Built-in entry `name` of kind k. */
pt_status pt__component_builtin(void **out, const pt_component_kind *k, const char *name);

/* The typed public constructors of a component: pt_T_new_from_json and
 * pt_T_new_from_file (PT_COMPONENT_JSON_CONSTRUCTORS), and pt_T_new_builtin
 * (PT_COMPONENT_BUILTIN_CONSTRUCTOR), all over the helpers above. */
#define PT_COMPONENT_JSON_CONSTRUCTORS(T, K)                                   \
    pt_status pt_##T##_new_from_json(pt_##T **out, const char *json, size_t len)  \
    {                                                                             \
        void *obj = NULL;                                                         \
        if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", (K).kind); \
        pt_status s_ = pt__component_from_json(&obj, &(K), json, len);          \
        *out = obj;                                                               \
        return s_;                                                                \
    }                                                                             \
    pt_status pt_##T##_new_from_file(pt_##T **out, const char *path)              \
    {                                                                             \
        void *obj = NULL;                                                         \
        if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", (K).kind); \
        pt_status s_ = pt__component_from_file(&obj, &(K), path);               \
        *out = obj;                                                               \
        return s_;                                                                \
    }

#define PT_COMPONENT_BUILTIN_CONSTRUCTOR(T, K)                                 \
    pt_status pt_##T##_new_builtin(pt_##T **out, const char *name)                \
    {                                                                             \
        void *obj = NULL;                                                         \
        if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", (K).kind); \
        pt_status s_ = pt__component_builtin(&obj, &(K), name);                 \
        *out = obj;                                                               \
        return s_;                                                                \
    }

#endif
