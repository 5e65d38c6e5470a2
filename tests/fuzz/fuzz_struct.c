/* libFuzzer harness: structure-aware mutation of valid documents (issue 20,
 * item 15). An input is one JSON document: a powertrain, a cycle or a study
 * (seeds: examples/vehicles and tests/fuzz/seeds_struct).
 *
 * The mutator (LLVMFuzzerCustomMutator) parses the input with cJSON and
 * makes one to four edits of its tree that keep it mostly valid: a number
 * scaled, negated, rounded or replaced by an edge value; an array shortened,
 * emptied or lengthened by a copy of one of its elements; a member deleted,
 * its key renamed to another key of the library's documents, or a member of
 * a built-in powertrain grafted in (a motor into a conventional car, a
 * gearbox into a planetary set); a string replaced by another name of the
 * documents (an architecture, a built-in component or cycle); a boolean
 * flipped. One mutation in 16 is libFuzzer's own, on the bytes.
 *
 * Each document the library accepts is then run and checked:
 * - powertrain: pt_check_json agrees with the constructor; to_json reads
 *   back and is a fixed point; then fuzz_run.h (perf, backward, forward, a
 *   small DP) on a 20 s trapezoid.
 * - cycle (up to 100 000 samples): pt_check_json agrees; every figure
 *   finite; to_json and to_csv read back with the same samples (or the
 *   export is refused as too large, PT_E_LIMIT), then fuzz_run.h on its
 *   first 60 s (at most 121 samples), with one of the built-in powertrains.
 * - study: its DP grid capped (11 SOC points, 5 splits, 2 displacement
 *   factors, 1 sensitivity parameter x 1 change, 1 thread; a cycle longer
 *   than 120 s skipped: a study of a hybrid still costs about 0.5 s): every point of every sweep finite, fuel >= 0, SOC_N
 *   in [0, 1]; the report is JSON.
 * Every refusal carries a message. */
#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <powertrain.h>

#include "fuzz_run.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed);
size_t LLVMFuzzerMutate(uint8_t *data, size_t size, size_t max_size);

static const char *const bases[] = {"paper000_ev", "paper000_hev", "paper000_ice", "paper001_tmed_phev",
                                    "paper002_hetv"};
#define NB (sizeof bases / sizeof *bases)
static pt_powertrain *pts[NB];
static cJSON *donors[NB];   /* the built-in powertrain documents, for grafts */
static pt_cycle *trapezoid; /* what a powertrain document drives */

/* the names of the documents: every key and string value of the built-in
 * powertrains and components, the architectures, the built-in names */
static const char **keys, **names;
static size_t nkeys, nnames;

static void add_unique(const char ***list, size_t *n, const char *s)
{
    for (size_t i = 0; i < *n; ++i)
        if (strcmp((*list)[i], s) == 0) return;
    *list = realloc(*list, (*n + 1) * sizeof **list);
    need(*list != NULL);
    (*list)[(*n)++] = s; /* points into a donor tree or static text, kept for the process */
}

static void harvest(const cJSON *node)
{
    for (const cJSON *c = node->child; c; c = c->next) {
        if (c->string) add_unique(&keys, &nkeys, c->string);
        if (cJSON_IsString(c) && strlen(c->valuestring) < 64) add_unique(&names, &nnames, c->valuestring);
        if (c->child) harvest(c);
    }
}

static void setup(void)
{
    if (trapezoid) return;
    static const char *const architectures[] = {"bev", "conventional", "p2", "torque_coupled", "series", "planetary"};
    for (size_t i = 0; i < sizeof architectures / sizeof *architectures; ++i)
        add_unique(&names, &nnames, architectures[i]);
    for (size_t i = 0; i < pt_builtin_count(); ++i) {
        const char *kind, *name;
        need(pt_builtin_info(&kind, &name, NULL, i) == PT_OK);
        add_unique(&names, &nnames, name);
    }
    for (size_t b = 0; b < NB; ++b) {
        need(pt_powertrain_new_builtin(&pts[b], bases[b]) == PT_OK);
        size_t n = 0;
        pt_builtin_text(NULL, 0, &n, "powertrain", bases[b]);
        char *text = malloc(n);
        need(text && pt_builtin_text(text, n, &n, "powertrain", bases[b]) == PT_OK);
        donors[b] = cJSON_Parse(text);
        free(text);
        need(donors[b] != NULL);
        harvest(donors[b]);
    }
    trapezoid = pt_fuzz_trapezoid(15.0);
}

/* ---- the mutator ---- */

static uint64_t rng;
static size_t rnd(size_t n)
{
    rng ^= rng << 13, rng ^= rng >> 7, rng ^= rng << 17;
    return n ? (size_t)(rng % n) : 0;
}

/* every node of the tree, depth first, with its parent */
typedef struct { cJSON *node, *parent; } slot;
static slot *slots;
static size_t nslots, capslots;

static void collect(cJSON *parent)
{
    for (cJSON *c = parent->child; c; c = c->next) {
        if (nslots == capslots) {
            capslots = capslots ? 2 * capslots : 256;
            slots = realloc(slots, capslots * sizeof *slots);
            need(slots != NULL);
        }
        slots[nslots++] = (slot){c, parent};
        if (c->child) collect(c);
    }
}

/* A deep copy, by printing and parsing. */
static cJSON *copy_of(const cJSON *n)
{
    char *text = cJSON_PrintUnformatted(n);
    need(text != NULL);
    cJSON *c = cJSON_Parse(text);
    cJSON_free(text);
    need(c != NULL);
    return c;
}

static void mutate_number(cJSON *n)
{
    static const double factors[] = {0.5, 2.0, 10.0, 0.1, -1.0, 1.01, 0.99, 0.0};
    static const double edges[] = {0.0, 1.0, -1.0, 2.0, 1e-300, 1e300, 1e9, -1e9, 2147483648.0, 0.5, 1e-6, 1e6};
    const double x = n->valuedouble;
    switch (rnd(4)) {
    case 0: cJSON_SetNumberValue(n, x * factors[rnd(sizeof factors / sizeof *factors)]); break;
    case 1: cJSON_SetNumberValue(n, edges[rnd(sizeof edges / sizeof *edges)]); break;
    case 2: cJSON_SetNumberValue(n, round(x)); break;
    default: cJSON_SetNumberValue(n, x + (rnd(2) ? 1.0 : -1.0)); break;
    }
}

static void mutate_array(cJSON *a)
{
    const int n = cJSON_GetArraySize(a);
    switch (n ? rnd(4) : 3) {
    case 0: cJSON_DeleteItemFromArray(a, (int)rnd((size_t)n)); break;
    case 1: /* a copy of one element after it */
    {
        const int k = (int)rnd((size_t)n);
        cJSON *copy = copy_of(cJSON_GetArrayItem(a, k));
        if (!cJSON_InsertItemInArray(a, k + 1, copy)) cJSON_Delete(copy); /* cJSON 1.7.15 refuses some */
        break;
    }
    case 2: /* truncated to 0, 1 or 2 elements */
        for (int keep = (int)rnd(3); cJSON_GetArraySize(a) > keep;) cJSON_DeleteItemFromArray(a, keep);
        break;
    default:
    {
        cJSON *x = cJSON_CreateNumber((double)rnd(3));
        if (!cJSON_AddItemToArray(a, x)) cJSON_Delete(x);
        break;
    }
    }
}

/* a member of a donor, copied into object o under its own key */
static void graft(cJSON *o)
{
    cJSON *d = donors[rnd(NB)];
    const int n = cJSON_GetArraySize(d);
    const cJSON *m = cJSON_GetArrayItem(d, (int)rnd((size_t)n));
    if (!m || !m->string) return;
    cJSON *copy = copy_of(m);
    const cJSON_bool ok = cJSON_GetObjectItemCaseSensitive(o, m->string)
                              ? cJSON_ReplaceItemInObjectCaseSensitive(o, m->string, copy)
                              : cJSON_AddItemToObject(o, m->string, copy);
    if (!ok) cJSON_Delete(copy);
}

static void mutate_object(cJSON *o)
{
    const int n = cJSON_GetArraySize(o);
    cJSON *m = n ? cJSON_GetArrayItem(o, (int)rnd((size_t)n)) : NULL;
    switch (m ? rnd(3) : 2) {
    case 0: cJSON_DetachItemViaPointer(o, m), cJSON_Delete(m); break;
    case 1: /* renamed: cJSON owns the key unless it is a constant */
    {
        const char *k = keys[rnd(nkeys)];
        char *copy = cJSON_malloc(strlen(k) + 1);
        need(copy != NULL);
        strcpy(copy, k);
        if (!(m->type & cJSON_StringIsConst)) cJSON_free(m->string);
        m->string = copy;
        m->type &= ~cJSON_StringIsConst;
        break;
    }
    default: graft(o); break;
    }
}

static void mutate_tree(cJSON *root)
{
    nslots = 0;
    collect(root);
    if (nslots == 0 || rnd(8) == 0) { /* the root itself: a graft, or a member gone */
        mutate_object(root);
        return;
    }
    slot s = slots[rnd(nslots)];
    cJSON *n = s.node;
    if (cJSON_IsNumber(n)) mutate_number(n);
    else if (cJSON_IsString(n)) cJSON_SetValuestring(n, rnd(8) ? names[rnd(nnames)] : "");
    else if (cJSON_IsArray(n)) mutate_array(n);
    else if (cJSON_IsObject(n)) mutate_object(n);
    else if (cJSON_IsBool(n)) n->type = cJSON_IsTrue(n) ? cJSON_False : cJSON_True;
    else if (cJSON_IsArray(s.parent)) mutate_array(s.parent);
    else mutate_object(s.parent);
}

size_t LLVMFuzzerCustomMutator(uint8_t *data, size_t size, size_t max_size, unsigned int seed)
{
    setup();
    rng = (uint64_t)seed * 0x9E3779B97F4A7C15ull + 1;
    if (rnd(16) == 0) return LLVMFuzzerMutate(data, size, max_size);
    cJSON *doc = cJSON_ParseWithLength((const char *)data, size);
    if (!doc || !cJSON_IsObject(doc)) { /* not a document: start again from a built-in one */
        cJSON_Delete(doc);
        doc = copy_of(donors[rnd(NB)]);
    }
    for (size_t k = 1 + rnd(4); k > 0; --k) mutate_tree(doc);
    char *text = cJSON_PrintUnformatted(doc);
    cJSON_Delete(doc);
    need(text != NULL);
    const size_t n = strlen(text);
    if (n > max_size) {
        cJSON_free(text);
        return LLVMFuzzerMutate(data, size, max_size);
    }
    memcpy(data, text, n);
    cJSON_free(text);
    return n;
}

/* ---- the runs ---- */

/* pt_check_json accepts exactly what the constructor accepts */
static void check_agrees(const char *text, size_t len, pt_status built)
{
    char line[512];
    size_t needed;
    pt_status checked = pt_check_json(line, sizeof line, &needed, text, len);
    if (checked == PT_E_BUFFER_TOO_SMALL) checked = PT_OK;
    need((checked == PT_OK) == (built == PT_OK));
}

static void powertrain_doc(const char *text, size_t len)
{
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, text, len);
    pt_fuzz_refused_with_message(s);
    check_agrees(text, len, s);
    if (s != PT_OK) return;
    /* what the library writes it reads back, and writes again the same */
    size_t n = 0;
    need(pt_powertrain_to_json(NULL, 0, &n, p) == PT_E_BUFFER_TOO_SMALL);
    char *a = malloc(n), *b = malloc(n);
    need(a && b && pt_powertrain_to_json(a, n, &n, p) == PT_OK);
    pt_powertrain *q = NULL;
    need(pt_powertrain_new_from_json(&q, a, n - 1) == PT_OK);
    size_t m = n;
    need(pt_powertrain_to_json(b, n, &m, q) == PT_OK && m == n && memcmp(a, b, n) == 0);
    pt_powertrain_free(q);
    free(a);
    free(b);
    pt_fuzz_run(p, trapezoid);
    pt_powertrain_free(p);
}

static void same_samples(const pt_cycle *a, const pt_cycle *b)
{
    need(pt_cycle_sample_count(a) == pt_cycle_sample_count(b));
    double x = 0.0, y = 0.0;
    need(pt_cycle_figure(&x, a, PT_CYCLE_DURATION_S) == PT_OK && pt_cycle_figure(&y, b, PT_CYCLE_DURATION_S) == PT_OK);
    need(fabs(x - y) <= 1e-9 * fmax(1.0, fabs(x)));
}

/* the cycle's first 60 s (at most 121 samples) as a new cycle, or NULL when
 * even its first step is longer than 120 s */
static pt_cycle *prefix(const pt_cycle *c)
{
    double t[121], v[121], g[121], dt;
    size_t n = pt_cycle_sample_count(c), k;
    need(pt_cycle_figure(&dt, c, PT_CYCLE_STEP_S) == PT_OK);
    for (k = 0; k < n && k < 121; ++k) {
        need(pt_cycle_sample(&t[k], &v[k], &g[k], c, k) == PT_OK);
        if (k >= 2 && t[k] - t[0] > 60.0) break;
    }
    if (t[k - 1] - t[0] > 120.0) return NULL;
    pt_cycle *out = NULL;
    need(pt_cycle_new_from_arrays(&out, t, v, g, k, dt) == PT_OK);
    return out;
}

/* Cycles of more samples are built but neither checked further nor run:
 * a segment of 10^6 s at 1 s took 13 s under the sanitizers (2.7 s for its
 * CSV round trip in a plain build), a libFuzzer timeout in the campaign. */
#define ROUND_TRIP_SAMPLES 100000

static void cycle_doc(const char *text, size_t len)
{
    pt_cycle *c = NULL;
    pt_status s = pt_cycle_new_from_json(&c, text, len);
    pt_fuzz_refused_with_message(s);
    if (s == PT_OK && pt_cycle_sample_count(c) > ROUND_TRIP_SAMPLES) { /* the cost of an execution */
        pt_cycle_free(c);
        return;
    }
    check_agrees(text, len, s);
    if (s != PT_OK) return;
    for (int id = PT_CYCLE_DURATION_S; id <= PT_CYCLE_START_S; ++id) {
        double x;
        need(pt_cycle_figure(&x, c, (pt_cycle_figure_id)id) == PT_OK && isfinite(x));
    }
    double dt;
    need(pt_cycle_figure(&dt, c, PT_CYCLE_STEP_S) == PT_OK);
    size_t n = 0;
    pt_status w = pt_cycle_to_json(NULL, 0, &n, c); /* PT_E_LIMIT: more than the reader takes */
    need(w == PT_E_BUFFER_TOO_SMALL || w == PT_E_LIMIT);
    if (w == PT_E_BUFFER_TOO_SMALL) {
        char *a = malloc(n);
        pt_cycle *back = NULL;
        need(a && pt_cycle_to_json(a, n, &n, c) == PT_OK);
        need(pt_cycle_new_from_json(&back, a, n - 1) == PT_OK);
        same_samples(c, back);
        pt_cycle_free(back);
        free(a);
    }
    w = pt_cycle_to_csv(NULL, 0, &n, c);
    need(w == PT_E_BUFFER_TOO_SMALL || w == PT_E_LIMIT);
    if (w == PT_E_BUFFER_TOO_SMALL) {
        char *a = malloc(n);
        pt_cycle *back = NULL;
        need(a && pt_cycle_to_csv(a, n, &n, c) == PT_OK);
        need(pt_cycle_new_from_csv(&back, a, n - 1, "back.csv", dt) == PT_OK);
        same_samples(c, back);
        pt_cycle_free(back);
        free(a);
    }
    pt_cycle *short_cycle = prefix(c);
    if (short_cycle) pt_fuzz_run(pts[pt_cycle_sample_count(c) % NB], short_cycle);
    pt_cycle_free(short_cycle);
    pt_cycle_free(c);
}

/* a number member of o set to at most `most` (if it is there and larger) */
static void cap_number(cJSON *o, const char *key, double most)
{
    cJSON *n = cJSON_GetObjectItemCaseSensitive(o, key);
    if (cJSON_IsNumber(n) && n->valuedouble > most) cJSON_SetNumberValue(n, most);
}

static void cap_array(cJSON *o, const char *key, int most)
{
    cJSON *a = cJSON_GetObjectItemCaseSensitive(o, key);
    while (cJSON_IsArray(a) && cJSON_GetArraySize(a) > most) cJSON_DeleteItemFromArray(a, most);
}

/* the study's cycle, if it is at most 120 s long (the cost of its DPs) */
static int short_study_cycle(const cJSON *doc)
{
    const cJSON *node = cJSON_GetObjectItemCaseSensitive(doc, "cycle");
    pt_cycle *c = NULL;
    if (cJSON_IsString(node)) {
        if (pt_cycle_new_builtin(&c, node->valuestring) != PT_OK) return 1; /* the study refuses it */
    } else if (cJSON_IsObject(node)) {
        char *text = cJSON_PrintUnformatted(node);
        need(text != NULL);
        pt_status s = pt_cycle_new_from_json(&c, text, strlen(text));
        cJSON_free(text);
        if (s != PT_OK) return 1;
    } else {
        return 1;
    }
    double duration;
    need(pt_cycle_figure(&duration, c, PT_CYCLE_DURATION_S) == PT_OK);
    pt_cycle_free(c);
    return duration <= 120.0;
}

static void study_doc(cJSON *doc)
{
    cJSON *dp = cJSON_GetObjectItemCaseSensitive(doc, "dp");
    if (cJSON_IsObject(dp)) {
        cap_number(dp, "soc_points", 11);
        cap_number(dp, "split_points", 5);
        cap_number(dp, "threads", 1);
    } else if (!dp) { /* the defaults are 61 x 41 */
        dp = cJSON_AddObjectToObject(doc, "dp");
        cJSON_AddNumberToObject(dp, "soc_points", 11);
        cJSON_AddNumberToObject(dp, "split_points", 5);
    }
    cJSON *sweep = cJSON_GetObjectItemCaseSensitive(doc, "sweep");
    if (cJSON_IsObject(sweep)) cap_array(sweep, "displacement_factors", 2);
    else if (!sweep) cJSON_AddItemToObject(doc, "sweep", cJSON_Parse("{\"displacement_factors\": [1, 0.8]}"));
    cJSON *sens = cJSON_GetObjectItemCaseSensitive(doc, "sensitivity");
    if (cJSON_IsObject(sens)) cap_array(sens, "parameters", 1), cap_array(sens, "changes", 1);
    if (!short_study_cycle(doc)) return;
    char *text = cJSON_PrintUnformatted(doc);
    need(text != NULL);
    pt_sizing *z = NULL;
    pt_status s = pt_sizing_new_from_json(&z, text, strlen(text));
    cJSON_free(text);
    pt_fuzz_refused_with_message(s);
    if (s != PT_OK) return;
    size_t n = 0;
    s = pt_sizing_study_json(NULL, 0, &n, z);
    pt_fuzz_refused_with_message(s);
    if (s == PT_E_BUFFER_TOO_SMALL) {
        char *report = malloc(n);
        need(report && pt_sizing_study_json(report, n, &n, z) == PT_OK);
        cJSON *parsed = cJSON_Parse(report);
        need(parsed != NULL); /* a JSON document (cJSON takes no NaN or Inf) */
        cJSON_Delete(parsed);
        free(report);
        size_t nv = 0;
        need(pt_sizing_study_points(NULL, 0, &nv, z) == PT_E_BUFFER_TOO_SMALL || nv == 0);
        double *v = malloc((nv ? nv : 1) * sizeof *v);
        need(v && (nv == 0 || pt_sizing_study_points(v, nv, &nv, z) == PT_OK));
        const size_t row = 1 + PT_SZF_COUNT;
        for (size_t k = 0; k < nv; ++k) need(isfinite(v[k]));
        for (size_t r = 0; r + row <= nv; r += row) {
            const double *f = v + r + 1;
            need(f[PT_SZF_FUEL_G] >= 0.0 && f[PT_SZF_SOC_FINAL] >= 0.0 && f[PT_SZF_SOC_FINAL] <= 1.0);
        }
        free(v);
    }
    pt_sizing_free(z);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    setup();
    const char *text = (const char *)data;
    pt_clear_error();
    cJSON *doc = cJSON_ParseWithLength(text, size);
    const char *type = cJSON_GetStringValue(cJSON_GetObjectItemCaseSensitive(doc, "type"));
    if (type && strcmp(type, "powertrain") == 0) powertrain_doc(text, size);
    else if (type && strcmp(type, "cycle") == 0) cycle_doc(text, size);
    else if (type && strcmp(type, "study") == 0) study_doc(doc);
    else { /* another document, or broken bytes: checked, refused with a message or described */
        char line[512];
        size_t needed;
        pt_status s = pt_check_json(line, sizeof line, &needed, text, size);
        if (s != PT_E_BUFFER_TOO_SMALL) pt_fuzz_refused_with_message(s);
    }
    cJSON_Delete(doc);
    return 0;
}
