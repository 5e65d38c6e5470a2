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

/* Add one step of length dt at wheel speed w, acceleration dw and open-circuit
 * voltage voc, the chosen point c (its current c->i set). */
void pt_audit_step(pt_audit *A, const pt_powertrain *p, const pt_cand *c, double w, double dw, double voc, double dt);

/* Add the fuel energy of `starts` engine starts (p's start_fuel_g each). */
void pt_audit_starts(pt_audit *A, const pt_powertrain *p, double starts);

/* Sources minus sinks (J); *rel_error: its share of the energy turned over. */
double pt_audit_residual(const pt_audit *A, double *rel_error);

#endif
