/* One FMU instance (instance.h): the FMI state machine mapped onto
 * pt_sim's (docs/fmu.md "How the FMU steps"):
 *
 *   instantiate          pt_sim_new + pt_sim_setup (parameters may be set)
 *   enter initialisation the experiment's start time; parameters and inputs may be set
 *   exit initialisation  pt_sim_initialise, then the inputs set so far
 *   do step (t, h)       h / dt internal pt_sim_step calls; a refused step
 *                        leaves the state as it was before the call
 *   terminate / reset    pt_sim_terminate / pt_sim_reset + pt_sim_setup
 */
#define _GNU_SOURCE /* dladdr */
#include "fmu/instance.h"

#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "fmu/vars.h"

bool pt_fmu_inst_fail(pt_fmu_inst *fi, const char *fmt, ...)
{
    char msg[1200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (fi && fi->log) fi->log(fi->log_ctx, 2, "logStatusError", msg);
    return false;
}

static void inform(pt_fmu_inst *fi, const char *msg)
{
    if (fi->logging && fi->log) fi->log(fi->log_ctx, 0, "logEvents", msg);
}

static const char anchor = 0; /* an address inside this binary, for dladdr */

/* resources/ of the unpacked FMU from this binary's place in it:
 * binaries/<platform>/powertrain.so -> ../../resources/ */
static bool own_resources(char *out, size_t cap)
{
    Dl_info info;
    if (!dladdr(&anchor, &info) || !info.dli_fname) return false;
    const char *slash = strrchr(info.dli_fname, '/');
    if (!slash) return false;
    snprintf(out, cap, "%.*s/../../resources/", (int)(slash - info.dli_fname), info.dli_fname);
    return true;
}

static bool read_settings(pt_fmu_inst *fi, const char *dir)
{
    char path[1200];
    snprintf(path, sizeof path, "%s/" PT_FMU_SETTINGS_RESOURCE, dir);
    FILE *f = fopen(path, "r");
    if (!f) return pt_fmu_inst_fail(fi, "cannot read the FMU's settings %s", path);
    double dt = 0.0;
    int got = fscanf(f, "internal_step_s %lf", &dt);
    fclose(f);
    if (got != 1 || !(dt > 0.0 && dt <= 1.0))
        return pt_fmu_inst_fail(fi, "%s: expected \"internal_step_s S\" with S in (0, 1]", path);
    fi->dt = dt;
    return true;
}

static void default_inputs(pt_fmu_inst *fi)
{
    for (int k = 0; k < PT_SIM_IN_COUNT; ++k) fi->input[k] = fi->sim->s.input[k]; /* pt_sim's defaults */
}

pt_fmu_inst *pt_fmu_inst_new(const char *token, const char *resource_dir, pt_fmu_log_fn log, void *log_ctx,
                             bool logging)
{
    pt_fmu_inst probe = {.log = log, .log_ctx = log_ctx};
    char dir[1024];
    if (resource_dir && *resource_dir) snprintf(dir, sizeof dir, "%s", resource_dir);
    else if (!own_resources(dir, sizeof dir)) {
        pt_fmu_inst_fail(&probe, "no resource path given and the FMU's own place is unknown");
        return NULL;
    }
    pt_fmu_inst *fi = calloc(1, sizeof *fi);
    if (!fi) {
        pt_fmu_inst_fail(&probe, "out of memory");
        return NULL;
    }
    fi->log = log;
    fi->log_ctx = log_ctx;
    fi->logging = logging;
    fi->rollback_limit = -HUGE_VAL;
    char path[1200], want[24];
    snprintf(path, sizeof path, "%s/" PT_FMU_VEHICLE_RESOURCE, dir);
    if (!read_settings(fi, dir)) goto fail;
    if (pt_powertrain_new_from_file(&fi->p, path) != PT_OK) {
        pt_fmu_inst_fail(fi, "the vehicle %s: %s", path, pt_last_error());
        goto fail;
    }
    if (pt_sim_new(&fi->sim, fi->p) != PT_OK || pt_sim_setup(fi->sim) != PT_OK ||
        pt_sim_set_param(fi->sim, PT_SIM_P_DT, fi->dt) != PT_OK) {
        pt_fmu_inst_fail(fi, "%s", pt_last_error());
        goto fail;
    }
    pt__fmu_token(want, fi->sim);
    if (!token || strcmp(token, want) != 0) {
        pt_fmu_inst_fail(fi, "instantiation token %s does not match the vehicle in the resources (%s)",
                         token ? token : "(NULL)", want);
        goto fail;
    }
    default_inputs(fi);
    fi->phase = PT_FI_INSTANTIATED;
    inform(fi, "instantiated");
    return fi;
fail:
    pt_fmu_inst_free(fi);
    return NULL;
}

void pt_fmu_inst_free(pt_fmu_inst *fi)
{
    if (!fi) return;
    pt_sim_free(fi->sim);
    pt_powertrain_free(fi->p);
    free(fi);
}

static const char *const phase_names[] = {"instantiated", "initialisation mode", "step mode", "terminated"};

static bool in_phase(pt_fmu_inst *fi, unsigned mask, const char *fn)
{
    if ((1u << fi->phase) & mask) return true;
    return pt_fmu_inst_fail(fi, "%s: not allowed in %s", fn, phase_names[fi->phase]);
}
#define M(p) (1u << (p))

bool pt_fmu_inst_enter_init(pt_fmu_inst *fi, double start_time)
{
    if (!in_phase(fi, M(PT_FI_INSTANTIATED), "enter initialisation mode")) return false;
    if (!isfinite(start_time)) return pt_fmu_inst_fail(fi, "start time: expected a finite number");
    fi->start_time = start_time;
    fi->phase = PT_FI_INITIALISING;
    return true;
}

bool pt_fmu_inst_exit_init(pt_fmu_inst *fi)
{
    if (!in_phase(fi, M(PT_FI_INITIALISING), "exit initialisation mode")) return false;
    if (pt_sim_initialise(fi->sim) != PT_OK) return pt_fmu_inst_fail(fi, "initialisation: %s", pt_last_error());
    for (int k = 0; k < PT_SIM_IN_COUNT; ++k)
        if (pt_sim_set_input(fi->sim, (pt_sim_input)k, fi->input[k]) != PT_OK)
            return pt_fmu_inst_fail(fi, "initialisation: %s", pt_last_error());
    fi->phase = PT_FI_STEPPING;
    inform(fi, "initialised");
    return true;
}

double pt_fmu_inst_time(const pt_fmu_inst *fi)
{
    return fi->phase >= PT_FI_STEPPING ? fi->start_time + fi->sim->s.t : fi->start_time;
}

bool pt_fmu_inst_get(pt_fmu_inst *fi, const uint32_t *vr, size_t n, double *values)
{
    if (n && (!vr || !values)) return pt_fmu_inst_fail(fi, "get: NULL value references or values");
    bool ready = fi->phase >= PT_FI_STEPPING;
    const double *out = fi->sim->s.out;
    size_t k = 0;
    if (ready) /* the bench's usual call: outputs while stepping */
        for (uint32_t o; k < n && (o = vr[k] - PT_FMU_VR(PT_FMU_OUTPUT, 0)) < PT_SIM_OUT_COUNT; ++k) values[k] = out[o];
    for (; k < n; ++k) {
        int kind, id;
        if (!pt__fmu_var_of(vr[k], &kind, &id)) return pt_fmu_inst_fail(fi, "get: no variable with value reference %u", vr[k]);
        switch (kind) {
        case PT_FMU_TIME: values[k] = pt_fmu_inst_time(fi); break;
        case PT_FMU_PARAM: values[k] = fi->sim->s.param[id]; break;
        case PT_FMU_INPUT: values[k] = ready ? fi->sim->s.input[id] : fi->input[id]; break;
        default:
            if (!ready)
                return pt_fmu_inst_fail(fi, "get %s: outputs are available after the initialisation mode",
                                        pt_sim_output_name(id));
            values[k] = fi->sim->s.out[id];
        }
    }
    return true;
}

bool pt_fmu_inst_set(pt_fmu_inst *fi, const uint32_t *vr, size_t n, const double *values)
{
    if (n && (!vr || !values)) return pt_fmu_inst_fail(fi, "set: NULL value references or values");
    for (size_t k = 0; k < n; ++k) {
        uint32_t i = vr[k] - PT_FMU_VR(PT_FMU_INPUT, 0);
        if (i < PT_SIM_IN_COUNT && fi->phase == PT_FI_STEPPING) { /* the bench's usual call */
            if (pt_sim_set_input(fi->sim, (pt_sim_input)i, values[k]) != PT_OK)
                return pt_fmu_inst_fail(fi, "%s", pt_last_error());
            continue;
        }
        int kind, id;
        if (!pt__fmu_var_of(vr[k], &kind, &id)) return pt_fmu_inst_fail(fi, "set: no variable with value reference %u", vr[k]);
        if (kind == PT_FMU_PARAM) {
            if (fi->phase > PT_FI_INITIALISING)
                return pt_fmu_inst_fail(fi, "set %s: a fixed parameter, set before the end of the initialisation mode",
                                        pt_sim_param_name(id));
            if (pt_sim_set_param(fi->sim, (pt_sim_param)id, values[k]) != PT_OK)
                return pt_fmu_inst_fail(fi, "%s", pt_last_error());
        } else if (kind == PT_FMU_INPUT) {
            if (fi->phase == PT_FI_TERMINATED) return pt_fmu_inst_fail(fi, "set %s: terminated", pt_sim_input_name(id));
            if (fi->phase == PT_FI_STEPPING) {
                if (pt_sim_set_input(fi->sim, (pt_sim_input)id, values[k]) != PT_OK)
                    return pt_fmu_inst_fail(fi, "%s", pt_last_error());
            } else if (!isfinite(values[k])) { /* the rest is checked by pt_sim when initialised */
                return pt_fmu_inst_fail(fi, "set %s: expected a finite number", pt_sim_input_name(id));
            } else {
                fi->input[id] = values[k];
            }
        } else {
            return pt_fmu_inst_fail(fi, "set: value reference %u is %s, not a parameter or an input", vr[k],
                                    kind == PT_FMU_TIME ? "the time" : pt_sim_output_name(id));
        }
    }
    return true;
}

bool pt_fmu_inst_do_step(pt_fmu_inst *fi, double t, double h, bool no_state_before_t)
{
    if (!in_phase(fi, M(PT_FI_STEPPING), "do step")) return false;
    double now = pt_fmu_inst_time(fi), tol = 1e-9 * (fabs(now) > 1.0 ? fabs(now) : 1.0);
    if (!(fabs(t - now) <= tol))
        return pt_fmu_inst_fail(fi, "do step: the communication point %.17g is not the FMU's time %.17g", t, now);
    double m = fi->last_m; /* internal steps per communication step, kept while h is the same */
    if (h != fi->last_h) {
        m = round(h / fi->dt);
        if (!(m >= 1.0 && fabs(m * fi->dt - h) <= 1e-9 * h) || m > 1e9)
            return pt_fmu_inst_fail(fi, "do step: the communication step %.17g s is not a whole number of internal "
                                        "steps of %.17g s",
                                    h, fi->dt);
        fi->last_h = h;
        fi->last_m = m;
    }
    if (m == 1.0) { /* one internal step: pt_sim_step leaves the state as it was when it refuses */
        if (pt_sim_step(fi->sim) != PT_OK) return pt_fmu_inst_fail(fi, "do step at t = %.17g s: %s", now, pt_last_error());
        if (no_state_before_t) fi->rollback_limit = now;
        return true;
    }
    pt_sim_state before = fi->sim->s; /* a refused step leaves the FMU as it was */
    for (long k = 0; k < (long)m; ++k)
        if (pt_sim_step(fi->sim) != PT_OK) {
            char msg[1024];
            snprintf(msg, sizeof msg, "%s", pt_last_error());
            fi->sim->s = before;
            return pt_fmu_inst_fail(fi, "do step at t = %.17g s: %s", now, msg);
        }
    if (no_state_before_t) fi->rollback_limit = now;
    return true;
}

bool pt_fmu_inst_terminate(pt_fmu_inst *fi)
{
    if (!in_phase(fi, M(PT_FI_STEPPING), "terminate")) return false;
    if (pt_sim_terminate(fi->sim) != PT_OK) return pt_fmu_inst_fail(fi, "%s", pt_last_error());
    fi->phase = PT_FI_TERMINATED;
    inform(fi, "terminated");
    return true;
}

bool pt_fmu_inst_reset(pt_fmu_inst *fi)
{
    if (pt_sim_reset(fi->sim) != PT_OK || pt_sim_setup(fi->sim) != PT_OK ||
        pt_sim_set_param(fi->sim, PT_SIM_P_DT, fi->dt) != PT_OK)
        return pt_fmu_inst_fail(fi, "reset: %s", pt_last_error());
    default_inputs(fi);
    fi->start_time = 0.0;
    fi->rollback_limit = -HUGE_VAL;
    fi->phase = PT_FI_INSTANTIATED;
    return true;
}

/* ---- states ---------------------------------------------------------------- */

/* Record: magic, FMU phase, start time, the pt_sim snapshot (its own
 * version, checksum and vehicle fingerprint: docs/testbench.md). */
#define STATE_MAGIC 0x554d4650u /* "PFMU" */
typedef struct state_head {
    uint32_t magic;
    int32_t phase;
    double start_time;
    uint64_t snap_len;
} state_head;

size_t pt_fmu_state_size(const void *state)
{
    state_head h;
    memcpy(&h, state, sizeof h);
    return sizeof h + (size_t)h.snap_len;
}

bool pt_fmu_inst_get_state(pt_fmu_inst *fi, void **slot)
{
    if (!in_phase(fi, M(PT_FI_STEPPING) | M(PT_FI_TERMINATED), "get FMU state")) return false;
    size_t n = 0;
    pt_sim_snapshot(NULL, 0, &n, fi->sim);
    char *b = malloc(sizeof(state_head) + n);
    if (!b) return pt_fmu_inst_fail(fi, "get FMU state: out of memory");
    state_head h = {STATE_MAGIC, fi->phase, fi->start_time, n};
    memcpy(b, &h, sizeof h);
    if (pt_sim_snapshot(b + sizeof h, n, &n, fi->sim) != PT_OK) {
        free(b);
        return pt_fmu_inst_fail(fi, "get FMU state: %s", pt_last_error());
    }
    free(*slot);
    *slot = b;
    return true;
}

void pt_fmu_state_free(void **slot)
{
    if (!slot) return;
    free(*slot);
    *slot = NULL;
}

bool pt_fmu_inst_serialize(pt_fmu_inst *fi, const void *state, void *bytes, size_t size)
{
    size_t n = pt_fmu_state_size(state);
    if (size < n) return pt_fmu_inst_fail(fi, "serialize FMU state: %zu bytes given, the state needs %zu", size, n);
    memcpy(bytes, state, n);
    return true;
}

bool pt_fmu_inst_set_state(pt_fmu_inst *fi, const void *state)
{
    if (!in_phase(fi, M(PT_FI_STEPPING) | M(PT_FI_TERMINATED), "set FMU state")) return false;
    state_head h;
    memcpy(&h, state, sizeof h);
    const char *snap = (const char *)state + sizeof h;
    pt_sim_state s;
    if (h.snap_len < 40 + sizeof s) return pt_fmu_inst_fail(fi, "set FMU state: not a state of this FMU");
    memcpy(&s, snap + 40, sizeof s);
    double t = h.start_time + s.t;
    if (t < fi->rollback_limit)
        return pt_fmu_inst_fail(fi, "set FMU state: the state is of t = %.17g s, before %.17g s, the communication "
                                    "point of a step with noSetFMUStatePriorToCurrentPoint",
                                t, fi->rollback_limit);
    if (pt_sim_restore(fi->sim, snap, (size_t)h.snap_len) != PT_OK)
        return pt_fmu_inst_fail(fi, "set FMU state: %s", pt_last_error());
    fi->phase = h.phase;
    fi->start_time = h.start_time;
    return true;
}

bool pt_fmu_inst_deserialize(pt_fmu_inst *fi, const void *bytes, size_t n, void **slot)
{
    state_head h;
    if (n < sizeof h) return pt_fmu_inst_fail(fi, "deserialize FMU state: %zu bytes is not a state", n);
    memcpy(&h, bytes, sizeof h);
    if (h.magic != STATE_MAGIC || h.snap_len != n - sizeof h ||
        (h.phase != PT_FI_STEPPING && h.phase != PT_FI_TERMINATED) || !isfinite(h.start_time))
        return pt_fmu_inst_fail(fi, "deserialize FMU state: not a serialised state of this FMU");
    void *b = malloc(n);
    if (!b) return pt_fmu_inst_fail(fi, "deserialize FMU state: out of memory");
    memcpy(b, bytes, n); /* the snapshot itself is checked (checksum, vehicle, fields) when set */
    free(*slot);
    *slot = b;
    return true;
}
