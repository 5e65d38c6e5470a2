/* Internal (tests and benchmarks only): which route a pt_dpmodel solves
 * by. The built-in route evaluates the stage tables inside the solver; the
 * callback route gives the same model to the public DP callback API
 * (pt_dpmodel_dp_model), so a test can show the two give the same bits. Not
 * in the ABI (issue 14: no test switch in the stable interface). */
#ifndef PT_ANALYSIS_DPMODEL_ROUTE_H
#define PT_ANALYSIS_DPMODEL_ROUTE_H

#include <powertrain/dpmodel.h>

#define PT_DPM_ROUTE_BUILTIN 0
#define PT_DPM_ROUTE_CALLBACK 1

/* PT_OK; PT_E_RANGE for another value; PT_E_INVALID_ARG for NULL. */
pt_status pt__dpmodel_set_route(pt_dpmodel *model, int32_t route);

#endif
