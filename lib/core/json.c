/* Strict JSON reading and writing over cJSON (see json.h). */
#include "json.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "error.h"

/* ---- ranges ------------------------------------------------------------- */

bool pt__range_contains(pt_range r, double x)
{
    if (!isfinite(x)) return false;
    if (r.lo_open ? !(x > r.lo) : !(x >= r.lo)) return false;
    if (r.hi_open ? !(x < r.hi) : !(x <= r.hi)) return false;
    return true;
}

const char *pt__range_text(char buf[64], pt_range r)
{
    char a[32], b[32];
    bool has_lo = isfinite(r.lo), has_hi = isfinite(r.hi);
    if (has_lo && has_hi)
        snprintf(buf, 64, "a number in %c%s, %s%c", r.lo_open ? '(' : '[', pt__fmt_double(a, r.lo),
                 pt__fmt_double(b, r.hi), r.hi_open ? ')' : ']');
    else if (has_lo)
        snprintf(buf, 64, "a number %s %s", r.lo_open ? ">" : ">=", pt__fmt_double(a, r.lo));
    else if (has_hi)
        snprintf(buf, 64, "a number %s %s", r.hi_open ? "<" : "<=", pt__fmt_double(b, r.hi));
    else
        snprintf(buf, 64, "a finite number");
    return buf;
}

/* ---- paths and kinds ---------------------------------------------------- */

const char *pt__json_path(char *buf, const char *parent, const char *key)
{
    size_t n = strlen(parent);
    if (n >= PT_JSON_PATH_MAX - 1) n = PT_JSON_PATH_MAX - 2;
    memcpy(buf, parent, n);
    buf[n++] = '/';
    for (const char *k = key; *k && n < PT_JSON_PATH_MAX - 3; ++k) {
        if (*k == '~') { buf[n++] = '~'; buf[n++] = '0'; }
        else if (*k == '/') { buf[n++] = '~'; buf[n++] = '1'; }
        else buf[n++] = *k;
    }
    buf[n] = '\0';
    return buf;
}

const char *pt__json_path_index(char *buf, const char *parent, size_t i)
{
    char idx[24];
    snprintf(idx, sizeof idx, "%zu", i);
    return pt__json_path(buf, parent, idx);
}

static const char *shown(const char *path) { return path[0] ? path : "(root)"; }

const char *pt__json_kind(const cJSON *item)
{
    if (!item) return "nothing";
    if (cJSON_IsTrue(item)) return "true";
    if (cJSON_IsFalse(item)) return "false";
    if (cJSON_IsNull(item)) return "null";
    if (cJSON_IsNumber(item)) return "a number";
    if (cJSON_IsString(item)) return "a string";
    if (cJSON_IsArray(item)) return "an array";
    if (cJSON_IsObject(item)) return "an object";
    return "an invalid value";
}

/* ---- parsing ------------------------------------------------------------ */

static pthread_mutex_t parse_lock = PTHREAD_MUTEX_INITIALIZER;

/* Offset of the first byte that is not part of well-formed UTF-8 (RFC 3629:
 * no overlong forms, no surrogates, at most U+10FFFF), or len if none. */
static size_t utf8_invalid_at(const unsigned char *t, size_t len)
{
    size_t i = 0;
    while (i < len) {
        unsigned char c = t[i];
        size_t n;
        unsigned lo = 0x80, hi = 0xBF;
        if (c < 0x80) { ++i; continue; }
        if (c >= 0xC2 && c <= 0xDF) n = 1;
        else if (c == 0xE0) { n = 2; lo = 0xA0; }
        else if (c >= 0xE1 && c <= 0xEC) n = 2;
        else if (c == 0xED) { n = 2; hi = 0x9F; }
        else if (c >= 0xEE && c <= 0xEF) n = 2;
        else if (c == 0xF0) { n = 3; lo = 0x90; }
        else if (c >= 0xF1 && c <= 0xF3) n = 3;
        else if (c == 0xF4) { n = 3; hi = 0x8F; }
        else return i;
        if (i + n >= len) return i; /* truncated sequence */
        if (t[i + 1] < lo || t[i + 1] > hi) return i;
        for (size_t k = 2; k <= n; ++k)
            if (t[i + k] < 0x80 || t[i + k] > 0xBF) return i;
        i += n + 1;
    }
    return len;
}

/* Brackets outside strings: returns the offset of the first bracket that
 * opens level PT_JSON_DEPTH_MAX + 1, or len; *open is the depth at the end,
 * *in_str whether the text ends inside a string. */
static size_t scan_brackets(const char *text, size_t len, long *open, bool *in_str, size_t *values)
{
    long depth = 0;
    bool in_string = false, escaped = false;
    /* values: the root, one after each comma, the first of each non-empty
     * array or object (exact for a valid document) */
    size_t deep = len, nv = 1;
    bool opened = false;
    for (size_t i = 0; i < len; ++i) {
        char c = text[i];
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
            continue;
        }
        if (opened && c != ' ' && c != '\t' && c != '\n' && c != '\r') {
            nv += c != '}' && c != ']';
            opened = false;
        }
        if (c == '"') in_string = true;
        else if (c == '{' || c == '[') {
            opened = true;
            if (++depth > PT_JSON_DEPTH_MAX && deep == len) deep = i;
        } else if (c == '}' || c == ']') --depth;
        else if (c == ',') ++nv;
    }
    *open = depth;
    *in_str = in_string;
    if (values) *values = nv;
    return deep;
}

/* true if text ends inside a string or with an unclosed array/object: cJSON
 * reports such errors at the last byte, where "unexpected end" says more. */
static bool is_truncated(const char *text, size_t len)
{
    long depth;
    bool in_string;
    scan_brackets(text, len, &depth, &in_string, NULL);
    return in_string || depth > 0;
}

/* Line and column (1-based) of text + at. */
static void line_col(const char *text, const char *at, size_t *line, size_t *col)
{
    *line = 1;
    *col = 1;
    for (const char *p = text; p < at; ++p) {
        if (*p == '\n') { ++*line; *col = 1; }
        else ++*col;
    }
}

pt_status pt__json_parse(cJSON **out, const char *text, size_t len)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "JSON: out is NULL");
    *out = NULL;
    if (!text) return pt__error(PT_E_INVALID_ARG, "JSON: text is NULL");
    if (len > PT_JSON_FILE_MAX)
        return pt__error(PT_E_LIMIT, "JSON: document of %zu bytes exceeds the limit of %zu bytes", len,
                        PT_JSON_FILE_MAX);
    if (memchr(text, '\0', len))
        return pt__error(PT_E_PARSE, "JSON: document contains a NUL byte at offset %zu",
                        (size_t)((const char *)memchr(text, '\0', len) - text));
    size_t bad = utf8_invalid_at((const unsigned char *)text, len);
    if (bad < len) return pt__error(PT_E_PARSE, "JSON: invalid UTF-8 at byte offset %zu", bad);
    /* Skip a UTF-8 byte-order mark. */
    if (len >= 3 && (unsigned char)text[0] == 0xEF && (unsigned char)text[1] == 0xBB &&
        (unsigned char)text[2] == 0xBF) {
        text += 3;
        len -= 3;
    }
    /* the parsed tree costs about 80 bytes a value: bound their number first */
    long open;
    bool in_str;
    size_t values, deep = scan_brackets(text, len, &open, &in_str, &values);
    if (values > PT_JSON_VALUES_MAX)
        return pt__error(PT_E_LIMIT, "JSON: document of %zu values, more than the limit of %zu", values,
                        PT_JSON_VALUES_MAX);
    const char *end = NULL;
    /* cJSON writes a process-wide error record on every parse; serialise
     * parses so that concurrent constructors do not race on it. */
    pthread_mutex_lock(&parse_lock);
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, false);
    pthread_mutex_unlock(&parse_lock);
    if (root) {
        /* only white space may follow the value */
        const char *p = end;
        while (p < text + len && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
        if (p < text + len) {
            end = p;
            cJSON_Delete(root);
            root = NULL;
        }
    }
    if (!root && deep < len) {
        size_t line, col;
        line_col(text, text + deep, &line, &col);
        return pt__error(PT_E_LIMIT, "JSON: nesting deeper than %d levels at line %zu, column %zu (the limit)",
                        PT_JSON_DEPTH_MAX, line, col);
    }
    if (!root) {
        const char *at = end;
        if (!at || at < text || at > text + len) at = text + len;
        if (at == text + len - 1 && is_truncated(text, len)) at = text + len;
        const char *rest = at;
        while (rest < text + len && (*rest == ' ' || *rest == '\t' || *rest == '\n' || *rest == '\r')) ++rest;
        if (rest == text + len) at = rest; /* nothing but white space left: the input ended */
        size_t line, col;
        line_col(text, at, &line, &col);
        char near[24] = "";
        size_t k = 0;
        for (const char *p = at; p < text + len && k < 16 && *p != '\n'; ++p)
            near[k++] = (*p >= 0x20 && *p < 0x7f) ? *p : '?';
        near[k] = '\0';
        if (at >= text + len)
            return pt__error(PT_E_PARSE, "JSON syntax error at line %zu, column %zu: unexpected end of input", line, col);
        return pt__error(PT_E_PARSE, "JSON syntax error at line %zu, column %zu near '%s'", line, col, near);
    }
    *out = root;
    return PT_OK;
}

pt_status pt__file_read(char **out_text, size_t *out_len, const char *path, size_t max_bytes)
{
    *out_text = NULL;
    *out_len = 0;
    if (!path) return pt__error(PT_E_INVALID_ARG, "path is NULL");
    FILE *f = fopen(path, "rb");
    if (!f) return pt__error(PT_E_IO, "%s: cannot open: %s", path, strerror(errno));
    size_t cap = 4096, len = 0;
    char *buf = malloc(cap + 1);
    pt_status s = buf ? PT_OK : pt__error(PT_E_NOMEM, "%s: out of memory", path);
    while (s == PT_OK) {
        if (len == cap) {
            if (cap >= max_bytes + 1) {
                s = pt__error(PT_E_LIMIT, "%s: file exceeds the limit of %zu bytes", path, max_bytes);
                break;
            }
            size_t ncap = cap * 2 > max_bytes + 1 ? max_bytes + 1 : cap * 2;
            char *nb = realloc(buf, ncap + 1);
            if (!nb) { s = pt__error(PT_E_NOMEM, "%s: out of memory", path); break; }
            buf = nb;
            cap = ncap;
        }
        size_t got = fread(buf + len, 1, cap - len, f);
        len += got;
        if (got == 0) {
            if (ferror(f)) s = pt__error(PT_E_IO, "%s: read error", path);
            break;
        }
    }
    fclose(f);
    if (s == PT_OK && len > max_bytes)
        s = pt__error(PT_E_LIMIT, "%s: file exceeds the limit of %zu bytes", path, max_bytes);
    if (s != PT_OK) {
        free(buf);
        return s;
    }
    buf[len] = '\0';
    *out_text = buf;
    *out_len = len;
    return PT_OK;
}

pt_status pt__json_parse_file(cJSON **out, const char *path)
{
    *out = NULL;
    char *text;
    size_t len;
    pt_status s = pt__file_read(&text, &len, path, PT_JSON_FILE_MAX);
    if (s != PT_OK) return s;
    s = pt__json_parse(out, text, len);
    free(text);
    if (s != PT_OK) return pt__error_prefix(s, path);
    return PT_OK;
}

/* ---- objects ------------------------------------------------------------ */

pt_status pt__jobj_open(pt_jobj *o, const cJSON *node, const char *path)
{
    o->node = NULL;
    o->nknown = 0;
    snprintf(o->path, sizeof o->path, "%s", path ? path : "");
    if (!cJSON_IsObject(node))
        return pt__error(PT_E_SCHEMA, "%s: expected an object, got %s", shown(o->path), pt__json_kind(node));
    o->node = node;
    return PT_OK;
}

static void mark_known(pt_jobj *o, const char *key)
{
    for (size_t i = 0; i < o->nknown; ++i)
        if (strcmp(o->known[i], key) == 0) return;
    if (o->nknown < PT_JSON_MAX_KEYS) o->known[o->nknown++] = key;
}

const cJSON *pt__jobj_peek(const pt_jobj *o, const char *key)
{
    return cJSON_GetObjectItemCaseSensitive(o->node, key);
}

const cJSON *pt__jobj_take(pt_jobj *o, const char *key)
{
    mark_known(o, key);
    return pt__jobj_peek(o, key);
}

pt_status pt__jobj_child(pt_jobj *child, pt_jobj *o, const char *key, bool required, bool *present)
{
    char path[PT_JSON_PATH_MAX];
    const cJSON *item = pt__jobj_take(o, key);
    if (present) *present = item != NULL;
    pt__json_path(path, o->path, key);
    if (!item) {
        child->node = NULL;
        child->nknown = 0;
        snprintf(child->path, sizeof child->path, "%s", path);
        if (required) return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected an object)", path);
        return PT_OK;
    }
    return pt__jobj_open(child, item, path);
}

static bool is_doc_key(const char *k)
{
    static const char *const exact[] = {"description", "source", "notes", "comment", "$comment"};
    static const char *const suffix[] = {"_note", "_notes", "_layout"};
    for (size_t i = 0; i < sizeof exact / sizeof *exact; ++i)
        if (strcmp(k, exact[i]) == 0) return true;
    size_t n = strlen(k);
    for (size_t i = 0; i < sizeof suffix / sizeof *suffix; ++i) {
        size_t m = strlen(suffix[i]);
        if (n > m && strcmp(k + n - m, suffix[i]) == 0) return true;
    }
    return false;
}

/* Levenshtein distance, capped for long keys. */
static size_t edit_distance(const char *a, const char *b)
{
    size_t la = strlen(a), lb = strlen(b);
    if (la > 63 || lb > 63) return 99;
    size_t row[64];
    for (size_t j = 0; j <= lb; ++j) row[j] = j;
    for (size_t i = 1; i <= la; ++i) {
        size_t diag = row[0];
        row[0] = i;
        for (size_t j = 1; j <= lb; ++j) {
            size_t up = row[j];
            size_t best = diag + (a[i - 1] != b[j - 1]);
            if (up + 1 < best) best = up + 1;
            if (row[j - 1] + 1 < best) best = row[j - 1] + 1;
            row[j] = best;
            diag = up;
        }
    }
    return row[lb];
}

typedef struct key_at {
    const char *k;
    size_t i;
} key_at;

static int key_cmp(const void *a, const void *b)
{
    const key_at *x = a, *y = b;
    int c = strcmp(x->k, y->k);
    return c ? c : (x->i > y->i) - (x->i < y->i);
}

/* Position of the first member that repeats an earlier key (SIZE_MAX:
 * none), by sorting: O(n log n) however many documentation keys. */
static pt_status first_duplicate(size_t *out, const cJSON *node)
{
    size_t n = 0;
    *out = SIZE_MAX;
    for (const cJSON *c = node->child; c; c = c->next) ++n;
    if (n < 2) return PT_OK;
    key_at *a = malloc(n * sizeof *a);
    if (!a) return pt__error(PT_E_NOMEM, "JSON: out of memory");
    n = 0;
    for (const cJSON *c = node->child; c; c = c->next, ++n) a[n] = (key_at){c->string ? c->string : "", n};
    qsort(a, n, sizeof *a, key_cmp);
    for (size_t k = 1; k < n; ++k)
        if (strcmp(a[k].k, a[k - 1].k) == 0 && a[k].i < *out) *out = a[k].i;
    free(a);
    return PT_OK;
}

pt_status pt__jobj_finish(const pt_jobj *o)
{
    if (!o->node) return PT_OK;
    char path[PT_JSON_PATH_MAX];
    size_t dup, at = 0;
    pt_status s = first_duplicate(&dup, o->node);
    if (s != PT_OK) return s;
    for (const cJSON *c = o->node->child; c; c = c->next, ++at) {
        const char *k = c->string ? c->string : "";
        if (at == dup) return pt__error(PT_E_SCHEMA, "%s: duplicate key", pt__json_path(path, o->path, k));
        bool known = is_doc_key(k);
        for (size_t i = 0; i < o->nknown && !known; ++i) known = strcmp(o->known[i], k) == 0;
        if (known) continue;
        const char *best = NULL;
        size_t best_d = 99;
        for (size_t i = 0; i < o->nknown; ++i) {
            size_t d = edit_distance(k, o->known[i]);
            if (d < best_d) { best_d = d; best = o->known[i]; }
        }
        pt__json_path(path, o->path, k);
        if (best && best_d <= 3 && best_d * 3 <= strlen(k) + 2)
            return pt__error(PT_E_SCHEMA, "%s: unknown key (did you mean \"%s\"?)", path, best);
        char list[512] = "";
        size_t used = 0;
        for (size_t i = 0; i < o->nknown && used < sizeof list - 64; ++i)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? ", " : "", o->known[i]);
        return pt__error(PT_E_SCHEMA, "%s: unknown key (expected one of: %s)", path, used ? list : "no keys");
    }
    return PT_OK;
}

/* ---- scalars ------------------------------------------------------------ */

pt_status pt__jitem_num(const cJSON *item, const char *path, pt_range r, double *out)
{
    char want[64], got[32];
    if (!cJSON_IsNumber(item))
        return pt__error(PT_E_SCHEMA, "%s: expected %s, got %s", shown(path), pt__range_text(want, r), pt__json_kind(item));
    double x = item->valuedouble;
    if (!isfinite(x))
        return pt__error(PT_E_RANGE, "%s: expected %s, got a number that is not finite (%s)", shown(path),
                        pt__range_text(want, r), pt__fmt_double(got, x));
    if (!pt__range_contains(r, x))
        return pt__error(PT_E_RANGE, "%s: expected %s, got %s", shown(path), pt__range_text(want, r), pt__fmt_double(got, x));
    *out = x;
    return PT_OK;
}

static pt_status missing(const pt_jobj *o, const char *key, const char *what)
{
    char path[PT_JSON_PATH_MAX];
    return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected %s)", pt__json_path(path, o->path, key), what);
}

pt_status pt__jnum(pt_jobj *o, const char *key, pt_range r, double *out)
{
    char path[PT_JSON_PATH_MAX], want[64];
    const cJSON *item = pt__jobj_take(o, key);
    if (!item) return missing(o, key, pt__range_text(want, r));
    return pt__jitem_num(item, pt__json_path(path, o->path, key), r, out);
}

pt_status pt__jnum_opt(pt_jobj *o, const char *key, pt_range r, double dflt, double *out)
{
    if (!pt__jobj_peek(o, key)) {
        mark_known(o, key);
        *out = dflt;
        return PT_OK;
    }
    return pt__jnum(o, key, r, out);
}

pt_status pt__jint(pt_jobj *o, const char *key, int32_t lo, int32_t hi, int32_t *out)
{
    char path[PT_JSON_PATH_MAX], want[80], got[32];
    snprintf(want, sizeof want, "an integer in [%ld, %ld]", (long)lo, (long)hi);
    const cJSON *item = pt__jobj_take(o, key);
    if (!item) return missing(o, key, want);
    pt__json_path(path, o->path, key);
    if (!cJSON_IsNumber(item))
        return pt__error(PT_E_SCHEMA, "%s: expected %s, got %s", path, want, pt__json_kind(item));
    double x = item->valuedouble;
    if (!(x >= lo && x <= hi) || x != floor(x))
        return pt__error(PT_E_RANGE, "%s: expected %s, got %s", path, want, pt__fmt_double(got, x));
    *out = (int32_t)x;
    return PT_OK;
}

pt_status pt__jint_opt(pt_jobj *o, const char *key, int32_t lo, int32_t hi, int32_t dflt, int32_t *out)
{
    if (!pt__jobj_peek(o, key)) {
        mark_known(o, key);
        *out = dflt;
        return PT_OK;
    }
    return pt__jint(o, key, lo, hi, out);
}

pt_status pt__jbool_opt(pt_jobj *o, const char *key, bool dflt, bool *out)
{
    char path[PT_JSON_PATH_MAX];
    const cJSON *item = pt__jobj_take(o, key);
    if (!item) {
        *out = dflt;
        return PT_OK;
    }
    if (!cJSON_IsBool(item))
        return pt__error(PT_E_SCHEMA, "%s: expected true or false, got %s", pt__json_path(path, o->path, key),
                        pt__json_kind(item));
    *out = cJSON_IsTrue(item);
    return PT_OK;
}

pt_status pt__jstr(pt_jobj *o, const char *key, const char **out)
{
    char path[PT_JSON_PATH_MAX];
    const cJSON *item = pt__jobj_take(o, key);
    if (!item) return missing(o, key, "a string");
    if (!cJSON_IsString(item) || !item->valuestring)
        return pt__error(PT_E_SCHEMA, "%s: expected a string, got %s", pt__json_path(path, o->path, key),
                        pt__json_kind(item));
    /* names reach terminals: no control characters (C0, DEL, C1 U+0080..U+009F) */
    for (const unsigned char *p = (const unsigned char *)item->valuestring; *p; ++p)
        if (*p < 0x20 || *p == 0x7f || (*p == 0xc2 && p[1] >= 0x80 && p[1] <= 0x9f))
            return pt__error(PT_E_RANGE, "%s: expected a string without control characters, got U+%04X at byte %zu",
                            pt__json_path(path, o->path, key), *p == 0xc2 ? p[1] : *p,
                            (size_t)(p - (const unsigned char *)item->valuestring));
    *out = item->valuestring;
    return PT_OK;
}

pt_status pt__jstr_opt(pt_jobj *o, const char *key, const char *dflt, const char **out)
{
    if (!pt__jobj_peek(o, key)) {
        mark_known(o, key);
        *out = dflt;
        return PT_OK;
    }
    return pt__jstr(o, key, out);
}

static const char *names_text(char *buf, size_t cap, const char *const *names, int n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && used + 8 < cap; ++i)
        used += (size_t)snprintf(buf + used, cap - used, "%s\"%s\"", i ? ", " : "", names[i]);
    return buf;
}

pt_status pt__jenum(pt_jobj *o, const char *key, const char *const *names, int n, int *out)
{
    char path[PT_JSON_PATH_MAX], list[400], shown_val[48];
    const char *s;
    pt_status st = pt__jstr(o, key, &s);
    if (st != PT_OK) {
        if (st == PT_E_SCHEMA)
            return pt__error(PT_E_SCHEMA, "%s: expected one of %s, got %s", pt__json_path(path, o->path, key),
                            names_text(list, sizeof list, names, n), pt__json_kind(pt__jobj_peek(o, key)));
        return st;
    }
    for (int i = 0; i < n; ++i)
        if (strcmp(s, names[i]) == 0) {
            *out = i;
            return PT_OK;
        }
    snprintf(shown_val, sizeof shown_val, "%.40s", s);
    return pt__error(PT_E_RANGE, "%s: expected one of %s, got \"%s\"", pt__json_path(path, o->path, key),
                    names_text(list, sizeof list, names, n), shown_val);
}

pt_status pt__jenum_opt(pt_jobj *o, const char *key, const char *const *names, int n, int dflt, int *out)
{
    if (!pt__jobj_peek(o, key)) {
        mark_known(o, key);
        *out = dflt;
        return PT_OK;
    }
    return pt__jenum(o, key, names, n, out);
}

/* ---- arrays ------------------------------------------------------------- */

pt_status pt__jarr_item(const cJSON *item, const char *path, pt_range r, size_t min_n, size_t max_n,
                       double **out, size_t *n)
{
    char want[64], ipath[PT_JSON_PATH_MAX];
    *out = NULL;
    *n = 0;
    if (max_n == 0 || max_n > PT_JSON_ARRAY_MAX) max_n = PT_JSON_ARRAY_MAX;
    if (!cJSON_IsArray(item))
        return pt__error(PT_E_SCHEMA, "%s: expected an array of numbers, got %s", shown(path), pt__json_kind(item));
    size_t count = 0;
    for (const cJSON *c = item->child; c; c = c->next)
        if (++count > max_n)
            return pt__error(max_n == PT_JSON_ARRAY_MAX ? PT_E_LIMIT : PT_E_RANGE,
                            "%s: expected at most %zu numbers, got more", shown(path), max_n);
    if (count < min_n)
        return pt__error(PT_E_RANGE, "%s: expected at least %zu number%s, got %zu", shown(path), min_n,
                        min_n == 1 ? "" : "s", count);
    double *v = malloc((count ? count : 1) * sizeof *v);
    if (!v) return pt__error(PT_E_NOMEM, "%s: out of memory", shown(path));
    size_t i = 0;
    for (const cJSON *c = item->child; c; c = c->next, ++i) {
        pt_status s = pt__jitem_num(c, pt__json_path_index(ipath, path, i), r, &v[i]);
        if (s != PT_OK) {
            (void)want;
            free(v);
            return s;
        }
    }
    *out = v;
    *n = count;
    return PT_OK;
}

pt_status pt__jarr(pt_jobj *o, const char *key, pt_range r, size_t min_n, size_t max_n, double **out, size_t *n)
{
    char path[PT_JSON_PATH_MAX];
    *out = NULL;
    *n = 0;
    const cJSON *item = pt__jobj_take(o, key);
    if (!item) return missing(o, key, "an array of numbers");
    return pt__jarr_item(item, pt__json_path(path, o->path, key), r, min_n, max_n, out, n);
}

pt_status pt__jaxis(pt_jobj *o, const char *key, pt_range r, double **out, size_t *n)
{
    char path[PT_JSON_PATH_MAX], a[32], b[32];
    pt_status s = pt__jarr(o, key, r, 2, 0, out, n);
    if (s != PT_OK) return s;
    for (size_t i = 1; i < *n; ++i)
        if (!((*out)[i] > (*out)[i - 1])) {
            char ipath[PT_JSON_PATH_MAX];
            pt__json_path_index(ipath, pt__json_path(path, o->path, key), i);
            s = pt__error(PT_E_RANGE, "%s: expected a number > %s (axis must be strictly increasing), got %s", ipath,
                         pt__fmt_double(a, (*out)[i - 1]), pt__fmt_double(b, (*out)[i]));
            free(*out);
            *out = NULL;
            *n = 0;
            return s;
        }
    return PT_OK;
}

pt_status pt__jvec(pt_jobj *o, const char *key, size_t n, const char *axis, pt_range r, double **out)
{
    char path[PT_JSON_PATH_MAX];
    size_t got;
    *out = NULL;
    const cJSON *item = pt__jobj_take(o, key);
    pt__json_path(path, o->path, key);
    if (!item) return missing(o, key, "an array of numbers");
    if (cJSON_IsArray(item) && (size_t)cJSON_GetArraySize(item) != n)
        return pt__error(PT_E_SCHEMA, "%s: expected %zu numbers (one per %s point), got %d", path, n, axis,
                        cJSON_GetArraySize(item));
    return pt__jarr_item(item, path, r, n, n, out, &got);
}

pt_status pt__jmatrix(pt_jobj *o, const char *key, size_t rows, const char *rows_axis, size_t cols,
                     const char *cols_axis, pt_range r, double **out)
{
    char path[PT_JSON_PATH_MAX], rpath[PT_JSON_PATH_MAX];
    *out = NULL;
    const cJSON *item = pt__jobj_take(o, key);
    pt__json_path(path, o->path, key);
    if (!item) return missing(o, key, "an array of arrays of numbers");
    if (!cJSON_IsArray(item))
        return pt__error(PT_E_SCHEMA, "%s: expected an array of %zu arrays (one per %s point), got %s", path, rows,
                        rows_axis, pt__json_kind(item));
    if ((size_t)cJSON_GetArraySize(item) != rows)
        return pt__error(PT_E_SCHEMA, "%s: expected %zu rows (one per %s point), got %d", path, rows, rows_axis,
                        cJSON_GetArraySize(item));
    if (cols != 0 && rows > PT_JSON_ARRAY_MAX / cols)
        return pt__error(PT_E_LIMIT, "%s: table of %zu x %zu is too large", path, rows, cols);
    double *m = malloc((rows * cols > 0 ? rows * cols : 1) * sizeof *m);
    if (!m) return pt__error(PT_E_NOMEM, "%s: out of memory", path);
    size_t i = 0;
    for (const cJSON *row = item->child; row; row = row->next, ++i) {
        pt__json_path_index(rpath, path, i);
        if (!cJSON_IsArray(row) || (size_t)cJSON_GetArraySize(row) != cols) {
            pt_status s = cJSON_IsArray(row)
                              ? pt__error(PT_E_SCHEMA, "%s: expected %zu numbers (one per %s point), got %d", rpath,
                                         cols, cols_axis, cJSON_GetArraySize(row))
                              : pt__error(PT_E_SCHEMA, "%s: expected an array of %zu numbers, got %s", rpath, cols,
                                         pt__json_kind(row));
            free(m);
            return s;
        }
        double *v;
        size_t got;
        pt_status s = pt__jarr_item(row, rpath, r, cols, cols, &v, &got);
        if (s != PT_OK) {
            free(m);
            return s;
        }
        memcpy(m + i * cols, v, cols * sizeof *v);
        free(v);
    }
    *out = m;
    return PT_OK;
}

/* ---- writing ------------------------------------------------------------ */

cJSON *pt__jw_number_node(double x)
{
    char buf[32];
    if (!isfinite(x)) return cJSON_CreateNull(); /* never produced by valid models */
    return cJSON_CreateRaw(pt__fmt_double(buf, x));
}

static bool add(cJSON *obj, const char *key, cJSON *item)
{
    if (!item) return false;
    if (!cJSON_AddItemToObject(obj, key, item)) {
        cJSON_Delete(item);
        return false;
    }
    return true;
}

bool pt__jw_num(cJSON *obj, const char *key, double x) { return add(obj, key, pt__jw_number_node(x)); }

bool pt__jw_int(cJSON *obj, const char *key, int64_t x)
{
    char buf[32];
    snprintf(buf, sizeof buf, "%lld", (long long)x);
    return add(obj, key, cJSON_CreateRaw(buf));
}

bool pt__jw_str(cJSON *obj, const char *key, const char *s) { return add(obj, key, cJSON_CreateString(s)); }
bool pt__jw_bool(cJSON *obj, const char *key, bool b) { return add(obj, key, cJSON_CreateBool(b)); }

static cJSON *number_array(const double *v, size_t n)
{
    cJSON *a = cJSON_CreateArray();
    for (size_t i = 0; a && i < n; ++i) {
        cJSON *x = pt__jw_number_node(v[i]);
        if (!x || !cJSON_AddItemToArray(a, x)) {
            cJSON_Delete(x);
            cJSON_Delete(a);
            return NULL;
        }
    }
    return a;
}

bool pt__jw_arr(cJSON *obj, const char *key, const double *v, size_t n) { return add(obj, key, number_array(v, n)); }

bool pt__jw_matrix(cJSON *obj, const char *key, const double *z, size_t rows, size_t cols)
{
    cJSON *m = cJSON_CreateArray();
    for (size_t i = 0; m && i < rows; ++i) {
        cJSON *row = number_array(z + i * cols, cols);
        if (!row || !cJSON_AddItemToArray(m, row)) {
            cJSON_Delete(row);
            cJSON_Delete(m);
            m = NULL;
        }
    }
    return add(obj, key, m);
}

pt_status pt__copy_out(const char *s, char *buf, size_t cap, size_t *needed)
{
    size_t n = strlen(s) + 1;
    if (needed) *needed = n;
    if (!buf || cap < n) {
        if (buf && cap > 0) buf[0] = '\0';
        return pt__error(PT_E_BUFFER_TOO_SMALL, "buffer of %zu bytes is too small: %zu needed", cap, n);
    }
    memcpy(buf, s, n);
    return PT_OK;
}

/* false when out of memory (the node is then left a number) */
static bool numbers_to_exact_raw(cJSON *node)
{
    for (; node; node = node->next) {
        if (cJSON_IsNumber(node)) {
            char text[32];
            if (!isfinite(node->valuedouble)) strcpy(text, "null"); /* what cJSON prints */
            else pt__fmt_double(text, node->valuedouble);
            size_t n = strlen(text) + 1;
            char *raw = cJSON_malloc(n);
            if (!raw) return false;
            memcpy(raw, text, n);
            node->type = cJSON_Raw;
            node->valuestring = raw;
        } else if (node->child && !numbers_to_exact_raw(node->child)) {
            return false;
        }
    }
    return true;
}

static char *print_exact_in_place(cJSON *root, bool pretty)
{
    if (!root || !numbers_to_exact_raw(root)) return NULL;
    return pretty ? cJSON_Print(root) : cJSON_PrintUnformatted(root);
}

char *pt__json_print(const cJSON *root, bool pretty)
{
    cJSON *copy = root ? cJSON_Duplicate(root, true) : NULL;
    char *text = print_exact_in_place(copy, pretty);
    cJSON_Delete(copy);
    return text;
}

pt_status pt__json_emit(cJSON *root, bool ok, char *buf, size_t cap, size_t *needed)
{
    if (needed) *needed = 0;
    if (!root || !ok) {
        cJSON_Delete(root);
        return pt__error(PT_E_NOMEM, "out of memory while writing JSON");
    }
    char *text = print_exact_in_place(root, true);
    cJSON_Delete(root);
    if (!text) return pt__error(PT_E_NOMEM, "out of memory while writing JSON");
    pt_status s = pt__copy_out(text, buf, cap, needed);
    cJSON_free(text);
    return s;
}
