/* A vehicle from its spec sheet ("type": "spec_sheet"): the
 * fields a spec sheet or EPA's test car list gives (test weight or curb
 * mass, coast-down A/B/C or Cd A and tyre, rated power, displacement,
 * engine technology, transmission type and gear count, axle and N/V
 * ratios, drive) become a complete "powertrain" document; everything else
 * is a documented generic default (docs/json.md "spec_sheet", docs/models.md
 * "A vehicle from a spec sheet"), and every default taken is listed in the
 * document's "defaults_notes". Nothing here depends on a make or a car.
 * "powertrain": "hybrid" adds a motor and a battery to the same engine and
 * gearbox in the p2 architecture; "bev" replaces engine and gearbox by a
 * motor, a battery and a single-speed reduction (spec_electric.c). */
#include <powertrain/spec.h>

#include "powertrain/spec_sheet.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/component.h"
#include "powertrain/open.h"
#include "components/engine.h"
#include "components/vehicle.h"
#include "core/error.h"
#include "core/json.h"
#include "core/units.h"
#include "core/warning.h"

#define LB_KG 0.45359237         /* kg per pound (exact) */
#define HP_W 745.69987158227022  /* W per mechanical horsepower (550 ft lbf/s, exact) */
#define MPH_MS 0.44704           /* m/s per mph (exact) */
#define CURB_TO_TEST_KG (300.0 * LB_KG) /* EPA: test weight = curb weight + 300 lb (40 CFR 86.129) */
#define PT_SPEC_ACCESSORY_W 600.0 /* W, engine-driven accessories (see spec_build) */
#define PT_SPEC_CVT_UP_RPM 1100.0    /* light-load upshift line of a CVT (see add_shift_map) */
#define PT_SPEC_MANUAL_UP_RPM 1500.0 /* and of a manual */
/* A CVT's lowest input speed while driving: the middle of the 1100-1500 rpm
 * today's CVTs hold in steady city driving (see add_shift_map); 1100 rpm
 * gives the development set's CVTs a hot-composite FTP bias of -10.2 %
 * (HWFET -1.0 %), 1300 rpm -6.7 % (+0.2 %): docs/models.md */
#define PT_SPEC_CVT_MIN_RPM 1300.0
#define TURBO_KW_PER_L 75.0      /* above it "auto" takes turbo_si: see technology_auto() */

enum { TR_AUTOMATIC, TR_MANUAL, TR_DCT, TR_CVT, TR_N };
static const char *const tr_names[] = {"automatic", "manual", "dct", "cvt"};
static const char *const drive_names[] = {"front", "rear", "all"};
static const char *const kind_names[] = {"conventional", "hybrid", "bev"};
static const char *const kind_arch[] = {"conventional", "p2", "bev"};

/* Spread (first / top gear ratio) of production gearboxes by type and gear
 * count: e.g. 6-speed automatics 6.0 (Aisin TF-60: 4.15/0.69), 8-speed 7.0
 * (ZF 8HP: 4.70/0.67), 9-speed 9.0 (ZF 9HP: 4.70/0.48, 9.8; Mercedes 9G:
 * 5.50/0.60, 9.2), 10-speed 7.5 (Ford/GM 10R80: 4.70/0.64, 7.3); 6-speed
 * manuals 5.4 (3.6/0.67), DCTs 6.5-7 (VW DQ381 7-speed). A CVT is a chain
 * of 12 ratios over its range (Jatco CVT8: 2.63 to 0.38, 7.0). */
static double spread_of(int type, int gears)
{
    static const double at[] = {1, 1, 2.0, 2.8, 4.0, 5.0, 6.0, 6.5, 7.0, 9.0, 7.5};
    static const double mt[] = {1, 1, 2.0, 2.8, 3.8, 4.5, 5.4, 6.5, 7.0, 7.5, 8.0};
    if (type == TR_CVT) return 7.0;
    const double *t = type == TR_AUTOMATIC ? at : mt;
    return gears <= 10 ? t[gears] : t[10] + 0.3 * (gears - 10);
}

/* Gear and final-drive efficiencies by type (constant per gear: the
 * gearbox model has no torque- or speed-dependent loss). Manual 0.975 and
 * DCT 0.97 (spur gear meshes, bearings, seals: Naunheimer et al.,
 * Automotive Transmissions, 2nd ed., ch. 3, 0.96-0.98 per stage);
 * automatic 0.96 (planetary sets plus the oil pump, converter locked); CVT
 * 0.92 (belt or chain variator with its high-pressure pump); the final
 * drive 0.98. Chosen within these ranges on EPA's development set
 * (docs/validation-epa.md). */
static double gear_efficiency(int type)
{
    static const double eff[] = {0.96, 0.975, 0.97, 0.92};
    return eff[type];
}


static void spec_destroy(void *obj)
{
    spec *s = obj;
    if (!s) return;
    if (!s->notes_attached) cJSON_Delete(s->notes);
    cJSON_Delete(s->doc);
    free(s);
}

static bool note_text(spec *s, const char *text)
{
    cJSON *x = cJSON_CreateString(text);
    if (x && cJSON_AddItemToArray(s->notes, x)) return true;
    cJSON_Delete(x);
    return false;
}

/* A note, printf-style (internal: the library's API has no varargs). */
bool pt__spec_note(spec *s, const char *fmt, ...)
{
    char text[256];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(text, sizeof text, fmt, ap);
    va_end(ap);
    return note_text(s, text);
}

/* Numbers as plain cJSON numbers (the document is also read as a cJSON
 * tree here, which pt__jw_num's exact-text nodes are not meant for). */
bool pt__spec_add_num(cJSON *obj, const char *key, double x) { return cJSON_AddNumberToObject(obj, key, x) != NULL; }

/* Exactly one of the keys in names[0..n) present (or none when !required);
 * *which its index or -1. */
pt_status pt__spec_one_of(pt_jobj *o, const char *const *names, int n, bool required, int *which)
{
    char path[PT_JSON_PATH_MAX], list[160] = "";
    size_t used = 0;
    *which = -1;
    for (int i = 0; i < n; ++i) {
        used += (size_t)snprintf(list + used, sizeof list - used, "%s%s", i ? (i + 1 == n ? " or " : ", ") : "",
                                 names[i]);
        if (!pt__jobj_peek(o, names[i])) continue;
        if (*which >= 0)
            return pt__error(PT_E_SCHEMA, "%s: give one of %s, not both %s and %s",
                            pt__json_path(path, o->path, names[i]), list, names[*which], names[i]);
        *which = i;
    }
    if (*which < 0 && required)
        return pt__error(PT_E_SCHEMA, "%s: required key is missing (give one of %s)",
                        pt__json_path(path, o->path, names[0]), list);
    return PT_OK;
}

/* Rolling radius of a tyre size "225/45R17" (also "P225/45 ZR17",
 * "225/45-17"): 0.97 of the free radius, rim/2 + width x aspect (the usual
 * 2-4 % deflection of a loaded tyre; Gillespie, Fundamentals of Vehicle
 * Dynamics, ch. 10). 0 if it does not parse. */
static double tyre_radius(const char *t)
{
    while (*t && !isdigit((unsigned char)*t)) ++t;
    char *end;
    long w = strtol(t, &end, 10);
    if (*end != '/') return 0.0;
    long asp = strtol(end + 1, &end, 10);
    while (*end && !isdigit((unsigned char)*end)) ++end;
    long rim = strtol(end, &end, 10);
    if (w < 100 || w > 400 || asp < 20 || asp > 95 || rim < 10 || rim > 26) return 0.0;
    return 0.97 * (0.0254 * (double)rim / 2.0 + (double)w / 1000.0 * (double)asp / 100.0);
}

static pt_status read_mass(spec *s, pt_jobj *o, cJSON *veh)
{
    static const char *const keys[] = {"test_mass_kg", "test_weight_lb", "curb_mass_kg"};
    int which;
    double m;
    pt_status st = pt__spec_one_of(o, keys, 3, true, &which);
    if (st == PT_OK) st = pt__jnum(o, keys[which], PT_IN_OC(0.0, 1e5), &m);
    if (st != PT_OK) return st;
    if (which == 1) m *= LB_KG;
    if (which == 2 && !pt__spec_note(s, "test mass: curb mass + 300 lb (%.6g kg), EPA's test weight rule", m + CURB_TO_TEST_KG))
        return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    if (which == 2) m += CURB_TO_TEST_KG;
    return pt__spec_add_num(veh, "mass_kg", m) ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}

static pt_status read_road_load(spec *s, pt_jobj *o, cJSON *veh, int drive, double *radius)
{
    char path[PT_JSON_PATH_MAX];
    bool ok = true;
    const cJSON *cd = pt__jobj_take(o, "coast_down");
    if (cd) {
        ok = cJSON_AddItemToObject(veh, "coast_down", cJSON_Duplicate(cd, true));
    } else {
        double cx, area, f;
        pt_status st = pt__jnum(o, "drag_coefficient", PT_IN(0.0, 3.0), &cx);
        if (st == PT_OK) st = pt__jnum(o, "frontal_area_m2", PT_IN_OC(0.0, 50.0), &area);
        if (st == PT_OK) st = pt__jnum_opt(o, "rolling_resistance_coefficient", PT_IN(0.0, 1.0), -1.0, &f);
        if (st != PT_OK)
            return st == PT_E_SCHEMA && !pt__jobj_peek(o, "drag_coefficient")
                       ? pt__error(PT_E_SCHEMA, "%s: required key is missing (give coast_down, or drag_coefficient and "
                                               "frontal_area_m2)", pt__json_path(path, o->path, "coast_down"))
                       : st;
        /* passenger-car tyres of today's label classes B-C: 0.008-0.010
         * (EU 2020/740); 0.009 */
        if (f < 0.0 && (f = 0.009, !pt__spec_note(s, "rolling resistance coefficient %.3g (tyre label class B-C)", f)))
            return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
        ok = pt__spec_add_num(veh, "drag_coefficient", cx) && pt__spec_add_num(veh, "frontal_area_m2", area) &&
             pt__spec_add_num(veh, "rolling_resistance_coefficient", f);
    }
    /* wheel: a tyre size, a radius, or 0.32 m (a 225/50 R17) */
    int which;
    static const char *const wk[] = {"tyre", "wheel_radius_m"};
    pt_status st = pt__spec_one_of(o, wk, 2, false, &which);
    if (st != PT_OK) return st;
    if (which == 0) {
        const char *t;
        st = pt__jstr(o, "tyre", &t);
        if (st != PT_OK) return st;
        *radius = tyre_radius(t);
        if (!(*radius > 0.0))
            return pt__error(PT_E_RANGE, "%s: expected a tyre size such as \"225/45R17\", got \"%.40s\"",
                            pt__json_path(path, o->path, "tyre"), t);
    } else if (which == 1) {
        st = pt__jnum(o, "wheel_radius_m", PT_IN_OC(0.0, 5.0), radius);
        if (st != PT_OK) return st;
    } else {
        *radius = 0.32;
        if (!pt__spec_note(s, "wheel radius %.3g m (a 225/50 R17)", *radius))
            return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    }
    /* the driven wheels turn on the dynamometer's rolls (the others stand
     * still on a two-wheel-drive dyno): 0.8 kg m^2 per wheel, a 17-18 inch
     * wheel and tyre of about 22 kg */
    int nw = drive == 2 ? 4 : 2;
    ok = ok && pt__spec_add_num(veh, "wheel_radius_m", *radius) && pt__spec_add_num(veh, "wheel_inertia_kg_m2", 0.8 * nw);
    ok = ok && pt__spec_note(s, "wheel inertia %.3g kg m^2 (%d driven wheels of 0.8 kg m^2)", 0.8 * nw, nw);
    ok = ok && pt__jw_str(veh, "driven_axle", drive_names[drive]);
    /* static weight on the driven axle: front-engined cars, 60 % on the
     * front axle, 50 % on the rear of a rear-drive car */
    if (drive != 2) ok = ok && pt__spec_add_num(veh, "driven_axle_load_fraction", drive == 0 ? 0.6 : 0.5);
    return ok ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}

/* "auto": a spark-ignition engine above 75 kW/L is turbocharged. A
 * naturally aspirated engine reaches 11-12 bar at its rated point; 75 kW/L
 * at 11 bar needs a mean piston speed of 24 m/s with a 90 mm stroke
 * (c_m = 4 S P / (V_d p_me), eq. 6-7), the top of what production engines
 * run; today's NA engines give 50-70 kW/L, turbocharged ones 75-130. */
static const char *technology_auto(double power_w, double vd_l, int kind)
{
    /* a hybrid's naturally aspirated engine runs the Atkinson cycle (Toyota,
     * Hyundai, Ford, Honda hybrids: late intake valve closing, expansion
     * ratio 13-14) */
    if (power_w / 1000.0 / vd_l > TURBO_KW_PER_L) return "turbo_si";
    return kind == PT_HYBRID ? "atkinson_si" : "na_si";
}

static pt_status read_engine(spec *s, pt_jobj *o, cJSON *eng, double *power_out, int kind)
{
    static const char *const pk[] = {"rated_power_w", "rated_power_hp"};
    int which;
    double power, vd;
    pt_status st = pt__spec_one_of(o, pk, 2, true, &which);
    if (st == PT_OK) st = pt__jnum(o, pk[which], PT_IN_OC(0.0, which ? 2e6 / HP_W : 2e6), &power);
    if (st == PT_OK) st = pt__jnum(o, "displacement_l", PT_IN_OC(0.0, 30.0), &vd);
    if (st != PT_OK) return st;
    if (which == 1) power *= HP_W;
    *power_out = power;
    const char *names[8] = {"auto"};
    int nt = 1;
    while (nt < 8 && (names[nt] = pt__engine_generic_technology((size_t)nt - 1)) != NULL) ++nt;
    int ti;
    st = pt__jenum_opt(o, "engine_technology", names, nt, 0, &ti);
    if (st != PT_OK) return st;
    const char *tech = ti ? names[ti] : technology_auto(power, vd, kind);
    if (!ti) {
        char text[200];
        snprintf(text, sizeof text, "engine technology %s (auto: specific power %.3g kW/L; turbo_si above %g%s)", tech,
                 power / 1000.0 / vd, TURBO_KW_PER_L, kind == PT_HYBRID ? ", a hybrid's NA engine atkinson_si" : "");
        if (!note_text(s, text)) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    }
    bool ok = pt__jw_str(eng, "type", "engine") && pt__jw_str(eng, "model", "generic") &&
              pt__jw_str(eng, "technology", tech) && pt__spec_add_num(eng, "rated_power_w", power) &&
              pt__spec_add_num(eng, "displacement_l", vd);
    /* optional (0 and -1: absent; the generic engine's defaults apply) */
    int32_t z;
    double n;
    st = pt__jint_opt(o, "cylinders", 1, 32, 0, &z);
    if (st == PT_OK) st = pt__jnum_opt(o, "idle_speed_rpm", PT_IN(300.0, 3000.0), -1.0, &n);
    if (st != PT_OK) return st;
    if (z > 0) ok = ok && pt__spec_add_num(eng, "cylinders", z);
    if (n > 0.0) ok = ok && pt__spec_add_num(eng, "idle_speed_rad_s", pt__rpm_to_rad_s(n));
    return ok ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}

/* The shift schedule of an economy calibration, in output speed per gear
 * pair from the engine speed it gives: upshift g -> g+1 once the engine
 * would turn at N_up(load) in gear g+1, downshift g+1 -> g when it falls
 * below N_down(load) in gear g+1. Light load: up at 1250 rpm in the next
 * gear, down at 1000 rpm (the lugging limit, the library's minimum running
 * speed), as today's 8-10-speed automatics and CVTs run at 1100-1500 rpm in
 * steady city driving; rising with the load to an upshift at the rated
 * speed at full load (Guzzella & Sciarretta sec. 3.3; Naunheimer et al.
 * ch. 7: economy and performance shift lines). A CVT's ratio follows the
 * load without steps, so its light-load line sits at 1100 rpm; the driver
 * of a manual car upshifts later than an automatic's controller, at 1500
 * rpm (both chosen on EPA's development set, docs/validation-epa.md). */
static bool add_shift_map(cJSON *gb, const double *r, int n, double axle, double w_rated, int type)
{
    static const double load[] = {0.0, 0.3, 0.6, 0.9, 1.0};
    const double rpm = PT_RAD_S_PER_RPM;
    cJSON *m = cJSON_CreateObject(), *up = cJSON_CreateArray(), *dn = cJSON_CreateArray(), *ld = cJSON_CreateArray();
    bool ok = m && up && dn && ld && cJSON_AddItemToObject(gb, "shift_map", m);
    if (!ok) {
        cJSON_Delete(m), cJSON_Delete(up), cJSON_Delete(dn), cJSON_Delete(ld);
        return false;
    }
    ok = cJSON_AddItemToObject(m, "load", ld) && cJSON_AddItemToObject(m, "upshift_rad_s", up) &&
         cJSON_AddItemToObject(m, "downshift_rad_s", dn) && cJSON_AddStringToObject(m, "speed", "output");
    for (size_t k = 0; ok && k < sizeof load / sizeof load[0]; ++k) ok = cJSON_AddItemToArray(ld, cJSON_CreateNumber(load[k]));
    for (int g = 0; ok && g + 1 < n; ++g) {
        double step = r[g] / r[g + 1], next = r[g + 1] * axle;
        double n_up[] = {1250 * rpm, 1350 * rpm, 1700 * rpm, 0.55 * w_rated, w_rated / step};
        double n_dn[] = {1000 * rpm, 1050 * rpm, 1200 * rpm, 0.35 * w_rated, 0.5 * w_rated / step};
        if (type == TR_CVT) { /* see above */
            n_up[0] = PT_SPEC_CVT_UP_RPM * rpm;
            n_up[1] = (PT_SPEC_CVT_UP_RPM + 100.0) * rpm;
        }
        if (type == TR_MANUAL) { /* see above */
            n_up[0] = PT_SPEC_MANUAL_UP_RPM * rpm;
            n_up[1] = (PT_SPEC_MANUAL_UP_RPM + 100.0) * rpm;
            n_up[2] = n_up[2] > n_up[1] ? n_up[2] : n_up[1];
        }
        cJSON *ur = cJSON_CreateArray(), *dr = cJSON_CreateArray();
        ok = ur && dr && cJSON_AddItemToArray(up, ur) && cJSON_AddItemToArray(dn, dr);
        if (!ok) {
            cJSON_Delete(ur), cJSON_Delete(dr);
            break;
        }
        for (size_t k = 0; ok && k < sizeof load / sizeof load[0]; ++k) {
            double u = n_up[k] > n_dn[k] * 1.05 ? n_up[k] : n_dn[k] * 1.05; /* hysteresis kept */
            ok = cJSON_AddItemToArray(ur, cJSON_CreateNumber(u / next)) &&
                 cJSON_AddItemToArray(dr, cJSON_CreateNumber(n_dn[k] / next));
        }
    }
    return ok;
}

/* The torque converter of an automatic or a CVT (launch device): the
 * generic characteristic (lib/components/torque_converter.c) scaled by its
 * stall capacity factor, chosen so that at stall the converter absorbs the
 * engine's torque at rated power, T_r = P / w_rated, at 40 % of the rated
 * speed: K(0) = 0.4 w_rated / sqrt(T_r) (eq. TC1; stall speeds of 2000-2800
 * rpm for engines rated at 5500-7000 rpm, Naunheimer et al. sec. 7.4, the
 * converter sized to the engine). Lock-up clutch: open in 1st gear and below
 * PT_SPEC_LOCKUP_KMH (launch), closed from 2nd gear above it (today's
 * automatics lock up from 2nd gear at low speed); a CVT's lock-up closes
 * above the same speed in any ratio. */
#define PT_SPEC_LOCKUP_KMH 20.0
static bool add_converter(spec *s, cJSON *gb, double power, double w_rated, double radius, int type)
{
    double t_r = power / w_rated, k0 = 0.4 * w_rated / sqrt(t_r), w_lock = PT_SPEC_LOCKUP_KMH / 3.6 / radius;
    int min_gear = type == TR_CVT ? 1 : 2;
    cJSON *tc = cJSON_CreateObject();
    if (!tc || !cJSON_AddItemToObject(gb, "torque_converter", tc)) {
        cJSON_Delete(tc);
        return false;
    }
    return pt__spec_add_num(tc, "stall_capacity_factor_rad_s_per_sqrt_nm", k0) && pt__spec_add_num(tc, "lockup_min_gear", min_gear) &&
           pt__spec_add_num(tc, "lockup_speed_rad_s", w_lock) &&
           pt__spec_note(s, "torque converter: generic characteristic, stall capacity factor %.4g rad/s/sqrt(N m) (stall at "
                "40 %% of rated speed at the rated-power torque), lock-up from gear %d above %g km/h",
                k0, min_gear, PT_SPEC_LOCKUP_KMH);
}

static pt_status read_gearbox(spec *s, pt_jobj *o, cJSON *gb, double radius, double w_rated, double power, int kind)
{
    char path[PT_JSON_PATH_MAX], b1[32];
    int type;
    int32_t gears = 0;
    double axle, top;
    pt_status st = pt__jenum_opt(o, "transmission", tr_names, TR_N, TR_AUTOMATIC, &type);
    if (st == PT_OK && type != TR_CVT) st = pt__jint(o, "gears", 1, 12, &gears);
    if (st == PT_OK && type == TR_CVT) st = pt__jint_opt(o, "gears", 1, 1, 1, &gears);
    if (st == PT_OK) st = pt__jnum(o, "axle_ratio", PT_IN_OC(0.0, 20.0), &axle);
    static const char *const tk[] = {"nv_ratio_rpm_per_mph", "top_gear_overall_ratio"};
    int which;
    if (st == PT_OK) st = pt__spec_one_of(o, tk, 2, true, &which);
    if (st == PT_OK) st = pt__jnum(o, tk[which], PT_IN_OC(0.0, which ? 50.0 : 500.0), &top);
    if (st != PT_OK) return st;
    /* N/V: engine rpm per mph in the top gear; the overall ratio is engine
     * over wheel speed, (N/V) (pi/30) / 0.44704 x r */
    if (which == 0) top = top * PT_RAD_S_PER_RPM / MPH_MS * radius;
    double g_top = top / axle;
    if (!(g_top > 0.2 && g_top < 5.0))
        return pt__error(PT_E_RANGE, "%s: the top gear's ratio (overall ratio / axle_ratio) is %s; expected 0.2 to 5",
                        pt__json_path(path, o->path, tk[which]), pt__fmt_double(b1, g_top));
    int n = type == TR_CVT ? 12 : gears;
    double spread = n > 1 ? spread_of(type, type == TR_CVT ? 1 : gears) : 1.0, r[12];
    /* geometric steps from 1st to top gear (the usual design rule with
     * equal step ratios; Naunheimer et al. ch. 6) */
    for (int g = 0; g < n; ++g) r[g] = g_top * pow(spread, n > 1 ? (double)(n - 1 - g) / (n - 1) : 0.0);
    cJSON *ratios = cJSON_CreateArray();
    bool ok = ratios && cJSON_AddItemToObject(gb, "ratios", ratios);
    for (int g = 0; ok && g < n; ++g) ok = cJSON_AddItemToArray(ratios, cJSON_CreateNumber(r[g]));
    ok = ok && pt__spec_add_num(gb, "final_drive_ratio", axle) && pt__spec_add_num(gb, "efficiency", gear_efficiency(type)) &&
         pt__spec_add_num(gb, "final_drive_efficiency", 0.98);
    if (n > 1) ok = ok && add_shift_map(gb, r, n, axle, w_rated, type);
    /* p2: the engine clutch is the launch device (as in Hyundai's TMED or
     * ZF's 8P hybrid automatics); the torque converter and the continuous
     * CVT are modelled for the conventional architecture only */
    if (kind == PT_HYBRID && (type == TR_AUTOMATIC || type == TR_CVT))
        ok = ok && pt__spec_note(s, "p2 hybrid: the engine clutch replaces the torque converter%s",
                        type == TR_CVT ? "; the CVT runs as its 12 geometric ratios" : "");
    if (kind != PT_HYBRID && (type == TR_AUTOMATIC || type == TR_CVT))
        ok = ok && add_converter(s, gb, power, w_rated, radius, type);
    if (kind != PT_HYBRID && type == TR_CVT) { /* continuously variable over the 12 ratios' span (they stay for the forward model) */
        cJSON *c = cJSON_CreateObject();
        ok = ok && c && cJSON_AddItemToObject(gb, "cvt", c);
        if (!ok) cJSON_Delete(c);
        ok = ok && pt__spec_add_num(c, "min_input_speed_rad_s", PT_SPEC_CVT_MIN_RPM * PT_RAD_S_PER_RPM) &&
             pt__spec_note(s, "CVT: ratio set continuously over %.4g to %.4g (the engine on its best-efficiency line with a "
                  "10 %% reserve, at least %g rpm)", r[n - 1], r[0], PT_SPEC_CVT_MIN_RPM);
    }
    ok = ok && pt__spec_note(s, "gear ratios: geometric from top gear %.4g, spread %.3g", g_top, spread);
    if (n > 1) ok = ok && pt__spec_note(s, "shift map: economy schedule, up at 1250 rpm in the next gear at light load%s", "");
    ok = ok && pt__spec_note(s, "gear efficiency %.3g, final drive %.3g (constant)", gear_efficiency(type), 0.98);
    return ok ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}

static pt_status spec_build(void **out, pt_jobj *o)
{
    spec *s = calloc(1, sizeof *s);
    if (!s) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    *out = s;
    s->doc = cJSON_CreateObject();
    s->notes = cJSON_CreateArray();
    if (!s->doc || !s->notes) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    const char *name = "";
    int kind = PT_CONV, drive;
    pt_status st = pt__jtype(o, "spec_sheet");
    if (st == PT_OK) st = pt__jstr_opt(o, "name", "", &name);
    if (st == PT_OK) st = pt__jenum_opt(o, "powertrain", kind_names, PT_KIND_N, PT_CONV, &kind);
    if (st == PT_OK) st = pt__spec_refuse_keys(o, kind);
    if (st != PT_OK) return st;
    s->kind = kind;
    /* the document's keys in their printed order */
    cJSON *veh = NULL, *eng = NULL, *mot = NULL, *bat = NULL, *gb = NULL, *acc = NULL;
    bool ok = pt__jw_str(s->doc, "type", "powertrain") && pt__jw_str(s->doc, "name", name) &&
              pt__jw_str(s->doc, "architecture", kind_arch[kind]) && (veh = cJSON_AddObjectToObject(s->doc, "vehicle"));
    if (kind != PT_BEV) ok = ok && (eng = cJSON_AddObjectToObject(s->doc, "engine"));
    if (kind != PT_CONV)
        ok = ok && (mot = cJSON_AddObjectToObject(s->doc, "motor")) && (bat = cJSON_AddObjectToObject(s->doc, "battery"));
    ok = ok && (gb = cJSON_AddObjectToObject(s->doc, "gearbox")) && (acc = cJSON_AddObjectToObject(s->doc, "accessories"));
    if (!ok) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    double radius = 0.0, power = 0.0, w_rated = 0.0, w_motor = 0.0, acc_w;
    bool stop_start = false;
    st = pt__jenum_opt(o, "drive", drive_names, 3, 0, &drive);
    if (st == PT_OK) st = read_mass(s, o, veh);
    if (st == PT_OK) st = read_road_load(s, o, veh, drive, &radius);
    if (st == PT_OK && eng) st = read_engine(s, o, eng, &power, kind);
    /* the engine's rated speed sets the shift map (a bad power is reported
     * here with the spec's key; the engine itself is built once, by the
     * powertrain) */
    if (st == PT_OK && eng) {
        const char *tech = cJSON_GetObjectItemCaseSensitive(eng, "technology")->valuestring;
        size_t ti = 0;
        while (pt__engine_generic_technology(ti) && strcmp(pt__engine_generic_technology(ti), tech) != 0) ++ti;
        const cJSON *z = cJSON_GetObjectItemCaseSensitive(eng, "cylinders");
        st = pt__engine_generic_rated(&w_rated, NULL, ti, power,
                                     cJSON_GetObjectItemCaseSensitive(eng, "displacement_l")->valuedouble / 1000.0,
                                     z ? (int32_t)z->valuedouble : 0, 0.0, "");
    }
    if (st == PT_OK && eng) st = read_gearbox(s, o, gb, radius, w_rated, power, kind);
    double mass = st == PT_OK ? cJSON_GetObjectItemCaseSensitive(veh, "mass_kg")->valuedouble : 0.0;
    /* the engine's maximum speed: 1.1 x rated (engine_generic.c) */
    if (st == PT_OK && mot) st = pt__spec_read_motor(s, o, mot, kind, 1.1 * w_rated, mass, &w_motor);
    if (st == PT_OK && bat) st = pt__spec_read_battery(s, o, bat, kind, mass);
    if (st == PT_OK && kind == PT_BEV) st = pt__spec_read_reduction(s, o, gb, radius, w_motor);
    /* engine-driven accessories on the test: the alternator supplying the
     * engine management, fuel pump, fans and lights (about 350 W electrical
     * at 60 %) and the water and oil pumps' share not in the friction
     * correlation: 600 W (chosen in a 300-700 W range on the development
     * set). A hybrid or a BEV feeds the same 12 V loads from the battery
     * through a DC/DC converter of about 90 %: 400 W electrical. */
    if (st == PT_OK) st = pt__jnum_opt(o, "accessory_power_w", PT_IN(0.0, 1e5), -1.0, &acc_w);
    bool ss_given = pt__jobj_peek(o, "stop_start") != NULL;
    if (st == PT_OK && kind != PT_BEV) st = pt__jbool_opt(o, "stop_start", kind == PT_HYBRID, &stop_start);
    if (st != PT_OK) return st;
    if (acc_w < 0.0) {
        acc_w = kind == PT_CONV ? PT_SPEC_ACCESSORY_W : PT_SPEC_ELECTRIC_ACCESSORY_W;
        ok = kind == PT_CONV ? pt__spec_note(s, "engine accessories %.4g W mechanical", acc_w)
                             : pt__spec_note(s, "accessories %.4g W electrical (12 V loads through the DC/DC converter)", acc_w);
    }
    ok = ok && pt__spec_add_num(acc, kind == PT_CONV ? "mechanical_w" : "electrical_w", acc_w);
    if (kind == PT_HYBRID) {
        /* charge sustaining with the library's rule-based thresholds
         * (docs/json.md "control"; docs/models.md "Backward simulation") */
        cJSON *c = cJSON_AddObjectToObject(s->doc, "control");
        ok = ok && c && pt__jw_str(c, "strategy", "rule_based") &&
             pt__spec_note(s, "control: rule_based, charge sustaining, the library's default thresholds (EV launch, engine-on "
                     "power, SOC window soc_low to soc_target)");
        if (!ss_given) ok = ok && pt__spec_note(s, "stop_start true (the engine stops when it is not needed)");
    }
    if (kind != PT_CONV)
        ok = ok && pt__spec_note(s, "regenerative braking: regen_share 1, within the motor's envelope and the battery's charge "
                           "limit; friction brakes take the rest");
    if (kind != PT_BEV) ok = ok && pt__jw_bool(s->doc, "stop_start", stop_start);
    ok = ok && cJSON_AddItemToObject(s->doc, "defaults_notes", s->notes);
    if (!ok) return pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    s->notes_attached = true;
    /* the vehicle is checked here, so a message names the spec's key */
    pt_vehicle *v;
    st = pt__vehicle_build_item(&v, veh, "");
    pt_vehicle_free(v);
    return st;
}

static const pt_component_kind spec_kind = {"spec_sheet", spec_build, spec_destroy};

/* describe function for pt_check_json ("spec_sheet", lib/check_registry.c):
 * the spec sheet and the powertrain it builds are both checked. */
pt_status pt__spec_describe(char *line, size_t cap, const cJSON *doc);
pt_status pt__spec_describe(char *line, size_t cap, const cJSON *doc)
{
    spec *s;
    pt_status st = pt__component_from_item((void **)&s, &spec_kind, doc, "");
    if (st != PT_OK) return st;
    char *text = pt__json_print(s->doc, false);
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(s->doc, "vehicle"), *e = cJSON_GetObjectItemCaseSensitive(s->doc, "engine"),
                *g = cJSON_GetObjectItemCaseSensitive(cJSON_GetObjectItemCaseSensitive(s->doc, "gearbox"), "ratios");
    pt_powertrain *p = NULL;
    st = text ? pt_powertrain_new_from_json(&p, text, strlen(text)) : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
    const char *name = cJSON_GetObjectItemCaseSensitive(s->doc, "name")->valuestring;
    double mass = cJSON_GetObjectItemCaseSensitive(v, "mass_kg")->valuedouble;
    int nd = cJSON_GetArraySize(cJSON_GetObjectItemCaseSensitive(s->doc, "defaults_notes"));
    char engine[96] = "", electric[96] = "";
    if (e)
        snprintf(engine, sizeof engine, "%s %.1f kW %.3g L, ", cJSON_GetObjectItemCaseSensitive(e, "technology")->valuestring,
                 cJSON_GetObjectItemCaseSensitive(e, "rated_power_w")->valuedouble / 1000.0,
                 cJSON_GetObjectItemCaseSensitive(e, "displacement_l")->valuedouble);
    if (s->kind != PT_CONV)
        snprintf(electric, sizeof electric, "motor %.1f kW, battery %.3g kWh, ", s->motor_peak_w / 1000.0, s->battery_kwh);
    if (st == PT_OK && s->kind == PT_BEV)
        snprintf(line, cap, "spec_sheet \"%s\": bev, %.0f kg, %sreduction %.4g, %d defaults", name, mass, electric,
                 cJSON_GetArrayItem(g, 0)->valuedouble, nd);
    else if (st == PT_OK)
        snprintf(line, cap, "spec_sheet \"%s\": %s, %.0f kg, %s%s%d ratios, %d defaults", name,
                 s->kind == PT_HYBRID ? "hybrid (p2)" : "conventional", mass, engine, electric, cJSON_GetArraySize(g), nd);
    pt_powertrain_free(p);
    cJSON_free(text);
    spec_destroy(s);
    return st;
}

pt_status pt__spec_powertrain_from_item(pt_powertrain **out, const cJSON *item, const char *path)
{
    *out = NULL;
    spec *s;
    pt_status st = pt__component_from_item((void **)&s, &spec_kind, item, path);
    if (st != PT_OK) return st;
    st = pt__powertrain_from_item(out, s->doc, path);
    spec_destroy(s);
    return st;
}

/* The built document as text (the caller frees it with cJSON_free). */
static pt_status spec_text(char **out, const char *fn, const char *json, size_t len, bool pretty)
{
    *out = NULL;
    if (!json) return pt__error(PT_E_INVALID_ARG, "%s: json is NULL", fn);
    spec *s;
    pt_status st = pt__component_from_json((void **)&s, &spec_kind, json, len);
    if (st != PT_OK) return st;
    *out = pt__json_print(s->doc, pretty);
    spec_destroy(s);
    return *out ? PT_OK : pt__error(PT_E_NOMEM, "spec_sheet: out of memory");
}

pt_status pt_spec_to_powertrain_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len)
{
    if (needed) *needed = 0;
    char *text;
    pt_status st = spec_text(&text, "pt_spec_to_powertrain_json", json, len, true);
    if (st != PT_OK) return st;
    st = pt__copy_out(text, buf, cap, needed);
    cJSON_free(text);
    return st;
}

pt_status pt_powertrain_new_from_spec_json(pt_powertrain **out, const char *json, size_t len)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_powertrain_new_from_spec_json: out is NULL");
    *out = NULL;
    char *text;
    pt__warning_enter(); /* the spec's warnings and the powertrain's, together */
    pt_status st = spec_text(&text, "pt_powertrain_new_from_spec_json", json, len, false);
    if (st != PT_OK) return pt__warning_leave(st);
    st = pt_powertrain_new_from_json(out, text, strlen(text));
    cJSON_free(text);
    return pt__warning_leave(st);
}
