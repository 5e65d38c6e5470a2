/* The FMU against the C API (issue 17 targets): one WLTC (class 3b, 1800 s)
 * at 10 ms, the built-in driver's target speed and acceleration set every
 * step and every output read, through fmi3SetFloat64 / fmi3DoStep /
 * fmi3GetFloat64 of the exported FMU and through pt_sim_set_input /
 * pt_sim_step / pt_sim_get_outputs (target: FMU <= 1.2x pt_sim); best of 7
 * runs, thread CPU time; the export time (target <= 0.5 s, wall time, best
 * of 7) and the FMU's size (target <= 2 MB). With --once, one run of each
 * (for callgrind: valgrind --tool=callgrind --toggle-collect=run_*).
 * Usage: bench_fmu DATA_DIR [--once]; PT_FMU_DIR names the binaries. */
#include <dlfcn.h>
#include <stdbool.h>
#include <sys/stat.h>
#include <time.h>

#include "../fmu/fmu_import.h"

enum { RUNS = 7 };
typedef int (*SetF64)(void *, const uint32_t *, size_t, const double *, size_t);
typedef int (*GetF64)(void *, const uint32_t *, size_t, double *, size_t);
typedef int (*DoStepFn)(void *, double, double, bool, bool *, bool *, bool *, double *);
typedef void *(*InstantiateCS)(const char *, const char *, const char *, bool, bool, bool, bool, const uint32_t *,
                               size_t, void *, void *, void *);
typedef int (*EnterInitFn)(void *, bool, double, double, bool, double);
typedef int (*InstFn)(void *);
typedef void (*FreeFn)(void *);

static double cpu_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* a function from dlsym (memcpy: ISO C has no object-to-function pointer cast) */
#define FN(var, name)                            \
    do {                                         \
        void *p_ = dlsym(lib, name);             \
        if (!p_) return 1;                       \
        memcpy(&(var), &p_, sizeof p_);          \
    } while (0)

static SetF64 set_f64;
static GetF64 get_f64;
static DoStepFn do_step;

__attribute__((noinline)) static double run_fmu(void *inst, const fi_refs *r, const double *v, const double *a, size_t n, double *out)
{
    const uint32_t vr[2] = {r->in[PT_SIM_IN_TARGET_SPEED], r->in[PT_SIM_IN_TARGET_ACCEL]};
    double t0 = cpu_now();
    for (size_t k = 0; k < n; ++k) {
        double in[2] = {v[k], a[k]};
        if (set_f64(inst, vr, 2, in, 2) || do_step(inst, (double)k * 0.01, 0.01, true, NULL, NULL, NULL, NULL) ||
            get_f64(inst, r->out, PT_SIM_OUT_COUNT, out, PT_SIM_OUT_COUNT))
            return -1.0;
    }
    return cpu_now() - t0;
}

__attribute__((noinline)) static double run_sim(pt_sim *s, const double *v, const double *a, size_t n, double *out)
{
    double t0 = cpu_now();
    for (size_t k = 0; k < n; ++k) {
        if (pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, v[k]) || pt_sim_set_input(s, PT_SIM_IN_TARGET_ACCEL, a[k]) ||
            pt_sim_step(s) || pt_sim_get_outputs(out, PT_SIM_OUT_COUNT, s))
            return -1.0;
    }
    return cpu_now() - t0;
}

int main(int argc, char **argv)
{
    const char *dir = argc > 1 ? argv[1] : "tests/data";
    int runs = argc > 2 && strcmp(argv[2], "--once") == 0 ? 1 : RUNS;
    char path[600], fmu_path[600];
    snprintf(path, sizeof path, "%s/powertrains/p2_simple.json", dir);
    pt_powertrain *p = NULL, *phev = NULL;
    pt_cycle *c = NULL;
    if (pt_powertrain_new_from_file(&p, path) || pt_powertrain_new_builtin(&phev, "paper001_tmed_phev") ||
        pt_cycle_new_builtin(&c, "WLTC_3b")) {
        fprintf(stderr, "bench_fmu: %s\n", pt_last_error());
        return 1;
    }
    fi_tmpdir();
    /* export time and size */
    double best_export = 1e30;
    snprintf(fmu_path, sizeof fmu_path, "%s/phev.fmu", fi_tmp);
    for (int r = 0; r < runs; ++r) {
        double t0 = wall_now();
        if (pt_fmu_export(fmu_path, phev, 3, 0.01) != PT_OK) {
            fprintf(stderr, "bench_fmu: %s\n", pt_last_error());
            return 1;
        }
        double t = wall_now() - t0;
        if (t < best_export) best_export = t;
    }
    struct stat sb;
    stat(fmu_path, &sb);
    printf("export paper001_tmed_phev (FMI 3): %.1f ms (target <= 500 ms), FMU %.0f kB (target <= 2048 kB)\n",
           best_export * 1e3, (double)sb.st_size / 1024.0);
    /* the WLTC both ways */
    snprintf(fmu_path, sizeof fmu_path, "%s/p2.fmu", fi_tmp);
    char unpacked[600], so[700], res[700], token[64];
    snprintf(unpacked, sizeof unpacked, "%s/p2", fi_tmp);
    if (pt_fmu_export(fmu_path, p, 3, 0.01) != PT_OK || fi_unzip(fmu_path, unpacked) < 0) return 1;
    snprintf(path, sizeof path, "%s/modelDescription.xml", unpacked);
    char *xml = fi_read(path, NULL);
    fi_refs r;
    fi_refs_of(&r, xml);
    fi_attr(token, sizeof token, xml, NULL, "instantiationToken");
    snprintf(so, sizeof so, "%s/binaries/x86_64-linux/powertrain.so", unpacked);
    snprintf(res, sizeof res, "%s/resources/", unpacked);
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) return 1;
    InstantiateCS inst_fn;
    EnterInitFn enter;
    InstFn exit_init;
    FreeFn free_inst;
    FN(inst_fn, "fmi3InstantiateCoSimulation");
    FN(enter, "fmi3EnterInitializationMode");
    FN(exit_init, "fmi3ExitInitializationMode");
    FN(free_inst, "fmi3FreeInstance");
    FN(set_f64, "fmi3SetFloat64");
    FN(get_f64, "fmi3GetFloat64");
    FN(do_step, "fmi3DoStep");
    size_t n = 180000;
    double *v = malloc(n * sizeof *v), *a = malloc(n * sizeof *a), o1[PT_SIM_OUT_COUNT], o2[PT_SIM_OUT_COUNT];
    for (size_t k = 0; k < n; ++k) fi_cycle_inputs(c, k, 0.01, &v[k], &a[k]);
    double best_fmu = 1e30, best_sim = 1e30;
    for (int rr = 0; rr < runs; ++rr) {
        void *inst = inst_fn("bench", token, res, false, false, false, false, NULL, 0, NULL, NULL, NULL);
        if (!inst || enter(inst, false, 0, 0, false, 0) || exit_init(inst)) return 1;
        double tf = run_fmu(inst, &r, v, a, n, o1);
        free_inst(inst);
        pt_sim *s = fi_reference(p, 0.01);
        double ts = run_sim(s, v, a, n, o2);
        pt_sim_free(s);
        if (tf < 0 || ts < 0 || memcmp(o1, o2, sizeof o1) != 0) {
            fprintf(stderr, "bench_fmu: a run failed or the FMU and pt_sim disagree\n");
            return 1;
        }
        if (tf < best_fmu) best_fmu = tf;
        if (ts < best_sim) best_sim = ts;
    }
    printf("WLTC_3b p2_simple, 180000 steps of 10 ms: FMU %.2f ms (%.0f ns per fmi3DoStep with set and get), "
           "pt_sim %.2f ms (%.0f ns per step): %.3fx (target <= 1.2x)\n",
           best_fmu * 1e3, best_fmu * 1e9 / (double)n, best_sim * 1e3, best_sim * 1e9 / (double)n,
           best_fmu / best_sim);
    free(v);
    free(a);
    free(xml);
    dlclose(lib);
    fi_cleanup();
    pt_cycle_free(c);
    pt_powertrain_free(p);
    pt_powertrain_free(phev);
    return pt_test_failed ? 1 : 0;
}
