/* Internal: the clutch struct and its evaluator, for the powertrain layer
 * (paper 001 forward simulation). */
#ifndef PT_COMPONENTS_CLUTCH_H
#define PT_COMPONENTS_CLUTCH_H

#include <math.h>

#include <powertrain/clutch.h>

#include "components/clutch_query.h"
#include "components/component.h"

struct pt_clutch {
    double capacity;  /* N m, fully engaged */
    double eta;       /* efficiency, (0, 1] */
    double inertia;   /* kg m^2 (J_c of paper 001 eq. 1) */
    double lock_slip; /* rad/s: |slip| at or below this sticks */
};

extern const pt_component_kind pt__clutch_kind;

/* Coulomb clutch, see powertrain/clutch.h. Inputs already validated
 * (state known, engagement in [0, 1], finite values). Returns the new state. */
static inline pt_clutch_state pt__clutch_eval(const pt_clutch *c, pt_clutch_state state, double engagement,
                                             double t_in, double w_in, double w_out, double *t_friction,
                                             double *t_out)
{
    return pt__clutch_coulomb(c->capacity, c->eta, c->lock_slip, state, engagement, t_in, w_in, w_out, t_friction,
                             t_out);
}

/* describe function for pt_check_json ("clutch") */
pt_status pt__clutch_describe(char *line, size_t cap, const cJSON *doc);

#endif
