/* Dry friction clutch with Coulomb friction (powertrain/clutch.h): the
 * engine clutch of paper 001 (TMED: open in EV mode, engaged in HEV mode),
 * eq. 1 second line: eta_c T_ci - T_co = J_c dw_c/dt. */
#include "components/clutch.h"

#include <stdio.h>
#include <stdlib.h>

#include "core/error.h"
#include "core/json.h"
#include "core/units.h"

static void clutch_destroy(void *p) { free(p); }

static pt_status clutch_build(void **out, pt_jobj *o)
{
    pt_clutch *c = calloc(1, sizeof *c);
    if (!c) return pt__error(PT_E_NOMEM, "clutch: out of memory");
    *out = c;
    pt_status s = pt__jtype(o, "clutch");
    if (s == PT_OK) s = pt__jnum(o, "torque_capacity_nm", PT_GT(0.0), &c->capacity);
    if (s == PT_OK) s = pt__jnum_opt(o, "efficiency", PT_IN_OC(0.0, 1.0), 1.0, &c->eta);
    if (s == PT_OK) s = pt__jnum_opt(o, "inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), 0.0, &c->inertia);
    if (s == PT_OK) s = pt__jnum_opt(o, "lock_slip_rad_s", PT_GE(0.0), 0.0, &c->lock_slip);
    return s;
}

const pt_component_kind pt__clutch_kind = {"clutch", clutch_build, clutch_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(clutch, pt__clutch_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(clutch, pt__clutch_kind)

void pt_clutch_free(pt_clutch *clutch) { clutch_destroy(clutch); }

pt_status pt_clutch_to_json(char *buf, size_t cap, size_t *needed, const pt_clutch *c)
{
    if (needed) *needed = 0;
    if (!c) return pt__error(PT_E_INVALID_ARG, "clutch: clutch is NULL");
    cJSON *root = cJSON_CreateObject();
    bool ok = root != NULL;
    ok = ok && pt__jw_str(root, "type", "clutch");
    ok = ok && pt__jw_num(root, "torque_capacity_nm", c->capacity);
    ok = ok && pt__jw_num(root, "efficiency", c->eta);
    ok = ok && pt__jw_num(root, "inertia_kg_m2", c->inertia);
    ok = ok && pt__jw_num(root, "lock_slip_rad_s", c->lock_slip);
    return pt__json_emit(root, ok, buf, cap, needed);
}

void pt__clutch_values_(const pt_clutch *c, double *capacity, double *eta, double *lock_slip)
{
    *capacity = c->capacity;
    *eta = c->eta;
    *lock_slip = c->lock_slip;
}

pt_status pt_clutch_capacity(double *out_capacity_nm, double *out_inertia, const pt_clutch *c)
{
    if (!out_capacity_nm || !c) return pt__error(PT_E_INVALID_ARG, "pt_clutch_capacity: NULL argument");
    *out_capacity_nm = c->capacity;
    if (out_inertia) *out_inertia = c->inertia;
    return PT_OK;
}

pt_status pt_clutch_torque(double *out_t_friction, double *out_t_out, pt_clutch_state *out_state, const pt_clutch *c,
                           pt_clutch_state state, double engagement, double t_in, double w_in, double w_out)
{
    char a[32];
    if (!out_t_friction || !out_t_out || !out_state || !c)
        return pt__error(PT_E_INVALID_ARG, "pt_clutch_torque: NULL argument");
    *out_t_friction = *out_t_out = 0.0;
    *out_state = PT_CLUTCH_OPEN;
    if (state != PT_CLUTCH_OPEN && state != PT_CLUTCH_SLIPPING && state != PT_CLUTCH_LOCKED)
        return pt__error(PT_E_INVALID_ARG, "clutch: state %d is not one of 0 (open), 1 (slipping), 2 (locked)",
                        (int)state);
    if (!(engagement >= 0.0 && engagement <= 1.0))
        return pt__error(PT_E_RANGE, "clutch: engagement = %s is outside [0, 1]", pt__fmt_double(a, engagement));
    if (!isfinite(t_in)) return pt__error(PT_E_RANGE, "clutch: t_in = %s is not finite", pt__fmt_double(a, t_in));
    if (!isfinite(w_in)) return pt__error(PT_E_RANGE, "clutch: w_in = %s is not finite", pt__fmt_double(a, w_in));
    if (!isfinite(w_out)) return pt__error(PT_E_RANGE, "clutch: w_out = %s is not finite", pt__fmt_double(a, w_out));
    *out_state = pt__clutch_eval(c, state, engagement, t_in, w_in, w_out, out_t_friction, out_t_out);
    return PT_OK;
}

pt_status pt_clutch_slip_loss(double *out_power_w, const pt_clutch *c, double t_friction, double slip)
{
    char a[32], b[32];
    if (!out_power_w || !c) return pt__error(PT_E_INVALID_ARG, "pt_clutch_slip_loss: NULL argument");
    *out_power_w = 0.0;
    if (!isfinite(t_friction) || !isfinite(slip))
        return pt__error(PT_E_RANGE, "clutch: t_friction = %s and slip = %s must be finite",
                        pt__fmt_double(a, t_friction), pt__fmt_double(b, slip));
    double p = t_friction * slip; /* friction power dissipated, Coulomb: T has the sign of the slip */
    if (p < 0.0)
        return pt__error(PT_E_RANGE,
                        "clutch: friction torque %s N m acts against the slip %s rad/s (Coulomb friction "
                        "acts in the direction of slip)",
                        pt__fmt_double(a, t_friction), pt__fmt_double(b, slip));
    *out_power_w = p;
    return PT_OK;
}

pt_status pt__clutch_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_clutch *c;
    pt_status s = pt__component_from_item((void **)&c, &pt__clutch_kind, doc, "");
    if (s != PT_OK) return s;
    char a[32], b[32];
    snprintf(line, cap, "clutch: capacity %s N m, efficiency %s", pt__fmt_double(a, c->capacity),
             pt__fmt_double(b, c->eta));
    clutch_destroy(c);
    return PT_OK;
}
