/* The powertrain's control strategy: the rule-based energy management that
 * the backward and the forward simulations both run, and the strict reading
 * of a powertrain's "control" object (docs/json.md "control") when the
 * powertrain is built.
 *
 * Parallel hybrids (torque_coupled, p2), control u = motor share of the
 * gearbox input torque:
 *   rule_based  electric (u = 1) while the speed is below ev_speed_max, the
 *               wheel power at most engine_on_power and the SOC above
 *               soc_low; otherwise the engine follows the load (u = 0) plus
 *               a charging power charge_power * (soc_target - soc) /
 *               (soc_target - soc_low), clamped to +-charge_power (u < 0
 *               charges below soc_target, u > 0 lets the motor take a share
 *               above it); the motor assists beyond the engine's full load.
 *   cd_cs       paper 001's hybrid control unit: EV mode while the SOC is
 *               above soc_target and the motor (and battery) can meet the
 *               demand; otherwise HEV mode with the power distribution
 *               ratio u = hev_motor_share (assisted beyond full load). Once
 *               the SOC reaches soc_target the strategy latches into
 *               rule_based charge sustaining around soc_target; a run that
 *               starts at or below soc_target + cd_hysteresis starts there.
 * Series hybrids, control u = genset power / engine rated power:
 *   thermostat      genset on below soc_low until above soc_high, at
 *                   engine_power_fraction (on its optimal operating line).
 *   load_following  genset on above engine_on_power or below soc_low, at the
 *                   electrical demand plus the charging power (as above).
 *   Both rest the genset while braking (the motor regenerates).
 * Braking: the regenerated share regen_share (the simulation lowers it when
 * the battery's charge power limit would be exceeded). */
#include "powertrain/control.h"

#include <string.h>

#include "components/engine.h"
#include "core/error.h"
#include "powertrain/model.h"

static const char *const names[] = {"none", "rule_based", "cd_cs", "thermostat", "load_following"};
enum { N_NAMES = 5 };

const char *pt__ems_name(pt_ems_kind k) { return (unsigned)k < N_NAMES ? names[k] : "?"; }


/* The fraction of rated power where the engine's optimal line is most efficient. */
static double best_fraction(const pt_engine *e)
{
    double best = 0.0, frac = 0.5;
    for (int i = 1; i < PT_ENGINE_LINE_N; ++i) {
        if (!(e->line_f[i] > 0.0)) continue;
        double eta = e->line_p[i] / (e->line_f[i] * e->lhv_j_g);
        if (eta > best) {
            best = eta;
            frac = e->line_p[i] / e->rated_power_w;
        }
    }
    return frac;
}

static pt_status read_strategy(pt_ems *e, pt_jobj *o, const pt_powertrain *p)
{
    int dflt = pt__powertrain_parallel(p) ? PT_EMS_RULE_BASED : (p->arch == PT_ARCH_SERIES ? PT_EMS_THERMOSTAT : PT_EMS_NONE);
    int k = dflt;
    pt_status s = pt__jenum_opt(o, "strategy", names, N_NAMES, dflt, &k);
    if (s != PT_OK) return s;
    bool ok = pt__powertrain_parallel(p) ? (k == PT_EMS_RULE_BASED || k == PT_EMS_CD_CS)
                          : (p->arch == PT_ARCH_SERIES ? (k == PT_EMS_THERMOSTAT || k == PT_EMS_LOAD_FOLLOWING)
                                                       : k == PT_EMS_NONE);
    if (!ok) {
        const char *allowed = pt__powertrain_parallel(p) ? "\"rule_based\" or \"cd_cs\""
                                          : (p->arch == PT_ARCH_SERIES ? "\"thermostat\" or \"load_following\""
                                                                       : "\"none\"");
        return pt__error(PT_E_UNSUPPORTED, "%s/strategy: \"%s\" is not available for architecture \"%s\" (expected %s)",
                        o->path, names[k], pt__powertrain_arch_name(p), allowed);
    }
    e->kind = (pt_ems_kind)k;
    return PT_OK;
}

static pt_status order(const pt_jobj *o, const char *lo_key, double lo, const char *hi_key, double hi)
{
    char a[32], b[32];
    if (lo < hi) return PT_OK;
    return pt__error(PT_E_RANGE, "%s/%s: expected a number > %s (%s), got %s", o->path, hi_key, lo_key,
                    pt__fmt_double(a, lo), pt__fmt_double(b, hi));
}

pt_status pt__ems_parse(pt_ems *e, const pt_powertrain *p, const cJSON *control, const char *path)
{
    memset(e, 0, sizeof *e);
    e->regen_share = 1.0;
    e->equivalence_factor = 2.5;
    e->soc_initial = -1.0;
    static const cJSON empty = {0};
    cJSON blank = empty;
    blank.type = cJSON_Object;
    pt_jobj o;
    pt_status s = pt__jobj_open(&o, control ? control : &blank, path);
    if (s == PT_OK) s = read_strategy(e, &o, p);
    if (s != PT_OK) return s;
    bool hybrid = p->engine && p->battery;
    if (p->battery) {
        s = pt__jnum_opt(&o, "regen_share", PT_IN(0, 1), 1.0, &e->regen_share);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_initial", PT_IN(0, 1), -1.0, &e->soc_initial);
    }
    if (s == PT_OK && hybrid) s = pt__jnum_opt(&o, "equivalence_factor", PT_GT(0), 2.5, &e->equivalence_factor);
    if (s == PT_OK && hybrid) s = pt__jnum_opt(&o, "soc_correction_efficiency", PT_IN_OC(0, 1), 0.0, &e->soc_correction_eff);
    if (s == PT_OK && p->engine) s = pt__jnum_opt(&o, "co2_g_per_g_fuel", PT_GT(0), 0.0, &e->co2_factor);
    pt__engine_thermal_defaults(&e->thermal);
    if (s == PT_OK && p->engine) s = pt__engine_thermal_read(&e->thermal, &o, p->engine);
    static const char *const searches[] = {"all", "descent"};
    int gs = 0;
    if (s == PT_OK) s = pt__jenum_opt(&o, "gear_search", searches, 2, 0, &gs);
    e->gear_descent = gs == 1;
    static const char *const gear_strategies[] = {"shift", "least_fuel"};
    int gst = 0;
    if (s == PT_OK) s = pt__jenum_opt(&o, "gear_strategy", gear_strategies, 2, 0, &gst);
    e->least_fuel_gears = gst == 1;
    if (s != PT_OK) return s;
    switch (e->kind) {
    case PT_EMS_NONE: break;
    case PT_EMS_RULE_BASED:
    case PT_EMS_CD_CS: {
        bool cd = e->kind == PT_EMS_CD_CS;
        s = pt__jnum_opt(&o, "ev_speed_max_m_s", PT_GE(0), 25.0 / 3.6, &e->ev_speed_max);
        if (s == PT_OK) s = pt__jnum_opt(&o, "engine_on_power_w", PT_GE(0), 8000.0, &e->engine_on_power);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_low", PT_IN(0, 1), cd ? 0.25 : 0.4, &e->soc_low);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_target", PT_IN(0, 1), cd ? 0.3 : 0.6, &e->soc_target);
        if (s == PT_OK) s = pt__jnum_opt(&o, "charge_power_w", PT_GE(0), 5000.0, &e->charge_power);
        if (s == PT_OK && cd) s = pt__jnum_opt(&o, "hev_motor_share", PT_IN(0, 1), 0.0, &e->hev_motor_share);
        if (s == PT_OK && cd) s = pt__jnum_opt(&o, "cd_hysteresis", PT_IN(0, 1), 0.02, &e->cd_hysteresis);
        if (s == PT_OK) s = pt__jobj_finish(&o);
        if (s == PT_OK) s = order(&o, "soc_low", e->soc_low, "soc_target", e->soc_target);
        return s;
    }
    case PT_EMS_THERMOSTAT:
        s = pt__jnum_opt(&o, "soc_low", PT_IN(0, 1), 0.5, &e->soc_low);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_high", PT_IN(0, 1), 0.7, &e->soc_high);
        if (s == PT_OK)
            s = pt__jnum_opt(&o, "engine_power_fraction", PT_IN_OC(0, 1), best_fraction(p->engine),
                            &e->engine_power_fraction);
        if (s == PT_OK) s = pt__jobj_finish(&o);
        if (s == PT_OK) s = order(&o, "soc_low", e->soc_low, "soc_high", e->soc_high);
        return s;
    case PT_EMS_LOAD_FOLLOWING:
        s = pt__jnum_opt(&o, "engine_on_power_w", PT_GE(0), 8000.0, &e->engine_on_power);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_low", PT_IN(0, 1), 0.4, &e->soc_low);
        if (s == PT_OK) s = pt__jnum_opt(&o, "soc_target", PT_IN(0, 1), 0.6, &e->soc_target);
        if (s == PT_OK) s = pt__jnum_opt(&o, "charge_power_w", PT_GE(0), 5000.0, &e->charge_power);
        if (s == PT_OK) s = pt__jobj_finish(&o);
        if (s == PT_OK) s = order(&o, "soc_low", e->soc_low, "soc_target", e->soc_target);
        return s;
    }
    return pt__jobj_finish(&o);
}

bool pt__ems_write(cJSON *obj, const pt_ems *e)
{
    bool ok = pt__jw_str(obj, "strategy", pt__ems_name(e->kind)) && pt__jw_num(obj, "regen_share", e->regen_share) &&
              pt__jw_num(obj, "equivalence_factor", e->equivalence_factor) &&
              pt__jw_str(obj, "gear_strategy", e->least_fuel_gears ? "least_fuel" : "shift") &&
              pt__jw_str(obj, "gear_search", e->gear_descent ? "descent" : "all");
    switch (e->kind) {
    case PT_EMS_NONE: break;
    case PT_EMS_CD_CS:
        ok = ok && pt__jw_num(obj, "hev_motor_share", e->hev_motor_share) &&
             pt__jw_num(obj, "cd_hysteresis", e->cd_hysteresis);
        /* fall through */
    case PT_EMS_RULE_BASED:
        ok = ok && pt__jw_num(obj, "ev_speed_max_m_s", e->ev_speed_max) &&
             pt__jw_num(obj, "engine_on_power_w", e->engine_on_power) && pt__jw_num(obj, "soc_low", e->soc_low) &&
             pt__jw_num(obj, "soc_target", e->soc_target) && pt__jw_num(obj, "charge_power_w", e->charge_power);
        break;
    case PT_EMS_THERMOSTAT:
        ok = ok && pt__jw_num(obj, "soc_low", e->soc_low) && pt__jw_num(obj, "soc_high", e->soc_high) &&
             pt__jw_num(obj, "engine_power_fraction", e->engine_power_fraction);
        break;
    case PT_EMS_LOAD_FOLLOWING:
        ok = ok && pt__jw_num(obj, "engine_on_power_w", e->engine_on_power) && pt__jw_num(obj, "soc_low", e->soc_low) &&
             pt__jw_num(obj, "soc_target", e->soc_target) && pt__jw_num(obj, "charge_power_w", e->charge_power);
        break;
    }
    return ok;
}

double pt__ems_default_soc0(const pt_ems *e, double soc_lo, double soc_hi)
{
    if (e->soc_initial >= 0.0) return e->soc_initial;
    switch (e->kind) {
    case PT_EMS_CD_CS: return soc_hi;
    case PT_EMS_RULE_BASED:
    case PT_EMS_LOAD_FOLLOWING: return e->soc_target;
    case PT_EMS_THERMOSTAT: return 0.5 * (e->soc_low + e->soc_high);
    case PT_EMS_NONE: break;
    }
    (void)soc_lo;
    return soc_hi;
}

/* Charging power of load following, proportional to the SOC error:
 * charge_power at soc_low, 0 at soc_target, and as much discharging (< 0:
 * the motor assists) as far above the target, bounded to +-charge_power. */
static double charge_power(const pt_ems *e, double target, double low, double soc)
{
    double f = (target - soc) / (target - low);
    return e->charge_power * (f > 1.0 ? 1.0 : (f < -1.0 ? -1.0 : f));
}

void pt__ems_start(const pt_ems *e, pt_ems_state *st, double soc0)
{
    st->genset_on = e->kind == PT_EMS_THERMOSTAT && soc0 < e->soc_low;
    /* a plug-in starts depleting only when charged above its sustaining band */
    st->cs_phase = e->kind == PT_EMS_CD_CS && !(soc0 > e->soc_target + e->cd_hysteresis);
}

bool pt__ems_parallel_electric(const pt_ems *e, pt_ems_state *st, double v, double p_wheel, double soc)
{
    if (e->kind == PT_EMS_CD_CS && !st->cs_phase) {
        if (soc > e->soc_target) return true; /* EV mode until the SOC limit */
        st->cs_phase = true;
    }
    return v < e->ev_speed_max && p_wheel <= e->engine_on_power && soc > e->soc_low;
}

double pt__ems_parallel_hybrid_u(const pt_ems *e, const pt_ems_state *st, double w_in, double t3, double t31max,
                                double soc)
{
    double u;
    if (e->kind == PT_EMS_CD_CS && !st->cs_phase) {
        u = e->hev_motor_share; /* the power distribution ratio of HEV mode */
    } else {
        double pc = charge_power(e, e->soc_target, e->soc_low, soc);
        u = w_in > 0.0 && t3 > 0.0 ? -(pc / w_in) / t3 : 0.0; /* engine torque (1 - u) t3 = t3 + P_charge / w */
    }
    double assist = t31max > 0.0 ? 1.0 - t31max / t3 : 1.0; /* the motor covers what the engine cannot */
    if (u < assist) u = assist;
    return u > 1.0 ? 1.0 : u;
}

double pt__ems_series_u(const pt_ems *e, pt_ems_state *st, const pt_powertrain *p, double p_wheel, double p_bus_w,
                       double soc, bool standstill)
{
    bool braking = p_wheel < 0.0 && !standstill; /* the genset rests while the motor regenerates */
    if (e->kind == PT_EMS_THERMOSTAT) {
        if (soc < e->soc_low) st->genset_on = true;
        else if (soc > e->soc_high) st->genset_on = false;
        if (!st->genset_on || braking || (standstill && p->stop_start)) return 0.0;
        return e->engine_power_fraction;
    }
    bool on = (p_wheel > e->engine_on_power || soc < e->soc_low) && !braking && !(standstill && p->stop_start);
    if (!on) return 0.0;
    double pc = charge_power(e, e->soc_target, e->soc_low, soc);
    double pe = p_bus_w + (pc > 0.0 ? pc : 0.0);
    double u = pe / p->engine->rated_power_w;
    return u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
}

bool pt__ems_hold(bool want, bool on, double since, bool forced)
{
    if (want == on) return want;
    if (want && forced) return true;
    return since >= PT_CONTROL_DWELL_S ? want : on;
}
