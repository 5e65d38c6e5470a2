/* Tables from JSON documents ("table1d", "table2d"). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/json.h"
#include "core/table.h"
#include "core/table_json.h"

static const char *const policy_names[] = {"clamp", "linear", "refuse"};

static pt_status read_type(pt_jobj *o, const char *type)
{
    const char *t;
    pt_status s = pt__jstr_opt(o, "type", type, &t);
    if (s == PT_OK && strcmp(t, type) != 0)
        return pt__error(PT_E_SCHEMA, "/type: expected \"%s\", got \"%.40s\"", type, t);
    return s;
}

pt_status pt__tab1_from_doc(pt_tab1 *t, const cJSON *doc)
{
    pt_jobj o;
    double *x = NULL, *y = NULL;
    size_t nx = 0;
    int policy = PT_EXTRAP_CLAMP;
    pt_status s = pt__jobj_open(&o, doc, "");
    if (s == PT_OK) s = read_type(&o, "table1d");
    if (s == PT_OK) s = pt__jaxis(&o, "x", PT_ANY, &x, &nx);
    if (s == PT_OK) s = pt__jvec(&o, "y", nx, "x", PT_ANY, &y);
    if (s == PT_OK) s = pt__jenum_opt(&o, "extrapolation", policy_names, 3, PT_EXTRAP_CLAMP, &policy);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    if (s == PT_OK) s = pt__tab1_init(t, x, y, nx, (pt_extrapolation)policy, "/x");
    free(x);
    free(y);
    return s;
}

pt_status pt__tab2_from_doc(pt_tab2 *t, const cJSON *doc)
{
    pt_jobj o;
    double *x = NULL, *y = NULL, *z = NULL;
    size_t nx = 0, ny = 0;
    int policy = PT_EXTRAP_CLAMP;
    pt_status s = pt__jobj_open(&o, doc, "");
    if (s == PT_OK) s = read_type(&o, "table2d");
    if (s == PT_OK) s = pt__jaxis(&o, "x", PT_ANY, &x, &nx);
    if (s == PT_OK) s = pt__jaxis(&o, "y", PT_ANY, &y, &ny);
    if (s == PT_OK) s = pt__jmatrix(&o, "z", nx, "x", ny, "y", PT_ANY, &z);
    if (s == PT_OK) s = pt__jenum_opt(&o, "extrapolation", policy_names, 3, PT_EXTRAP_CLAMP, &policy);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    if (s == PT_OK) s = pt__tab2_init(t, x, nx, y, ny, z, (pt_extrapolation)policy, "/z");
    free(x);
    free(y);
    free(z);
    return s;
}

pt_status pt__table_describe(char *line, size_t cap, const cJSON *doc)
{
    const cJSON *type = cJSON_GetObjectItemCaseSensitive(doc, "type");
    char a[32], b[32];
    if (strcmp(type->valuestring, "table1d") == 0) {
        pt_tab1 t;
        pt_status s = pt__tab1_from_doc(&t, doc);
        if (s != PT_OK) return s;
        snprintf(line, cap, "table1d: %zu points, x in [%s, %s], %s outside", t.x.n, pt__fmt_double(a, pt__axis_lo(&t.x)),
                 pt__fmt_double(b, pt__axis_hi(&t.x)), policy_names[t.policy]);
        pt__tab1_free(&t);
        return PT_OK;
    }
    pt_tab2 t;
    pt_status s = pt__tab2_from_doc(&t, doc);
    if (s != PT_OK) return s;
    snprintf(line, cap, "table2d: %zu x %zu points, %s outside", t.x.n, t.y.n, policy_names[t.policy]);
    pt__tab2_free(&t);
    return PT_OK;
}
