/* The one opener (lib/powertrain/open.c): each form of "what a user names"
 * builds the same object as the specific constructor, relative names follow
 * base_dir, and what is neither a file nor a built-in fails with a message
 * naming it. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "pt_test.h"

#define VEHICLES PT_SOURCE_ROOT "/examples/vehicles"

/* The JSON text that rebuilds p (malloc'd). */
static char *text_of(const pt_powertrain *p)
{
    size_t needed = 0;
    if (!p || pt_powertrain_to_json(NULL, 0, &needed, p) != PT_E_BUFFER_TOO_SMALL) return NULL;
    char *t = malloc(needed);
    if (t && pt_powertrain_to_json(t, needed, NULL, p) != PT_OK) {
        free(t);
        t = NULL;
    }
    return t;
}

/* a and b rebuild to the same document */
static void check_same(pt_powertrain *a, pt_powertrain *b)
{
    char *ta = text_of(a), *tb = text_of(b);
    CHECK(ta && tb && strcmp(ta, tb) == 0);
    free(ta);
    free(tb);
    pt_powertrain_free(a);
    pt_powertrain_free(b);
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *t = malloc((size_t)n + 1);
    if (t && fread(t, 1, (size_t)n, f) != (size_t)n) {
        free(t);
        t = NULL;
    }
    if (t) t[n] = '\0';
    fclose(f);
    return t;
}

static void powertrains(void)
{
    pt_powertrain *a = NULL, *b = NULL;
    /* a file, by path and relative to base_dir */
    CHECK_OK(pt_powertrain_open(&a, VEHICLES "/paper000_hev.json", NULL));
    CHECK_OK(pt_powertrain_new_from_file(&b, VEHICLES "/paper000_hev.json"));
    check_same(a, b);
    CHECK_OK(pt_powertrain_open(&a, "paper000_hev.json", VEHICLES));
    CHECK_OK(pt_powertrain_new_from_file(&b, VEHICLES "/paper000_hev.json"));
    check_same(a, b);
    /* an absolute path ignores base_dir */
    CHECK_OK(pt_powertrain_open(&a, VEHICLES "/paper000_ev.json", "/nonexistent"));
    CHECK_OK(pt_powertrain_new_from_file(&b, VEHICLES "/paper000_ev.json"));
    check_same(a, b);
    /* a built-in name */
    CHECK_OK(pt_powertrain_open(&a, "paper001_tmed_phev", NULL));
    CHECK_OK(pt_powertrain_new_builtin(&b, "paper001_tmed_phev"));
    check_same(a, b);
    /* an inline document, leading blanks allowed */
    char *doc = read_all(VEHICLES "/paper000_ice.json");
    CHECK(doc != NULL);
    if (doc) {
        size_t n = strlen(doc) + 3;
        char *padded = malloc(n);
        snprintf(padded, n, " \n%s", doc);
        CHECK_OK(pt_powertrain_open(&a, padded, NULL));
        CHECK_OK(pt_powertrain_new_from_json(&b, doc, strlen(doc)));
        check_same(a, b);
        free(padded);
    }
    free(doc);
    /* a spec sheet file builds its powertrain */
    char *spec = read_all(VEHICLES "/spec_acura_ilx_2022.json");
    CHECK(spec != NULL);
    if (spec) {
        CHECK_OK(pt_powertrain_open(&a, "spec_acura_ilx_2022.json", VEHICLES));
        CHECK_OK(pt_powertrain_new_from_spec_json(&b, spec, strlen(spec)));
        check_same(a, b);
        CHECK_OK(pt_powertrain_open(&a, spec, NULL)); /* inline too */
        CHECK_OK(pt_powertrain_new_from_spec_json(&b, spec, strlen(spec)));
        check_same(a, b);
    }
    free(spec);
    /* errors name what was given */
    a = (pt_powertrain *)&a;
    CHECK_ERR(pt_powertrain_open(&a, "missing.json", "/no/dir"), PT_E_IO,
              "/no/dir/missing.json: cannot open: No such file or directory");
    CHECK(a == NULL);
    pt_clear_error();
    CHECK(pt_powertrain_open(&a, "no_such_vehicle", NULL) == PT_E_NOT_FOUND);
    CHECK(strstr(pt_last_error(), "no built-in powertrain named \"no_such_vehicle\"") != NULL);
    CHECK(strstr(pt_last_error(), "\"paper001_tmed_phev\"") != NULL); /* the list of names */
    CHECK(pt_powertrain_open(&a, "{\"type\": \"powertrain\"", NULL) == PT_E_PARSE);
    CHECK(pt_powertrain_open(&a, "{\"type\": \"spec_sheet\", \"gears\": 0}", NULL) != PT_OK);
    CHECK(a == NULL);
    CHECK(pt_powertrain_open(NULL, "x", NULL) == PT_E_INVALID_ARG);
    CHECK(pt_powertrain_open(&a, NULL, NULL) == PT_E_INVALID_ARG);
}

static void same_cycle(pt_cycle *a, pt_cycle *b)
{
    size_t na = a ? pt_cycle_sample_count(a) : 0, nb = b ? pt_cycle_sample_count(b) : 1;
    CHECK(na == nb && na > 0);
    for (size_t i = 0; na == nb && i < na; i += 7) {
        double va = -1, vb = -2, ta = -1, tb = -2;
        CHECK_OK(pt_cycle_sample(&ta, &va, NULL, a, i));
        CHECK_OK(pt_cycle_sample(&tb, &vb, NULL, b, i));
        CHECK(ta == tb && va == vb);
    }
    pt_cycle_free(a);
    pt_cycle_free(b);
}

static void cycles(void)
{
    pt_cycle *a = NULL, *b = NULL;
    CHECK_OK(pt_cycle_open(&a, "UDDS", NULL));
    CHECK_OK(pt_cycle_new_builtin(&b, "UDDS"));
    same_cycle(a, b);
    CHECK_OK(pt_cycle_open(&a, "paper002_hetv.csv", PT_SOURCE_ROOT "/examples/cycles"));
    CHECK_OK(pt_cycle_new_from_file(&b, PT_SOURCE_ROOT "/examples/cycles/paper002_hetv.csv"));
    same_cycle(a, b);
    const char *js = "{\"type\": \"cycle\", \"time_s\": [0, 1, 2], \"speed_m_s\": [0, 1, 0]}";
    CHECK_OK(pt_cycle_open(&a, js, NULL));
    CHECK_OK(pt_cycle_new_from_json(&b, js, strlen(js)));
    same_cycle(a, b);
    CHECK_ERR(pt_cycle_open(&a, "gone.csv", NULL), PT_E_IO, "gone.csv: cannot open: No such file or directory");
    CHECK(pt_cycle_open(&a, "NO_SUCH_CYCLE", NULL) == PT_E_NOT_FOUND);
    CHECK(strstr(pt_last_error(), "\"WLTC_3b\"") != NULL);
    CHECK(a == NULL);
}

/* pt_check_json: a {"builtin": NAME, ...} document has its entry's type */
static void check_builtin_patch(void)
{
    char line[4096];
    size_t needed = 0;
    const char *doc = "{\"builtin\": \"paper000_hev\", \"vehicle\": {\"mass_kg\": 1600}}";
    CHECK_OK(pt_check_json(line, sizeof line, &needed, doc, strlen(doc)));
    CHECK(strncmp(line, "powertrain \"paper 000 HEV\"", 26) == 0);
    CHECK(strstr(line, "1600 kg") != NULL); /* the patch applied */
    const char *cyc = "{\"builtin\": \"UDDS\", \"repeat\": 2}";
    CHECK_OK(pt_check_json(line, sizeof line, &needed, cyc, strlen(cyc)));
    CHECK(strstr(line, "cycle") == line);
    CHECK(strstr(line, "2738 s") != NULL); /* two UDDS: 2 x 1369 s */
    const char *none = "{\"builtin\": \"no_such_entry\"}";
    CHECK(pt_check_json(line, sizeof line, &needed, none, strlen(none)) == PT_E_SCHEMA);
    CHECK(strncmp(pt_last_error(), "/type: required key is missing", 30) == 0);
}

int main(void)
{
    check_builtin_patch();
    powertrains();
    cycles();
    return pt_test_done("open");
}
