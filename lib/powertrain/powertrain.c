/* The powertrain built from one JSON vehicle file: architecture, components
 * (by value, by built-in name, or a merge-patched built-in), loads. */
#include "powertrain/model.h"
#include "powertrain/open.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/battery.h"
#include "components/clutch.h"
#include "components/component.h"
#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"
#include "components/planetary.h"
#include "components/summary.h"
#include "components/vehicle.h"
#include "core/error.h"
#include "core/units.h"
#include "core/warning.h"

static const char *const arch_names[] = {"bev", "conventional", "torque_coupled", "p2", "series", "planetary"};
enum { N_ARCH = 6 };

const char *pt__powertrain_arch_name(const pt_powertrain *p) { return arch_names[p->arch]; }

/* Which components each architecture needs (R), may have (O) or cannot use (-). */
enum { NO = 0, OPT = 1, REQ = 2 };
typedef struct arch_needs {
    unsigned char engine, motor, generator, battery, clutch, coupler, planetary;
} arch_needs;
static const arch_needs needs[N_ARCH] = {
    /* bev */ {NO, REQ, NO, REQ, NO, NO, NO},
    /* conventional */ {REQ, NO, NO, NO, OPT, NO, NO},
    /* torque_coupled */ {REQ, REQ, NO, REQ, OPT, REQ, NO},
    /* p2 */ {REQ, REQ, NO, REQ, OPT, NO, NO},
    /* series */ {REQ, REQ, REQ, REQ, NO, NO, NO},
    /* planetary */ {REQ, REQ, NO, REQ, NO, NO, REQ},
};

static void destroy(void *obj)
{
    pt_powertrain *p = obj;
    if (!p) return;
    pt_vehicle_free(p->vehicle);
    pt_engine_free(p->engine);
    pt_motor_free(p->motor);
    pt_motor_free(p->generator);
    pt_battery_free(p->battery);
    pt_gearbox_free(p->gearbox);
    pt_clutch_free(p->clutch);
    pt_coupler_free(p->coupler);
    pt_planetary_free(p->planetary);
    cJSON_Delete(p->control);
    cJSON_Delete(p->targets);
    free(p);
}

void pt_powertrain_free(pt_powertrain *powertrain) { destroy(powertrain); }

/* Check o[key] against what the architecture allows; *present says whether to build it. */
static pt_status allowed(pt_jobj *o, const char *key, unsigned char need, int arch, bool *present)
{
    char path[PT_JSON_PATH_MAX];
    *present = pt__jobj_peek(o, key) != NULL;
    pt__json_path(path, o->path, key);
    if (need == REQ && !*present)
        return pt__error(PT_E_SCHEMA, "%s: required for architecture \"%s\"", path, arch_names[arch]);
    if (need == NO && *present) {
        pt__jobj_take(o, key);
        return pt__error(PT_E_UNSUPPORTED, "%s: not used by architecture \"%s\" (remove it or choose another)", path,
                        arch_names[arch]);
    }
    return PT_OK;
}

static pt_status component(void **out, const pt_component_kind *k, pt_jobj *o, const char *key, unsigned char need,
                           int arch)
{
    bool present;
    *out = NULL;
    pt_status s = allowed(o, key, need, arch, &present);
    if (s != PT_OK || !present) return s;
    return pt__component_from_key(out, k, o, key);
}

static pt_status keep_object(cJSON **out, pt_jobj *o, const char *key)
{
    char path[PT_JSON_PATH_MAX];
    const cJSON *item = pt__jobj_take(o, key);
    *out = NULL;
    if (!item) return PT_OK;
    if (!cJSON_IsObject(item))
        return pt__error(PT_E_SCHEMA, "%s: expected an object, got %s", pt__json_path(path, o->path, key),
                        pt__json_kind(item));
    *out = cJSON_Duplicate(item, true);
    return *out ? PT_OK : pt__error(PT_E_NOMEM, "out of memory");
}

static pt_status read_loads(pt_powertrain *p, pt_jobj *o)
{
    pt_jobj acc;
    bool present;
    pt_status s = pt__jobj_child(&acc, o, "accessories", false, &present);
    if (s == PT_OK && present) {
        s = pt__jnum_opt(&acc, "mechanical_w", PT_GE(0), 0.0, &p->acc_mech_w);
        if (s == PT_OK) s = pt__jnum_opt(&acc, "electrical_w", PT_GE(0), 0.0, &p->acc_elec_w);
        if (s == PT_OK) s = pt__jobj_finish(&acc);
    }
    bool hybrid = p->arch != PT_ARCH_CONVENTIONAL;
    if (s == PT_OK) s = pt__jbool_opt(o, "stop_start", hybrid, &p->stop_start);
    if (s == PT_OK) s = pt__jnum_opt(o, "engine_start_fuel_g", PT_GE(0), 0.0, &p->start_fuel_g);
    if (s == PT_OK) s = pt__jnum_opt(o, "generator_ratio", PT_GT(0), 1.0, &p->generator_ratio);
    return s;
}

/* ---- plausibility ------------------------------------------------------- */

/* The fastest road cars reach 400 km/h, tracked vehicles 100 km/h: beyond
 * that on the level, a speed or a ratio is in the wrong unit. */
#define TOP_SPEED_MAX_ROAD_KMH 400.0
#define TOP_SPEED_MAX_TRACKED_KMH 150.0
#define TOP_SPEED_STEP_KMH 1.0
#define TOP_SPEED_SCAN_KMH 3000.0

static bool mode_available(const pt_powertrain *p, pt_drive_mode mode);

/* Whether some drive mode and gear has full-load force left over the road
 * load at speed (m/s) on the level. */
static bool can_exceed(const pt_powertrain *p, double speed)
{
    double road = pt__vehicle_force_(p->vehicle, speed, 0.0, 0.0);
    for (int mode = PT_DRIVE_ELECTRIC; mode <= PT_DRIVE_HYBRID; ++mode) {
        if (!mode_available(p, (pt_drive_mode)mode)) continue;
        for (int g = 0; g < pt__powertrain_gears(p); ++g) {
            int32_t limit;
            if (pt__powertrain_max_force(p, (pt_drive_mode)mode, g, speed, &limit) > road) return true;
        }
    }
    return false;
}

/* Cheap: one force evaluation per mode and gear at the threshold; the top
 * speed is scanned for only when the threshold is passed. */
static void warn_top_speed(const pt_powertrain *p, const char *path)
{
    double limit_kmh = p->vehicle->body == PT_VEHICLE_TRACKED ? TOP_SPEED_MAX_TRACKED_KMH : TOP_SPEED_MAX_ROAD_KMH;
    if (!can_exceed(p, pt__kmh_to_ms(limit_kmh))) return;
    double kmh = limit_kmh;
    while (kmh < TOP_SPEED_SCAN_KMH && can_exceed(p, pt__kmh_to_ms(kmh + TOP_SPEED_STEP_KMH))) kmh += TOP_SPEED_STEP_KMH;
    pt__warn(path, "top speed on the level about %.0f km/h (the fastest %s vehicles: %.0f km/h): a machine speed in rpm "
                  "given as rad/s, or a ratio or radius in the wrong unit?",
            kmh, p->vehicle->body == PT_VEHICLE_TRACKED ? "tracked" : "road", limit_kmh);
}

static pt_status build(void **out, pt_jobj *o)
{
    pt_powertrain *p = calloc(1, sizeof *p);
    if (!p) return pt__error(PT_E_NOMEM, "powertrain: out of memory");
    *out = p;
    int arch = 0;
    const char *name = "";
    pt_status s = pt__jtype(o, "powertrain");
    if (s == PT_OK) s = pt__jstr_opt(o, "name", "", &name);
    if (s == PT_OK) snprintf(p->name, sizeof p->name, "%s", name);
    if (s == PT_OK) s = pt__jenum(o, "architecture", arch_names, N_ARCH, &arch);
    if (s != PT_OK) return s;
    p->arch = (pt_architecture)arch;
    const arch_needs *n = &needs[arch];
    char path[PT_JSON_PATH_MAX];
    const cJSON *veh = pt__jobj_take(o, "vehicle");
    if (!veh) return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected a vehicle object)",
                              pt__json_path(path, o->path, "vehicle"));
    s = pt__vehicle_build_item(&p->vehicle, veh, pt__json_path(path, o->path, "vehicle"));
    bool present = false;
    if (s == PT_OK) s = allowed(o, "engine", n->engine, arch, &present);
    if (s == PT_OK && present)
        s = pt__engine_from_item(&p->engine, pt__jobj_take(o, "engine"), pt__json_path(path, o->path, "engine"));
    if (s == PT_OK) s = component((void **)&p->motor, &pt__motor_kind, o, "motor", n->motor, arch);
    if (s == PT_OK) s = component((void **)&p->generator, &pt__motor_kind, o, "generator", n->generator, arch);
    if (s == PT_OK) s = component((void **)&p->battery, &pt__battery_kind, o, "battery", n->battery, arch);
    if (s == PT_OK) s = component((void **)&p->gearbox, &pt__gearbox_kind, o, "gearbox", REQ, arch);
    if (s == PT_OK && (p->gearbox->has_tc || p->gearbox->has_cvt) && arch != PT_ARCH_CONVENTIONAL)
        s = pt__error(PT_E_UNSUPPORTED, "%s/%s: modelled in the conventional architecture only", /* operating_point.c */
                     pt__json_path(path, o->path, "gearbox"), p->gearbox->has_tc ? "torque_converter" : "cvt");
    if (s == PT_OK) s = component((void **)&p->clutch, &pt__clutch_kind, o, "clutch", n->clutch, arch);
    if (s == PT_OK) s = component((void **)&p->coupler, &pt__coupler_kind, o, "coupler", n->coupler, arch);
    if (s == PT_OK) s = component((void **)&p->planetary, &pt__planetary_kind, o, "planetary", n->planetary, arch);
    if (s == PT_OK && p->planetary) {
        int32_t dflt = p->vehicle->body == PT_VEHICLE_TRACKED ? 2 : 1;
        s = pt__jint_opt(o, "sides", 1, 2, dflt, &p->sides);
        if (s == PT_OK) s = pt__jnum_opt(o, "motor_ratio", PT_GT(0), 1.0, &p->motor_ratio);
        if (s == PT_OK) s = pt__jnum_opt(o, "output_ratio", PT_GT(0), 1.0, &p->output_ratio);
        if (s == PT_OK && (p->planetary->engine != 1 || p->planetary->motor != 0 || p->planetary->output != 2))
            s = pt__error(PT_E_UNSUPPORTED, "%s: the planetary architecture needs the engine on the carrier, the motor on "
                                           "the sun and the output on the ring (paper 002)",
                         pt__json_path(path, o->path, "planetary"));
    }
    if (s == PT_OK) s = read_loads(p, o);
    if (s == PT_OK) s = keep_object(&p->control, o, "control");
    if (s == PT_OK) s = keep_object(&p->targets, o, "targets");
    if (s != PT_OK) return s;
    if (p->vehicle->body != PT_VEHICLE_WHEELED && p->vehicle->body != PT_VEHICLE_TRACKED)
        return pt__error(PT_E_INTERNAL, "powertrain: unknown vehicle body");
    p->radius = p->vehicle->radius;
    p->add_inertias = !p->vehicle->has_delta;
    /* the control strategy now, so that a bad key fails here (its pointers
     * under the powertrain's path) */
    s = pt__ems_parse(&p->strategy, p, p->control, pt__json_path(path, o->path, "control"));
    if (s == PT_OK) s = pt__targets_parse(&p->target_spec, p->targets, pt__json_path(path, o->path, "targets"));
    if (s != PT_OK) return s;
    warn_top_speed(p, o->path);
    return PT_OK;
}

static const pt_component_kind powertrain_kind = {"powertrain", build, destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(powertrain, powertrain_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(powertrain, powertrain_kind)

pt_status pt__powertrain_from_item(pt_powertrain **out, const cJSON *item, const char *path)
{
    void *obj = NULL;
    pt_status s = pt__component_from_item(&obj, &powertrain_kind, item, path);
    *out = obj;
    return s;
}

/* ---- writing ------------------------------------------------------------- */

typedef pt_status (*to_json_fn)(char *, size_t, size_t *, const void *);

/* A component's own JSON, parsed back into a node (its "type" removed). */
static bool add_component(cJSON *root, const char *key, const void *obj, to_json_fn fn)
{
    if (!obj) return true;
    size_t needed = 0;
    fn(NULL, 0, &needed, obj);
    char *text = needed ? malloc(needed) : NULL;
    bool ok = text && fn(text, needed, &needed, obj) == PT_OK;
    cJSON *node = ok ? cJSON_Parse(text) : NULL;
    free(text);
    if (!node) return false;
    cJSON_DeleteItemFromObjectCaseSensitive(node, "type");
    return cJSON_AddItemToObject(root, key, node) != 0;
}

pt_status pt_powertrain_to_json(char *buf, size_t cap, size_t *needed, const pt_powertrain *p)
{
    if (needed) *needed = 0;
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_to_json: powertrain is NULL");
    cJSON *r = cJSON_CreateObject();
    bool ok = r && pt__jw_str(r, "type", "powertrain") && pt__jw_str(r, "architecture", arch_names[p->arch]);
    if (ok && p->name[0]) ok = pt__jw_str(r, "name", p->name);
    ok = ok && add_component(r, "vehicle", p->vehicle, (to_json_fn)pt_vehicle_to_json);
    ok = ok && add_component(r, "engine", p->engine, (to_json_fn)pt_engine_to_json);
    ok = ok && add_component(r, "motor", p->motor, (to_json_fn)pt_motor_to_json);
    ok = ok && add_component(r, "generator", p->generator, (to_json_fn)pt_motor_to_json);
    ok = ok && add_component(r, "battery", p->battery, (to_json_fn)pt_battery_to_json);
    ok = ok && add_component(r, "gearbox", p->gearbox, (to_json_fn)pt_gearbox_to_json);
    ok = ok && add_component(r, "clutch", p->clutch, (to_json_fn)pt_clutch_to_json);
    ok = ok && add_component(r, "coupler", p->coupler, (to_json_fn)pt_coupler_to_json);
    ok = ok && add_component(r, "planetary", p->planetary, (to_json_fn)pt_planetary_to_json);
    if (ok && p->planetary) ok = pt__jw_int(r, "sides", p->sides) && pt__jw_num(r, "motor_ratio", p->motor_ratio) &&
                                 (p->output_ratio == 1.0 || pt__jw_num(r, "output_ratio", p->output_ratio));
    if (ok && (p->acc_mech_w > 0 || p->acc_elec_w > 0)) {
        cJSON *acc = cJSON_AddObjectToObject(r, "accessories");
        ok = acc && pt__jw_num(acc, "mechanical_w", p->acc_mech_w) && pt__jw_num(acc, "electrical_w", p->acc_elec_w);
    }
    ok = ok && pt__jw_bool(r, "stop_start", p->stop_start);
    if (ok && p->start_fuel_g > 0) ok = pt__jw_num(r, "engine_start_fuel_g", p->start_fuel_g);
    if (ok && p->generator) ok = pt__jw_num(r, "generator_ratio", p->generator_ratio);
    if (ok && p->control) ok = cJSON_AddItemToObject(r, "control", cJSON_Duplicate(p->control, true)) != 0;
    if (ok && p->targets) ok = cJSON_AddItemToObject(r, "targets", cJSON_Duplicate(p->targets, true)) != 0;
    return pt__json_emit(r, ok, buf, cap, needed);
}

/* ---- queries ------------------------------------------------------------- */

pt_status pt_powertrain_components(const pt_vehicle **out_vehicle, const pt_engine **out_engine,
                                   const pt_motor **out_motor, const pt_battery **out_battery,
                                   const pt_gearbox **out_gearbox, const pt_powertrain *p)
{
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_components: powertrain is NULL");
    if (out_vehicle) *out_vehicle = p->vehicle;
    if (out_engine) *out_engine = p->engine;
    if (out_motor) *out_motor = p->motor;
    if (out_battery) *out_battery = p->battery;
    if (out_gearbox) *out_gearbox = p->gearbox;
    return PT_OK;
}

pt_status pt_powertrain_info(pt_architecture *out_architecture, int32_t *out_gears, const pt_powertrain *p)
{
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_info: powertrain is NULL");
    if (out_architecture) *out_architecture = p->arch;
    if (out_gears) *out_gears = pt__powertrain_gears(p);
    return PT_OK;
}

static bool mode_available(const pt_powertrain *p, pt_drive_mode mode)
{
    bool parallel = p->arch == PT_ARCH_TORQUE_COUPLED || p->arch == PT_ARCH_P2;
    /* planetary (paper 002's layout, which the powertrain requires: engine
     * on the carrier, motor on the sun, load on the ring): electric with
     * the engine off and the carrier locked; hybrid with the engine driving
     * and the motor holding the reaction torque (eq. 19); no engine-only
     * mode, as without the motor's reaction torque the ring carries none
     * (docs/models.md) */
    switch (mode) {
    case PT_DRIVE_ELECTRIC: return p->motor != NULL;
    case PT_DRIVE_ENGINE: return p->arch == PT_ARCH_CONVENTIONAL || parallel;
    case PT_DRIVE_HYBRID: return parallel || p->arch == PT_ARCH_PLANETARY;
    }
    return false;
}

pt_status pt_powertrain_has_mode(int32_t *out_available, const pt_powertrain *p, pt_drive_mode mode)
{
    if (!out_available || !p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_has_mode: NULL argument");
    if (mode != PT_DRIVE_ELECTRIC && mode != PT_DRIVE_ENGINE && mode != PT_DRIVE_HYBRID)
        return pt__error(PT_E_INVALID_ARG, "pt_powertrain_has_mode: unknown mode %d", (int)mode);
    *out_available = mode_available(p, mode);
    return PT_OK;
}

/* the highest vehicle speed the queries take (as a cycle's, PT_CYCLE_SPEED_MAX_M_S) */
#define PT_POWERTRAIN_SPEED_MAX_M_S 200.0

static pt_status check_gear(const pt_powertrain *p, int32_t gear, const char *fn)
{
    if (gear < 1 || gear > pt__powertrain_gears(p))
        return pt__error(PT_E_RANGE, "%s: gear %d outside [1, %d]", fn, gear, pt__powertrain_gears(p));
    return PT_OK;
}

pt_status pt_powertrain_operating_point(double *out_values, size_t cap, const pt_powertrain *p, double speed_m_s,
                                        double accel_m_s2, double grade, int32_t gear, double control)
{
    if (!out_values || !p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_operating_point: NULL argument");
    pt_status s = check_gear(p, gear, "pt_powertrain_operating_point");
    if (s != PT_OK) return s;
    /* the physical ranges of a road vehicle's state (those of a drive cycle:
     * speed up to 200 m/s, grade as rise over run within +-1) */
    if (!(speed_m_s >= 0 && speed_m_s <= PT_POWERTRAIN_SPEED_MAX_M_S) || !(fabs(accel_m_s2) <= 100.0) ||
        !(fabs(grade) <= 1.0) || !isfinite(control))
        return pt__error(PT_E_RANGE, "pt_powertrain_operating_point: expected speed in [0, 200] m/s, acceleration in "
                                    "[-100, 100] m/s^2, grade in [-1, 1] and a finite control");
    double w, t, dw;
    pt__powertrain_wheel(p, speed_m_s, accel_m_s2, grade, &w, &t, &dw);
    pt_op op;
    pt__powertrain_eval(p, w, t, dw, gear - 1, control, &op);
    for (int c = 0; c < PT_OP_CHANNEL_COUNT; ++c)
        if (!isfinite(op.v[c]))
            return pt__error(PT_E_INTERNAL, "pt_powertrain_operating_point: channel %d not finite at v = %g m/s, "
                                           "a = %g m/s^2, grade %g, gear %d, control %g", c, speed_m_s, accel_m_s2,
                            grade, gear, control);
    memcpy(out_values, op.v, (cap < PT_OP_CHANNEL_COUNT ? cap : PT_OP_CHANNEL_COUNT) * sizeof(double));
    return PT_OK;
}

pt_status pt_powertrain_max_tractive_force(double *out_force_n, int32_t *out_limit, const pt_powertrain *p,
                                           pt_drive_mode mode, int32_t gear, double speed_m_s)
{
    if (!out_force_n || !p) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_max_tractive_force: NULL argument");
    int32_t avail = 0;
    pt_status s = pt_powertrain_has_mode(&avail, p, mode);
    if (s != PT_OK) return s;
    if (!avail)
        return pt__error(PT_E_UNSUPPORTED, "pt_powertrain_max_tractive_force: architecture \"%s\" has no %s mode",
                        arch_names[p->arch], mode == PT_DRIVE_ELECTRIC ? "electric" : (mode == PT_DRIVE_ENGINE ? "engine" : "hybrid"));
    s = check_gear(p, gear, "pt_powertrain_max_tractive_force");
    if (s != PT_OK) return s;
    if (!(speed_m_s >= 0 && speed_m_s <= PT_POWERTRAIN_SPEED_MAX_M_S))
        return pt__error(PT_E_RANGE, "pt_powertrain_max_tractive_force: expected a speed in [0, 200] m/s");
    int32_t limit;
    *out_force_n = pt__powertrain_max_force(p, mode, gear - 1, speed_m_s, &limit);
    if (out_limit) *out_limit = limit;
    return PT_OK;
}

/* one more line of key figures per component (pt_check_json) */
pt_status pt__powertrain_describe_components(char *line, size_t cap, const cJSON *doc)
{
    void *obj = NULL;
    pt_status s = pt__component_from_item(&obj, &powertrain_kind, doc, "");
    if (s != PT_OK) return s;
    const pt_powertrain *p = obj;
    enum { VEHICLE, ENGINE, MOTOR, GENERATOR, BATTERY, GEARBOX, PARTS };
    char text[PARTS][512] = {{0}};
    const size_t n = sizeof text[0];
    static const char generator[] = "generator: ";
    pt__vehicle_summary(text[VEHICLE], n, p->vehicle);
    if (p->engine) pt__engine_summary(text[ENGINE], n, p->engine);
    if (p->motor) pt__motor_summary(text[MOTOR], n, p->motor);
    if (p->generator) {
        memcpy(text[GENERATOR], generator, sizeof generator);
        pt__motor_summary(text[GENERATOR] + sizeof generator - 1, n - sizeof generator + 1, p->generator);
    }
    if (p->battery) pt__battery_summary(text[BATTERY], n, p->battery);
    pt__gearbox_summary(text[GEARBOX], n, p->gearbox);
    destroy(obj);
    for (int i = 0; i < PARTS; ++i) {
        size_t used = strlen(line);
        if (text[i][0] && used < cap) snprintf(line + used, cap - used, "\n  %s", text[i]);
    }
    return PT_OK;
}

/* describe function for pt_check_json ("powertrain") */
pt_status pt__powertrain_describe(char *line, size_t cap, const cJSON *doc)
{
    void *obj = NULL;
    pt_status s = pt__component_from_item(&obj, &powertrain_kind, doc, "");
    if (s != PT_OK) return s;
    const pt_powertrain *p = obj;
    snprintf(line, cap, "powertrain%s%s%s: %s, %.0f kg, %d gear%s%s%s%s%s%s", p->name[0] ? " \"" : "", p->name,
             p->name[0] ? "\"" : "", arch_names[p->arch], p->vehicle->mass, pt__powertrain_gears(p),
             pt__powertrain_gears(p) == 1 ? "" : "s", p->engine ? ", engine" : "", p->motor ? ", motor" : "",
             p->battery ? ", battery" : "", p->strategy.kind != PT_EMS_NONE ? ", strategy " : "",
             p->strategy.kind != PT_EMS_NONE ? pt__ems_name(p->strategy.kind) : "");
    destroy(obj);
    return PT_OK;
}

bool pt__powertrain_parallel(const pt_powertrain *p)
{
    return p->arch == PT_ARCH_TORQUE_COUPLED || p->arch == PT_ARCH_P2;
}

bool pt__powertrain_speed_coupled(const pt_powertrain *p) { return p->arch == PT_ARCH_PLANETARY; }

bool pt__powertrain_engine_drives_wheels(const pt_powertrain *p) { return p->engine && p->arch != PT_ARCH_SERIES; }

bool pt__powertrain_engine_only(const pt_powertrain *p) { return p->engine && p->arch == PT_ARCH_CONVENTIONAL; }

bool pt__powertrain_genset(const pt_powertrain *p) { return p->arch == PT_ARCH_SERIES; }

pt_drive_mode pt__powertrain_strongest_mode(const pt_powertrain *p)
{
    if (pt__powertrain_parallel(p)) return PT_DRIVE_HYBRID;
    return p->arch == PT_ARCH_CONVENTIONAL ? PT_DRIVE_ENGINE : PT_DRIVE_ELECTRIC;
}

double pt__powertrain_control_min(const pt_powertrain *p) { return p->arch == PT_ARCH_SERIES ? 0.0 : -1.0; }

int pt__powertrain_motor_count(const pt_powertrain *p) { return p->arch == PT_ARCH_PLANETARY ? p->sides : 1; }

double pt__powertrain_input_inertia(const pt_powertrain *p, int g, bool engine_coupled)
{
    double s1 = p->coupler ? p->coupler->s1 : 1.0, s2 = p->coupler ? p->coupler->s2 : 1.0;
    double j = p->gearbox->inertia[g];
    if (p->motor) j += p->motor->spec.inertia_kg_m2 * s2 * s2;
    if (p->engine && p->arch != PT_ARCH_SERIES) {
        if (p->clutch) j += p->clutch->inertia * s1 * s1;
        if (engine_coupled) j += p->engine->inertia_kg_m2 * s1 * s1;
    }
    return j;
}
