/* Internal: the built-in model route of the DP solver. A built-in model
 * (lib/analysis/dp_powertrain.c) evaluates a stage directly from the state
 * array, without the per-pair (x, u) input arrays of the public callback,
 * and names the controls of a stage that are worth evaluating. Not API. */
#ifndef PT_ANALYSIS_DP_INTERNAL_H
#define PT_ANALYSIS_DP_INTERNAL_H

#include <stdbool.h>
#include <stdint.h>

#include <powertrain/dp.h>

typedef struct pt_dp_fast_model {
    /* The controls of stage k that can be feasible somewhere: returns their
     * number m and sets *idx to their indices, ascending (model-owned, valid
     * during the solve). Every other control must be infeasible at every
     * state of that stage, so skipping it changes no result. */
    int32_t (*active)(const int32_t **idx, int32_t stage, void *ud);
    /* Next states, stage costs and infeasibility codes of stage k at the
     * states xs[0..nx) for the active controls a = 0..m-1 (all n_u
     * controls in order when `all`): pair a*nx + i. node0 >= 0 tells that
     * xs[i] is exactly grid node node0 + i (per-node constants may be
     * used), -1 an arbitrary state. Outputs of pairs coded infeasible are
     * not read; every other output must be finite. `cost` NULL: the costs
     * are not written (the solver reads costs()). */
    void (*eval)(double *x_next, double *cost, int32_t *infeasible, int32_t stage, const double *xs, int32_t nx,
                 int32_t node0, bool all, void *ud);
    /* The backward pass: the next states of stage k at the grid nodes
     * node0 .. node0+nx-1 for the active controls a = 0..m-1, pair
     * a*nx + i; NaN where the pair is infeasible, else the value eval
     * gives, bit for bit. */
    void (*next_nodes)(double *x_next, int32_t stage, int32_t node0, int32_t nx, void *ud);
    /* The stage costs of the active controls of stage k: they do not
     * depend on the state. */
    const double *(*costs)(int32_t stage, void *ud);
    void *ud;
    bool thread_safe; /* eval may run on several threads at once */
} pt_dp_fast_model;

/* Solve with the built-in model `m` (copied; NULL returns to the public
 * callback of pt_dp_set_model()). The results are those the same model
 * gives through the public callback, bit for bit. */
void pt__dp_set_fast_model_(pt_dp *dp, const pt_dp_fast_model *m);

/* Grid node i for the current parameters, exactly as the solver computes it. */
double pt__dp_node_(const pt_dp *dp, int32_t i);

/* The number of worker threads a solve would use (for reports). */
int pt__dp_workers_(const pt_dp *dp);

/* Tests: the scalar kernels only (the AVX2 ones' twins, the same bits). */
void pt__dp_force_scalar_(pt_dp *dp, bool scalar);

/* Tests: how many times the per-solve storage was allocated (solves of the
 * same sizes reuse it). */
size_t pt__dp_allocations_(const pt_dp *dp);

#endif
