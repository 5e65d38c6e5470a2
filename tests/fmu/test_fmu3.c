/* An FMI 3.0 importer, written from the standard: export the vehicles of
 * every architecture, unpack, read modelDescription.xml, dlopen the
 * binary, instantiate, run a drive cycle with the built-in driver and
 * compare every output with pt_sim on the same vehicle and inputs bit for
 * bit; get, serialise, deserialise and set the state mid-cycle and check
 * the continuation is bit-identical; noSetFMUStatePriorToCurrentPoint;
 * the dynamometer with a commanded gear; two instances of different
 * vehicles in one process; the refusals (each fmi3Error with a logged
 * message); terminate, reset, free.
 * Usage: test_fmu3 DATA_DIR (tests/data); PT_FMU_DIR names the binaries. */
#include <dlfcn.h>
#include <stdbool.h>

#include "fmu_import.h"

/* FMI 3.0 types and the functions used here (specification 2.2) */
typedef void *Inst;
typedef int Status; /* fmi3OK 0, fmi3Warning 1, fmi3Discard 2, fmi3Error 3, fmi3Fatal 4 */
enum { OK = 0, ERROR = 3 };
typedef void (*LogFn)(void *env, Status status, const char *category, const char *message);
typedef Inst (*InstantiateCS)(const char *name, const char *token, const char *resources, bool visible, bool logging,
                              bool event_mode, bool early_return, const uint32_t *required, size_t n_required,
                              void *env, LogFn log, void *intermediate);
typedef void (*FreeFn)(Inst);
typedef Status (*EnterInitFn)(Inst, bool tol_defined, double tol, double start, bool stop_defined, double stop);
typedef Status (*InstFn)(Inst);
typedef Status (*GetF64)(Inst, const uint32_t *vr, size_t nvr, double *values, size_t n);
typedef Status (*SetF64)(Inst, const uint32_t *vr, size_t nvr, const double *values, size_t n);
typedef Status (*GetI32)(Inst, const uint32_t *vr, size_t nvr, int32_t *values, size_t n);
typedef Status (*DoStepFn)(Inst, double t, double h, bool no_prior, bool *event, bool *terminate, bool *early,
                           double *last);
typedef Status (*GetStateFn)(Inst, void **state);
typedef Status (*SetStateFn)(Inst, void *state);
typedef Status (*FreeStateFn)(Inst, void **state);
typedef Status (*StateSizeFn)(Inst, void *state, size_t *size);
typedef Status (*SerializeFn)(Inst, void *state, uint8_t *bytes, size_t size);
typedef Status (*DeserializeFn)(Inst, const uint8_t *bytes, size_t size, void **state);
typedef const char *(*VersionFn)(void);

typedef struct fmu3 {
    void *lib;
    char dir[512], xml_token[64];
    char *xml;
    fi_refs r;
    InstantiateCS instantiate;
    FreeFn free_instance;
    EnterInitFn enter_init;
    InstFn exit_init, terminate, reset, enter_event;
    GetF64 get;
    SetF64 set;
    GetI32 get_i32;
    DoStepFn do_step;
    GetStateFn get_state;
    SetStateFn set_state;
    FreeStateFn free_state;
    StateSizeFn state_size;
    SerializeFn serialize;
    DeserializeFn deserialize;
    VersionFn version;
} fmu3;

static const char *data_dir = "tests/data";

static void logger(void *env, Status status, const char *category, const char *message)
{
    (void)env;
    if (status >= ERROR) {
        snprintf(fi_last_log, sizeof fi_last_log, "[%s] %s", category, message);
        ++fi_log_count;
    }
}

static void *sym(void *lib, const char *name)
{
    void *f = dlsym(lib, name);
    if (!f) fprintf(stderr, "missing %s\n", name);
    CHECK(f != NULL);
    return f;
}

/* a function pointer from dlsym (memcpy: ISO C has no object-to-function pointer cast) */
#define LOAD(field, name)                   \
    do {                                    \
        void *p_ = sym(f->lib, name);       \
        memcpy(&(field), &p_, sizeof p_);   \
    } while (0)

/* Export p, unpack it in fi_tmp/tag, load the binary. */
static bool load(fmu3 *f, const pt_powertrain *p, const char *tag)
{
    memset(f, 0, sizeof *f);
    char path[600];
    snprintf(f->dir, sizeof f->dir, "%s/%s", fi_tmp, tag);
    snprintf(path, sizeof path, "%s.fmu", f->dir);
    CHECK_OK(pt_fmu_export(path, p, 3, 0.01));
    if (fi_unzip(path, f->dir) < 8) {
        CHECK(!"unzip");
        return false;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", f->dir);
    f->xml = fi_read(path, NULL);
    CHECK(f->xml != NULL);
    if (!f->xml) return false;
    fi_attr(f->xml_token, sizeof f->xml_token, f->xml, NULL, "instantiationToken");
    char ident[64];
    fi_attr(ident, sizeof ident, f->xml, NULL, "fmiVersion");
    CHECK(strcmp(ident, "3.0") == 0);
    const char *cs = strstr(f->xml, "<CoSimulation");
    CHECK(cs && strstr(cs, "modelIdentifier=\"powertrain\"") && strstr(cs, "canGetAndSetFMUState=\"true\"") &&
          strstr(cs, "canSerializeFMUState=\"true\""));
    fi_refs_of(&f->r, f->xml);
    snprintf(path, sizeof path, "%s/binaries/x86_64-linux/powertrain.so", f->dir);
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
    CHECK(f->lib != NULL);
    if (!f->lib) return false;
    LOAD(f->instantiate, "fmi3InstantiateCoSimulation");
    LOAD(f->free_instance, "fmi3FreeInstance");
    LOAD(f->enter_init, "fmi3EnterInitializationMode");
    LOAD(f->exit_init, "fmi3ExitInitializationMode");
    LOAD(f->terminate, "fmi3Terminate");
    LOAD(f->reset, "fmi3Reset");
    LOAD(f->enter_event, "fmi3EnterEventMode");
    LOAD(f->get, "fmi3GetFloat64");
    LOAD(f->set, "fmi3SetFloat64");
    LOAD(f->get_i32, "fmi3GetInt32");
    LOAD(f->do_step, "fmi3DoStep");
    LOAD(f->get_state, "fmi3GetFMUState");
    LOAD(f->set_state, "fmi3SetFMUState");
    LOAD(f->free_state, "fmi3FreeFMUState");
    LOAD(f->state_size, "fmi3SerializedFMUStateSize");
    LOAD(f->serialize, "fmi3SerializeFMUState");
    LOAD(f->deserialize, "fmi3DeserializeFMUState");
    LOAD(f->version, "fmi3GetVersion");
    return f->instantiate && f->version && strcmp(f->version(), "3.0") == 0;
}

static void unload(fmu3 *f)
{
    if (f->lib) dlclose(f->lib);
    free(f->xml);
}

static Inst start(const fmu3 *f)
{
    char res[600];
    snprintf(res, sizeof res, "%s/resources/", f->dir);
    Inst in = f->instantiate("car", f->xml_token, res, false, false, false, false, NULL, 0, NULL, logger, NULL);
    CHECK(in != NULL);
    if (!in) return NULL;
    CHECK(f->enter_init(in, false, 0.0, 0.0, false, 0.0) == OK);
    CHECK(f->exit_init(in) == OK);
    return in;
}

/* One communication step of both: the same inputs, then every output equal. */
static bool step_both(const fmu3 *f, Inst in, pt_sim *ref, const uint32_t *vr, const double *values, int n,
                      const pt_sim_input *ids, double t)
{
    for (int k = 0; k < n; ++k) CHECK_OK(pt_sim_set_input(ref, ids[k], values[k]));
    if (f->set(in, vr, (size_t)n, values, (size_t)n) != OK) return false;
    bool term = true, event = true, early = true;
    double last = -1.0;
    if (f->do_step(in, t, 0.01, false, &event, &term, &early, &last) != OK) return false;
    CHECK_OK(pt_sim_step(ref));
    double a[PT_SIM_OUT_COUNT], b[PT_SIM_OUT_COUNT];
    CHECK_OK(pt_sim_get_outputs(a, PT_SIM_OUT_COUNT, ref));
    if (f->get(in, f->r.out, PT_SIM_OUT_COUNT, b, PT_SIM_OUT_COUNT) != OK) return false;
    static int shown = 0;
    if (memcmp(a, b, sizeof a) != 0 && shown < 3) {
        ++shown;
        for (int k = 0; k < PT_SIM_OUT_COUNT; ++k)
            if (memcmp(&a[k], &b[k], sizeof a[k]) != 0)
                fprintf(stderr, "t = %.2f s: %s: pt_sim %.17g, FMU %.17g\n", t, pt_sim_output_name(k), a[k], b[k]);
    }
    return memcmp(a, b, sizeof a) == 0 && !event && !early && last == a[PT_SIM_OUT_TIME];
}

/* A drive cycle with the built-in driver through the FMU and pt_sim. */
static void run_cycle(const char *file, const char *cycle_name, double seconds, bool with_states)
{
    char path[512];
    snprintf(path, sizeof path, "%s/powertrains/%s", data_dir, file);
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    CHECK_OK(pt_cycle_new_builtin(&c, cycle_name));
    fmu3 f;
    if (!p || !c || !load(&f, p, file)) return;
    Inst in = start(&f);
    pt_sim *ref = fi_reference(p, 0.01);
    const pt_sim_input ids[2] = {PT_SIM_IN_TARGET_SPEED, PT_SIM_IN_TARGET_ACCEL};
    const uint32_t vr[2] = {f.r.in[PT_SIM_IN_TARGET_SPEED], f.r.in[PT_SIM_IN_TARGET_ACCEL]};
    size_t steps = (size_t)(seconds / 0.01 + 0.5), mismatch = 0;
    void *saved = NULL;
    size_t saved_at = steps / 2;
    enum { AFTER = 500 };
    static double after[AFTER][PT_SIM_OUT_COUNT];
    uint8_t *bytes = NULL;
    size_t nbytes = 0;
    for (size_t k = 0; k < steps && in; ++k) {
        double v[2];
        fi_cycle_inputs(c, k, 0.01, &v[0], &v[1]);
        if (!step_both(&f, in, ref, vr, v, 2, ids, (double)k * 0.01)) ++mismatch;
        if (with_states && k + 1 == saved_at) { /* the state after step k, and its serialised form */
            CHECK(f.get_state(in, &saved) == OK);
            CHECK(f.state_size(in, saved, &nbytes) == OK && nbytes > 100);
            bytes = malloc(nbytes);
            CHECK(f.serialize(in, saved, bytes, nbytes) == OK);
        }
        if (with_states && k >= saved_at && k < saved_at + AFTER)
            CHECK(f.get(in, f.r.out, PT_SIM_OUT_COUNT, after[k - saved_at], PT_SIM_OUT_COUNT) == OK);
    }
    printf("%s on %s: %zu steps of 10 ms through fmi3DoStep, %zu differ from pt_sim\n", file, cycle_name, steps, mismatch);
    CHECK(mismatch == 0);
    double dist_fmu, dist_ref;
    CHECK(f.get(in, &f.r.out[PT_SIM_OUT_DISTANCE], 1, &dist_fmu, 1) == OK);
    CHECK_OK(pt_sim_get_output(&dist_ref, ref, PT_SIM_OUT_DISTANCE));
    CHECK(dist_fmu == dist_ref && dist_fmu > 1000.0);
    if (with_states && saved) {
        /* back to mid-cycle twice: from the state, and from its serialised copy */
        for (int pass = 0; pass < 2; ++pass) {
            void *st = NULL;
            if (pass == 0) st = saved;
            else CHECK(f.deserialize(in, bytes, nbytes, &st) == OK);
            CHECK(f.set_state(in, st) == OK);
            size_t same = 0;
            for (size_t k = saved_at; k < saved_at + AFTER; ++k) {
                double v[2], o[PT_SIM_OUT_COUNT];
                fi_cycle_inputs(c, k, 0.01, &v[0], &v[1]);
                CHECK(f.set(in, vr, 2, v, 2) == OK);
                CHECK(f.do_step(in, (double)k * 0.01, 0.01, false, NULL, NULL, NULL, NULL) == OK);
                CHECK(f.get(in, f.r.out, PT_SIM_OUT_COUNT, o, PT_SIM_OUT_COUNT) == OK);
                same += memcmp(o, after[k - saved_at], sizeof o) == 0;
            }
            CHECK(same == AFTER);
            if (pass == 1) CHECK(f.free_state(in, &st) == OK && st == NULL);
        }
        printf("  state saved at %.2f s, restored (and from %zu serialised bytes): %d steps bit-identical\n",
               saved_at * 0.01, nbytes, AFTER);
        /* noSetFMUStatePriorToCurrentPoint: the importer's promise, held to */
        double t = (double)(saved_at + AFTER) * 0.01;
        CHECK(f.do_step(in, t, 0.01, true, NULL, NULL, NULL, NULL) == OK);
        fi_log_count = 0;
        CHECK(f.set_state(in, saved) == ERROR);
        CHECK(fi_log_count == 1 && strstr(fi_last_log, "noSetFMUStatePriorToCurrentPoint") != NULL);
        CHECK(f.free_state(in, &saved) == OK);
        free(bytes);
    }
    CHECK(f.terminate(in) == OK);
    f.free_instance(in);
    pt_sim_free(ref);
    unload(&f);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Two vehicles in one process, interleaved, each equal to its pt_sim; the
 * dynamometer with a commanded gear on one of them. */
static void two_instances(void)
{
    char path[512];
    pt_powertrain *p1 = NULL, *p2 = NULL;
    snprintf(path, sizeof path, "%s/powertrains/conventional_simple.json", data_dir);
    CHECK_OK(pt_powertrain_new_from_file(&p1, path));
    CHECK_OK(pt_powertrain_new_builtin(&p2, "paper001_tmed_phev"));
    fmu3 f1, f2;
    if (!p1 || !p2 || !load(&f1, p1, "two_a") || !load(&f2, p2, "two_b")) return;
    CHECK(strcmp(f1.xml_token, f2.xml_token) != 0);
    Inst a = start(&f1), b = start(&f2);
    /* the reference is the built-in object itself: its JSON text (resources/vehicle.json) reads
     * back to the same bits (numbers are written as the shortest exact text, lib/core/json.c) */
    pt_sim *ra = fi_reference(p1, 0.01), *rb = fi_reference(p2, 0.01);
    const pt_sim_input pedal_ids[2] = {PT_SIM_IN_ACCEL_PEDAL, PT_SIM_IN_GEAR};
    const pt_sim_input dyno_ids[3] = {PT_SIM_IN_WHEEL_SPEED, PT_SIM_IN_GEAR, PT_SIM_IN_ACCEL_PEDAL};
    const uint32_t va[2] = {f1.r.in[PT_SIM_IN_ACCEL_PEDAL], f1.r.in[PT_SIM_IN_GEAR]};
    const uint32_t vb[3] = {f2.r.in[PT_SIM_IN_WHEEL_SPEED], f2.r.in[PT_SIM_IN_GEAR], f2.r.in[PT_SIM_IN_ACCEL_PEDAL]};
    size_t bad = 0;
    for (int k = 0; k < 2000 && a && b; ++k) {
        double ia[2] = {k < 1000 ? 0.5 : 0.1, k < 500 ? 1 : k < 1500 ? 2 : 0};
        double ib[3] = {k * 0.01, k < 1000 ? 1 : 2, 0.4}; /* a wheel-speed ramp of 1 rad/s^2 */
        bad += !step_both(&f1, a, ra, va, ia, 2, pedal_ids, k * 0.01);
        bad += !step_both(&f2, b, rb, vb, ib, 3, dyno_ids, k * 0.01);
    }
    double gear, hub;
    CHECK(f2.get(b, &f2.r.out[PT_SIM_OUT_GEAR], 1, &gear, 1) == OK && gear == 2.0);
    CHECK(f2.get(b, &f2.r.out[PT_SIM_OUT_WHEEL_TORQUE], 1, &hub, 1) == OK && hub > 0.0);
    printf("two instances (conventional_simple on pedals, paper001_tmed_phev on the dynamometer): 2 x 2000 steps, "
           "%zu differ\n",
           bad);
    CHECK(bad == 0);
    f1.free_instance(a);
    f2.free_instance(b);
    pt_sim_free(ra);
    pt_sim_free(rb);
    unload(&f1);
    unload(&f2);
    pt_powertrain_free(p1);
    pt_powertrain_free(p2);
}

#define REFUSED(call, text)                                                                            \
    do {                                                                                               \
        fi_log_count = 0;                                                                              \
        CHECK((call) == ERROR);                                                                        \
        CHECK(fi_log_count == 1);                                                                      \
        if (!strstr(fi_last_log, text)) fprintf(stderr, "logged \"%s\", wanted \"%s\"\n", fi_last_log, text); \
        CHECK(strstr(fi_last_log, text) != NULL);                                                      \
    } while (0)

/* Every refusal is fmi3Error with a logged message, and changes nothing. */
static void refusals(void)
{
    char path[512];
    pt_powertrain *p = NULL;
    snprintf(path, sizeof path, "%s/powertrains/bev_simple.json", data_dir);
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    fmu3 f;
    if (!p || !load(&f, p, "refusals")) return;
    char res[600];
    snprintf(res, sizeof res, "%s/resources/", f.dir);
    fi_log_count = 0;
    CHECK(f.instantiate("x", "{0000000000000000}", res, false, false, false, false, NULL, 0, NULL, logger, NULL) == NULL);
    CHECK(fi_log_count == 1 && strstr(fi_last_log, "does not match the vehicle") != NULL);
    CHECK(f.instantiate("x", f.xml_token, res, false, false, true, false, NULL, 0, NULL, logger, NULL) == NULL);
    fi_log_count = 0;
    CHECK(f.instantiate("x", f.xml_token, "/nonexistent/", false, false, false, false, NULL, 0, NULL, logger, NULL) ==
          NULL);
    CHECK(fi_log_count == 1 && strstr(fi_last_log, "cannot read the FMU's settings /nonexistent/") != NULL);
    /* no resource path: the binary finds resources/ from its own place in the unpacked archive */
    Inst own = f.instantiate("x", f.xml_token, NULL, false, false, false, false, NULL, 0, NULL, logger, NULL);
    CHECK(own != NULL);
    f.free_instance(own);
    Inst in = f.instantiate("x", f.xml_token, res, false, false, false, false, NULL, 0, NULL, logger, NULL);
    CHECK(in != NULL);
    if (!in) return;
    double out_v;
    REFUSED(f.get(in, &f.r.out[PT_SIM_OUT_SPEED], 1, &out_v, 1), "outputs are available after the initialisation mode");
    REFUSED(f.do_step(in, 0.0, 0.01, false, NULL, NULL, NULL, NULL), "do step: not allowed in instantiated");
    double soc = 0.7;
    CHECK(f.set(in, &f.r.par[PT_SIM_P_INITIAL_SOC], 1, &soc, 1) == OK);
    CHECK(f.enter_init(in, false, 0.0, 0.0, false, 0.0) == OK);
    CHECK(f.exit_init(in) == OK);
    CHECK(f.get(in, &f.r.out[PT_SIM_OUT_SOC], 1, &out_v, 1) == OK && out_v == 0.7);
    REFUSED(f.set(in, &f.r.par[PT_SIM_P_INITIAL_SOC], 1, &soc, 1), "initial_soc: a fixed parameter");
    REFUSED(f.set(in, &f.r.out[PT_SIM_OUT_SPEED], 1, &soc, 1), "not a parameter or an input");
    const uint32_t nowhere = 999999;
    REFUSED(f.get(in, &nowhere, 1, &out_v, 1), "no variable with value reference 999999");
    int32_t i32;
    REFUSED(f.get_i32(in, &f.r.out[PT_SIM_OUT_GEAR], 1, &i32, 1), "fmi3GetInt32: not supported");
    REFUSED(f.enter_event(in), "fmi3EnterEventMode: not supported");
    REFUSED(f.do_step(in, 0.0, 0.015, false, NULL, NULL, NULL, NULL), "not a whole number of internal steps");
    REFUSED(f.do_step(in, 5.0, 0.01, false, NULL, NULL, NULL, NULL), "is not the FMU's time");
    double pedal = 1.5;
    REFUSED(f.set(in, &f.r.in[PT_SIM_IN_ACCEL_PEDAL], 1, &pedal, 1), "input accel_pedal: expected a number in [0, 1]");
    REFUSED(f.set(in, &f.r.in[PT_SIM_IN_ACCEL_PEDAL], 1, NULL, 1), "set: NULL value references or values");
    REFUSED(f.get(in, f.r.out, 2, &out_v, 1), "fmi3GetFloat64: 1 values for 2 scalar references");
    REFUSED(f.do_step(in, 0.0, NAN, false, NULL, NULL, NULL, NULL), "not a whole number of internal steps");
    REFUSED(f.do_step(in, 0.0, -0.01, false, NULL, NULL, NULL, NULL), "not a whole number of internal steps");
    REFUSED(f.do_step(in, NAN, 0.01, false, NULL, NULL, NULL, NULL), "is not the FMU's time");
    /* a state with one bit flipped: deserialised, then refused when set (the snapshot's checksum) */
    void *st = NULL, *bad = NULL;
    size_t n = 0;
    CHECK(f.get_state(in, &st) == OK && f.state_size(in, st, &n) == OK);
    uint8_t *bytes = malloc(n);
    CHECK(f.serialize(in, st, bytes, n) == OK);
    bytes[n - 9] ^= 1;
    CHECK(f.deserialize(in, bytes, n, &bad) == OK);
    REFUSED(f.set_state(in, bad), "set FMU state: pt_sim_restore: the snapshot is corrupted (checksum mismatch)");
    REFUSED(f.deserialize(in, bytes, 10, &bad), "deserialize FMU state: 10 bytes is not a state");
    REFUSED(f.serialize(in, st, bytes, n - 1), "bytes given, the state needs");
    CHECK(f.free_state(in, &bad) == OK && f.free_state(in, &st) == OK && bad == NULL && st == NULL);
    free(bytes);
    /* the driver and the dynamometer both on: the step is refused, nothing changes */
    double both[2] = {10.0, 20.0}, before[PT_SIM_OUT_COUNT], after[PT_SIM_OUT_COUNT];
    const uint32_t vr2[2] = {f.r.in[PT_SIM_IN_TARGET_SPEED], f.r.in[PT_SIM_IN_WHEEL_SPEED]};
    CHECK(f.set(in, vr2, 2, both, 2) == OK);
    CHECK(f.get(in, f.r.out, PT_SIM_OUT_COUNT, before, PT_SIM_OUT_COUNT) == OK);
    REFUSED(f.do_step(in, 0.0, 0.01, false, NULL, NULL, NULL, NULL), "are both on: set one of them < 0");
    CHECK(f.get(in, f.r.out, PT_SIM_OUT_COUNT, after, PT_SIM_OUT_COUNT) == OK);
    CHECK(memcmp(before, after, sizeof before) == 0);
    /* a multi-step communication step (5 internal steps) is fine */
    double off = -1.0;
    CHECK(f.set(in, &f.r.in[PT_SIM_IN_TARGET_SPEED], 1, &off, 1) == OK);
    CHECK(f.do_step(in, 0.0, 0.05, false, NULL, NULL, NULL, NULL) == OK);
    double t;
    CHECK(f.get(in, &f.r.out[PT_SIM_OUT_TIME], 1, &t, 1) == OK && fabs(t - 0.05) < 1e-12);
    /* reset: back to instantiated, the parameters at their defaults */
    CHECK(f.reset(in) == OK);
    CHECK(f.enter_init(in, false, 0.0, 0.0, false, 0.0) == OK);
    CHECK(f.exit_init(in) == OK);
    CHECK(f.get(in, &f.r.out[PT_SIM_OUT_TIME], 1, &t, 1) == OK && t == 0.0);
    CHECK(f.terminate(in) == OK);
    REFUSED(f.do_step(in, 0.0, 0.01, false, NULL, NULL, NULL, NULL), "do step: not allowed in terminated");
    f.free_instance(in);
    unload(&f);
    pt_powertrain_free(p);
}

int main(int argc, char **argv)
{
    if (argc > 1) data_dir = argv[1];
    fi_tmpdir();
    /* every architecture of the forward simulation */
    run_cycle("p2_simple.json", "WLTC_3b", 1800.0, true);
    run_cycle("bev_simple.json", "WLTC_3b", 600.0, true);
    run_cycle("conventional_simple.json", "UDDS", 600.0, false);
    run_cycle("coupled_simple.json", "UDDS", 600.0, false);
    run_cycle("series_simple.json", "UDDS", 600.0, true);
    two_instances();
    refusals();
    fi_cleanup();
    return pt_test_done("fmu3");
}
