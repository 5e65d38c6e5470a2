/* Internal: the Rint battery struct and its inline evaluators, for the
 * powertrain and DP layers. Not API.
 *
 * `spec` is the document as read (module values, optional temperature
 * axis); the evaluation data are pack values on the SOC axis, after the
 * temperature has been selected: voc, rdis, rchg at each SOC node, the
 * cumulative open-circuit energy ecum (J) from SOC 0, capacity q_ah and the
 * charge efficiency eta_c. Unset limits are HUGE_VAL. */
#ifndef PT_COMPONENTS_BATTERY_H
#define PT_COMPONENTS_BATTERY_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/battery.h>

#include "components/component.h"
#include "components/locate.h"
#include "core/table.h"

typedef struct pt_battery_spec {
    double *soc;
    size_t n_soc;
    double *temp_axis; /* NULL: no temperature dependence */
    size_t n_temp;
    bool has_temperature;
    double temperature_c;
    double *voc, *r_dis, *r_chg; /* module values, [temp][soc] or [soc] */
    double *capacity, *eta_c;    /* 1 value, or one per temperature */
    size_t n_capacity, n_eta;
    int32_t cells_per_module; /* 0: not given */
    int32_t modules_in_series, strings_in_parallel;
    double min_v, max_v;
    double i_dis, i_chg, p_dis, p_chg; /* module limits; 0: not set */
    double soc_min, soc_max, module_mass_kg;
} pt_battery_spec;

struct pt_battery {
    pt_battery_spec spec;
    pt_axis soc;
    double *voc, *rdis, *rchg, *ecum; /* pack, per SOC node */
    double q_ah, eta_c;
    double vmin, vmax, idis, ichg, pdis, pchg; /* pack limits */
};

extern const pt_component_kind pt_battery_kind;

/* Pack Voc and resistances at an SOC (clamped to [0, 1]; not NaN). */
static inline void pt_battery_state(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg)
{
    double f;
    size_t i = pt_locate_clamped(&b->soc, soc, &f); /* clamped to [0, 1] */
    *voc = b->voc[i] + f * (b->voc[i + 1] - b->voc[i]);
    *rdis = b->rdis[i] + f * (b->rdis[i + 1] - b->rdis[i]);
    *rchg = b->rchg[i] + f * (b->rchg[i + 1] - b->rchg[i]);
}

/* Rint current for terminal power p (paper 002 eq. 11), written as
 * 2P / (Voc + sqrt(Voc^2 - 4RP)) (the same value, without cancellation at
 * small P). Beyond Voc^2/(4R) returns Voc/(2R), the current at the maximum. */
static inline double pt_battery_current_rint(double voc, double r, double p)
{
    double d = voc * voc - 4.0 * r * p;
    if (d < 0.0) return voc / (2.0 * r);
    return 2.0 * p / (voc + sqrt(d));
}

/* SOC change for current i over dt (paper 002 eq. 12-13). */
static inline double pt_battery_dsoc(const pt_battery *b, double i, double dt)
{
    double eta = i >= 0.0 ? 1.0 : b->eta_c;
    return -i * eta * dt / (3600.0 * b->q_ah);
}

/* Terminal power limits at (voc, rdis, rchg): *pmax >= 0, *pmin <= 0. */
void pt_battery_limits_at(const pt_battery *b, double voc, double rdis, double rchg, double *pmax, double *pmin);

/* The limits narrowed to the SOC window: *pmax no more than the discharge
 * power that takes SOC from soc to soc_min in dt, *pmin no more negative
 * than the charge power that takes it to soc_max (0 at the edges), at the
 * state (voc, rdis, rchg) of soc. The one home of the window's policy. */
void pt_battery_window_limits(const pt_battery *b, double soc, double dt, double voc, double rdis, double rchg,
                              double *pmax, double *pmin);

/* The SOC window [soc_min, soc_max] every user of the battery keeps to. */
void pt_battery_window(const pt_battery *b, double *soc_lo, double *soc_hi);
/* The open-circuit energy from SOC 0 to 1 (J). */
double pt_battery_full_energy_j(const pt_battery *b);
/* The SOC after current i (A, > 0 discharging) for dt (paper 002 eq.
 * 12-13), held to the window (the window limits keep it inside but for
 * round-off). */
double pt_battery_next_soc(const pt_battery *b, double soc, double i, double dt);
/* The SOC change per ampere of current over dt when discharging (*k_dis)
 * and charging (*k_chg, the charge efficiency counted): dSOC = k I. */
void pt_battery_dsoc_per_amp(const pt_battery *b, double dt, double *k_dis, double *k_chg);

/* describe function for pt_check_json ("battery") */
pt_status pt_battery_describe(char *line, size_t cap, const cJSON *doc);

/* Stored (open-circuit) energy between two SOCs, J: E_oc(soc_to) -
 * E_oc(soc_from) from the cumulative table ecum (negative when soc_to <
 * soc_from; SOCs clamped to [0, 1]). The one function for "battery energy
 * stored between two SOCs": pt_battery_energy() and the SOC corrections of
 * the analyses (DP, ECMS) use it. */
double pt_battery_stored_energy_j(const pt_battery *b, double soc_from, double soc_to);

#endif
