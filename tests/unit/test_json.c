/* The strict JSON reader: every kind of refusal with its exact message,
 * unknown-key suggestions, documentation keys, locale independence. */
#include <locale.h>
#include <stdlib.h>

#include "core/json.h"
#include "pt_test.h"

static cJSON *parse(const char *text)
{
    cJSON *doc = NULL;
    CHECK_OK(pt__json_parse(&doc, text, strlen(text)));
    return doc;
}

static void test_syntax_errors(void)
{
    cJSON *doc = (cJSON *)1;
    const char *t1 = "{\"a\": 1,\n \"b\": }";
    CHECK_ERR(pt__json_parse(&doc, t1, strlen(t1)), PT_E_PARSE, "JSON syntax error at line 2, column 7 near '}'");
    CHECK(doc == NULL);
    const char *t2 = "{\"a\": [1, 2";
    CHECK_ERR(pt__json_parse(&doc, t2, strlen(t2)), PT_E_PARSE,
              "JSON syntax error at line 1, column 12: unexpected end of input");
    const char *t3 = "{} x";
    CHECK_ERR(pt__json_parse(&doc, t3, strlen(t3)), PT_E_PARSE, "JSON syntax error at line 1, column 4 near 'x'");
    CHECK_ERR(pt__json_parse(&doc, "", 0), PT_E_PARSE, "JSON syntax error at line 1, column 1: unexpected end of input");
    const char t4[] = {'{', '}', '\0', ' '};
    CHECK_ERR(pt__json_parse(&doc, t4, 4), PT_E_PARSE, "JSON: document contains a NUL byte at offset 2");
    /* a UTF-8 byte-order mark is accepted; the length bound is respected */
    const char *bom = "\xEF\xBB\xBF{\"a\": 1}garbage";
    CHECK_OK(pt__json_parse(&doc, bom, 11));
    cJSON_Delete(doc);
}

static void test_getters(void)
{
    cJSON *doc = parse("{\"mass_kg\": -1.5, \"name\": \"x\", \"ratios\": [3.5, 0, 1], \"flag\": 1,"
                       " \"gears\": 2.5, \"mode\": \"fast\", \"ok_kg\": 1200, \"axis\": [0, 2, 1],"
                       " \"big\": 1e999, \"sub\": {\"x_m\": true}}");
    pt_jobj o;
    CHECK_OK(pt__jobj_open(&o, doc, ""));
    double d;
    CHECK_ERR(pt__jnum(&o, "mass_kg", PT_GT(0), &d), PT_E_RANGE, "/mass_kg: expected a number > 0, got -1.5");
    CHECK_ERR(pt__jnum(&o, "missing_m", PT_IN(0, 1), &d), PT_E_SCHEMA,
              "/missing_m: required key is missing (expected a number in [0, 1])");
    CHECK_ERR(pt__jnum(&o, "name", PT_IN_OC(0, 1), &d), PT_E_SCHEMA, "/name: expected a number in (0, 1], got a string");
    CHECK_OK(pt__jnum_opt(&o, "absent", PT_GE(0), 7.0, &d));
    CHECK(d == 7.0);
    CHECK_ERR(pt__jnum(&o, "big", PT_ANY, &d), PT_E_RANGE,
              "/big: expected a finite number, got a number that is not finite (inf)");
    double *v;
    size_t n;
    CHECK_ERR(pt__jarr(&o, "ratios", PT_GT(0), 1, 0, &v, &n), PT_E_RANGE, "/ratios/1: expected a number > 0, got 0");
    CHECK(v == NULL && n == 0);
    CHECK_ERR(pt__jaxis(&o, "axis", PT_ANY, &v, &n), PT_E_RANGE,
              "/axis/2: expected a number > 2 (axis must be strictly increasing), got 1");
    bool b;
    CHECK_ERR(pt__jbool_opt(&o, "flag", false, &b), PT_E_SCHEMA, "/flag: expected true or false, got a number");
    int32_t g;
    CHECK_ERR(pt__jint(&o, "gears", 1, 16, &g), PT_E_RANGE, "/gears: expected an integer in [1, 16], got 2.5");
    static const char *const modes[] = {"eco", "sport"};
    int m;
    CHECK_ERR(pt__jenum(&o, "mode", modes, 2, &m), PT_E_RANGE,
              "/mode: expected one of \"eco\", \"sport\", got \"fast\"");
    pt_jobj sub;
    CHECK_OK(pt__jobj_child(&sub, &o, "sub", true, NULL));
    CHECK_ERR(pt__jnum(&sub, "x_m", PT_ANY, &d), PT_E_SCHEMA, "/sub/x_m: expected a finite number, got true");
    CHECK_OK(pt__jnum(&o, "ok_kg", PT_GT(0), &d));
    CHECK(d == 1200.0);
    cJSON_Delete(doc);
}

static void test_matrix_shapes(void)
{
    cJSON *doc = parse("{\"m\": [[1, 2], [3, 4], [5]], \"n\": [[1, 2]], \"s\": [1, \"a\"]}");
    pt_jobj o;
    CHECK_OK(pt__jobj_open(&o, doc, "/engine"));
    double *m;
    CHECK_ERR(pt__jmatrix(&o, "m", 3, "speed_rad_s", 2, "torque_nm", PT_ANY, &m), PT_E_SCHEMA,
              "/engine/m/2: expected 2 numbers (one per torque_nm point), got 1");
    CHECK_ERR(pt__jmatrix(&o, "n", 3, "speed_rad_s", 2, "torque_nm", PT_ANY, &m), PT_E_SCHEMA,
              "/engine/n: expected 3 rows (one per speed_rad_s point), got 1");
    double *v;
    size_t n;
    CHECK_ERR(pt__jarr(&o, "s", PT_ANY, 0, 0, &v, &n), PT_E_SCHEMA, "/engine/s/1: expected a finite number, got a string");
    cJSON_Delete(doc);
}

static void test_unknown_and_duplicate_keys(void)
{
    cJSON *doc = parse("{\"mas_kg\": 1, \"drag_coefficient\": 0.3, \"speed_note\": \"fine\", \"source\": {}}");
    pt_jobj o;
    double d;
    CHECK_OK(pt__jobj_open(&o, doc, "/vehicle"));
    CHECK_OK(pt__jnum_opt(&o, "mass_kg", PT_GT(0), 1000, &d));
    CHECK_OK(pt__jnum(&o, "drag_coefficient", PT_GT(0), &d));
    CHECK_ERR(pt__jobj_finish(&o), PT_E_SCHEMA, "/vehicle/mas_kg: unknown key (did you mean \"mass_kg\"?)");
    cJSON_Delete(doc);

    doc = parse("{\"zzz\": 1}");
    CHECK_OK(pt__jobj_open(&o, doc, ""));
    CHECK_OK(pt__jnum_opt(&o, "mass_kg", PT_GT(0), 1000, &d));
    CHECK_ERR(pt__jobj_finish(&o), PT_E_SCHEMA, "/zzz: unknown key (expected one of: mass_kg)");
    cJSON_Delete(doc);

    doc = parse("{\"a\": 1, \"a\": 2}");
    CHECK_OK(pt__jobj_open(&o, doc, ""));
    CHECK_OK(pt__jnum(&o, "a", PT_ANY, &d));
    CHECK_ERR(pt__jobj_finish(&o), PT_E_SCHEMA, "/a: duplicate key");
    cJSON_Delete(doc);

    doc = parse("[1]");
    CHECK_ERR(pt__jobj_open(&o, doc, ""), PT_E_SCHEMA, "(root): expected an object, got an array");
    cJSON_Delete(doc);

    doc = parse("{\"a/b~c\": 1}");
    CHECK_OK(pt__jobj_open(&o, doc, ""));
    CHECK_ERR(pt__jobj_finish(&o), PT_E_SCHEMA, "/a~1b~0c: unknown key (expected one of: no keys)");
    cJSON_Delete(doc);
}

static void test_writer_round_trip_and_locale(void)
{
    /* Under a locale with a decimal comma (if installed) numbers still parse
     * and print with a point. */
    const char *loc = setlocale(LC_ALL, "de_DE.UTF-8");
    cJSON *doc = parse("{\"x\": 0.1, \"y\": 1.5e-7}");
    pt_jobj o;
    double x, y;
    CHECK_OK(pt__jobj_open(&o, doc, ""));
    CHECK_OK(pt__jnum(&o, "x", PT_ANY, &x));
    CHECK_OK(pt__jnum(&o, "y", PT_ANY, &y));
    CHECK(x == 0.1 && y == 1.5e-7);
    cJSON_Delete(doc);
    cJSON *w = cJSON_CreateObject();
    bool ok = pt__jw_num(w, "x", 0.1);
    ok = ok && pt__jw_num(w, "third", 1.0 / 3.0);
    char buf[256];
    size_t needed;
    CHECK_OK(pt__json_emit(w, ok, buf, sizeof buf, &needed));
    CHECK(strstr(buf, "0.1,") != NULL || strstr(buf, "0.1\n") != NULL);
    CHECK(strstr(buf, "0.3333333333333333") != NULL);
    doc = parse(buf);
    CHECK(cJSON_GetObjectItem(doc, "third")->valuedouble == 1.0 / 3.0);
    cJSON_Delete(doc);
    char small[4];
    CHECK_ERR(pt__copy_out("hello", small, sizeof small, &needed), PT_E_BUFFER_TOO_SMALL,
              "buffer of 4 bytes is too small: 6 needed");
    CHECK(needed == 6);
    if (loc) setlocale(LC_ALL, "C");
}

/* An array longer than the library's limit is refused, not allocated. */
static void test_enormous_array(void)
{
    size_t n = PT_JSON_ARRAY_MAX + 1, len = 16 + 2 * n;
    char *text = malloc(len);
    size_t k = (size_t)snprintf(text, len, "{\"a\": [");
    for (size_t i = 0; i < n; ++i) {
        text[k++] = '0';
        text[k++] = i + 1 < n ? ',' : ']';
    }
    text[k++] = '}';
    /* the document's values are counted before parsing (issue 20 item 10) */
    cJSON *doc = NULL;
    CHECK_ERR(pt__json_parse(&doc, text, k), PT_E_LIMIT, "JSON: document of 4194307 values, more than the limit of 4194304");
    CHECK(doc == NULL);
    free(text);
}

int main(void)
{
    test_enormous_array();
    test_syntax_errors();
    test_getters();
    test_matrix_shapes();
    test_unknown_and_duplicate_keys();
    test_writer_round_trip_and_locale();
    return pt_test_done("test_json");
}
