/* Internal: the torque coupler struct and inline evaluators (paper 000). */
#ifndef PT_COMPONENTS_COUPLER_H
#define PT_COMPONENTS_COUPLER_H

#include <stdbool.h>

#include <powertrain/coupler.h>

#include "components/component.h"
#include "components/coupler_query.h"

struct pt_coupler {
    double s1, s2;     /* ratios S1, S2: w_k = S_k * w3 */
    double eta1, eta2; /* path efficiencies, (0, 1] */
};

extern const pt_component_kind pt__coupler_kind;

/* T1, T2 for output demand t3 at w3 with share2 of it through input 2. */
static inline void pt__cp_split(const pt_coupler *c, double t3, double w3, double share2, double *t1, double *t2)
{
    double t32 = share2 * t3, t31 = t3 - t32;
    *t1 = pt__cp_path_in(c->s1, c->eta1, t31, w3);
    *t2 = pt__cp_path_in(c->s2, c->eta2, t32, w3);
}

/* describe function for pt_check_json ("torque_coupler") */
pt_status pt__coupler_describe(char *line, size_t cap, const cJSON *doc);

#endif
