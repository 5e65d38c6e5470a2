/* Internal: what the other layers may ask of a battery, without its struct
 * (battery.h, private to battery.c and the powertrain layer): its SOC
 * window, state and limits, the SOC step, stored energy, the Rint current.
 * Not API. */
#ifndef PT_COMPONENTS_BATTERY_QUERY_H
#define PT_COMPONENTS_BATTERY_QUERY_H

#include <math.h>

#include <powertrain/battery.h>

/* Rint current for terminal power p (paper 002 eq. 11), written as
 * 2P / (Voc + sqrt(Voc^2 - 4RP)) (the same value, without cancellation at
 * small P). Beyond Voc^2/(4R) returns Voc/(2R), the current at the maximum. */
static inline double pt__battery_current_rint(double voc, double r, double p)
{
    double d = voc * voc - 4.0 * r * p;
    if (d < 0.0) return voc / (2.0 * r);
    return 2.0 * p / (voc + sqrt(d));
}

/* Pack Voc and resistances at an SOC (clamped to [0, 1]) and the terminal
 * power limits there (pt__battery_state, pt__battery_limits_at). */
void pt__battery_at(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg, double *pmax,
                   double *pmin);
/* Terminal power limits at (voc, rdis, rchg): *pmax >= 0, *pmin <= 0. */
void pt__battery_limits_at(const pt_battery *b, double voc, double rdis, double rchg, double *pmax, double *pmin);

/* The limits narrowed to the SOC window: *pmax no more than the discharge
 * power that takes SOC from soc to soc_min in dt, *pmin no more negative
 * than the charge power that takes it to soc_max (0 at the edges), at the
 * state (voc, rdis, rchg) of soc. The one home of the window's policy. */
void pt__battery_window_limits(const pt_battery *b, double soc, double dt, double voc, double rdis, double rchg,
                              double *pmax, double *pmin);

/* The inline evaluators of battery.h, out of line for the analyses: the
 * pack's Voc and resistances at an SOC (clamped to [0, 1]), and the SOC
 * after current i (A, > 0 discharging) for dt (paper 002 eq. 12-13), held
 * to the window. */
void pt__battery_state_(const pt_battery *b, double soc, double *voc, double *rdis, double *rchg);
double pt__battery_next_soc_(const pt_battery *b, double soc, double i, double dt);

/* The SOC window [soc_min, soc_max] every user of the battery keeps to. */
void pt__battery_window(const pt_battery *b, double *soc_lo, double *soc_hi);
/* The open-circuit energy from SOC 0 to 1 (J). */
double pt__battery_full_energy_j(const pt_battery *b);
/* The SOC change per ampere of current over dt when discharging (*k_dis)
 * and charging (*k_chg, the charge efficiency counted): dSOC = k I. */
void pt__battery_dsoc_per_amp(const pt_battery *b, double dt, double *k_dis, double *k_chg);
/* The capacity (Ah) of the pack. */
double pt__battery_capacity_ah(const pt_battery *b);

/* Stored (open-circuit) energy between two SOCs, J: E_oc(soc_to) -
 * E_oc(soc_from) from the cumulative table ecum (negative when soc_to <
 * soc_from; SOCs clamped to [0, 1]). The one function for "battery energy
 * stored between two SOCs": pt_battery_energy() and the SOC corrections of
 * the analyses (DP, ECMS) use it. */
double pt__battery_stored_energy_j(const pt_battery *b, double soc_from, double soc_to);

#endif
