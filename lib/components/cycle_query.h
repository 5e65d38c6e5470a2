/* Internal: what the analyses may know of a drive cycle without its struct
 * (cycle.h, for the cycle's file and the powertrain and DP layers): a view
 * of its sample arrays, read once per run. Not API. */
#ifndef PT_COMPONENTS_CYCLE_QUERY_H
#define PT_COMPONENTS_CYCLE_QUERY_H

#include <stddef.h>

#include <powertrain/cycle.h>

/* n >= 2 samples at t0_s + k dt_s: the speed (m/s) and grade (rise over
 * run) per sample [n], the acceleration of step k [n - 1]. Borrowed from
 * the cycle (immutable; valid while it lives). */
typedef struct pt_cycle_view {
    size_t n;
    double t0_s, dt_s;
    const double *speed_m_s, *grade, *accel_m_s2;
} pt_cycle_view;
void pt__cycle_view_(const pt_cycle *c, pt_cycle_view *out);

#endif
