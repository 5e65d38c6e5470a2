/* Internal: the clutch struct and its evaluator, for the powertrain layer
 * (paper 001 forward simulation). */
#ifndef PT_COMPONENTS_CLUTCH_H
#define PT_COMPONENTS_CLUTCH_H

#include <math.h>

#include <powertrain/clutch.h>

#include "components/component.h"

struct pt_clutch {
    double capacity;  /* N m, fully engaged */
    double eta;       /* efficiency, (0, 1] */
    double inertia;   /* kg m^2 (J_c of paper 001 eq. 1) */
    double lock_slip; /* rad/s: |slip| at or below this sticks */
};

extern const pt_component_kind pt_clutch_kind;

/* Coulomb clutch, see powertrain/clutch.h. Inputs already validated
 * (state known, engagement in [0, 1], finite values). Returns the new state. */
static inline pt_clutch_state pt_clutch_eval(const pt_clutch *c, pt_clutch_state state, double engagement,
                                             double t_in, double w_in, double w_out, double *t_friction,
                                             double *t_out)
{
    double cap = c->capacity * engagement, t;
    double slip = w_in - w_out;
    pt_clutch_state next = state;
    if (state == PT_CLUTCH_OPEN) {
        t = 0.0;
    } else {
        if (state == PT_CLUTCH_SLIPPING && fabs(slip) <= c->lock_slip) next = PT_CLUTCH_LOCKED; /* may stick */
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
    *t_out = t * w_out >= 0.0 ? c->eta * t : t / c->eta;
    return next;
}

/* describe function for pt_check_json ("clutch") */
pt_status pt_clutch_describe(char *line, size_t cap, const cJSON *doc);

#endif
