/* The optimal energy management of a hybrid powertrain on a drive cycle:
 * the DP of paper 002 eq. 14-17 (state SOC, controls (split, gear), stage
 * cost fuel, terminal window eq. 16) with the library's own model, and ECMS
 * on the same model. See include/powertrain/dpmodel.h.
 *
 * Precomputation: for a parallel or series hybrid the whole mechanical path
 * (wheel demand, gear, split, engine fuel, motor electrical power, the
 * feasibility of the engine, motor and split) depends only on (stage,
 * control). It is evaluated once with pt__powertrain_eval into per-stage
 * tables [control] of (fuel g, battery terminal power P_b, reason), and
 * the controls feasible there are copied, compacted, into (fuel, P_b)
 * arrays in ascending control order. Per state only the Rint battery step
 * remains: Voc and R at the SOC (per-node constants on the grid), the
 * power limits (PT_OP_BATTERY_LIMIT beyond them), the current (eq. 11) and
 * the SOC step (eq. 12-13). */
#include <powertrain/dpmodel.h>

#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(PT_NO_AVX2)
#define DPM_AVX2 1
#include <immintrin.h>
#else
#define DPM_AVX2 0
#endif

#include "analysis/dp_internal.h"
#include "analysis/dpmodel_route.h"
#include "analysis/dp_pool.h"
#include "components/battery_query.h"
#include "components/cycle.h"
#include "components/engine_query.h"
#include "core/busy.h"
#include "core/error.h"
#include "analysis/params.h"
#include "powertrain/model.h"

#define DPM_MAX_SPLITS 10001
/* planetary: the engine-off control (carrier locked, motor only) */
#define DPM_ENGINE_OFF (-2.0)
/* a stage whose turn cannot be driven (pt_dpmodel_infeasibility's reason) */
#define DPM_REASON_TURN PT_OP_TURN_NOT_DRIVABLE
#define ECMS_MAX_RUNS 80
/* Half-width of the default charge-sustaining window SOC_N = SOC_0 +- tol,
 * in SOC units, whatever the grid: the boundary lines (Sundstroem, Ambuehl,
 * Guzzella 2010) take the final cost at the exact next state, so a window
 * narrower than a grid step is met exactly (dp.c, ctg_slow). */
#define DPM_FINAL_TOLERANCE 0.001
/* SOC correction of a run in which the engine delivered no work: the
 * reference efficiency of the backward cycle simulation in that case */
#define DPM_CORRECTION_EFF_FALLBACK 0.3

/* Battery constants at one SOC: Voc, resistances, power limits, and the
 * per-state factors of the step (Voc^2, 4R, 1/(2R) for discharge/charge). */
typedef struct node_c {
    double voc, rd, rc, pmax, pmin;
    double voc2, r4d, r4c, h2d, h2c;
} node_c;

/* The same per-node values as arrays over the grid (node_v, NV_COUNT rows
 * of n_x), for the next states of many nodes at once (next_nodes); row
 * NV_R4 + 1 and NV_H2 + 1 are the discharge values, NV_R4 and NV_H2 the
 * charge values. */
enum { NV_X, NV_VOC, NV_VOC2, NV_PMAX, NV_PMIN, NV_R4, NV_R4D, NV_H2, NV_H2D, NV_COUNT };

/* The results of a run, self-contained: readable whatever the model's
 * tables have become since. */
typedef struct dpm_run {
    bool ok;
    double fig[PT_DPM_FIGURE_COUNT];
    double *soc;                /* N+1 */
    int32_t *ctl, *gear;        /* N: control index, gear */
    double *op;                 /* N * PT_OP_CHANNEL_COUNT */
    double *cur, *fuel, *split; /* N */
} dpm_run;

struct pt_dpmodel {
    const pt_powertrain *p;
    const pt_cycle *c;
    const pt_battery *b;
    int32_t N;
    double dt, lhv, distance;
    double k_dis, k_chg; /* SOC step per ampere (eq. 12-13) */
    bool avx2;           /* the processor has AVX2 (battery_row) */
    /* parameters (NaN: default) */
    int32_t n_x, n_s, gear_mode, threads, route, handling, grid;
    double soc_min, soc_max, soc0, f_min, f_max, f_tol;
    double u_min, u_max, s_gear, ecms_tol, ecms_smax, ecms_kp;
    double corr_eff;               /* PT_DPM_SOC_CORRECTION_EFF (NaN: the run's mean engine efficiency) */
    double start_fuel, shift_cost; /* g a start (NaN: the powertrain's), g a shift */
    int32_t engine0;               /* engine state before the first step */
    double mem_limit;              /* PT_DPM_MEMORY_LIMIT, bytes (0: none) */
    pt_progress_fn progress;
    void *progress_ud;
    /* controls and stage tables */
    bool tables_ok;
    int32_t n_u;
    double *ctl_u;                 /* n_u */
    int32_t *ctl_g;                /* n_u: gear (1-based), 0 = chosen per stage */
    double *fuel, *pb;             /* N * n_u */
    int32_t *code, *gear;          /* N * n_u */
    unsigned char *eng;            /* N * n_u: the engine runs (PT_OP_ENGINE_ON) */
    int32_t *act, *n_act;          /* N * n_u active indices, N counts */
    double *afuel, *apb;           /* N * n_u compacted */
    size_t table_bytes;
    double precompute_s;
    /* grid */
    node_c *nodes;
    double *node_v; /* NV_COUNT rows of nodes_n; row NV_X: the node states */
    int32_t nodes_n;
    double lo, inv_dx; /* resolved grid for node detection in the callback */
    /* solver of the last DP run */
    pt_dp *dp;
    /* the last successful run (kept through a failed or cancelled one) */
    dpm_run run;
    bool inf_known;
    int32_t inf_stage, inf_reason;
    pt_busy busy; /* held by a solve (DP or ECMS) and by every call that changes the model */
};

/* the text of a ::pt_op_reason (PT_OP_REASON_LIST), "model" for another value */
static const char *reason_name(int32_t r)
{
    const pt_param_info *pi = pt__param_find(pt__param_table_of(PT_FAMILY_OP_REASON), r);
    return pi ? pi->doc : "model";
}

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* ---- the battery step (per state) ------------------------------------------ */

static inline void node_at(const pt_battery *b, double soc, node_c *n)
{
    pt__battery_at(b, soc, &n->voc, &n->rd, &n->rc, &n->pmax, &n->pmin);
    n->voc2 = n->voc * n->voc;
    n->r4d = 4.0 * n->rd;
    n->r4c = 4.0 * n->rc;
    n->h2d = 0.5 / n->rd;
    n->h2c = 0.5 / n->rc;
}

/* Next SOC from x with terminal power pb: the Rint current (paper 002
 * eq. 11) I = (Voc - sqrt(Voc^2 - 4 R P)) / (2R), R the discharge or charge
 * resistance by the sign of P; the SOC step (eq. 12-13) I k with k =
 * -dt / (3600 Q) for I >= 0 and -eta_c dt / (3600 Q) when charging.
 * PT_OP_BATTERY_LIMIT beyond the power limits (and where rounding puts the
 * maximum power point beyond Voc^2/(4R)). The current is written without
 * division: next to P = 0 it carries an absolute error of about
 * ulp(Voc)/(2R) (1e-13 A), far below anything physical; the constants are
 * per node, so a state costs one square root. */
static inline int32_t battery_step(const pt_dpmodel *m, const node_c *n, double x, double pb, double *xn)
{
    bool dis = pb >= 0.0;
    double d = n->voc2 - (dis ? n->r4d : n->r4c) * pb;
    if (pb > n->pmax || pb < n->pmin || d < 0.0) {
        *xn = x;
        return PT_OP_BATTERY_LIMIT;
    }
    double i = (n->voc - sqrt(d)) * (dis ? n->h2d : n->h2c);
    *xn = x + i * (i >= 0.0 ? m->k_dis : m->k_chg);
    return 0;
}

#if defined(__SSE2__)
/* battery_step on two lanes (SSE2), as battery_step4. */
static inline __m128d battery_step2(__m128d x, __m128d p, __m128d voc, __m128d voc2, __m128d r4, __m128d h2,
                                    __m128d pmax, __m128d pmin, __m128d kd, __m128d kc, __m128d *bad)
{
    const __m128d zero = _mm_setzero_pd();
    const __m128d d = _mm_sub_pd(voc2, _mm_mul_pd(r4, p));
    *bad = _mm_or_pd(_mm_or_pd(_mm_cmpgt_pd(p, pmax), _mm_cmplt_pd(p, pmin)), _mm_cmplt_pd(d, zero));
    const __m128d i = _mm_mul_pd(_mm_sub_pd(voc, _mm_sqrt_pd(_mm_max_pd(d, zero))), h2);
    const __m128d ipos = _mm_cmpge_pd(i, zero);
    const __m128d k = _mm_or_pd(_mm_and_pd(ipos, kd), _mm_andnot_pd(ipos, kc));
    return _mm_add_pd(x, _mm_mul_pd(i, k));
}
#endif

#if DPM_AVX2
/* battery_step on four lanes (AVX2): the next states from x with terminal
 * powers p and the node constants of each lane (r4, h2 those of the sign
 * of p), *bad the lanes beyond the limits. The same operations as
 * battery_step, so the same bits. */
__attribute__((target("avx2"))) static inline __m256d battery_step4(__m256d x, __m256d p, __m256d voc, __m256d voc2,
                                                                     __m256d r4, __m256d h2, __m256d pmax,
                                                                     __m256d pmin, __m256d kd, __m256d kc,
                                                                     __m256d *bad)
{
    const __m256d zero = _mm256_setzero_pd();
    const __m256d d = _mm256_sub_pd(voc2, _mm256_mul_pd(r4, p));
    *bad = _mm256_or_pd(_mm256_or_pd(_mm256_cmp_pd(p, pmax, _CMP_GT_OQ), _mm256_cmp_pd(p, pmin, _CMP_LT_OQ)),
                        _mm256_cmp_pd(d, zero, _CMP_LT_OQ));
    const __m256d i = _mm256_mul_pd(_mm256_sub_pd(voc, _mm256_sqrt_pd(_mm256_max_pd(d, zero))), h2);
    const __m256d k = _mm256_blendv_pd(kc, kd, _mm256_cmp_pd(i, zero, _CMP_GE_OQ));
    return _mm256_add_pd(x, _mm256_mul_pd(i, k));
}

/* battery_row four controls at a time (AVX2, chosen at run time). */
__attribute__((target("avx2"))) static int32_t battery_row_avx2(const pt_dpmodel *m, const node_c *n, double x,
                                                                 const double *pb, int32_t na, double *xn,
                                                                 int32_t *inf)
{
    int32_t a = 0;
    const __m256d vx = _mm256_set1_pd(x), vpmax = _mm256_set1_pd(n->pmax), vpmin = _mm256_set1_pd(n->pmin);
    const __m256d r4d = _mm256_set1_pd(n->r4d), r4c = _mm256_set1_pd(n->r4c), h2d = _mm256_set1_pd(n->h2d);
    const __m256d h2c = _mm256_set1_pd(n->h2c), vvoc = _mm256_set1_pd(n->voc), vvoc2 = _mm256_set1_pd(n->voc2);
    const __m256d zero = _mm256_setzero_pd(), kd = _mm256_set1_pd(m->k_dis), kc = _mm256_set1_pd(m->k_chg);
    for (; a + 4 <= na; a += 4) {
        const __m256d p = _mm256_loadu_pd(pb + a), dis = _mm256_cmp_pd(p, zero, _CMP_GE_OQ);
        __m256d bad;
        const __m256d y = battery_step4(vx, p, vvoc, vvoc2, _mm256_blendv_pd(r4c, r4d, dis),
                                        _mm256_blendv_pd(h2c, h2d, dis), vpmax, vpmin, kd, kc, &bad);
        _mm256_storeu_pd(xn + a, _mm256_blendv_pd(y, vx, bad));
        int mask = _mm256_movemask_pd(bad);
        inf[a] = (mask & 1) ? PT_OP_BATTERY_LIMIT : 0;
        inf[a + 1] = (mask & 2) ? PT_OP_BATTERY_LIMIT : 0;
        inf[a + 2] = (mask & 4) ? PT_OP_BATTERY_LIMIT : 0;
        inf[a + 3] = (mask & 8) ? PT_OP_BATTERY_LIMIT : 0;
    }
    return a;
}

#endif

/* battery_step for na terminal powers at one state: four at a time with
 * AVX2 where the processor has it, else two at a time with SSE2 where
 * available. The same IEEE operations in the same order (no contraction),
 * so the results are those of battery_step bit for bit. */
static void battery_row(const pt_dpmodel *m, const node_c *n, double x, const double *pb, int32_t na, double *xn,
                        int32_t *inf)
{
    int32_t a = 0;
#if DPM_AVX2
    if (m->avx2) a = battery_row_avx2(m, n, x, pb, na, xn, inf);
#endif
#if defined(__SSE2__)
    const __m128d vx = _mm_set1_pd(x), vpmax = _mm_set1_pd(n->pmax), vpmin = _mm_set1_pd(n->pmin);
    const __m128d r4d = _mm_set1_pd(n->r4d), r4c = _mm_set1_pd(n->r4c), h2d = _mm_set1_pd(n->h2d);
    const __m128d h2c = _mm_set1_pd(n->h2c), vvoc = _mm_set1_pd(n->voc), vvoc2 = _mm_set1_pd(n->voc2);
    const __m128d zero = _mm_setzero_pd(), kd = _mm_set1_pd(m->k_dis), kc = _mm_set1_pd(m->k_chg);
    for (; a + 2 <= na; a += 2) {
        const __m128d p = _mm_loadu_pd(pb + a), dis = _mm_cmpge_pd(p, zero);
        __m128d bad;
        const __m128d y = battery_step2(vx, p, vvoc, vvoc2, _mm_or_pd(_mm_and_pd(dis, r4d), _mm_andnot_pd(dis, r4c)),
                                        _mm_or_pd(_mm_and_pd(dis, h2d), _mm_andnot_pd(dis, h2c)), vpmax, vpmin, kd,
                                        kc, &bad);
        _mm_storeu_pd(xn + a, _mm_or_pd(_mm_and_pd(bad, vx), _mm_andnot_pd(bad, y)));
        int mask = _mm_movemask_pd(bad);
        inf[a] = (mask & 1) ? PT_OP_BATTERY_LIMIT : 0;
        inf[a + 1] = (mask & 2) ? PT_OP_BATTERY_LIMIT : 0;
    }
#endif
    for (; a < na; ++a) inf[a] = battery_step(m, n, x, pb[a], &xn[a]);
}

/* ---- the built-in model route ---------------------------------------------- */

static int32_t fast_active(const int32_t **idx, int32_t k, void *ud)
{
    const pt_dpmodel *m = ud;
    *idx = m->act + (size_t)k * (size_t)m->n_u;
    return m->n_act[k];
}

static const double *fast_costs(int32_t k, void *ud)
{
    const pt_dpmodel *m = ud;
    return m->afuel + (size_t)k * (size_t)m->n_u;
}

static void fast_eval(double *xn, double *cost, int32_t *inf, int32_t k, const double *xs, int32_t nx, int32_t node0,
                      bool all, void *ud)
{
    const pt_dpmodel *m = ud;
    const pt_battery *b = m->b;
    const size_t base = (size_t)k * (size_t)m->n_u;
    for (int32_t i = 0; i < nx; ++i) {
        node_c nc;
        const node_c *n = &nc;
        if (node0 >= 0) n = &m->nodes[node0 + i];
        else node_at(b, xs[i], &nc);
        const double x = xs[i];
        if (all) {
            for (int32_t j = 0; j < m->n_u; ++j) {
                size_t p = (size_t)j * (size_t)nx + (size_t)i;
                int32_t code = m->code[base + j];
                if (cost) cost[p] = m->fuel[base + j];
                if (code) {
                    inf[p] = code;
                    xn[p] = x;
                } else {
                    inf[p] = battery_step(m, n, x, m->pb[base + j], &xn[p]);
                }
            }
            continue;
        }
        const int32_t na = m->n_act[k];
        const double *apb = m->apb + base, *af = m->afuel + base;
        if (nx == 1) { /* the solver's usual call: contiguous outputs */
            battery_row(m, n, x, apb, na, xn, inf);
            if (cost) memcpy(cost, af, (size_t)na * sizeof *cost);
        } else {
            for (int32_t a = 0; a < na; ++a) {
                size_t p = (size_t)a * (size_t)nx + (size_t)i;
                inf[p] = battery_step(m, n, x, apb[a], &xn[p]);
                if (cost) cost[p] = af[a];
            }
        }
    }
}

#if DPM_AVX2
/* next_nodes four nodes at a time (AVX2): battery_step4 with the node
 * constants loaded per node and the control's power broadcast. Returns
 * the number of nodes done (a multiple of 4). */
__attribute__((target("avx2"))) static int32_t next_nodes_avx2(const pt_dpmodel *m, const double *apb, int32_t na,
                                                                int32_t node0, int32_t nx, double *xn)
{
    const int32_t n4 = nx & ~3;
    const size_t ld = (size_t)m->nodes_n;
    const double *v = m->node_v + node0;
    const double *vx = v + NV_X * ld, *voc = v + NV_VOC * ld, *voc2 = v + NV_VOC2 * ld;
    const double *pmax = v + NV_PMAX * ld, *pmin = v + NV_PMIN * ld;
    const __m256d kd = _mm256_set1_pd(m->k_dis), kc = _mm256_set1_pd(m->k_chg), nan = _mm256_set1_pd((double)NAN);
    for (int32_t a = 0; a < na; ++a) {
        const bool dis = apb[a] >= 0.0; /* the resistance by the sign of P */
        const double *r4 = v + (NV_R4 + dis) * ld, *h2 = v + (NV_H2 + dis) * ld;
        const __m256d p = _mm256_set1_pd(apb[a]);
        double *out = xn + (size_t)a * (size_t)nx;
        for (int32_t i = 0; i < n4; i += 4) {
            __m256d bad;
            const __m256d y = battery_step4(_mm256_loadu_pd(vx + i), p, _mm256_loadu_pd(voc + i),
                                            _mm256_loadu_pd(voc2 + i), _mm256_loadu_pd(r4 + i),
                                            _mm256_loadu_pd(h2 + i), _mm256_loadu_pd(pmax + i),
                                            _mm256_loadu_pd(pmin + i), kd, kc, &bad);
            _mm256_storeu_pd(out + i, _mm256_blendv_pd(y, nan, bad));
        }
    }
    return n4;
}
#endif

/* The next states of the active controls of stage k at the grid nodes
 * node0 .. node0+nx-1, pair a*nx + i, NaN where the battery step is
 * infeasible (pt_dp_fast_model.next_nodes): battery_step per pair, four
 * nodes at a time with AVX2 where the processor has it, then two at a
 * time with SSE2. */
static void fast_next_nodes(double *xn, int32_t k, int32_t node0, int32_t nx, void *ud)
{
    const pt_dpmodel *m = ud;
    const size_t base = (size_t)k * (size_t)m->n_u;
    const int32_t na = m->n_act[k];
    const double *apb = m->apb + base;
    int32_t i0 = 0;
#if DPM_AVX2
    if (m->avx2) i0 = next_nodes_avx2(m, apb, na, node0, nx, xn);
#endif
#if defined(__SSE2__)
    if (i0 + 2 <= nx) { /* two nodes at a time (SSE2), as next_nodes_avx2 */
        const size_t ld = (size_t)m->nodes_n;
        const double *v = m->node_v + node0;
        const __m128d kd = _mm_set1_pd(m->k_dis), kc = _mm_set1_pd(m->k_chg), nan = _mm_set1_pd((double)NAN);
        const int32_t n2 = nx & ~1;
        for (int32_t a = 0; a < na; ++a) {
            const bool dis = apb[a] >= 0.0;
            const double *r4 = v + (NV_R4 + dis) * ld, *h2 = v + (NV_H2 + dis) * ld;
            const __m128d p = _mm_set1_pd(apb[a]);
            double *out = xn + (size_t)a * (size_t)nx;
            for (int32_t i = i0; i < n2; i += 2) {
                __m128d bad;
                const __m128d y = battery_step2(_mm_loadu_pd(v + NV_X * ld + i), p, _mm_loadu_pd(v + NV_VOC * ld + i),
                                                _mm_loadu_pd(v + NV_VOC2 * ld + i), _mm_loadu_pd(r4 + i),
                                                _mm_loadu_pd(h2 + i), _mm_loadu_pd(v + NV_PMAX * ld + i),
                                                _mm_loadu_pd(v + NV_PMIN * ld + i), kd, kc, &bad);
                _mm_storeu_pd(out + i, _mm_or_pd(_mm_and_pd(bad, nan), _mm_andnot_pd(bad, y)));
            }
        }
        i0 = n2;
    }
#endif
    for (int32_t a = 0; a < na; ++a)
        for (int32_t i = i0; i < nx; ++i) {
            double *y = &xn[(size_t)a * (size_t)nx + (size_t)i];
            const node_c *n = &m->nodes[node0 + i];
            if (battery_step(m, n, m->node_v[node0 + i], apb[a], y)) *y = (double)NAN;
        }
}

/* ---- the public callback route ------------------------------------------- */

int32_t pt_dpmodel_callback(double *x_next, double *cost, int32_t *infeasible, int32_t stage, const double *x,
                            const double *u, size_t n, void *user_data)
{
    const pt_dpmodel *m = user_data;
    if (!m || !m->tables_ok || stage < 0 || stage >= m->N) return 1;
    const size_t base = (size_t)stage * (size_t)m->n_u;
    const double *uidx = u + 2 * n;
    for (size_t i = 0; i < n; ++i) {
        double xi = x[i];
        double dj = uidx[i];
        int32_t j = dj >= 0 && dj < m->n_u ? (int32_t)dj : -1;
        if (j < 0 || !isfinite(xi)) {
            infeasible[i] = PT_OP_CONTROL_RANGE;
            x_next[i] = 0.0;
            cost[i] = 0.0;
            continue;
        }
        cost[i] = m->fuel[base + j];
        if (m->code[base + j]) {
            infeasible[i] = m->code[base + j];
            x_next[i] = xi;
            continue;
        }
        /* a grid node uses its cached constants: the same values as below */
        node_c nc;
        const node_c *nd = &nc;
        double pn = (xi - m->lo) * m->inv_dx + 0.5;
        int32_t in = pn >= 0 && pn < m->nodes_n ? (int32_t)pn : -1;
        if (in >= 0 && m->node_v[in] == xi) nd = &m->nodes[in];
        else node_at(m->b, xi, &nc);
        infeasible[i] = battery_step(m, nd, xi, m->pb[base + j], &x_next[i]);
    }
    return 0;
}

/* ---- lifetime and parameters ----------------------------------------------- */

static void free_tables(pt_dpmodel *m)
{
    free(m->ctl_u);
    free(m->ctl_g);
    free(m->fuel);
    free(m->pb);
    free(m->code);
    free(m->gear);
    free(m->act);
    free(m->n_act);
    free(m->afuel);
    free(m->apb);
    free(m->eng);
    m->eng = NULL;
    m->ctl_u = m->fuel = m->pb = m->afuel = m->apb = NULL;
    m->ctl_g = m->code = m->gear = m->act = m->n_act = NULL;
    m->tables_ok = false;
    m->table_bytes = 0;
}

static void free_run(dpm_run *r)
{
    free(r->soc);
    free(r->ctl);
    free(r->gear);
    free(r->op);
    free(r->cur);
    free(r->fuel);
    free(r->split);
    memset(r, 0, sizeof *r);
}

/* A run starts with empty results, the last successful ones set aside
 * (*prev); end_run keeps the new ones if the run succeeded (status s),
 * else puts the old ones back. */
static dpm_run begin_run(pt_dpmodel *m)
{
    dpm_run prev = m->run;
    memset(&m->run, 0, sizeof m->run);
    return prev;
}
static pt_status end_run(pt_dpmodel *m, dpm_run *prev, pt_status s)
{
    if (s == PT_OK) {
        free_run(prev);
    } else {
        free_run(&m->run);
        m->run = *prev;
    }
    return s;
}

pt_status pt_dpmodel_new(pt_dpmodel **out, const pt_powertrain *p, const pt_cycle *c)
{
    if (!out) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_new: out is NULL");
    *out = NULL;
    if (!p || !c) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_new: NULL argument");
    if (!p->battery)
        return pt__error(PT_E_UNSUPPORTED, "pt_dpmodel_new: the powertrain has no battery: its SOC is the DP state");
    if (!(c->dt_s > 0.0) || c->n < 2)
        return pt__error(PT_E_UNSUPPORTED, "pt_dpmodel_new: the cycle needs at least one step of positive length");
    pt_dpmodel *m = calloc(1, sizeof *m);
    if (!m) return pt__error(PT_E_NOMEM, "pt_dpmodel_new: out of memory");
    m->p = p;
    m->c = c;
    m->b = p->battery;
    m->N = (int32_t)pt__cycle_steps(c);
    m->dt = c->dt_s;
#if DPM_AVX2
    m->avx2 = __builtin_cpu_supports("avx2") != 0;
#endif
    pt__battery_dsoc_per_amp(m->b, m->dt, &m->k_dis, &m->k_chg); /* paper 002 eq. 12-13 */
    m->lhv = p->engine ? pt__engine_lhv_j_g(p->engine) : 43000.0;
    for (size_t k = 0; k + 1 < c->n; ++k) m->distance += c->v_mean_m_s[k] * c->dt_s;
    m->n_x = 61;
    m->n_s = 21;
    m->threads = 1;
    m->handling = PT_DP_BOUNDARY_LINE;
    m->soc_min = m->soc_max = m->soc0 = m->f_min = m->f_max = m->f_tol = (double)NAN;
    m->u_min = m->u_max = m->corr_eff = (double)NAN;
    m->s_gear = 2.5;
    m->ecms_tol = 0.002;
    m->ecms_smax = 20.0;
    m->start_fuel = (double)NAN;
    m->mem_limit = 1073741824.0; /* 1 GiB */
    *out = m;
    return PT_OK;
}

void pt_dpmodel_free(pt_dpmodel *m)
{
    if (!m) return;
    free_tables(m);
    free_run(&m->run);
    free(m->nodes);
    free(m->node_v);
    pt_dp_free(m->dp);
    free(m);
}

static pt_status dpm_set_param_(pt_dpmodel *m, pt_dpmodel_param param, double value)
{
    /* bounds from PT_DPMODEL_PARAM_LIST; PT_DPM_RESERVED_14 is not in it */
    pt_status st = pt__param_validate(pt__param_table_of(PT_FAMILY_DPMODEL_PARAM), param, value, "pt_dpmodel_set_param");
    if (st != PT_OK) return st;
    switch (param) {
    case PT_DPM_SOC_POINTS: m->n_x = (int32_t)value; break;
    case PT_DPM_SOC_MIN: m->soc_min = value; break;
    case PT_DPM_SOC_MAX: m->soc_max = value; break;
    case PT_DPM_SOC_INITIAL: m->soc0 = value; break;
    case PT_DPM_FINAL_MIN: m->f_min = value; break;
    case PT_DPM_FINAL_MAX: m->f_max = value; break;
    case PT_DPM_FINAL_TOLERANCE: m->f_tol = value; break;
    case PT_DPM_SPLIT_POINTS: m->n_s = (int32_t)value; m->tables_ok = false; break;
    case PT_DPM_SPLIT_MIN: m->u_min = value; m->tables_ok = false; break;
    case PT_DPM_SPLIT_MAX: m->u_max = value; m->tables_ok = false; break;
    case PT_DPM_GEAR: m->gear_mode = (int32_t)value; m->tables_ok = false; break;
    case PT_DPM_GEAR_EQUIVALENCE: m->s_gear = value; m->tables_ok = false; break;
    case PT_DPM_THREADS: m->threads = (int32_t)value; break;
    case PT_DPM_RESERVED_14: break; /* not in the table: refused above */
    case PT_DPM_INFEASIBLE_HANDLING: m->handling = (int32_t)value; break;
    case PT_DPM_ECMS_TOLERANCE: m->ecms_tol = value; break;
    case PT_DPM_ECMS_S_MAX: m->ecms_smax = value; break;
    case PT_DPM_ECMS_FEEDBACK: m->ecms_kp = value; break;
    case PT_DPM_START_FUEL_G: m->start_fuel = value; break;
    case PT_DPM_SHIFT_COST_G:
        /* the planetary's engine-off controls: one, or one per gear */
        if ((value > 0.0) != (m->shift_cost > 0.0) && pt__powertrain_speed_coupled(m->p)) m->tables_ok = false;
        m->shift_cost = value;
        break;
    case PT_DPM_ENGINE_INITIAL: m->engine0 = (int32_t)value; break;
    case PT_DPM_MEMORY_LIMIT: m->mem_limit = value; break;
    case PT_DPM_SOC_CORRECTION_EFF: m->corr_eff = value; break;
    case PT_DPM_GRID: m->grid = (int32_t)value; break;
    }
    return PT_OK;
}

pt_status pt_dpmodel_set_param(pt_dpmodel *m, pt_dpmodel_param param, double value)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_set_param: model is NULL");
    if (!pt__busy_take(&m->busy)) return pt__busy_error("pt_dpmodel_set_param");
    return pt__busy_give(&m->busy, dpm_set_param_(m, param, value));
}

/* Resolved values. */
static double r_soc_min(const pt_dpmodel *m)
{
    double lo, hi;
    pt__battery_window(m->b, &lo, &hi);
    return isnan(m->soc_min) ? lo : m->soc_min;
}
static double r_soc_max(const pt_dpmodel *m)
{
    double lo, hi;
    pt__battery_window(m->b, &lo, &hi);
    return isnan(m->soc_max) ? hi : m->soc_max;
}
static double r_soc0(const pt_dpmodel *m);
/* The final window: default SOC_N = SOC_0 (charge-sustaining), free within
 * the bounds without an engine (nothing can recharge the battery). */
static double r_final_min(const pt_dpmodel *m)
{
    return !isnan(m->f_min) ? m->f_min : (m->p->engine ? r_soc0(m) : r_soc_min(m));
}
static double r_final_max(const pt_dpmodel *m)
{
    return !isnan(m->f_max) ? m->f_max : (m->p->engine ? r_soc0(m) : r_soc_max(m));
}
static double r_soc0(const pt_dpmodel *m)
{
    return isnan(m->soc0) ? 0.5 * (r_soc_min(m) + r_soc_max(m)) : m->soc0;
}
/* The half-width of an equality window (the default SOC_N = SOC_0):
 * DPM_FINAL_TOLERANCE with the boundary lines; the plain methods (infinity,
 * penalty) need a grid node inside the window, so at least half a grid step. */
static double r_final_tol(const pt_dpmodel *m)
{
    if (!isnan(m->f_tol)) return m->f_tol;
    const double half = 0.5 * (r_soc_max(m) - r_soc_min(m)) / (m->n_x - 1);
    return m->handling == PT_DP_BOUNDARY_LINE || half < DPM_FINAL_TOLERANCE ? DPM_FINAL_TOLERANCE : half;
}
/* the planetary's engine-off mode: a control of its own */
static bool is_planetary(const pt_dpmodel *m) { return pt__powertrain_speed_coupled(m->p); }
static double r_u_min(const pt_dpmodel *m) { return isnan(m->u_min) ? pt__powertrain_control_min(m->p) : m->u_min; }
static double r_u_max(const pt_dpmodel *m) { return isnan(m->u_max) ? 1.0 : m->u_max; }
static double r_start_fuel(const pt_dpmodel *m) { return isnan(m->start_fuel) ? m->p->start_fuel_g : m->start_fuel; }

pt_status pt_dpmodel_get_param(double *out, const pt_dpmodel *m, pt_dpmodel_param param)
{
    if (!out || !m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_get_param: NULL argument");
    if (!pt__param_find(pt__param_table_of(PT_FAMILY_DPMODEL_PARAM), param))
        return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_get_param: unknown parameter %d", (int)param);
    switch (param) {
    case PT_DPM_SOC_POINTS: *out = m->n_x; break;
    case PT_DPM_SOC_MIN: *out = r_soc_min(m); break;
    case PT_DPM_SOC_MAX: *out = r_soc_max(m); break;
    case PT_DPM_SOC_INITIAL: *out = r_soc0(m); break;
    case PT_DPM_FINAL_MIN: *out = r_final_min(m); break;
    case PT_DPM_FINAL_MAX: *out = r_final_max(m); break;
    case PT_DPM_FINAL_TOLERANCE: *out = r_final_tol(m); break;
    case PT_DPM_SPLIT_POINTS: *out = m->n_s; break;
    case PT_DPM_SPLIT_MIN: *out = r_u_min(m); break;
    case PT_DPM_SPLIT_MAX: *out = r_u_max(m); break;
    case PT_DPM_GEAR: *out = m->gear_mode; break;
    case PT_DPM_GEAR_EQUIVALENCE: *out = m->s_gear; break;
    case PT_DPM_THREADS: *out = m->threads; break;
    case PT_DPM_RESERVED_14: break; /* not in the table: refused above */
    case PT_DPM_INFEASIBLE_HANDLING: *out = m->handling; break;
    case PT_DPM_ECMS_TOLERANCE: *out = m->ecms_tol; break;
    case PT_DPM_ECMS_S_MAX: *out = m->ecms_smax; break;
    case PT_DPM_ECMS_FEEDBACK: *out = m->ecms_kp; break;
    case PT_DPM_START_FUEL_G: *out = r_start_fuel(m); break;
    case PT_DPM_SHIFT_COST_G: *out = m->shift_cost; break;
    case PT_DPM_ENGINE_INITIAL: *out = m->engine0; break;
    case PT_DPM_MEMORY_LIMIT: *out = m->mem_limit; break;
    case PT_DPM_SOC_CORRECTION_EFF: *out = m->corr_eff; break; /* NaN: measured per run */
    case PT_DPM_GRID: *out = m->grid; break;
    default: return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_get_param: unknown parameter %d", (int)param);
    }
    return PT_OK;
}

static pt_status dpm_set_progress_(pt_dpmodel *m, pt_progress_fn progress, void *user_data)
{
    m->progress = progress;
    m->progress_ud = user_data;
    return PT_OK;
}

pt_status pt_dpmodel_set_progress(pt_dpmodel *m, pt_progress_fn progress, void *user_data)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_set_progress: model is NULL");
    if (!pt__busy_take(&m->busy)) return pt__busy_error("pt_dpmodel_set_progress");
    return pt__busy_give(&m->busy, dpm_set_progress_(m, progress, user_data));
}

/* ---- precomputation ---------------------------------------------------------- */

/* The wheel demand of stage k: speed, acceleration and grade of the step,
 * and for a tracked vehicle the turn radius and terrain of the step's
 * sample (paper 002 eq. 2; straight running on terrain 0 reduces to
 * pt__powertrain_wheel, and wheeled vehicles ignore both). Returns
 * DPM_REASON_TURN where the turn cannot be driven (skid or rollover). */
static int32_t stage_demand(const pt_dpmodel *m, int32_t k, double *w, double *t, double *dw)
{
    double v, a, gr;
    pt__cycle_step_values(m->c, (size_t)k, &v, &a, &gr);
    pt_status s = pt_powertrain_wheel_turn(m->p, v, a, gr, pt__cycle_turn_radius_at(m->c, (size_t)k),
                                           pt__cycle_terrain_at(m->c, (size_t)k), w, t, dw);
    return s == PT_OK ? 0 : DPM_REASON_TURN;
}

static void eval_control(const pt_dpmodel *m, double w, double t, double dw, int g, double u, double *fuel,
                         double *pb, int32_t *code, unsigned char *eng)
{
    pt_op op;
    pt__powertrain_eval(m->p, w, t, dw, g, u, &op);
    *eng = op.v[PT_OP_ENGINE_ON] > 0.5;
    *fuel = op.v[PT_OP_FUEL_RATE] * m->dt;
    *pb = op.v[PT_OP_BATTERY_POWER];
    *code = (int32_t)op.v[PT_OP_INFEASIBLE];
    if (*code == 0 && (!isfinite(*fuel) || !isfinite(*pb))) *code = PT_OP_CONTROL_RANGE;
    if (!isfinite(*fuel)) *fuel = 0.0;
    if (!isfinite(*pb)) *pb = 0.0;
}

static void precompute_stage(pt_dpmodel *m, int32_t k)
{
    double w, t, dw;
    const int32_t turn = stage_demand(m, k, &w, &t, &dw);
    const size_t base = (size_t)k * (size_t)m->n_u;
    const int32_t n_g = pt__powertrain_gears(m->p);
    for (int32_t j = 0; j < m->n_u; ++j) {
        size_t q = base + (size_t)j;
        if (turn) { /* no control drives this step */
            m->fuel[q] = 0.0;
            m->pb[q] = 0.0;
            m->code[q] = turn;
            m->gear[q] = m->ctl_g[j] > 0 ? m->ctl_g[j] : 1;
            m->eng[q] = 0;
            continue;
        }
        if (m->gear_mode >= 0) { /* the gear of the control */
            int32_t g = m->ctl_g[j];
            eval_control(m, w, t, dw, g - 1, m->ctl_u[j], &m->fuel[q], &m->pb[q], &m->code[q], &m->eng[q]);
            m->gear[q] = g;
            continue;
        }
        /* preselection: the feasible gear of least equivalent fuel
         * fuel + s_gear P_b dt / LHV (ties: the lower gear); none feasible:
         * gear 1 with its reason */
        double best = HUGE_VAL;
        for (int32_t g = 1; g <= n_g; ++g) {
            double f, pb;
            int32_t code;
            unsigned char eng;
            eval_control(m, w, t, dw, g - 1, m->ctl_u[j], &f, &pb, &code, &eng);
            double h = f + m->s_gear * pb * m->dt / m->lhv;
            if ((code == 0 && h < best) || g == 1) {
                if (code == 0 && h < best) best = h;
                m->fuel[q] = f;
                m->pb[q] = pb;
                m->code[q] = code;
                m->gear[q] = g;
                m->eng[q] = eng;
            }
        }
    }
    int32_t na = 0;
    for (int32_t j = 0; j < m->n_u; ++j) {
        size_t q = base + (size_t)j;
        if (m->code[q]) continue;
        m->act[base + (size_t)na] = j;
        m->afuel[base + (size_t)na] = m->fuel[q];
        m->apb[base + (size_t)na] = m->pb[q];
        ++na;
    }
    m->n_act[k] = na;
}

typedef struct pre_job {
    pt_dpmodel *m;
} pre_job;

static void precompute_task(void *ctx, int w, int workers)
{
    pt_dpmodel *m = ((pre_job *)ctx)->m;
    int k0, k1;
    pt__pool_share(w, workers, m->N, &k0, &k1);
    for (int k = k0; k < k1; ++k) precompute_stage(m, k);
}

/* PT_DPM_MEMORY_LIMIT against the stage tables (refused before they are built) */
static pt_status tables_fit(const pt_dpmodel *m, size_t table_bytes)
{
    char a[32];
    if (m->mem_limit > 0 && (double)table_bytes > m->mem_limit)
        return pt__error(PT_E_LIMIT, "dpmodel: the stage tables of %d stages x %d controls need %zu bytes, above "
                                    "PT_DPM_MEMORY_LIMIT = %s", m->N, m->n_u, table_bytes,
                        pt__fmt_double(a, m->mem_limit));
    return PT_OK;
}

static pt_status build_tables(pt_dpmodel *m)
{
    if (m->tables_ok) return tables_fit(m, m->table_bytes);
    double t0 = now_s();
    free_tables(m);
    char a[32], b[32];
    const int32_t n_g = pt__powertrain_gears(m->p);
    if (m->gear_mode > n_g)
        return pt__error(PT_E_RANGE, "PT_DPM_GEAR: gear %d requested, the gearbox has %d", m->gear_mode, n_g);
    double u0 = r_u_min(m), u1 = r_u_max(m);
    if (u0 > u1 || (m->n_s > 1 && u0 == u1))
        return pt__error(PT_E_RANGE, "PT_DPM_SPLIT_MIN (%s) must be below PT_DPM_SPLIT_MAX (%s)", pt__fmt_double(a, u0),
                        pt__fmt_double(b, u1));
    int32_t gears_as_controls = m->gear_mode == 0 ? n_g : 1;
    /* planetary: the motor-speed grid in every gear, plus one engine-off
     * control (u = -2: carrier locked, the gear plays no part; listed in
     * gear 1), or one per gear when shifts are priced, so that the engine
     * can stop and restart without a change of the selected gear */
    const bool off_per_gear = m->gear_mode == 0 && m->shift_cost > 0.0;
    const int32_t extra = is_planetary(m) ? (off_per_gear ? n_g : 1) : 0;
    m->n_u = m->n_s * gears_as_controls + extra;
    size_t nu = (size_t)m->n_u, cells = (size_t)m->N * nu;
    const size_t table_bytes = nu * (sizeof(double) + sizeof(int32_t)) +
                               cells * (4 * sizeof(double) + 3 * sizeof(int32_t) + 1) + (size_t)m->N * sizeof(int32_t);
    pt_status fit = tables_fit(m, table_bytes);
    if (fit != PT_OK) return fit;
    m->ctl_u = malloc(nu * sizeof(double));
    m->ctl_g = malloc(nu * sizeof(int32_t));
    m->fuel = malloc(cells * sizeof(double));
    m->pb = malloc(cells * sizeof(double));
    m->code = malloc(cells * sizeof(int32_t));
    m->gear = malloc(cells * sizeof(int32_t));
    m->act = malloc(cells * sizeof(int32_t));
    m->n_act = malloc((size_t)m->N * sizeof(int32_t));
    m->afuel = malloc(cells * sizeof(double));
    m->apb = malloc(cells * sizeof(double));
    m->eng = malloc(cells);
    if (!m->eng || !m->ctl_u || !m->ctl_g || !m->fuel || !m->pb || !m->code || !m->gear || !m->act || !m->n_act || !m->afuel ||
        !m->apb) {
        free_tables(m);
        return pt__error(PT_E_NOMEM, "dpmodel: out of memory for %d stages x %d controls", m->N, m->n_u);
    }
    m->table_bytes = table_bytes;
    /* the split grid: u_min + (u_max - u_min) s / (n - 1), the ends exact
     * (u = 1 is the electric mode, u = 0 engine only) */
    for (int32_t g = 0; g < gears_as_controls; ++g)
        for (int32_t s = 0; s < m->n_s; ++s) {
            double u = m->n_s == 1 ? u0 : (s == m->n_s - 1 ? u1 : u0 + (u1 - u0) * s / (m->n_s - 1));
            int32_t j = g * m->n_s + s;
            m->ctl_u[j] = u;
            m->ctl_g[j] = m->gear_mode == 0 ? g + 1 : (m->gear_mode > 0 ? m->gear_mode : 0);
        }
    for (int32_t e = 0; e < extra; ++e) {
        int32_t j = m->n_s * gears_as_controls + e;
        m->ctl_u[j] = DPM_ENGINE_OFF;
        m->ctl_g[j] = off_per_gear ? e + 1 : (m->gear_mode > 0 ? m->gear_mode : (m->gear_mode == 0 ? 1 : 0));
    }
    int workers = m->threads;
    if (workers > m->N) workers = m->N;
    pt_pool *pool = NULL;
    pt_status s = pt__pool_new(&pool, workers < 1 ? 1 : workers);
    if (s != PT_OK) {
        free_tables(m);
        return s;
    }
    pre_job job = {m};
    pt__pool_run(pool, precompute_task, &job);
    pt__pool_free(pool);
    m->tables_ok = true;
    m->precompute_s = now_s() - t0;
    return PT_OK;
}

static pt_status dpm_precompute_(double *buf, size_t cap, size_t *needed, pt_dpmodel *m)
{
    pt_status s = build_tables(m);
    if (s != PT_OK) return s;
    size_t n = 3 * (size_t)m->n_u;
    if (needed) *needed = n;
    if (!buf && cap == 0) return PT_OK;
    if (!buf || cap < n)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_dpmodel_precompute: %zu values needed, capacity %zu", n, cap);
    for (int32_t j = 0; j < m->n_u; ++j) {
        buf[j] = m->ctl_u[j];
        buf[(size_t)m->n_u + (size_t)j] = m->ctl_g[j];
        buf[2 * (size_t)m->n_u + (size_t)j] = j;
    }
    return PT_OK;
}

pt_status pt_dpmodel_precompute(double *buf, size_t cap, size_t *needed, pt_dpmodel *m)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_precompute: model is NULL");
    if (!pt__busy_take(&m->busy)) return pt__busy_error("pt_dpmodel_precompute");
    return pt__busy_give(&m->busy, dpm_precompute_(buf, cap, needed, m));
}

/* ---- results --------------------------------------------------------------- */

static pt_status alloc_run(pt_dpmodel *m)
{
    dpm_run *r = &m->run;
    free_run(r);
    size_t N = (size_t)m->N;
    r->soc = malloc((N + 1) * sizeof(double));
    r->ctl = malloc(N * sizeof(int32_t));
    r->gear = malloc(N * sizeof(int32_t));
    r->op = malloc(N * PT_OP_CHANNEL_COUNT * sizeof(double));
    r->cur = malloc(N * sizeof(double));
    r->fuel = malloc(N * sizeof(double));
    r->split = malloc(N * sizeof(double));
    if (!r->soc || !r->ctl || !r->gear || !r->op || !r->cur || !r->fuel || !r->split) {
        free_run(r);
        return pt__error(PT_E_NOMEM, "dpmodel: out of memory for the results");
    }
    return PT_OK;
}

static size_t run_bytes(const pt_dpmodel *m)
{
    return (size_t)m->N * ((4 + PT_OP_CHANNEL_COUNT) * sizeof(double) + 2 * sizeof(int32_t)) + sizeof(double);
}

static void count_modes(pt_dpmodel *m);

/* SOC-corrected fuel (the convention of the backward cycle simulation's
 * fuel_corrected_g): the stored energy the run took from the battery,
 * -dE = E_oc(SOC_0) - E_oc(SOC_N), as fuel at a reference efficiency,
 * m_corr = m_fuel - dE / (eta LHV) (Guzzella & Sciarretta, Vehicle
 * Propulsion Systems: the SOC correction of a hybrid's fuel consumption).
 * eta: PT_DPM_SOC_CORRECTION_EFF, by default the run's mean engine
 * efficiency, shaft work / fuel energy (with the starts' fuel). Without an
 * engine there is no fuel to correct. */
static void soc_correction(pt_dpmodel *m, double shaft_j)
{
    const double de = pt__battery_stored_energy_j(m->b, m->run.soc[0], m->run.soc[m->N]);
    const double fuel = m->run.fig[PT_DPM_FUEL_G], e_fuel = fuel * m->lhv;
    double eta = m->corr_eff;
    if (isnan(eta)) eta = e_fuel > 0.0 && shaft_j > 0.0 ? shaft_j / e_fuel : DPM_CORRECTION_EFF_FALLBACK;
    m->run.fig[PT_DPM_BATTERY_STORED_CHANGE_J] = de;
    m->run.fig[PT_DPM_CORRECTION_EFFICIENCY] = m->p->engine ? eta : (double)NAN;
    m->run.fig[PT_DPM_FUEL_CORRECTED_G] = m->p->engine ? fuel - de / (eta * m->lhv) : fuel;
}

/* The channels of the trajectory in r_soc/r_ctl: the operating point of
 * each step re-evaluated with the powertrain model, the battery current at
 * the step's SOC, the fuel of the step. */
static void fill_series(pt_dpmodel *m)
{
    double total = 0.0, shaft = 0.0; /* fuel g; engine shaft work J */
    for (int32_t k = 0; k < m->N; ++k) {
        size_t q = (size_t)k * (size_t)m->n_u + (size_t)m->run.ctl[k];
        double w, t, dw;
        (void)stage_demand(m, k, &w, &t, &dw);
        pt_op op;
        pt__powertrain_eval(m->p, w, t, dw, m->gear[q] - 1, m->ctl_u[m->run.ctl[k]], &op);
        memcpy(m->run.op + (size_t)k * PT_OP_CHANNEL_COUNT, op.v, sizeof op.v);
        if (op.v[PT_OP_ENGINE_ON] > 0.5) shaft += op.v[PT_OP_ENGINE_TORQUE] * op.v[PT_OP_ENGINE_SPEED] * m->dt;
        node_c n;
        node_at(m->b, m->run.soc[k], &n);
        double pb = m->pb[q];
        m->run.cur[k] = pt__battery_current_rint(n.voc, pb >= 0.0 ? n.rd : n.rc, pb);
        m->run.fuel[k] = m->fuel[q];
        m->run.gear[k] = m->gear[q];
        m->run.split[k] = m->ctl_u[m->run.ctl[k]];
        total += m->fuel[q];
    }
    double act = 0.0;
    for (int32_t k = 0; k < m->N; ++k) act += m->n_act[k];
    m->run.fig[PT_DPM_FUEL_G] = total;
    m->run.fig[PT_DPM_FUEL_KG] = total * 1e-3;
    m->run.fig[PT_DPM_SOC_FINAL] = m->run.soc[m->N];
    m->run.fig[PT_DPM_SOC_INITIAL_USED] = m->run.soc[0];
    m->run.fig[PT_DPM_STAGES] = m->N;
    m->run.fig[PT_DPM_CONTROLS] = m->n_u;
    m->run.fig[PT_DPM_ACTIVE_CONTROLS] = act / m->N;
    m->run.fig[PT_DPM_DISTANCE_M] = m->distance;
    count_modes(m);
    soc_correction(m, shaft);
}

/* The most frequent reason of the stage table at k (0: none). */
static int32_t table_reason(const pt_dpmodel *m, int32_t k)
{
    int32_t count[16] = {0}, best = 0;
    for (int32_t j = 0; j < m->n_u; ++j) {
        int32_t r = m->code[(size_t)k * (size_t)m->n_u + (size_t)j];
        if (r > 0 && r < 16) ++count[r];
    }
    for (int32_t r = 1; r < 16; ++r)
        if (count[r] > count[best]) best = r;
    return best;
}

static pt_status check_soc(const pt_dpmodel *m)
{
    char a[32], b[32], c[32], d[32];
    double lo = r_soc_min(m), hi = r_soc_max(m), x0 = r_soc0(m);
    if (!(hi > lo))
        return pt__error(PT_E_RANGE, "dpmodel: the SOC bounds [%s, %s] are empty", pt__fmt_double(a, lo),
                        pt__fmt_double(b, hi));
    if (!(x0 >= lo && x0 <= hi))
        return pt__error(PT_E_RANGE, "dpmodel: SOC_0 = %s is outside the SOC bounds [%s, %s]", pt__fmt_double(a, x0),
                        pt__fmt_double(b, lo), pt__fmt_double(c, hi));
    const double f_lo = r_final_min(m), f_hi = r_final_max(m);
    if (f_lo > f_hi)
        return pt__error(PT_E_RANGE,
                        "dpmodel: the final window [%s, %s] is empty (PT_DPM_FINAL_MIN above PT_DPM_FINAL_MAX)",
                        pt__fmt_double(a, f_lo), pt__fmt_double(b, f_hi));
    /* the battery's own window binds the DP as it binds the cycle simulation */
    double b_lo, b_hi;
    pt__battery_window(m->b, &b_lo, &b_hi);
    if (lo < b_lo || hi > b_hi)
        return pt__error(PT_E_RANGE,
                        "dpmodel: the SOC bounds [%s, %s] go beyond the battery's window [%s, %s] (its soc_min and "
                        "soc_max: widen those to widen the DP's)",
                        pt__fmt_double(a, lo), pt__fmt_double(b, hi), pt__fmt_double(c, b_lo), pt__fmt_double(d, b_hi));
    return PT_OK;
}

/* ---- engine starts and gear shifts: the DP's discrete state ---------------- */

/* The modes of pt_dp_set_modes(): the engine state (0 off, 1 on) when
 * starts are priced, times the gear when shifts are:
 * mode = (gear - 1) * engine_modes + engine_on. Every control leads to the
 * engine state and gear its operating point has (SOC-independent, from the
 * stage tables), so the modes are set per stage and control. */
static int32_t engine_modes(const pt_dpmodel *m) { return r_start_fuel(m) > 0.0 ? 2 : 1; }
static int32_t gear_modes(const pt_dpmodel *m)
{
    return m->shift_cost > 0.0 && m->gear_mode <= 0 ? pt__powertrain_gears(m->p) : 1;
}
static int32_t mode_index(const pt_dpmodel *m, int32_t engine_on, int32_t gear)
{
    const int32_t ne = engine_modes(m);
    return (gear_modes(m) > 1 ? gear - 1 : 0) * ne + (ne > 1 ? engine_on : 0);
}
static int32_t initial_gear(const pt_dpmodel *m) { return m->gear_mode > 0 ? m->gear_mode : 1; }

static pt_status set_modes(pt_dpmodel *m, pt_dp *dp)
{
    const int32_t ne = engine_modes(m), ng = gear_modes(m), nd = ne * ng;
    if (nd == 1) return pt_dp_set_modes(dp, 1, NULL, 0, NULL, 0);
    if (ng > 1 && is_planetary(m) && m->gear_mode != 0)
        return pt__error(PT_E_UNSUPPORTED, "PT_DPM_SHIFT_COST_G: on the planetary architecture shifts are priced with "
                                          "every gear a control (PT_DPM_GEAR = 0), not with preselected gears");
    const size_t cells = (size_t)m->N * (size_t)m->n_u, nt = (size_t)nd * (size_t)nd;
    int32_t *cm = malloc(cells * sizeof *cm);
    double *tc = malloc(nt * sizeof *tc);
    pt_status s = cm && tc ? PT_OK : pt__error(PT_E_NOMEM, "dpmodel: out of memory for the engine and gear modes");
    if (s == PT_OK) {
        for (size_t q = 0; q < cells; ++q) cm[q] = mode_index(m, m->eng[q], m->gear[q]);
        /* a start costs its fuel (off -> on), a change of gear the shift cost */
        const double sf = r_start_fuel(m);
        for (int32_t d = 0; d < nd; ++d)
            for (int32_t e = 0; e < nd; ++e) {
                bool start = ne > 1 && d % ne == 0 && e % ne == 1, shift = d / ne != e / ne;
                tc[(size_t)d * (size_t)nd + (size_t)e] = (start ? sf : 0.0) + (shift ? m->shift_cost : 0.0);
            }
        s = pt_dp_set_modes(dp, nd, cm, cells, tc, nt);
    }
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_MODE_INITIAL, mode_index(m, m->engine0, initial_gear(m)));
    free(cm);
    free(tc);
    return s;
}

/* Starts and shifts of the trajectory in r_ctl (from the engine state
 * PT_DPM_ENGINE_INITIAL and the initial gear); each start's fuel goes to
 * the step it happens in. */
static void count_modes(pt_dpmodel *m)
{
    const double sf = r_start_fuel(m);
    int32_t on = m->engine0, gear = initial_gear(m), starts = 0, shifts = 0;
    for (int32_t k = 0; k < m->N; ++k) {
        size_t q = (size_t)k * (size_t)m->n_u + (size_t)m->run.ctl[k];
        if (m->eng[q] && !on) {
            ++starts;
            m->run.fuel[k] += sf;
        }
        shifts += m->gear[q] != gear;
        on = m->eng[q];
        gear = m->gear[q];
    }
    m->run.fig[PT_DPM_ENGINE_STARTS] = starts;
    m->run.fig[PT_DPM_GEAR_SHIFTS] = shifts;
    m->run.fig[PT_DPM_START_FUEL_USED_G] = sf;
    m->run.fig[PT_DPM_FUEL_G] += starts * sf;
    m->run.fig[PT_DPM_FUEL_KG] = m->run.fig[PT_DPM_FUEL_G] * 1e-3;
    m->run.fig[PT_DPM_MODES] = engine_modes(m) * gear_modes(m);
}

/* ---- DP -------------------------------------------------------------------- */

static pt_status setup_dp(pt_dpmodel *m)
{
    pt_dp_free(m->dp);
    m->dp = NULL;
    pt_dp *dp = NULL;
    pt_status s = pt_dp_new(&dp, m->N, m->n_u, 3);
    if (s != PT_OK) return s;
    m->dp = dp;
    double *ctl = malloc(3 * (size_t)m->n_u * sizeof(double));
    if (!ctl) return pt__error(PT_E_NOMEM, "dpmodel: out of memory");
    size_t needed;
    s = dpm_precompute_(ctl, 3 * (size_t)m->n_u, &needed, m);
    if (s == PT_OK) s = pt_dp_set_controls(dp, ctl, 3 * (size_t)m->n_u);
    free(ctl);
    double x0 = r_soc0(m);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_STATE_POINTS, m->n_x);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_STATE_MIN, r_soc_min(m));
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_STATE_MAX, r_soc_max(m));
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_STATE_INITIAL, x0);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_FINAL_MIN, r_final_min(m));
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_FINAL_MAX, r_final_max(m));
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_FINAL_TOLERANCE, r_final_tol(m));
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_INFEASIBLE_HANDLING, m->handling);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_GRID, m->grid);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_THREADS, m->threads);
    if (s == PT_OK) s = pt_dp_set_param(dp, PT_DP_MODEL_THREAD_SAFE, 1);
    if (s == PT_OK) { /* the solver gets what the tables, node constants and results leave */
        double own = (double)(sizeof *m + m->table_bytes + run_bytes(m) +
                              (size_t)m->n_x * (sizeof(node_c) + sizeof(double)));
        double rest = m->mem_limit > 0 ? floor(m->mem_limit - own) : 0.0;
        s = pt_dp_set_param(dp, PT_DP_MEMORY_LIMIT, m->mem_limit > 0 ? (rest >= 1.0 ? rest : 1.0) : 0.0);
    }
    if (s == PT_OK && m->progress) s = pt_dp_set_progress(dp, m->progress, m->progress_ud);
    if (s == PT_OK) s = set_modes(m, dp);
    if (s != PT_OK) return s;
    if (m->route == 0) {
        pt_dp_fast_model fm = {fast_active, fast_eval, fast_next_nodes, fast_costs, m, true};
        pt__dp_set_fast_model_(dp, &fm);
    } else {
        s = pt_dp_set_model(dp, pt_dpmodel_callback, m);
        if (s != PT_OK) return s;
    }
    /* per-node battery constants of the grid */
    free(m->nodes);
    free(m->node_v);
    m->nodes_n = 0; /* until both are allocated */
    const size_t nx = (size_t)m->n_x;
    m->nodes = malloc(nx * sizeof *m->nodes);
    m->node_v = malloc(NV_COUNT * nx * sizeof *m->node_v);
    if (!m->nodes || !m->node_v) return pt__error(PT_E_NOMEM, "dpmodel: out of memory");
    m->nodes_n = m->n_x;
    m->lo = r_soc_min(m);
    m->inv_dx = (m->n_x - 1) / (r_soc_max(m) - m->lo);
    for (int32_t i = 0; i < m->n_x; ++i) {
        const node_c *n = &m->nodes[i];
        double *v = m->node_v + i;
        v[NV_X * nx] = pt__dp_node_(dp, i);
        node_at(m->b, v[NV_X * nx], &m->nodes[i]);
        v[NV_VOC * nx] = n->voc;
        v[NV_VOC2 * nx] = n->voc2;
        v[NV_PMAX * nx] = n->pmax;
        v[NV_PMIN * nx] = n->pmin;
        v[NV_R4 * nx] = n->r4c;
        v[NV_R4D * nx] = n->r4d;
        v[NV_H2 * nx] = n->h2c;
        v[NV_H2D * nx] = n->h2d;
    }
    return PT_OK;
}

static pt_status dpm_solve_(pt_dpmodel *m)
{
    m->inf_known = false;
    bool fresh = !m->tables_ok;
    pt_status s = check_soc(m);
    if (s == PT_OK) s = build_tables(m);
    if (s == PT_OK) s = setup_dp(m);
    if (s != PT_OK) return s;
    double pre = fresh ? m->precompute_s : 0.0;
    double t0 = now_s();
    s = pt_dp_solve(m->dp);
    double t1 = now_s();
    if (s == PT_E_INFEASIBLE) {
        char msg[512];
        snprintf(msg, sizeof msg, "%s", pt_last_error());
        int32_t stage = 0, reason = 0;
        pt_dp_infeasibility(&stage, &reason, m->dp);
        m->inf_known = true;
        m->inf_stage = stage;
        m->inf_reason = reason;
        return pt__error(PT_E_INFEASIBLE, "dpmodel: %s; stage %d (t = %.6g s), reason %d (%s)", msg, stage,
                        m->c->t0_s + stage * m->dt, reason,
                        reason ? reason_name(reason) : "no model limit there: the final window is out of reach");
    }
    if (s != PT_OK) return s;
    s = alloc_run(m);
    if (s != PT_OK) return s;
    size_t needed;
    s = pt_dp_trajectory(m->run.soc, m->run.ctl, NULL, (size_t)m->N + 1, &needed, m->dp);
    if (s != PT_OK) return s;
    fill_series(m);
    m->run.fig[PT_DPM_PRECOMPUTE_TIME_S] = pre;
    double back = 0.0;
    pt_dp_optimal_cost(NULL, &back, m->dp);
    size_t dp_bytes = 0;
    pt_dp_memory_bytes(&dp_bytes, m->dp);
    m->run.fig[PT_DPM_SOLVE_TIME_S] = t1 - t0;
    m->run.fig[PT_DPM_BACKWARD_COST] = back;
    m->run.fig[PT_DPM_EQUIVALENCE_FACTOR] = (double)NAN;
    m->run.fig[PT_DPM_ECMS_ITERATIONS] = 0;
    m->run.fig[PT_DPM_THREADS_USED] = pt__dp_workers_(m->dp);
    m->run.fig[PT_DPM_MEMORY_BYTES] = (double)(sizeof *m + m->table_bytes + dp_bytes + run_bytes(m) +
                                           (size_t)m->n_x * (sizeof(node_c) + NV_COUNT * sizeof(double)));
    m->run.ok = true;
    return PT_OK;
}

pt_status pt_dpmodel_solve(pt_dpmodel *m)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_solve: model is NULL");
    if (!pt__busy_take(&m->busy)) return pt__busy_error("pt_dpmodel_solve");
    dpm_run prev = begin_run(m);
    return pt__busy_give(&m->busy, end_run(m, &prev, dpm_solve_(m)));
}

/* ---- ECMS ------------------------------------------------------------------ */

/* One ECMS run with equivalence factor s from SOC_0: at each step the
 * control of least fuel + s P_b dt / LHV among those feasible at the SOC
 * (battery limits, next SOC within the bounds; ties: the lower index).
 * Writes the SOC and control index trajectories when soc/ctl are given.
 * Returns false with *bad_stage, *bad_reason where no control is feasible. */
static bool ecms_run(const pt_dpmodel *m, double s, double *soc_final, double *soc, int32_t *ctl,
                     int32_t *bad_stage, int32_t *bad_reason)
{
    const double lo = r_soc_min(m), hi = r_soc_max(m);
    const double x0 = r_soc0(m), target = 0.5 * (r_final_min(m) + r_final_max(m));
    double x = x0;
    for (int32_t k = 0; k < m->N; ++k) {
        if (soc) soc[k] = x;
        /* adaptive ECMS (optional): s_k = s + kp (target - SOC_k) */
        double sk = s + m->ecms_kp * (target - x);
        const double w = (sk > 0.0 ? sk : 0.0) * m->dt / m->lhv;
        const size_t base = (size_t)k * (size_t)m->n_u;
        const int32_t na = m->n_act[k];
        node_c n;
        node_at(m->b, x, &n);
        double best = HUGE_VAL, xb = x;
        int32_t ab = -1;
        for (int32_t a = 0; a < na; ++a) {
            double xn;
            if (battery_step(m, &n, x, m->apb[base + a], &xn)) continue;
            if (xn < lo || xn > hi) continue;
            double h = m->afuel[base + a] + w * m->apb[base + a];
            if (h < best) {
                best = h;
                ab = a;
                xb = xn;
            }
        }
        if (ab < 0) {
            *bad_stage = k;
            *bad_reason = na == 0 ? table_reason(m, k) : PT_OP_BATTERY_LIMIT;
            *soc_final = x;
            return false;
        }
        if (ctl) ctl[k] = m->act[base + ab];
        x = xb;
    }
    if (soc) soc[m->N] = x;
    *soc_final = x;
    return true;
}

static pt_status dpm_ecms_(double *out_s, pt_dpmodel *m, double s_fixed)
{
    char a[32], b[32], c[32], d[32], t[32];
    if (!isnan(s_fixed) && !(isfinite(s_fixed) && s_fixed >= 0))
        return pt__error(PT_E_RANGE, "pt_dpmodel_ecms: s: expected a finite number >= 0 or NaN (search), got %s",
                        pt__fmt_double(a, s_fixed));
    m->inf_known = false;
    bool fresh = !m->tables_ok;
    pt_status st = check_soc(m);
    if (st == PT_OK) st = build_tables(m);
    if (st != PT_OK) return st;
    double pre = fresh ? m->precompute_s : 0.0;
    double x0 = r_soc0(m);
    double f_lo = r_final_min(m), f_hi = r_final_max(m);
    double target = 0.5 * (f_lo + f_hi), tol = m->ecms_tol;
    double t0 = now_s();
    int32_t runs = 0, bad_stage = 0, bad_reason = 0;
    double s = s_fixed, xf = 0.0;
    if (isnan(s_fixed)) {
        /* bisection on s: the final SOC rises with s (the battery gets dearer);
         * a run that fails low (at soc_min) counts as too low, at soc_max as too high */
        double sl = 0.0, sh = m->ecms_smax, best_s = 0.0, best_e = HUGE_VAL, best_x = x0;
        double x_lo = (double)NAN, x_hi = (double)NAN; /* the final SOC at sl and sh */
        bool found = false;
        for (int it = 0; it < ECMS_MAX_RUNS && !found; ++it) {
            double sm = it == 0 ? sl : (it == 1 ? sh : 0.5 * (sl + sh));
            bool ok = ecms_run(m, sm, &xf, NULL, NULL, &bad_stage, &bad_reason);
            ++runs;
            if (m->progress && m->progress(it + 1, ECMS_MAX_RUNS, m->progress_ud) != 0)
                return pt__error(PT_E_CANCELLED, "ecms: cancelled by the progress callback after %d runs", runs);
            double e = ok ? xf - target : (xf - r_soc_min(m) < r_soc_max(m) - xf ? -HUGE_VAL : HUGE_VAL);
            if (ok && fabs(e) < best_e) {
                best_e = fabs(e);
                best_s = sm;
                best_x = xf;
            }
            if (ok && fabs(e) <= tol) {
                found = true;
                s = sm;
                break;
            }
            if (it == 0) x_lo = ok ? xf : (double)NAN;
            if (it == 1) x_hi = ok ? xf : (double)NAN;
            if (it == 0 && e > 0) break; /* even a free battery ends high */
            if (it == 1 && e < 0) break; /* even the dearest ends low */
            if (it >= 2) {
                if (e < 0) {
                    sl = sm;
                    x_lo = ok ? xf : (double)NAN;
                } else {
                    sh = sm;
                    x_hi = ok ? xf : (double)NAN;
                }
                if (sh - sl <= 1e-12 * m->ecms_smax) break;
            }
        }
        if (!found) {
            m->inf_known = true;
            m->inf_stage = m->N - 1;
            m->inf_reason = 0;
            if (sh - sl <= 1e-12 * m->ecms_smax) /* converged on a jump of SOC_N(s) */
                return pt__error(PT_E_INFEASIBLE,
                                "ecms: no constant equivalence factor sustains the charge: the final SOC jumps from %s "
                                "to %s at s = %s, target %s +- %s (many decisions flip at once); widen "
                                "PT_DPM_ECMS_TOLERANCE or %s SOC feedback (PT_DPM_ECMS_FEEDBACK)",
                                isnan(x_lo) ? "infeasible" : pt__fmt_double(a, x_lo),
                                isnan(x_hi) ? "infeasible" : pt__fmt_double(b, x_hi), pt__fmt_double(c, sl),
                                pt__fmt_double(d, target), pt__fmt_double(t, tol), m->ecms_kp > 0.0 ? "raise the" : "use");
            return pt__error(PT_E_INFEASIBLE,
                            "ecms: no equivalence factor in [0, %s] sustains the charge: the closest final SOC is %s "
                            "(s = %s), target %s +- %s",
                            pt__fmt_double(a, m->ecms_smax), best_e < HUGE_VAL ? pt__fmt_double(b, best_x) : "none",
                            pt__fmt_double(c, best_s), pt__fmt_double(d, target), pt__fmt_double(t, tol));
        }
    }
    st = alloc_run(m);
    if (st != PT_OK) return st;
    bool ok = ecms_run(m, s, &xf, m->run.soc, m->run.ctl, &bad_stage, &bad_reason);
    ++runs;
    double t1 = now_s();
    if (!ok) {
        m->inf_known = true;
        m->inf_stage = bad_stage;
        m->inf_reason = bad_reason;
        return pt__error(PT_E_INFEASIBLE, "ecms: no feasible control at stage %d (t = %.6g s, SOC %s) with s = %s: "
                                         "reason %d (%s)",
                        bad_stage, m->c->t0_s + bad_stage * m->dt, pt__fmt_double(a, xf), pt__fmt_double(b, s),
                        bad_reason, reason_name(bad_reason));
    }
    fill_series(m);
    m->run.fig[PT_DPM_PRECOMPUTE_TIME_S] = pre;
    m->run.fig[PT_DPM_SOLVE_TIME_S] = t1 - t0;
    m->run.fig[PT_DPM_BACKWARD_COST] = (double)NAN;
    m->run.fig[PT_DPM_EQUIVALENCE_FACTOR] = s;
    m->run.fig[PT_DPM_ECMS_ITERATIONS] = runs;
    m->run.fig[PT_DPM_THREADS_USED] = 1;
    m->run.fig[PT_DPM_MEMORY_BYTES] = (double)(sizeof *m + m->table_bytes + run_bytes(m));
    m->run.ok = true;
    if (out_s) *out_s = s;
    return PT_OK;
}

pt_status pt_dpmodel_ecms(double *out_s, pt_dpmodel *m, double s_fixed)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_ecms: model is NULL");
    if (!pt__busy_take(&m->busy)) return pt__busy_error("pt_dpmodel_ecms");
    dpm_run prev = begin_run(m);
    return pt__busy_give(&m->busy, end_run(m, &prev, dpm_ecms_(out_s, m, s_fixed)));
}

/* ---- queries --------------------------------------------------------------- */

pt_status pt_dpmodel_figure(double *out, const pt_dpmodel *m, pt_dpmodel_figure_id which)
{
    if (!out || !m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_figure: NULL argument");
    if ((int)which < 0 || which >= PT_DPM_FIGURE_COUNT)
        return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_figure: unknown figure %d", (int)which);
    if (pt__busy_held(&m->busy)) return pt__busy_error("pt_dpmodel_figure");
    if (!m->run.ok) return pt__error(PT_E_STATE, "pt_dpmodel_figure: no successful run yet");
    *out = m->run.fig[which];
    return PT_OK;
}

pt_status pt_dpmodel_series(double *buf, size_t cap, size_t *needed, const pt_dpmodel *m, int32_t which)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_series: model is NULL");
    bool op = which >= PT_DPM_SERIES_OP && which < PT_DPM_SERIES_OP + PT_OP_CHANNEL_COUNT;
    if (!op && (which < 0 || which > PT_DPM_SERIES_CONTROL_INDEX))
        return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_series: unknown series %d", which);
    if (pt__busy_held(&m->busy)) return pt__busy_error("pt_dpmodel_series");
    if (!m->run.ok) return pt__error(PT_E_STATE, "pt_dpmodel_series: no successful run yet");
    size_t N = (size_t)m->N, n = which == PT_DPM_SERIES_SOC ? N + 1 : N;
    if (needed) *needed = n;
    if (!buf || cap < n)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_dpmodel_series: %zu values needed, capacity %zu", n, cap);
    for (size_t k = 0; k < n; ++k) {
        double v = 0.0;
        if (op) v = m->run.op[k * PT_OP_CHANNEL_COUNT + (size_t)(which - PT_DPM_SERIES_OP)];
        else switch (which) {
            case PT_DPM_SERIES_SOC: v = m->run.soc[k]; break;
            case PT_DPM_SERIES_SPLIT: v = m->run.split[k]; break;
            case PT_DPM_SERIES_GEAR: v = m->run.gear[k]; break;
            case PT_DPM_SERIES_FUEL_G: v = m->run.fuel[k]; break;
            case PT_DPM_SERIES_BATTERY_CURRENT: v = m->run.cur[k]; break;
            default: v = m->run.ctl[k]; break;
            }
        buf[k] = v;
    }
    return PT_OK;
}

pt_status pt_dpmodel_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dpmodel *m)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt_dpmodel_infeasibility: model is NULL");
    if (!m->inf_known)
        return pt__error(PT_E_STATE, "pt_dpmodel_infeasibility: the last run did not fail as infeasible");
    if (out_stage) *out_stage = m->inf_stage;
    if (out_reason) *out_reason = m->inf_reason;
    return PT_OK;
}

/* The model route (analysis/dpmodel_route.h): a test switch, not API. */
pt_status pt__dpmodel_set_route(pt_dpmodel *m, int32_t route)
{
    if (!m) return pt__error(PT_E_INVALID_ARG, "pt__dpmodel_set_route: model is NULL");
    if (route != PT_DPM_ROUTE_BUILTIN && route != PT_DPM_ROUTE_CALLBACK)
        return pt__error(PT_E_RANGE, "pt__dpmodel_set_route: expected 0 (built-in) or 1 (callback), got %d", (int)route);
    m->route = route;
    return PT_OK;
}
