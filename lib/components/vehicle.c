/* The vehicle body: construction from JSON, road load, inertial force,
 * adhesion limit and dynamic factor. The tracked-vehicle turning model
 * (paper 002 eq. 2-3) is in vehicle_tracked.c. Equations: docs/models.md. */
#include "components/vehicle.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/component.h"
#include "components/plausibility.h"
#include "components/summary.h"
#include "components/vehicle_tracked.h"
#include "core/error.h"
#include "core/units.h"
#include "core/warning.h"

static const char *const body_names[] = {"wheeled", "tracked"};
static const char *const axle_names[] = {"all", "front", "rear"};

/* Cd/A/f keys, refused together with "coast_down". */
static const char *const cdaf_keys[] = {"drag_coefficient", "frontal_area_m2", "air_density_kg_m3",
                                        "rolling_resistance_coefficient", "rolling_resistance_f1_s_m",
                                        "rolling_resistance_f2_s2_m2"};

#define PT_AIR_DENSITY_DEFAULT 1.2041 /* kg/m^3, dry air at 20 C and 101.325 kPa */
#define PT_COAST_DOWN_CHECK_KMH 250.0 /* default top of the speeds a coast-down curve must be positive over */
#define PT_LBF_N 4.4482216152605      /* N per pound-force (exact: 0.45359237 kg x 9.80665 m/s^2) */
#define PT_MPH_MS 0.44704             /* m/s per mile per hour (exact) */
#define PT_ADHESION_DEFAULT 0.8       /* dry asphalt, peak (Wong, Table 1.4 range 0.8-0.9) */

static void vehicle_destroy(void *obj) { free(obj); }

static pt_status read_inertia(pt_vehicle *v, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    v->has_delta = pt__jobj_take(o, "rotating_mass_factor") != NULL;
    if (v->has_delta) {
        const char *other = pt__jobj_peek(o, "wheel_inertia_kg_m2")       ? "wheel_inertia_kg_m2"
                            : pt__jobj_peek(o, "driveline_inertia_kg_m2") ? "driveline_inertia_kg_m2"
                                                                          : NULL;
        if (other)
            return pt__error(PT_E_SCHEMA,
                            "%s: give either rotating_mass_factor or wheel/driveline inertias, not both "
                            "(found \"%s\")",
                            pt__json_path(path, o->path, "rotating_mass_factor"), other);
        pt_status s = pt__jnum(o, "rotating_mass_factor", PT_IN(1.0, 3.0), &v->delta);
        if (s != PT_OK) return s;
        v->m_eq = v->delta * v->mass; /* delta m, paper 000 P3 and D */
        return PT_OK;
    }
    pt_status s = pt__jnum_opt(o, "wheel_inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), 0.0, &v->j_wheel);
    if (s == PT_OK) s = pt__jnum_opt(o, "driveline_inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), 0.0, &v->j_driveline);
    if (s != PT_OK) return s;
    v->delta = 1.0;
    /* m + (4 J_w + J_d N_d^2)/R_t^2 of paper 001 eq. 1-2 with the inertias
     * given already summed and reflected to the wheel axle */
    v->m_eq = v->mass + (v->j_wheel + v->j_driveline) / (v->radius * v->radius);
    return PT_OK;
}

/* One coast-down coefficient, in SI (key_si) or in EPA's units (key_epa,
 * times `to_si`); exactly one of the two, or neither (then 0) when optional.
 * Any sign: the road load as a whole is checked by check_coast_down_force. */
static pt_status read_coefficient(pt_jobj *c, const char *key_si, const char *key_epa, double to_si, bool required,
                                  double *out)
{
    char path[PT_JSON_PATH_MAX];
    bool hs = pt__jobj_peek(c, key_si) != NULL, he = pt__jobj_peek(c, key_epa) != NULL;
    if (hs && he)
        return pt__error(PT_E_SCHEMA, "%s: give either %s or %s, not both", pt__json_path(path, c->path, key_epa),
                        key_si, key_epa);
    if (!hs && !he && required)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (or give %s)", pt__json_path(path, c->path, key_si),
                        key_epa);
    if (!he) return pt__jnum_opt(c, key_si, PT_ANY, 0.0, out);
    double x;
    pt_status s = pt__jnum(c, key_epa, PT_ANY, &x);
    *out = x * to_si;
    return s;
}

/* The coast-down road load F(v) = A + B v + C v^2 must be positive on
 * [0, v_check] (a target curve of any coefficient signs, as EPA publishes
 * them: B < 0 is common). Its minimum on the interval is at an end or at
 * the vertex v* = -B / (2 C) when C > 0 and v* lies inside. */
static pt_status check_coast_down_force(const pt_vehicle *v, const char *cpath)
{
    char b1[32], b2[32], b3[32];
    double vmax = pt__kmh_to_ms(v->cd_check_kmh), a = v->cd_a, b = v->cd_b, c = v->cd_c;
    double vs[3] = {0.0, vmax, 0.0};
    size_t n = 2;
    if (c > 0.0 && -b / (2.0 * c) > 0.0 && -b / (2.0 * c) < vmax) vs[n++] = -b / (2.0 * c);
    double vmin = 0.0, fmin = HUGE_VAL;
    for (size_t i = 0; i < n; ++i) {
        double f = a + (b + c * vs[i]) * vs[i];
        if (f < fmin) fmin = f, vmin = vs[i];
    }
    if (fmin > 0.0) return PT_OK;
    return pt__error(PT_E_RANGE,
                    "%s: the road load A + B v + C v^2 must be positive from 0 to %s km/h (valid_to_kmh), "
                    "but it is %s N at %s km/h",
                    cpath[0] ? cpath : "/", pt__fmt_double(b1, v->cd_check_kmh), pt__fmt_double(b2, fmin),
                    pt__fmt_double(b3, pt__ms_to_kmh(vmin)));
}

static pt_status read_road_load_wheeled(pt_vehicle *v, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    pt_status s;
    if (pt__jobj_take(o, "coast_down")) {
        for (size_t i = 0; i < sizeof cdaf_keys / sizeof cdaf_keys[0]; ++i)
            if (pt__jobj_peek(o, cdaf_keys[i]))
                return pt__error(PT_E_SCHEMA,
                                "%s: give either coast_down or drag_coefficient, frontal_area_m2 and "
                                "rolling_resistance_coefficient, not both (found \"%s\")",
                                pt__json_path(path, o->path, "coast_down"), cdaf_keys[i]);
        pt_jobj c;
        s = pt__jobj_child(&c, o, "coast_down", true, NULL);
        if (s == PT_OK) s = read_coefficient(&c, "a_n", "a_lbf", PT_LBF_N, true, &v->cd_a);
        if (s == PT_OK) s = read_coefficient(&c, "b_n_s_m", "b_lbf_per_mph", PT_LBF_N / PT_MPH_MS, false, &v->cd_b);
        if (s == PT_OK)
            s = read_coefficient(&c, "c_n_s2_m2", "c_lbf_per_mph2", PT_LBF_N / (PT_MPH_MS * PT_MPH_MS), true, &v->cd_c);
        if (s == PT_OK)
            s = pt__jnum_opt(&c, "valid_to_kmh", PT_IN_OC(0.0, 1000.0), PT_COAST_DOWN_CHECK_KMH, &v->cd_check_kmh);
        if (s == PT_OK) s = pt__jobj_finish(&c);
        if (s == PT_OK) s = check_coast_down_force(v, c.path);
        if (s != PT_OK) return s;
        v->coast_down = true;
        /* F = A + B v + C v^2; A + B v is rolling (scaled by cos alpha on a
         * grade), C v^2 aerodynamic */
        v->roll_a = v->cd_a;
        v->roll_b = v->cd_b;
        v->roll_c = 0.0;
        v->aero_k = v->cd_c;
        return PT_OK;
    }
    s = pt__jnum(o, "drag_coefficient", PT_IN(0.0, 3.0), &v->cd);
    if (s == PT_OK) s = pt__jnum(o, "frontal_area_m2", PT_IN_OC(0.0, 50.0), &v->area);
    if (s == PT_OK) s = pt__jnum_opt(o, "air_density_kg_m3", PT_IN_OC(0.0, 2.0), PT_AIR_DENSITY_DEFAULT, &v->rho);
    if (s == PT_OK) s = pt__jnum(o, "rolling_resistance_coefficient", PT_IN(0.0, 1.0), &v->f0);
    if (s == PT_OK) s = pt__jnum_opt(o, "rolling_resistance_f1_s_m", PT_GE(0.0), 0.0, &v->f1);
    if (s == PT_OK) s = pt__jnum_opt(o, "rolling_resistance_f2_s2_m2", PT_GE(0.0), 0.0, &v->f2);
    if (s != PT_OK) return s;
    /* F_f = m g f (paper 000), f = f0 + f1 v + f2 v^2 */
    v->roll_a = v->weight * v->f0;
    v->roll_b = v->weight * v->f1;
    v->roll_c = v->weight * v->f2;
    /* F_w = 0.5 rho Cd A v^2 (paper 000's C_D A u^2/21.15 with u in km/h
     * is this with rho = 1.2258 kg/m^3) */
    v->aero_k = 0.5 * v->rho * v->cd * v->area;
    return PT_OK;
}

static pt_status read_axle(pt_vehicle *v, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX], a[32];
    int axle;
    pt_status s = pt__jenum_opt(o, "driven_axle", axle_names, 3, PT_AXLE_ALL, &axle);
    if (s != PT_OK) return s;
    v->axle = (pt_driven_axle)axle;
    if (v->axle == PT_AXLE_ALL) {
        if (pt__jobj_take(o, "driven_axle_load_fraction"))
            return pt__error(PT_E_SCHEMA,
                            "%s: only with \"driven_axle\": \"front\" or \"rear\" (with all wheels driven "
                            "the whole weight is on driven wheels)",
                            pt__json_path(path, o->path, "driven_axle_load_fraction"));
        v->axle_share = 1.0;
    } else {
        s = pt__jnum(o, "driven_axle_load_fraction", PT_IN_OO(0.0, 1.0), &v->axle_share);
        if (s != PT_OK) return s;
    }
    bool has_h = pt__jobj_take(o, "cg_height_m") != NULL, has_l = pt__jobj_take(o, "wheelbase_m") != NULL;
    if (has_h != has_l)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (cg_height_m and wheelbase_m come together)",
                        pt__json_path(path, o->path, has_h ? "wheelbase_m" : "cg_height_m"));
    if (!has_h) return PT_OK;
    s = pt__jnum(o, "cg_height_m", PT_IN_OC(0.0, 10.0), &v->cg_height);
    if (s == PT_OK) s = pt__jnum(o, "wheelbase_m", PT_IN_OC(0.0, 20.0), &v->wheelbase);
    if (s != PT_OK) return s;
    v->load_transfer = true;
    if (v->axle == PT_AXLE_REAR && !(v->phi * v->cg_height / v->wheelbase < 1.0))
        return pt__error(PT_E_RANGE,
                        "%s: adhesion_coefficient * cg_height_m / wheelbase_m must be < 1 for rear-wheel "
                        "drive, got %s",
                        pt__json_path(path, o->path, "cg_height_m"),
                        pt__fmt_double(a, v->phi * v->cg_height / v->wheelbase));
    return PT_OK;
}

static pt_status vehicle_build(void **out, pt_jobj *o)
{
    pt_vehicle *v = calloc(1, sizeof *v);
    if (!v) return pt__error(PT_E_NOMEM, "vehicle: out of memory");
    *out = v;
    int body;
    pt_status s = pt__jtype(o, "vehicle");
    if (s == PT_OK) s = pt__jenum_opt(o, "body", body_names, 2, PT_VEHICLE_WHEELED, &body);
    if (s != PT_OK) return s;
    v->body = (pt_vehicle_body)body;
    v->g = PT_G0;
    s = pt__jnum(o, "mass_kg", PT_IN_OC(0.0, 1e6), &v->mass);
    if (s != PT_OK) return s;
    v->weight = v->mass * v->g;
    /* a wheel or sprocket from 5 cm (a scooter's is about 10) to 5 m: beyond
     * that no vehicle's, and a radius near 0 makes every wheel speed
     * overflow (fuzz finding F1, docs/reliability.md) */
    s = pt__jnum(o, v->body == PT_VEHICLE_TRACKED ? "sprocket_radius_m" : "wheel_radius_m", PT_IN(0.05, 5.0),
                &v->radius);
    if (s == PT_OK) s = read_inertia(v, o);
    if (s == PT_OK) s = pt__jnum_opt(o, "grade", PT_IN(-1.0, 1.0), 0.0, &v->grade);
    if (s == PT_OK) s = pt__jnum_opt(o, "adhesion_coefficient", PT_IN_OC(0.0, 2.0), PT_ADHESION_DEFAULT, &v->phi);
    if (s != PT_OK) return s;
    if (v->body == PT_VEHICLE_TRACKED) return pt__vehicle_read_tracked(v, o);
    s = read_road_load_wheeled(v, o);
    if (s == PT_OK) s = read_axle(v, o);
    return s;
}

static const pt_component_kind vehicle_kind = {"vehicle", vehicle_build, vehicle_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(vehicle, vehicle_kind)

void pt_vehicle_free(pt_vehicle *vehicle) { vehicle_destroy(vehicle); }

pt_status pt__vehicle_build_item(pt_vehicle **out, const cJSON *item, const char *path)
{
    return pt__component_from_item((void **)out, &vehicle_kind, item, path);
}

/* ---- writing ------------------------------------------------------------ */

pt_status pt_vehicle_to_json(char *buf, size_t cap, size_t *needed, const pt_vehicle *v)
{
    if (needed) *needed = 0;
    if (!v) return pt__error(PT_E_INVALID_ARG, "vehicle: vehicle is NULL");
    cJSON *r = cJSON_CreateObject();
    bool ok = r != NULL;
    bool tracked = v->body == PT_VEHICLE_TRACKED;
    ok = ok && pt__jw_str(r, "type", "vehicle");
    ok = ok && pt__jw_str(r, "body", body_names[v->body]);
    ok = ok && pt__jw_num(r, "mass_kg", v->mass);
    ok = ok && pt__jw_num(r, tracked ? "sprocket_radius_m" : "wheel_radius_m", v->radius);
    if (v->has_delta) {
        ok = ok && pt__jw_num(r, "rotating_mass_factor", v->delta);
    } else {
        ok = ok && pt__jw_num(r, "wheel_inertia_kg_m2", v->j_wheel);
        ok = ok && pt__jw_num(r, "driveline_inertia_kg_m2", v->j_driveline);
    }
    ok = ok && pt__jw_num(r, "grade", v->grade);
    ok = ok && pt__jw_num(r, "adhesion_coefficient", v->phi);
    if (v->coast_down) {
        cJSON *c = cJSON_CreateObject();
        ok = ok && c && cJSON_AddItemToObject(r, "coast_down", c);
        if (!ok) cJSON_Delete(c);
        ok = ok && pt__jw_num(c, "a_n", v->cd_a);
        ok = ok && pt__jw_num(c, "b_n_s_m", v->cd_b);
        ok = ok && pt__jw_num(c, "c_n_s2_m2", v->cd_c);
        ok = ok && pt__jw_num(c, "valid_to_kmh", v->cd_check_kmh);
    } else {
        ok = ok && pt__jw_num(r, "drag_coefficient", v->cd);
        ok = ok && pt__jw_num(r, "frontal_area_m2", v->area);
        ok = ok && pt__jw_num(r, "air_density_kg_m3", v->rho);
        ok = ok && pt__jw_num(r, "rolling_resistance_coefficient", v->f0);
        if (!tracked) {
            ok = ok && pt__jw_num(r, "rolling_resistance_f1_s_m", v->f1);
            ok = ok && pt__jw_num(r, "rolling_resistance_f2_s2_m2", v->f2);
        }
    }
    if (tracked) {
        ok = ok && pt__vehicle_write_tracked(r, v);
    } else {
        ok = ok && pt__jw_str(r, "driven_axle", axle_names[v->axle]);
        if (v->axle != PT_AXLE_ALL) ok = ok && pt__jw_num(r, "driven_axle_load_fraction", v->axle_share);
        if (v->load_transfer) {
            ok = ok && pt__jw_num(r, "cg_height_m", v->cg_height);
            ok = ok && pt__jw_num(r, "wheelbase_m", v->wheelbase);
        }
    }
    return pt__json_emit(r, ok, buf, cap, needed);
}

/* ---- parameters --------------------------------------------------------- */

pt_status pt_vehicle_get_body(pt_vehicle_body *out, const pt_vehicle *v)
{
    if (!out || !v) return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", out ? "vehicle" : "out");
    *out = v->body;
    return PT_OK;
}

pt_status pt_vehicle_param_of(double *out, const pt_vehicle *v, pt_vehicle_param_id which)
{
    if (!out || !v) return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", !out ? "out" : "vehicle");
    double x;
    switch (which) {
    case PT_VEHICLE_MASS_KG: x = v->mass; break;
    case PT_VEHICLE_EQUIVALENT_MASS_KG: x = v->m_eq; break;
    case PT_VEHICLE_DRIVE_RADIUS_M: x = v->radius; break;
    case PT_VEHICLE_GRADE: x = v->grade; break;
    case PT_VEHICLE_ADHESION_COEFFICIENT: x = v->phi; break;
    case PT_VEHICLE_AERO_N_S2_M2: x = v->aero_k; break;
    case PT_VEHICLE_ROLL_A_N: x = v->roll_a + v->roll_const; break;
    case PT_VEHICLE_ROLL_B_N_S_M: x = v->roll_b; break;
    case PT_VEHICLE_ROLL_C_N_S2_M2: x = v->roll_c; break;
    case PT_VEHICLE_TERRAIN_COUNT: x = (double)v->nterrain; break;
    default: *out = 0.0; return pt__error(PT_E_INVALID_ARG, "vehicle: no parameter with id %d", (int)which);
    }
    *out = x;
    return PT_OK;
}

pt_status pt_vehicle_param(double *out, const pt_vehicle *v, const char *name)
{
    if (!out || !v || !name)
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", !out ? "out" : !v ? "vehicle" : "name");
    int32_t id;
    if (pt_param_lookup(&id, PT_FAMILY_VEHICLE_PARAM, name) == PT_OK) return pt_vehicle_param_of(out, v, id);
    *out = 0.0;
    char list[400];
    size_t used = 0, n = pt_param_count(PT_FAMILY_VEHICLE_PARAM);
    for (size_t i = 0; i < n; ++i)
        used += (size_t)snprintf(list + used, sizeof list - used, "%s\"%s\"", i ? ", " : "",
                                 pt_param_name(PT_FAMILY_VEHICLE_PARAM, i));
    return pt__error(PT_E_NOT_FOUND, "vehicle: no parameter named \"%.40s\" (available: %s)", name, list);
}

pt_status pt_vehicle_equivalent_mass(double *out_kg, const pt_vehicle *v, double extra)
{
    char a[32];
    if (!out_kg || !v) return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", out_kg ? "vehicle" : "out_kg");
    *out_kg = v->m_eq;
    if (!(extra >= 0.0) || !isfinite(extra))
        return pt__error(PT_E_RANGE, "vehicle: extra inertia = %s kg m^2 (expected a finite number >= 0)",
                        pt__fmt_double(a, extra));
    if (extra > 0.0 && v->has_delta)
        return pt__error(PT_E_UNSUPPORTED,
                        "vehicle: rotating_mass_factor already includes every rotating mass; give "
                        "wheel_inertia_kg_m2 and driveline_inertia_kg_m2 instead to add reflected inertia");
    *out_kg = v->m_eq + extra / (v->radius * v->radius);
    return PT_OK;
}

/* ---- queries ------------------------------------------------------------ */

/* Validate one point; idx is "" or "[k]". */
pt_status pt__vehicle_check_point(const char *idx, double speed, double accel, double grade)
{
    char a[32];
    if (!(speed >= 0.0) || !isfinite(speed))
        return pt__error(PT_E_RANGE, "vehicle: speed%s = %s m/s (expected a finite number >= 0)", idx,
                        pt__fmt_double(a, speed));
    if (!isfinite(accel))
        return pt__error(PT_E_RANGE, "vehicle: acceleration%s = %s m/s^2 (expected a finite number)", idx,
                        pt__fmt_double(a, accel));
    if (!isfinite(grade))
        return pt__error(PT_E_RANGE, "vehicle: grade%s = %s (expected a finite number)", idx, pt__fmt_double(a, grade));
    return PT_OK;
}

static void set(double *p, double x)
{
    if (p) *p = x;
}

/* The four forces at a validated point. For a tracked vehicle: straight
 * running on terrain 0, F_roll = f_r G cos(alpha) + 2 (R_c + R_b). */
static void forces_at(double out[4], const pt_vehicle *v, double speed, double accel, double grade)
{
    double s, c;
    pt__vehicle_trig(grade, &s, &c);
    out[0] = pt__vehicle_roll_(v, speed, c);
    out[1] = pt__vehicle_aero_(v, speed);
    out[2] = v->weight * s;   /* m g sin(alpha), paper 000 P2 */
    out[3] = v->m_eq * accel; /* delta m du/dt, paper 000 P3 */
}

pt_status pt_vehicle_forces(double *roll, double *aero, double *grd, double *inertia, const pt_vehicle *v,
                            double speed, double accel, double grade)
{
    double f[4] = {0, 0, 0, 0};
    pt_status s = v ? pt__vehicle_check_point("", speed, accel, grade)
                    : pt__error(PT_E_INVALID_ARG, "vehicle: vehicle is NULL");
    if (s == PT_OK) forces_at(f, v, speed, accel, grade);
    set(roll, f[0]);
    set(aero, f[1]);
    set(grd, f[2]);
    set(inertia, f[3]);
    return s;
}

static const char *index_text(char buf[32], size_t k)
{
    snprintf(buf, 32, "[%zu]", k);
    return buf;
}

pt_status pt_vehicle_forces_array(double *roll, double *aero, double *grd, double *inertia, const pt_vehicle *v,
                                  const double *speed, const double *accel, const double *grade, size_t n)
{
    if (!v || (n && !speed))
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", v ? "speed" : "vehicle");
    pt_status first = PT_OK;
    char idx[32];
    for (size_t k = 0; k < n; ++k) {
        double a = accel ? accel[k] : 0.0, g = grade ? grade[k] : v->grade, f[4] = {0, 0, 0, 0};
        if (speed[k] >= 0.0 && speed[k] < HUGE_VAL && isfinite(a) && isfinite(g)) {
            forces_at(f, v, speed[k], a, g);
        } else if (first == PT_OK) {
            first = pt__vehicle_check_point(index_text(idx, k), speed[k], a, g);
        }
        if (roll) roll[k] = f[0];
        if (aero) aero[k] = f[1];
        if (grd) grd[k] = f[2];
        if (inertia) inertia[k] = f[3];
    }
    return first;
}

static double total_at(const pt_vehicle *v, double speed, double accel, double grade)
{
    return pt__vehicle_force_(v, speed, accel, grade);
}

pt_status pt_vehicle_tractive_force(double *force, double *power, const pt_vehicle *v, double speed, double accel,
                                    double grade)
{
    double f = 0.0;
    pt_status s = v ? pt__vehicle_check_point("", speed, accel, grade)
                    : pt__error(PT_E_INVALID_ARG, "vehicle: vehicle is NULL");
    if (s == PT_OK) f = total_at(v, speed, accel, grade);
    set(force, f);
    set(power, s == PT_OK ? f * speed : 0.0);
    return s;
}

pt_status pt_vehicle_tractive_force_array(double *force, double *power, const pt_vehicle *v, const double *speed,
                                          const double *accel, const double *grade, size_t n)
{
    if (!v || (n && !speed))
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", v ? "speed" : "vehicle");
    pt_status first = PT_OK;
    char idx[32];
    for (size_t k = 0; k < n; ++k) {
        double a = accel ? accel[k] : 0.0, g = grade ? grade[k] : v->grade, sp = speed[k], f = 0.0;
        if (sp >= 0.0 && sp < HUGE_VAL && isfinite(a) && isfinite(g)) {
            f = total_at(v, sp, a, g);
        } else {
            if (first == PT_OK) first = pt__vehicle_check_point(index_text(idx, k), sp, a, g);
            sp = 0.0;
        }
        if (force) force[k] = f;
        if (power) power[k] = f * sp;
    }
    return first;
}

/* Adhesion limit. No load transfer: phi x m g cos(alpha) (paper 000's
 * phi m g b/L). With load transfer (Wong, Theory of Ground Vehicles, ch. 3,
 * aerodynamic drag acting at the CG height):
 *   front drive: phi W cos(alpha) (x + f h/L) / (1 + phi h/L)
 *   rear drive:  phi W cos(alpha) (x - f h/L) / (1 - phi h/L)
 * with f = F_roll / (W cos(alpha)) at the given speed. Tracked: phi G cos. */
double pt__vehicle_max_force_(const pt_vehicle *v, double speed, double grade)
{
    double s, c;
    pt__vehicle_trig(grade, &s, &c);
    double n = v->weight * c;
    if (v->body == PT_VEHICLE_TRACKED || v->axle == PT_AXLE_ALL) return v->phi * n;
    if (!v->load_transfer) return v->phi * v->axle_share * n;
    double f = (pt__vehicle_roll_(v, speed, 1.0) - v->roll_const) / v->weight, hl = v->cg_height / v->wheelbase, out;
    if (v->axle == PT_AXLE_FRONT)
        out = v->phi * n * (v->axle_share + f * hl) / (1.0 + v->phi * hl);
    else
        out = v->phi * n * (v->axle_share - f * hl) / (1.0 - v->phi * hl);
    return out > 0.0 ? out : 0.0;
}

pt_status pt_vehicle_max_tractive_force(double *force, const pt_vehicle *v, double speed, double grade)
{
    pt_status s = v ? pt__vehicle_check_point("", speed, 0.0, grade)
                    : pt__error(PT_E_INVALID_ARG, "vehicle: vehicle is NULL");
    set(force, s == PT_OK ? pt__vehicle_max_force_(v, speed, grade) : 0.0);
    return s;
}

pt_status pt_vehicle_max_tractive_force_array(double *force, const pt_vehicle *v, const double *speed,
                                              const double *grade, size_t n)
{
    if (!v || (n && (!speed || !force)))
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", !v ? "vehicle" : !speed ? "speed" : "out_force_n");
    pt_status first = PT_OK;
    char idx[32];
    for (size_t k = 0; k < n; ++k) {
        double g = grade ? grade[k] : v->grade;
        if (speed[k] >= 0.0 && speed[k] < HUGE_VAL && isfinite(g)) {
            force[k] = pt__vehicle_max_force_(v, speed[k], g);
        } else {
            force[k] = 0.0;
            if (first == PT_OK) first = pt__vehicle_check_point(index_text(idx, k), speed[k], 0.0, g);
        }
    }
    return first;
}

static pt_status check_force(const char *idx, double speed, double force)
{
    char a[32];
    pt_status s = pt__vehicle_check_point(idx, speed, 0.0, 0.0);
    if (s == PT_OK && !isfinite(force))
        s = pt__error(PT_E_RANGE, "vehicle: tractive force%s = %s N (expected a finite number)", idx,
                     pt__fmt_double(a, force));
    return s;
}

/* D = (F_t - F_w) / (m g), paper 000 */
pt_status pt_vehicle_dynamic_factor(double *out, const pt_vehicle *v, double speed, double force)
{
    if (!out || !v) return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", out ? "vehicle" : "out_d");
    *out = 0.0;
    pt_status s = check_force("", speed, force);
    if (s == PT_OK) *out = (force - pt__vehicle_aero_(v, speed)) / v->weight;
    return s;
}

pt_status pt_vehicle_dynamic_factor_array(double *out, const pt_vehicle *v, const double *speed, const double *force,
                                          size_t n)
{
    if (!v || (n && (!out || !speed || !force)))
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL",
                        !v ? "vehicle" : !out ? "out_d" : !speed ? "speed" : "tractive_force");
    pt_status first = PT_OK;
    char idx[32];
    for (size_t k = 0; k < n; ++k) {
        if (speed[k] >= 0.0 && speed[k] < HUGE_VAL && isfinite(force[k])) {
            out[k] = (force[k] - pt__vehicle_aero_(v, speed[k])) / v->weight;
        } else {
            out[k] = 0.0;
            if (first == PT_OK) first = check_force(index_text(idx, k), speed[k], force[k]);
        }
    }
    return first;
}

/* ---- pt_check_json ------------------------------------------------------ */

/* x to 6 significant digits, in the C locale's notation */
static const char *fmt6(char buf[32], double x)
{
    snprintf(buf, 32, "%.6g", x);
    return pt__fmt_double(buf, strtod(buf, NULL));
}

void pt__vehicle_summary(char *line, size_t cap, const pt_vehicle *v)
{
    char m[32], me[32], r[32], k[32], ph[32];
    fmt6(m, v->mass);
    fmt6(me, v->m_eq);
    fmt6(r, v->radius);
    fmt6(k, v->aero_k);
    fmt6(ph, v->phi);
    /* what the road load was computed from */
    char basis[128] = " (coast-down)", cd[32], area[32], f[32];
    if (!v->coast_down)
        snprintf(basis, sizeof basis, " (C_D %s, A %s m^2, f %s)", fmt6(cd, v->cd), fmt6(area, v->area), fmt6(f, v->f0));
    if (v->body == PT_VEHICLE_TRACKED) {
        char b[32], l[32], names[200] = "";
        size_t used = 0;
        for (int32_t i = 0; i < v->nterrain && used < sizeof names - 40; ++i)
            used += (size_t)snprintf(names + used, sizeof names - used, "%s%s", i ? ", " : "", v->terrain[i].name);
        snprintf(line, cap,
                 "vehicle: tracked, %s kg (equivalent %s kg), tread %s m, track length %s m, sprocket radius %s m, "
                 "drag %s N/(m/s)^2%s, %d terrain%s (%s)",
                 m, me, fmt6(b, v->tread), fmt6(l, v->track_length), r, k, basis, (int)v->nterrain,
                 v->nterrain == 1 ? "" : "s", names);
    } else {
        char a[32];
        snprintf(line, cap,
                 "vehicle: wheeled, %s kg (equivalent %s kg), wheel radius %s m, road load %s + %s v^2 N%s, "
                 "adhesion %s on %s",
                 m, me, r, fmt6(a, v->roll_a), k, basis, ph,
                 v->axle == PT_AXLE_ALL ? "all wheels" : v->axle == PT_AXLE_FRONT ? "the front axle" : "the rear axle");
    }
}

pt_status pt__vehicle_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_vehicle *v;
    pt_status s = pt__vehicle_build_item(&v, doc, "");
    if (s != PT_OK) return s;
    pt__vehicle_summary(line, cap, v);
    pt_vehicle_free(v);
    return PT_OK;
}

/* ---- plausibility --------------------------------------------------------- */

/* Road vehicles weigh 50 kg (a light motorcycle) to 100 t (the heaviest road
 * trains; a battle tank is 70 t); C_D of bodies is 0.2-1.2 (cars to tracked
 * vehicles); A is 0.6 m^2 (a motorcycle) to 10 m^2 (a truck); a wheel
 * radius above 2 m is a mining truck's diameter; tyres roll with f =
 * 0.005-0.03 on roads. */
#define VEHICLE_MASS_MIN_KG 50.0
#define VEHICLE_MASS_MAX_KG 1e5
#define VEHICLE_CD_MIN 0.1
#define VEHICLE_CD_MAX 1.5
#define VEHICLE_AREA_MIN_M2 0.5
#define VEHICLE_AREA_MAX_M2 20.0
#define VEHICLE_RADIUS_MAX_M 2.0
#define VEHICLE_ROLLING_MAX 0.1

void pt__vehicle_plausibility(const void *obj, const cJSON *node, const char *path)
{
    (void)node;
    const pt_vehicle *v = obj;
    char p[PT_JSON_PATH_MAX];
    if (v->mass < VEHICLE_MASS_MIN_KG || v->mass > VEHICLE_MASS_MAX_KG)
        pt__warn(pt__json_path(p, path, "mass_kg"), "%.6g kg: %s", v->mass,
                v->mass < VEHICLE_MASS_MIN_KG ? "t given as kg?" : "the weight in N given as the mass in kg?");
    if (v->radius > VEHICLE_RADIUS_MAX_M)
        pt__warn(pt__json_path(p, path, v->body == PT_VEHICLE_TRACKED ? "sprocket_radius_m" : "wheel_radius_m"),
                "%.6g m: the diameter given as the radius?", v->radius);
    if (v->coast_down) return; /* no C_D, A or f */
    /* C_D = 0 and f = 0 switch a force off on purpose (test documents) */
    if (v->cd > VEHICLE_CD_MAX || (v->cd > 0.0 && v->cd < VEHICLE_CD_MIN))
        pt__warn(pt__json_path(p, path, "drag_coefficient"), "%.6g: %s", v->cd,
                v->cd > VEHICLE_CD_MAX ? "C_D*A (m^2) given as C_D?" : "a misplaced decimal point?");
    if (v->area > VEHICLE_AREA_MAX_M2 || v->area < VEHICLE_AREA_MIN_M2)
        pt__warn(pt__json_path(p, path, "frontal_area_m2"), "%.6g m^2: %s", v->area,
                v->area > VEHICLE_AREA_MAX_M2 ? "ft^2 given as m^2?" : "a misplaced decimal point?");
    if (v->body == PT_VEHICLE_WHEELED && v->f0 > VEHICLE_ROLLING_MAX)
        pt__warn(pt__json_path(p, path, "rolling_resistance_coefficient"),
                "%.6g: the adhesion coefficient or a grade given as f?", v->f0);
}

double pt__vehicle_accel_(const pt_vehicle *v, double force, double speed, double grade)
{
    return (force - pt__vehicle_force_(v, speed, 0.0, grade)) / v->m_eq;
}

double pt__vehicle_weight_n(const pt_vehicle *v) { return v->weight; }
double pt__vehicle_mass_kg_(const pt_vehicle *v) { return v->mass; }
double pt__vehicle_equivalent_mass_kg_(const pt_vehicle *v) { return v->m_eq; }
double pt__vehicle_rolling_n(const pt_vehicle *v, double speed, double cos_a) { return pt__vehicle_roll_(v, speed, cos_a); }
double pt__vehicle_rolling_const_n(const pt_vehicle *v) { return v->roll_const; }
double pt__vehicle_aero_n(const pt_vehicle *v, double speed) { return pt__vehicle_aero_(v, speed); }
double pt__vehicle_road_force_n(const pt_vehicle *v, double speed, double accel, double grade)
{
    return pt__vehicle_force_(v, speed, accel, grade);
}
double pt__vehicle_level_road_n(const pt_vehicle *v, double speed) { return pt__vehicle_force_(v, speed, 0.0, 0.0); }
