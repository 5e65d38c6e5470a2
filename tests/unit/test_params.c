/* One parameter scheme (powertrain/param.h): every family's table against
 * the enum of its header (the X-macro lists expanded here), names and ids
 * unique and found by pt_param_lookup, bounds ordered and defaults inside
 * them; and for every settable entry, through the object's own setter:
 * the bounds accepted, values just outside refused with a message naming
 * the parameter, integers and NaN as the flags say, and the defaults the
 * object starts with equal to the table's. A parameter added to a list
 * without bounds, or a setter that skips the table, fails here. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "analysis/sim.h"
#include "pt_test.h"

/* ---- the tables against the headers ------------------------------------------ */

static void check_id(pt_param_family f, const char *symbol, int32_t value)
{
    int32_t id = -12345;
    pt_clear_error();
    pt_status s = pt_param_lookup(&id, f, symbol);
    CHECK(s == PT_OK && id == value);
    if (s != PT_OK || id != value)
        fprintf(stderr, "  family %s: %s = %d, table %d (%s)\n", pt_param_family_name(f), symbol, (int)value, (int)id,
                pt_last_error());
}

#define ID_P_(e, v, name, unit, lo, hi, flags, def, doc) check_id(fam, #e, e), ++n;
#define ID_I_(e, v, name, unit, doc) check_id(fam, #e, e), ++n;
#define FAMILY_(family, list, X)                          \
    do {                                                  \
        pt_param_family fam = family;                     \
        size_t n = 0;                                     \
        list(X)                                           \
        CHECK(pt_param_count(fam) == n);                  \
        ++families;                                       \
    } while (0)

static void tables_match_headers(void)
{
    int families = 0;
    FAMILY_(PT_FAMILY_DP_PARAM, PT_DP_PARAM_LIST, ID_P_);
    FAMILY_(PT_FAMILY_DPMODEL_PARAM, PT_DPMODEL_PARAM_LIST, ID_P_);
    FAMILY_(PT_FAMILY_DPMODEL_FIGURE, PT_DPMODEL_FIGURE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_DPMODEL_SERIES, PT_DPMODEL_SERIES_LIST, ID_I_);
    FAMILY_(PT_FAMILY_SIZING_PARAM, PT_SIZING_PARAM_LIST, ID_P_);
    FAMILY_(PT_FAMILY_SIZING_FIELD, PT_SIZING_FIELD_LIST, ID_I_);
    FAMILY_(PT_FAMILY_SIZING_SENSITIVITY, PT_SIZING_SENSITIVITY_LIST, ID_I_);
    FAMILY_(PT_FAMILY_SIM_PARAM, PT_SIM_PARAM_LIST, ID_P_);
    FAMILY_(PT_FAMILY_SIM_INPUT, PT_SIM_INPUT_LIST, ID_P_);
    FAMILY_(PT_FAMILY_SIM_OUTPUT, PT_SIM_OUTPUT_LIST, ID_I_);
    FAMILY_(PT_FAMILY_SIM_SUMMARY, PT_SIM_SUMMARY_LIST, ID_I_);
    FAMILY_(PT_FAMILY_BACKWARD_CHANNEL, PT_BACKWARD_CHANNEL_LIST, ID_I_);
    FAMILY_(PT_FAMILY_BACKWARD_FIGURE, PT_BACKWARD_FIGURE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_BATCH_COLUMN, PT_BATCH_COLUMN_LIST, ID_I_);
    FAMILY_(PT_FAMILY_OP_CHANNEL, PT_OP_CHANNEL_LIST, ID_I_);
    FAMILY_(PT_FAMILY_BATTERY_PARAM, PT_BATTERY_PARAM_LIST, ID_I_);
    FAMILY_(PT_FAMILY_MOTOR_PARAM, PT_MOTOR_PARAM_LIST, ID_I_);
    FAMILY_(PT_FAMILY_CYCLE_FIGURE, PT_CYCLE_FIGURE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_CYCLE_COLUMN, PT_CYCLE_COLUMN_LIST, ID_I_);
    FAMILY_(PT_FAMILY_OP_MODE, PT_OP_MODE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_OP_REASON, PT_OP_REASON_LIST, ID_I_);
    FAMILY_(PT_FAMILY_BACKWARD_PARAM, PT_BACKWARD_PARAM_LIST, ID_P_);
    FAMILY_(PT_FAMILY_BACKWARD_FTP, PT_BACKWARD_FTP_LIST, ID_I_);
    FAMILY_(PT_FAMILY_DP_HANDLING, PT_DP_HANDLING_LIST, ID_I_);
    FAMILY_(PT_FAMILY_ARCHITECTURE, PT_ARCHITECTURE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_DRIVE_MODE, PT_DRIVE_MODE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_PERF_CURVE, PT_PERF_CURVE_LIST, ID_I_);
    FAMILY_(PT_FAMILY_PERF_MATCH, PT_PERF_MATCH_LIST, ID_I_);
    FAMILY_(PT_FAMILY_DP_GRID, PT_DP_GRID_LIST, ID_I_);
    FAMILY_(PT_FAMILY_VEHICLE_PARAM, PT_VEHICLE_PARAM_LIST, ID_I_);
    CHECK(families == PT_FAMILY_COUNT);
    /* the counts the headers state agree with the lists */
    CHECK(pt_param_count(PT_FAMILY_SIM_PARAM) == PT_SIM_P_COUNT);
    CHECK(pt_param_count(PT_FAMILY_SIM_INPUT) == PT_SIM_IN_COUNT);
    CHECK(pt_param_count(PT_FAMILY_SIM_OUTPUT) == PT_SIM_OUT_COUNT);
    CHECK(pt_param_count(PT_FAMILY_SIM_SUMMARY) == PT_SIM_SUM_COUNT);
    CHECK(pt_param_count(PT_FAMILY_BACKWARD_CHANNEL) == PT_BW_CHANNEL_COUNT);
    CHECK(pt_param_count(PT_FAMILY_BACKWARD_FIGURE) == PT_BWF_FIGURE_COUNT);
    CHECK(pt_param_count(PT_FAMILY_DPMODEL_FIGURE) == PT_DPM_FIGURE_COUNT);
    CHECK(pt_param_count(PT_FAMILY_SIZING_FIELD) == PT_SZ_FIELD_COUNT);
    CHECK(pt_param_count(PT_FAMILY_SIZING_SENSITIVITY) == PT_SZ_SENS_COUNT);
    CHECK(pt_param_count(PT_FAMILY_BATCH_COLUMN) == PT_BATCH_COLUMN_COUNT);
    CHECK(pt_param_count(PT_FAMILY_OP_CHANNEL) == PT_OP_CHANNEL_COUNT);
    /* the per-object name functions are the same tables */
    for (int32_t k = 0; k < PT_SIM_P_COUNT; ++k) CHECK(strcmp(pt_sim_param_name(k), pt_param_name(PT_FAMILY_SIM_PARAM, (size_t)k)) == 0);
    for (int32_t k = 0; k < PT_BWF_FIGURE_COUNT; ++k)
        CHECK(strcmp(pt_backward_figure_name(k), pt_param_name(PT_FAMILY_BACKWARD_FIGURE, (size_t)k)) == 0);
    for (int32_t k = 0; k < PT_BW_CHANNEL_COUNT; ++k)
        CHECK(strcmp(pt_backward_channel_name(k), pt_param_name(PT_FAMILY_BACKWARD_CHANNEL, (size_t)k)) == 0);
    for (int32_t k = 0; k < PT_BATCH_COLUMN_COUNT; ++k)
        CHECK(strcmp(pt_batch_column_name(k), pt_param_name(PT_FAMILY_BATCH_COLUMN, (size_t)k)) == 0);
}

static int in_bounds(double x, double lo, double hi, int32_t flags)
{
    return ((flags & PT_PARAM_LO_OPEN) ? x > lo : x >= lo) && x <= hi;
}

/* names, symbols and ids unique; every entry documented; look-ups */
static void tables_consistent(void)
{
    for (int f = 0; f < PT_FAMILY_COUNT; ++f) {
        const pt_param_family fam = (pt_param_family)f;
        const size_t n = pt_param_count(fam);
        CHECK(n > 0 && pt_param_family_name(fam) != NULL);
        for (size_t i = 0; i < n; ++i) {
            int32_t id, flags, got;
            double lo, hi, def;
            CHECK_OK(pt_param_describe(&id, &lo, &hi, &def, &flags, fam, i));
            const char *name = pt_param_name(fam, i), *sym = pt_param_symbol(fam, i);
            CHECK(name && sym && pt_param_unit(fam, i) && pt_param_doc(fam, i) && *pt_param_doc(fam, i));
            CHECK(strncmp(sym, "PT_", 3) == 0 && *name && strchr(name, ' ') == NULL);
            CHECK_OK(pt_param_lookup(&got, fam, name));
            CHECK(got == id);
            for (size_t j = 0; j < i; ++j) {
                int32_t id_j;
                CHECK_OK(pt_param_describe(&id_j, NULL, NULL, NULL, NULL, fam, j));
                CHECK(id_j != id && strcmp(pt_param_name(fam, j), name) != 0 &&
                      strcmp(pt_param_symbol(fam, j), sym) != 0);
            }
            if (flags & PT_PARAM_SETTABLE) {
                /* bounds: ordered, not NaN; the default inside them or derived (NaN) */
                CHECK(!isnan(lo) && !isnan(hi) && lo <= hi && lo < INFINITY && hi > -INFINITY);
                CHECK(isnan(def) || in_bounds(def, lo, hi, flags));
                CHECK(isnan(def) || !(flags & PT_PARAM_INTEGER) || def == floor(def));
            } else {
                CHECK(isnan(lo) && isnan(hi) && isnan(def) && flags == 0);
            }
        }
        CHECK(pt_param_describe(NULL, NULL, NULL, NULL, NULL, fam, n) == PT_E_NOT_FOUND &&
              strstr(pt_last_error(), "pt_param_describe: index") != NULL);
        CHECK(pt_param_name(fam, n) == NULL && pt_param_symbol(fam, n) == NULL);
    }
    int32_t id;
    CHECK(pt_param_count((pt_param_family)PT_FAMILY_COUNT) == 0 && pt_param_count((pt_param_family)-1) == 0);
    CHECK(pt_param_name((pt_param_family)PT_FAMILY_COUNT, 0) == NULL);
    CHECK(pt_param_describe(&id, NULL, NULL, NULL, NULL, (pt_param_family)99, 0) == PT_E_INVALID_ARG);
    CHECK(pt_param_lookup(NULL, PT_FAMILY_DP_PARAM, "threads") == PT_E_INVALID_ARG);
    CHECK_OK(pt_param_lookup(&id, PT_FAMILY_DPMODEL_PARAM, "PT_DPM_THREADS"));
    CHECK(id == PT_DPM_THREADS);
    CHECK(pt_param_lookup(&id, PT_FAMILY_DPMODEL_PARAM, "no_such") == PT_E_NOT_FOUND);
    CHECK(strstr(pt_last_error(), "no dpmodel_param named \"no_such\"") != NULL &&
          strstr(pt_last_error(), "\"soc_points\"") != NULL);
    CHECK_ERR(pt_param_check_value(PT_FAMILY_DP_PARAM, PT_DP_THREADS, 0), PT_E_RANGE,
              "PT_DP_THREADS: expected an integer in [1, 64], got 0");
    CHECK_ERR(pt_param_check_value(PT_FAMILY_DPMODEL_FIGURE, PT_DPM_FUEL_G, 1), PT_E_INVALID_ARG,
              "pt_param_check_value: unknown parameter 0");
    CHECK_ERR(pt_param_check_value(PT_FAMILY_SIM_PARAM, PT_SIM_P_DT, 0), PT_E_RANGE,
              "simulation: parameter dt_s: expected a number in (0, 1], got 0");
}

/* The FMU's descriptions of the simulation's variables (lib/analysis/sim.c)
 * carry the same units and texts as the lists. */
static void sim_docs_agree(pt_param_family fam, const pt_sim_var_doc *docs, size_t n)
{
    CHECK(pt_param_count(fam) == n);
    for (size_t k = 0; k < n && k < pt_param_count(fam); ++k) {
        CHECK(strcmp(docs[k].unit, pt_param_unit(fam, k)) == 0 && strcmp(docs[k].description, pt_param_doc(fam, k)) == 0);
        if (strcmp(docs[k].unit, pt_param_unit(fam, k)) != 0) fprintf(stderr, "  %s: unit differs\n", pt_param_symbol(fam, k));
    }
}

/* ---- every bound through the object's own setter ------------------------------ */

typedef pt_status (*setter_fn)(void *obj, int32_t id, double value);
typedef pt_status (*getter_fn)(double *out, void *obj, int32_t id);

static pt_status dp_set(void *o, int32_t id, double v) { return pt_dp_set_param(o, (pt_dp_param)id, v); }
static pt_status dp_get(double *out, void *o, int32_t id) { return pt_dp_get_param(out, o, (pt_dp_param)id); }
static pt_status dpm_set(void *o, int32_t id, double v) { return pt_dpmodel_set_param(o, (pt_dpmodel_param)id, v); }
static pt_status dpm_get(double *out, void *o, int32_t id) { return pt_dpmodel_get_param(out, o, (pt_dpmodel_param)id); }
static pt_status sz_set(void *o, int32_t id, double v) { return pt_sizing_set_param(o, (pt_sizing_param)id, v); }
static pt_status sz_get(double *out, void *o, int32_t id) { return pt_sizing_get_param(out, o, (pt_sizing_param)id); }
static pt_status sim_set(void *o, int32_t id, double v) { return pt_sim_set_param(o, (pt_sim_param)id, v); }
static pt_status sim_get(double *out, void *o, int32_t id) { return pt_sim_get_param(out, o, (pt_sim_param)id); }
static pt_status in_set(void *o, int32_t id, double v) { return pt_sim_set_input(o, (pt_sim_input)id, v); }
static pt_status in_get(double *out, void *o, int32_t id) { return pt_sim_get_input(out, o, (pt_sim_input)id); }
static pt_status bw_set(void *o, int32_t id, double v) { return pt_backward_set_param(o, (pt_backward_param)id, v); }
static pt_status bw_get(double *out, void *o, int32_t id) { return pt_backward_get_param(out, o, (pt_backward_param)id); }

static int refused_naming(pt_status s, const char *label)
{
    return s == PT_E_RANGE && strstr(pt_last_error(), label) != NULL;
}

static void report(const char *what, const char *sym, double v)
{
    fprintf(stderr, "  %s: %s at %.17g (%s)\n", what, sym, v, pt_last_error());
}

/* The object's defaults as the table states them, then every bound; an id
 * not in the table is refused, so no parameter escapes the table. */
static int bounds_enforced(pt_param_family fam, void *obj, setter_fn set, getter_fn get, int by_name)
{
    int tested = 0;
    for (int32_t id = -2; id < 40; ++id) {
        int listed = 0;
        for (size_t i = 0; i < pt_param_count(fam); ++i) {
            int32_t id_i;
            CHECK_OK(pt_param_describe(&id_i, NULL, NULL, NULL, NULL, fam, i));
            listed |= id_i == id;
        }
        if (listed) continue;
        pt_status s = set(obj, id, 0.0);
        CHECK(s == PT_E_INVALID_ARG || s == PT_E_NOT_FOUND);
        if (s != PT_E_INVALID_ARG && s != PT_E_NOT_FOUND) report("an id outside the table accepted", "", id);
    }
    for (size_t i = 0; i < pt_param_count(fam); ++i) {
        int32_t id, flags;
        double lo, hi, def, now;
        CHECK_OK(pt_param_describe(&id, &lo, &hi, &def, &flags, fam, i));
        CHECK(flags & PT_PARAM_SETTABLE);
        const char *sym = pt_param_symbol(fam, i), *label = by_name ? pt_param_name(fam, i) : sym;
        CHECK_OK(get(&now, obj, id));
        if (!isnan(def)) {
            CHECK(now == def);
            if (now != def) report("default differs from the table", sym, now);
        }
        const int narrowed = flags & PT_PARAM_NARROWED, integer = flags & PT_PARAM_INTEGER;
        const int lo_open = flags & PT_PARAM_LO_OPEN;
        /* the bounds themselves (where the object does not narrow them) */
        if (isfinite(lo) && !narrowed) {
            double v = lo_open ? (integer ? lo + 1 : lo + fmax(1e-9, fabs(lo) * 1e-9)) : lo;
            CHECK_OK(set(obj, id, v));
        }
        if (isfinite(hi) && !narrowed) CHECK_OK(set(obj, id, hi));
        /* just outside */
        if (isfinite(lo)) {
            double v = lo_open ? lo : (integer ? lo - 1 : lo - fmax(1e-9, fabs(lo) * 1e-9));
            pt_status s = set(obj, id, v);
            CHECK(refused_naming(s, label));
            if (!refused_naming(s, label)) report("below the bound accepted or not named", sym, v);
        }
        if (isfinite(hi)) {
            double v = integer ? hi + 1 : hi + fmax(1e-9, fabs(hi) * 1e-9);
            pt_status s = set(obj, id, v);
            CHECK(refused_naming(s, label));
            if (!refused_naming(s, label)) report("above the bound accepted or not named", sym, v);
        }
        /* an integer takes whole numbers only */
        if (integer && lo + 0.5 <= hi) CHECK(refused_naming(set(obj, id, (isfinite(lo) ? lo : 0) + 0.5), label));
        /* infinities never, NaN as the flag says */
        CHECK(refused_naming(set(obj, id, INFINITY), label) && refused_naming(set(obj, id, -INFINITY), label));
        pt_status s = set(obj, id, NAN);
        CHECK((flags & PT_PARAM_NAN_OK) ? s == PT_OK : refused_naming(s, label));
        /* back to where it was (NaN: derived again), for the next entries */
        CHECK_OK(set(obj, id, (flags & PT_PARAM_NAN_OK) && isnan(def) ? NAN : now));
        ++tested;
    }
    return tested;
}

static pt_powertrain *load(const char *rel)
{
    char path[512];
    snprintf(path, sizeof path, "%s/%s", PT_SOURCE_ROOT, rel);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

static void setters_enforce_tables(void)
{
    pt_dp *dp = NULL;
    CHECK_OK(pt_dp_new(&dp, 10, 3, 1));
    int n_dp = bounds_enforced(PT_FAMILY_DP_PARAM, dp, dp_set, dp_get, 0);
    CHECK_ERR(pt_dp_set_param(dp, (pt_dp_param)99, 1), PT_E_INVALID_ARG, "pt_dp_set_param: unknown parameter 99");
    pt_dp_free(dp);

    pt_powertrain *p2 = load("tests/data/powertrains/p2_simple.json");
    pt_powertrain *hetv = load("examples/vehicles/paper002_hetv.json");
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_dpmodel *m = NULL;
    CHECK_OK(pt_dpmodel_new(&m, p2, c));
    int n_dpm = bounds_enforced(PT_FAMILY_DPMODEL_PARAM, m, dpm_set, dpm_get, 0);
    double v;
    CHECK_ERR(pt_dpmodel_set_param(m, PT_DPM_RESERVED_14, 0), PT_E_INVALID_ARG,
              "pt_dpmodel_set_param: unknown parameter 14");
    CHECK_ERR(pt_dpmodel_get_param(&v, m, PT_DPM_RESERVED_14), PT_E_INVALID_ARG,
              "pt_dpmodel_get_param: unknown parameter 14");
    pt_dpmodel_free(m);

    pt_sizing *s = NULL;
    CHECK_OK(pt_sizing_new(&s, hetv, c));
    int n_sz = bounds_enforced(PT_FAMILY_SIZING_PARAM, s, sz_set, sz_get, 0);
    pt_sizing_free(s);

    pt_backward *bw = NULL;
    CHECK_OK(pt_backward_new(&bw, p2));
    int n_bw = bounds_enforced(PT_FAMILY_BACKWARD_PARAM, bw, bw_set, bw_get, 1);
    pt_backward_free(bw);

    pt_sim *sim = NULL;
    CHECK_OK(pt_sim_new(&sim, p2));
    CHECK_OK(pt_sim_setup(sim));
    int n_sim = bounds_enforced(PT_FAMILY_SIM_PARAM, sim, sim_set, sim_get, 1);
    CHECK_OK(pt_sim_initialise(sim));
    int n_in = bounds_enforced(PT_FAMILY_SIM_INPUT, sim, in_set, in_get, 1);
    /* narrowed by the object: p2_simple's gears, a hybrid's modes */
    CHECK(pt_sim_set_input(sim, PT_SIM_IN_GEAR, 0.5) == PT_E_RANGE && pt_sim_set_input(sim, PT_SIM_IN_GEAR, 99) == PT_E_RANGE);
    CHECK_OK(pt_sim_set_input(sim, PT_SIM_IN_GEAR, 2));
    CHECK_OK(pt_sim_set_input(sim, PT_SIM_IN_MODE, 2));
    pt_sim_free(sim);

    printf("bounds enforced through the setters: dp %d, dpmodel %d, sizing %d, backward %d, sim %d, sim inputs %d "
           "entries\n", n_dp, n_dpm, n_sz, n_bw, n_sim, n_in);
    CHECK(n_dp == (int)pt_param_count(PT_FAMILY_DP_PARAM) && n_in == PT_SIM_IN_COUNT);
    pt_cycle_free(c);
    pt_powertrain_free(p2);
    pt_powertrain_free(hetv);
}

int main(void)
{
    tables_match_headers();
    tables_consistent();
    sim_docs_agree(PT_FAMILY_SIM_PARAM, pt__sim_param_docs, PT_SIM_P_COUNT);
    sim_docs_agree(PT_FAMILY_SIM_INPUT, pt__sim_input_docs, PT_SIM_IN_COUNT);
    sim_docs_agree(PT_FAMILY_SIM_OUTPUT, pt__sim_output_docs, PT_SIM_OUT_COUNT);
    setters_enforce_tables();
    return pt_test_done("params");
}
