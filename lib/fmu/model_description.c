/* modelDescription.xml for FMI 3.0 (specification section 2.4) and FMI 2.0
 * (section 2.2), from the variable list (vars.h): units with their SI base
 * exponents, causality, variability, start values (the powertrain's own
 * defaults, read from a pt_sim of it), descriptions. */
#include "fmu/model_description.h"

#include <math.h>
#include <string.h>

#include "core/error.h"
#include "fmu/vars.h"
#include "powertrain/model.h"

#include <powertrain/version.h>

/* A unit of the variable tables with its SI base-unit exponents (kg, m, s,
 * A, rad) and factor, and the display unit benches expect. */
typedef struct unit_def {
    const char *name;
    int kg, m, s, a, rad;
    double factor;
    const char *display;
    double display_factor;
} unit_def;

static const unit_def units[] = {
    {"s", 0, 0, 1, 0, 0, 1.0, NULL, 0.0},
    {"m", 0, 1, 0, 0, 0, 1.0, "km", 1e-3},
    {"g", 1, 0, 0, 0, 0, 1e-3, NULL, 0.0},
    {"g/s", 1, 0, -1, 0, 0, 1e-3, NULL, 0.0},
    {"m/s", 0, 1, -1, 0, 0, 1.0, "km/h", 3.6},
    {"m/s2", 0, 1, -2, 0, 0, 1.0, NULL, 0.0},
    {"1/s", 0, 0, -1, 0, 0, 1.0, NULL, 0.0},
    {"1/s2", 0, 0, -2, 0, 0, 1.0, NULL, 0.0},
    {"rad/s", 0, 0, -1, 0, 1, 1.0, "rpm", 9.549296585513721}, /* 60 / (2 pi) */
    {"N", 1, 1, -2, 0, 0, 1.0, NULL, 0.0},
    {"N.m", 1, 2, -2, 0, 0, 1.0, NULL, 0.0},
    {"W", 1, 2, -3, 0, 0, 1.0, "kW", 1e-3},
    {"A", 0, 0, 0, 1, 0, 1.0, NULL, 0.0},
    {"V", 1, 2, -3, -1, 0, 1.0, NULL, 0.0},
};

/* Every unit a variable uses is defined (checked when the description is
 * built: a unit added to the tables without its definition is an error). */
static const unit_def *unit_of(const char *name)
{
    for (size_t k = 0; k < sizeof units / sizeof *units; ++k)
        if (strcmp(units[k].name, name) == 0) return &units[k];
    return NULL;
}

static void write_units(pt_buf *b)
{
    char f[32];
    pt__buf_printf(b, "  <UnitDefinitions>\n");
    for (size_t k = 0; k < sizeof units / sizeof *units; ++k) {
        const unit_def *u = &units[k];
        pt__buf_printf(b, "    <Unit name=\"%s\">\n      <BaseUnit", u->name);
        if (u->kg) pt__buf_printf(b, " kg=\"%d\"", u->kg);
        if (u->m) pt__buf_printf(b, " m=\"%d\"", u->m);
        if (u->s) pt__buf_printf(b, " s=\"%d\"", u->s);
        if (u->a) pt__buf_printf(b, " A=\"%d\"", u->a);
        if (u->rad) pt__buf_printf(b, " rad=\"%d\"", u->rad);
        if (u->factor != 1.0) pt__buf_printf(b, " factor=\"%s\"", pt__fmt_double(f, u->factor));
        pt__buf_printf(b, "/>\n");
        if (u->display)
            pt__buf_printf(b, "      <DisplayUnit name=\"%s\" factor=\"%s\"/>\n", u->display,
                          pt__fmt_double(f, u->display_factor));
        pt__buf_printf(b, "    </Unit>\n");
    }
    pt__buf_printf(b, "  </UnitDefinitions>\n");
}

static const char *causality(int kind)
{
    switch (kind) {
    case PT_FMU_TIME: return "independent";
    case PT_FMU_PARAM: return "parameter";
    case PT_FMU_INPUT: return "input";
    default: return "output";
    }
}

static const char *variability(const pt_fmu_var *v)
{
    if (v->kind == PT_FMU_PARAM) return "fixed";
    return v->doc && v->doc->discrete ? "discrete" : "continuous";
}

/* The start value of a parameter or input: the simulation's default. */
static double start_of(const pt_sim *sim, const pt_fmu_var *v)
{
    return v->kind == PT_FMU_PARAM ? sim->s.param[v->id] : sim->s.input[v->id];
}

pt_status pt__fmu_write_model_description(pt_buf *b, const pt_powertrain *p, int fmi, double step_s)
{
    pt_sim *sim = NULL;
    pt_status st = pt_sim_new(&sim, p);
    if (st != PT_OK) return st;
    char token[24], num[32], num2[32];
    pt__fmu_token(token, sim);
    bool v3 = fmi == 3;
    const char *name = p->name[0] ? p->name : "powertrain";
    pt__buf_printf(b, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription\n  fmiVersion=\"%s\"\n  modelName=\"",
                  v3 ? "3.0" : "2.0");
    pt__buf_xml(b, name);
    pt__buf_printf(b, "\"\n  %s=\"%s\"\n  description=\"", v3 ? "instantiationToken" : "guid", token);
    pt__buf_printf(b, "Forward simulation of the %s powertrain ", pt__powertrain_arch_name(p));
    pt__buf_xml(b, name);
    pt__buf_printf(b, " (libpowertrain, docs/fmu.md)\"\n  generationTool=\"libpowertrain %s\"\n"
                     "  variableNamingConvention=\"flat\"%s>\n",
                  PT_VERSION_STRING, v3 ? "" : "\n  numberOfEventIndicators=\"0\"");
    double dt = pt__fmu_internal_step(step_s);
    if (v3)
        pt__buf_printf(b, "  <CoSimulation\n    modelIdentifier=\"%s\"\n    canGetAndSetFMUState=\"true\"\n"
                         "    canSerializeFMUState=\"true\"\n    canHandleVariableCommunicationStepSize=\"true\"\n"
                         "    fixedInternalStepSize=\"%s\"\n    hasEventMode=\"false\"/>\n",
                      PT_FMU_MODEL_IDENTIFIER, pt__fmt_double(num, dt));
    else
        pt__buf_printf(b, "  <CoSimulation\n    modelIdentifier=\"%s\"\n    canHandleVariableCommunicationStepSize=\"true\"\n"
                         "    canNotUseMemoryManagementFunctions=\"true\"\n    canGetAndSetFMUstate=\"true\"\n"
                         "    canSerializeFMUstate=\"true\"/>\n",
                      PT_FMU_MODEL_IDENTIFIER);
    write_units(b);
    pt__buf_printf(b, "  <LogCategories>\n"
                     "    <Category name=\"logStatusError\" description=\"refused calls and inputs, with the reason\"/>\n"
                     "    <Category name=\"logEvents\" description=\"instantiation, initialisation, termination\"/>\n"
                     "  </LogCategories>\n");
    pt__buf_printf(b, "  <DefaultExperiment startTime=\"0\" stepSize=\"%s\"/>\n  <ModelVariables>\n",
                  pt__fmt_double(num2, step_s));
    pt_fmu_var v;
    for (size_t k = 0; pt__fmu_var_at(&v, k, v3); ++k) {
        const char *unit = v.doc ? v.doc->unit : "s";
        if (unit[0] && !unit_of(unit)) {
            pt_sim_free(sim);
            return pt__error(PT_E_INTERNAL, "FMU: variable %s: unit \"%s\" has no definition", v.name, unit);
        }
        const char *desc = v.doc ? v.doc->description : "simulated time";
        if (v3) {
            pt__buf_printf(b, "    <Float64 name=\"%s\" valueReference=\"%u\" causality=\"%s\" variability=\"%s\"", v.name,
                          (unsigned)v.vr, causality(v.kind), variability(&v));
        } else {
            pt__buf_printf(b, "    <ScalarVariable name=\"%s\" valueReference=\"%u\" causality=\"%s\" variability=\"%s\"",
                          v.name, (unsigned)v.vr, causality(v.kind), variability(&v));
        }
        pt__buf_printf(b, " description=\"");
        pt__buf_xml(b, desc);
        pt__buf_printf(b, "\"");
        if (!v3) pt__buf_printf(b, ">\n      <Real");
        if (unit[0]) pt__buf_printf(b, " unit=\"%s\"", unit);
        if (v.kind == PT_FMU_PARAM || v.kind == PT_FMU_INPUT)
            pt__buf_printf(b, " start=\"%s\"", pt__fmt_double(num, start_of(sim, &v)));
        pt__buf_printf(b, v3 ? "/>\n" : "/>\n    </ScalarVariable>\n");
    }
    pt__buf_printf(b, "  </ModelVariables>\n  <ModelStructure>\n");
    /* the outputs, then the same as the initial unknowns (initial = calculated) */
    for (int pass = 0; pass < 2; ++pass) {
        if (!v3) pt__buf_printf(b, pass ? "    <InitialUnknowns>\n" : "    <Outputs>\n");
        for (size_t k = 0; pt__fmu_var_at(&v, k, v3); ++k) {
            if (v.kind != PT_FMU_OUTPUT) continue;
            if (v3) pt__buf_printf(b, "    <%s valueReference=\"%u\"/>\n", pass ? "InitialUnknown" : "Output", (unsigned)v.vr);
            else pt__buf_printf(b, "      <Unknown index=\"%zu\"/>\n", k + 1); /* 1-based index in ModelVariables */
        }
        if (!v3) pt__buf_printf(b, pass ? "    </InitialUnknowns>\n" : "    </Outputs>\n");
    }
    pt__buf_printf(b, "  </ModelStructure>\n</fmiModelDescription>\n");
    pt_sim_free(sim);
    if (b->failed) return pt__error(PT_E_NOMEM, "FMU: out of memory writing the model description");
    return PT_OK;
}

pt_status pt__fmu_check_args(int32_t fmi, double step_s, const char *fn)
{
    char a[32];
    if (fmi != 2 && fmi != 3) return pt__error(PT_E_RANGE, "%s: fmi_version: expected 2 or 3, got %d", fn, (int)fmi);
    if (!(step_s >= 1e-4 && step_s <= 60.0))
        return pt__error(PT_E_RANGE, "%s: step_s: expected a communication step in [0.0001, 60] s, got %s", fn,
                        pt__fmt_double(a, step_s));
    return PT_OK;
}
