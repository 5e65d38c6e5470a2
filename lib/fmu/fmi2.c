/* The FMI 2.0 co-simulation entry points of the powertrain FMU (the only
 * symbols the binary exports: lib/fmu/fmi2.map). Every variable is a Real;
 * the Integer, Boolean and String functions, derivatives, asynchronous
 * steps and model exchange exist and return fmi2Error with a logged
 * message. */
#include "fmu/fmi2.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmu/instance.h"
#include "powertrain/model.h"

typedef struct fmi2_inst {
    pt_fmu_inst *fi;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    char name[128];
    fmi2Status last; /* of the last fmi2DoStep */
} fmi2_inst;

static void log_fmi2(void *ctx, int level, const char *category, const char *message)
{
    fmi2_inst *in = ctx;
    if (in->logger)
        in->logger(in->env, in->name, level == 2 ? fmi2Error : level == 1 ? fmi2Warning : fmi2OK, category, "%s",
                   message);
}

#define INST(c) ((fmi2_inst *)(c))
#define CORE(c) (INST(c)->fi)
#define RET(ok) ((ok) ? fmi2OK : fmi2Error)

static fmi2Status unsupported(fmi2Component c, const char *fn, const char *why)
{
    if (c) pt_fmu_inst_fail(CORE(c), "%s: not supported: %s", fn, why);
    return fmi2Error;
}

const char *fmi2GetTypesPlatform(void) { return "default"; }
const char *fmi2GetVersion(void) { return "2.0"; }

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[])
{
    (void)nCategories, (void)categories;
    if (!c) return fmi2Error;
    CORE(c)->logging = loggingOn != 0;
    return fmi2OK;
}

static int hex(char ch)
{
    if (ch >= '0' && ch <= '9') return ch - '0';
    if (ch >= 'a' && ch <= 'f') return ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') return ch - 'A' + 10;
    return -1;
}

/* The path of a file URI (RFC 8089: file:///p, file://localhost/p, file:/p),
 * percent-decoded; false for another scheme. */
static bool uri_path(char *out, size_t cap, const char *uri)
{
    const char *p;
    if (strncmp(uri, "file:///", 8) == 0) p = uri + 7;
    else if (strncmp(uri, "file://localhost/", 17) == 0) p = uri + 16;
    else if (strncmp(uri, "file:/", 6) == 0) p = uri + 5;
    else return false;
    size_t n = 0;
    for (; *p && n + 1 < cap; ++p) {
        if (*p == '%' && hex(p[1]) >= 0 && hex(p[2]) >= 0) {
            out[n++] = (char)(hex(p[1]) * 16 + hex(p[2]));
            p += 2;
        } else {
            out[n++] = *p;
        }
    }
    out[n] = 0;
    return true;
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    (void)visible;
    fmi2_inst *in = calloc(1, sizeof *in);
    if (!in) return NULL;
    if (functions) {
        in->logger = functions->logger;
        in->env = functions->componentEnvironment;
    }
    snprintf(in->name, sizeof in->name, "%s", instanceName ? instanceName : "");
    char dir[1024];
    const char *res = NULL;
    if (fmuType != fmi2CoSimulation) {
        log_fmi2(in, 2, "logStatusError", "fmi2Instantiate: this FMU is for co-simulation only");
    } else if (fmuResourceLocation && *fmuResourceLocation && !uri_path(dir, sizeof dir, fmuResourceLocation)) {
        char msg[1200];
        snprintf(msg, sizeof msg, "fmi2Instantiate: resource location %s: expected a file: URI", fmuResourceLocation);
        log_fmi2(in, 2, "logStatusError", msg);
    } else {
        if (fmuResourceLocation && *fmuResourceLocation) res = dir;
        in->fi = pt_fmu_inst_new(fmuGUID, res, log_fmi2, in, loggingOn != 0);
    }
    if (!in->fi) {
        free(in);
        return NULL;
    }
    return in;
}

void fmi2FreeInstance(fmi2Component c)
{
    if (!c) return;
    pt_fmu_inst_free(CORE(c));
    free(c);
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                               fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    (void)toleranceDefined, (void)tolerance, (void)stopTimeDefined, (void)stopTime;
    if (!c) return fmi2Error;
    if (CORE(c)->phase != PT_FI_INSTANTIATED)
        return RET(pt_fmu_inst_fail(CORE(c), "fmi2SetupExperiment: only before fmi2EnterInitializationMode"));
    CORE(c)->start_time = startTime;
    return fmi2OK;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_enter_init(CORE(c), CORE(c)->start_time));
}

fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_exit_init(CORE(c)));
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_terminate(CORE(c)));
}

fmi2Status fmi2Reset(fmi2Component c)
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_reset(CORE(c)));
}

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_get(CORE(c), vr, nvr, value));
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    if (!c) return fmi2Error;
    return RET(pt_fmu_inst_set(CORE(c), vr, nvr, value));
}

#define ONLY_REALS(c, fn) unsupported(c, fn, "every variable of this FMU is a Real")

fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2GetInteger");
}

fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2GetBoolean");
}

fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2GetString");
}

fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2SetInteger");
}

fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2SetBoolean");
}

fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[])
{
    (void)vr, (void)nvr, (void)value;
    return ONLY_REALS(c, "fmi2SetString");
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    if (!c || !FMUstate) return fmi2Error;
    return RET(pt_fmu_inst_get_state(CORE(c), FMUstate));
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate)
{
    if (!c || !FMUstate) return fmi2Error;
    return RET(pt_fmu_inst_set_state(CORE(c), FMUstate));
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate)
{
    (void)c;
    pt_fmu_state_free(FMUstate);
    return fmi2OK;
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size)
{
    if (!c || !FMUstate || !size) return fmi2Error;
    *size = pt_fmu_state_size(FMUstate);
    return fmi2OK;
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size)
{
    if (!c || !FMUstate || !serializedState) return fmi2Error;
    return RET(pt_fmu_inst_serialize(CORE(c), FMUstate, serializedState, size));
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size,
                                   fmi2FMUstate *FMUstate)
{
    if (!c || !serializedState || !FMUstate) return fmi2Error;
    return RET(pt_fmu_inst_deserialize(CORE(c), serializedState, size, FMUstate));
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                        const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                        fmi2Real dvUnknown[])
{
    (void)vUnknown_ref, (void)nUnknown, (void)vKnown_ref, (void)nKnown, (void)dvKnown, (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative = false");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs = false");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    (void)vr, (void)nvr, (void)order, (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder = 0");
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                      fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    if (!c) return fmi2Error;
    bool ok = pt_fmu_inst_do_step(CORE(c), currentCommunicationPoint, communicationStepSize,
                                  noSetFMUStatePriorToCurrentPoint != 0);
    INST(c)->last = RET(ok);
    return INST(c)->last;
}

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
}

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value)
{
    if (!c || !value) return fmi2Error;
    if (s != fmi2DoStepStatus) return unsupported(c, "fmi2GetStatus", "only fmi2DoStepStatus is known");
    *value = INST(c)->last;
    return fmi2OK;
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value)
{
    if (!c || !value) return fmi2Error;
    if (s != fmi2LastSuccessfulTime) return unsupported(c, "fmi2GetRealStatus", "only fmi2LastSuccessfulTime is known");
    *value = pt_fmu_inst_time(CORE(c));
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value)
{
    (void)s, (void)value;
    return unsupported(c, "fmi2GetIntegerStatus", "no integer status is defined");
}

fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value)
{
    if (!c || !value) return fmi2Error;
    if (s != fmi2Terminated) return unsupported(c, "fmi2GetBooleanStatus", "only fmi2Terminated is known");
    *value = CORE(c)->p->engine && CORE(c)->sim->s.fuel_empty; /* the tank ran dry: the run is over */
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value)
{
    (void)s, (void)value;
    return unsupported(c, "fmi2GetStringStatus", "no string status is defined");
}
