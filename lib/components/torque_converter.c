/* Torque converter with lock-up clutch (torque_converter.h): eq. TC1-TC3,
 * the generic characteristic and the pump point of a turbine point. */
#include "components/torque_converter.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "core/error.h"
#include "core/units.h"

/* The generic characteristic (a three-element converter of a passenger-car
 * automatic), with the features the textbooks give for it (Gillespie,
 * Fundamentals of Vehicle Dynamics, fig. 2.x "torque converter performance";
 * Naunheimer et al., Automotive Transmissions, sec. 7.4): torque ratio 2.0
 * at stall falling about linearly to 1 at the coupling point SR = 0.85, 1
 * above it (freewheeling stator); efficiency TR SR peaking at 0.85 at the
 * coupling point; capacity factor nearly constant to SR = 0.4 and rising
 * steeply towards the coupling point, unbounded at SR = 1. The nodes are
 * this library's reading of those shapes, not the data of one converter; K
 * is relative to the stall value K(0), which the user (or the spec-sheet
 * builder, from the engine) gives. */
static const double gen_sr[] = {0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95};
static const double gen_k[] = {1.0, 1.0, 1.02, 1.08, 1.15, 1.30, 1.45, 1.75, 2.5};
#define GEN_N (sizeof gen_sr / sizeof gen_sr[0])
static double gen_tr(double sr) { return sr < 0.85 ? 2.0 - sr / 0.85 : 1.0; }

/* Segment of sr with sr[i] <= s (s >= 0, below the last node). */
static size_t segment(const double *v, size_t n, double s)
{
    size_t lo = 0, hi = n - 1;
    while (hi - lo > 1) {
        size_t mid = (lo + hi) / 2;
        if (s >= v[mid]) lo = mid;
        else hi = mid;
    }
    return lo;
}

void pt__tc_curves(const pt_tconv *tc, double s, double *k, double *tr)
{
    size_t n = tc->n;
    double sl = tc->sr[n - 1];
    if (s >= sl) { /* tail: 1/K^2 linear to 0 at SR = 1, TR held */
        double c = (1.0 - s) / ((1.0 - sl) * tc->k[n - 1] * tc->k[n - 1]);
        *k = c > 0.0 ? 1.0 / sqrt(c) : HUGE_VAL;
        *tr = tc->tr[n - 1];
        return;
    }
    size_t i = segment(tc->sr, n, s);
    double f = (s - tc->sr[i]) / (tc->sr[i + 1] - tc->sr[i]);
    *k = tc->k[i] + f * (tc->k[i + 1] - tc->k[i]);
    *tr = tc->tr[i] + f * (tc->tr[i + 1] - tc->tr[i]);
}

double pt__tc_pump_point(const pt_tconv *tc, double w_t, double T_t, double *w_p, double *T_p)
{
    size_t n = tc->n;
    if (!(T_t > 0.0)) { /* no load: SR = 1 */
        *w_p = w_t;
        *T_p = 0.0;
        return 1.0;
    }
    double q = w_t / sqrt(T_t), s;
    if (q >= tc->g[n - 1]) {
        /* tail: g^2 = s^2 (1 - s_l) / (C_l TR_l (1 - s)) = q^2, i.e.
         * A s^2 + B s - B = 0; its positive root in the stable form
         * 2 B / (B + sqrt(B^2 + 4 A B)) = 2 / (1 + sqrt(1 + 4 A / B)),
         * which also holds for B overflowing (q -> inf: s = 1) */
        double A = 1.0 - tc->sr[n - 1], B = q * q * tc->tr[n - 1] / (tc->k[n - 1] * tc->k[n - 1]);
        s = 2.0 / (1.0 + sqrt(1.0 + 4.0 * A / B));
    } else {
        /* f(s) = s^2 K(s)^2 - q^2 TR(s): strictly increasing, f(a) <= 0 < f(b) */
        size_t i = segment(tc->g, n, q);
        double a = tc->sr[i], b = tc->sr[i + 1], h = b - a;
        double k1 = (tc->k[i + 1] - tc->k[i]) / h, t1 = (tc->tr[i + 1] - tc->tr[i]) / h, q2 = q * q;
        double lo = a, hi = b;
        s = a + h * (q - tc->g[i]) / (tc->g[i + 1] - tc->g[i]);
        for (int it = 0; it < 64; ++it) {
            double K = tc->k[i] + k1 * (s - a), TR = tc->tr[i] + t1 * (s - a);
            double f = s * s * K * K - q2 * TR;
            if (f == 0.0) break;
            if (f < 0.0) lo = s;
            else hi = s;
            double df = 2.0 * s * K * K + 2.0 * s * s * K * k1 - q2 * t1;
            double sn = s - f / df;
            if (!(sn > lo && sn < hi)) sn = 0.5 * (lo + hi);
            bool done = fabs(sn - s) <= 1e-15 * b || hi - lo <= 1e-15 * b;
            s = sn;
            if (done) break;
        }
    }
    double K, TR;
    pt__tc_curves(tc, s, &K, &TR);
    *T_p = T_t / TR; /* eq. TC2 */
    /* eq. TC1 at the solution; w_t / SR is the same speed without the
     * cancellation in K = 1 / sqrt(C) as SR -> 1 (and never below w_t) */
    *w_p = s > 0.0 ? w_t / s : K * sqrt(*T_p);
    return s;
}

void pt__tc_torques(const pt_tconv *tc, double w_p, double w_t, double *T_p, double *T_t)
{
    double s = w_p > 0.0 ? w_t / w_p : 1.0, K, TR;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    pt__tc_curves(tc, s, &K, &TR);
    double x = w_p / K; /* eq. TC1 */
    *T_p = x * x;
    *T_t = TR * *T_p;   /* eq. TC2 */
}

/* ---- JSON ------------------------------------------------------------------ */

static pt_status monotone(const double *v, size_t n, bool increasing, const char *opath, const char *key,
                          const char *why)
{
    char path[PT_JSON_PATH_MAX], ip[PT_JSON_PATH_MAX], a[32], b[32];
    for (size_t k = 1; k < n; ++k)
        if (increasing ? v[k] < v[k - 1] : v[k] > v[k - 1])
            return pt__error(PT_E_RANGE, "%s: expected a number %s %s (%s), got %s",
                            pt__json_path_index(ip, pt__json_path(path, opath, key), k), increasing ? ">=" : "<=",
                            pt__fmt_double(a, v[k - 1]), why, pt__fmt_double(b, v[k]));
    return PT_OK;
}

static pt_status read_tables(pt_tconv *tc, pt_jobj *m)
{
    char path[PT_JSON_PATH_MAX], ip[PT_JSON_PATH_MAX], a[32];
    double *sr = NULL, *tr = NULL, *k = NULL;
    size_t n = 0;
    pt_status s = pt__jaxis(m, "speed_ratio", PT_IN_CO(0.0, 1.0), &sr, &n);
    if (s == PT_OK && n > PT_TC_MAX_NODES)
        s = pt__error(PT_E_RANGE, "%s: expected at most %d speed ratios, got %zu",
                     pt__json_path(path, m->path, "speed_ratio"), PT_TC_MAX_NODES, n);
    if (s == PT_OK && sr[0] != 0.0)
        s = pt__error(PT_E_RANGE, "%s: expected 0 (the table starts at stall), got %s",
                     pt__json_path_index(ip, pt__json_path(path, m->path, "speed_ratio"), 0), pt__fmt_double(a, sr[0]));
    if (s == PT_OK) s = pt__jvec(m, "torque_ratio", n, "speed_ratio", PT_GT(0.0), &tr);
    if (s == PT_OK) s = pt__jvec(m, "capacity_factor_rad_s_per_sqrt_nm", n, "speed_ratio", PT_GT(0.0), &k);
    if (s == PT_OK) {
        tc->n = n;
        memcpy(tc->sr, sr, n * sizeof *sr);
        memcpy(tc->tr, tr, n * sizeof *tr);
        memcpy(tc->k, k, n * sizeof *k);
    }
    free(sr), free(tr), free(k);
    if (s != PT_OK) return s;
    s = monotone(tc->tr, n, false, m->path, "torque_ratio", "non-increasing over speed_ratio");
    if (s == PT_OK)
        s = monotone(tc->k, n, true, m->path, "capacity_factor_rad_s_per_sqrt_nm", "non-decreasing over speed_ratio");
    if (s == PT_OK && tc->tr[n - 1] > 1.0)
        s = pt__error(PT_E_RANGE, "%s: expected a number <= 1 (the last node lies in the coupling range: the "
                     "converter's efficiency TR SR stays <= 1 up to SR = 1), got %s",
                     pt__json_path_index(ip, pt__json_path(path, m->path, "torque_ratio"), n - 1),
                     pt__fmt_double(a, tc->tr[n - 1]));
    /* efficiency TR(s) s <= 1 (eq. TC3 non-negative): on a segment it is a
     * concave quadratic, largest at a node or at its vertex */
    for (size_t i = 0; s == PT_OK && i + 1 < n; ++i) {
        double h = tc->sr[i + 1] - tc->sr[i], t1 = (tc->tr[i + 1] - tc->tr[i]) / h;
        double c0 = tc->tr[i] - t1 * tc->sr[i]; /* TR = c0 + t1 s */
        double best = fmax(tc->tr[i] * tc->sr[i], tc->tr[i + 1] * tc->sr[i + 1]);
        if (t1 < 0.0) {
            double sv = -c0 / (2.0 * t1);
            if (sv > tc->sr[i] && sv < tc->sr[i + 1]) best = fmax(best, (c0 + t1 * sv) * sv);
        }
        if (best > 1.0)
            s = pt__error(PT_E_RANGE, "%s: the efficiency torque_ratio x speed_ratio reaches %s between speed "
                         "ratios %zu and %zu; expected <= 1 (a converter cannot deliver more power than it takes)",
                         pt__json_path(path, m->path, "torque_ratio"), pt__fmt_double(a, best), i, i + 1);
    }
    return s;
}

pt_status pt__tc_read(pt_tconv *tc, pt_jobj *o, int32_t gears, bool *present)
{
    char path[PT_JSON_PATH_MAX];
    pt_jobj m;
    memset(tc, 0, sizeof *tc);
    pt_status s = pt__jobj_child(&m, o, "torque_converter", false, present);
    if (s != PT_OK || !*present) return s;
    bool tables = pt__jobj_peek(&m, "speed_ratio") != NULL;
    bool stall = pt__jobj_peek(&m, "stall_capacity_factor_rad_s_per_sqrt_nm") != NULL;
    if (tables && stall)
        return pt__error(PT_E_SCHEMA, "%s: give the tables (speed_ratio, torque_ratio, "
                        "capacity_factor_rad_s_per_sqrt_nm) or stall_capacity_factor_rad_s_per_sqrt_nm (the generic "
                        "characteristic), not both", pt__json_path(path, m.path, "stall_capacity_factor_rad_s_per_sqrt_nm"));
    if (tables) {
        s = read_tables(tc, &m);
    } else {
        double k0;
        s = pt__jnum(&m, "stall_capacity_factor_rad_s_per_sqrt_nm", PT_IN_OC(0.0, 1e4), &k0);
        if (s == PT_E_SCHEMA && !stall)
            return pt__error(PT_E_SCHEMA, "%s: required key is missing (give stall_capacity_factor_rad_s_per_sqrt_nm "
                            "for the generic characteristic, or the tables speed_ratio, torque_ratio and "
                            "capacity_factor_rad_s_per_sqrt_nm)",
                            pt__json_path(path, m.path, "stall_capacity_factor_rad_s_per_sqrt_nm"));
        tc->generic = true;
        tc->n = GEN_N;
        for (size_t i = 0; i < GEN_N; ++i) {
            tc->sr[i] = gen_sr[i];
            tc->k[i] = k0 * gen_k[i];
            tc->tr[i] = gen_tr(gen_sr[i]);
        }
    }
    if (s == PT_OK) s = pt__jint_opt(&m, "lockup_min_gear", 1, gears + 1, 2, &tc->lock_min_gear);
    if (s == PT_OK) s = pt__jnum_opt(&m, "lockup_speed_rad_s", PT_IN(0.0, 1e4), 0.0, &tc->lock_speed);
    if (s == PT_OK) s = pt__jobj_finish(&m);
    if (s != PT_OK) return s;
    tc->k_stall = tc->k[0];
    for (size_t i = 0; i < tc->n; ++i) tc->g[i] = tc->sr[i] * tc->k[i] / sqrt(tc->tr[i]);
    return PT_OK;
}

bool pt__tc_write(cJSON *obj, const pt_tconv *tc)
{
    cJSON *m = cJSON_AddObjectToObject(obj, "torque_converter");
    bool ok = m != NULL;
    if (tc->generic) {
        ok = ok && pt__jw_num(m, "stall_capacity_factor_rad_s_per_sqrt_nm", tc->k_stall);
    } else {
        ok = ok && pt__jw_arr(m, "speed_ratio", tc->sr, tc->n);
        ok = ok && pt__jw_arr(m, "torque_ratio", tc->tr, tc->n);
        ok = ok && pt__jw_arr(m, "capacity_factor_rad_s_per_sqrt_nm", tc->k, tc->n);
    }
    ok = ok && pt__jw_int(m, "lockup_min_gear", tc->lock_min_gear);
    ok = ok && pt__jw_num(m, "lockup_speed_rad_s", tc->lock_speed);
    return ok;
}
