/* An FMI 2.0 importer, written from the standard: export, unpack, read
 * modelDescription.xml, dlopen binaries/linux64, fmi2Instantiate with a
 * file: URI, a drive cycle with the built-in driver compared with pt_sim
 * bit for bit, the state got, serialised, deserialised and set mid-cycle
 * (bit-identical continuation), two vehicles in one process, refusals
 * (fmi2Error with a logged message), terminate, free.
 * Usage: test_fmu2 DATA_DIR (tests/data); PT_FMU_DIR names the binaries. */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdbool.h>

#include "fmu_import.h"

/* FMI 2.0 types and the functions used here (specification 2.1, 4.2) */
typedef void *Comp;
typedef int Status; /* fmi2OK 0, Warning 1, Discard 2, Error 3, Fatal 4, Pending 5 */
enum { OK = 0, ERROR = 3, COSIM = 1 };
typedef struct {
    void (*logger)(void *env, const char *instance, Status status, const char *category, const char *message, ...);
    void *(*allocate)(size_t n, size_t size);
    void (*free_memory)(void *p);
    void (*step_finished)(void *env, Status status);
    void *env;
} Callbacks;
typedef Comp (*InstantiateFn)(const char *name, int type, const char *guid, const char *resource_uri,
                              const Callbacks *cb, int visible, int logging);
typedef void (*FreeFn)(Comp);
typedef Status (*SetupFn)(Comp, int tol_defined, double tol, double start, int stop_defined, double stop);
typedef Status (*CompFn)(Comp);
typedef Status (*GetRealFn)(Comp, const unsigned *vr, size_t n, double *v);
typedef Status (*SetRealFn)(Comp, const unsigned *vr, size_t n, const double *v);
typedef Status (*GetIntFn)(Comp, const unsigned *vr, size_t n, int *v);
typedef Status (*DoStepFn)(Comp, double t, double h, int no_prior);
typedef Status (*GetStateFn)(Comp, void **state);
typedef Status (*SetStateFn)(Comp, void *state);
typedef Status (*FreeStateFn)(Comp, void **state);
typedef Status (*SizeFn)(Comp, void *state, size_t *size);
typedef Status (*SerializeFn)(Comp, void *state, char *bytes, size_t size);
typedef Status (*DeserializeFn)(Comp, const char *bytes, size_t size, void **state);
typedef const char *(*StrFn)(void);

static const char *data_dir = "tests/data";

/* FMI 2's logger: a printf-style message (the attribute lets the compilers check its use) */
static void logger(void *env, const char *instance, Status status, const char *category, const char *message, ...)
    __attribute__((format(printf, 5, 6)));
static void logger(void *env, const char *instance, Status status, const char *category, const char *message, ...)
{
    (void)env, (void)instance;
    if (status < ERROR) return;
    char msg[1800];
    va_list ap;
    va_start(ap, message);
    vsnprintf(msg, sizeof msg, message, ap);
    va_end(ap);
    snprintf(fi_last_log, sizeof fi_last_log, "[%s] %s", category, msg);
    ++fi_log_count;
}

static const Callbacks callbacks = {logger, calloc, free, NULL, NULL};

typedef struct fmu2 {
    void *lib;
    char dir[512], guid[64];
    char *xml;
    fi_refs r;
    InstantiateFn instantiate;
    FreeFn free_instance;
    SetupFn setup;
    CompFn enter_init, exit_init, terminate;
    GetRealFn get;
    SetRealFn set;
    GetIntFn get_int;
    DoStepFn do_step;
    GetStateFn get_state;
    SetStateFn set_state;
    FreeStateFn free_state;
    SizeFn size;
    SerializeFn serialize;
    DeserializeFn deserialize;
    StrFn version, types;
} fmu2;

#define LOAD(field, name)                                \
    do {                                                 \
        void *p_ = dlsym(f->lib, name);                  \
        if (!p_) fprintf(stderr, "missing %s\n", name);  \
        CHECK(p_ != NULL);                               \
        memcpy(&(field), &p_, sizeof p_);                \
    } while (0)

static bool load(fmu2 *f, const pt_powertrain *p, const char *tag)
{
    memset(f, 0, sizeof *f);
    char path[600];
    snprintf(f->dir, sizeof f->dir, "%s/%s", fi_tmp, tag);
    snprintf(path, sizeof path, "%s.fmu", f->dir);
    CHECK_OK(pt_fmu_export(path, p, 2, 0.01));
    if (fi_unzip(path, f->dir) < 8) {
        CHECK(!"unzip");
        return false;
    }
    snprintf(path, sizeof path, "%s/modelDescription.xml", f->dir);
    f->xml = fi_read(path, NULL);
    if (!f->xml) return false;
    char v[16];
    fi_attr(v, sizeof v, f->xml, NULL, "fmiVersion");
    CHECK(strcmp(v, "2.0") == 0);
    fi_attr(f->guid, sizeof f->guid, f->xml, NULL, "guid");
    fi_refs_of(&f->r, f->xml);
    snprintf(path, sizeof path, "%s/binaries/linux64/powertrain.so", f->dir);
    f->lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!f->lib) fprintf(stderr, "dlopen %s: %s\n", path, dlerror());
    CHECK(f->lib != NULL);
    if (!f->lib) return false;
    LOAD(f->instantiate, "fmi2Instantiate");
    LOAD(f->free_instance, "fmi2FreeInstance");
    LOAD(f->setup, "fmi2SetupExperiment");
    LOAD(f->enter_init, "fmi2EnterInitializationMode");
    LOAD(f->exit_init, "fmi2ExitInitializationMode");
    LOAD(f->terminate, "fmi2Terminate");
    LOAD(f->get, "fmi2GetReal");
    LOAD(f->set, "fmi2SetReal");
    LOAD(f->get_int, "fmi2GetInteger");
    LOAD(f->do_step, "fmi2DoStep");
    LOAD(f->get_state, "fmi2GetFMUstate");
    LOAD(f->set_state, "fmi2SetFMUstate");
    LOAD(f->free_state, "fmi2FreeFMUstate");
    LOAD(f->size, "fmi2SerializedFMUstateSize");
    LOAD(f->serialize, "fmi2SerializeFMUstate");
    LOAD(f->deserialize, "fmi2DeSerializeFMUstate");
    LOAD(f->version, "fmi2GetVersion");
    LOAD(f->types, "fmi2GetTypesPlatform");
    return f->version && strcmp(f->version(), "2.0") == 0 && strcmp(f->types(), "default") == 0;
}

static Comp start(const fmu2 *f)
{
    char uri[700];
    snprintf(uri, sizeof uri, "file://%s/resources", f->dir);
    Comp c = f->instantiate("car", COSIM, f->guid, uri, &callbacks, 0, 0);
    CHECK(c != NULL);
    if (!c) return NULL;
    CHECK(f->setup(c, 0, 0.0, 0.0, 0, 0.0) == OK);
    CHECK(f->enter_init(c) == OK);
    CHECK(f->exit_init(c) == OK);
    return c;
}

static bool step_both(const fmu2 *f, Comp c, pt_sim *ref, const pt_cycle *cy, size_t k)
{
    double v[2];
    fi_cycle_inputs(cy, k, 0.01, &v[0], &v[1]);
    const unsigned vr[2] = {f->r.in[PT_SIM_IN_TARGET_SPEED], f->r.in[PT_SIM_IN_TARGET_ACCEL]};
    CHECK_OK(pt_sim_set_input(ref, PT_SIM_IN_TARGET_SPEED, v[0]));
    CHECK_OK(pt_sim_set_input(ref, PT_SIM_IN_TARGET_ACCEL, v[1]));
    if (f->set(c, vr, 2, v) != OK || f->do_step(c, (double)k * 0.01, 0.01, 0) != OK) return false;
    CHECK_OK(pt_sim_step(ref));
    double a[PT_SIM_OUT_COUNT], b[PT_SIM_OUT_COUNT];
    CHECK_OK(pt_sim_get_outputs(a, PT_SIM_OUT_COUNT, ref));
    return f->get(c, f->r.out, PT_SIM_OUT_COUNT, b) == OK && memcmp(a, b, sizeof a) == 0;
}

/* Two vehicles at once through FMI 2, each against its pt_sim, with a
 * state round trip on the first. */
static void run(void)
{
    char path[512];
    pt_powertrain *p1 = NULL, *p2 = NULL;
    pt_cycle *cy = NULL;
    snprintf(path, sizeof path, "%s/powertrains/p2_simple.json", data_dir);
    CHECK_OK(pt_powertrain_new_from_file(&p1, path));
    snprintf(path, sizeof path, "%s/powertrains/conventional_simple.json", data_dir);
    CHECK_OK(pt_powertrain_new_from_file(&p2, path));
    CHECK_OK(pt_cycle_new_builtin(&cy, "WLTC_3b"));
    fmu2 f1, f2;
    if (!p1 || !p2 || !cy || !load(&f1, p1, "a") || !load(&f2, p2, "b")) return;
    Comp c1 = start(&f1), c2 = start(&f2);
    pt_sim *r1 = fi_reference(p1, 0.01), *r2 = fi_reference(p2, 0.01);
    enum { STEPS = 60000, SAVE = 30000, AFTER = 500 };
    static double after[AFTER][PT_SIM_OUT_COUNT];
    size_t bad = 0;
    void *state = NULL;
    char *bytes = NULL;
    size_t n = 0;
    for (size_t k = 0; k < STEPS && c1 && c2; ++k) {
        bad += !step_both(&f1, c1, r1, cy, k);
        bad += !step_both(&f2, c2, r2, cy, k);
        if (k + 1 == SAVE) {
            CHECK(f1.get_state(c1, &state) == OK);
            CHECK(f1.size(c1, state, &n) == OK && n > 100);
            bytes = malloc(n);
            CHECK(f1.serialize(c1, state, bytes, n) == OK);
            CHECK(f1.free_state(c1, &state) == OK && state == NULL);
        }
        if (k >= SAVE && k < SAVE + AFTER) CHECK(f1.get(c1, f1.r.out, PT_SIM_OUT_COUNT, after[k - SAVE]) == OK);
    }
    printf("FMI 2: p2_simple and conventional_simple on WLTC_3b, 2 x %d steps at once, %zu differ from pt_sim\n", STEPS,
           bad);
    CHECK(bad == 0);
    if (bytes) {
        CHECK(f1.deserialize(c1, bytes, n, &state) == OK);
        CHECK(f1.set_state(c1, state) == OK);
        size_t same = 0;
        for (size_t k = SAVE; k < SAVE + AFTER; ++k) {
            double v[2], o[PT_SIM_OUT_COUNT];
            fi_cycle_inputs(cy, k, 0.01, &v[0], &v[1]);
            const unsigned vr[2] = {f1.r.in[PT_SIM_IN_TARGET_SPEED], f1.r.in[PT_SIM_IN_TARGET_ACCEL]};
            CHECK(f1.set(c1, vr, 2, v) == OK && f1.do_step(c1, (double)k * 0.01, 0.01, 0) == OK);
            CHECK(f1.get(c1, f1.r.out, PT_SIM_OUT_COUNT, o) == OK);
            same += memcmp(o, after[k - SAVE], sizeof o) == 0;
        }
        printf("  state serialised at %.0f s (%zu bytes), deserialised and set: %zu of %d steps bit-identical\n",
               SAVE * 0.01, n, same, AFTER);
        CHECK(same == AFTER);
        CHECK(f1.free_state(c1, &state) == OK);
        free(bytes);
    }
    /* refusals: fmi2Error with a logged message */
    int gear;
    fi_log_count = 0;
    CHECK(f1.get_int(c1, &f1.r.out[PT_SIM_OUT_GEAR], 1, &gear) == ERROR);
    CHECK(fi_log_count == 1 && strstr(fi_last_log, "fmi2GetInteger: not supported") != NULL);
    fi_log_count = 0;
    CHECK(f1.do_step(c1, 1.0, 0.01, 0) == ERROR);
    CHECK(fi_log_count == 1 && strstr(fi_last_log, "is not the FMU's time") != NULL);
    fi_log_count = 0;
    char uri[700];
    snprintf(uri, sizeof uri, "file://%s/resources", f1.dir);
    CHECK(f1.instantiate("x", 0, f1.guid, uri, &callbacks, 0, 0) == NULL); /* model exchange */
    CHECK(f1.instantiate("x", COSIM, "{wrong}", uri, &callbacks, 0, 0) == NULL);
    CHECK(fi_log_count == 2 && strstr(fi_last_log, "does not match the vehicle") != NULL);
    CHECK(f1.terminate(c1) == OK && f2.terminate(c2) == OK);
    f1.free_instance(c1);
    f2.free_instance(c2);
    pt_sim_free(r1);
    pt_sim_free(r2);
    dlclose(f1.lib);
    dlclose(f2.lib);
    free(f1.xml);
    free(f2.xml);
    pt_cycle_free(cy);
    pt_powertrain_free(p1);
    pt_powertrain_free(p2);
}

int main(int argc, char **argv)
{
    if (argc > 1) data_dir = argv[1];
    fi_tmpdir();
    run();
    fi_cleanup();
    return pt_test_done("fmu2");
}
