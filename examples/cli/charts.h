/* The charts the subcommands write with --svg FILE (no Python needed). */
#ifndef PT_CLI_CHARTS_H
#define PT_CLI_CHARTS_H

#include <stddef.h>

#include <powertrain.h>

/* Paper 000's driving force-resistance chart in a drive mode: full-load
 * force per gear and the road load. 0 on success. */
int chart_traction(const char *path, const pt_powertrain *p, pt_drive_mode mode, const char *title);

/* Speed over a cycle with the operating modes as bands (paper 002 Fig. 9)
 * and the SOC (paper 002 Fig. 10) scaled onto the speed axis (0..1 of the
 * speed range is SOC 0..1, named in the legend). 0 on success. */
int chart_cycle(const char *path, const char *title, const double *time_s, const double *speed_m_s,
                const double *soc, const double *mode, size_t n);

/* Engine operating points over its full-load curve and optimal operating
 * line (paper 002 Fig. 8): speeds rad/s and torques N m of the points where
 * the engine runs (on[i] != 0). 0 on success; -1 without an engine. */
int chart_engine(const char *path, const char *title, const pt_powertrain *p, const double *speed, const double *torque,
                 const double *on, size_t n);

#endif
