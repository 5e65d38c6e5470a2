/* Internal: what the analyses may know of a clutch without its struct
 * (clutch.h, for the clutch's file and the powertrain layer): its values,
 * and the Coulomb clutch of paper 001 on them, which needs no struct.
 * Not API. */
#ifndef PT_COMPONENTS_CLUTCH_QUERY_H
#define PT_COMPONENTS_CLUTCH_QUERY_H

#include <math.h>

#include <powertrain/clutch.h>

/* Capacity fully engaged (N m), efficiency (0, 1], and the slip (rad/s) at
 * or below which a slipping clutch sticks. */
void pt__clutch_values_(const pt_clutch *c, double *capacity, double *eta, double *lock_slip);

/* The Coulomb clutch (paper 001; powertrain/clutch.h, pt_clutch_torque) of
 * capacity `capacity` (N m), efficiency eta and lock slip `lock_slip`
 * (rad/s): the friction torque *t_friction and output torque *t_out for
 * input torque t_in at input and output speeds w_in, w_out; returns the
 * new state. Inputs already validated (state known, engagement in [0, 1],
 * finite values). */
static inline pt_clutch_state pt__clutch_coulomb(double capacity, double eta, double lock_slip, pt_clutch_state state,
                                                double engagement, double t_in, double w_in, double w_out,
                                                double *t_friction, double *t_out)
{
    double cap = capacity * engagement, t;
    double slip = w_in - w_out;
    pt_clutch_state next = state;
    if (state == PT_CLUTCH_OPEN) {
        t = 0.0;
    } else {
        if (state == PT_CLUTCH_SLIPPING && fabs(slip) <= lock_slip) next = PT_CLUTCH_LOCKED; /* may stick */
        if (next == PT_CLUTCH_LOCKED) {
            if (fabs(t_in) <= cap) {
                t = t_in;
            } else { /* breaks loose in the direction of the input torque */
                t = t_in > 0.0 ? cap : -cap;
                next = PT_CLUTCH_SLIPPING;
            }
        } else {
            t = slip > 0.0 ? cap : -cap;
        }
    }
    *t_friction = t;
    *t_out = t * w_out >= 0.0 ? eta * t : t / eta;
    return next;
}

#endif
