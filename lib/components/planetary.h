/* Internal: the planetary gear set struct and inline evaluators for the DP
 * layer (paper 002 eq. 18-19). Members are indexed sun 0, carrier 1, ring 2;
 * the Willis equation is sum_m c[m] * w[m] = 0 with c = (1, -(1+k), k), and
 * the external torques are proportional to c. */
#ifndef PT_COMPONENTS_PLANETARY_H
#define PT_COMPONENTS_PLANETARY_H

#include <math.h>
#include <stdbool.h>

#include <powertrain/planetary.h>

#include "components/component.h"

struct pt_planetary {
    double k;        /* ring-to-sun ratio */
    double eta;      /* lumped efficiency, (0, 1] */
    double limit[3]; /* |w| limit per member, rad/s (HUGE_VAL: none) */
    int engine, motor, output; /* member of each role */
    /* derived for the role queries */
    double c[3];     /* Willis coefficients */
    double we_m, we_o; /* w_engine = we_m * w_motor + we_o * w_out */
    double te, tm;     /* ideal tau_engine = te * t_out, tau_motor = tm * t_out */
};

extern const pt_component_kind pt__planetary_kind;

/* Third speed from two (eq. 18 solved for the unknown member). */
static inline double pt__pg_speed(const pt_planetary *p, int unknown, double ws, double wc, double wr)
{
    double k = p->k;
    switch (unknown) {
    case 0: return wc * (1.0 + k) - wr * k;       /* eq. 18 */
    case 1: return (ws + wr * k) / (1.0 + k);
    default: return (wc * (1.0 + k) - ws) / k;
    }
}

/* Engine speed and torque, motor torque, for one motor speed. */
static inline void pt__pg_engine_point(const pt_planetary *p, double w_out, double t_out, double w_motor,
                                      double *w_eng, double *t_eng, double *t_mot)
{
    double po = t_out * w_out;
    double f = (po > 0.0 || (po == 0.0 && t_out >= 0.0)) ? 1.0 / p->eta : p->eta;
    *w_eng = p->we_m * w_motor + p->we_o * w_out;
    *t_eng = p->te * t_out * f;
    *t_mot = p->tm * t_out * f;
}

/* true if all three member speeds are within their limits */
static inline bool pt__pg_within(const pt_planetary *p, double w_eng, double w_mot, double w_out)
{
    return fabs(w_eng) <= p->limit[p->engine] && fabs(w_mot) <= p->limit[p->motor] &&
           fabs(w_out) <= p->limit[p->output];
}

/* describe function for pt_check_json ("planetary") */
pt_status pt__planetary_describe(char *line, size_t cap, const cJSON *doc);

#endif
