/* Plausibility warnings (docs/json.md, "Plausibility warnings"): the three
 * unit mistakes of issue 12 are accepted (PT_OK) with exactly one warning
 * naming the JSON pointer and the likely cause; the project's own example
 * documents and built-ins raise none. */
#include <dirent.h>
#include <pthread.h>
#include <stdlib.h>

#include "pt_test.h"

/* the built-in Geo 1.0 L map with its speeds (104.5 ... 596.9 rad/s) in rpm */
#define ENGINE_RPM                                                                              \
    "{\"builtin\": \"engine_si41_geo_1l\", \"speed_rad_s\": [998, 1425, 2109, 2793, 3477, 4161, 4845, " \
    "5273, 5700]}"
#define ENGINE_RPM_WARNING "up to 5700 rad/s (54431 rpm): rpm given as rad/s?"

/* 60000 Ah: a 60 Ah module given in mAh */
#define BATTERY_MAH                                                                                        \
    "{\"type\": \"battery\", \"soc\": [0, 1], \"voc_v\": [3.2, 4.1], \"r_dis_ohm\": [0.002, 0.002], "  \
    "\"r_chg_ohm\": [0.002, 0.002], \"capacity_ah\": 60000, \"max_voltage_v\": 4.2, \"modules_in_series\": 96}"

/* 1.7 kg: a mass given in t */
#define VEHICLE_T                                                                                          \
    "{\"type\": \"vehicle\", \"mass_kg\": 1.7, \"wheel_radius_m\": 0.32, \"drag_coefficient\": 0.3, "   \
    "\"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.01}"

static void check_one_warning(const char *pointer, const char *text)
{
    CHECK(pt_warning_count() == 1);
    CHECK(strcmp(pt_warning_pointer(0), pointer) == 0);
    CHECK(strcmp(pt_warning_text(0), text) == 0);
    if (pt_warning_count() >= 1 && strcmp(pt_warning_text(0), text) != 0)
        fprintf(stderr, "  got \"%s\"\n  expected \"%s\"\n", pt_warning_text(0), text);
}

static void test_engine_speeds_in_rpm(void)
{
    pt_engine *e = NULL;
    CHECK_OK(pt_engine_new_from_json(&e, ENGINE_RPM, strlen(ENGINE_RPM)));
    check_one_warning("/speed_rad_s", "/speed_rad_s: " ENGINE_RPM_WARNING);
    pt_engine_free(e);
    /* inside a powertrain the pointer names the engine's place */
    const char *doc = "{\"type\": \"powertrain\", \"architecture\": \"conventional\", \"vehicle\": "
                      "{\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"drag_coefficient\": 0.15, \"frontal_area_m2\": 2, "
                      "\"rolling_resistance_coefficient\": 0.015}, \"engine\": " ENGINE_RPM ", "
                      "\"gearbox\": {\"ratios\": [3.5, 2, 1.35, 1, 0.8], \"final_drive_ratio\": 4.1}}";
    char line[4096];
    size_t needed = 0, warnings = 99;
    CHECK_OK(pt_check_json_v2(line, sizeof line, &needed, &warnings, doc, strlen(doc)));
    CHECK(warnings == 2);
    CHECK(strcmp(pt_warning_pointer(0), "/engine/speed_rad_s") == 0);
    CHECK(strcmp(pt_warning_text(0), "/engine/speed_rad_s: " ENGINE_RPM_WARNING) == 0);
    /* and the whole powertrain: its top speed, the whole km/h below pt_perf_top_speed's */
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p, doc, strlen(doc)));
    CHECK(pt_warning_count() == 2);
    double top = 0.0;
    CHECK_OK(pt_perf_top_speed(&top, NULL, NULL, p, PT_DRIVE_ENGINE));
    char expect[200];
    snprintf(expect, sizeof expect,
             "(root): top speed on the level about %.0f km/h (the fastest road vehicles: 400 km/h): a machine speed "
             "in rpm given as rad/s, or a ratio or radius in the wrong unit?",
             floor(top * 3.6));
    CHECK(top * 3.6 > 450.0);
    CHECK(strcmp(pt_warning_pointer(1), "") == 0);
    CHECK(strcmp(pt_warning_text(1), expect) == 0);
    pt_powertrain_free(p);
}

static void test_battery_capacity_in_mah(void)
{
    pt_battery *b = NULL;
    CHECK_OK(pt_battery_new_from_json(&b, BATTERY_MAH, strlen(BATTERY_MAH)));
    check_one_warning("/capacity_ah", "/capacity_ah: 60000 Ah per module: mAh or Wh given as Ah?");
    pt_battery_free(b);
    char line[1024];
    size_t warnings = 0;
    CHECK_OK(pt_check_json_v2(line, sizeof line, NULL, &warnings, BATTERY_MAH, strlen(BATTERY_MAH)));
    CHECK(warnings == 1);
}

static void test_vehicle_mass_in_t(void)
{
    pt_vehicle *v = NULL;
    CHECK_OK(pt_vehicle_new_from_json(&v, VEHICLE_T, strlen(VEHICLE_T)));
    check_one_warning("/mass_kg", "/mass_kg: 1.7 kg: t given as kg?");
    pt_vehicle_free(v);
    /* pt_check_json records the same warnings; the count form may be given NULL */
    char line[1024];
    CHECK_OK(pt_check_json_v2(line, sizeof line, NULL, NULL, VEHICLE_T, strlen(VEHICLE_T)));
    check_one_warning("/mass_kg", "/mass_kg: 1.7 kg: t given as kg?");
    CHECK_OK(pt_check_json(line, sizeof line, NULL, VEHICLE_T, strlen(VEHICLE_T)));
    CHECK(pt_warning_count() == 1);
    /* out of range: "", never NULL */
    CHECK(strcmp(pt_warning_text(1), "") == 0 && strcmp(pt_warning_pointer(7), "") == 0);
}

/* Each call that builds components starts a new list; other calls keep it. */
static void test_list_lifetime(void)
{
    pt_vehicle *v = NULL;
    CHECK_OK(pt_vehicle_new_from_json(&v, VEHICLE_T, strlen(VEHICLE_T)));
    double roll = 0.0;
    CHECK_OK(pt_vehicle_forces(&roll, NULL, NULL, NULL, v, 10.0, 0.0, 0.0));
    CHECK(pt_warning_count() == 1);
    pt_vehicle_free(v);
    pt_gearbox *g = NULL;
    CHECK_OK(pt_gearbox_new_builtin(&g, "gearbox_5speed_paper002"));
    CHECK(pt_warning_count() == 0);
    pt_gearbox_free(g);
    CHECK_OK(pt_vehicle_new_from_json(&v, VEHICLE_T, strlen(VEHICLE_T)));
    pt_vehicle_free(v);
    /* a failing call starts a new list too */
    CHECK(pt_vehicle_new_from_json(&v, "{", 1) == PT_E_PARSE);
    CHECK(pt_warning_count() == 0);
    /* the warnings of a nested public call (a study building its powertrain) belong to the outer call, their
     * pointers into the study's document (its vehicle at /vehicle, the vehicle's own "vehicle" under it) */
    const char *study = "{\"type\": \"study\", \"cycle\": \"UDDS\", \"vehicle\": {\"builtin\": \"paper002_hetv\", "
                        "\"vehicle\": {\"mass_kg\": 13.85}}}";
    pt_sizing *sz = NULL;
    CHECK_OK(pt_sizing_new_from_json(&sz, study, strlen(study)));
    check_one_warning("/vehicle/vehicle/mass_kg", "/vehicle/vehicle/mass_kg: 13.85 kg: t given as kg?");
    pt_sizing_free(sz);
}

/* The list is the calling thread's: another thread's warnings do not reach it. */
static void *build_light_vehicle(void *result)
{
    pt_vehicle *v = NULL;
    pt_status s = pt_vehicle_new_from_json(&v, VEHICLE_T, strlen(VEHICLE_T));
    pt_vehicle_free(v);
    *(size_t *)result = s == PT_OK ? pt_warning_count() : 0;
    return NULL;
}

static void test_per_thread(void)
{
    pt_gearbox *g = NULL;
    CHECK_OK(pt_gearbox_new_builtin(&g, "gearbox_5speed_paper002"));
    pt_gearbox_free(g);
    size_t other = 0;
    pthread_t t;
    CHECK(pthread_create(&t, NULL, build_light_vehicle, &other) == 0);
    CHECK(pthread_join(t, NULL) == 0);
    CHECK(other == 1);
    CHECK(pt_warning_count() == 0);
}

/* Every document under examples/<folder>/ that says its "type". */
static void check_examples(const char *folder)
{
    char dir[1024];
    snprintf(dir, sizeof dir, "%s/examples/%s", PT_SOURCE_ROOT, folder);
    DIR *d = opendir(dir);
    CHECK(d != NULL);
    if (!d) return;
    int files = 0;
    for (struct dirent *e; (e = readdir(d));) {
        size_t n = strlen(e->d_name);
        if (n < 6 || strcmp(e->d_name + n - 5, ".json") != 0) continue;
        char path[2048], line[4096];
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        size_t warnings = 99;
        CHECK_OK(pt_check_file_v2(line, sizeof line, NULL, &warnings, path));
        CHECK(warnings == 0);
        for (size_t i = 0; i < pt_warning_count(); ++i) fprintf(stderr, "%s: %s\n", path, pt_warning_text(i));
        ++files;
    }
    closedir(d);
    CHECK(files > 0);
}

static void test_examples_and_builtins_are_plausible(void)
{
    check_examples("vehicles");
    check_examples("studies");
    for (size_t i = 0; i < pt_builtin_count(); ++i) {
        const char *kind, *name, *summary;
        CHECK_OK(pt_builtin_info(&kind, &name, &summary, i));
        if (strcmp(kind, "cycle") == 0) continue; /* CSV, no components */
        size_t needed = 0;
        CHECK(pt_builtin_text(NULL, 0, &needed, kind, name) == PT_E_BUFFER_TOO_SMALL);
        char *text = malloc(needed);
        char line[4096];
        size_t warnings = 99;
        CHECK_OK(pt_builtin_text(text, needed, NULL, kind, name));
        CHECK_OK(pt_check_json_v2(line, sizeof line, NULL, &warnings, text, strlen(text)));
        CHECK(warnings == 0);
        for (size_t k = 0; k < pt_warning_count(); ++k) fprintf(stderr, "%s: %s\n", name, pt_warning_text(k));
        free(text);
    }
}

/* A powertrain's description has one line of key figures per component. */
static void test_powertrain_key_figures(void)
{
    char line[4096];
    CHECK_OK(pt_check_file(line, sizeof line, NULL, PT_SOURCE_ROOT "/examples/vehicles/paper000_hev.json"));
    CHECK(strncmp(line, "powertrain \"paper 000 HEV\": torque_coupled, 1500 kg, 2 gears, engine, motor, battery, "
                        "strategy rule_based\n  vehicle: wheeled, 1500 kg", 110) == 0);
    CHECK(strstr(line, "\n  engine (map) \"SI41 x 2.4 (midsize gasoline)\": 98.4 kW at 5700 rpm (596.9 rad/s), "
                       "peak 194.2 N·m at 3477 rpm, 998-5700 rpm (104.5-596.9 rad/s), 2.4 L\n") != NULL);
    CHECK(strstr(line, "\n  motor (power envelope, constant efficiency): peak 120.0 kW / 382.0 N·m, continuous 70.0 kW, "
                       "0-8000 rpm (837.8 rad/s)\n") != NULL);
    CHECK(strstr(line, "(nominal 321.6 V), 2.262 kWh, 34.04 kg\n") != NULL);
    CHECK(strstr(line, "\n  gearbox: 2 gears, ratios 3.5 to 1.8, final drive 4.1 (top gear overall 7.38), efficiency 0.92") !=
          NULL);
}

/* Every other check: one document each, the one warning it raises. */
/* a car with mass m (kg), wheel radius r (m), C_D cd, A a (m^2), f */
#define CAR(m, r, cd, a, f)                                                                                  \
    "{\"type\": \"vehicle\", \"mass_kg\": " m ", \"wheel_radius_m\": " r ", \"drag_coefficient\": " cd        \
    ", \"frontal_area_m2\": " a ", \"rolling_resistance_coefficient\": " f "}"
#define GEO "{\"type\": \"engine\", \"builtin\": \"engine_si41_geo_1l\", "
#define MOTOR "{\"type\": \"motor\", \"rated_power_w\": 70000, \"base_speed_rad_s\": 314, \"efficiency\": 0.9, "
/* a module with open-circuit voltages voc (V) and maximum voltage vmax (V), and more keys */
#define CELL(voc, vmax)                                                                                      \
    "{\"type\": \"battery\", \"soc\": [0, 1], \"voc_v\": " voc ", \"r_dis_ohm\": [0.002, 0.002], "            \
    "\"r_chg_ohm\": [0.002, 0.002], \"max_voltage_v\": " vmax ", "
#define LI CELL("[3.2, 4.1]", "4.2")

static const struct {
    const char *doc, *warning;
} cases[] = {
    {GEO "\"speed_rad_s\": [10.45, 14.92, 22.09, 29.25, 36.41, 43.57, 50.74, 55.22, 59.69], \"stall_speed_rad_s\": 5, "
         "\"min_running_speed_rad_s\": 10}",
     "/speed_rad_s: only up to 59.69 rad/s (570 rpm): rev/s or 1000 rpm given as rad/s?"},
    {GEO "\"max_torque_nm\": [0.061, 0.0676, 0.0737, 0.0785, 0.0809, 0.0773, 0.0762, 0.0733, 0.0687]}",
     "/max_torque_nm: peak torque 0.0809 N*m: kN*m given as N*m?"},
    {GEO "\"displacement_l\": 0.1}", "/displacement_l: 410.1 kW per litre (41.01 kW from 0.1 L): m^3 given as L?"},
    {GEO "\"displacement_l\": 1000}",
     "/displacement_l: 0.04101 kW per litre (41.01 kW from 1000 L): cm^3 given as L?"},
    {MOTOR "\"peak_power_w\": 120000, \"max_speed_rad_s\": 8000}",
     "/max_speed_rad_s: maximum speed 8000 rad/s (76394 rpm): rpm given as rad/s?"},
    {"{\"type\": \"motor\", \"rated_power_w\": 70, \"peak_power_w\": 90, \"base_speed_rad_s\": 314, \"efficiency\": 0.9, "
     "\"max_speed_rad_s\": 800}",
     "/peak_power_w: peak power 0.09 kW: kW given as W?"},
    {CELL("[3200, 4100]", "4200") "\"capacity_ah\": 60}",
     "/voc_v: 4100 V open circuit per module: mV given as V?"},
    {LI "\"capacity_ah\": 60, \"modules_in_series\": 400}",
     "/modules_in_series: 1640 V open circuit for the pack (400 in series): cells counted as modules?"},
    {LI "\"capacity_ah\": 900, \"modules_in_series\": 300, \"strings_in_parallel\": 4}",
     "/capacity_ah: pack energy 3942 kWh: Wh given as Ah, or the pack counted twice?"},
    {LI "\"capacity_ah\": 5}", "/capacity_ah: pack energy 0.01825 kWh: values per cell with modules_in_series missing?"},
    {CAR("150000", "0.32", "0.3", "2.2", "0.01"),
     "/mass_kg: 150000 kg: the weight in N given as the mass in kg?"},
    {CAR("1500", "0.32", "2.5", "2.2", "0.01"), "/drag_coefficient: 2.5: C_D*A (m^2) given as C_D?"},
    {CAR("1500", "0.32", "0.03", "2.2", "0.01"), "/drag_coefficient: 0.03: a misplaced decimal point?"},
    {CAR("1500", "0.32", "0.3", "23.7", "0.01"), "/frontal_area_m2: 23.7 m^2: ft^2 given as m^2?"},
    {CAR("1500", "0.32", "0.3", "0.22", "0.01"), "/frontal_area_m2: 0.22 m^2: a misplaced decimal point?"},
    {CAR("1500", "3.2", "0.3", "2.2", "0.01"),
     "/wheel_radius_m: 3.2 m: the diameter given as the radius?"},
    {CAR("1500", "0.32", "0.3", "2.2", "0.8"),
     "/rolling_resistance_coefficient: 0.8: the adhesion coefficient or a grade given as f?"},
    {"{\"type\": \"gearbox\", \"ratios\": [52, 28, 18]}",
     "/ratios/0: ratio 52: the overall ratio (with the final drive) given as the gear's?"},
    {"{\"type\": \"gearbox\", \"ratios\": [3.5, 1.8], \"final_drive_ratio\": 41}",
     "/final_drive_ratio: 41: the overall ratio given as the final drive's?"},
    {"{\"type\": \"gearbox\", \"ratios\": [3.5, 1.8], \"final_drive_ratio\": 4, \"inertia_kg_m2\": [0.05, 50]}",
     "/inertia_kg_m2: gear 2: 50 kg m^2 at the gearbox input (cars 0.01-0.1, heavy trucks about 1)"},
};

static void test_each_check(void)
{
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; ++i) {
        char line[2048];
        size_t warnings = 0;
        pt_status s = pt_check_json_v2(line, sizeof line, NULL, &warnings, cases[i].doc, strlen(cases[i].doc));
        CHECK(s == PT_OK);
        if (s != PT_OK) fprintf(stderr, "case %zu: %s\n", i, pt_last_error());
        CHECK(warnings == 1);
        CHECK(strcmp(pt_warning_text(0), cases[i].warning) == 0);
        if (warnings != 1 || strcmp(pt_warning_text(0), cases[i].warning) != 0)
            for (size_t k = 0; k < warnings; ++k) fprintf(stderr, "case %zu: got \"%s\"\n", i, pt_warning_text(k));
    }
}

int main(void)
{
    test_engine_speeds_in_rpm();
    test_battery_capacity_in_mah();
    test_vehicle_mass_in_t();
    test_list_lifetime();
    test_per_thread();
    test_examples_and_builtins_are_plausible();
    test_powertrain_key_figures();
    test_each_check();
    return pt_test_done("warnings");
}
