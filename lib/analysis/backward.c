/* Backward (quasi-static) drive-cycle simulation (docs/models.md "Backward
 * simulation"): per step the demand and the strategy's point of the
 * architecture in a gear (lib/powertrain/candidate.c, control.c), the gear
 * (the shift policy, shift.c, or a least-cost search over the gears), the
 * misses, the battery current, SOC and energy audit of the chosen point
 * (audit.c); time series and figures. */
#include <powertrain/backward.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/battery_query.h"
#include "components/cycle.h"
#include "components/engine_query.h"
#include "components/engine_thermal.h"
#include "components/vehicle_query.h"
#include "analysis/params.h"
#include "core/error.h"
#include "core/json.h"
#include "powertrain/audit.h"
#include "powertrain/candidate.h"
#include "powertrain/model.h"

#define MISS_LIST_MAX 100
#define CS_MAX_RUNS 60
#define PT_BW_AUDIT_TOLERANCE 1e-6 /* relative residual of the energy audit (energy in vs out) */
#define CS_TOLERANCE 0.005 /* |dSOC * E_battery| below this share of the fuel energy */

struct pt_backward {
    const pt_powertrain *p;
    pt_ems ems;
    size_t steps, cap;
    double *ch; /* channel c of step k at ch[k*PT_BW_CHANNEL_COUNT + c] (a step's values together) */
    double fig[PT_BWF_FIGURE_COUNT];
    size_t miss_step[MISS_LIST_MAX];
    size_t n_miss_list;
    bool has_results;
    bool cycle_gears; /* the last run's cycle gave the gears */
    double first_limit_m; /* the last run's distance at its first energy-limited step, < 0 if none */
    double e_batt_j; /* open-circuit energy SOC 0..1 */
    double soc_lo, soc_hi;
    bool full_search; /* every gear each step (else descent from the current gear) */
    pt_cand_ctx cc;     /* constants of the step loop (candidate.h) */
    double co2;         /* g CO2 / g fuel; < 0: unknown (no fuel name, no co2_g_per_g_fuel) */
    double param[PT_BWP_COUNT];
    pt_thermal_model tm; /* the engine's thermal constants (engine_thermal.h) */
    double ftp[PT_FTP_FIGURE_COUNT];
    bool has_ftp;
    double split_fuel_g, split_dist_m, split_cold_g; /* the last run's first bag (run_setup.split) */
    pt_cycle *udds;                    /* the built-in UDDS of pt_backward_ftp75, once needed */
    bool ran_thermal;                  /* the last run simulated the engine's temperature */
};

/* How a run starts and what it splits (the FTP's bags). */
typedef struct run_setup {
    size_t steps;   /* steps to run (<= the cycle's) */
    bool thermal;   /* the engine's thermal state is simulated (else hot) */
    double temp0_c; /* its initial temperature */
    size_t split;   /* the step where a bag ends (0: none) */
} run_setup;

/* the keys of the lists (powertrain/backward.h), by id */
#define NAME_BY_ID_(e, v, name, unit, doc) [v] = name,
static const char *const channel_names[PT_BW_CH_COUNT] = {PT_BACKWARD_CHANNEL_LIST(NAME_BY_ID_)};
static const char *const figure_names[PT_BW_FIG_COUNT] = {PT_BACKWARD_FIGURE_LIST(NAME_BY_ID_)};
static const char *const ftp_names[PT_FTP_FIGURE_COUNT] = {PT_BACKWARD_FTP_LIST(NAME_BY_ID_)};
#undef NAME_BY_ID_

/* FTP-75 (40 CFR 86.115, 600.113): bag 1 is the UDDS's first 505 s. */
#define FTP_BAG1_S 505.0

const char *pt_backward_channel_name(pt_backward_channel_id c)
{
    return (unsigned)c < PT_BW_CHANNEL_COUNT ? channel_names[c] : NULL;
}

const char *pt_backward_figure_name(pt_backward_figure_id f)
{
    return (unsigned)f < PT_BWF_FIGURE_COUNT ? figure_names[f] : NULL;
}

/* CO2 per gram of fuel, complete combustion: carbon mass fraction x
 * 44.0095/12.011 (molar masses; fractions by mass: gasoline 0.866 and diesel
 * 0.862, Heywood, Internal Combustion Engine Fundamentals, 2nd ed., App. D;
 * ethanol C2H5OH 0.5214, methane/CNG CH4 0.7487, propane/LPG C3H8 0.8171,
 * hydrogen 0, from their formulas). The control's co2_g_per_g_fuel wins;
 * < 0 when neither it nor a known fuel name backs a figure. */
static double co2_factor(const pt_ems *e, const pt_engine *eng)
{
    static const struct { const char *name; double carbon; } fuels[] = {
        {"diesel", 0.862}, {"gasoline", 0.866}, {"petrol", 0.866}, {"ethanol", 0.5214},
        {"natural gas", 0.7487}, {"cng", 0.7487}, {"methane", 0.7487}, {"lpg", 0.8171},
        {"propane", 0.8171}, {"hydrogen", 0.0}}; /* the whole name, case aside: a blend is not one of them */
    if (e->co2_factor > 0.0) return e->co2_factor;
    const char *name = eng ? pt__engine_fuel_name(eng) : NULL;
    if (!name) return -1.0;
    char f[32];
    size_t i = 0;
    for (; name[i] && i < sizeof f - 1; ++i) {
        char ch = name[i];
        f[i] = (char)(ch >= 'A' && ch <= 'Z' ? ch - 'A' + 'a' : ch);
    }
    f[i] = 0;
    for (size_t k = 0; k < sizeof fuels / sizeof *fuels; ++k)
        if (strcmp(f, fuels[k].name) == 0) return fuels[k].carbon * (44.0095 / 12.011);
    return -1.0;
}

/* CO2 figures are backed by data: the fuel's name or the control's factor. */
static bool has_co2(const pt_backward *s) { return !s->p->engine || s->co2 >= 0.0; }

pt_status pt_backward_new(pt_backward **out, const pt_powertrain *p)
{
    if (out) *out = NULL;
    if (!out || !p) return pt__error(PT_E_INVALID_ARG, "pt_backward_new: NULL argument");
    if (pt__powertrain_speed_coupled(p))
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_new: the rule-based backward simulation does not handle the "
                                          "planetary (speed-coupled) architecture yet; its energy management is the DP "
                                          "(pt_dpmodel)");
    pt_backward *s = calloc(1, sizeof *s);
    if (!s) return pt__error(PT_E_NOMEM, "pt_backward_new: out of memory");
    s->p = p;
    s->ems = p->strategy;
    s->full_search = !s->ems.gear_descent;
    pt__cand_init(&s->cc, p, &s->ems);
    s->co2 = p->engine ? co2_factor(&s->ems, p->engine) : 0.0;
    const pt_param_table *pt = pt__param_table_of(PT_FAMILY_BACKWARD_PARAM);
    for (size_t k = 0; k < pt->n; ++k) s->param[pt->entries[k].id] = pt->entries[k].def; /* the list's defaults */
    if (p->engine) pt__thermal_prepare(&s->tm, &s->ems.thermal, p->engine);
    if (p->battery) {
        s->e_batt_j = pt__battery_full_energy_j(p->battery);
        pt__battery_window(p->battery, &s->soc_lo, &s->soc_hi);
    }
    *out = s;
    return PT_OK;
}

void pt_backward_free(pt_backward *s)
{
    if (!s) return;
    pt_cycle_free(s->udds);
    free(s->ch);
    free(s);
}

/* ---- gear choice ------------------------------------------------------------ */

/* Descent over the gears from the current one: try each neighbour, walk on
 * in a direction while the cost falls (the cost over the gears is
 * unimodal in practice: engine and motor efficiency against speed). false
 * if the current gear's point is not feasible (the caller searches all). */
static bool local_search(const pt_backward *s, const pt_demand *x, pt_ems_state *st, int g0, unsigned skip,
                         pt_cand *best)
{
    int n = pt__powertrain_gears(s->p);
    while (g0 < n && (skip >> g0 & 1u)) ++g0;
    if (g0 >= n) return false;
    pt__cand_gear(&s->cc, x, st, g0, best);
    if (best->reason || best->tier) return false;
    for (int dir = -1; dir <= 1; dir += 2) {
        for (int g = g0 + dir; g >= 0 && g < n; g += dir) {
            if (skip >> g & 1u) continue;
            pt_cand c;
            pt__cand_gear(&s->cc, x, st, g, &c);
            if (c.reason || !pt__cand_better(&c, best)) break;
            *best = c;
        }
        if (best->g != g0) break; /* improved downwards: no need to look up */
    }
    return true;
}

/* The gear of the shift policy (pt__powertrain_next_gear, shared with the
 * forward simulation; load = demand force / full-load force in the current
 * gear) and the strategy's point there; when that gear cannot meet the step,
 * the nearest gear that can (a forced shift: the lower one first, as a
 * kick-down). *best gets the point; false if no gear meets the step. */
static bool policy_gear(const pt_backward *s, const pt_demand *x, pt_ems_state *st, int g0, double time_in_gear,
                        pt_drive_mode strong, pt_cand **best, pt_cand **spare)
{
    const pt_powertrain *p = s->p;
    int32_t lim;
    double fmax = pt__powertrain_max_force(p, strong, g0, x->v, &lim);
    double load = fmax > 0.0 ? x->t / p->radius / fmax : 1.0;
    int g = pt__powertrain_next_gear(p, g0, x->v, load, time_in_gear);
    pt__cand_gear(&s->cc, x, st, g, *best);
    if (!(*best)->reason) return true;
    int n = pt__powertrain_gears(p);
    for (int d = 1; d < n; ++d) {
        for (int k = -1; k <= 1; k += 2) {
            int h = g + k * d;
            if (h < 0 || h >= n) continue;
            pt__cand_gear(&s->cc, x, st, h, *spare);
            if ((*spare)->reason) continue;
            pt_cand *t = *best;
            *best = *spare;
            *spare = t;
            return true;
        }
    }
    return false;
}

/* ---- the run ------------------------------------------------------------------ */

static pt_status reserve(pt_backward *s, size_t steps)
{
    if (steps > s->cap) {
        double *ch = malloc(sizeof(double) * PT_BW_CHANNEL_COUNT * steps);
        if (!ch) return pt__error(PT_E_NOMEM, "pt_backward_run: out of memory for %zu steps", steps);
        free(s->ch);
        s->ch = ch;
        s->cap = steps;
    }
    s->steps = steps;
    return PT_OK;
}

/* What a run accumulates over its steps. */
typedef struct run_acc {
    pt_audit A;
    double dist, shares[7], ev_range, cd_dist, max_short, time_in_gear;
    double first_limit; /* distance at the first energy-limited step, < 0 if none */
    size_t misses, starts, battery_limited, energy_limited;
    int prev_g;
    bool prev_on;
    /* the engine's thermal state */
    double temp_c, cold_fuel_g, warmup_s, decay; /* decay: of one step (engine_thermal.h) */
    pt_thermal_flows heat;
    /* at the split step: fuel energy (J, starts not yet), starts, distance */
    double split_fuel_j, split_starts, split_dist, split_cold;
} run_acc;

/* The gear index the cycle prescribes at step k (or, at standstill under
 * least_fuel, the current one), -1 when the run chooses. */
static int fixed_gear(const pt_backward *s, const pt_cycle *cy, size_t k, const pt_demand *x, int prev_g)
{
    int32_t cg = pt__cycle_gear_at(cy, k);
    if (cg >= 1) return cg - 1;
    return x->standstill && s->ems.least_fuel_gears ? prev_g : -1;
}

/* least_fuel: the feasible point of least cost over the gears (descent
 * from the current gear, or every gear: the current one first, it keeps a
 * tie). *best and *c are swapped, never copied. */
static bool least_cost_gear(const pt_backward *s, const pt_demand *x, pt_ems_state *es, int prev_g, pt_cand **best,
                            pt_cand **c)
{
    unsigned skip = pt__cand_prescreen(&s->cc, x);
    bool found = s->full_search ? false : local_search(s, x, es, prev_g, skip, *best);
    if (found) return true;
    int ngears = pt__powertrain_gears(s->p);
    for (int j = 0; j < ngears; ++j) {
        int g = j == 0 ? prev_g : (j <= prev_g ? j - 1 : j);
        if (skip >> g & 1u) continue;
        pt__cand_gear(&s->cc, x, es, g, *c);
        if ((*c)->reason) continue;
        if (!found || pt__cand_better(*c, *best)) {
            pt_cand *t = *best;
            *best = *c;
            *c = t;
        }
        found = true;
    }
    return found;
}

/* A step no gear meets: the gear of the largest full-load force (the fixed
 * one if given), the strategy's point there or, when the battery cannot
 * supply it, the share it can; the shortfall force and the speed the
 * vehicle reaches from the previous sample. Returns the pt_op_reason. */
static int miss_point(pt_backward *s, const pt_cycle *cy, size_t k, const pt_demand *x, pt_ems_state *es,
                      int fixed, pt_drive_mode strong, double grade, run_acc *r, pt_cand *best, double *short_f,
                      double *achieved)
{
    const pt_powertrain *p = s->p;
    int gmax = fixed >= 0 ? fixed : 0, ngears = pt__powertrain_gears(p);
    double fbest = -1.0;
    for (int g = 0; g < ngears; ++g) {
        if (fixed >= 0 && g != fixed) continue;
        int32_t lim;
        double f = pt__powertrain_max_force(p, strong, g, x->v, &lim);
        if (f > fbest) {
            fbest = f;
            gmax = g;
        }
    }
    pt__cand_gear(&s->cc, x, es, gmax, best);
    int reason = best->reason ? best->reason : PT_OP_CONTROL_RANGE;
    double fd = x->t / p->radius;
    if (p->battery && best->pb > x->pmax) { /* the battery cannot supply the step: deliver what it can */
        double share = pt__cand_battery_limited(&s->cc, x, gmax, best);
        if (fbest > share * fd) fbest = share * fd > 0.0 ? share * fd : 0.0;
        reason = PT_OP_BATTERY_LIMIT;
        ++r->battery_limited;
        if (x->window_binds) {
            ++r->energy_limited;
            if (r->first_limit < 0.0) r->first_limit = r->dist;
        }
    }
    *short_f = fd > fbest ? fd - fbest : 0.0;
    double reach = cy->speed_m_s[k] + pt__vehicle_accel_(p->vehicle, fbest, x->v, grade) * cy->dt_s;
    if (reach < *achieved) *achieved = reach > 0.0 ? reach : 0.0;
    if (*short_f > r->max_short) r->max_short = *short_f;
    if (s->n_miss_list < MISS_LIST_MAX) s->miss_step[s->n_miss_list++] = k;
    ++r->misses;
    return reason;
}

/* The channels of step k (col: its PT_BW_CHANNEL_COUNT values). */
static void write_channels(double *col, const pt_backward *s, const pt_cycle *cy, size_t k, const pt_demand *x,
                           double a, const pt_cand *best, double short_f, double achieved, int reason, double dist)
{
    const pt_op *op = &best->op;
    double tm = op->v[PT_OP_MOTOR_TORQUE], wm = op->v[PT_OP_MOTOR_SPEED], pel = op->v[PT_OP_MOTOR_POWER];
    double pm = tm * wm, eff = 0.0;
    if (pm > 0.0 && pel > 0.0) eff = pm / pel;
    else if (pm < 0.0 && pel < 0.0) eff = pel / pm;
    double radius = s->p->radius;
    col[PT_BW_TIME] = cy->time_s[k];
    col[PT_BW_SPEED] = x->v;
    col[PT_BW_ACCEL] = a;
    col[PT_BW_DEMAND_FORCE] = x->t / radius;
    col[PT_BW_DEMAND_POWER] = x->p_wheel;
    col[PT_BW_GEAR] = best->g + 1;
    col[PT_BW_CONTROL] = best->u;
    col[PT_BW_ENGINE_SPEED] = op->v[PT_OP_ENGINE_SPEED];
    col[PT_BW_ENGINE_TORQUE] = op->v[PT_OP_ENGINE_TORQUE];
    col[PT_BW_FUEL_RATE] = op->v[PT_OP_FUEL_RATE];
    col[PT_BW_ENGINE_ON] = op->v[PT_OP_ENGINE_ON] > 0.5;
    col[PT_BW_MOTOR_SPEED] = wm;
    col[PT_BW_MOTOR_TORQUE] = tm;
    col[PT_BW_MOTOR_EFFICIENCY] = eff;
    col[PT_BW_MOTOR_POWER] = pel;
    col[PT_BW_GENERATOR_POWER] = op->v[PT_OP_GENERATOR_POWER];
    col[PT_BW_BATTERY_CURRENT] = best->i;
    col[PT_BW_BATTERY_POWER] = best->pb;
    col[PT_BW_SOC] = x->soc;
    col[PT_BW_MODE] = (int)op->v[PT_OP_MODE];
    col[PT_BW_BRAKE_FORCE] = op->v[PT_OP_BRAKE_TORQUE] / radius;
    col[PT_BW_CLUTCH_LOSS] = op->v[PT_OP_CLUTCH_LOSS];
    col[PT_BW_SHORTFALL_FORCE] = short_f;
    col[PT_BW_ACHIEVED_SPEED] = achieved;
    col[PT_BW_INFEASIBLE] = reason;
    col[PT_BW_DISTANCE] = dist;
}

/* The engine's thermal state over step k (from the run's start, t0_s) at
 * the chosen point: the cold engine's added fuel goes into the point's
 * fuel rate (the audit counts it as engine loss), then the heat balance
 * advances the temperature (engine_thermal.h). */
static void thermal_step(const pt_backward *s, double t0_s, double dt, pt_cand *best, run_acc *r)
{
    pt_op *op = &best->op;
    bool on = op->v[PT_OP_ENGINE_ON] > 0.5;
    double w = op->v[PT_OP_ENGINE_SPEED], te = op->v[PT_OP_ENGINE_TORQUE];
    double extra = on ? pt__thermal_extra_fuel(&s->tm, s->p->engine, r->temp_c, w, te, op->v[PT_OP_FUEL_RATE]) : 0.0;
    op->v[PT_OP_FUEL_RATE] += extra;
    r->cold_fuel_g += extra * dt;
    double q = pt__thermal_heat_in(&s->tm, on, w, te, op->v[PT_OP_FUEL_RATE]);
    bool cold = r->temp_c < s->tm.t_open_c;
    pt__thermal_step(&s->tm, q, s->param[PT_BWP_AMBIENT_C], dt, r->decay, &r->temp_c, &r->heat);
    if (cold && r->warmup_s < 0.0 && r->temp_c >= s->tm.t_open_c) r->warmup_s = t0_s + dt;
}

/* One step k: demand, gear, point, the run's counts and audit, channels;
 * returns the SOC after it. */
static double run_step(pt_backward *s, const pt_cycle *cy, size_t k, double soc, pt_ems_state *es,
                       pt_drive_mode strong, const run_setup *su, run_acc *r)
{
    double dt = cy->dt_s, v, a, grade;
    pt__cycle_step_values(cy, k, &v, &a, &grade);
    pt_demand x;
    /* a tracked vehicle's turns and terrain as the DP takes them */
    pt__cand_demand(&s->cc, &x, es, v, a, grade, pt__cycle_turn_radius_at(cy, k), pt__cycle_terrain_at(cy, k), soc, dt);
    int fixed = fixed_gear(s, cy, k, &x, r->prev_g);
    pt_cand cb[2], *best = &cb[0], *c = &cb[1]; /* swapped, never copied */
    bool found;
    if (fixed >= 0) {
        pt__cand_gear(&s->cc, &x, es, fixed, best);
        found = best->reason == 0;
    } else if (!s->ems.least_fuel_gears) {
        found = policy_gear(s, &x, es, r->prev_g, r->time_in_gear, strong, &best, &c);
    } else {
        found = least_cost_gear(s, &x, es, r->prev_g, &best, &c);
    }
    double short_f = 0.0, achieved = cy->speed_m_s[k + 1];
    int reason = found ? 0 : miss_point(s, cy, k, &x, es, fixed, strong, grade, r, best, &short_f, &achieved);
    double temp_start = s->p->engine ? (su->thermal ? r->temp_c : s->tm.t_open_c) : 0.0;
    if (su->thermal) thermal_step(s, (double)k * dt, dt, best, r);
    double soc_next = pt__audit_commit(&r->A, &s->cc, &x, best, dt);
    bool on = best->op.v[PT_OP_ENGINE_ON] > 0.5;
    if (on && !r->prev_on) {
        ++r->starts;
        if (r->ev_range < 0.0) r->ev_range = r->dist;
    }
    r->prev_on = on;
    r->time_in_gear = best->g == r->prev_g ? r->time_in_gear + dt : dt; /* this step was driven in it */
    r->prev_g = best->g;
    double step_dist = x.v * dt;
    if (pt__ems_depleting(&s->ems, es)) r->cd_dist += step_dist;
    r->dist += step_dist;
    int mode = (int)best->op.v[PT_OP_MODE];
    if (mode >= 0 && mode < 7) r->shares[mode] += dt;
    write_channels(s->ch + k * PT_BW_CHANNEL_COUNT, s, cy, k, &x, a, best, short_f, achieved, reason, r->dist);
    s->ch[k * PT_BW_CHANNEL_COUNT + PT_BW_ENGINE_TEMP] = temp_start;
    return soc_next;
}

/* The engine's thermal figures of a run (hot: at the thermostat, no flows). */
static void thermal_figures(pt_backward *s, const run_setup *su, const run_acc *r)
{
    double *F = s->fig;
    if (!s->p->engine) return;
    F[PT_BWF_ENGINE_TEMP_INITIAL_C] = su->thermal ? su->temp0_c : s->tm.t_open_c;
    F[PT_BWF_ENGINE_TEMP_FINAL_C] = su->thermal ? r->temp_c : s->tm.t_open_c;
    F[PT_BWF_ENGINE_WARMUP_S] = su->thermal ? r->warmup_s : 0.0;
    F[PT_BWF_ENGINE_COLD_FUEL_G] = r->cold_fuel_g;
    F[PT_BWF_ENGINE_HEAT_IN_J] = r->heat.in;
    F[PT_BWF_ENGINE_HEAT_STORED_J] = r->heat.stored;
    F[PT_BWF_ENGINE_HEAT_AMBIENT_J] = r->heat.ambient;
    F[PT_BWF_ENGINE_HEAT_RADIATOR_J] = r->heat.radiator;
}

/* The figures of a run of n steps from soc0 to soc. */
static void write_figures(pt_backward *s, run_acc *r, size_t n, double dt, double soc0, double soc)
{
    const pt_powertrain *p = s->p;
    const pt_engine *eng = p->engine;
    double *F = s->fig;
    pt_audit *A = &r->A;
    pt__audit_starts(A, p, (double)r->starts);
    double lhv = eng ? pt__engine_lhv_j_g(eng) : 0.0, density = eng ? pt__engine_density_g_l(eng) : 0.0;
    double fuel_g = eng ? A->fuel / lhv : 0.0;
    double dist = r->dist, km = dist / 1000.0;
    F[PT_BWF_DISTANCE_M] = dist;
    F[PT_BWF_DURATION_S] = (double)n * dt;
    F[PT_BWF_FUEL_G] = fuel_g;
    F[PT_BWF_FUEL_KG] = fuel_g / 1000.0;
    F[PT_BWF_FUEL_L_PER_100KM] = eng && km > 0.0 ? fuel_g / density / km * 100.0 : 0.0;
    F[PT_BWF_CO2_FACTOR] = s->co2 > 0.0 ? s->co2 : 0.0; /* read through has_co2() */
    F[PT_BWF_CO2_G_PER_KM] = km > 0.0 ? fuel_g * F[PT_BWF_CO2_FACTOR] / km : 0.0;
    double e_term = A->chem - A->battery; /* net terminal energy */
    bool bat = p->battery != NULL;
    F[PT_BWF_ELECTRIC_KWH_PER_100KM] = bat && km > 0.0 ? e_term / 3.6e6 / km * 100.0 : 0.0;
    F[PT_BWF_SOC_INITIAL] = bat ? soc0 : 0.0;
    F[PT_BWF_SOC_FINAL] = bat ? soc : 0.0;
    /* SOC correction (SAE J1711's net energy change, Guzzella & Sciarretta
     * §7.3): the change of the battery's stored (open-circuit) energy
     * dE = 3600 Q * integral of Voc over [SOC_0, SOC_N], as fuel at the
     * reference efficiency (the run's mean engine efficiency unless given):
     * m_corr = m - dE / (eta LHV). Stored, not chemical, energy: the
     * coulombic loss of charging is not charge. */
    double eta_ref = s->ems.soc_correction_eff;
    if (!(eta_ref > 0.0)) eta_ref = A->fuel > 0.0 && A->shaft > 0.0 ? A->shaft / A->fuel : 0.3;
    double d_stored = 0.0;
    if (bat) pt_battery_energy(&d_stored, p->battery, soc0, soc);
    double corr = eng && bat ? -d_stored / (eta_ref * lhv) : 0.0;
    F[PT_BWF_FUEL_CORRECTED_G] = fuel_g + corr;
    F[PT_BWF_FUEL_CORRECTED_L_PER_100KM] = eng && km > 0.0 ? (fuel_g + corr) / density / km * 100.0 : 0.0;
    F[PT_BWF_ENGINE_STARTS] = (double)r->starts;
    F[PT_BWF_MISSES] = (double)r->misses;
    F[PT_BWF_BATTERY_LIMITED] = (double)r->battery_limited;
    F[PT_BWF_ENERGY_LIMITED] = (double)r->energy_limited;
    s->first_limit_m = r->first_limit;
    F[PT_BWF_MAX_SHORTFALL_N] = r->max_short;
    F[PT_BWF_CS_ITERATIONS] = 1;
    F[PT_BWF_ELECTRIC_RANGE_M] = r->ev_range < 0.0 ? dist : r->ev_range;
    F[PT_BWF_CD_DISTANCE_M] = r->cd_dist;
    double dur = (double)n * dt;
    for (int m = 0; m < 7; ++m) F[PT_BWF_SHARE_STANDSTILL + m] = dur > 0.0 ? r->shares[m] / dur : 0.0;
    const double audit_j[] = {A->traction, A->braking, A->gearbox, A->coupler, A->motor, A->generator, A->battery,
                              A->clutch, A->brakes, A->fuel - A->shaft, A->accessories, A->inertia, A->fuel,
                              A->start, A->chem, A->stored, A->coulombic};
    for (int f = PT_BWF_WHEEL_TRACTION_J; f <= PT_BWF_LOSS_COULOMBIC_J; ++f) F[f] = audit_j[f - PT_BWF_WHEEL_TRACTION_J];
    F[PT_BWF_AUDIT_RESIDUAL_J] = pt__audit_residual(A, &F[PT_BWF_AUDIT_REL_ERROR]);
}

static pt_status run_with(pt_backward *s, const pt_cycle *cy, double soc0, const run_setup *su)
{
    size_t n = su->steps;
    pt_status st = reserve(s, n);
    if (st != PT_OK) return st;
    memset(s->fig, 0, sizeof s->fig);
    s->n_miss_list = 0;
    s->cycle_gears = cy->gear != NULL;
    run_acc r;
    memset(&r, 0, sizeof r);
    r.ev_range = -1.0;
    r.first_limit = -1.0;
    r.temp_c = su->temp0_c;
    r.decay = su->thermal ? pt__thermal_decay(&s->tm, cy->dt_s) : 1.0;
    r.warmup_s = su->thermal && su->temp0_c < s->tm.t_open_c ? -1.0 : 0.0;
    pt_ems_state es;
    pt__ems_start(&s->ems, &es, soc0);
    pt_drive_mode strong = pt__powertrain_strongest_mode(s->p);
    double soc = soc0;
    for (size_t k = 0; k < n; ++k) {
        if (k == su->split) {
            r.split_fuel_j = r.A.fuel;
            r.split_starts = (double)r.starts;
            r.split_dist = r.dist;
            r.split_cold = r.cold_fuel_g;
        }
        soc = run_step(s, cy, k, soc, &es, strong, su, &r);
    }
    write_figures(s, &r, n, cy->dt_s, soc0, soc);
    /* the audit closes to rounding for every legal input (inputs are bounded:
     * ratios, inertias, speeds); a run that breaks it gives no results */
    double rel = s->fig[PT_BWF_AUDIT_REL_ERROR];
    if (!(rel <= PT_BW_AUDIT_TOLERANCE)) {
        char a[32];
        s->has_results = false;
        return pt__error(PT_E_INTERNAL, "pt_backward_run: the energy audit does not close (relative error %s, "
                         "tolerance 1e-6): no results; please report the vehicle and cycle", pt__fmt_double(a, rel));
    }
    thermal_figures(s, su, &r);
    s->ran_thermal = su->thermal;
    if (su->split) { /* the first bag's fuel (g, its starts included) and distance, for pt_backward_ftp75 */
        double lhv = pt__engine_lhv_j_g(s->p->engine);
        pt_audit split = {0};
        split.fuel = r.split_fuel_j;
        pt__audit_starts(&split, s->p, r.split_starts);
        s->split_fuel_g = split.fuel / lhv;
        s->split_dist_m = r.split_dist;
        s->split_cold_g = r.split_cold;
    }
    s->has_results = true;
    return PT_OK;
}

/* A run of the whole cycle as the parameters set it. */
static pt_status run_once(pt_backward *s, const pt_cycle *cy, double soc0)
{
    run_setup su = {pt__cycle_steps(cy), s->p->engine && s->param[PT_BWP_ENGINE_THERMAL] > 0.5,
                    s->param[PT_BWP_ENGINE_TEMP_INITIAL_C], 0};
    return run_with(s, cy, soc0, &su);
}

/* The initial SOC within the battery's window (a run never leaves it, and
 * would otherwise start with energy no current delivered). */
static pt_status soc0_in_window(const pt_backward *s, const char *fn, double soc0)
{
    char a[32], b[32], c[32];
    if (!s->p->battery || (soc0 >= s->soc_lo && soc0 <= s->soc_hi)) return PT_OK;
    return pt__error(PT_E_RANGE, "%s: soc0 = %s is outside the battery's window [soc_min %s, soc_max %s]", fn,
                    pt__fmt_double(a, soc0), pt__fmt_double(b, s->soc_lo), pt__fmt_double(c, s->soc_hi));
}

pt_status pt_backward_run(pt_backward *s, const pt_cycle *cy, double soc0, int32_t flags)
{
    char a[32];
    if (!s || !cy) return pt__error(PT_E_INVALID_ARG, "pt_backward_run: NULL argument");
    if (flags & ~(int32_t)PT_BACKWARD_CHARGE_SUSTAINING)
        return pt__error(PT_E_INVALID_ARG, "pt_backward_run: unknown flags %d", (int)flags);
    if (!(soc0 <= 1.0) || !isfinite(soc0))
        return pt__error(PT_E_RANGE, "pt_backward_run: soc0 = %s: expected a number in [0, 1] (or < 0 for the default)",
                        pt__fmt_double(a, soc0));
    const pt_powertrain *p = s->p;
    bool cs = flags & PT_BACKWARD_CHARGE_SUSTAINING;
    if (cs && !(p->engine && p->battery))
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_run: charge-sustaining needs a hybrid (an engine and a battery)");
    for (size_t k = 0; cy->gear && k + 1 < cy->n; ++k)
        if (cy->gear[k] > pt__powertrain_gears(p))
            return pt__error(PT_E_RANGE, "pt_backward_run: the cycle's gear %d at sample %zu is outside [0, %d]",
                            (int)cy->gear[k], k, pt__powertrain_gears(p));
    s->has_results = false;
    s->has_ftp = false;
    if (soc0 < 0.0) soc0 = p->battery ? pt__ems_default_soc0(&s->ems, s->soc_lo, s->soc_hi) : 0.0;
    pt_status st0 = soc0_in_window(s, "pt_backward_run", soc0);
    if (st0 != PT_OK) return st0;
    if (!cs) return run_once(s, cy, soc0);
    /* charge sustaining: fixed point soc0 <- soc_final until bracketed, then false position */
    double x = soc0, lo = -1.0, hi = -1.0, flo = 0.0, fhi = 0.0;
    for (int it = 1; it <= CS_MAX_RUNS; ++it) {
        pt_status st = run_once(s, cy, x);
        if (st != PT_OK) return st;
        s->fig[PT_BWF_CS_ITERATIONS] = it;
        double f = s->fig[PT_BWF_SOC_FINAL] - x;
        if (fabs(f * s->e_batt_j) < CS_TOLERANCE * s->fig[PT_BWF_FUEL_ENERGY_J]) return PT_OK;
        if (f > 0.0) {
            lo = x;
            flo = f;
        } else {
            hi = x;
            fhi = f;
        }
        double nx;
        if (lo >= 0.0 && hi >= 0.0) {
            nx = lo - flo * (hi - lo) / (fhi - flo);
            if (!(nx > fmin(lo, hi) && nx < fmax(lo, hi)) || it % 3 == 0) nx = 0.5 * (lo + hi);
        } else {
            nx = s->fig[PT_BWF_SOC_FINAL];
        }
        if (nx < s->soc_lo) nx = s->soc_lo;
        if (nx > s->soc_hi) nx = s->soc_hi;
        if (nx == x) break;
        x = nx;
    }
    return pt__error(PT_E_INFEASIBLE,
                    "pt_backward_run: charge-sustaining iteration did not converge in %d runs (last SOC %s -> %s)",
                    (int)s->fig[PT_BWF_CS_ITERATIONS], pt__fmt_double(a, x),
                    pt__fmt_double((char[32]){0}, s->fig[PT_BWF_SOC_FINAL]));
}

pt_status pt_backward_range(double *out_range_m, int32_t *out_cycles, pt_backward *s, const pt_cycle *cy,
                            double soc0)
{
    char a[32];
    if (out_range_m) *out_range_m = 0.0;
    if (out_cycles) *out_cycles = 0;
    if (!out_range_m || !s || !cy) return pt__error(PT_E_INVALID_ARG, "pt_backward_range: NULL argument");
    const pt_powertrain *p = s->p;
    if (p->engine || !p->battery)
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_range: the range is that of a battery electric vehicle "
                                          "(architecture \"bev\"), not of \"%s\"", pt__powertrain_arch_name(p));
    if (!(soc0 <= 1.0) || !isfinite(soc0))
        return pt__error(PT_E_RANGE, "pt_backward_range: soc0 = %s: expected a number in [0, 1] (or < 0 for the default)",
                        pt__fmt_double(a, soc0));
    if (soc0 < 0.0) soc0 = pt__ems_default_soc0(&s->ems, s->soc_lo, s->soc_hi);
    pt_status st0 = soc0_in_window(s, "pt_backward_range", soc0);
    if (st0 != PT_OK) return st0;
    s->has_results = false;
    s->has_ftp = false;
    double before = 0.0, soc = soc0;
    for (int32_t k = 1; k <= PT_BACKWARD_RANGE_MAX_CYCLES; ++k) {
        pt_status st = run_once(s, cy, soc);
        if (st != PT_OK) return st;
        if (out_cycles) *out_cycles = k;
        if (s->first_limit_m >= 0.0) {
            *out_range_m = before + s->first_limit_m;
            return PT_OK;
        }
        double next = s->fig[PT_BWF_SOC_FINAL];
        if (!(next < soc))
            return pt__error(PT_E_INFEASIBLE, "pt_backward_range: the cycle does not deplete the battery (SOC %s -> %s "
                                             "over one repetition)", pt__fmt_double(a, soc),
                            pt__fmt_double((char[32]){0}, next));
        before += s->fig[PT_BWF_DISTANCE_M];
        soc = next;
    }
    return pt__error(PT_E_LIMIT, "pt_backward_range: the battery was not depleted within %d repetitions of the cycle",
                    PT_BACKWARD_RANGE_MAX_CYCLES);
}

/* ---- parameters ------------------------------------------------------------------ */

const char *pt_backward_param_name(pt_backward_param prm)
{
    return pt__param_key(PT_FAMILY_BACKWARD_PARAM, prm);
}

pt_status pt_backward_set_param(pt_backward *s, pt_backward_param prm, double value)
{
    /* the bounds of PT_BACKWARD_PARAM_LIST */
    const pt_param_info *pi = pt__param_find(pt__param_table_of(PT_FAMILY_BACKWARD_PARAM), prm);
    char a[32], b[32], c[32];
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_backward_set_param: NULL argument");
    if (!pi) return pt__error(PT_E_NOT_FOUND, "pt_backward_set_param: unknown parameter %d", (int)prm);
    if (prm == PT_BWP_ENGINE_THERMAL && !(value == 0.0 || value == 1.0))
        return pt__error(PT_E_RANGE, "pt_backward_set_param: engine_thermal = %s: expected 0 (hot) or 1 (from the "
                                    "initial temperature)", pt__fmt_double(a, value));
    if (pt__param_check(pt__param_table_of(PT_FAMILY_BACKWARD_PARAM), pi, value) != PT_OK)
        return pt__error(PT_E_RANGE, "pt_backward_set_param: %s = %s: expected a number in [%s, %s]", pi->name,
                        pt__fmt_double(a, value), pt__fmt_double(b, pi->lo), pt__fmt_double(c, pi->hi));
    s->param[prm] = value;
    return PT_OK;
}

pt_status pt_backward_get_param(double *out, const pt_backward *s, pt_backward_param prm)
{
    if (out) *out = 0.0;
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_backward_get_param: NULL argument");
    if (!pt__param_find(pt__param_table_of(PT_FAMILY_BACKWARD_PARAM), prm))
        return pt__error(PT_E_NOT_FOUND, "pt_backward_get_param: unknown parameter %d", (int)prm);
    *out = s->param[prm];
    return PT_OK;
}

/* ---- the FTP-75 ------------------------------------------------------------------ */

/* EPA's composite per distance (40 CFR 600.113): 0.43 of the cold-start
 * bags 1 + 2, 0.57 of the hot-start bags 3 + 2, each per its distance. */
static double ftp_weighted(double y1, double y2, double y3, double d1, double d2, double d3)
{
    return 0.43 * (y1 + y2) / (d1 + d2) + 0.57 * (y3 + y2) / (d3 + d2);
}

/* Bags 1 and 2 on the UDDS from the cold start: a run split at bag 1's
 * end; bag[] = {fuel 1, fuel 2, distance 1, distance 2, and the fuel of
 * bags 1 and 2 driven warm}. The cold engine runs the warm engine's points
 * (its added friction changes the fuel, not the point: thermal_step), so
 * the warm fuel is the cold fuel less the cold engine's extra, per bag. */
static pt_status ftp_bags12(pt_backward *s, const pt_cycle *udds, double soc0, double bag[6])
{
    run_setup su = {pt__cycle_steps(udds), true, s->param[PT_BWP_ENGINE_TEMP_INITIAL_C],
                    (size_t)(FTP_BAG1_S / udds->dt_s + 0.5)};
    pt_status st = run_with(s, udds, soc0, &su);
    if (st != PT_OK) return st;
    bag[0] = s->split_fuel_g;
    bag[1] = s->fig[PT_BWF_FUEL_G] - s->split_fuel_g;
    bag[2] = s->split_dist_m;
    bag[3] = s->fig[PT_BWF_DISTANCE_M] - s->split_dist_m;
    bag[4] = bag[0] - s->split_cold_g;
    bag[5] = bag[1] - (s->fig[PT_BWF_ENGINE_COLD_FUEL_G] - s->split_cold_g);
    return PT_OK;
}

pt_status pt_backward_ftp75(pt_backward *s, double soc0)
{
    char a[32];
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_backward_ftp75: NULL argument");
    const pt_powertrain *p = s->p;
    if (!p->engine)
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_ftp75: the FTP-75's cold start needs an engine (architecture "
                                          "\"%s\" has none; run the UDDS)", pt__powertrain_arch_name(p));
    if (!(soc0 <= 1.0) || !isfinite(soc0))
        return pt__error(PT_E_RANGE, "pt_backward_ftp75: soc0 = %s: expected a number in [0, 1] (or < 0 for the default)",
                        pt__fmt_double(a, soc0));
    s->has_results = false;
    s->has_ftp = false;
    if (soc0 < 0.0) soc0 = p->battery ? pt__ems_default_soc0(&s->ems, s->soc_lo, s->soc_hi) : 0.0;
    pt_status st = soc0_in_window(s, "pt_backward_ftp75", soc0);
    if (st != PT_OK) return st;
    if (!s->udds && (st = pt_cycle_new_builtin(&s->udds, "UDDS")) != PT_OK) return st;
    const pt_cycle *udds = s->udds;
    double cold[6], *F = s->ftp, misses = 0.0;
    /* bags 1 and 2, then bag 3: the first 505 s after the soak, from the run's end state */
    st = ftp_bags12(s, udds, soc0, cold);
    double t_end = s->fig[PT_BWF_ENGINE_TEMP_FINAL_C], t_soak = t_end, soc_end = s->fig[PT_BWF_SOC_FINAL];
    double soak = s->param[PT_BWP_FTP_SOAK_S];
    pt__thermal_step(&s->tm, 0.0, s->param[PT_BWP_AMBIENT_C], soak, pt__thermal_decay(&s->tm, soak), &t_soak, NULL);
    double bag3_fuel = 0.0, bag3_dist = 0.0;
    double *ch = s->ch, fig[PT_BWF_FIGURE_COUNT];
    size_t cap = s->cap, steps = s->steps;
    if (st == PT_OK) { /* keep the cold run's results (channels and figures) */
        memcpy(fig, s->fig, sizeof fig);
        misses = fig[PT_BWF_MISSES];
        s->ch = NULL;
        s->cap = 0;
        run_setup su = {(size_t)(FTP_BAG1_S / udds->dt_s + 0.5), true, t_soak, 0};
        st = run_with(s, udds, p->battery ? soc_end : soc0, &su);
        bag3_fuel = s->fig[PT_BWF_FUEL_G];
        bag3_dist = s->fig[PT_BWF_DISTANCE_M];
        misses += s->fig[PT_BWF_MISSES];
        free(s->ch);
        s->ch = ch;
        s->cap = cap;
        s->steps = steps;
        memcpy(s->fig, fig, sizeof fig);
    }
    if (st != PT_OK) {
        s->has_results = false;
        return st;
    }
    F[PT_FTP_BAG1_FUEL_G] = cold[0];
    F[PT_FTP_BAG2_FUEL_G] = cold[1];
    F[PT_FTP_BAG3_FUEL_G] = bag3_fuel;
    F[PT_FTP_BAG1_DISTANCE_M] = cold[2];
    F[PT_FTP_BAG2_DISTANCE_M] = cold[3];
    F[PT_FTP_BAG3_DISTANCE_M] = bag3_dist;
    double per_m = ftp_weighted(cold[0], cold[1], bag3_fuel, cold[2], cold[3], bag3_dist);
    double hot_m = ftp_weighted(cold[4], cold[5], cold[4], cold[2], cold[3], cold[2]);
    F[PT_FTP_COMPOSITE_FUEL_G_PER_KM] = per_m * 1000.0;
    F[PT_FTP_COMPOSITE_FUEL_L_PER_100KM] = per_m * 1e5 / pt__engine_density_g_l(p->engine);
    F[PT_FTP_COMPOSITE_CO2_G_PER_KM] = s->co2 > 0.0 ? per_m * 1000.0 * s->co2 : 0.0;
    F[PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM] = hot_m * 1000.0;
    F[PT_FTP_COLD_START_SHARE] = hot_m > 0.0 ? per_m / hot_m - 1.0 : 0.0;
    F[PT_FTP_BAG1_HOT_FUEL_G] = cold[4];
    F[PT_FTP_TEMP_BAG1_START_C] = s->param[PT_BWP_ENGINE_TEMP_INITIAL_C];
    F[PT_FTP_TEMP_BAG2_END_C] = t_end;
    F[PT_FTP_TEMP_BAG3_START_C] = t_soak;
    F[PT_FTP_WARMUP_S] = s->fig[PT_BWF_ENGINE_WARMUP_S];
    F[PT_FTP_MISSES] = misses;
    s->has_ftp = true;
    return PT_OK;
}

const char *pt_backward_ftp_figure_name(pt_backward_ftp_id f)
{
    return (unsigned)f < PT_FTP_FIGURE_COUNT ? ftp_names[f] : NULL;
}

pt_status pt_backward_ftp_figure(double *out, const pt_backward *s, pt_backward_ftp_id f)
{
    if (out) *out = 0.0;
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_backward_ftp_figure: NULL argument");
    if ((unsigned)f >= PT_FTP_FIGURE_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_backward_ftp_figure: unknown figure %d", (int)f);
    if (!s->has_ftp) return pt__error(PT_E_STATE, "pt_backward_ftp_figure: no FTP-75 results (run pt_backward_ftp75)");
    if (f == PT_FTP_COMPOSITE_CO2_G_PER_KM && !has_co2(s))
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_ftp_figure: %s: the engine's fuel is not known (give the "
                                          "engine a \"fuel\" or the control's \"co2_g_per_g_fuel\")", ftp_names[f]);
    *out = s->ftp[f];
    return PT_OK;
}

/* ---- results ------------------------------------------------------------------ */

const char *pt_backward_gear_strategy(const pt_backward *s)
{
    if (!s) return "";
    if (s->has_results && s->cycle_gears) return "cycle";
    return s->ems.least_fuel_gears ? "least_fuel" : pt__powertrain_shift_policy_name(s->p);
}

pt_status pt_backward_channel(double *buf, size_t cap, size_t *needed, const pt_backward *s,
                              pt_backward_channel_id c)
{
    if (needed) *needed = 0;
    if (!s || (cap && !buf)) return pt__error(PT_E_INVALID_ARG, "pt_backward_channel: NULL argument");
    if ((unsigned)c >= PT_BW_CHANNEL_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_backward_channel: unknown channel %d", (int)c);
    if (!s->has_results) return pt__error(PT_E_STATE, "pt_backward_channel: no results (run a cycle first)");
    if (needed) *needed = s->steps;
    if (cap < s->steps)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_backward_channel: %zu values needed, buffer holds %zu", s->steps,
                        cap);
    for (size_t k = 0; k < s->steps; ++k) buf[k] = s->ch[k * PT_BW_CHANNEL_COUNT + (size_t)c];
    return PT_OK;
}

pt_status pt_backward_figure(double *out, const pt_backward *s, pt_backward_figure_id f)
{
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_backward_figure: NULL argument");
    *out = 0.0;
    if ((unsigned)f >= PT_BWF_FIGURE_COUNT)
        return pt__error(PT_E_NOT_FOUND, "pt_backward_figure: unknown figure %d", (int)f);
    if (!s->has_results) return pt__error(PT_E_STATE, "pt_backward_figure: no results (run a cycle first)");
    if ((f == PT_BWF_CO2_FACTOR || f == PT_BWF_CO2_G_PER_KM) && !has_co2(s))
        return pt__error(PT_E_UNSUPPORTED, "pt_backward_figure: %s: the engine's fuel is not known (give the engine a "
                                          "\"fuel\" such as \"gasoline\" or \"diesel\", or the control's "
                                          "\"co2_g_per_g_fuel\")", figure_names[f]);
    *out = s->fig[f];
    return PT_OK;
}

pt_status pt_backward_summary_json(char *buf, size_t cap, size_t *needed, const pt_backward *s)
{
    if (needed) *needed = 0;
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_backward_summary_json: NULL argument");
    if (!s->has_results) return pt__error(PT_E_STATE, "pt_backward_summary_json: no results (run a cycle first)");
    static const char *const modes[7] = {"standstill", "engine_only", "motor_only", "hybrid",
                                         "charging",   "regen",       "braking"};
    const double *F = s->fig;
    cJSON *r = cJSON_CreateObject();
    bool ok = r && pt__jw_str(r, "architecture", pt__powertrain_arch_name(s->p)) &&
              pt__jw_str(r, "gear_strategy", pt_backward_gear_strategy(s));
    for (int f = 0; ok && f < PT_BWF_FIGURE_COUNT; ++f) {
        if (f >= PT_BWF_SHARE_STANDSTILL && f <= PT_BWF_SHARE_BRAKING) continue;
        if (f >= PT_BWF_WHEEL_TRACTION_J && f <= PT_BWF_AUDIT_REL_ERROR) continue;
        if (f == PT_BWF_MISSES || f == PT_BWF_MAX_SHORTFALL_N) continue; /* in "misses" */
        if (f >= PT_BWF_ENGINE_TEMP_INITIAL_C) continue;                 /* in "engine_thermal" */
        if ((f == PT_BWF_CO2_FACTOR || f == PT_BWF_CO2_G_PER_KM) && !has_co2(s)) { /* not backed: null */
            ok = cJSON_AddNullToObject(r, figure_names[f]) != NULL;
            continue;
        }
        ok = pt__jw_num(r, figure_names[f], F[f]);
    }
    ok = ok && pt__jw_num(r, "energy_audit_rel_error", F[PT_BWF_AUDIT_REL_ERROR]);
    cJSON *m = ok ? cJSON_AddObjectToObject(r, "mode_shares") : NULL;
    ok = ok && m;
    for (int k = 0; ok && k < 7; ++k) ok = pt__jw_num(m, modes[k], F[PT_BWF_SHARE_STANDSTILL + k]);
    cJSON *au = ok ? cJSON_AddObjectToObject(r, "energy_audit") : NULL;
    ok = ok && au;
    for (int f = PT_BWF_WHEEL_TRACTION_J; ok && f <= PT_BWF_LOSS_COULOMBIC_J; ++f) ok = pt__jw_num(au, figure_names[f], F[f]);
    ok = ok && pt__jw_num(au, "residual_j", F[PT_BWF_AUDIT_RESIDUAL_J]) &&
         pt__jw_num(au, "rel_error", F[PT_BWF_AUDIT_REL_ERROR]);
    cJSON *mi = ok ? cJSON_AddObjectToObject(r, "misses") : NULL;
    ok = ok && mi && pt__jw_int(mi, "count", (int64_t)F[PT_BWF_MISSES]) &&
         pt__jw_num(mi, "max_shortfall_n", F[PT_BWF_MAX_SHORTFALL_N]);
    cJSON *steps = ok ? cJSON_AddArrayToObject(mi, "steps") : NULL;
    ok = ok && steps;
    for (size_t k = 0; ok && k < s->n_miss_list; ++k) {
        size_t st = s->miss_step[k];
        cJSON *e = cJSON_CreateObject();
        ok = e && cJSON_AddItemToArray(steps, e) && pt__jw_int(e, "step", (int64_t)st) &&
             pt__jw_num(e, "time_s", s->ch[st * PT_BW_CHANNEL_COUNT + PT_BW_TIME]) &&
             pt__jw_num(e, "shortfall_n", s->ch[st * PT_BW_CHANNEL_COUNT + PT_BW_SHORTFALL_FORCE]) &&
             pt__jw_num(e, "achieved_speed_m_s", s->ch[st * PT_BW_CHANNEL_COUNT + PT_BW_ACHIEVED_SPEED]) &&
             pt__jw_int(e, "reason", (int64_t)s->ch[st * PT_BW_CHANNEL_COUNT + PT_BW_INFEASIBLE]);
    }
    cJSON *c = ok ? cJSON_AddObjectToObject(r, "control") : NULL;
    ok = ok && c && pt__ems_write(c, &s->ems);
    if (ok && s->p->engine) { /* the thermal state: how the run started, its figures and the parameters used */
        cJSON *th = cJSON_AddObjectToObject(r, "engine_thermal");
        ok = th && pt__jw_str(th, "model", s->ran_thermal ? "lumped" : "hot") &&
             pt__jw_num(th, "ambient_c", s->param[PT_BWP_AMBIENT_C]);
        for (int f = PT_BWF_ENGINE_TEMP_INITIAL_C; ok && f < PT_BWF_FIGURE_COUNT; ++f)
            ok = pt__jw_num(th, figure_names[f], F[f]);
        ok = ok && pt__engine_thermal_write(th, &s->ems.thermal, s->p->engine);
    }
    if (ok && s->has_ftp) {
        cJSON *ftp = cJSON_AddObjectToObject(r, "ftp75");
        ok = ftp != NULL;
        for (int f = 0; ok && f < PT_FTP_FIGURE_COUNT; ++f) {
            if (f == PT_FTP_COMPOSITE_CO2_G_PER_KM && !has_co2(s)) ok = cJSON_AddNullToObject(ftp, ftp_names[f]) != NULL;
            else ok = pt__jw_num(ftp, ftp_names[f], s->ftp[f]);
        }
        ok = ok && pt__jw_num(ftp, "soak_s", s->param[PT_BWP_FTP_SOAK_S]);
    }
    return pt__json_emit(r, ok, buf, cap, needed);
}

pt_status pt_backward_to_csv(char *buf, size_t cap, size_t *needed, const pt_backward *s)
{
    if (needed) *needed = 0;
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_backward_to_csv: NULL argument");
    if (!s->has_results) return pt__error(PT_E_STATE, "pt_backward_to_csv: no results (run a cycle first)");
    size_t len = 0;
    char num[32];
    /* two passes: count, then write */
    for (int pass = 0; pass < 2; ++pass) {
        size_t pos = 0;
#define PUT(str)                                                                                                   \
    do {                                                                                                           \
        size_t l_ = strlen(str);                                                                                   \
        if (pass == 1) memcpy(buf + pos, str, l_);                                                                 \
        pos += l_;                                                                                                 \
    } while (0)
        for (int c = 0; c < PT_BW_CHANNEL_COUNT; ++c) {
            PUT(channel_names[c]);
            PUT(c + 1 < PT_BW_CHANNEL_COUNT ? "," : "\n");
        }
        for (size_t k = 0; k < s->steps; ++k) {
            for (int c = 0; c < PT_BW_CHANNEL_COUNT; ++c) {
                pt__fmt_double(num, s->ch[k * PT_BW_CHANNEL_COUNT + (size_t)c]);
                PUT(num);
                PUT(c + 1 < PT_BW_CHANNEL_COUNT ? "," : "\n");
            }
        }
#undef PUT
        if (pass == 0) {
            len = pos + 1;
            if (needed) *needed = len;
            if (cap < len || !buf)
                return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_backward_to_csv: %zu bytes needed, buffer holds %zu", len,
                                cap);
        } else {
            buf[pos] = 0;
        }
    }
    return PT_OK;
}
