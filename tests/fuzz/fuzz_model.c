/* libFuzzer harness: structure-aware mutation of valid vehicles (issue 20).
 * Byte 0 picks a built-in powertrain and byte 1 scales a short drive cycle;
 * then (index u16, op u8) triples each replace the index-th number of the
 * JSON document by a hostile value or a multiple of itself. A document the
 * library accepts is then run: top speed in every mode, a backward and a
 * forward simulation of the cycle and a small DP. Every result the library
 * returns with PT_OK must be finite, and the backward energy audit must
 * close; every refusal must carry a message. */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cjson/cJSON.h>
#include <powertrain.h>

#include "fuzz_run.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static const char *const bases[] = {"paper000_ev", "paper000_hev", "paper000_ice", "paper001_tmed_phev",
                                    "paper002_hetv"};
#define NB (sizeof bases / sizeof *bases)
/* Made once (issue 20: cheap executions): each base parsed, with the list of
 * its number nodes (an edit changes one and is undone after printing), and
 * the 37 trapezoids (20 s, peaks 2 to 38 m/s) byte 1 picks from. */
static cJSON *docs[NB];
static cJSON **numbers[NB];
static size_t nnumbers[NB];
#define NC 37
static pt_cycle *cycles[NC];

static const double ops[] = {0.0, -1.0, 1e-300, 1e300, -1e300, 1e154, 1e-9, 1e9, 0.5, 2.0, 10.0, 0.1, 1.0001, -0.5};
#define NO (sizeof ops / sizeof *ops)

static void list_numbers(cJSON *node, size_t b)
{
    for (cJSON *c = node->child; c; c = c->next) {
        if (cJSON_IsNumber(c)) {
            numbers[b] = realloc(numbers[b], (nnumbers[b] + 1) * sizeof *numbers[b]);
            need(numbers[b] != NULL);
            numbers[b][nnumbers[b]++] = c;
        }
        if (c->child) list_numbers(c, b);
    }
}

static void setup(void)
{
    if (docs[0]) return;
    for (size_t b = 0; b < NB; ++b) {
        size_t n = 0;
        pt_builtin_text(NULL, 0, &n, "powertrain", bases[b]);
        char *text = malloc(n);
        need(text && pt_builtin_text(text, n, &n, "powertrain", bases[b]) == PT_OK);
        docs[b] = cJSON_Parse(text);
        free(text);
        need(docs[b] != NULL);
        list_numbers(docs[b], b);
    }
    for (int k = 0; k < NC; ++k) cycles[k] = pt_fuzz_trapezoid(2.0 + k);
}

/* at most this many edits an input (the rest of its bytes are ignored) */
#define MAX_EDITS 64

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    setup();
    if (size < 2) return 0;
    const size_t b = data[0] % NB;
    cJSON *edited[MAX_EDITS];
    double old[MAX_EDITS];
    size_t ne = 0;
    for (size_t k = 2; k + 2 < size && ne < MAX_EDITS; k += 3) {
        const size_t idx = data[k] | (size_t)data[k + 1] << 8;
        if (idx >= nnumbers[b]) continue;
        cJSON *n = numbers[b][idx];
        edited[ne] = n, old[ne++] = n->valuedouble;
        const int op = data[k + 2];
        cJSON_SetNumberValue(n, op < 128 ? ops[op % NO] : n->valuedouble * ops[op % NO]);
    }
    char *text = cJSON_PrintUnformatted(docs[b]);
    while (ne > 0) --ne, cJSON_SetNumberValue(edited[ne], old[ne]); /* undone, last first */
    need(text != NULL);
    pt_powertrain *p = NULL;
    pt_clear_error();
    pt_status s = pt_powertrain_new_from_json(&p, text, strlen(text));
    cJSON_free(text);
    pt_fuzz_refused_with_message(s);
    if (s != PT_OK) return 0;
    pt_fuzz_run(p, cycles[data[1] % NC]);
    pt_powertrain_free(p);
    return 0;
}
