/* Simple planetary gear set as a speed coupler (powertrain/planetary.h):
 * Willis equation, paper 002 eq. 18, w_s = w_c (1 + k) - w_r k; steady-state
 * torques, eq. 19, T_s = T_r / k, T_c = T_r (1 + k) / k. */
#include "components/planetary.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/json.h"
#include "core/units.h"

static const char *const member_names[] = {"sun", "carrier", "ring"};
static const char *const role_names[] = {"engine", "motor", "output"};

static void planetary_destroy(void *p) { free(p); }

static const char *role_of(const pt_planetary *p, int m)
{
    return m == p->engine ? "engine" : (m == p->motor ? "motor" : "output");
}

static pt_status planetary_build(void **out, pt_jobj *o)
{
    pt_planetary *p = calloc(1, sizeof *p);
    if (!p) return pt__error(PT_E_NOMEM, "planetary: out of memory");
    *out = p;
    int roles[3] = {0, 0, 0};
    char path[PT_JSON_PATH_MAX];
    pt_status s = pt__jtype(o, "planetary");
    if (s == PT_OK) s = pt__jnum(o, "ring_to_sun_ratio", PT_IN_OC(1.0, PT_RATIO_MAX), &p->k);
    for (int r = 0; r < 3 && s == PT_OK; ++r) {
        s = pt__jenum(o, role_names[r], member_names, 3, &roles[r]);
        for (int q = 0; q < r && s == PT_OK; ++q)
            if (roles[q] == roles[r])
                s = pt__error(PT_E_RANGE, "%s: expected a member other than \"%s\" (it carries the %s), got \"%s\"",
                             pt__json_path(path, o->path, role_names[r]), member_names[roles[q]], role_names[q],
                             member_names[roles[r]]);
    }
    if (s == PT_OK) s = pt__jnum_opt(o, "efficiency", PT_IN_OC(0.0, 1.0), 1.0, &p->eta);
    if (s != PT_OK) return s;
    p->engine = roles[0];
    p->motor = roles[1];
    p->output = roles[2];
    pt_jobj lim;
    bool present;
    s = pt__jobj_child(&lim, o, "speed_limit_rad_s", false, &present);
    for (int m = 0; m < 3 && s == PT_OK; ++m)
        s = present ? pt__jnum_opt(&lim, member_names[m], PT_GT(0.0), HUGE_VAL, &p->limit[m]) : PT_OK;
    if (s == PT_OK && present) s = pt__jobj_finish(&lim);
    if (s != PT_OK) return s;
    if (!present) p->limit[0] = p->limit[1] = p->limit[2] = HUGE_VAL;
    /* Willis coefficients: c_s w_s + c_c w_c + c_r w_r = 0 (eq. 18) */
    p->c[0] = 1.0;
    p->c[1] = -(1.0 + p->k);
    p->c[2] = p->k;
    double ce = p->c[p->engine], cm = p->c[p->motor], co = p->c[p->output];
    p->we_m = -cm / ce;
    p->we_o = -co / ce;
    /* external torques proportional to c; tau_out = -t_out (eq. 19) */
    p->te = -ce / co;
    p->tm = -cm / co;
    return PT_OK;
}

const pt_component_kind pt__planetary_kind = {"planetary", planetary_build, planetary_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(planetary, pt__planetary_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(planetary, pt__planetary_kind)

void pt_planetary_free(pt_planetary *planetary) { planetary_destroy(planetary); }

pt_status pt_planetary_to_json(char *buf, size_t cap, size_t *needed, const pt_planetary *p)
{
    if (needed) *needed = 0;
    if (!p) return pt__error(PT_E_INVALID_ARG, "planetary: planetary is NULL");
    cJSON *root = cJSON_CreateObject();
    bool ok = root != NULL;
    ok = ok && pt__jw_str(root, "type", "planetary");
    ok = ok && pt__jw_num(root, "ring_to_sun_ratio", p->k);
    ok = ok && pt__jw_str(root, "engine", member_names[p->engine]);
    ok = ok && pt__jw_str(root, "motor", member_names[p->motor]);
    ok = ok && pt__jw_str(root, "output", member_names[p->output]);
    ok = ok && pt__jw_num(root, "efficiency", p->eta);
    if (ok && (isfinite(p->limit[0]) || isfinite(p->limit[1]) || isfinite(p->limit[2]))) {
        cJSON *lim = cJSON_AddObjectToObject(root, "speed_limit_rad_s");
        ok = lim != NULL;
        for (int m = 0; m < 3 && ok; ++m)
            if (isfinite(p->limit[m])) ok = pt__jw_num(lim, member_names[m], p->limit[m]);
    }
    return pt__json_emit(root, ok, buf, cap, needed);
}

pt_status pt_planetary_roles(pt_pg_member *out_engine, pt_pg_member *out_motor, pt_pg_member *out_output,
                             const pt_planetary *p)
{
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_planetary_roles: planetary is NULL");
    if (out_engine) *out_engine = (pt_pg_member)p->engine;
    if (out_motor) *out_motor = (pt_pg_member)p->motor;
    if (out_output) *out_output = (pt_pg_member)p->output;
    return PT_OK;
}

static bool member_ok(pt_pg_member m) { return m == PT_PG_SUN || m == PT_PG_CARRIER || m == PT_PG_RING; }

static pt_status bad_member(pt_pg_member m)
{
    return pt__error(PT_E_INVALID_ARG, "planetary: member %d is not one of 0 (sun), 1 (carrier), 2 (ring)", (int)m);
}

static pt_status not_finite(const char *what, double x)
{
    char a[32];
    return pt__error(PT_E_RANGE, "planetary: %s = %s is not finite", what, pt__fmt_double(a, x));
}

pt_status pt_planetary_speed(double *out_w, const pt_planetary *p, pt_pg_member unknown, double w_sun,
                             double w_carrier, double w_ring)
{
    if (!out_w || !p) return pt__error(PT_E_INVALID_ARG, "pt_planetary_speed: NULL argument");
    *out_w = 0.0;
    if (!member_ok(unknown)) return bad_member(unknown);
    const double w[3] = {w_sun, w_carrier, w_ring};
    static const char *const names[3] = {"w_sun", "w_carrier", "w_ring"};
    for (int m = 0; m < 3; ++m)
        if (m != (int)unknown && !isfinite(w[m])) return not_finite(names[m], w[m]);
    *out_w = pt__pg_speed(p, (int)unknown, w_sun, w_carrier, w_ring);
    return PT_OK;
}

pt_status pt_planetary_torques(double *out_t_sun, double *out_t_carrier, double *out_t_ring, const pt_planetary *p,
                               pt_pg_member known, double torque)
{
    if (!out_t_sun || !out_t_carrier || !out_t_ring || !p)
        return pt__error(PT_E_INVALID_ARG, "pt_planetary_torques: NULL argument");
    *out_t_sun = *out_t_carrier = *out_t_ring = 0.0;
    if (!member_ok(known)) return bad_member(known);
    if (!isfinite(torque)) return not_finite("torque", torque);
    /* eq. 19 as external torques: tau = lambda * (1, -(1+k), k) */
    double k = p->k;
    switch (known) {
    case PT_PG_SUN:
        *out_t_sun = torque;
        *out_t_ring = torque * k;
        *out_t_carrier = -torque * (1.0 + k);
        break;
    case PT_PG_RING:
        *out_t_ring = torque;
        *out_t_sun = torque / k;                  /* T_s = T_r / k */
        *out_t_carrier = -torque * (1.0 + k) / k; /* T_c = T_r (1 + k) / k */
        break;
    default:
        *out_t_carrier = torque;
        *out_t_sun = -torque / (1.0 + k);
        *out_t_ring = -torque * k / (1.0 + k);
        break;
    }
    return PT_OK;
}

/* The first member over its limit as PT_E_RANGE, or PT_OK. `where` prefixes
 * the message ("" or "point 3: "). */
static pt_status limits(const pt_planetary *p, const double w[3], const char *where)
{
    char a[32], b[32];
    static const char *const names[3] = {"w_sun", "w_carrier", "w_ring"};
    for (int m = 0; m < 3; ++m)
        if (!isfinite(w[m])) return not_finite(names[m], w[m]);
    for (int m = 0; m < 3; ++m)
        if (!(fabs(w[m]) <= p->limit[m]))
            return pt__error(PT_E_RANGE, "planetary: %s%s (%s) speed %s rad/s exceeds its limit of %s rad/s", where,
                            member_names[m], role_of(p, m), pt__fmt_double(a, w[m]), pt__fmt_double(b, p->limit[m]));
    return PT_OK;
}

pt_status pt_planetary_check_speeds(const pt_planetary *p, double w_sun, double w_carrier, double w_ring)
{
    if (!p) return pt__error(PT_E_INVALID_ARG, "pt_planetary_check_speeds: planetary is NULL");
    const double w[3] = {w_sun, w_carrier, w_ring};
    return limits(p, w, "");
}

pt_status pt_planetary_engine_point(double *out_w_engine, double *out_t_engine, double *out_t_motor,
                                    const pt_planetary *p, double w_out, double t_out, double w_motor)
{
    if (!out_w_engine || !out_t_engine || !out_t_motor || !p)
        return pt__error(PT_E_INVALID_ARG, "pt_planetary_engine_point: NULL argument");
    *out_w_engine = *out_t_engine = *out_t_motor = 0.0;
    if (!isfinite(w_out)) return not_finite("w_out", w_out);
    if (!isfinite(t_out)) return not_finite("t_out", t_out);
    if (!isfinite(w_motor)) return not_finite("w_motor", w_motor);
    pt__pg_engine_point(p, w_out, t_out, w_motor, out_w_engine, out_t_engine, out_t_motor);
    double w[3];
    w[p->engine] = *out_w_engine;
    w[p->motor] = w_motor;
    w[p->output] = w_out;
    return limits(p, w, "");
}

pt_status pt_planetary_engine_points(double *out_w_engine, double *out_t_engine, double *out_t_motor,
                                     int32_t *out_feasible, const pt_planetary *p, double w_out, double t_out,
                                     const double *w_motor, size_t n)
{
    if (!p || (n > 0 && (!out_w_engine || !out_t_engine || !out_t_motor || !w_motor)))
        return pt__error(PT_E_INVALID_ARG, "pt_planetary_engine_points: NULL argument");
    if (!isfinite(w_out) || !isfinite(t_out)) {
        for (size_t i = 0; i < n; ++i) {
            out_w_engine[i] = out_t_engine[i] = out_t_motor[i] = 0.0;
            if (out_feasible) out_feasible[i] = 0;
        }
        return isfinite(w_out) ? not_finite("t_out", t_out) : not_finite("w_out", w_out);
    }
    size_t bad = n;
    for (size_t i = 0; i < n; ++i) {
        double wm = w_motor[i];
        bool ok = isfinite(wm);
        if (ok) {
            pt__pg_engine_point(p, w_out, t_out, wm, &out_w_engine[i], &out_t_engine[i], &out_t_motor[i]);
            ok = pt__pg_within(p, out_w_engine[i], wm, w_out);
        } else {
            out_w_engine[i] = out_t_engine[i] = out_t_motor[i] = 0.0;
        }
        if (out_feasible) out_feasible[i] = ok ? 1 : 0;
        if (!ok && bad == n) bad = i;
    }
    if (bad == n) return PT_OK;
    char where[48];
    snprintf(where, sizeof where, "point %zu: ", bad);
    if (!isfinite(w_motor[bad])) {
        char a[32];
        return pt__error(PT_E_RANGE, "planetary: %sw_motor = %s is not finite", where, pt__fmt_double(a, w_motor[bad]));
    }
    double w[3];
    w[p->engine] = out_w_engine[bad];
    w[p->motor] = w_motor[bad];
    w[p->output] = w_out;
    return limits(p, w, where);
}

pt_status pt__planetary_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_planetary *p;
    pt_status s = pt__component_from_item((void **)&p, &pt__planetary_kind, doc, "");
    if (s != PT_OK) return s;
    char a[32], b[32];
    snprintf(line, cap, "planetary: k = %s, engine on %s, motor on %s, output on %s, efficiency %s",
             pt__fmt_double(a, p->k), member_names[p->engine], member_names[p->motor], member_names[p->output],
             pt__fmt_double(b, p->eta));
    planetary_destroy(p);
    return PT_OK;
}
