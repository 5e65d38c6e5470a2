/* Internal: one FMU instance, the FMI-independent part the FMI 3 and FMI 2
 * entry points (fmi3.c, fmi2.c) share: a pt_sim of the vehicle in the
 * FMU's resources, values by reference, stepping, states. Every refusal is
 * logged (category logStatusError) with the library's message and returns
 * false. */
#ifndef PT_FMU_INSTANCE_H
#define PT_FMU_INSTANCE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "analysis/sim.h"

/* level 0 information (logged only with logging on), 1 warning, 2 error */
typedef void (*pt_fmu_log_fn)(void *ctx, int level, const char *category, const char *message);

enum { PT_FI_INSTANTIATED, PT_FI_INITIALISING, PT_FI_STEPPING, PT_FI_TERMINATED };

typedef struct pt_fmu_inst {
    pt_powertrain *p;
    pt_sim *sim;
    int phase;                       /* PT_FI_* */
    double dt;                       /* the internal step */
    double start_time;               /* of the experiment */
    double rollback_limit;           /* noSetFMUStatePriorToCurrentPoint: no state from before this time */
    double last_h, last_m;           /* the last communication step and its internal steps */
    double input[PT_SIM_IN_COUNT];   /* inputs set before initialisation */
    pt_fmu_log_fn log;
    void *log_ctx;
    bool logging;
} pt_fmu_inst;

/* resource_dir: the FMU's resources/ (NULL: found from this binary's own
 * place in the unpacked archive); token: the model description's. */
pt_fmu_inst *pt_fmu_inst_new(const char *token, const char *resource_dir, pt_fmu_log_fn log, void *log_ctx,
                             bool logging);
void pt_fmu_inst_free(pt_fmu_inst *fi);
bool pt_fmu_inst_fail(pt_fmu_inst *fi, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

bool pt_fmu_inst_enter_init(pt_fmu_inst *fi, double start_time);
bool pt_fmu_inst_exit_init(pt_fmu_inst *fi);
bool pt_fmu_inst_get(pt_fmu_inst *fi, const uint32_t *vr, size_t n, double *values);
bool pt_fmu_inst_set(pt_fmu_inst *fi, const uint32_t *vr, size_t n, const double *values);
bool pt_fmu_inst_do_step(pt_fmu_inst *fi, double t, double h, bool no_state_before_t);
bool pt_fmu_inst_terminate(pt_fmu_inst *fi);
bool pt_fmu_inst_reset(pt_fmu_inst *fi);
double pt_fmu_inst_time(const pt_fmu_inst *fi);

/* States: a flat record (its own serialised form), malloc'd; *slot is the
 * importer's (a state already there is replaced, as FMI has it). */
bool pt_fmu_inst_get_state(pt_fmu_inst *fi, void **slot);
bool pt_fmu_inst_set_state(pt_fmu_inst *fi, const void *state);
void pt_fmu_state_free(void **slot);
size_t pt_fmu_state_size(const void *state);
bool pt_fmu_inst_serialize(pt_fmu_inst *fi, const void *state, void *bytes, size_t size);
bool pt_fmu_inst_deserialize(pt_fmu_inst *fi, const void *bytes, size_t n, void **slot);

#endif
