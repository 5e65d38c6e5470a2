/* The electric parts of a spec sheet's hybrid or BEV ("powertrain":
 * "hybrid" | "bev", lib/powertrain/spec_sheet.c): the traction motor, the
 * battery and a BEV's single-speed reduction from the spec's motor power,
 * usable kWh and top speed, with their generic defaults (docs/models.md
 * "Hybrid and BEV variants"). */
#include "powertrain/spec_sheet.h"

#include <math.h>
#include <string.h>

#include <powertrain/battery.h>
#include <powertrain/motor.h>

#include "core/error.h"
#include "core/units.h"
#include "core/warning.h"

#define SPEC_MOTOR "motor_pm25_mannesmann_sachs" /* the library's one map motor (ADVISOR MC_PM25) */
#define SPEC_CELL "battery_li7_saft"             /* the library's Li-ion module (ADVISOR ESS_LI7) */
/* the map's torque axis ends at 160 N m, 1.25 x the continuous 128 N m:
 * the peak envelope may not leave it (a peak/continuous ratio of up to
 * 1.25; real motors reach 2, which this map cannot represent) */
#define SPEC_MOTOR_OVERTORQUE_MAX 1.25

/* Generic defaults by kind (index PT_HYBRID, PT_BEV). Nominal pack
 * voltage: 400-V-class BEV packs (96 NMC cells in series, 355 V) and the
 * 200-270 V of today's full hybrids (Toyota THS II 201.6 V, Hyundai TMED
 * 270 V). Usable SOC window: a BEV's battery management keeps a few per
 * cent at each end; a full hybrid cycles its pack in a narrow band for life
 * (Prius: about 40-80 %). Pack specific energy on the gross energy: BEV
 * packs 140-180 Wh/kg (VW MEB 82 kWh, 493 kg: 166), power-oriented hybrid
 * packs 30-60 Wh/kg; the mass is informational (the spec's test mass
 * includes the battery, it is not added). */
static const double kind_volt[] = {0, 250.0, 360.0};
static const double kind_soc_min[] = {0, 0.30, 0.05};
static const double kind_soc_max[] = {0, 0.80, 0.95};
static const double kind_wh_kg[] = {0, 50.0, 150.0};

/* Keys a kind cannot use: refused with the key's pointer, not left to the
 * unknown-key check (which would not say why). */
pt_status pt__spec_refuse_keys(pt_jobj *o, int kind)
{
    static const char *const electric[] = {"motor_peak_power_w", "motor_peak_power_kw", "motor_continuous_power_w",
                                           "motor_continuous_power_kw", "motor_max_speed_rpm", "battery_usable_kwh",
                                           "battery_voltage_v", "reduction_ratio", "top_speed_kmh", NULL};
    static const char *const engine[] = {"rated_power_w", "rated_power_hp", "displacement_l", "cylinders",
                                         "engine_technology", "idle_speed_rpm", "transmission", "gears",
                                         "axle_ratio", "nv_ratio_rpm_per_mph", "top_gear_overall_ratio",
                                         "stop_start", NULL};
    char path[PT_JSON_PATH_MAX];
    const char *const *list = kind == PT_BEV ? engine : electric;
    int first = kind == PT_HYBRID ? 7 : 0; /* a hybrid refuses only the BEV's reduction keys */
    for (int i = first; list[i]; ++i) {
        if (!pt__jobj_peek(o, list[i])) continue;
        pt__json_path(path, o->path, list[i]);
        if (kind == PT_BEV)
            return pt__error(PT_E_UNSUPPORTED, "%s: not used by \"powertrain\": \"bev\" (no engine, one fixed "
                                              "reduction; remove it)", path);
        if (kind == PT_HYBRID)
            return pt__error(PT_E_UNSUPPORTED, "%s: only for \"powertrain\": \"bev\" (a hybrid keeps its gearbox; "
                                              "remove it)", path);
        return pt__error(PT_E_UNSUPPORTED, "%s: needs \"powertrain\": \"hybrid\" or \"bev\" (this spec sheet is "
                                          "conventional)", path);
    }
    return PT_OK;
}

/* The traction motor: the built-in map motor scaled (motor.c's
 * torque_factor and speed_factor, paper 002's scaling: P = f_T f_w P_0 at
 * the map's normalised efficiency) to the requested peak power, with the
 * map's peak/continuous ratio 1.2 unless a continuous power is given, and
 * the map's maximum speed (6000 rpm) unless one is given; a p2 motor turns
 * with the engine, so it reaches at least the engine's maximum speed (1.1 x
 * rated, engine_generic.c). *w_max: its maximum speed. */
pt_status pt__spec_read_motor(spec *s, pt_jobj *o, cJSON *mot, int kind, double w_engine_max, double test_mass,
                             double *w_max)
{
    char path[PT_JSON_PATH_MAX], b1[32], b2[32];
    static const char *const pk[] = {"motor_peak_power_w", "motor_peak_power_kw"};
    static const char *const ck[] = {"motor_continuous_power_w", "motor_continuous_power_kw"};
    int wp, wc;
    double peak, cont = -1.0, rpm;
    pt_status st = pt__spec_one_of(o, pk, 2, true, &wp);
    if (st == PT_OK) st = pt__jnum(o, pk[wp], PT_IN_OC(0.0, wp ? 2e3 : 2e6), &peak);
    if (st == PT_OK) st = pt__spec_one_of(o, ck, 2, false, &wc);
    if (st == PT_OK && wc >= 0) st = pt__jnum(o, ck[wc], PT_IN_OC(0.0, wc ? 2e3 : 2e6), &cont);
    if (st == PT_OK) st = pt__jnum_opt(o, "motor_max_speed_rpm", PT_IN(500.0, 30000.0), -1.0, &rpm);
    if (st != PT_OK) return st;
    if (wp) peak *= 1000.0;
    if (wc == 1) cont *= 1000.0;
    s->motor_peak_w = peak;
    if (wc >= 0 && cont > peak)
        return pt__error(PT_E_RANGE, "%s: expected at most the peak power (%s W), got %s W",
                        pt__json_path(path, o->path, ck[wc]), pt__fmt_double(b1, peak), pt__fmt_double(b2, cont));
    if (wc >= 0 && peak > SPEC_MOTOR_OVERTORQUE_MAX * cont)
        return pt__error(PT_E_RANGE, "%s: the built-in motor's efficiency map reaches %g x its continuous torque; "
                        "expected at least the peak power / %g (%s W), got %s W",
                        pt__json_path(path, o->path, ck[wc]), SPEC_MOTOR_OVERTORQUE_MAX, SPEC_MOTOR_OVERTORQUE_MAX,
                        pt__fmt_double(b1, peak / SPEC_MOTOR_OVERTORQUE_MAX), pt__fmt_double(b2, cont));
    pt_motor *m0;
    double p0, c0, w0;
    st = pt_motor_new_builtin(&m0, SPEC_MOTOR);
    if (st == PT_OK) st = pt_motor_param(&p0, m0, PT_MOTOR_PEAK_POWER_W);
    if (st == PT_OK) st = pt_motor_param(&c0, m0, PT_MOTOR_CONT_POWER_W);
    if (st == PT_OK) st = pt_motor_param(&w0, m0, PT_MOTOR_MAX_SPEED_RAD_S);
    pt_motor_free(m0);
    if (st != PT_OK) return st;
    *w_max = rpm > 0.0 ? pt__rpm_to_rad_s(rpm) : (kind == PT_HYBRID && w_engine_max > w0 ? w_engine_max : w0);
    double sf = *w_max / w0, over = wc >= 0 ? peak / cont : p0 / c0, tf = peak / (over * c0 * sf);
    bool ok = pt__jw_str(mot, "builtin", SPEC_MOTOR) && pt__spec_add_num(mot, "torque_factor", tf) &&
              pt__spec_add_num(mot, "speed_factor", sf);
    if (wc >= 0) ok = ok && pt__spec_add_num(mot, "overtorque_factor", over);
    ok = ok && pt__spec_note(s, "motor: built-in %s scaled to %.4g kW peak (torque x %.4g, speed x %.4g)", SPEC_MOTOR,
                    peak / 1000.0, tf, sf);
    if (wc < 0) ok = ok && pt__spec_note(s, "motor continuous power %.4g kW (the map's peak/continuous %.3g)",
                                peak / over / 1000.0, over);
    if (rpm < 0.0) ok = ok && pt__spec_note(s, "motor maximum speed %.5g rpm (%s)", *w_max / PT_RAD_S_PER_RPM,
                                   sf > 1.0 ? "the engine's maximum speed" : "the map's");
    if (!ok) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    /* the most powerful production cars reach 600 W/kg (Rimac Nevera:
     * 1400 kW, 2300 kg) */
    if (peak / test_mass > 700.0)
        pt__warn(pt__json_path(path, o->path, pk[wp]), "%.4g kW for %.4g kg (%.0f W/kg; the most powerful cars reach "
                "600 W/kg): W or kW mixed up?", peak / 1000.0, test_mass, peak / test_mass);
    return PT_OK;
}

/* The battery: modules of the built-in Li-ion module in series for the
 * nominal voltage (module count = V / module Voc at SOC 0.5, rounded), the
 * capacity factor (battery.c: capacity x f, R / f, Voc kept) for the usable
 * energy E = 3600 Q f N ∫ Voc ds over the usable SOC window (paper 002 eq.
 * 11-13's open-circuit energy). */
pt_status pt__spec_read_battery(spec *s, pt_jobj *o, cJSON *bat, int kind, double test_mass)
{
    char path[PT_JSON_PATH_MAX];
    double kwh, volt;
    pt_status st = pt__jnum(o, "battery_usable_kwh", PT_IN_OC(0.0, 2000.0), &kwh);
    if (st == PT_OK) st = pt__jnum_opt(o, "battery_voltage_v", PT_IN(12.0, 1500.0), -1.0, &volt);
    if (st != PT_OK) return st;
    pt_battery *b0;
    double n0, voc, e_use, e_all;
    double lo = kind_soc_min[kind], hi = kind_soc_max[kind];
    st = pt_battery_new_builtin(&b0, SPEC_CELL);
    if (st == PT_OK) st = pt_battery_param(&n0, b0, PT_BATTERY_MODULES_IN_SERIES);
    if (st == PT_OK) st = pt_battery_open_circuit(&voc, NULL, NULL, b0, 0.5);
    if (st == PT_OK) st = pt_battery_energy(&e_use, b0, lo, hi);
    if (st == PT_OK) st = pt_battery_energy(&e_all, b0, 0.0, 1.0);
    pt_battery_free(b0);
    if (st != PT_OK) return st;
    s->battery_kwh = kwh;
    bool given = volt > 0.0;
    if (!given) volt = kind_volt[kind];
    long n = lround(volt / (voc / n0));
    if (n < 1) n = 1;
    double f = kwh * 3.6e6 / (e_use / n0 * (double)n);
    double mass = kwh * (e_all / e_use) * 1000.0 / kind_wh_kg[kind];
    bool ok = pt__jw_str(bat, "builtin", SPEC_CELL) && pt__spec_add_num(bat, "modules_in_series", (double)n) &&
              pt__spec_add_num(bat, "capacity_factor", f) && pt__spec_add_num(bat, "soc_min", lo) && pt__spec_add_num(bat, "soc_max", hi) &&
              pt__spec_add_num(bat, "module_mass_kg", mass / ((double)n * f));
    ok = ok && pt__spec_note(s, "battery: built-in %s, %ld modules in series (%.4g V at SOC 0.5%s), capacity x %.4g for "
                    "%.4g kWh between SOC %.2g and %.2g", SPEC_CELL, n, voc / n0 * (double)n,
                    given ? "" : ", the generic nominal voltage", f, kwh, lo, hi);
    ok = ok && pt__spec_note(s, "battery mass %.4g kg at %g Wh/kg (informational: the test mass includes it)", mass,
                    kind_wh_kg[kind]);
    if (!ok) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    /* packs weigh 20-32 % of the car (Tesla Model 3 LR 25 %, GMC Hummer EV
     * 32 %) */
    if (mass > 0.4 * test_mass)
        pt__warn(pt__json_path(path, o->path, "battery_usable_kwh"), "%.4g kWh weighs about %.4g kg at %g Wh/kg, %.0f "
                "%% of the test mass (real packs: 20-32 %%): Wh given as kWh, or the mass too low?", kwh, mass,
                kind_wh_kg[kind], 100.0 * mass / test_mass);
    return PT_OK;
}

/* A BEV's single-speed reduction: a given overall ratio, or the one that
 * puts the motor's maximum speed at the top speed, i = w_max r / v_top
 * (both 1 to 50).
 * Efficiency 0.97: two spur stages of 0.985 (Naunheimer et al. ch. 3,
 * 0.96-0.98 per stage). */
pt_status pt__spec_read_reduction(spec *s, pt_jobj *o, cJSON *gb, double radius, double w_max)
{
    static const char *const rk[] = {"reduction_ratio", "top_speed_kmh"};
    int which;
    double x;
    char path[PT_JSON_PATH_MAX], b1[32];
    pt_status st = pt__spec_one_of(o, rk, 2, true, &which);
    if (st == PT_OK) st = pt__jnum(o, rk[which], which ? PT_IN_OC(0.0, 500.0) : PT_IN(1.0, 50.0), &x);
    if (st != PT_OK) return st;
    double i = which ? w_max * radius / (x / 3.6) : x;
    /* single reductions: 1 (a direct-drive hub motor) to 50 */
    if (which && !(i >= 1.0 && i <= 50.0))
        return pt__error(PT_E_RANGE, "%s: the motor's maximum speed (%.5g rpm) at %g km/h needs a reduction of %s; "
                        "expected 1 to 50 (check the units, or give reduction_ratio)",
                        pt__json_path(path, o->path, rk[1]), w_max / PT_RAD_S_PER_RPM, x, pt__fmt_double(b1, i));
    cJSON *ratios = cJSON_CreateArray();
    if (!ratios || !cJSON_AddItemToObject(gb, "ratios", ratios)) {
        cJSON_Delete(ratios);
        return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    }
    bool ok = cJSON_AddItemToArray(ratios, cJSON_CreateNumber(i));
    ok = ok && pt__spec_add_num(gb, "final_drive_ratio", 1.0) && pt__spec_add_num(gb, "efficiency", 0.97) &&
         pt__spec_add_num(gb, "final_drive_efficiency", 1.0);
    if (which) ok = ok && pt__spec_note(s, "reduction ratio %.4g: the motor's maximum speed at %g km/h", i, x);
    ok = ok && pt__spec_note(s, "reduction efficiency 0.97 (two spur stages, constant)");
    return ok ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}
