/* Internal: the energy audit of a quasi-static run (audit.c): per step the
 * flows through each component the architecture has, reconstructed from the
 * operating point, so that the run's sources (fuel, battery chemical energy)
 * and sinks (wheel, losses, accessories, inertias) can be checked to close.
 * Not API. */
#ifndef PT_POWERTRAIN_AUDIT_H
#define PT_POWERTRAIN_AUDIT_H

#include "powertrain/candidate.h"

/* Accumulators (J). */
typedef struct pt_audit {
    double traction, braking, gearbox, coupler, motor, generator, battery, clutch, brakes, shaft, accessories,
        inertia, fuel, start, chem, stored, coulombic;
} pt_audit;

/* The point c chosen for a step of length dt with demand x: its battery
 * current (Rint, paper 002 eq. 11, into c->i and c->r), its flows added to
 * the audit, and the SOC after the step (paper 002 eq. 12-13, held to the
 * battery's window; x->soc without a battery). */
double pt__audit_commit(pt_audit *A, const pt_cand_ctx *cc, const pt_demand *x, pt_cand *c, double dt);

/* Add the fuel energy of `starts` engine starts (p's start_fuel_g each). */
void pt__audit_starts(pt_audit *A, const pt_powertrain *p, double starts);

/* Sources minus sinks (J); *rel_error: its share of the energy turned over. */
double pt__audit_residual(const pt_audit *A, double *rel_error);

#endif
