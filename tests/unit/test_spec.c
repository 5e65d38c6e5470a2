/* A vehicle from a spec sheet (lib/powertrain/spec_sheet.c): unit
 * conversions and the built gearbox by hand, the defaults and their notes,
 * the document read back, one EPA car against its measurement, and bad
 * inputs with their exact messages. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "core/json.h"
#include "pt_test.h"

#define PI 3.14159265358979323846

/* The Acura ILX of EPA's 2022 test car list (examples/vehicles/spec_acura_ilx_2022.json) */
#define ILX                                                                                                    \
    "\"type\": \"spec_sheet\", \"name\": \"ILX\", \"test_weight_lb\": 3375,"                                \
    " \"coast_down\": {\"a_lbf\": 25.35, \"b_lbf_per_mph\": 0.1063, \"c_lbf_per_mph2\": 0.01905},"            \
    " \"rated_power_hp\": 202, \"displacement_l\": 2.4, \"cylinders\": 4, \"transmission\": \"dct\"," \
    " \"gears\": 8, \"axle_ratio\": 3.94, \"nv_ratio_rpm_per_mph\": 26.8, \"drive\": \"front\""

static cJSON *build(const char *body)
{
    char js[2048];
    snprintf(js, sizeof js, "{%s}", body);
    size_t needed = 0;
    pt_status s = pt_spec_to_powertrain_json(NULL, 0, &needed, js, strlen(js));
    CHECK(s == PT_E_BUFFER_TOO_SMALL);
    if (s != PT_E_BUFFER_TOO_SMALL) {
        fprintf(stderr, "%s\n", pt_last_error());
        return NULL;
    }
    char *text = malloc(needed);
    CHECK_OK(pt_spec_to_powertrain_json(text, needed, NULL, js, strlen(js)));
    cJSON *doc = NULL;
    CHECK_OK(pt__json_parse(&doc, text, strlen(text)));
    free(text);
    return doc;
}

static double num(const cJSON *doc, const char *a, const char *b)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(doc, a);
    if (b) x = cJSON_GetObjectItemCaseSensitive(x, b);
    CHECK(cJSON_IsNumber(x));
    return cJSON_IsNumber(x) ? x->valuedouble : NAN;
}

static const char *str(const cJSON *doc, const char *a, const char *b)
{
    const cJSON *x = cJSON_GetObjectItemCaseSensitive(doc, a);
    if (b) x = cJSON_GetObjectItemCaseSensitive(x, b);
    CHECK(cJSON_IsString(x));
    return cJSON_IsString(x) ? x->valuestring : "";
}

static bool has_note(const cJSON *doc, const char *prefix)
{
    const cJSON *n;
    cJSON_ArrayForEach(n, cJSON_GetObjectItemCaseSensitive(doc, "defaults_notes")) if (
        cJSON_IsString(n) && strncmp(n->valuestring, prefix, strlen(prefix)) == 0) return true;
    return false;
}

static void test_ilx_by_hand(void)
{
    cJSON *doc = build(ILX);
    if (!doc) return;
    CHECK(strcmp(str(doc, "type", NULL), "powertrain") == 0);
    CHECK(strcmp(str(doc, "architecture", NULL), "conventional") == 0);
    /* 3375 lb x 0.45359237 kg/lb (exact) */
    CHECK_REL(num(doc, "vehicle", "mass_kg"), 1530.87424875, 1e-15);
    /* 202 hp x 745.69987158 W/hp */
    CHECK_REL(num(doc, "engine", "rated_power_w"), 202.0 * 745.69987158227022, 1e-15);
    CHECK(strcmp(str(doc, "engine", "model"), "generic") == 0);
    /* 150.6 kW / 2.4 L = 62.8 kW/L: naturally aspirated (auto below 75) */
    CHECK(strcmp(str(doc, "engine", "technology"), "na_si") == 0);
    CHECK(has_note(doc, "engine technology na_si (auto: specific power 62.8 kW/L"));
    /* no tyre: r = 0.32 m; top gear overall ratio = N/V (pi/30) / 0.44704 x r */
    CHECK(num(doc, "vehicle", "wheel_radius_m") == 0.32);
    CHECK(has_note(doc, "wheel radius 0.32 m"));
    double top = 26.8 * PI / 30.0 / 0.44704 * 0.32 / 3.94;
    const cJSON *ratios = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(doc, "gearbox"), "ratios");
    CHECK(cJSON_GetArraySize(ratios) == 8);
    double r1 = cJSON_GetArrayItem(ratios, 0)->valuedouble, r8 = cJSON_GetArrayItem(ratios, 7)->valuedouble;
    CHECK_REL(r8, top, 1e-14);
    CHECK_REL(r1 / r8, 7.0, 1e-14); /* an 8-speed DCT's spread */
    for (int g = 0; g + 1 < 8; ++g) /* geometric steps */
        CHECK_REL(cJSON_GetArrayItem(ratios, g)->valuedouble / cJSON_GetArrayItem(ratios, g + 1)->valuedouble,
                  pow(7.0, 1.0 / 7.0), 1e-13);
    CHECK(num(doc, "gearbox", "final_drive_ratio") == 3.94);
    CHECK(num(doc, "gearbox", "efficiency") == 0.97);
    /* light-load upshift 1 -> 2 when 2nd gear would turn the engine at 1250 rpm */
    const cJSON *up = cJSON_GetObjectItemCaseSensitive(
        cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(doc, "gearbox"), "shift_map"), "upshift_rad_s");
    double r2 = cJSON_GetArrayItem(ratios, 1)->valuedouble;
    CHECK_REL(cJSON_GetArrayItem(cJSON_GetArrayItem(up, 0), 0)->valuedouble, 1250.0 * PI / 30.0 / (r2 * 3.94), 1e-14);
    CHECK(num(doc, "accessories", "mechanical_w") == 600.0);
    CHECK(strcmp(str(doc, "vehicle", "driven_axle"), "front") == 0);
    CHECK(num(doc, "vehicle", "wheel_inertia_kg_m2") == 1.6);
    cJSON_Delete(doc);
}

static void test_defaults_and_forms(void)
{
    /* curb mass + 300 lb, a tyre size, Cd A, power in W, auto turbo, CVT */
    cJSON *doc = build("\"curb_mass_kg\": 1400, \"tyre\": \"P225/45 ZR17\", \"drag_coefficient\": 0.3,"
                       " \"frontal_area_m2\": 2.2, \"rated_power_w\": 186000, \"displacement_l\": 2.0,"
                       " \"transmission\": \"cvt\", \"axle_ratio\": 4.0, \"top_gear_overall_ratio\": 2.0");
    if (!doc) return;
    CHECK_REL(num(doc, "vehicle", "mass_kg"), 1400.0 + 300.0 * 0.45359237, 1e-15);
    CHECK(has_note(doc, "test mass: curb mass + 300 lb"));
    /* 225/45 R17: 0.97 (17 x 25.4 / 2 + 225 x 0.45) mm */
    CHECK_REL(num(doc, "vehicle", "wheel_radius_m"), 0.97 * (0.0254 * 8.5 + 0.225 * 0.45), 1e-14);
    CHECK(num(doc, "vehicle", "rolling_resistance_coefficient") == 0.009);
    CHECK(has_note(doc, "rolling resistance coefficient 0.009"));
    CHECK(strcmp(str(doc, "engine", "technology"), "turbo_si") == 0); /* 93 kW/L */
    const cJSON *ratios = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(doc, "gearbox"), "ratios");
    CHECK(cJSON_GetArraySize(ratios) == 12); /* a CVT as 12 ratios over its range */
    CHECK_REL(cJSON_GetArrayItem(ratios, 11)->valuedouble, 0.5, 1e-15);
    CHECK_REL(cJSON_GetArrayItem(ratios, 0)->valuedouble, 3.5, 1e-14);
    CHECK(num(doc, "gearbox", "efficiency") == 0.92);
    cJSON_Delete(doc);
    /* the technology given, a manual, all-wheel drive, accessories given */
    doc = build("\"test_mass_kg\": 1600, \"coast_down\": {\"a_n\": 120, \"b_n_s_m\": -1, \"c_n_s2_m2\": 0.4},"
                " \"rated_power_w\": 100000, \"displacement_l\": 2.0, \"engine_technology\": \"diesel\","
                " \"transmission\": \"manual\", \"gears\": 6, \"axle_ratio\": 3.5, \"top_gear_overall_ratio\": 2.5,"
                " \"drive\": \"all\", \"accessory_power_w\": 400, \"idle_speed_rpm\": 750");
    if (!doc) return;
    CHECK(strcmp(str(doc, "engine", "technology"), "diesel") == 0);
    CHECK(!has_note(doc, "engine technology"));
    CHECK(!has_note(doc, "engine accessories"));
    CHECK(num(doc, "accessories", "mechanical_w") == 400.0);
    CHECK_REL(num(doc, "engine", "idle_speed_rad_s"), 750.0 * PI / 30.0, 1e-15);
    CHECK(num(doc, "vehicle", "wheel_inertia_kg_m2") == 3.2); /* four driven wheels */
    CHECK(cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(doc, "vehicle"),
                                           "driven_axle_load_fraction") == NULL);
    cJSON_Delete(doc);
}

/* The built powertrain runs; the ILX on HWFET within 10 % of EPA's
 * 177.16 g/mi (the validation's 90th percentile, docs/validation-epa.md). */
static void test_powertrain_and_epa(void)
{
    const char js[] = "{" ILX "}";
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_spec_json(&p, js, strlen(js)));
    if (!p) return;
    char line[512];
    CHECK_OK(pt_check_json(line, sizeof line, NULL, js, strlen(js)));
    CHECK(strcmp(line, "spec_sheet \"ILX\": conventional, 1531 kg, na_si 150.6 kW 2.4 L, 8 ratios, 7 defaults") == 0);
    pt_architecture arch;
    int32_t gears;
    CHECK_OK(pt_powertrain_info(&arch, &gears, p));
    CHECK(arch == PT_ARCH_CONVENTIONAL && gears == 8);
    pt_backward *b = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_backward_new(&b, p));
    CHECK_OK(pt_cycle_new_builtin(&c, "HWFET"));
    if (b && c) {
        CHECK_OK(pt_backward_run(b, c, -1.0, 0));
        double co2;
        CHECK_OK(pt_backward_figure(&co2, b, PT_BWF_CO2_G_PER_KM));
        double g_mi = co2 * 1.609344;
        printf("ILX HWFET: %.1f g/mi (EPA 177.16)\n", g_mi);
        CHECK(fabs(g_mi / 177.16 - 1.0) < 0.10);
    }
    pt_cycle_free(c);
    pt_backward_free(b);
    pt_powertrain_free(p);
}

static void bad(const char *body, pt_status st, const char *msg)
{
    char js[2048];
    snprintf(js, sizeof js, "{%s}", body);
    pt_powertrain *p = (pt_powertrain *)1;
    CHECK_ERR(pt_powertrain_new_from_spec_json(&p, js, strlen(js)), st, msg);
    CHECK(p == NULL);
    size_t needed = 7;
    CHECK_ERR(pt_spec_to_powertrain_json(NULL, 0, &needed, js, strlen(js)), st, msg);
    CHECK(needed == 0);
}

#define BASE                                                                                        \
    "\"coast_down\": {\"a_n\": 120, \"c_n_s2_m2\": 0.4}, \"rated_power_w\": 100000, \"displacement_l\": 2," \
    " \"gears\": 6, \"axle_ratio\": 3.5, \"top_gear_overall_ratio\": 2.5"

static void test_bad_inputs(void)
{
    bad(BASE, PT_E_SCHEMA,
        "/test_mass_kg: required key is missing (give one of test_mass_kg, test_weight_lb or curb_mass_kg)");
    bad(BASE ", \"test_mass_kg\": 1500, \"curb_mass_kg\": 1400", PT_E_SCHEMA,
        "/curb_mass_kg: give one of test_mass_kg, test_weight_lb or curb_mass_kg, not both test_mass_kg and "
        "curb_mass_kg");
    bad(BASE ", \"test_mass_kg\": 1500, \"tyre\": \"wide\"", PT_E_RANGE,
        "/tyre: expected a tyre size such as \"225/45R17\", got \"wide\"");
    bad(BASE ", \"test_mass_kg\": 1500, \"transmission\": \"cvt6\"", PT_E_RANGE,
        "/transmission: expected one of \"automatic\", \"manual\", \"dct\", \"cvt\", got \"cvt6\"");
    bad(BASE ", \"test_mass_kg\": 1500, \"axle_ratios\": 3", PT_E_SCHEMA,
        "/axle_ratios: unknown key (did you mean \"axle_ratio\"?)");
    bad("\"test_mass_kg\": 1500, \"coast_down\": {\"a_n\": 100, \"b_n_s_m\": -20, \"c_n_s2_m2\": 0.5},"
        " \"rated_power_w\": 100000, \"displacement_l\": 2, \"gears\": 6, \"axle_ratio\": 3.5,"
        " \"top_gear_overall_ratio\": 2.5",
        PT_E_RANGE,
        "/coast_down: the road load A + B v + C v^2 must be positive from 0 to 250 km/h (valid_to_kmh), but it is "
        "-100 N at 72 km/h");
    bad("\"test_mass_kg\": 1500, \"coast_down\": {\"a_n\": 120, \"c_n_s2_m2\": 0.4}, \"rated_power_w\": 300000,"
        " \"displacement_l\": 2, \"engine_technology\": \"na_si\", \"gears\": 6, \"axle_ratio\": 3.5,"
        " \"top_gear_overall_ratio\": 2.5",
        PT_E_RANGE,
        "/rated_power_w: 300000 W from 2 L needs a mean piston speed of 50.2 m/s at the rated point of a na_si "
        "engine (BMEP 11.04 bar); expected 6 to 30 m/s (choose another technology or check the units)");
    bad("\"test_mass_kg\": 1500, \"coast_down\": {\"a_n\": 120, \"c_n_s2_m2\": 0.4}, \"rated_power_w\": 100000,"
        " \"displacement_l\": 2, \"axle_ratio\": 3.5, \"top_gear_overall_ratio\": 2.5",
        PT_E_SCHEMA, "/gears: required key is missing (expected an integer in [1, 12])");
    bad("\"test_mass_kg\": 1500, \"coast_down\": {\"a_n\": 120, \"c_n_s2_m2\": 0.4}, \"rated_power_w\": 100000,"
        " \"displacement_l\": 2, \"gears\": 6, \"axle_ratio\": 3.5, \"top_gear_overall_ratio\": 40",
        PT_E_RANGE, "/top_gear_overall_ratio: the top gear's ratio (overall ratio / axle_ratio) is 11.428571428571429; "
                    "expected 0.2 to 5");
    bad("\"test_mass_kg\": 1500, \"rated_power_w\": 100000, \"displacement_l\": 2, \"gears\": 6,"
        " \"axle_ratio\": 3.5, \"top_gear_overall_ratio\": 2.5",
        PT_E_SCHEMA, "/coast_down: required key is missing (give coast_down, or drag_coefficient and frontal_area_m2)");
    bad("\"type\": \"powertrain\"", PT_E_SCHEMA, "/type: expected \"spec_sheet\", got \"powertrain\"");
    bad(BASE ", \"test_mass_kg\": 1500, \"cylinder\": 4", PT_E_SCHEMA,
        "/cylinder: unknown key (did you mean \"cylinders\"?)");
}

int main(void)
{
    test_ilx_by_hand();
    test_defaults_and_forms();
    test_powertrain_and_epa();
    test_bad_inputs();
    return pt_test_done("spec");
}
