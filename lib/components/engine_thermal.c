/* The engine's thermal state and the fuel of a cold engine
 * (engine_thermal.h; docs/models.md "Engine thermal state").
 *
 * Lumped capacity (one node for block, coolant and oil), heat balance
 *   C dT/dt = f_c P_fuel + P_motored - UA (T - T_amb) - Q_radiator,
 * with an ideal thermostat: Q_radiator = 0 below the opening temperature
 * T_open, and whatever holds T = T_open once reached. Between two samples
 * the heat input is constant and the equation is solved exactly:
 *   T(t + dt) = T_eq + (T - T_eq) exp(-dt UA / C),  T_eq = T_amb + q / UA.
 *
 * Cold friction (Shayler, Christian & Ma, SAE 931153, and Shayler, Leong &
 * Murphy, SAE 2005-01-1654: rubbing friction scales with the oil's
 * viscosity ratio to a power n, n = 0.24 in their warm-up model):
 *   FMEP(T) = FMEP(T_open) (nu(T) / nu(T_open))^n  for T < T_open,
 * nu(T) from the ASTM D341 (Walther) line through the oil's kinematic
 * viscosity at 40 and 100 C: log10 log10(nu + 0.7) = A - B log10(T in K).
 * The warm friction is the engine's own motoring (drag) torque at the
 * speed (its closed-throttle pumping counted with it: an upper bound), and
 * the added friction torque dT = |T_drag(w)| (phi - 1) is an added load:
 * the fuel is the engine's at (w, Te + dT). Defaults per litre of
 * displacement, held for every engine (json.md "control"):
 *   C  = 40 kJ/K per litre: metal ~50 kg/L at a mean 0.6 kJ/(kg K)
 *        (aluminium 0.90, cast iron 0.46), coolant in the engine ~1.5 L/L
 *        at 3.5 kJ/(L K), oil ~2.2 L/L at 1.7 kJ/(L K);
 *   UA = 9 W/K per litre: a cooling time constant C/UA of 74 min at rest
 *        (an estimate: about 8 K lost in EPA's 10-minute soak from 90 C at
 *        25 C ambient, cold after an overnight soak);
 *   f_c = 0.30: Heywood, Internal Combustion Engine Fundamentals (1988)
 *        ch. 12: the heat to the coolant is 16-35 % of the fuel energy,
 *        the upper part at the light loads of city driving;
 *   T_open = 90 C; oil SAE 0W-20, 44 and 8.6 mm^2/s at 40 and 100 C
 *        (typical data-sheet values; SAE J300 grade 20: 6.9-9.3 at 100 C);
 *   n = 0.24.
 * Not modelled: mixture enrichment and spark retard for catalyst light-off,
 * a separate oil temperature lagging the coolant. */
#include "components/engine_thermal.h"

#include <math.h>
#include <string.h>

#include "components/engine.h"
#include "core/error.h"
#include "core/warning.h"

#define C_PER_L 40e3   /* J/K per litre of displacement */
#define UA_PER_L 9.0   /* W/K per litre */
#define KW_PER_L 50e3  /* W per litre when a map engine gives no displacement */

void pt__engine_thermal_defaults(pt_engine_thermal *t)
{
    memset(t, 0, sizeof *t);
    t->coolant_share = 0.30;
    t->thermostat_c = 90.0;
    t->friction_exponent = 0.24;
    t->oil_kv40_mm2_s = 44.0;
    t->oil_kv100_mm2_s = 8.6;
}

static double litres(const pt_engine *e);

/* Values valid but physically unlikely for engine e (json.md "Plausibility
 * warnings"): a warning each, naming the key. */
static void warn_implausible(const pt_engine_thermal *t, const pt_jobj *c, const pt_engine *e)
{
    char path[PT_JSON_PATH_MAX];
    double l = litres(e);
    double c_per_l = t->heat_capacity_j_k / l, tau = 0.0;
    if (t->heat_capacity_j_k > 0.0 && (c_per_l < 10e3 || c_per_l > 200e3))
        pt__warn(pt__json_path(path, c->path, "heat_capacity_j_k"),
                "%.4g J/K for a %.3g L engine is %.3g kJ/K per litre (typical 25-60): kJ/K given as J/K?",
                t->heat_capacity_j_k, l, c_per_l / 1e3);
    if (t->ambient_ua_w_k > 0.0) {
        double cap = t->heat_capacity_j_k > 0.0 ? t->heat_capacity_j_k : C_PER_L * l;
        tau = cap / t->ambient_ua_w_k;
        if (tau < 600.0 || tau > 1e5)
            pt__warn(pt__json_path(path, c->path, "ambient_ua_w_k"),
                    "%.4g W/K gives a cooling time constant of %.3g h (an engine at rest: about 1 h)",
                    t->ambient_ua_w_k, tau / 3600.0);
    }
    if (t->coolant_share < 0.10 || t->coolant_share > 0.50)
        pt__warn(pt__json_path(path, c->path, "coolant_heat_share"),
                "%.3g of the fuel power heats the engine (Heywood: 0.16-0.35)", t->coolant_share);
    if (t->thermostat_c < 70.0)
        pt__warn(pt__json_path(path, c->path, "thermostat_c"),
                "%.3g C opens below the 75-105 C of production thermostats", t->thermostat_c);
    if (t->oil_kv40_mm2_s < 10.0 || t->oil_kv40_mm2_s > 500.0)
        pt__warn(pt__json_path(path, c->path, "oil_kv40_mm2_s"),
                "%.4g mm^2/s at 40 C (engine oils: 20-150 mm^2/s, i.e. cSt)", t->oil_kv40_mm2_s);
}

pt_status pt__engine_thermal_read(pt_engine_thermal *t, pt_jobj *o, const pt_engine *e)
{
    pt__engine_thermal_defaults(t);
    pt_jobj c;
    bool present = false;
    pt_status s = pt__jobj_child(&c, o, "engine_thermal", false, &present);
    if (s != PT_OK || !present) return s;
    t->given = true;
    s = pt__jnum_opt(&c, "heat_capacity_j_k", PT_IN_OC(0, 1e8), 0.0, &t->heat_capacity_j_k);
    if (s == PT_OK) s = pt__jnum_opt(&c, "ambient_ua_w_k", PT_IN_OC(0, 1e6), 0.0, &t->ambient_ua_w_k);
    if (s == PT_OK) s = pt__jnum_opt(&c, "coolant_heat_share", PT_IN_OO(0, 1), 0.30, &t->coolant_share);
    if (s == PT_OK) s = pt__jnum_opt(&c, "thermostat_c", PT_IN(40, 130), 90.0, &t->thermostat_c);
    if (s == PT_OK) s = pt__jnum_opt(&c, "friction_exponent", PT_IN(0, 2), 0.24, &t->friction_exponent);
    if (s == PT_OK) s = pt__jnum_opt(&c, "oil_kv40_mm2_s", PT_IN_OC(0, 1e5), 44.0, &t->oil_kv40_mm2_s);
    if (s == PT_OK) s = pt__jnum_opt(&c, "oil_kv100_mm2_s", PT_IN_OC(0, 1e5), 8.6, &t->oil_kv100_mm2_s);
    if (s == PT_OK && !(t->oil_kv100_mm2_s < t->oil_kv40_mm2_s)) {
        char a[32], b[32];
        return pt__error(PT_E_RANGE, "%s/oil_kv100_mm2_s: expected a number < oil_kv40_mm2_s (%s; oil thins as it "
                                    "warms), got %s", c.path, pt__fmt_double(a, t->oil_kv40_mm2_s),
                        pt__fmt_double(b, t->oil_kv100_mm2_s));
    }
    if (s == PT_OK) s = pt__jobj_finish(&c);
    if (s == PT_OK) warn_implausible(t, &c, e);
    return s;
}

static double litres(const pt_engine *e)
{
    double vd = pt__engine_displacement_m3_(e) * 1000.0;
    return vd > 0.0 ? vd : e->rated_power_w / KW_PER_L;
}

static double heat_capacity(const pt_engine_thermal *t, const pt_engine *e)
{
    return t->heat_capacity_j_k > 0.0 ? t->heat_capacity_j_k : C_PER_L * litres(e);
}

static double ambient_ua(const pt_engine_thermal *t, const pt_engine *e)
{
    return t->ambient_ua_w_k > 0.0 ? t->ambient_ua_w_k : UA_PER_L * litres(e);
}

bool pt__engine_thermal_write(cJSON *obj, const pt_engine_thermal *t, const pt_engine *e)
{
    return pt__jw_num(obj, "heat_capacity_j_k", heat_capacity(t, e)) &&
           pt__jw_num(obj, "ambient_ua_w_k", ambient_ua(t, e)) &&
           pt__jw_num(obj, "coolant_heat_share", t->coolant_share) && pt__jw_num(obj, "thermostat_c", t->thermostat_c) &&
           pt__jw_num(obj, "friction_exponent", t->friction_exponent) &&
           pt__jw_num(obj, "oil_kv40_mm2_s", t->oil_kv40_mm2_s) &&
           pt__jw_num(obj, "oil_kv100_mm2_s", t->oil_kv100_mm2_s);
}

/* Kinematic viscosity (mm^2/s) at t_c, ASTM D341. */
static double viscosity(const pt_thermal_model *m, double t_c)
{
    return pow(10.0, pow(10.0, m->walther_a - m->walther_b * log10(t_c + 273.15))) - 0.7;
}

void pt__thermal_prepare(pt_thermal_model *m, const pt_engine_thermal *t, const pt_engine *e)
{
    m->c_j_k = heat_capacity(t, e);
    m->ua_w_k = ambient_ua(t, e);
    m->share = t->coolant_share;
    m->t_open_c = t->thermostat_c;
    m->n = t->friction_exponent;
    m->lhv_j_g = e->lhv_j_g;
    /* the Walther line through (313.15 K, kv40) and (373.15 K, kv100) */
    double y40 = log10(log10(t->oil_kv40_mm2_s + 0.7)), y100 = log10(log10(t->oil_kv100_mm2_s + 0.7));
    double x40 = log10(313.15), x100 = log10(373.15);
    m->walther_b = (y40 - y100) / (x100 - x40);
    m->walther_a = y40 + m->walther_b * x40;
    m->nu_hot = viscosity(m, m->t_open_c);
}

double pt__thermal_friction_factor(const pt_thermal_model *m, double t_c)
{
    if (!(t_c < m->t_open_c)) return 1.0;
    return pow(viscosity(m, t_c) / m->nu_hot, m->n);
}

double pt__thermal_extra_fuel(const pt_thermal_model *m, const pt_engine *e, double t_c, double w, double te,
                             double fuel_g_s)
{
    if (!(fuel_g_s > 0.0) || !(t_c < m->t_open_c)) return 0.0;
    double dt = -pt__engine_drag_at(e, w) * (pt__thermal_friction_factor(m, t_c) - 1.0);
    double extra = pt__engine_fuel_raw(e, w, te + dt) - pt__engine_fuel_raw(e, w, te);
    return extra > 0.0 ? extra : 0.0;
}

double pt__thermal_heat_in(const pt_thermal_model *m, bool on, double w, double te, double fuel_g_s)
{
    if (!on) return 0.0;
    double motored = te * w < 0.0 ? -te * w : 0.0;
    return m->share * fuel_g_s * m->lhv_j_g + motored;
}

double pt__thermal_decay(const pt_thermal_model *m, double dt)
{
    return exp(-dt * m->ua_w_k / m->c_j_k);
}

void pt__thermal_step(const pt_thermal_model *m, double q_w, double t_amb_c, double dt, double decay, double *t_c,
                     pt_thermal_flows *f)
{
    double t0 = *t_c, t_eq = t_amb_c + q_w / m->ua_w_k;
    double t1 = t_eq + (t0 - t_eq) * decay;
    double ambient = q_w * dt - m->c_j_k * (t1 - t0); /* the integral of UA (T - T_amb) along the path */
    double radiator = 0.0;
    if (t1 > m->t_open_c) { /* the thermostat opens: the radiator takes what would heat the engine beyond */
        radiator = m->c_j_k * (t1 - m->t_open_c);
        t1 = m->t_open_c;
    }
    *t_c = t1;
    if (f) {
        f->in += q_w * dt;
        f->stored += m->c_j_k * (t1 - t0);
        f->ambient += ambient;
        f->radiator += radiator;
    }
}
