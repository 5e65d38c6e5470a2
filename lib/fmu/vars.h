/* Internal: the FMU's variables, generated from the stepping API's tables
 * (the names of pt_sim_param_name/input_name/output_name, the units and
 * descriptions of pt_sim_*_docs; the outputs that repeat an input's name,
 * the pedals and the target speed in use, get the suffix "_out", since an
 * FMU's names are unique). One list for the model description the
 * exporter writes and for the value references the FMU binaries serve. */
#ifndef PT_FMU_VARS_H
#define PT_FMU_VARS_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "analysis/sim.h"

/* Value references: time 0 (FMI 3's independent variable), then a block of
 * 1000 per kind, the stepping API's id within it. */
enum { PT_FMU_TIME = 0, PT_FMU_PARAM = 1, PT_FMU_INPUT = 2, PT_FMU_OUTPUT = 3 };
#define PT_FMU_VR(kind, id) ((uint32_t)(kind) * 1000u + (uint32_t)(id))

typedef struct pt_fmu_var {
    uint32_t vr;
    int kind;                  /* PT_FMU_* */
    int id;                    /* the pt_sim_param / _input / _output id */
    char name[64];             /* the stepping API's name; an output named as an input gets "_out" */
    const pt_sim_var_doc *doc; /* NULL for time */
} pt_fmu_var;

/* The variables in model-description order (time first when with_time:
 * FMI 3); false past the end. The step size dt_s is the FMU's own choice
 * (fixedInternalStepSize), not a variable. */
bool pt__fmu_var_at(pt_fmu_var *out, size_t k, bool with_time);

/* The kind and id of a value reference; false for one the FMU lacks. */
static inline bool pt__fmu_var_of(uint32_t vr, int *kind, int *id)
{
    uint32_t k = vr / 1000u, i = vr % 1000u;
    if (vr == 0) {
        *kind = PT_FMU_TIME;
        *id = 0;
        return true;
    }
    if ((k == PT_FMU_PARAM && i >= 1 && i < PT_SIM_P_COUNT) || (k == PT_FMU_INPUT && i < PT_SIM_IN_COUNT) ||
        (k == PT_FMU_OUTPUT && i < PT_SIM_OUT_COUNT)) {
        *kind = (int)k;
        *id = (int)i;
        return true;
    }
    return false;
}

/* The model identifier (binary name) of every exported FMU, the resource
 * files, and the token: "{" 16 hex digits of the powertrain's fingerprint
 * (pt_sim's, FNV-1a 64 of its JSON) "}". */
#define PT_FMU_MODEL_IDENTIFIER "powertrain"
#define PT_FMU_VEHICLE_RESOURCE "vehicle.json"
#define PT_FMU_SETTINGS_RESOURCE "settings.txt"
void pt__fmu_token(char out[24], const pt_sim *sim);

/* The internal step for a communication step: the largest step <= 10 ms
 * that divides it into whole steps. */
double pt__fmu_internal_step(double step_s);

#endif
