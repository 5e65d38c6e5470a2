/* The hybrid and BEV variants of the spec-sheet builder
 * (lib/powertrain/spec_sheet.c, "powertrain": "hybrid" | "bev"): the
 * requested motor power, usable battery energy and top speed checked by
 * hand against the built components; both run UDDS and HWFET backward
 * without a miss and with a closed energy audit; a BEV's kWh/100 km inside
 * a band computed by hand from the road load; conventional output
 * unchanged; bad inputs and warnings with their exact messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "core/json.h"
#include "pt_test.h"

#define PI 3.14159265358979323846

#define ROAD "\"type\": \"spec_sheet\", \"coast_down\": {\"a_n\": 130, \"b_n_s_m\": 1.0, \"c_n_s2_m2\": 0.42}"
#define BEV ROAD ", \"name\": \"B\", \"powertrain\": \"bev\", \"test_mass_kg\": 2000, \"tyre\": \"235/45R18\"," \
                 " \"drive\": \"rear\", \"motor_peak_power_kw\": 150, \"battery_usable_kwh\": 60"
#define ENGINE                                                                                                 \
    "\"rated_power_w\": 110000, \"displacement_l\": 2.5, \"transmission\": \"dct\", \"gears\": 6,"             \
    " \"axle_ratio\": 3.3, \"nv_ratio_rpm_per_mph\": 27, \"engine_technology\": \"atkinson_si\""
#define HEV ROAD ", \"name\": \"H\", \"powertrain\": \"hybrid\", \"test_mass_kg\": 1700, " ENGINE \
                 ", \"motor_peak_power_kw\": 40, \"battery_usable_kwh\": 1.5"

static char *doc_text(const char *body)
{
    char js[2048];
    snprintf(js, sizeof js, "{%s}", body);
    size_t needed = 0;
    if (pt_spec_to_powertrain_json(NULL, 0, &needed, js, strlen(js)) != PT_E_BUFFER_TOO_SMALL) {
        fprintf(stderr, "%s\n", pt_last_error());
        CHECK(false);
        return NULL;
    }
    char *text = malloc(needed);
    CHECK_OK(pt_spec_to_powertrain_json(text, needed, NULL, js, strlen(js)));
    return text;
}

static cJSON *build(const char *body)
{
    char *text = doc_text(body);
    cJSON *doc = NULL;
    if (text) CHECK_OK(pt__json_parse(&doc, text, strlen(text)));
    free(text);
    return doc;
}

static const cJSON *item(const cJSON *doc, const char *a, const char *b)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(doc, a);
    return b ? cJSON_GetObjectItemCaseSensitive(x, b) : x;
}

static pt_motor *motor_of(const cJSON *doc)
{
    char *t = cJSON_PrintUnformatted(item(doc, "motor", NULL));
    pt_motor *m = NULL;
    CHECK_OK(pt_motor_new_from_json(&m, t, strlen(t)));
    cJSON_free(t);
    return m;
}

static double motor_param(const cJSON *doc, pt_motor_param_id id)
{
    pt_motor *m = motor_of(doc);
    double x = NAN;
    if (m) CHECK_OK(pt_motor_param(&x, m, id));
    pt_motor_free(m);
    return x;
}

/* Usable energy of the built battery by hand: 3600 Q ∫ Voc ds over its SOC
 * window, trapezoids of 0.001 (exact: the Voc table's knots 0, 0.1, 0.2,
 * 0.4, 0.6, 0.8, 1 lie on the grid and Voc is linear between them), with Q
 * and Voc read pointwise from the battery (not pt_battery_energy, which the
 * builder uses). Wh. */
static double usable_wh(const cJSON *doc)
{
    char *t = cJSON_PrintUnformatted(item(doc, "battery", NULL));
    pt_battery *b = NULL;
    CHECK_OK(pt_battery_new_from_json(&b, t, strlen(t)));
    cJSON_free(t);
    if (!b) return NAN;
    double q, lo, hi, sum = 0.0, v0, v1;
    CHECK_OK(pt_battery_param(&q, b, PT_BATTERY_CAPACITY_AH));
    CHECK_OK(pt_battery_param(&lo, b, PT_BATTERY_SOC_MIN));
    CHECK_OK(pt_battery_param(&hi, b, PT_BATTERY_SOC_MAX));
    int n = (int)lround((hi - lo) / 0.001);
    for (int k = 0; k < n; ++k) {
        CHECK_OK(pt_battery_open_circuit(&v0, NULL, NULL, b, lo + 0.001 * k));
        CHECK_OK(pt_battery_open_circuit(&v1, NULL, NULL, b, lo + 0.001 * (k + 1)));
        sum += 0.5 * (v0 + v1) * 0.001;
    }
    pt_battery_free(b);
    return q * sum;
}

static void test_bev_by_hand(void)
{
    cJSON *doc = build(BEV ", \"top_speed_kmh\": 160");
    if (!doc) return;
    CHECK(strcmp(item(doc, "architecture", NULL)->valuestring, "bev") == 0);
    CHECK(item(doc, "engine", NULL) == NULL && item(doc, "stop_start", NULL) == NULL);
    /* the motor's peak power as requested; the map's 6000 rpm and its
     * peak/continuous ratio 1.2 (30/25 kW) */
    CHECK_REL(motor_param(doc, PT_MOTOR_PEAK_POWER_W), 150e3, 1e-12);
    CHECK_REL(motor_param(doc, PT_MOTOR_CONT_POWER_W), 125e3, 1e-12);
    double w_max = motor_param(doc, PT_MOTOR_MAX_SPEED_RAD_S);
    CHECK_REL(w_max, 6000.0 * PI / 30.0, 1e-12);
    /* usable energy = 60 kWh (within 0.1 %) between SOC 0.05 and 0.95 */
    CHECK_REL(usable_wh(doc), 60e3, 1e-3);
    CHECK(item(doc, "battery", "soc_min")->valuedouble == 0.05 && item(doc, "battery", "soc_max")->valuedouble == 0.95);
    /* 360 V nominal: module Voc at SOC 0.5 = (10.554 + 10.848)/2 = 10.701 V
     * (25 degC row of ESS_LI7): 360 / 10.701 = 33.6 -> 34 modules */
    CHECK(item(doc, "battery", "modules_in_series")->valuedouble == 34);
    /* the reduction puts the motor's maximum speed at 160 km/h: v = w r / i */
    double r = item(doc, "vehicle", "wheel_radius_m")->valuedouble;
    CHECK_REL(r, 0.97 * (0.0254 * 9.0 + 0.235 * 0.45), 1e-14); /* 235/45 R18 */
    double i = cJSON_GetArrayItem(item(doc, "gearbox", "ratios"), 0)->valuedouble;
    CHECK_REL(w_max * r / i * 3.6, 160.0, 1e-12);
    CHECK(cJSON_GetArraySize(item(doc, "gearbox", "ratios")) == 1);
    CHECK(item(doc, "accessories", "electrical_w")->valuedouble == 400.0);
    CHECK(item(doc, "accessories", "mechanical_w") == NULL);
    cJSON_Delete(doc);
    /* the optional fields: a ratio, continuous power, maximum speed, voltage */
    doc = build(BEV ", \"reduction_ratio\": 9.0, \"motor_continuous_power_w\": 130000, \"motor_max_speed_rpm\": 15000,"
                    " \"battery_voltage_v\": 800");
    if (!doc) return;
    CHECK(cJSON_GetArrayItem(item(doc, "gearbox", "ratios"), 0)->valuedouble == 9.0);
    CHECK_REL(motor_param(doc, PT_MOTOR_PEAK_POWER_W), 150e3, 1e-12);
    CHECK_REL(motor_param(doc, PT_MOTOR_CONT_POWER_W), 130e3, 1e-12);
    CHECK_REL(motor_param(doc, PT_MOTOR_MAX_SPEED_RAD_S), 15000.0 * PI / 30.0, 1e-12);
    CHECK(item(doc, "battery", "modules_in_series")->valuedouble == 75); /* 800 / 10.701 = 74.8 */
    CHECK_REL(usable_wh(doc), 60e3, 1e-3);
    cJSON_Delete(doc);
}

static void test_hybrid_by_hand(void)
{
    cJSON *doc = build(HEV);
    if (!doc) return;
    CHECK(strcmp(item(doc, "architecture", NULL)->valuestring, "p2") == 0);
    CHECK(strcmp(item(doc, "engine", "technology")->valuestring, "atkinson_si") == 0);
    CHECK_REL(motor_param(doc, PT_MOTOR_PEAK_POWER_W), 40e3, 1e-12);
    /* the motor turns with the engine: at least its maximum speed, 1.1 x rated */
    pt_powertrain *p = NULL;
    char js[2048];
    snprintf(js, sizeof js, "{%s}", HEV);
    CHECK_OK(pt_powertrain_new_from_spec_json(&p, js, strlen(js)));
    CHECK(motor_param(doc, PT_MOTOR_MAX_SPEED_RAD_S) >= 6000.0 * PI / 30.0);
    pt_powertrain_free(p);
    CHECK_REL(usable_wh(doc), 1.5e3, 1e-3);
    CHECK(item(doc, "battery", "soc_min")->valuedouble == 0.3 && item(doc, "battery", "soc_max")->valuedouble == 0.8);
    CHECK(item(doc, "battery", "modules_in_series")->valuedouble == 23); /* 250 / 10.701 = 23.4 */
    CHECK(strcmp(item(doc, "control", "strategy")->valuestring, "rule_based") == 0);
    CHECK(cJSON_IsTrue(item(doc, "stop_start", NULL)));
    CHECK(item(doc, "gearbox", "torque_converter") == NULL);
    CHECK(cJSON_GetArraySize(item(doc, "gearbox", "ratios")) == 6);
    cJSON_Delete(doc);
    /* an automatic or a CVT: the clutch replaces the converter, a CVT runs stepped */
    doc = build(ROAD ", \"powertrain\": \"hybrid\", \"test_mass_kg\": 1700, \"rated_power_w\": 110000,"
                     " \"displacement_l\": 2.5, \"transmission\": \"cvt\", \"axle_ratio\": 3.3, \"nv_ratio_rpm_per_mph\": 27,"
                     " \"motor_peak_power_kw\": 40, \"battery_usable_kwh\": 1.5");
    if (!doc) return;
    CHECK(item(doc, "gearbox", "torque_converter") == NULL && item(doc, "gearbox", "cvt") == NULL);
    CHECK(cJSON_GetArraySize(item(doc, "gearbox", "ratios")) == 12);
    cJSON_Delete(doc);
}

/* Positive and negative wheel energy of the road load by hand over the
 * cycle's steps (mean speed and acceleration of each step), J: F = A + B v
 * + C v^2 + (m + J_w / r^2) a. */
static void wheel_energy(const pt_cycle *c, double m_eff, double *pos, double *neg)
{
    *pos = *neg = 0.0;
    double t0, v0, t1, v1;
    size_t n = pt_cycle_sample_count(c);
    for (size_t k = 0; k + 1 < n; ++k) {
        CHECK_OK(pt_cycle_sample(&t0, &v0, NULL, c, k));
        CHECK_OK(pt_cycle_sample(&t1, &v1, NULL, c, k + 1));
        double dt = t1 - t0, v = 0.5 * (v0 + v1), a = (v1 - v0) / dt;
        double f = v > 0.0 ? 130.0 + 1.0 * v + 0.42 * v * v + m_eff * a : 0.0, e = f * v * dt;
        if (e > 0.0) *pos += e;
        else *neg += e;
    }
}

static void run(pt_powertrain *p, const char *cycle, double *fig, const pt_backward_figure_id *ids, int n)
{
    pt_backward *b = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_backward_new(&b, p));
    CHECK_OK(pt_cycle_new_builtin(&c, cycle));
    if (b && c) {
        CHECK_OK(pt_backward_run(b, c, -1.0, 0));
        double misses, audit;
        CHECK_OK(pt_backward_figure(&misses, b, PT_BWF_MISSES));
        CHECK_OK(pt_backward_figure(&audit, b, PT_BWF_AUDIT_REL_ERROR));
        CHECK(misses == 0.0);
        CHECK(fabs(audit) < 1e-9);
        for (int k = 0; k < n; ++k) CHECK_OK(pt_backward_figure(&fig[k], b, ids[k]));
    }
    pt_cycle_free(c);
    pt_backward_free(b);
}

/* BEV on UDDS and HWFET. The band by hand: the wheel energy E+ (driving)
 * and E- (braking) of the road load; the battery gives at least E+ /
 * (eta_red eta_max) - |E-| eta_red eta_max + accessories (every step at the
 * map's best efficiency 0.895, all braking regenerated at it) and at most
 * E+ / (eta_red eta_min) + accessories (every step at the map's worst
 * motoring efficiency in use, 0.67 at 500 rpm, no regeneration at all);
 * eta_red = 0.97. */
static void test_bev_runs(void)
{
    char js[2048];
    snprintf(js, sizeof js, "{%s, \"top_speed_kmh\": 160}", BEV);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_spec_json(&p, js, strlen(js)));
    if (!p) return;
    static const char *const cycles[] = {"UDDS", "HWFET"};
    double r = 0.97 * (0.0254 * 9.0 + 0.235 * 0.45), m_eff = 2000.0 + 1.6 / (r * r);
    for (int k = 0; k < 2; ++k) {
        static const pt_backward_figure_id ids[] = {PT_BWF_ELECTRIC_KWH_PER_100KM, PT_BWF_DISTANCE_M,
                                                     PT_BWF_DURATION_S, PT_BWF_WHEEL_TRACTION_J};
        double f[4] = {NAN, NAN, NAN, NAN}, pos, neg;
        run(p, cycles[k], f, ids, 4);
        pt_cycle *c = NULL;
        CHECK_OK(pt_cycle_new_builtin(&c, cycles[k]));
        if (!c) continue;
        wheel_energy(c, m_eff, &pos, &neg);
        pt_cycle_free(c);
        CHECK_REL(f[3], pos, 2e-3); /* the library's wheel energy against the hand sum */
        double acc = 400.0 * f[2], per = 1e5 / f[1] / 3.6e6; /* J -> kWh/100 km */
        double lo = (pos / (0.97 * 0.895) + neg * 0.97 * 0.895 + acc) * per, hi = (pos / (0.97 * 0.67) + acc) * per;
        printf("BEV %s: %.3f kWh/100 km (band by hand %.3f to %.3f)\n", cycles[k], f[0], lo, hi);
        CHECK(f[0] > lo && f[0] < hi);
    }
    pt_powertrain_free(p);
}

/* The hybrid runs both cycles charge sustaining within its window, and on
 * UDDS burns less SOC-corrected fuel than the same car without motor and
 * battery (same engine and gearbox; it recovers braking energy and stops
 * its engine). */
static void test_hybrid_runs(void)
{
    char js[2048];
    pt_powertrain *h = NULL, *c = NULL;
    snprintf(js, sizeof js, "{%s}", HEV);
    CHECK_OK(pt_powertrain_new_from_spec_json(&h, js, strlen(js)));
    snprintf(js, sizeof js, "{%s, \"test_mass_kg\": 1700, %s}", ROAD, ENGINE);
    CHECK_OK(pt_powertrain_new_from_spec_json(&c, js, strlen(js)));
    if (!h || !c) return;
    static const pt_backward_figure_id ids[] = {PT_BWF_FUEL_CORRECTED_G, PT_BWF_SOC_FINAL, PT_BWF_ENGINE_STARTS};
    double fh[3], fc[3];
    run(h, "UDDS", fh, ids, 3);
    run(c, "UDDS", fc, ids, 3);
    printf("UDDS corrected fuel: hybrid %.1f g, conventional %.1f g\n", fh[0], fc[0]);
    CHECK(fh[0] < fc[0]);
    CHECK(fh[1] > 0.3 && fh[1] < 0.8);
    CHECK(fh[2] > 0.0);
    run(h, "HWFET", fh, ids, 3);
    CHECK(fh[1] > 0.3 && fh[1] < 0.8);
    pt_powertrain_free(h);
    pt_powertrain_free(c);
}

/* "powertrain": "conventional" is the default: the same document byte for
 * byte; and the ILX example's document is the one built before the
 * variants existed (tests/data/spec/spec_acura_ilx_2022.expected.json;
 * regenerate it with `powertrain spec` when a conventional default changes
 * on purpose, and say so in docs/changes.md). */
static void test_conventional_unchanged(void)
{
    char *a = doc_text(ENGINE ", " ROAD ", \"test_mass_kg\": 1700");
    char *b = doc_text(ENGINE ", " ROAD ", \"test_mass_kg\": 1700, \"powertrain\": \"conventional\"");
    CHECK(a && b && strcmp(a, b) == 0);
    free(a), free(b);
    FILE *f = fopen(PT_SOURCE_ROOT "/examples/vehicles/spec_acura_ilx_2022.json", "rb");
    FILE *g = fopen(PT_SOURCE_ROOT "/tests/data/spec/spec_acura_ilx_2022.expected.json", "rb");
    CHECK(f && g);
    if (f && g) {
        static char spec[8192], want[16384];
        size_t ns = fread(spec, 1, sizeof spec - 1, f), nw = fread(want, 1, sizeof want - 1, g);
        spec[ns] = want[nw] = '\0';
        size_t needed = 0;
        CHECK(pt_spec_to_powertrain_json(NULL, 0, &needed, spec, ns) == PT_E_BUFFER_TOO_SMALL);
        char *got = malloc(needed);
        CHECK_OK(pt_spec_to_powertrain_json(got, needed, NULL, spec, ns));
        CHECK(nw > 0 && strlen(got) + 1 == nw && strncmp(got, want, nw - 1) == 0); /* the file ends with a newline */
        free(got);
    }
    if (f) fclose(f);
    if (g) fclose(g);
}

static void bad(const char *body, pt_status st, const char *msg)
{
    char js[2048];
    snprintf(js, sizeof js, "{%s}", body);
    pt_powertrain *p = (pt_powertrain *)1;
    CHECK_ERR(pt_powertrain_new_from_spec_json(&p, js, strlen(js)), st, msg);
    CHECK(p == NULL);
}

static void test_bad_inputs(void)
{
    bad(ROAD ", \"powertrain\": \"bev\", \"test_mass_kg\": 2000, \"motor_peak_power_kw\": 150, \"top_speed_kmh\": 160",
        PT_E_SCHEMA, "/battery_usable_kwh: required key is missing (expected a number in (0, 2000])");
    bad(ROAD ", \"powertrain\": \"bev\", \"test_mass_kg\": 2000, \"battery_usable_kwh\": 60, \"top_speed_kmh\": 160",
        PT_E_SCHEMA,
        "/motor_peak_power_w: required key is missing (give one of motor_peak_power_w or motor_peak_power_kw)");
    bad(BEV, PT_E_SCHEMA, "/reduction_ratio: required key is missing (give one of reduction_ratio or top_speed_kmh)");
    bad(BEV ", \"reduction_ratio\": 9, \"top_speed_kmh\": 160", PT_E_SCHEMA,
        "/top_speed_kmh: give one of reduction_ratio or top_speed_kmh, not both reduction_ratio and top_speed_kmh");
    bad(BEV ", \"reduction_ratio\": 9, \"displacement_l\": 2", PT_E_UNSUPPORTED,
        "/displacement_l: not used by \"powertrain\": \"bev\" (no engine, one fixed reduction; remove it)");
    bad(BEV ", \"reduction_ratio\": 9, \"stop_start\": true", PT_E_UNSUPPORTED,
        "/stop_start: not used by \"powertrain\": \"bev\" (no engine, one fixed reduction; remove it)");
    bad(BEV ", \"reduction_ratio\": 9, \"motor_continuous_power_kw\": 200", PT_E_RANGE,
        "/motor_continuous_power_kw: expected at most the peak power (150000 W), got 200000 W");
    bad(BEV ", \"reduction_ratio\": 9, \"motor_continuous_power_kw\": 70", PT_E_RANGE,
        "/motor_continuous_power_kw: the built-in motor's efficiency map reaches 1.25 x its continuous torque; expected "
        "at least the peak power / 1.25 (120000 W), got 70000 W");
    bad(BEV ", \"reduction_ratio\": -9", PT_E_RANGE, "/reduction_ratio: expected a number in [1, 50], got -9");
    /* 628.3185 rad/s x 0.3243195 m / (0.01 / 3.6 m/s) = 73359.34 */
    bad(BEV ", \"top_speed_kmh\": 0.01", PT_E_RANGE,
        "/top_speed_kmh: the motor's maximum speed (6000 rpm) at 0.01 km/h needs a reduction of 73359.34262034587; "
        "expected 1 to 50 (check the units, or give reduction_ratio)");
    bad(HEV ", \"top_speed_kmh\": 160", PT_E_UNSUPPORTED,
        "/top_speed_kmh: only for \"powertrain\": \"bev\" (a hybrid keeps its gearbox; remove it)");
    bad(ROAD ", \"test_mass_kg\": 1700, " ENGINE ", \"battery_usable_kwh\": 1.5", PT_E_UNSUPPORTED,
        "/battery_usable_kwh: needs \"powertrain\": \"hybrid\" or \"bev\" (this spec sheet is conventional)");
    bad(ROAD ", \"test_mass_kg\": 1700, " ENGINE ", \"powertrain\": \"phev\"", PT_E_RANGE,
        "/powertrain: expected one of \"conventional\", \"hybrid\", \"bev\", got \"phev\"");
    bad(ROAD ", \"powertrain\": \"hybrid\", \"test_mass_kg\": 1700, " ENGINE ", \"motor_peak_power_kw\": 40",
        PT_E_SCHEMA, "/battery_usable_kwh: required key is missing (expected a number in (0, 2000])");
}

/* Implausible but legal: warned with the key's pointer, still built. */
static void test_warnings(void)
{
    char js[2048];
    snprintf(js, sizeof js,
             "{%s, \"powertrain\": \"bev\", \"test_mass_kg\": 1000, \"motor_peak_power_kw\": 1000,"
             " \"battery_usable_kwh\": 400, \"reduction_ratio\": 9}", ROAD);
    size_t needed = 0;
    CHECK(pt_spec_to_powertrain_json(NULL, 0, &needed, js, strlen(js)) == PT_E_BUFFER_TOO_SMALL);
    CHECK(pt_warning_count() == 2);
    CHECK(strcmp(pt_warning_text(0), "/motor_peak_power_kw: 1000 kW for 1000 kg (1000 W/kg; the most powerful cars "
                                     "reach 600 W/kg): W or kW mixed up?") == 0);
    CHECK(strcmp(pt_warning_text(1), "/battery_usable_kwh: 400 kWh weighs about 2959 kg at 150 Wh/kg, 296 % of the "
                                     "test mass (real packs: 20-32 %): Wh given as kWh, or the mass too low?") == 0);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_spec_json(&p, js, strlen(js)));
    /* kept through the powertrain's own build, which adds the battery's
     * (the pack is one string: 1218 Ah modules) */
    CHECK(pt_warning_count() == 3);
    CHECK(strcmp(pt_warning_text(2), "/battery/capacity_ah: 1217.86 Ah per module: mAh or Wh given as Ah?") == 0);
    pt_powertrain_free(p);
    pt_powertrain_free(NULL);
    CHECK_OK(pt_powertrain_new_from_spec_json(&p, "{" BEV ", \"reduction_ratio\": 9}", strlen("{" BEV ", \"reduction_ratio\": 9}")));
    CHECK(pt_warning_count() == 0);
    pt_powertrain_free(p);
}

int main(void)
{
    test_bev_by_hand();
    test_hybrid_by_hand();
    test_bev_runs();
    test_hybrid_runs();
    test_conventional_unchanged();
    test_bad_inputs();
    test_warnings();
    return pt_test_done("spec_electric");
}
