/* Internal: what the analyses may know of a torque coupler without its
 * struct (coupler.h, for the coupler's file and the powertrain layer): its
 * two paths' ratios and efficiencies, and the path evaluators (paper 000),
 * which need no struct. Not API. */
#ifndef PT_COMPONENTS_COUPLER_QUERY_H
#define PT_COMPONENTS_COUPLER_QUERY_H

#include <powertrain/coupler.h>

/* Path k's speed ratio S_k (w_k = S_k w3) and efficiency, k = 1 (engine
 * side) and 2 (motor side); 1 each for a NULL coupler (a rigid shaft). */
void pt__coupler_paths(const pt_coupler *c, double *s1, double *s2, double *eta1, double *eta2);

/* Torque delivered at the output by path k from input torque t at input
 * speed w (paper 000: S_k T_k, with the path efficiency by power direction). */
static inline double pt__cp_path_out(double s, double eta, double t, double w)
{
    double p = t * w;
    return (p > 0.0 || (p == 0.0 && t >= 0.0)) ? s * eta * t : s * t / eta;
}

/* Input torque of path k that delivers t3k at the output turning at w3. */
static inline double pt__cp_path_in(double s, double eta, double t3k, double w3)
{
    double p = t3k * w3;
    return (p > 0.0 || (p == 0.0 && t3k >= 0.0)) ? t3k / (s * eta) : t3k * eta / s;
}

#endif
