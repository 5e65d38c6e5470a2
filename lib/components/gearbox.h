/* Internal: the gearbox struct and its inline evaluators, for the powertrain
 * and DP layers. Gears are 0-based indices here (idx = gear - 1); callers
 * guarantee 0 <= idx < n and finite inputs. */
#ifndef PT_COMPONENTS_GEARBOX_H
#define PT_COMPONENTS_GEARBOX_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/gearbox.h>

#include "components/component.h"
#include "components/gearbox_query.h"
#include "components/torque_converter.h"
#include "core/table.h"


enum { PT_SHIFT_INPUT_SPEED = 0, PT_SHIFT_OUTPUT_SPEED = 1 };

struct pt_gearbox {
    int32_t n;                              /* number of gears, 1..PT_GEARBOX_MAX_GEARS */
    double final_drive;                     /* final drive ratio */
    double final_eff;                       /* final drive efficiency */
    double ratio[PT_GEARBOX_MAX_GEARS];     /* gear ratios as given, strictly decreasing */
    double eff[PT_GEARBOX_MAX_GEARS];       /* gear efficiency, input driving (as given) */
    double eff_rev[PT_GEARBOX_MAX_GEARS];   /* gear efficiency, output driving (as given) */
    double inertia[PT_GEARBOX_MAX_GEARS];   /* kg m^2 at the input */
    /* derived, used by the evaluators */
    double total[PT_GEARBOX_MAX_GEARS];     /* ratio * final_drive */
    double eta_fwd[PT_GEARBOX_MAX_GEARS];   /* eff * final_eff */
    double eta_rev[PT_GEARBOX_MAX_GEARS];   /* eff_rev * final_eff */
    /* shift map (has_shift): lines over the load axis, n-1 rows of nload */
    bool has_shift;
    int shift_speed;        /* PT_SHIFT_INPUT_SPEED or PT_SHIFT_OUTPUT_SPEED (as given) */
    pt_axis load;           /* load axis (owned) */
    double *up_given;       /* upshift lines as given, row g: gear g+1 -> g+2 */
    double *down_given;     /* downshift lines as given, row g: gear g+2 -> g+1 */
    double *up_out;         /* the same lines as output speed, rad/s */
    double *down_out;
    /* speed-dependent drag (has_drag): T_drag = drag0 + drag1 |w_in| at the
     * input, signed with w_in, 0 at rest */
    bool has_drag;
    double drag0[PT_GEARBOX_MAX_GEARS];     /* N m */
    double drag1[PT_GEARBOX_MAX_GEARS];     /* N m per rad/s */
    /* continuously variable (has_cvt): the backward chain sets the total
     * ratio anywhere in [cvt_lo, cvt_hi] = [total[n-1], total[0]], the
     * input speed at least cvt_min_w (lib/powertrain/operating_point.c);
     * the ratios stand for the range where gears are needed */
    bool has_cvt;
    double cvt_lo, cvt_hi, cvt_min_w;
    /* torque converter between the source and the input (has_tc) */
    bool has_tc;
    pt_tconv tc;
};

extern const pt_component_kind pt__gearbox_kind;

/* Does power flow from the shaft with torque t and speed w into the gearbox
 * (the shaft drives)? Zero power counts as driving when t >= 0. */
static inline bool pt__gb_driving(double t, double w)
{
    double p = t * w;
    return p > 0.0 || (p == 0.0 && t >= 0.0);
}

/* Drag torque at the input speed w_in (requires has_drag): no-load losses
 * (oil churning, seals, bearings, pump), Naunheimer et al., Automotive
 * Transmissions, 2nd ed., sec. 3.5: T_0 = drag0 + drag1 |w|, opposing the
 * rotation. */
static inline double pt__gb_drag(const pt_gearbox *g, int idx, double w_in)
{
    double d = g->drag0[idx] + g->drag1[idx] * fabs(w_in);
    return w_in > 0.0 ? d : (w_in < 0.0 ? -d : 0.0);
}

/* Input side from output side (backward) at total ratio i with gear idx's
 * losses, see powertrain/gearbox.h: the load-dependent (mesh) loss by the
 * efficiency, plus the drag torque. A CVT passes its ratio of the moment. */
static inline void pt__gb_input_at(const pt_gearbox *g, int idx, double i, double w_out, double t_out, double *w_in,
                                  double *t_in)
{
    *w_in = w_out * i;
    *t_in = pt__gb_driving(t_out, w_out) ? t_out / (i * g->eta_fwd[idx]) : t_out * g->eta_rev[idx] / i;
    if (g->has_drag) *t_in += pt__gb_drag(g, idx, *w_in);
}

/* Output side from input side (forward): the exact inverse. */
static inline void pt__gb_output_at(const pt_gearbox *g, int idx, double i, double w_in, double t_in, double *w_out,
                                   double *t_out)
{
    *w_out = w_in / i;
    if (g->has_drag) t_in -= pt__gb_drag(g, idx, w_in);
    *t_out = pt__gb_driving(t_in, w_in) ? t_in * i * g->eta_fwd[idx] : t_in * i / g->eta_rev[idx];
}

/* The same in gear idx (its own ratio). */
static inline void pt__gb_input(const pt_gearbox *g, int idx, double w_out, double t_out, double *w_in,
                               double *t_in)
{
    pt__gb_input_at(g, idx, g->total[idx], w_out, t_out, w_in, t_in);
}

static inline void pt__gb_output(const pt_gearbox *g, int idx, double w_in, double t_in, double *w_out,
                                double *t_out)
{
    pt__gb_output_at(g, idx, g->total[idx], w_in, t_in, w_out, t_out);
}

/* Shift map decision (requires has_shift), 0-based gear index; |w_out| and
 * a load already checked finite. */
int pt__gb_shift(const pt_gearbox *g, int idx, double w_out, double load);

/* describe function for pt_check_json ("gearbox") */
pt_status pt__gearbox_describe(char *line, size_t cap, const cJSON *doc);

#endif
