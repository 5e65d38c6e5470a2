/* The tracked vehicle: forces on the outer and inner tracks with turning,
 * paper 002 eq. 2-3, and its terrain table. docs/models.md explains the
 * corrections to eq. 2 as printed. */
#include "components/vehicle_tracked.h"

#include <stdio.h>
#include <string.h>

#include "core/error.h"

static pt_status read_terrain(pt_terrain *t, const cJSON *item, const char *path, double f_default)
{
    pt_jobj o;
    char kpath[PT_JSON_PATH_MAX];
    const char *name;
    pt_status s = pt__jobj_open(&o, item, path);
    if (s == PT_OK) s = pt__jstr(&o, "name", &name);
    if (s != PT_OK) return s;
    size_t len = strlen(name);
    if (len == 0 || len >= PT_VEHICLE_NAME_MAX)
        return pt__error(PT_E_RANGE, "%s: expected a name of 1 to %d characters, got %zu characters",
                        pt__json_path(kpath, o.path, "name"), PT_VEHICLE_NAME_MAX - 1, len);
    memcpy(t->name, name, len + 1);
    t->f_r_given = pt__jobj_peek(&o, "rolling_resistance_coefficient") != NULL;
    s = pt__jnum_opt(&o, "rolling_resistance_coefficient", PT_IN(0.0, 1.0), f_default, &t->f_r);
    if (s == PT_OK) s = pt__jnum_opt(&o, "compaction_resistance_n", PT_GE(0.0), 0.0, &t->r_c);
    if (s == PT_OK) s = pt__jnum_opt(&o, "bulldozing_resistance_n", PT_GE(0.0), 0.0, &t->r_b);
    if (s == PT_OK) s = pt__jnum(&o, "lateral_resistance_max", PT_IN_OC(0.0, 2.0), &t->mu_max);
    if (s == PT_OK) s = pt__jobj_finish(&o);
    return s;
}

static pt_status read_terrains(pt_vehicle *v, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX], ipath[PT_JSON_PATH_MAX];
    const cJSON *arr = pt__jobj_take(o, "terrains");
    pt__json_path(path, o->path, "terrains");
    if (!arr)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected an array of 1 to %d terrain objects)",
                        path, PT_VEHICLE_MAX_TERRAINS);
    int n = cJSON_IsArray(arr) ? cJSON_GetArraySize(arr) : -1;
    if (n < 1 || n > PT_VEHICLE_MAX_TERRAINS) {
        if (n < 0)
            return pt__error(PT_E_SCHEMA, "%s: expected an array of 1 to %d terrain objects, got %s", path,
                            PT_VEHICLE_MAX_TERRAINS, pt__json_kind(arr));
        return pt__error(PT_E_RANGE, "%s: expected an array of 1 to %d terrain objects, got %d", path,
                        PT_VEHICLE_MAX_TERRAINS, n);
    }
    int i = 0;
    for (const cJSON *e = arr->child; e; e = e->next, ++i) {
        pt__json_path_index(ipath, path, (size_t)i);
        pt_status s = read_terrain(&v->terrain[i], e, ipath, v->f0);
        if (s != PT_OK) return s;
        for (int j = 0; j < i; ++j)
            if (strcmp(v->terrain[j].name, v->terrain[i].name) == 0) {
                char npath[PT_JSON_PATH_MAX];
                return pt__error(PT_E_SCHEMA, "%s: duplicate terrain name \"%s\" (also terrain %d)",
                                pt__json_path(npath, ipath, "name"), v->terrain[i].name, j);
            }
        v->nterrain = i + 1;
    }
    return PT_OK;
}

pt_status pt__vehicle_read_tracked(pt_vehicle *v, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX];
    if (pt__jobj_peek(o, "coast_down"))
        return pt__error(PT_E_SCHEMA,
                        "%s: not available for a tracked body (give drag_coefficient, frontal_area_m2, "
                        "rolling_resistance_coefficient and terrains)",
                        pt__json_path(path, o->path, "coast_down"));
    pt_status s = pt__jnum(o, "drag_coefficient", PT_IN(0.0, 3.0), &v->cd);
    if (s == PT_OK) s = pt__jnum(o, "frontal_area_m2", PT_IN_OC(0.0, 50.0), &v->area);
    if (s == PT_OK) s = pt__jnum_opt(o, "air_density_kg_m3", PT_IN_OC(0.0, 2.0), 1.2041, &v->rho);
    if (s == PT_OK) s = pt__jnum(o, "rolling_resistance_coefficient", PT_IN(0.0, 1.0), &v->f0);
    if (s == PT_OK) s = pt__jnum(o, "tread_m", PT_IN_OC(0.0, 10.0), &v->tread);
    if (s == PT_OK) s = pt__jnum(o, "track_contact_length_m", PT_IN_OC(0.0, 20.0), &v->track_length);
    if (s == PT_OK) s = pt__jnum(o, "cg_height_m", PT_IN(0.0, 10.0), &v->cg_height);
    if (s == PT_OK) s = pt__jnum_opt(o, "turning_centre_offset_m", PT_IN(0.0, 10.0), 0.0, &v->s_o);
    if (s == PT_OK) s = read_terrains(v, o);
    if (s != PT_OK) return s;
    v->axle = PT_AXLE_ALL;
    v->axle_share = 1.0;
    /* terrain 0's values for the straight-running queries */
    v->roll_a = v->weight * v->terrain[0].f_r;
    v->roll_b = v->roll_c = 0.0;
    v->roll_const = pt__vehicle_terrain_const(v, &v->terrain[0]);
    v->aero_k = 0.5 * v->rho * v->cd * v->area; /* both tracks: 2 x Cd rho A V^2 / 4 */
    return PT_OK;
}

bool pt__vehicle_write_tracked(cJSON *r, const pt_vehicle *v)
{
    bool ok = pt__jw_num(r, "tread_m", v->tread);
    ok = ok && pt__jw_num(r, "track_contact_length_m", v->track_length);
    ok = ok && pt__jw_num(r, "cg_height_m", v->cg_height);
    ok = ok && pt__jw_num(r, "turning_centre_offset_m", v->s_o);
    cJSON *arr = ok ? cJSON_CreateArray() : NULL;
    ok = ok && arr && cJSON_AddItemToObject(r, "terrains", arr);
    if (!ok) {
        cJSON_Delete(arr);
        return false;
    }
    for (int i = 0; i < v->nterrain && ok; ++i) {
        const pt_terrain *t = &v->terrain[i];
        cJSON *o = cJSON_CreateObject();
        ok = o && cJSON_AddItemToArray(arr, o);
        if (!ok) {
            cJSON_Delete(o);
            break;
        }
        ok = pt__jw_str(o, "name", t->name);
        if (t->f_r_given) ok = ok && pt__jw_num(o, "rolling_resistance_coefficient", t->f_r);
        ok = ok && pt__jw_num(o, "compaction_resistance_n", t->r_c);
        ok = ok && pt__jw_num(o, "bulldozing_resistance_n", t->r_b);
        ok = ok && pt__jw_num(o, "lateral_resistance_max", t->mu_max);
    }
    return ok;
}

/* Paper 002 eq. 2 (per track, G = m g, N = G cos(alpha), a_y = V^2/R):
 *   F_o,i = f_r [N/2 +- (h/B) G a_y/g] + R_c + R_b +- G a_y s_o/(2 g R)
 *           + Cd rho A V^2/4 + G sin(alpha)/2 + m_eq a/2
 *           +- mu N l/(4B) [1 - (a_y/(g mu))^2]
 * with mu = mu_max / (0.925 + 0.075 (R/B + 1/2)) (eq. 3). Corrections to the
 * printed eq. 2: the inertial term is printed delta G a/2 (N m/s^2); it is
 * delta m a/2 = delta G a/(2g). The grade terms (N instead of G, G sin/2)
 * extend the flat-terrain equation; grade 0 gives eq. 2. The bracket
 * [1 - (2 s/l)^2] of the lateral-resistance moment (Wong, Theory of Ground
 * Vehicles, ch. 7: turning-centre shift s = l a_y/(2 g mu)) is clamped at 0:
 * beyond that the shift reaches the track end and the moment vanishes. */
pt_status pt__vehicle_track_(double *outer, double *inner, double *power, const pt_vehicle *v, double speed,
                            double accel, double grade, double radius, const pt_terrain *t, const char **why)
{
    double s, c;
    pt__vehicle_trig(grade, &s, &c);
    double n = v->weight * c;
    double common = t->r_c + t->r_b + 0.5 * v->aero_k * speed * speed + 0.5 * v->weight * s + 0.5 * v->m_eq * accel;
    *why = NULL;
    if (radius == 0.0 || isinf(radius)) { /* straight running, R -> infinity */
        *outer = *inner = 0.5 * t->f_r * n + common;
        *power = (*outer + *inner) * speed;
        return PT_OK;
    }
    double r = fabs(radius), b = v->tread;
    double ay_g = speed * speed / (r * v->g);      /* V^2/(g R) */
    double transfer = v->cg_height / b * v->weight * ay_g; /* lateral load transfer, N */
    pt_status st = PT_OK;
    if (transfer > 0.5 * n) { /* inner track unloaded: rollover */
        transfer = 0.5 * n;
        *why = "rollover";
        st = PT_E_INFEASIBLE;
    }
    double offset = v->weight * ay_g * v->s_o / (2.0 * r); /* G V^2 s_o / (2 g R^2) */
    double mu = t->mu_max / (0.925 + 0.075 * (r / b + 0.5)); /* eq. 3 */
    double ratio = ay_g / mu, bracket = 1.0 - ratio * ratio;
    if (bracket < 0.0) bracket = 0.0;
    double moment = mu * n * v->track_length / (4.0 * b) * bracket; /* M_r / B */
    if (ay_g > t->mu_max) { /* lateral force above the terrain's lateral adhesion: skid */
        *why = "skid";
        st = PT_E_INFEASIBLE;
    }
    *outer = t->f_r * (0.5 * n + transfer) + common + offset + moment;
    *inner = t->f_r * (0.5 * n - transfer) + common - offset - moment;
    *power = pt__vehicle_track_drive_force_(v, *outer, *inner, radius) * speed;
    return st;
}

/* P = F_o V_o + F_i V_i with the track speeds V_o,i = V (1 +- B/(2R)), no
 * slip (paper 002 eq. 2-3): P/V = (F_o + F_i) + (F_o - F_i) B/(2R). */
double pt__vehicle_track_drive_force_(const pt_vehicle *v, double outer, double inner, double radius)
{
    if (radius == 0.0 || isinf(radius)) return outer + inner;
    return outer + inner + (outer - inner) * (0.5 * v->tread / fabs(radius));
}

static pt_status check_track(const pt_vehicle *v, const char *idx, double speed, double accel, double grade,
                             double radius, int32_t terrain)
{
    char a[32], b[32];
    pt_status s = pt__vehicle_check_point(idx, speed, accel, grade);
    if (s != PT_OK) return s;
    if (isnan(radius) || (radius != 0.0 && !isinf(radius) && fabs(radius) < 0.5 * v->tread))
        return pt__error(PT_E_RANGE,
                        "vehicle: radius%s = %s m (expected 0 or +-inf for straight running, or |R| >= B/2 = %s m)",
                        idx, pt__fmt_double(a, radius), pt__fmt_double(b, 0.5 * v->tread));
    if (terrain < 0 || terrain >= v->nterrain)
        return pt__error(PT_E_INVALID_ARG, "vehicle: terrain%s = %d (expected a terrain id from 0 to %d)", idx,
                        (int)terrain, (int)v->nterrain - 1);
    return PT_OK;
}

static pt_status infeasible(const pt_vehicle *v, const char *idx, double speed, double radius, int32_t terrain,
                            const char *why)
{
    char a[32], b[32];
    double ay = speed * speed / fabs(radius);
    if (strcmp(why, "skid") == 0)
        return pt__error(PT_E_INFEASIBLE,
                        "vehicle: point%s: lateral acceleration v^2/R = %s m/s^2 exceeds mu_max g = %s m/s^2 on "
                        "terrain \"%s\": the vehicle skids",
                        idx, pt__fmt_double(a, ay), pt__fmt_double(b, v->terrain[terrain].mu_max * v->g),
                        v->terrain[terrain].name);
    return pt__error(PT_E_INFEASIBLE,
                    "vehicle: point%s: lateral acceleration v^2/R = %s m/s^2 would unload the inner track "
                    "(limit g B cos(alpha)/(2h) = %s m/s^2): the vehicle rolls over",
                    idx, pt__fmt_double(a, ay), pt__fmt_double(b, v->g * v->tread / (2.0 * v->cg_height)));
}

pt_status pt_vehicle_track_forces(double *outer, double *inner, double *sum, double *power, const pt_vehicle *v,
                                  double speed, double accel, double grade, double radius, int32_t terrain)
{
    double fo = 0.0, fi = 0.0, p = 0.0;
    const char *why = NULL;
    pt_status s;
    if (!v)
        s = pt__error(PT_E_INVALID_ARG, "vehicle: vehicle is NULL");
    else if (v->body != PT_VEHICLE_TRACKED)
        s = pt__error(PT_E_UNSUPPORTED, "vehicle: track forces need \"body\": \"tracked\"");
    else
        s = check_track(v, "", speed, accel, grade, radius, terrain);
    if (s == PT_OK) {
        s = pt__vehicle_track_(&fo, &fi, &p, v, speed, accel, grade, radius, &v->terrain[terrain], &why);
        if (s != PT_OK) s = infeasible(v, "", speed, radius, terrain, why);
    }
    if (outer) *outer = fo;
    if (inner) *inner = fi;
    if (sum) *sum = fo + fi;
    if (power) *power = p;
    return s;
}

pt_status pt_vehicle_track_forces_array(double *outer, double *inner, double *sum, double *power,
                                        const pt_vehicle *v, const double *speed, const double *accel,
                                        const double *grade, const double *radius, const int32_t *terrain,
                                        size_t n)
{
    if (!v || (n && !speed)) return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", v ? "speed" : "vehicle");
    if (v->body != PT_VEHICLE_TRACKED)
        return pt__error(PT_E_UNSUPPORTED, "vehicle: track forces need \"body\": \"tracked\"");
    pt_status first = PT_OK;
    char idx[32];
    for (size_t k = 0; k < n; ++k) {
        double a = accel ? accel[k] : 0.0, g = grade ? grade[k] : v->grade, r = radius ? radius[k] : 0.0;
        int32_t t = terrain ? terrain[k] : 0;
        double fo = 0.0, fi = 0.0, p = 0.0;
        const char *why = NULL;
        pt_status s = PT_OK;
        bool ok_point = speed[k] >= 0.0 && speed[k] < HUGE_VAL && isfinite(a) && isfinite(g) && !isnan(r) &&
                        (r == 0.0 || isinf(r) || fabs(r) >= 0.5 * v->tread) && t >= 0 && t < v->nterrain;
        if (ok_point) {
            s = pt__vehicle_track_(&fo, &fi, &p, v, speed[k], a, g, r, &v->terrain[t], &why);
        }
        if (first == PT_OK && (!ok_point || s != PT_OK)) {
            snprintf(idx, sizeof idx, "[%zu]", k);
            first = ok_point ? infeasible(v, idx, speed[k], r, t, why) : check_track(v, idx, speed[k], a, g, r, t);
        }
        if (outer) outer[k] = fo;
        if (inner) inner[k] = fi;
        if (sum) sum[k] = fo + fi;
        if (power) power[k] = p;
    }
    return first;
}

pt_status pt_vehicle_terrain_id(int32_t *out, const pt_vehicle *v, const char *name)
{
    if (!out || !v || !name)
        return pt__error(PT_E_INVALID_ARG, "vehicle: %s is NULL", !out ? "out" : !v ? "vehicle" : "name");
    *out = -1;
    if (v->body != PT_VEHICLE_TRACKED)
        return pt__error(PT_E_UNSUPPORTED, "vehicle: terrains need \"body\": \"tracked\"");
    char list[600];
    size_t used = 0;
    list[0] = '\0';
    for (int32_t i = 0; i < v->nterrain; ++i) {
        if (strcmp(v->terrain[i].name, name) == 0) {
            *out = i;
            return PT_OK;
        }
        if (used < sizeof list - 40)
            used += (size_t)snprintf(list + used, sizeof list - used, "%s\"%s\"", i ? ", " : "", v->terrain[i].name);
    }
    return pt__error(PT_E_NOT_FOUND, "vehicle: no terrain named \"%.40s\" (available: %s)", name, list);
}
