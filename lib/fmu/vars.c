/* The FMU's variable list from the stepping API's tables (vars.h). */
#include "fmu/vars.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

static pt_fmu_var var(int kind, int id, const char *name, const pt_sim_var_doc *doc)
{
    pt_fmu_var v = {PT_FMU_VR(kind, id), kind, id, "", doc};
    bool clash = false;
    if (kind == PT_FMU_OUTPUT)
        for (int k = 0; k < PT_SIM_IN_COUNT; ++k) clash = clash || strcmp(name, pt_sim_input_name(k)) == 0;
    snprintf(v.name, sizeof v.name, "%s%s", name, clash ? "_out" : "");
    return v;
}

bool pt__fmu_var_at(pt_fmu_var *out, size_t k, bool with_time)
{
    if (with_time) {
        if (k == 0) {
            *out = var(PT_FMU_TIME, 0, "time", NULL);
            return true;
        }
        --k;
    }
    const size_t np = PT_SIM_P_COUNT - 1; /* all parameters but dt_s (id 0) */
    if (k < np) {
        int id = (int)k + 1;
        *out = var(PT_FMU_PARAM, id, pt_sim_param_name(id), &pt__sim_param_docs[id]);
        return true;
    }
    k -= np;
    if (k < PT_SIM_IN_COUNT) {
        int id = (int)k;
        *out = var(PT_FMU_INPUT, id, pt_sim_input_name(id), &pt__sim_input_docs[id]);
        return true;
    }
    k -= PT_SIM_IN_COUNT;
    if (k < PT_SIM_OUT_COUNT) {
        int id = (int)k;
        *out = var(PT_FMU_OUTPUT, id, pt_sim_output_name(id), &pt__sim_output_docs[id]);
        return true;
    }
    return false;
}

void pt__fmu_token(char out[24], const pt_sim *sim)
{
    snprintf(out, 24, "{%016llx}", (unsigned long long)sim->fp);
}

double pt__fmu_internal_step(double step_s)
{
    double n = ceil(step_s / 0.01 - 1e-9);
    return n <= 1.0 ? step_s : step_s / n;
}
