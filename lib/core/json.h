/* Internal: strict JSON reading and writing over cJSON. Not API; cJSON types
 * never appear in a public header.
 *
 * Reading: open an object with pt__jobj_open(), read each key with a typed
 * getter (which records the key as known and validates type and range), then
 * pt__jobj_finish() rejects unknown and duplicate keys. Every message starts
 * with the JSON pointer of the offending value, e.g.
 *   /gearbox/ratios/2: expected a number > 0, got -1.5
 * Documentation keys are always allowed and ignored: "description", "source",
 * "notes", "comment", and any key ending in "_note", "_notes" or "_layout".
 *
 * Writing: build a cJSON tree with the pt_jw_* helpers (numbers are written
 * as the shortest text that reads back exactly), then pt__json_emit(). */
#ifndef PT_CORE_JSON_H
#define PT_CORE_JSON_H

#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include <cjson/cJSON.h>
#include <powertrain/status.h>

#define PT_JSON_PATH_MAX 256
#define PT_JSON_MAX_KEYS 64
#define PT_JSON_FILE_MAX ((size_t)64 << 20) /* 64 MiB */
#define PT_JSON_ARRAY_MAX ((size_t)1 << 22) /* 4 Mi numbers in one array */
#define PT_JSON_DEPTH_MAX 1000              /* nesting levels (cJSON's CJSON_NESTING_LIMIT) */
#define PT_JSON_VALUES_MAX ((size_t)1 << 22) /* values (numbers, strings, objects, ...) in one document */

typedef struct pt_jobj {
    const cJSON *node;
    char path[PT_JSON_PATH_MAX];
    const char *known[PT_JSON_MAX_KEYS];
    size_t nknown;
} pt_jobj;

/* An interval for numbers; open ends exclude the bound. */
typedef struct pt_range {
    double lo, hi;
    bool lo_open, hi_open;
} pt_range;

#define PT_ANY ((pt_range){-HUGE_VAL, HUGE_VAL, false, false})
#define PT_GT(a) ((pt_range){(a), HUGE_VAL, true, false})
#define PT_GE(a) ((pt_range){(a), HUGE_VAL, false, false})
#define PT_LT(b) ((pt_range){-HUGE_VAL, (b), false, true})
#define PT_LE(b) ((pt_range){-HUGE_VAL, (b), false, false})
#define PT_IN(a, b) ((pt_range){(a), (b), false, false})    /* [a, b] */
#define PT_IN_OC(a, b) ((pt_range){(a), (b), true, false})  /* (a, b] */
#define PT_IN_CO(a, b) ((pt_range){(a), (b), false, true})  /* [a, b) */
#define PT_IN_OO(a, b) ((pt_range){(a), (b), true, true})   /* (a, b) */

bool pt__range_contains(pt_range r, double x);
/* "a number > 0", "a number in [0, 1]", ... into buf (64 bytes) */
const char *pt__range_text(char buf[64], pt_range r);

/* ---- documents ---------------------------------------------------------- */

/* Parse text of len bytes (need not be NUL-terminated). PT_E_PARSE names the
 * line and column. *out is NULL on failure; free with cJSON_Delete. */
pt_status pt__json_parse(cJSON **out, const char *text, size_t len);
/* Read a whole file (at most PT_JSON_FILE_MAX bytes) into a NUL-terminated
 * malloc'd buffer. */
pt_status pt__file_read(char **out_text, size_t *out_len, const char *path, size_t max_bytes);
pt_status pt__json_parse_file(cJSON **out, const char *path);

/* ---- objects ------------------------------------------------------------ */

/* Start reading node as an object at JSON pointer `path` ("" for the root). */
pt_status pt__jobj_open(pt_jobj *o, const cJSON *node, const char *path);
/* Open o[key] as an object. A missing optional key sets *present = false and
 * returns PT_OK; present may be NULL for a required key. */
pt_status pt__jobj_child(pt_jobj *child, pt_jobj *o, const char *key, bool required, bool *present);
/* o[key] or NULL, without marking it known / with marking it known. */
const cJSON *pt__jobj_peek(const pt_jobj *o, const char *key);
const cJSON *pt__jobj_take(pt_jobj *o, const char *key);
/* Reject unknown keys (suggesting the nearest known one) and duplicates. */
pt_status pt__jobj_finish(const pt_jobj *o);
/* Path of o[key] into buf (PT_JSON_PATH_MAX), with JSON pointer escaping. */
const char *pt__json_path(char *buf, const char *parent, const char *key);
/* Path of element i of an array at `parent`. */
const char *pt__json_path_index(char *buf, const char *parent, size_t i);
/* "a string", "an array", "true", ... for messages. */
const char *pt__json_kind(const cJSON *item);

/* ---- typed getters (required; *_opt take a default) --------------------- */

pt_status pt__jnum(pt_jobj *o, const char *key, pt_range r, double *out);
pt_status pt__jnum_opt(pt_jobj *o, const char *key, pt_range r, double dflt, double *out);
pt_status pt__jint(pt_jobj *o, const char *key, int32_t lo, int32_t hi, int32_t *out);
pt_status pt__jint_opt(pt_jobj *o, const char *key, int32_t lo, int32_t hi, int32_t dflt, int32_t *out);
pt_status pt__jbool_opt(pt_jobj *o, const char *key, bool dflt, bool *out);
/* Strings are borrowed from the cJSON tree. */
pt_status pt__jstr(pt_jobj *o, const char *key, const char **out);
pt_status pt__jstr_opt(pt_jobj *o, const char *key, const char *dflt, const char **out);
/* One of names[0..n-1]; *out is the index. */
pt_status pt__jenum(pt_jobj *o, const char *key, const char *const *names, int n, int *out);
pt_status pt__jenum_opt(pt_jobj *o, const char *key, const char *const *names, int n, int dflt, int *out);

/* Validate a number item at `path` (used by the getters and by callers that
 * walk arrays themselves). */
pt_status pt__jitem_num(const cJSON *item, const char *path, pt_range r, double *out);

/* Arrays of numbers, malloc'd into *out (caller frees). min_n <= n <= max_n;
 * max_n 0 means PT_JSON_ARRAY_MAX. */
pt_status pt__jarr(pt_jobj *o, const char *key, pt_range r, size_t min_n, size_t max_n,
                  double **out, size_t *n);
pt_status pt__jarr_item(const cJSON *item, const char *path, pt_range r, size_t min_n,
                       size_t max_n, double **out, size_t *n);
/* A strictly increasing axis of at least 2 finite numbers in r. */
pt_status pt__jaxis(pt_jobj *o, const char *key, pt_range r, double **out, size_t *n);
/* rows x cols numbers as an array of `rows` arrays of `cols` numbers, stored
 * row-major. rows_axis/cols_axis name the axes in the size messages. */
pt_status pt__jmatrix(pt_jobj *o, const char *key, size_t rows, const char *rows_axis, size_t cols,
                     const char *cols_axis, pt_range r, double **out);
/* An array of exactly n numbers (one per `axis` point). */
pt_status pt__jvec(pt_jobj *o, const char *key, size_t n, const char *axis, pt_range r, double **out);

/* ---- writing ------------------------------------------------------------ */

/* Each returns false on allocation failure (the tree is still valid). */
bool pt__jw_num(cJSON *obj, const char *key, double x);
bool pt__jw_int(cJSON *obj, const char *key, int64_t x);
bool pt__jw_str(cJSON *obj, const char *key, const char *s);
bool pt__jw_bool(cJSON *obj, const char *key, bool b);
bool pt__jw_arr(cJSON *obj, const char *key, const double *v, size_t n);
bool pt__jw_matrix(cJSON *obj, const char *key, const double *z, size_t rows, size_t cols);
/* A number node (for arrays built by hand). */
cJSON *pt__jw_number_node(double x);
/* cJSON_Print/_PrintUnformatted with every number written as the shortest
 * text that reads back exactly (cJSON 1.7's own printer keeps 15 digits when
 * they are within an epsilon, so a value could come back 1 ulp off); root
 * is not changed. NULL when out of memory; cJSON_free the text. */
char *pt__json_print(const cJSON *root, bool pretty);
/* Print root (pretty, 2-space indent via cJSON) into buf; frees root.
 * `ok` false (an earlier allocation failed) gives PT_E_NOMEM. */
pt_status pt__json_emit(cJSON *root, bool ok, char *buf, size_t cap, size_t *needed);

/* Copy a NUL-terminated string into a caller buffer: PT_E_BUFFER_TOO_SMALL
 * with *needed = strlen+1 when cap is too small (buf may be NULL if cap 0). */
pt_status pt__copy_out(const char *s, char *buf, size_t cap, size_t *needed);

#endif
