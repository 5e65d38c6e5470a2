/* Component sizing by the hybridization factor (paper 002 Sec. 2.3, 3):
 * scaled configurations of a base powertrain solved by the built-in DP, the
 * sweep over engine displacement at constant total power, per terrain
 * segment, and the parameter sensitivity. See include/powertrain/sizing.h.
 *
 * A configuration is a shallow copy of the base powertrain struct with its
 * engine, motor and battery replaced by scaled copies (owned by the
 * configuration; the other components are the base's, borrowed): no JSON
 * round trip, and the DP reads it as any powertrain. */
#include <powertrain/sizing.h>

#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <powertrain/dpmodel.h>
#include <powertrain/perf.h>

#include "analysis/sizing_internal.h"
#include "components/battery_query.h"
#include "components/cycle.h"
#include "components/engine_query.h"
#include "core/error.h"
#include "analysis/params.h"
#include "core/json.h"
#include "core/warning.h"
#include "powertrain/model.h"
#include "powertrain/open.h"

#define SZ_MAX_POINTS 1000
#define SZ_PERF_RTOL 1e-6
#define SZ_ERR_LEN 256 /* room for a failed configuration's message */

/* the keys of PT_SIZING_SENSITIVITY_LIST, by id */
#define NAME_BY_ID_(e, v, name, unit, doc) [v] = name,
static const char *const param_names[PT_SZ_SENS_COUNT] = {PT_SIZING_SENSITIVITY_LIST(NAME_BY_ID_)};
#undef NAME_BY_ID_
enum { N_PARAMS = 4 };

struct pt_sizing {
    const pt_powertrain *base;
    const pt_cycle *cycle;
    pt_powertrain *own_base;
    pt_cycle *own_cycle;
    int32_t motors;
    double pe0, pem0, vd0, bs0, q0;
    /* parameters */
    double total; /* NaN: base total */
    int32_t n_x, n_s, threads, perf_excludes;
    double soc0;
    /* the base's performance (no targets document) */
    double base_top, base_grade;
    bool perf_ok; /* the performance analysis covers the architecture */
    /* last sweep */
    double *pts;
    size_t npts;
    /* study document */
    bool study;
    double *factors;
    size_t nfactors;
    bool segments;
    int32_t sens[N_PARAMS];
    size_t nsens;
    double *changes;
    size_t nchanges;
    char *report;
    /* the study's results: rows of 1 + PT_SZF_COUNT (terrain, fields) per
     * point of every sweep; rows of 2 + nchanges (parameter, average,
     * fuel changes, feasible flags) per sensitivity parameter */
    double *rows;
    size_t nrows;
    double *srows;
    size_t nsrows;
    /* progress (pt_sizing_set_progress): counters the workers update */
    pt_progress_fn progress;
    void *progress_ud;
    struct sz_progress *prog;
};

/* Configurations done of those of the run (the whole study's, or one
 * call's when study_total is 0), and a cancel request from the callback. */
typedef struct sz_progress {
    atomic_int done, cancelled;
    int32_t study_total, call_total;
} sz_progress;

/* The callback, on the calling thread: a non-zero return cancels the jobs
 * not yet started. */
static void report_progress(const pt_sizing *s)
{
    sz_progress *g = s->prog;
    if (!s->progress || atomic_load(&g->cancelled)) return;
    int32_t total = g->study_total ? g->study_total : g->call_total;
    int32_t done = atomic_load(&g->done);
    if (s->progress(done < total ? done : total, total, s->progress_ud) != 0) atomic_store(&g->cancelled, 1);
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static double r_total(const pt_sizing *s) { return isnan(s->total) ? s->pe0 + s->pem0 : s->total; }

/* ---- configurations -------------------------------------------------------- */

typedef struct config {
    pt_powertrain p; /* shallow copy of the base with e, m, b */
    pt_engine *e;
    pt_motor *m;
    pt_battery *b;
} config;

static void config_free(config *c)
{
    pt_engine_free(c->e);
    pt_motor_free(c->m);
    pt_battery_free(c->b);
    c->e = NULL;
    c->m = NULL;
    c->b = NULL;
}

/* A configuration: engine at displacement d V_d0 (then bore/stroke x bs),
 * motors at torque factor mf (NaN: the constant total power), battery
 * capacity x bf relative to the base (NaN: = mf). Fills fields 0-6. */
static pt_status config_build(config *c, const pt_sizing *s, double d, double mf, double bf, double bs, double *f)
{
    char a[32], b[32], e[32];
    memset(c, 0, sizeof *c);
    if (!(d > 0.0 && d <= 10.0))
        return pt__error(PT_E_RANGE, "sizing: displacement factor: expected a number in (0, 10], got %s",
                        pt__fmt_double(a, d));
    pt_status st = pt_engine_scale_displacement(&c->e, s->base->engine, d * s->vd0);
    if (st == PT_OK && bs != 1.0) {
        pt_engine *e2 = NULL;
        st = pt_engine_scale_bore_to_stroke(&e2, c->e, s->bs0 * bs);
        pt_engine_free(c->e);
        c->e = e2;
    }
    if (st != PT_OK) {
        config_free(c);
        return st;
    }
    const double pe = pt__engine_rated_power_w_(c->e);
    if (isnan(mf)) {
        mf = (r_total(s) - pe) / s->pem0;
        if (!(mf > 0.0)) {
            config_free(c);
            return pt__error(PT_E_RANGE,
                            "sizing: the total power %s W leaves no motor power beside the engine's %s W "
                            "(displacement factor %s)",
                            pt__fmt_double(a, r_total(s)), pt__fmt_double(b, round(pe * 10.0) / 10.0),
                            pt__fmt_double(e, d));
        }
    }
    if (!(mf > 0.0 && mf <= 100.0)) {
        config_free(c);
        return pt__error(PT_E_RANGE, "sizing: motor torque factor: expected a number in (0, 100], got %s",
                        pt__fmt_double(a, mf));
    }
    if (isnan(bf)) bf = mf;
    st = pt_motor_scale(&c->m, s->base->motor, mf, 1.0);
    if (st == PT_OK) st = pt_battery_scale_capacity(&c->b, s->base->battery, bf);
    if (st != PT_OK) {
        config_free(c);
        return st;
    }
    c->p = *s->base;
    c->p.engine = c->e;
    c->p.motor = c->m;
    c->p.battery = c->b;
    double pem = 0.0;
    pt_motor_param(&pem, c->m, PT_MOTOR_PEAK_POWER_W);
    pem *= s->motors;
    for (int i = 0; i < PT_SZF_COUNT; ++i) f[i] = 0.0;
    f[PT_SZF_DISPLACEMENT_FACTOR] = d;
    f[PT_SZF_HF] = pem / (pem + pe); /* eq. 1 */
    f[PT_SZF_ENGINE_POWER_W] = pe;
    f[PT_SZF_MOTOR_POWER_W] = pem;
    f[PT_SZF_MOTOR_TORQUE_FACTOR] = mf;
    f[PT_SZF_BATTERY_CAPACITY_AH] = pt__battery_capacity_ah(c->b);
    f[PT_SZF_DISPLACEMENT_M3] = pt__engine_displacement_m3_(c->e);
    f[PT_SZF_INFEASIBLE_STAGE] = -1;
    f[PT_SZF_INFEASIBLE_REASON] = -1;
    return PT_OK;
}

/* Hybrid-mode top speed and maximum gradeability (0 where not defined);
 * false where the performance analysis does not cover the architecture. */
static bool perf_of(const pt_powertrain *p, double *top, double *grade)
{
    *top = 0.0;
    *grade = 0.0;
    if (pt_perf_top_speed(top, NULL, NULL, p, PT_DRIVE_HYBRID) != PT_OK) {
        pt_clear_error();
        return false;
    }
    if (pt_perf_max_grade(grade, NULL, NULL, NULL, NULL, p, PT_DRIVE_HYBRID, 0) != PT_OK) *grade = 0.0;
    if (!isfinite(*top)) *top = 0.0;
    if (!isfinite(*grade)) *grade = 0.0;
    return true;
}

/* Performance flags: the targets document, else the base's figures. */
static int32_t perf_flags(const pt_sizing *s, const pt_powertrain *p, double *f)
{
    if (!perf_of(p, &f[PT_SZF_TOP_SPEED_M_S], &f[PT_SZF_MAX_GRADE]) && !s->base->targets) return 0;
    if (s->base->targets) {
        int32_t fails = 0;
        size_t needed = 0;
        char small[8];
        pt_status st = pt_perf_check_text(small, sizeof small, &needed, &fails, p, 0);
        if (st == PT_E_BUFFER_TOO_SMALL) {
            char *buf = malloc(needed);
            st = buf ? pt_perf_check_text(buf, needed, &needed, &fails, p, 0) : PT_E_NOMEM;
            free(buf);
        }
        return st != PT_OK || fails > 0 ? PT_SZ_FLAG_TARGETS : 0;
    }
    int32_t fl = 0;
    if (f[PT_SZF_TOP_SPEED_M_S] < s->base_top * (1.0 - SZ_PERF_RTOL)) fl |= PT_SZ_FLAG_TOP_SPEED;
    if (f[PT_SZF_MAX_GRADE] < s->base_grade * (1.0 - SZ_PERF_RTOL)) fl |= PT_SZ_FLAG_GRADE;
    return fl;
}

/* The DP of a configuration on a cycle (single-threaded: the sweep runs
 * configurations in parallel). Fills fields 7-10 and 13-24. An infeasible
 * DP is a flag; any other failure (bad parameters, memory) is returned
 * with its message in err[SZ_ERR_LEN]. */
static pt_status config_dp(const pt_sizing *s, const config *c, const pt_cycle *cyc, double *f, char *err)
{
    double t0 = now_s();
    pt_dpmodel *m = NULL;
    pt_status st = pt_dpmodel_new(&m, &c->p, cyc);
    if (st == PT_OK) st = pt_dpmodel_set_param(m, PT_DPM_SOC_POINTS, s->n_x);
    if (st == PT_OK) st = pt_dpmodel_set_param(m, PT_DPM_SPLIT_POINTS, s->n_s);
    if (st == PT_OK && !isnan(s->soc0)) st = pt_dpmodel_set_param(m, PT_DPM_SOC_INITIAL, s->soc0);
    if (st == PT_OK) st = pt_dpmodel_solve(m);
    f[PT_SZF_DP_STATUS] = st;
    if (st != PT_OK && st != PT_E_INFEASIBLE) snprintf(err, SZ_ERR_LEN, "%s", pt_last_error());
    f[PT_SZF_DISTANCE_M] = 0.0;
    for (size_t k = 0; k + 1 < cyc->n; ++k) f[PT_SZF_DISTANCE_M] += cyc->v_mean_m_s[k] * cyc->dt_s;
    if (st == PT_OK) {
        double fuel = 0.0, soc = 0.0;
        pt_dpmodel_figure(&fuel, m, PT_DPM_FUEL_G);
        pt_dpmodel_figure(&soc, m, PT_DPM_SOC_FINAL);
        f[PT_SZF_FUEL_G] = fuel;
        double litres = fuel / pt__engine_density_g_l(c->e);
        double km = f[PT_SZF_DISTANCE_M] * 1e-3;
        f[PT_SZF_FUEL_L_100KM] = km > 0.0 ? 100.0 * litres / km : 0.0;
        f[PT_SZF_SOC_FINAL] = soc;
        size_t n = pt__cycle_steps(cyc), needed = 0;
        double *mode = malloc(n * sizeof *mode);
        if (mode && pt_dpmodel_series(mode, n, &needed, m, PT_DPM_SERIES_OP + PT_OP_MODE) == PT_OK)
            for (size_t k = 0; k < n; ++k) {
                int md = (int)mode[k];
                if (md >= 0 && md < 7) f[PT_SZF_MODE_STEPS + md] += 1.0;
            }
        free(mode);
    } else {
        f[PT_SZF_FLAGS] = (double)((int32_t)f[PT_SZF_FLAGS] | PT_SZ_FLAG_INFEASIBLE);
        int32_t stage = -1, reason = -1;
        if (m && pt_dpmodel_infeasibility(&stage, &reason, m) == PT_OK) {
            f[PT_SZF_INFEASIBLE_STAGE] = stage;
            f[PT_SZF_INFEASIBLE_REASON] = reason;
        }
    }
    pt_dpmodel_free(m);
    f[PT_SZF_DP_TIME_S] = now_s() - t0;
    return st == PT_E_INFEASIBLE ? PT_OK : st;
}

/* ---- jobs (one configuration each), in parallel ----------------------------- */

typedef struct job {
    double d, mf, bf, bs;
    const pt_cycle *cyc;
    double f[PT_SZF_COUNT];
    pt_status err;         /* a failure other than infeasibility */
    char err_msg[SZ_ERR_LEN];
} job;

typedef struct runner {
    const pt_sizing *s;
    job *jobs;
    size_t n, stride, first;
    bool caller; /* runs on the calling thread: reports the progress */
} runner;

/* Whether a configuration competes for the optimum (PT_SZF_CANDIDATE). */
static void set_candidate(const pt_sizing *s, double *f)
{
    int32_t fl = (int32_t)f[PT_SZF_FLAGS];
    f[PT_SZF_CANDIDATE] = !(fl & PT_SZ_FLAG_INFEASIBLE) && (!s->perf_excludes || fl == 0);
}

static void run_job(const pt_sizing *s, job *j)
{
    if (atomic_load(&s->prog->cancelled)) {
        j->err = PT_E_CANCELLED;
        snprintf(j->err_msg, sizeof j->err_msg, "cancelled by the progress callback");
        return;
    }
    config c;
    pt_status st = config_build(&c, s, j->d, j->mf, j->bf, j->bs, j->f);
    if (st != PT_OK) { /* cannot be built (no motor power left): flagged */
        for (int i = 0; i < PT_SZF_COUNT; ++i) j->f[i] = 0.0;
        j->f[PT_SZF_DISPLACEMENT_FACTOR] = j->d;
        j->f[PT_SZF_FLAGS] = PT_SZ_FLAG_INFEASIBLE;
        j->f[PT_SZF_DP_STATUS] = st;
        j->f[PT_SZF_INFEASIBLE_STAGE] = -1;
        j->f[PT_SZF_INFEASIBLE_REASON] = -1;
        return;
    }
    j->f[PT_SZF_FLAGS] = perf_flags(s, &c.p, j->f);
    j->err = config_dp(s, &c, j->cyc, j->f, j->err_msg);
    config_free(&c);
    set_candidate(s, j->f);
    atomic_fetch_add(&s->prog->done, 1);
}

static void *runner_main(void *arg)
{
    runner *r = arg;
    for (size_t i = r->first; i < r->n; i += r->stride) {
        run_job(r->s, &r->jobs[i]);
        if (r->caller) report_progress(r->s);
    }
    return NULL;
}

/* Every job, at most s->threads at a time (job i on worker i mod T): each
 * job's result depends on its inputs only, so on no thread count. */
static pt_status run_jobs(const pt_sizing *s, job *jobs, size_t n)
{
    size_t t = (size_t)s->threads < n ? (size_t)s->threads : n;
    s->prog->call_total = (int32_t)n;
    if (!s->prog->study_total) { /* a call of its own: its own count */
        atomic_store(&s->prog->done, 0);
        atomic_store(&s->prog->cancelled, 0);
    }
    if (t <= 1) {
        runner one = {s, jobs, n, 1, 0, true};
        runner_main(&one);
        return PT_OK;
    }
    pthread_t th[64];
    runner r[64];
    size_t started = 0;
    for (size_t w = 0; w < t; ++w) {
        r[w] = (runner){s, jobs, n, t, w, w == 0};
        if (w == 0) continue;
        if (pthread_create(&th[w], NULL, runner_main, &r[w]) != 0) break;
        started = w;
    }
    /* workers that could not start: their jobs run here */
    for (size_t w = started + 1; w < t; ++w) {
        r[w].caller = true;
        runner_main(&r[w]);
    }
    runner_main(&r[0]);
    for (size_t w = 1; w <= started; ++w) pthread_join(th[w], NULL);
    report_progress(s); /* the jobs the other workers finished last */
    return PT_OK;
}

/* The first job that failed other than by infeasibility, as the error of
 * the whole run (PT_OK if none). A sweep's jobs are its configurations; a
 * sensitivity's (param >= 0) the reference, then one per change. */
static pt_status first_error(const job *jobs, size_t n, int param, const double *changes)
{
    char a[32];
    for (size_t i = 0; i < n; ++i)
        if (jobs[i].err == PT_E_CANCELLED) return pt__error(PT_E_CANCELLED, "sizing: cancelled by the progress callback");
    for (size_t i = 0; i < n; ++i) {
        if (jobs[i].err == PT_OK) continue;
        if (param < 0)
            return pt__error(jobs[i].err, "sizing: configuration %zu (displacement factor %s): %s", i,
                            pt__fmt_double(a, jobs[i].d), jobs[i].err_msg);
        if (i == 0)
            return pt__error(jobs[i].err, "sizing: the reference configuration: %s", jobs[i].err_msg);
        return pt__error(jobs[i].err, "sizing: change %zu (%s %s): %s", i - 1, param_names[param],
                        pt__fmt_double(a, changes[i - 1]), jobs[i].err_msg);
    }
    return PT_OK;
}

/* ---- segments ---------------------------------------------------------------- */

/* The steps of c whose sample carries terrain id `terrain`, joined into one
 * cycle (per-step values and labels copied; sample speeds those of the
 * steps' first samples, the last one the end of the last step). */
static pt_status segment_cycle(pt_cycle **out, const pt_cycle *c, int32_t terrain)
{
    *out = NULL;
    size_t steps = 0, N = pt__cycle_steps(c);
    for (size_t k = 0; k < N; ++k) steps += pt__cycle_terrain_at(c, k) == terrain;
    if (steps == 0)
        return pt__error(PT_E_RANGE, "sizing: no step of cycle \"%s\" is on terrain %d",
                        c->name[0] ? c->name : "(unnamed)", terrain);
    pt_cycle *s = calloc(1, sizeof *s);
    if (!s) return pt__error(PT_E_NOMEM, "sizing: out of memory");
    size_t n = steps + 1;
    s->n = n;
    s->t0_s = 0.0;
    s->dt_s = c->dt_s;
    s->time_s = calloc(n, sizeof(double));
    s->speed_m_s = calloc(n, sizeof(double));
    s->grade = calloc(n, sizeof(double));
    s->v_mean_m_s = calloc(n - 1, sizeof(double));
    s->accel_m_s2 = calloc(n - 1, sizeof(double));
    s->grade_mean = calloc(n - 1, sizeof(double));
    s->turn_radius_m = calloc(n, sizeof(double));
    s->terrain = calloc(n, sizeof(int32_t));
    if (!s->time_s || !s->speed_m_s || !s->grade || !s->v_mean_m_s || !s->accel_m_s2 || !s->grade_mean ||
        !s->turn_radius_m || !s->terrain) {
        pt_cycle_free(s);
        return pt__error(PT_E_NOMEM, "sizing: out of memory for %zu samples", n);
    }
    size_t j = 0;
    for (size_t k = 0; k < N; ++k) {
        if (pt__cycle_terrain_at(c, k) != terrain) continue;
        s->time_s[j] = (double)j * c->dt_s;
        s->speed_m_s[j] = c->speed_m_s[k];
        s->grade[j] = c->grade[k];
        s->v_mean_m_s[j] = c->v_mean_m_s[k];
        s->accel_m_s2[j] = c->accel_m_s2[k];
        s->grade_mean[j] = c->grade_mean[k];
        s->turn_radius_m[j] = pt__cycle_turn_radius_at(c, k);
        s->terrain[j] = terrain;
        s->speed_m_s[j + 1] = c->speed_m_s[k + 1];
        s->grade[j + 1] = c->grade[k + 1];
        ++j;
    }
    s->time_s[steps] = (double)steps * c->dt_s;
    s->terrain[steps] = terrain;
    s->has_grade = c->has_grade;
    snprintf(s->name, sizeof s->name, "%.40s/terrain%d", c->name, terrain);
    *out = s;
    return PT_OK;
}

/* ---- lifetime -------------------------------------------------------------- */

static pt_status sizing_init(pt_sizing **out, const pt_powertrain *p, const pt_cycle *c)
{
    *out = NULL;
    if (!p->engine || !p->motor || !p->battery)
        return pt__error(PT_E_UNSUPPORTED, "sizing: the base powertrain needs an engine, a motor and a battery");
    if (!pt__engine_is_willans(p->engine))
        return pt__error(PT_E_UNSUPPORTED,
                        "sizing: the base engine is a map engine: the displacement scaling needs a Willans engine");
    if (!(c->dt_s > 0.0) || c->n < 2)
        return pt__error(PT_E_UNSUPPORTED, "sizing: the cycle needs at least one step of positive length");
    pt_sizing *s = calloc(1, sizeof *s);
    sz_progress *g = calloc(1, sizeof *g);
    if (!s || !g) {
        free(s);
        free(g);
        return pt__error(PT_E_NOMEM, "sizing: out of memory");
    }
    s->prog = g;
    s->base = p;
    s->cycle = c;
    s->motors = pt__powertrain_motor_count(p);
    s->pe0 = pt__engine_rated_power_w_(p->engine);
    pt_motor_param(&s->pem0, p->motor, PT_MOTOR_PEAK_POWER_W);
    s->pem0 *= s->motors;
    s->vd0 = pt__engine_displacement_m3_(p->engine);
    double params[7];
    int32_t cyl = 0;
    double stroke = 0.0;
    pt_engine_willans_parameters(params, &stroke, &s->bs0, &cyl, p->engine);
    s->q0 = pt__battery_capacity_ah(p->battery);
    s->total = (double)NAN;
    s->n_x = 61;
    s->n_s = 41;
    s->threads = 1;
    s->perf_excludes = 1;
    s->soc0 = (double)NAN;
    s->perf_ok = perf_of(p, &s->base_top, &s->base_grade);
    *out = s;
    return PT_OK;
}

pt_status pt_sizing_new(pt_sizing **out, const pt_powertrain *base, const pt_cycle *cycle)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new: out is NULL");
    *out = NULL;
    if (!base || !cycle) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new: NULL argument");
    return sizing_init(out, base, cycle);
}

void pt_sizing_free(pt_sizing *s)
{
    if (!s) return;
    free(s->pts);
    free(s->factors);
    free(s->changes);
    free(s->report);
    free(s->rows);
    free(s->srows);
    pt_powertrain_free(s->own_base);
    pt_cycle_free(s->own_cycle);
    free(s->prog);
    free(s);
}

pt_status pt_sizing_set_progress(pt_sizing *s, pt_progress_fn progress, void *user_data)
{
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_set_progress: sizing is NULL");
    s->progress = progress;
    s->progress_ud = user_data;
    return PT_OK;
}

pt_status pt_sizing_set_param(pt_sizing *s, pt_sizing_param param, double value)
{
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_set_param: sizing is NULL");
    /* bounds from PT_SIZING_PARAM_LIST */
    pt_status st = pt__param_validate(pt__param_table_of(PT_FAMILY_SIZING_PARAM), param, value, "pt_sizing_set_param");
    if (st != PT_OK) return st;
    switch (param) {
    case PT_SZ_TOTAL_POWER_W: s->total = value; break;
    case PT_SZ_SOC_POINTS: s->n_x = (int32_t)value; break;
    case PT_SZ_SPLIT_POINTS: s->n_s = (int32_t)value; break;
    case PT_SZ_SOC_INITIAL: s->soc0 = value; break;
    case PT_SZ_THREADS: s->threads = (int32_t)value; break;
    case PT_SZ_PERFORMANCE_EXCLUDES: s->perf_excludes = (int32_t)value; break;
    }
    free(s->report); /* a study report is for the parameters it ran with */
    s->report = NULL;
    return PT_OK;
}

pt_status pt_sizing_get_param(double *out, const pt_sizing *s, pt_sizing_param param)
{
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_get_param: NULL argument");
    switch (param) {
    case PT_SZ_TOTAL_POWER_W: *out = r_total(s); break;
    case PT_SZ_SOC_POINTS: *out = s->n_x; break;
    case PT_SZ_SPLIT_POINTS: *out = s->n_s; break;
    case PT_SZ_SOC_INITIAL:
        if (isnan(s->soc0)) {
            double lo, hi;
            pt__battery_window(s->base->battery, &lo, &hi);
            *out = 0.5 * (lo + hi);
        } else {
            *out = s->soc0;
        }
        break;
    case PT_SZ_THREADS: *out = s->threads; break;
    case PT_SZ_PERFORMANCE_EXCLUDES: *out = s->perf_excludes; break;
    default: return pt__error(PT_E_INVALID_ARG, "pt_sizing_get_param: unknown parameter %d", (int)param);
    }
    return PT_OK;
}

/* ---- queries --------------------------------------------------------------- */

pt_status pt_sizing_configuration(double *out, size_t cap, const pt_sizing *s, double d, double mf)
{
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_configuration: NULL argument");
    if (cap < PT_SZF_COUNT)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_configuration: %d values needed, capacity %zu", PT_SZF_COUNT,
                        cap);
    config c;
    pt_status st = config_build(&c, s, d, mf, (double)NAN, 1.0, out);
    if (st != PT_OK) return st;
    out[PT_SZF_FLAGS] = perf_flags(s, &c.p, out);
    set_candidate(s, out); /* no DP here: by its performance alone */
    config_free(&c);
    return PT_OK;
}

pt_status pt_sizing_sweep(pt_sizing *s, const double *factors, size_t n, int32_t terrain)
{
    if (!s || !factors) return pt__error(PT_E_INVALID_ARG, "pt_sizing_sweep: NULL argument");
    if (n == 0 || n > SZ_MAX_POINTS)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_sweep: expected 1 to %d factors, got %zu", SZ_MAX_POINTS, n);
    char a[32];
    for (size_t i = 0; i < n; ++i)
        if (!(factors[i] > 0.0 && factors[i] <= 10.0))
            return pt__error(PT_E_RANGE, "pt_sizing_sweep: factors[%zu]: expected a number in (0, 10], got %s", i,
                            pt__fmt_double(a, factors[i]));
    pt_cycle *seg = NULL;
    const pt_cycle *cyc = s->cycle;
    if (terrain >= 0) {
        pt_status st = segment_cycle(&seg, s->cycle, terrain);
        if (st != PT_OK) return st;
        cyc = seg;
    } else if (terrain != -1) {
        return pt__error(PT_E_RANGE, "pt_sizing_sweep: terrain: expected -1 (whole cycle) or an id >= 0, got %d",
                        terrain);
    }
    job *jobs = calloc(n, sizeof *jobs);
    if (!jobs) {
        pt_cycle_free(seg);
        return pt__error(PT_E_NOMEM, "sizing: out of memory");
    }
    for (size_t i = 0; i < n; ++i) jobs[i] = (job){.d = factors[i], .mf = (double)NAN, .bf = (double)NAN, .bs = 1.0, .cyc = cyc};
    run_jobs(s, jobs, n);
    pt_status err = first_error(jobs, n, -1, NULL);
    if (err != PT_OK) {
        free(jobs);
        pt_cycle_free(seg);
        return err;
    }
    double *pts = malloc(n * PT_SZF_COUNT * sizeof *pts);
    if (!pts) {
        free(jobs);
        pt_cycle_free(seg);
        return pt__error(PT_E_NOMEM, "sizing: out of memory");
    }
    for (size_t i = 0; i < n; ++i) memcpy(pts + i * PT_SZF_COUNT, jobs[i].f, sizeof jobs[i].f);
    free(jobs);
    pt_cycle_free(seg);
    free(s->pts);
    s->pts = pts;
    s->npts = n;
    return PT_OK;
}

size_t pt_sizing_point_count(const pt_sizing *s) { return s ? s->npts : 0; }

pt_status pt_sizing_point(double *out, size_t cap, const pt_sizing *s, size_t i)
{
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_point: NULL argument");
    if (cap < PT_SZF_COUNT)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_point: %d values needed, capacity %zu", PT_SZF_COUNT, cap);
    if (i >= s->npts)
        return pt__error(PT_E_RANGE, "pt_sizing_point: index %zu out of range (%zu points)", i, s->npts);
    memcpy(out, s->pts + i * PT_SZF_COUNT, PT_SZF_COUNT * sizeof *out);
    return PT_OK;
}

pt_status pt_sizing_optimum(size_t *out, const pt_sizing *s)
{
    if (!out || !s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_optimum: NULL argument");
    if (!s->npts) return pt__error(PT_E_STATE, "pt_sizing_optimum: no sweep yet");
    size_t best = s->npts;
    for (size_t i = 0; i < s->npts; ++i) {
        const double *f = s->pts + i * PT_SZF_COUNT;
        if (f[PT_SZF_CANDIDATE] != 1.0) continue;
        if (best == s->npts || f[PT_SZF_FUEL_G] < s->pts[best * PT_SZF_COUNT + PT_SZF_FUEL_G]) best = i;
    }
    if (best == s->npts)
        return pt__error(PT_E_INFEASIBLE, "pt_sizing_optimum: none of the %zu configurations is a candidate (%s)",
                        s->npts, s->perf_excludes ? "each is DP-infeasible or flagged for performance"
                                                  : "each is DP-infeasible");
    *out = best;
    return PT_OK;
}

pt_status pt_sizing_sensitivity(double *out_change, int32_t *out_ok, double *out_avg, pt_sizing *s,
                                pt_sizing_parameter which, const double *changes, size_t n, double d)
{
    if (!out_change || !out_avg || !s || !changes)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_sensitivity: NULL argument");
    if ((int)which < 0 || (int)which >= N_PARAMS)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_sensitivity: unknown parameter %d", (int)which);
    if (n == 0 || n > SZ_MAX_POINTS)
        return pt__error(PT_E_INVALID_ARG, "pt_sizing_sensitivity: expected 1 to %d changes, got %zu", SZ_MAX_POINTS,
                        n);
    char a[32];
    for (size_t i = 0; i < n; ++i)
        if (!(changes[i] > -1.0 && changes[i] <= 10.0))
            return pt__error(PT_E_RANGE, "pt_sizing_sensitivity: changes[%zu]: expected a number in (-1, 10], got %s",
                            i, pt__fmt_double(a, changes[i]));
    /* the reference configuration (constant total power at d) */
    double ref[PT_SZF_COUNT];
    config c;
    pt_status st = config_build(&c, s, d, (double)NAN, (double)NAN, 1.0, ref);
    if (st != PT_OK) return st;
    config_free(&c);
    const double mf0 = ref[PT_SZF_MOTOR_TORQUE_FACTOR];
    job *jobs = calloc(n + 1, sizeof *jobs);
    if (!jobs) return pt__error(PT_E_NOMEM, "sizing: out of memory");
    jobs[0] = (job){.d = d, .mf = mf0, .bf = mf0, .bs = 1.0, .cyc = s->cycle};
    for (size_t i = 0; i < n; ++i) {
        double k = 1.0 + changes[i];
        job j = {.d = d, .mf = mf0, .bf = mf0, .bs = 1.0, .cyc = s->cycle};
        switch (which) {
        case PT_SZP_BATTERY_CAPACITY: j.bf = mf0 * k; break;
        case PT_SZP_BORE_TO_STROKE: j.bs = k; break;
        case PT_SZP_DISPLACEMENT: j.d = d * k; break;
        case PT_SZP_MOTOR_TORQUE: j.mf = mf0 * k; break;
        }
        jobs[i + 1] = j;
    }
    run_jobs(s, jobs, n + 1);
    pt_status err = first_error(jobs, n + 1, (int)which, changes);
    if (err != PT_OK) {
        free(jobs);
        return err;
    }
    if ((int32_t)jobs[0].f[PT_SZF_FLAGS] & PT_SZ_FLAG_INFEASIBLE) {
        free(jobs);
        return pt__error(PT_E_INFEASIBLE,
                        "pt_sizing_sensitivity: the reference configuration (displacement factor %s) is infeasible",
                        pt__fmt_double(a, d));
    }
    const double f0 = jobs[0].f[PT_SZF_FUEL_G];
    double sum = 0.0;
    int cnt = 0;
    for (size_t i = 0; i < n; ++i) {
        const double *f = jobs[i + 1].f;
        bool ok = !((int32_t)f[PT_SZF_FLAGS] & PT_SZ_FLAG_INFEASIBLE) && f0 > 0.0;
        out_change[i] = ok ? (f[PT_SZF_FUEL_G] - f0) / f0 : 0.0;
        if (out_ok) out_ok[i] = ok;
        if (ok && changes[i] != 0.0) {
            sum += 100.0 * fabs(out_change[i]) / (fabs(changes[i]) / 0.1);
            ++cnt;
        }
    }
    *out_avg = cnt ? sum / cnt : 0.0;
    free(jobs);
    return PT_OK;
}

/* ---- the study document ------------------------------------------------------ */

/* The vehicle and the cycle: an object in place, or a name by the one
 * opener's rules (pt_powertrain_open) with files relative to the study's
 * directory. */
static pt_status load_vehicle(pt_powertrain **out, const cJSON *item, const char *path, const char *dir)
{
    if (cJSON_IsObject(item)) return pt__powertrain_or_spec_from_item(out, item, path);
    if (!cJSON_IsString(item))
        return pt__error(PT_E_SCHEMA, "%s: expected a file name, a built-in name or a powertrain object, got %s", path,
                        pt__json_kind(item));
    pt_status st = pt_powertrain_open(out, item->valuestring, dir);
    return st == PT_OK ? st : pt__error_prefix(st, path);
}

static pt_status load_cycle(pt_cycle **out, const cJSON *item, const char *path, const char *dir)
{
    if (!cJSON_IsString(item)) return pt__cycle_from_item(out, item, path);
    pt_status st = pt_cycle_open(out, item->valuestring, dir);
    return st == PT_OK ? st : pt__error_prefix(st, path);
}

/* Parse a study document into s (vehicle and cycle loaded, owned): every
 * key is checked first, the files are read last. */
typedef struct study_info {
    size_t nfactors, nsens;
    bool segments;
    int32_t nx, ns;
} study_info;

/* With out NULL only the document is checked (the files are not read) and
 * *info describes it. */
static pt_status study_parse(pt_sizing **out, const cJSON *doc, const char *dir, study_info *info)
{
    if (out) *out = NULL;
    pt_jobj o;
    pt_status st = pt__jobj_open(&o, doc, "");
    if (st != PT_OK) return st;
    const char *type = NULL;
    st = pt__jstr(&o, "type", &type);
    if (st != PT_OK) return st;
    if (strcmp(type, "study") != 0)
        return pt__error(PT_E_SCHEMA, "/type: expected \"study\", got \"%s\"", type);
    const cJSON *vi = pt__jobj_take(&o, "vehicle");
    if (!vi) return pt__error(PT_E_SCHEMA, "/vehicle: required key missing");
    if (!cJSON_IsObject(vi) && !cJSON_IsString(vi))
        return pt__error(PT_E_SCHEMA, "/vehicle: expected a file name, a built-in name or a powertrain object, got %s",
                        pt__json_kind(vi));
    const cJSON *ci = pt__jobj_take(&o, "cycle");
    if (!ci) return pt__error(PT_E_SCHEMA, "/cycle: required key missing");
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    pt_sizing *s = NULL;
    double *factors = NULL, *changes = NULL;
    size_t nf = 0, nc = 0, nsens = 0;
    int32_t sens[N_PARAMS] = {0};
    bool segments = false;
    int32_t nx = 61, ns = 41, th = 1;
    double x0 = (double)NAN, total = (double)NAN;
    /* sweep */
    pt_jobj sw;
    bool present = false;
    st = pt__jobj_child(&sw, &o, "sweep", false, &present);
    if (st == PT_OK && present) {
        st = pt__jarr(&sw, "displacement_factors", PT_IN_OC(0.0, 10.0), 1, SZ_MAX_POINTS, &factors, &nf);
        if (st == PT_OK) st = pt__jobj_finish(&sw);
    } else if (st == PT_OK) {
        nf = 11; /* paper 002: 100 % down to 50 % in 5 % steps */
        factors = malloc(nf * sizeof *factors);
        if (!factors) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
        for (size_t i = 0; factors && i < nf; ++i) factors[i] = 1.0 - 0.05 * (double)i;
    }
    if (st == PT_OK) st = pt__jbool_opt(&o, "segments", false, &segments);
    pt_jobj se;
    if (st == PT_OK) st = pt__jobj_child(&se, &o, "sensitivity", false, &present);
    if (st == PT_OK && present) {
        const cJSON *pa = pt__jobj_take(&se, "parameters");
        if (!pa) st = pt__error(PT_E_SCHEMA, "/sensitivity/parameters: required key missing");
        else if (!cJSON_IsArray(pa) || cJSON_GetArraySize(pa) < 1 || cJSON_GetArraySize(pa) > N_PARAMS)
            st = pt__error(PT_E_SCHEMA, "/sensitivity/parameters: expected an array of 1 to %d names, got %s",
                          N_PARAMS, cJSON_IsArray(pa) ? "an array of another size" : pt__json_kind(pa));
        for (int i = 0; st == PT_OK && i < cJSON_GetArraySize(pa); ++i) {
            const cJSON *it = cJSON_GetArrayItem(pa, i);
            int k = -1;
            for (int q = 0; cJSON_IsString(it) && q < N_PARAMS; ++q)
                if (strcmp(it->valuestring, param_names[q]) == 0) k = q;
            for (size_t q = 0; k >= 0 && q < nsens; ++q)
                if (sens[q] == k) k = -2;
            if (k == -2)
                st = pt__error(PT_E_SCHEMA, "/sensitivity/parameters/%d: \"%s\" is listed twice", i, it->valuestring);
            else if (k < 0)
                st = pt__error(PT_E_SCHEMA,
                              "/sensitivity/parameters/%d: expected one of \"battery_capacity\", \"bore_to_stroke\", "
                              "\"displacement\", \"motor_torque\", got %s%s%s",
                              i, cJSON_IsString(it) ? "\"" : "", cJSON_IsString(it) ? it->valuestring : pt__json_kind(it),
                              cJSON_IsString(it) ? "\"" : "");
            else sens[nsens++] = k;
        }
        if (st == PT_OK) st = pt__jarr(&se, "changes", PT_IN_OC(-1.0, 10.0), 1, SZ_MAX_POINTS, &changes, &nc);
        if (st == PT_OK) st = pt__jobj_finish(&se);
    }
    pt_jobj dp;
    if (st == PT_OK) st = pt__jobj_child(&dp, &o, "dp", false, &present);
    if (st == PT_OK && present) {
        st = pt__jint_opt(&dp, "soc_points", 2, 100000, 61, &nx);
        if (st == PT_OK) st = pt__jint_opt(&dp, "split_points", 1, 10001, 41, &ns);
        if (st == PT_OK) st = pt__jint_opt(&dp, "threads", 1, 64, 1, &th);
        if (st == PT_OK && pt__jobj_peek(&dp, "soc_initial")) st = pt__jnum(&dp, "soc_initial", PT_IN(0.0, 1.0), &x0);
        if (st == PT_OK) st = pt__jobj_finish(&dp);
    }
    static const char *const perf_names[] = {"exclude", "report"};
    int perf = 0;
    if (st == PT_OK) st = pt__jenum_opt(&o, "performance", perf_names, 2, 0, &perf);
    if (st == PT_OK && pt__jobj_peek(&o, "total_power_w"))
        st = pt__jnum(&o, "total_power_w", PT_IN(1.0, 1e9), &total);
    const char *dummy = NULL;
    if (st == PT_OK) st = pt__jstr_opt(&o, "description", "", &dummy);
    if (st == PT_OK) st = pt__jobj_finish(&o);
    if (st == PT_OK && !out) {
        *info = (study_info){nf, nsens, segments, nx, ns};
        free(factors);
        free(changes);
        return PT_OK;
    }
    /* the files */
    if (st == PT_OK) st = load_vehicle(&p, vi, "/vehicle", dir);
    if (st == PT_OK) st = load_cycle(&c, ci, "/cycle", dir);
    if (st == PT_OK) st = sizing_init(&s, p, c);
    if (st != PT_OK) {
        free(factors);
        free(changes);
        pt_powertrain_free(p);
        pt_cycle_free(c);
        return st;
    }
    s->own_base = p;
    s->own_cycle = c;
    s->study = true;
    s->factors = factors;
    s->nfactors = nf;
    s->changes = changes;
    s->nchanges = nc;
    s->segments = segments;
    memcpy(s->sens, sens, sizeof sens);
    s->nsens = nsens;
    s->n_x = nx;
    s->n_s = ns;
    s->threads = th;
    s->perf_excludes = perf == 0;
    s->soc0 = x0;
    s->total = total;
    *out = s;
    return PT_OK;
}

pt_status pt_sizing_new_from_json(pt_sizing **out, const char *json, size_t len)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new_from_json: out is NULL");
    *out = NULL;
    if (!json) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new_from_json: json is NULL");
    pt__warning_enter(); /* the warnings of all its powertrains */
    cJSON *doc = NULL;
    pt_status st = pt__json_parse(&doc, json, len);
    if (st != PT_OK) return pt__warning_leave(st);
    st = study_parse(out, doc, "", NULL);
    cJSON_Delete(doc);
    return pt__warning_leave(st);
}

pt_status pt_sizing_new_from_file(pt_sizing **out, const char *path)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new_from_file: out is NULL");
    *out = NULL;
    if (!path) return pt__error(PT_E_INVALID_ARG, "pt_sizing_new_from_file: path is NULL");
    pt__warning_enter();
    cJSON *doc = NULL;
    pt_status st = pt__json_parse_file(&doc, path);
    if (st != PT_OK) return pt__warning_leave(st);
    char dir[1024];
    snprintf(dir, sizeof dir, "%s", path);
    char *slash = strrchr(dir, '/');
    if (slash) *slash = '\0';
    else dir[0] = '\0';
    st = study_parse(out, doc, dir, NULL);
    cJSON_Delete(doc);
    return pt__warning_leave(st);
}

/* pt_check_json: the document is checked, its files are not read (they are
 * relative to the study file, which pt_check_json does not know). */
pt_status pt__sizing_describe(char *line, size_t cap, const cJSON *doc)
{
    study_info in;
    pt_status st = study_parse(NULL, doc, "", &in);
    if (st != PT_OK) return st;
    const cJSON *v = cJSON_GetObjectItemCaseSensitive(doc, "vehicle");
    const cJSON *c = cJSON_GetObjectItemCaseSensitive(doc, "cycle");
    snprintf(line, cap,
             "study: vehicle %s, cycle %s, %zu displacement factors%s, %zu sensitivity parameters, DP %d x %d "
             "(the files are read by powertrain sweep)",
             cJSON_IsString(v) ? v->valuestring : "(inline)", cJSON_IsString(c) ? c->valuestring : "(inline)",
             in.nfactors, in.segments ? " (whole cycle and terrain segments)" : "", in.nsens, in.nx, in.ns);
    return PT_OK;
}

/* ---- the study report --------------------------------------------------------- */

/* the keys of PT_SIZING_FIELD_LIST, by id */
#define NAME_BY_ID_(e, v, name, unit, doc) [v] = name,
static const char *const field_keys[PT_SZ_FIELD_COUNT] = {PT_SIZING_FIELD_LIST(NAME_BY_ID_)};
#undef NAME_BY_ID_

static cJSON *point_json(const double *f)
{
    cJSON *o = cJSON_CreateObject();
    if (!o) return NULL;
    bool infeasible = (int32_t)f[PT_SZF_FLAGS] & PT_SZ_FLAG_INFEASIBLE;
    bool ok = true;
    for (int i = 0; i < PT_SZF_MODE_STEPS && ok; ++i) {
        bool dp_value = i == PT_SZF_FUEL_G || i == PT_SZF_FUEL_L_100KM || i == PT_SZF_SOC_FINAL;
        if (dp_value && infeasible) ok = cJSON_AddNullToObject(o, field_keys[i]) != NULL;
        else if (i == PT_SZF_FLAGS || i == PT_SZF_DP_STATUS || i == PT_SZF_INFEASIBLE_STAGE ||
                 i == PT_SZF_INFEASIBLE_REASON)
            ok = pt__jw_int(o, field_keys[i], (int64_t)f[i]);
        else ok = pt__jw_num(o, field_keys[i], f[i]);
    }
    int32_t fl = (int32_t)f[PT_SZF_FLAGS];
    cJSON *names = cJSON_AddArrayToObject(o, "flag_names");
    ok = ok && names;
    if (ok && (fl & PT_SZ_FLAG_INFEASIBLE)) cJSON_AddItemToArray(names, cJSON_CreateString("dp_infeasible"));
    if (ok && (fl & PT_SZ_FLAG_TOP_SPEED)) cJSON_AddItemToArray(names, cJSON_CreateString("top_speed"));
    if (ok && (fl & PT_SZ_FLAG_GRADE)) cJSON_AddItemToArray(names, cJSON_CreateString("gradeability"));
    if (ok && (fl & PT_SZ_FLAG_TARGETS)) cJSON_AddItemToArray(names, cJSON_CreateString("targets"));
    cJSON *modes = cJSON_AddObjectToObject(o, "mode_steps");
    ok = ok && modes;
    for (int m = 0; ok && m < 7; ++m)
        ok = pt__jw_int(modes, pt__param_key(PT_FAMILY_OP_MODE, m), (int64_t)f[PT_SZF_MODE_STEPS + m]);
    ok = ok && pt__jw_bool(o, "candidate", f[PT_SZF_CANDIDATE] == 1.0);
    if (!ok) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* The last sweep as {"cycle", "terrain", "points": [...], "optimum": index or null}. */
static cJSON *sweep_json(const pt_sizing *s, const char *cycle_name, int32_t terrain)
{
    cJSON *o = cJSON_CreateObject();
    if (!o) return NULL;
    bool ok = pt__jw_str(o, "cycle", cycle_name) && pt__jw_int(o, "terrain", terrain);
    cJSON *pts = ok ? cJSON_AddArrayToObject(o, "points") : NULL;
    ok = ok && pts;
    for (size_t i = 0; ok && i < s->npts; ++i) {
        cJSON *pj = point_json(s->pts + i * PT_SZF_COUNT);
        ok = pj != NULL;
        if (ok) cJSON_AddItemToArray(pts, pj);
    }
    size_t best = 0;
    if (ok && pt_sizing_optimum(&best, s) == PT_OK) {
        ok = pt__jw_int(o, "optimum", (int64_t)best) && pt__jw_num(o, "optimum_hf", s->pts[best * PT_SZF_COUNT + PT_SZF_HF]);
    } else if (ok) {
        ok = cJSON_AddNullToObject(o, "optimum") && cJSON_AddNullToObject(o, "optimum_hf");
    }
    pt_clear_error();
    if (!ok) {
        cJSON_Delete(o);
        return NULL;
    }
    return o;
}

/* Append the last sweep's points to the study rows. */
static pt_status keep_rows(pt_sizing *s, int32_t terrain)
{
    const size_t w = 1 + PT_SZF_COUNT;
    double *r = realloc(s->rows, (s->nrows + s->npts) * w * sizeof *r);
    if (!r) return pt__error(PT_E_NOMEM, "sizing: out of memory");
    s->rows = r;
    for (size_t i = 0; i < s->npts; ++i) {
        double *row = r + (s->nrows + i) * w;
        row[0] = terrain;
        memcpy(row + 1, s->pts + i * PT_SZF_COUNT, PT_SZF_COUNT * sizeof *row);
    }
    s->nrows += s->npts;
    return PT_OK;
}

/* The sweeps of each terrain present (in ascending order), appended to
 * sweeps; the whole-cycle sweep is run again last, to stay the one queried. */
/* The terrain ids the cycle's steps carry (seen[t]); their number. */
static int terrains_seen(const pt_sizing *s, bool *seen)
{
    int n = 0;
    for (size_t k = 0; k + 1 < s->cycle->n; ++k) {
        int32_t t = pt__cycle_terrain_at(s->cycle, k);
        if (t >= 0 && t <= PT_CYCLE_TERRAIN_MAX && !seen[t]) {
            seen[t] = true;
            ++n;
        }
    }
    return n;
}

static pt_status terrain_sweeps(pt_sizing *s, cJSON *sweeps)
{
    pt_status st = PT_OK;
    bool seen[PT_CYCLE_TERRAIN_MAX + 1] = {false};
    terrains_seen(s, seen);
    for (int32_t t = 0; st == PT_OK && t <= PT_CYCLE_TERRAIN_MAX; ++t) {
        if (!seen[t]) continue;
        st = pt_sizing_sweep(s, s->factors, s->nfactors, t);
        if (st == PT_OK) st = keep_rows(s, t);
        if (st != PT_OK) break;
        char name[96];
        snprintf(name, sizeof name, "%.40s/terrain%d", s->cycle->name, t);
        cJSON *w = sweep_json(s, name, t);
        if (w) cJSON_AddItemToArray(sweeps, w);
        else st = pt__error(PT_E_NOMEM, "sizing: out of memory");
    }
    /* the whole-cycle sweep stays the last one queried */
    if (st == PT_OK) st = pt_sizing_sweep(s, s->factors, s->nfactors, -1);
    return st;
}

/* The sensitivity object of the report: per parameter the fuel change of
 * each relative change at the whole-cycle optimum best_d (NaN: none), and
 * its rows. */
static pt_status sensitivity_report(pt_sizing *s, cJSON *root, double best_d)
{
    pt_status st = PT_OK;
    bool ok;
    cJSON *sens = cJSON_AddObjectToObject(root, "sensitivity");
    if (!sens) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
    if (st == PT_OK && isnan(best_d)) {
        ok = cJSON_AddNullToObject(sens, "displacement_factor") &&
             pt__jw_str(sens, "note", "no feasible optimum on the whole cycle: no reference configuration");
        if (!ok) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
    } else if (st == PT_OK) {
        ok = pt__jw_num(sens, "displacement_factor", best_d) && pt__jw_arr(sens, "changes", s->changes, s->nchanges);
        cJSON *params = ok ? cJSON_AddObjectToObject(sens, "parameters") : NULL;
        double *chg = malloc(s->nchanges * sizeof *chg);
        int32_t *fe = malloc(s->nchanges * sizeof *fe);
        if (!params || !chg || !fe) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
        for (size_t q = 0; st == PT_OK && q < s->nsens; ++q) {
            double avg = 0.0;
            st = pt_sizing_sensitivity(chg, fe, &avg, s, (pt_sizing_parameter)s->sens[q], s->changes, s->nchanges,
                                       best_d);
            if (st != PT_OK) break;
            const size_t w = 2 + 2 * s->nchanges;
            double *sr = realloc(s->srows, (s->nsrows + 1) * w * sizeof *sr);
            if (!sr) {
                st = pt__error(PT_E_NOMEM, "sizing: out of memory");
                break;
            }
            s->srows = sr;
            sr += s->nsrows++ * w;
            sr[0] = s->sens[q];
            sr[1] = avg;
            for (size_t i = 0; i < s->nchanges; ++i) {
                sr[2 + i] = fe[i] ? chg[i] : 0.0;
                sr[2 + s->nchanges + i] = fe[i];
            }
            cJSON *pj = cJSON_AddObjectToObject(params, param_names[s->sens[q]]);
            cJSON *fc = pj ? cJSON_AddArrayToObject(pj, "fuel_change") : NULL;
            ok = fc && pt__jw_num(pj, "average_percent_per_10_percent", avg);
            for (size_t i = 0; ok && i < s->nchanges; ++i)
                cJSON_AddItemToArray(fc, fe[i] ? cJSON_CreateNumber(chg[i]) : cJSON_CreateNull());
            if (!ok) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
        }
        free(chg);
        free(fe);
    }
    return st;
}

static pt_status study_run(pt_sizing *s)
{
    free(s->rows);
    free(s->srows);
    s->rows = s->srows = NULL;
    s->nrows = s->nsrows = 0;
    cJSON *root = cJSON_CreateObject();
    if (!root) return pt__error(PT_E_NOMEM, "sizing: out of memory");
    double t0 = now_s();
    /* the configurations of the whole study, for the progress: the sweep,
     * per terrain a sweep and the whole cycle's again, the sensitivities */
    bool seen[PT_CYCLE_TERRAIN_MAX + 1] = {false};
    int terrains = s->segments ? terrains_seen(s, seen) : 0;
    s->prog->study_total = (int32_t)(s->nfactors * (size_t)(1 + terrains + (s->segments ? 1 : 0)) +
                                     s->nsens * (s->nchanges + 1));
    atomic_store(&s->prog->done, 0);
    atomic_store(&s->prog->cancelled, 0);
    bool ok = pt__jw_str(root, "type", "study_report") && pt__jw_str(root, "vehicle", s->base->name) &&
              pt__jw_str(root, "cycle", s->cycle->name) && pt__jw_num(root, "total_power_w", r_total(s)) &&
              pt__jw_int(root, "soc_points", s->n_x) && pt__jw_int(root, "split_points", s->n_s) &&
              pt__jw_int(root, "threads", s->threads) && pt__jw_bool(root, "performance_checked", s->perf_ok) &&
              pt__jw_str(root, "performance", s->perf_excludes ? "exclude" : "report") &&
              pt__jw_num(root, "base_top_speed_m_s", s->base_top) && pt__jw_num(root, "base_max_grade", s->base_grade) &&
              pt__jw_bool(root, "targets", s->base->targets != NULL);
    cJSON *sweeps = ok ? cJSON_AddArrayToObject(root, "sweeps") : NULL;
    ok = ok && sweeps;
    pt_status st = ok ? PT_OK : pt__error(PT_E_NOMEM, "sizing: out of memory");
    double best_d = (double)NAN;
    if (st == PT_OK) st = pt_sizing_sweep(s, s->factors, s->nfactors, -1);
    if (st == PT_OK) st = keep_rows(s, -1);
    if (st == PT_OK) {
        cJSON *w = sweep_json(s, s->cycle->name, -1);
        size_t b = 0;
        if (pt_sizing_optimum(&b, s) == PT_OK) best_d = s->pts[b * PT_SZF_COUNT + PT_SZF_DISPLACEMENT_FACTOR];
        pt_clear_error();
        if (w) cJSON_AddItemToArray(sweeps, w);
        else st = pt__error(PT_E_NOMEM, "sizing: out of memory");
    }
    if (st == PT_OK && s->segments) st = terrain_sweeps(s, sweeps);
    if (st == PT_OK && s->nsens) st = sensitivity_report(s, root, best_d);
    if (st == PT_OK && !pt__jw_num(root, "wall_time_s", now_s() - t0)) st = pt__error(PT_E_NOMEM, "sizing: out of memory");
    if (st == PT_OK) { /* done (a sensitivity without an optimum runs nothing) */
        atomic_store(&s->prog->done, s->prog->study_total);
        report_progress(s);
    }
    s->prog->study_total = 0;
    if (st != PT_OK) {
        cJSON_Delete(root);
        return st;
    }
    char *text = pt__json_print(root, false);
    cJSON_Delete(root);
    if (!text) return pt__error(PT_E_NOMEM, "sizing: out of memory");
    free(s->report);
    s->report = text;
    return PT_OK;
}

static pt_status study_ready(pt_sizing *s, const char *fn);

pt_status pt_sizing_study_json(char *buf, size_t cap, size_t *needed, pt_sizing *s)
{
    pt_status st = study_ready(s, "pt_sizing_study_json");
    if (st != PT_OK) return st;
    return pt__copy_out(s->report, buf, cap, needed);
}

static pt_status study_ready(pt_sizing *s, const char *fn)
{
    if (!s) return pt__error(PT_E_INVALID_ARG, "%s: sizing is NULL", fn);
    if (!s->study) return pt__error(PT_E_STATE, "%s: the study was not made from a study document", fn);
    return s->report ? PT_OK : study_run(s);
}

pt_status pt_sizing_study_points(double *buf, size_t cap, size_t *needed, pt_sizing *s)
{
    pt_status st = study_ready(s, "pt_sizing_study_points");
    if (st != PT_OK) return st;
    size_t n = s->nrows * (1 + PT_SZF_COUNT);
    if (needed) *needed = n;
    if (!buf || cap < n)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_sizing_study_points: %zu values needed, capacity %zu", n, cap);
    memcpy(buf, s->rows, n * sizeof *buf);
    return PT_OK;
}

pt_status pt_sizing_study_sensitivity(double *buf, size_t cap, size_t *needed, pt_sizing *s)
{
    pt_status st = study_ready(s, "pt_sizing_study_sensitivity");
    if (st != PT_OK) return st;
    size_t n = s->nsrows * (2 + 2 * s->nchanges);
    if (needed) *needed = n;
    if (!buf || cap < n) {
        if (n == 0 && needed) return PT_OK;
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_sizing_study_sensitivity: %zu values needed, capacity %zu", n,
                        cap);
    }
    memcpy(buf, s->srows, n * sizeof *buf);
    return PT_OK;
}

pt_status pt_sizing_study_changes(double *buf, size_t cap, size_t *needed, const pt_sizing *s)
{
    if (!s) return pt__error(PT_E_INVALID_ARG, "pt_sizing_study_changes: sizing is NULL");
    if (needed) *needed = s->nchanges;
    if (s->nchanges == 0 && needed) return PT_OK;
    if (!buf || cap < s->nchanges)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_sizing_study_changes: %zu values needed, capacity %zu", s->nchanges,
                        cap);
    memcpy(buf, s->changes, s->nchanges * sizeof *buf);
    return PT_OK;
}
