/* A hand-written DP solver of the one problem of dp_ref_model.h, used only
 * as bench_dp's yardstick (plain C, no library): fixed SOC grid, cost-to-go
 * linearly interpolated, DPM's plain method for infeasibility (a finite
 * penalty outside the final window and the state bounds, every node's cost
 * capped at it, infeasible pairs skipped: the library's PT_DP_PENALTY, with
 * the same arithmetic, so both give the same backward cost; +inf instead
 * shrinks the feasible set by a node per stage and leaves nothing feasible
 * at 61 nodes on this problem), controls infeasible at
 * every state of a stage skipped, the battery constants per node, a
 * one-step look-ahead forward pass. */
#ifndef BENCH_DP_REFERENCE_H
#define BENCH_DP_REFERENCE_H

#include "dp_ref_model.h"

typedef struct ref_result {
    double backward_cost; /* J_0(x_0) */
    double cost;          /* fuel of the forward trajectory, g */
    double soc_final;
} ref_result;

/* Solve on nx nodes over [x_min, x_max] from x0 into [f_lo, f_hi] with the
 * penalty `pen`; J holds (N+1) * nx doubles, allocated by the caller.
 * Returns 0, -1 if infeasible (J_0(x_0) not below the penalty). */
int ref_solve(ref_result *out, const ref_problem *p, int32_t nx, double x_min, double x_max, double x0, double f_lo,
              double f_hi, double pen, double *J);

#endif
