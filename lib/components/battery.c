/* Battery pack: Rint equivalent circuit (paper 002 eq. 11-13).
 *
 *   terminal power  P = Voc I - R I^2            (R = R_dis for I >= 0, R_chg for I < 0)
 *   current         I = (Voc - sqrt(Voc^2 - 4 R P)) / (2 R)          (eq. 11)
 *   SOC             SOC' = SOC - eta(I) I dt / (3600 Q)              (eq. 12)
 *   charge eff.     eta = 1 for I >= 0, the coulombic efficiency else (eq. 13)
 *   stored energy   E = 3600 Q ∫ Voc(SOC) dSOC
 * Pack from module values: Voc × Ns, R × Ns/Np, Q × Np (ADVISOR
 * ess_module_num / ess_cap_scale). A temperature axis (ADVISOR ESS_LI7_temp)
 * is resolved at construction by linear interpolation at temperature_c. */
#include "components/battery.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/plausibility.h"
#include "components/summary.h"
#include "core/error.h"
#include "core/json.h"
#include "core/warning.h"

/* ---- spec ------------------------------------------------------------------ */

static void spec_free(pt_battery_spec *s)
{
    free(s->soc);
    free(s->temp_axis);
    free(s->voc);
    free(s->r_dis);
    free(s->r_chg);
    free(s->capacity);
    free(s->eta_c);
    memset(s, 0, sizeof *s);
}

static size_t rows(const pt_battery_spec *s) { return s->temp_axis ? s->n_temp : 1; }

static double *dup_or_null(const double *v, size_t n, bool *ok)
{
    if (!v) return NULL;
    double *d = malloc(n * sizeof *d);
    if (!d) {
        *ok = false;
        return NULL;
    }
    memcpy(d, v, n * sizeof *d);
    return d;
}

static pt_status spec_copy(pt_battery_spec *d, const pt_battery_spec *s)
{
    bool ok = true;
    size_t nm = rows(s) * s->n_soc;
    *d = *s;
    d->soc = dup_or_null(s->soc, s->n_soc, &ok);
    d->temp_axis = dup_or_null(s->temp_axis, s->n_temp, &ok);
    d->voc = dup_or_null(s->voc, nm, &ok);
    d->r_dis = dup_or_null(s->r_dis, nm, &ok);
    d->r_chg = dup_or_null(s->r_chg, nm, &ok);
    d->capacity = dup_or_null(s->capacity, s->n_capacity, &ok);
    d->eta_c = dup_or_null(s->eta_c, s->n_eta, &ok);
    if (!ok) {
        spec_free(d);
        return pt__error(PT_E_NOMEM, "battery: out of memory");
    }
    return PT_OK;
}

/* Capacity scaling (paper 002 Sec. 2.3): Voc kept, R / f, Q × f; limits
 * that are currents or powers and the mass follow the capacity. */
static void spec_scale_capacity(pt_battery_spec *s, double f)
{
    size_t nm = rows(s) * s->n_soc;
    for (size_t i = 0; i < nm; ++i) {
        s->r_dis[i] /= f;
        s->r_chg[i] /= f;
    }
    for (size_t i = 0; i < s->n_capacity; ++i) s->capacity[i] *= f;
    s->i_dis *= f;
    s->i_chg *= f;
    s->p_dis *= f;
    s->p_chg *= f;
    s->module_mass_kg *= f;
}

/* ---- derived data -------------------------------------------------------------- */

static void battery_destroy(void *obj)
{
    pt_battery *b = obj;
    if (!b) return;
    spec_free(&b->spec);
    pt__axis_free(&b->soc);
    free(b->voc);
    free(b->rdis);
    free(b->rchg);
    free(b->ecum);
    free(b);
}

/* linear interpolation that gives the end values exactly */
static double lerp(double a, double b, double f) { return f == 0.0 ? a : (f == 1.0 ? b : a + f * (b - a)); }

/* value of a per-temperature quantity at the selected temperature */
static double at_temperature(const double *v, size_t n, size_t i, double f)
{
    return n == 1 ? v[0] : lerp(v[i], v[i + 1], f);
}

static pt_status battery_derive(pt_battery *b, const char *path)
{
    const pt_battery_spec *p = &b->spec;
    char kp[PT_JSON_PATH_MAX], a[32], c[32], got[32];
    size_t n = p->n_soc, it = 0;
    double ft = 0.0;
    if (p->temp_axis) {
        const double *t = p->temp_axis;
        if (!p->has_temperature)
            return pt__error(PT_E_SCHEMA, "%s: required key is missing (expected the temperature, C, at which to use the tables)",
                            pt__json_path(kp, path, "temperature_c"));
        if (!(p->temperature_c >= t[0] && p->temperature_c <= t[p->n_temp - 1]))
            return pt__error(PT_E_RANGE, "%s: expected a number in [%s, %s] (temperature_axis_c), got %s",
                            pt__json_path(kp, path, "temperature_c"), pt__fmt_double(a, t[0]),
                            pt__fmt_double(c, t[p->n_temp - 1]), pt__fmt_double(got, p->temperature_c));
        while (it + 2 < p->n_temp && p->temperature_c >= t[it + 1]) ++it;
        ft = (p->temperature_c - t[it]) / (t[it + 1] - t[it]);
    }
    pt_status s = pt__axis_init(&b->soc, p->soc, n, pt__json_path(kp, path, "soc"));
    if (s != PT_OK) return s;
    b->voc = malloc(n * sizeof *b->voc);
    b->rdis = malloc(n * sizeof *b->rdis);
    b->rchg = malloc(n * sizeof *b->rchg);
    b->ecum = malloc(n * sizeof *b->ecum);
    if (!b->voc || !b->rdis || !b->rchg || !b->ecum) return pt__error(PT_E_NOMEM, "battery: out of memory");
    double ns = p->modules_in_series, np = p->strings_in_parallel;
    size_t nt = rows(p);
    b->q_ah = np * at_temperature(p->capacity, p->n_capacity, it, ft);
    b->eta_c = at_temperature(p->eta_c, p->n_eta, it, ft);
    for (size_t j = 0; j < n; ++j) {
        double col_v[2], col_d[2], col_c[2];
        for (size_t k = 0; k < 2; ++k) {
            size_t r = nt == 1 ? 0 : it + k;
            col_v[k] = p->voc[r * n + j];
            col_d[k] = p->r_dis[r * n + j];
            col_c[k] = p->r_chg[r * n + j];
        }
        double w = nt == 1 ? 0.0 : ft;
        b->voc[j] = ns * lerp(col_v[0], col_v[1], w);
        b->rdis[j] = ns / np * lerp(col_d[0], col_d[1], w);
        b->rchg[j] = ns / np * lerp(col_c[0], col_c[1], w);
    }
    /* open-circuit energy, exact for piecewise-linear Voc (trapezoids) */
    b->ecum[0] = 0.0;
    for (size_t j = 1; j < n; ++j)
        b->ecum[j] = b->ecum[j - 1] + 3600.0 * b->q_ah * (p->soc[j] - p->soc[j - 1]) * 0.5 * (b->voc[j - 1] + b->voc[j]);
    b->vmin = ns * p->min_v;
    b->vmax = ns * p->max_v;
    b->idis = p->i_dis > 0.0 ? np * p->i_dis : HUGE_VAL;
    b->ichg = p->i_chg > 0.0 ? np * p->i_chg : HUGE_VAL;
    b->pdis = p->p_dis > 0.0 ? ns * np * p->p_dis : HUGE_VAL;
    b->pchg = p->p_chg > 0.0 ? ns * np * p->p_chg : HUGE_VAL;
    return PT_OK;
}

/* ---- JSON ------------------------------------------------------------------- */

static pt_status read_table(pt_jobj *o, const char *key, const pt_battery_spec *p, double **out)
{
    if (p->temp_axis)
        return pt__jmatrix(o, key, p->n_temp, "temperature_axis_c", p->n_soc, "soc", PT_GT(0.0), out);
    return pt__jvec(o, key, p->n_soc, "soc", PT_GT(0.0), out);
}

/* a number, or (with a temperature axis) one number per temperature */
static pt_status read_per_temperature(pt_jobj *o, const char *key, const pt_battery_spec *p, pt_range r, bool required,
                                      double dflt, double **out, size_t *n)
{
    *n = 1;
    const cJSON *item = pt__jobj_peek(o, key);
    if (p->temp_axis && cJSON_IsArray(item)) {
        *n = p->n_temp;
        return pt__jvec(o, key, p->n_temp, "temperature_axis_c", r, out);
    }
    *out = malloc(sizeof **out);
    if (!*out) return pt__error(PT_E_NOMEM, "battery: out of memory");
    return required ? pt__jnum(o, key, r, *out) : pt__jnum_opt(o, key, r, dflt, *out);
}

static pt_status read_spec(pt_battery_spec *p, pt_jobj *o)
{
    char path[PT_JSON_PATH_MAX], a[32], b[32];
    pt_status s = pt__jtype(o, "battery");
    if (s == PT_OK) s = pt__jaxis(o, "soc", PT_IN(0.0, 1.0), &p->soc, &p->n_soc);
    if (s == PT_OK && p->soc[0] != 0.0)
        s = pt__error(PT_E_RANGE, "%s/0: expected 0 (the axis spans SOC 0 to 1), got %s", pt__json_path(path, o->path, "soc"),
                     pt__fmt_double(a, p->soc[0]));
    if (s == PT_OK && p->soc[p->n_soc - 1] != 1.0)
        s = pt__error(PT_E_RANGE, "%s/%zu: expected 1 (the axis spans SOC 0 to 1), got %s",
                     pt__json_path(path, o->path, "soc"), p->n_soc - 1, pt__fmt_double(a, p->soc[p->n_soc - 1]));
    if (s == PT_OK && pt__jobj_peek(o, "temperature_axis_c"))
        s = pt__jaxis(o, "temperature_axis_c", PT_GT(-273.15), &p->temp_axis, &p->n_temp);
    else
        pt__jobj_take(o, "temperature_axis_c");
    if (s == PT_OK) {
        p->has_temperature = pt__jobj_peek(o, "temperature_c") != NULL;
        s = pt__jnum_opt(o, "temperature_c", PT_GT(-273.15), 25.0, &p->temperature_c);
    }
    if (s == PT_OK) s = read_table(o, "voc_v", p, &p->voc);
    if (s == PT_OK) s = read_table(o, "r_dis_ohm", p, &p->r_dis);
    if (s == PT_OK) s = read_table(o, "r_chg_ohm", p, &p->r_chg);
    if (s == PT_OK) s = read_per_temperature(o, "capacity_ah", p, PT_GT(0.0), true, 0.0, &p->capacity, &p->n_capacity);
    if (s == PT_OK)
        s = read_per_temperature(o, "coulombic_efficiency", p, PT_IN_OC(0.0, 1.0), false, 1.0, &p->eta_c, &p->n_eta);
    if (s == PT_OK) s = pt__jint_opt(o, "cells_in_series_per_module", 0, 100000, 0, &p->cells_per_module);
    if (s == PT_OK) s = pt__jint_opt(o, "modules_in_series", 1, 100000, 1, &p->modules_in_series);
    if (s == PT_OK) s = pt__jint_opt(o, "strings_in_parallel", 1, 100000, 1, &p->strings_in_parallel);
    if (s == PT_OK) s = pt__jnum_opt(o, "min_voltage_v", PT_GE(0.0), 0.0, &p->min_v);
    if (s == PT_OK) s = pt__jnum(o, "max_voltage_v", PT_GT(0.0), &p->max_v);
    if (s == PT_OK && !(p->max_v > p->min_v))
        s = pt__error(PT_E_RANGE, "%s: expected a number > %s (min_voltage_v), got %s",
                     pt__json_path(path, o->path, "max_voltage_v"), pt__fmt_double(a, p->min_v), pt__fmt_double(b, p->max_v));
    if (s == PT_OK) s = pt__jnum_opt(o, "max_discharge_current_a", PT_GT(0.0), 0.0, &p->i_dis);
    if (s == PT_OK) s = pt__jnum_opt(o, "max_charge_current_a", PT_GT(0.0), 0.0, &p->i_chg);
    if (s == PT_OK) s = pt__jnum_opt(o, "max_discharge_power_w", PT_GT(0.0), 0.0, &p->p_dis);
    if (s == PT_OK) s = pt__jnum_opt(o, "max_charge_power_w", PT_GT(0.0), 0.0, &p->p_chg);
    if (s == PT_OK) s = pt__jnum_opt(o, "soc_min", PT_IN(0.0, 1.0), 0.0, &p->soc_min);
    if (s == PT_OK) s = pt__jnum_opt(o, "soc_max", PT_IN(0.0, 1.0), 1.0, &p->soc_max);
    if (s == PT_OK && !(p->soc_max > p->soc_min))
        s = pt__error(PT_E_RANGE, "%s: expected a number > %s (soc_min), got %s", pt__json_path(path, o->path, "soc_max"),
                     pt__fmt_double(a, p->soc_min), pt__fmt_double(b, p->soc_max));
    if (s == PT_OK) s = pt__jnum_opt(o, "module_mass_kg", PT_GE(0.0), 0.0, &p->module_mass_kg);
    double f = 1.0;
    if (s == PT_OK) s = pt__jnum_opt(o, "capacity_factor", PT_GT(0.0), 1.0, &f);
    if (s == PT_OK && f != 1.0) spec_scale_capacity(p, f);
    return s;
}

static pt_status battery_build(void **out, pt_jobj *o)
{
    pt_battery *b = calloc(1, sizeof *b);
    if (!b) return pt__error(PT_E_NOMEM, "battery: out of memory");
    *out = b;
    pt_status s = read_spec(&b->spec, o);
    if (s == PT_OK) s = battery_derive(b, o->path);
    return s;
}

const pt_component_kind pt__battery_kind = {"battery", battery_build, battery_destroy};

PT_COMPONENT_JSON_CONSTRUCTORS(battery, pt__battery_kind)
PT_COMPONENT_BUILTIN_CONSTRUCTOR(battery, pt__battery_kind)

void pt_battery_free(pt_battery *battery) { battery_destroy(battery); }

static bool write_table(cJSON *r, const char *key, const pt_battery_spec *p, const double *v)
{
    if (p->temp_axis) return pt__jw_matrix(r, key, v, p->n_temp, p->n_soc);
    return pt__jw_arr(r, key, v, p->n_soc);
}

static bool write_per_temperature(cJSON *r, const char *key, const double *v, size_t n)
{
    return n == 1 ? pt__jw_num(r, key, v[0]) : pt__jw_arr(r, key, v, n);
}

pt_status pt_battery_to_json(char *buf, size_t cap, size_t *needed, const pt_battery *battery)
{
    if (needed) *needed = 0;
    if (!battery) return pt__error(PT_E_INVALID_ARG, "pt_battery_to_json: battery is NULL");
    const pt_battery_spec *p = &battery->spec;
    cJSON *r = cJSON_CreateObject();
    bool ok = r && pt__jw_str(r, "type", "battery") && pt__jw_arr(r, "soc", p->soc, p->n_soc);
    if (p->temp_axis) ok = ok && pt__jw_arr(r, "temperature_axis_c", p->temp_axis, p->n_temp);
    if (p->has_temperature) ok = ok && pt__jw_num(r, "temperature_c", p->temperature_c);
    ok = ok && write_table(r, "voc_v", p, p->voc) && write_table(r, "r_dis_ohm", p, p->r_dis) &&
         write_table(r, "r_chg_ohm", p, p->r_chg) && write_per_temperature(r, "capacity_ah", p->capacity, p->n_capacity) &&
         write_per_temperature(r, "coulombic_efficiency", p->eta_c, p->n_eta);
    if (p->cells_per_module > 0) ok = ok && pt__jw_int(r, "cells_in_series_per_module", p->cells_per_module);
    ok = ok && pt__jw_int(r, "modules_in_series", p->modules_in_series) &&
         pt__jw_int(r, "strings_in_parallel", p->strings_in_parallel) && pt__jw_num(r, "min_voltage_v", p->min_v) &&
         pt__jw_num(r, "max_voltage_v", p->max_v);
    if (p->i_dis > 0.0) ok = ok && pt__jw_num(r, "max_discharge_current_a", p->i_dis);
    if (p->i_chg > 0.0) ok = ok && pt__jw_num(r, "max_charge_current_a", p->i_chg);
    if (p->p_dis > 0.0) ok = ok && pt__jw_num(r, "max_discharge_power_w", p->p_dis);
    if (p->p_chg > 0.0) ok = ok && pt__jw_num(r, "max_charge_power_w", p->p_chg);
    ok = ok && pt__jw_num(r, "soc_min", p->soc_min) && pt__jw_num(r, "soc_max", p->soc_max) &&
         pt__jw_num(r, "module_mass_kg", p->module_mass_kg);
    return pt__json_emit(r, ok, buf, cap, needed);
}

static pt_status new_from_spec(pt_battery **out, const pt_battery *src, double capacity_factor, int32_t series)
{
    pt_battery *b = calloc(1, sizeof *b);
    if (!b) return pt__error(PT_E_NOMEM, "battery: out of memory");
    pt_status s = spec_copy(&b->spec, &src->spec);
    if (s == PT_OK) {
        if (capacity_factor != 1.0) spec_scale_capacity(&b->spec, capacity_factor);
        if (series > 0) b->spec.modules_in_series = series;
        s = battery_derive(b, "");
    }
    if (s != PT_OK) {
        battery_destroy(b);
        return s;
    }
    *out = b;
    return PT_OK;
}

pt_status pt_battery_scale_capacity(pt_battery **out, const pt_battery *battery, double factor)
{
    char a[32];
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_battery_scale_capacity: out is NULL");
    *out = NULL;
    if (!battery) return pt__error(PT_E_INVALID_ARG, "pt_battery_scale_capacity: battery is NULL");
    if (!(isfinite(factor) && factor > 0.0))
        return pt__error(PT_E_RANGE, "pt_battery_scale_capacity: factor: expected a number > 0, got %s",
                        pt__fmt_double(a, factor));
    return new_from_spec(out, battery, factor, 0);
}

pt_status pt_battery_scale_series(pt_battery **out, const pt_battery *battery, int32_t modules_in_series)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_battery_scale_series: out is NULL");
    *out = NULL;
    if (!battery) return pt__error(PT_E_INVALID_ARG, "pt_battery_scale_series: battery is NULL");
    if (modules_in_series < 1 || modules_in_series > 100000)
        return pt__error(PT_E_RANGE, "pt_battery_scale_series: modules_in_series: expected an integer in [1, 100000], got %ld",
                        (long)modules_in_series);
    return new_from_spec(out, battery, 1.0, modules_in_series);
}

/* ---- queries ------------------------------------------------------------------ */

#define NEED(cond, fn)                                                                    \
    do {                                                                                  \
        if (!(cond)) return pt__error(PT_E_INVALID_ARG, "%s: NULL argument", fn);         \
    } while (0)

pt_status pt_battery_param(double *out, const pt_battery *b, pt_battery_param_id which)
{
    NEED(out && b, "pt_battery_param");
    double v;
    const char *limit = NULL;
    switch (which) {
    case PT_BATTERY_CAPACITY_AH: v = b->q_ah; break;
    case PT_BATTERY_COULOMBIC_EFFICIENCY: v = b->eta_c; break;
    case PT_BATTERY_SOC_MIN: v = b->spec.soc_min; break;
    case PT_BATTERY_SOC_MAX: v = b->spec.soc_max; break;
    case PT_BATTERY_MIN_VOLTAGE_V: v = b->vmin; break;
    case PT_BATTERY_MAX_VOLTAGE_V: v = b->vmax; break;
    case PT_BATTERY_MAX_DISCHARGE_CURRENT_A: v = b->idis; limit = "max_discharge_current_a"; break;
    case PT_BATTERY_MAX_CHARGE_CURRENT_A: v = b->ichg; limit = "max_charge_current_a"; break;
    case PT_BATTERY_MAX_DISCHARGE_POWER_W: v = b->pdis; limit = "max_discharge_power_w"; break;
    case PT_BATTERY_MAX_CHARGE_POWER_W: v = b->pchg; limit = "max_charge_power_w"; break;
    case PT_BATTERY_MODULES_IN_SERIES: v = b->spec.modules_in_series; break;
    case PT_BATTERY_STRINGS_IN_PARALLEL: v = b->spec.strings_in_parallel; break;
    case PT_BATTERY_MASS_KG:
        v = b->spec.module_mass_kg * b->spec.modules_in_series * b->spec.strings_in_parallel;
        break;
    case PT_BATTERY_ENERGY_J: v = b->ecum[b->soc.n - 1]; break;
    default: *out = 0.0; return pt__error(PT_E_INVALID_ARG, "pt_battery_param: unknown parameter %d", (int)which);
    }
    if (limit && isinf(v)) {
        *out = 0.0;
        return pt__error(PT_E_NOT_FOUND, "battery: %s is not set", limit);
    }
    *out = v;
    return PT_OK;
}

static pt_status soc_error(double soc, long index)
{
    char a[32], at[40] = "";
    if (index >= 0) snprintf(at, sizeof at, "[%ld]", index);
    if (!isfinite(soc)) return pt__error(PT_E_RANGE, "battery: SOC%s = %s is not finite", at, pt__fmt_double(a, soc));
    return pt__error(PT_E_RANGE, "battery: SOC%s = %s is outside [0, 1]", at, pt__fmt_double(a, soc));
}

static bool soc_ok(double soc) { return soc >= 0.0 && soc <= 1.0; }

pt_status pt_battery_open_circuit(double *out_voc_v, double *out_r_dis_ohm, double *out_r_chg_ohm, const pt_battery *b,
                                  double soc)
{
    NEED(b, "pt_battery_open_circuit");
    double v, rd, rc;
    pt__battery_state(b, isnan(soc) ? 0.0 : soc, &v, &rd, &rc);
    if (out_voc_v) *out_voc_v = v;
    if (out_r_dis_ohm) *out_r_dis_ohm = rd;
    if (out_r_chg_ohm) *out_r_chg_ohm = rc;
    return soc_ok(soc) ? PT_OK : soc_error(soc, -1);
}

void pt__battery_limits_at(const pt_battery *b, double voc, double rdis, double rchg, double *pmax, double *pmin)
{
    /* discharge: P = Voc I - R I^2 rises up to I = Voc/(2R) (P = Voc^2/4R) */
    double i = voc / (2.0 * rdis);
    if (b->idis < i) i = b->idis;
    double iv = (voc - b->vmin) / rdis; /* terminal voltage stays >= vmin */
    if (iv < i) i = iv;
    if (i < 0.0) i = 0.0;
    double p = voc * i - rdis * i * i;
    *pmax = p < b->pdis ? p : b->pdis;
    /* charge: |P| = Voc |I| + R I^2 grows with |I|; bounded by vmax (always set) */
    double ic = (b->vmax - voc) / rchg;
    if (b->ichg < ic) ic = b->ichg;
    if (ic < 0.0) ic = 0.0;
    double pc = voc * ic + rchg * ic * ic;
    *pmin = -(pc < b->pchg ? pc : b->pchg);
}

void pt__battery_window_limits(const pt_battery *b, double soc, double dt, double voc, double rdis, double rchg,
                              double *pmax, double *pmin)
{
    /* the current that reaches the window's edge in dt (eq. 12-13 solved
     * for I), and its terminal power P = Voc I - R I^2 (eq. 11) */
    double q = 3600.0 * b->q_ah / dt;
    double id = (soc - b->spec.soc_min) * q;
    if (!(id > 0.0)) id = 0.0;
    if (id < voc / (2.0 * rdis)) {
        double p = voc * id - rdis * id * id;
        if (p < *pmax) *pmax = p;
    }
    double ic = (b->spec.soc_max - soc) * q / b->eta_c; /* charge current magnitude */
    if (!(ic > 0.0)) ic = 0.0;
    double pc = -(voc * ic + rchg * ic * ic);
    if (pc > *pmin) *pmin = pc;
}

/* One point of pt_battery_current(): flags and the current. */
static int32_t current_one(const pt_battery *b, double soc, double p, double *out)
{
    *out = 0.0;
    if (!isfinite(soc) || !isfinite(p)) return PT_BATTERY_FLAG_INPUT;
    int32_t f = soc_ok(soc) ? 0 : PT_BATTERY_FLAG_SOC;
    double voc, rd, rc;
    pt__battery_state(b, soc, &voc, &rd, &rc);
    double r = p >= 0.0 ? rd : rc;
    double i = pt__battery_current_rint(voc, r, p);
    *out = i;
    if (p > voc * voc / (4.0 * r)) return f | PT_BATTERY_FLAG_POWER;
    double v = voc - r * i;
    if (i > b->idis || -i > b->ichg || v < b->vmin || v > b->vmax || p > b->pdis || -p > b->pchg)
        f |= PT_BATTERY_FLAG_LIMIT;
    return f;
}

static pt_status current_error(const pt_battery *b, int32_t f, long index, double soc, double p, double i)
{
    char a[32], c[32], d[32], e[32], at[40] = "";
    if (index >= 0) snprintf(at, sizeof at, "[%ld]", index);
    if (f & PT_BATTERY_FLAG_INPUT)
        return pt__error(PT_E_RANGE, "battery: point%s (SOC = %s, power = %s W) is not finite", at, pt__fmt_double(a, soc),
                        pt__fmt_double(c, p));
    if (f & PT_BATTERY_FLAG_SOC) return soc_error(soc, index);
    double voc, rd, rc;
    pt__battery_state(b, soc, &voc, &rd, &rc);
    double r = p >= 0.0 ? rd : rc;
    if (f & PT_BATTERY_FLAG_POWER)
        return pt__error(PT_E_INFEASIBLE,
                        "battery: power%s = %s W is beyond the largest discharge power Voc^2/(4R) = %s W at SOC %s", at,
                        pt__fmt_double(a, p), pt__fmt_double(c, voc * voc / (4.0 * r)), pt__fmt_double(d, soc));
    double v = voc - r * i;
    const char *what;
    double lim, got;
    const char *unit = "A";
    if (i > b->idis) { what = "discharge current"; lim = b->idis; got = i; }
    else if (-i > b->ichg) { what = "charge current"; lim = b->ichg; got = -i; }
    else if (v < b->vmin) { what = "terminal voltage, minimum"; lim = b->vmin; got = v; unit = "V"; }
    else if (v > b->vmax) { what = "terminal voltage, maximum"; lim = b->vmax; got = v; unit = "V"; }
    else if (p > b->pdis) { what = "discharge power"; lim = b->pdis; got = p; unit = "W"; }
    else { what = "charge power"; lim = b->pchg; got = -p; unit = "W"; }
    return pt__error(PT_E_INFEASIBLE, "battery: power%s = %s W at SOC %s is beyond the %s limit (%s %s against %s %s)", at,
                    pt__fmt_double(a, p), pt__fmt_double(d, soc), what, pt__fmt_double(c, got), unit,
                    pt__fmt_double(e, lim), unit);
}

pt_status pt_battery_current(double *out_current_a, const pt_battery *b, double soc, double power_w)
{
    NEED(out_current_a && b, "pt_battery_current");
    int32_t f = current_one(b, soc, power_w, out_current_a);
    return f ? current_error(b, f, -1, soc, power_w, *out_current_a) : PT_OK;
}

pt_status pt_battery_current_array(double *out_current_a, int32_t *out_flags, const pt_battery *b, const double *soc,
                                   const double *power_w, size_t n)
{
    NEED(b && (n == 0 || (out_current_a && soc && power_w)), "pt_battery_current_array");
    size_t bad = n;
    int32_t bad_f = 0;
    for (size_t k = 0; k < n; ++k) {
        int32_t f = current_one(b, soc[k], power_w[k], &out_current_a[k]);
        if (out_flags) out_flags[k] = f;
        if (f && bad == n) {
            bad = k;
            bad_f = f;
        }
    }
    return bad == n ? PT_OK : current_error(b, bad_f, (long)bad, soc[bad], power_w[bad], out_current_a[bad]);
}

pt_status pt_battery_terminal_voltage(double *out_v, const pt_battery *b, double soc, double current_a)
{
    char a[32];
    NEED(out_v && b, "pt_battery_terminal_voltage");
    *out_v = 0.0;
    if (!isfinite(current_a))
        return pt__error(PT_E_RANGE, "battery: current = %s A is not finite", pt__fmt_double(a, current_a));
    double voc, rd, rc;
    pt__battery_state(b, isnan(soc) ? 0.0 : soc, &voc, &rd, &rc);
    *out_v = voc - (current_a >= 0.0 ? rd : rc) * current_a;
    return soc_ok(soc) ? PT_OK : soc_error(soc, -1);
}

pt_status pt_battery_terminal_voltage_array(double *out_v, const pt_battery *b, const double *soc,
                                            const double *current_a, size_t n)
{
    NEED(b && (n == 0 || (out_v && soc && current_a)), "pt_battery_terminal_voltage_array");
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        double s = soc[k], i = current_a[k], voc, rd, rc;
        bool ok = soc_ok(s) && isfinite(i);
        pt__battery_state(b, s, &voc, &rd, &rc);
        out_v[k] = isfinite(i) ? voc - (i >= 0.0 ? rd : rc) * i : 0.0;
        if (!ok && bad == n) bad = k;
    }
    if (bad == n) return PT_OK;
    char a[32];
    if (!isfinite(current_a[bad]))
        return pt__error(PT_E_RANGE, "battery: current[%zu] = %s A is not finite", bad, pt__fmt_double(a, current_a[bad]));
    return soc_error(soc[bad], (long)bad);
}

static pt_status step_error(double i, double dt, long index)
{
    char a[32], c[32], at[40] = "";
    if (index >= 0) snprintf(at, sizeof at, "[%ld]", index);
    return pt__error(PT_E_RANGE, "battery: SOC step needs a finite current and dt >= 0 with a finite product, got current%s = %s A, dt = %s s", at,
                    pt__fmt_double(a, i), pt__fmt_double(c, dt));
}

pt_status pt_battery_soc_step(double *out_dsoc, const pt_battery *b, double current_a, double dt_s)
{
    NEED(out_dsoc && b, "pt_battery_soc_step");
    *out_dsoc = 0.0;
    if (!isfinite(current_a) || !isfinite(dt_s) || dt_s < 0.0) return step_error(current_a, dt_s, -1);
    double d = pt__battery_dsoc(b, current_a, dt_s);
    if (!isfinite(d)) return step_error(current_a, dt_s, -1); /* I dt overflowed (e.g. 1e200 A for 1e200 s) */
    *out_dsoc = d;
    return PT_OK;
}

pt_status pt_battery_soc_step_array(double *out_dsoc, const pt_battery *b, const double *current_a, size_t n, double dt_s)
{
    NEED(b && (n == 0 || (out_dsoc && current_a)), "pt_battery_soc_step_array");
    if (!isfinite(dt_s) || dt_s < 0.0) {
        for (size_t k = 0; k < n; ++k) out_dsoc[k] = 0.0;
        return step_error(n ? current_a[0] : 0.0, dt_s, n ? 0 : -1);
    }
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        double i = current_a[k], d = isfinite(i) ? pt__battery_dsoc(b, i, dt_s) : (double)NAN;
        if (isfinite(d)) {
            out_dsoc[k] = d;
        } else {
            out_dsoc[k] = 0.0;
            if (bad == n) bad = k;
        }
    }
    return bad == n ? PT_OK : step_error(current_a[bad], dt_s, (long)bad);
}

pt_status pt_battery_power_limits(double *out_max_discharge_w, double *out_max_charge_w, const pt_battery *b, double soc)
{
    NEED(b, "pt_battery_power_limits");
    double voc, rd, rc, hi, lo;
    pt__battery_state(b, isnan(soc) ? 0.0 : soc, &voc, &rd, &rc);
    pt__battery_limits_at(b, voc, rd, rc, &hi, &lo);
    if (out_max_discharge_w) *out_max_discharge_w = hi;
    if (out_max_charge_w) *out_max_charge_w = lo;
    return soc_ok(soc) ? PT_OK : soc_error(soc, -1);
}

pt_status pt_battery_power_limits_array(double *out_max_discharge_w, double *out_max_charge_w, const pt_battery *b,
                                        const double *soc, size_t n)
{
    NEED(b && (n == 0 || soc), "pt_battery_power_limits_array");
    size_t bad = n;
    for (size_t k = 0; k < n; ++k) {
        double s = soc[k], voc, rd, rc, hi, lo;
        pt__battery_state(b, isnan(s) ? 0.0 : s, &voc, &rd, &rc);
        pt__battery_limits_at(b, voc, rd, rc, &hi, &lo);
        if (out_max_discharge_w) out_max_discharge_w[k] = hi;
        if (out_max_charge_w) out_max_charge_w[k] = lo;
        if (!soc_ok(s) && bad == n) bad = k;
    }
    return bad == n ? PT_OK : soc_error(soc[bad], (long)bad);
}

/* open-circuit energy from SOC 0 to s */
static double energy_to(const pt_battery *b, double s)
{
    double f;
    size_t i = pt__axis_locate(&b->soc, s, &f);
    double s0 = b->soc.v[i], v0 = b->voc[i];
    double vs = v0 + f * (b->voc[i + 1] - v0);
    return b->ecum[i] + 3600.0 * b->q_ah * (s - s0) * 0.5 * (v0 + vs);
}

pt_status pt_battery_energy(double *out_j, const pt_battery *b, double soc_from, double soc_to)
{
    NEED(out_j && b, "pt_battery_energy");
    *out_j = 0.0;
    if (!soc_ok(soc_from)) return soc_error(soc_from, -1);
    if (!soc_ok(soc_to)) return soc_error(soc_to, -1);
    *out_j = pt__battery_stored_energy_j(b, soc_from, soc_to);
    return PT_OK;
}

/* ---- check ---------------------------------------------------------------------- */

void pt__battery_summary(char *line, size_t cap, const pt_battery *b)
{
    double kwh = b->ecum[b->soc.n - 1] / 3.6e6;
    int32_t modules = b->spec.modules_in_series * b->spec.strings_in_parallel;
    /* nominal voltage: the mean open-circuit voltage over the SOC, E / Q */
    int used = snprintf(line, cap,
                        "battery (Rint%s): %ld x %ld modules, %.2f Ah, %.1f-%.1f V open circuit (nominal %.1f V), %.3f kWh",
                        b->spec.temp_axis ? ", temperature table" : "", (long)b->spec.modules_in_series,
                        (long)b->spec.strings_in_parallel, b->q_ah, b->voc[0], b->voc[b->soc.n - 1],
                        kwh * 1000.0 / b->q_ah, kwh);
    if (b->spec.module_mass_kg > 0.0 && used > 0 && (size_t)used < cap)
        snprintf(line + used, cap - (size_t)used, ", %.4g kg", b->spec.module_mass_kg * (double)modules);
}

pt_status pt__battery_describe(char *line, size_t cap, const cJSON *doc)
{
    pt_battery *b;
    pt_status s = pt__component_from_item((void **)&b, &pt__battery_kind, doc, "");
    if (s != PT_OK) return s;
    pt__battery_summary(line, cap, b);
    pt_battery_free(b);
    return PT_OK;
}

/* ---- stored energy between two SOCs (the analyses' SOC corrections) -------------- */

/* E_oc(soc_to) - E_oc(soc_from) = 3600 Q * integral of Voc(s) ds, J: the change
 * of the energy stored in the open-circuit source of the Rint model
 * (paper 002 eq. 11-13; exact for the piecewise-linear Voc: the trapezoids
 * of ecum). The SOCs are clamped to [0, 1]. */
double pt__battery_stored_energy_j(const pt_battery *b, double soc_from, double soc_to)
{
    soc_from = soc_from < 0.0 ? 0.0 : (soc_from > 1.0 ? 1.0 : soc_from);
    soc_to = soc_to < 0.0 ? 0.0 : (soc_to > 1.0 ? 1.0 : soc_to);
    return energy_to(b, soc_to) - energy_to(b, soc_from);
}

/* ---- plausibility --------------------------------------------------------- */

/* The largest cells hold about 300 Ah (LFP storage cells) and a module of a
 * few in parallel under 1000 Ah; traction packs stay below 1500 V (EVs: 400
 * or 800 V, rail and bus: 1000 V); pack energy from 0.1 kWh (a hybrid's
 * smallest: the Insight's 0.9 kWh, battery_nimh6_insight) to 1000 kWh (an
 * electric heavy truck's 900 kWh). */
#define BATTERY_MODULE_AH_MAX 1000.0
#define BATTERY_MODULE_V_MAX 1000.0
#define BATTERY_PACK_V_MAX 1500.0
#define BATTERY_PACK_KWH_MIN 0.1
#define BATTERY_PACK_KWH_MAX 1000.0

void pt__battery_plausibility(const void *obj, const cJSON *node, const char *path)
{
    (void)node;
    const pt_battery *b = obj;
    char p[PT_JSON_PATH_MAX];
    double module_ah = b->q_ah / (double)b->spec.strings_in_parallel;
    double pack_v = b->voc[b->soc.n - 1], module_v = pack_v / (double)b->spec.modules_in_series;
    double kwh = b->ecum[b->soc.n - 1] / 3.6e6;
    /* one cause per battery: a wrong capacity or voltage also skews the energy */
    if (module_ah > BATTERY_MODULE_AH_MAX)
        pt__warn(pt__json_path(p, path, "capacity_ah"), "%.6g Ah per module: mAh or Wh given as Ah?", module_ah);
    else if (module_v > BATTERY_MODULE_V_MAX)
        pt__warn(pt__json_path(p, path, "voc_v"), "%.6g V open circuit per module: mV given as V?", module_v);
    else if (pack_v > BATTERY_PACK_V_MAX)
        pt__warn(pt__json_path(p, path, "modules_in_series"), "%.6g V open circuit for the pack (%ld in series): cells counted as modules?",
                pack_v, (long)b->spec.modules_in_series);
    else if (kwh > BATTERY_PACK_KWH_MAX || kwh < BATTERY_PACK_KWH_MIN)
        pt__warn(pt__json_path(p, path, "capacity_ah"), "pack energy %.4g kWh: %s", kwh,
                kwh > BATTERY_PACK_KWH_MAX ? "Wh given as Ah, or the pack counted twice?"
                                           : "values per cell with modules_in_series missing?");
}

void pt__battery_state_(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg)
{
    pt__battery_state(b, soc, voc, rdis, rchg);
}
double pt__battery_next_soc_(const pt_battery *b, double soc, double i, double dt)
{
    return pt__battery_next_soc(b, soc, i, dt);
}

void pt__battery_window(const pt_battery *b, double *soc_lo, double *soc_hi)
{
    *soc_lo = b->spec.soc_min;
    *soc_hi = b->spec.soc_max;
}

double pt__battery_full_energy_j(const pt_battery *b) { return b->ecum[b->soc.n - 1]; }

void pt__battery_dsoc_per_amp(const pt_battery *b, double dt, double *k_dis, double *k_chg)
{
    *k_dis = -dt / (3600.0 * b->q_ah);
    *k_chg = -b->eta_c * dt / (3600.0 * b->q_ah);
}

void pt__battery_at(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg, double *pmax,
                   double *pmin)
{
    pt__battery_state(b, soc, voc, rdis, rchg);
    pt__battery_limits_at(b, *voc, *rdis, *rchg, pmax, pmin);
}

double pt__battery_capacity_ah(const pt_battery *b) { return b->q_ah; }
