/* Least-squares fit of the Willans parameters (paper 002 eq. 8, "fitting
 * real engine data", Fig. 3) to a map engine. Eq. 8 is linear in the seven
 * parameters once p_ma and p_me are known at each map point:
 *   p_me = e00 p_ma + e01 c_m p_ma + e02 c_m^2 p_ma - e10 p_ma^2
 *          - e11 c_m p_ma^2 - p_mloss0 - p_mloss2 c_m^2,
 * with p_me, p_ma from eq. 6 and c_m from eq. 7. Solved by Householder QR of
 * the column-scaled design matrix (better conditioned than the normal
 * equations: the columns differ by 12 orders of magnitude in SI units). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/engine.h"
#include "core/error.h"
#include "core/units.h"

#define NP 7

/* Least squares min |A x - y| for A m x NP (row-major, overwritten) by
 * Householder QR; returns 0 if A is rank deficient. */
static int qr_solve(double *A, double *y, size_t m, double *x)
{
    double rmax = 0.0;
    for (size_t k = 0; k < NP; ++k) {
        double norm = 0.0;
        for (size_t i = k; i < m; ++i) norm += A[i * NP + k] * A[i * NP + k];
        norm = sqrt(norm);
        if (norm == 0.0) return 0;
        double alpha = A[k * NP + k] > 0.0 ? -norm : norm;
        /* v = a_k - alpha e_k, stored in place; beta = v'v / 2 */
        A[k * NP + k] -= alpha;
        double vtv = 0.0;
        for (size_t i = k; i < m; ++i) vtv += A[i * NP + k] * A[i * NP + k];
        for (size_t j = k + 1; j < NP; ++j) {
            double d = 0.0;
            for (size_t i = k; i < m; ++i) d += A[i * NP + k] * A[i * NP + j];
            d = 2.0 * d / vtv;
            for (size_t i = k; i < m; ++i) A[i * NP + j] -= d * A[i * NP + k];
        }
        double d = 0.0;
        for (size_t i = k; i < m; ++i) d += A[i * NP + k] * y[i];
        d = 2.0 * d / vtv;
        for (size_t i = k; i < m; ++i) y[i] -= d * A[i * NP + k];
        A[k * NP + k] = alpha; /* R's diagonal */
        if (fabs(alpha) > rmax) rmax = fabs(alpha);
    }
    for (size_t k = 0; k < NP; ++k)
        if (!(fabs(A[k * NP + k]) > 1e-12 * rmax)) return 0;
    for (size_t k = NP; k-- > 0;) {
        double s = y[k];
        for (size_t j = k + 1; j < NP; ++j) s -= A[k * NP + j] * x[j];
        x[k] = s / A[k * NP + k];
    }
    return 1;
}

static char *name_with_suffix(const char *name)
{
    static const char suffix[] = " (Willans fit)";
    size_t n = strlen(name);
    char *s = malloc(n + sizeof suffix);
    if (s) {
        memcpy(s, name, n);
        memcpy(s + n, suffix, sizeof suffix);
    }
    return s;
}

/* A Willans engine on the map's speed axis, limits and fuel. */
static pt_engine *willans_from_map(const pt_engine *m, const double *p, double vd, double stroke, int32_t z)
{
    pt_engine *e = calloc(1, sizeof *e);
    if (!e) return NULL;
    *e = *m;
    e->model = PT_ENGINE_WILLANS;
    e->name = name_with_suffix(m->name);
    e->fuel_name = malloc(strlen(m->fuel_name) + 1);
    if (e->fuel_name) strcpy(e->fuel_name, m->fuel_name);
    e->w.v = malloc(m->w.n * sizeof(double));
    e->tmax = malloc(m->w.n * sizeof(double));
    e->t = (pt_axis){0};
    e->drag = e->fuel = e->bsfc = NULL;
    e->wlut = e->tlut = (pt_engine_lut){0};
    e->wseg = NULL;
    e->cell = NULL;
    if (!e->name || !e->fuel_name || !e->w.v || !e->tmax) {
        pt__engine_destroy(e);
        return NULL;
    }
    memcpy(e->w.v, m->w.v, m->w.n * sizeof(double));
    memcpy(e->tmax, m->tmax, m->w.n * sizeof(double));
    pt_engine_willans *w = &e->wl;
    w->e00 = p[0], w->e01 = p[1], w->e02 = p[2], w->e10 = p[3], w->e11 = p[4], w->pml0 = p[5], w->pml2 = p[6];
    w->stroke_m = stroke;
    w->cylinders = z;
    w->k_cm = stroke / PT_PI;
    w->k_p = 4.0 * PT_PI / vd;
    e->displacement_m3 = vd;
    return e;
}

pt_status pt_engine_fit_willans(pt_engine **out, double *out_rms, double *out_rel, const pt_engine *m, double vd,
                                double stroke, int32_t z)
{
    static const char fn[] = "pt_engine_fit_willans";
    char b1[32];
    if (out_rms) *out_rms = 0.0;
    if (out_rel) *out_rel = 0.0;
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", fn);
    *out = NULL;
    if (!m) return pt__error(PT_E_INVALID_ARG, "%s: map is NULL", fn);
    if (m->model != PT_ENGINE_MAP) return pt__error(PT_E_UNSUPPORTED, "%s: engine \"%s\" is not a map engine", fn, m->name);
    if (!(vd > 0.0)) vd = m->displacement_m3;
    if (!(vd > 0.0) || !isfinite(vd))
        return pt__error(PT_E_RANGE, "%s: the map gives no displacement; pass displacement_m3 > 0", fn);
    if (!(stroke > 0.0) || !isfinite(stroke))
        return pt__error(PT_E_RANGE, "%s: stroke_m %s: expected a finite number > 0", fn, pt__fmt_double(b1, stroke));
    if (z < 1 || z > 32) return pt__error(PT_E_RANGE, "%s: cylinders %d: expected an integer in [1, 32]", fn, (int)z);

    size_t nw = m->w.n, nt = m->t.n, np = 0;
    double *A = malloc(nw * nt * (NP + 4) * sizeof(double));
    if (!A) return pt__error(PT_E_NOMEM, "%s: out of memory", fn);
    double *y = A + nw * nt * NP, *pw = y + nw * nt, *pt = pw + nw * nt, *fuel = pt + nw * nt;
    double kc = stroke / PT_PI, kp = 4.0 * PT_PI / vd;
    /* feasible points: speed within [w0, max speed], 0 <= T <= full load */
    for (size_t i = 0; i < nw; ++i) {
        double w = m->w.v[i];
        if (w > m->max_w) continue;
        for (size_t j = 0; j < nt; ++j) {
            double T = m->t.v[j];
            if (T > m->tmax[i] * (1.0 + PT_ENGINE_TMAX_RTOL)) continue;
            double cm = kc * w, pme = kp * T;                        /* eq. 6, 7 */
            double pma = kp * m->lhv_j_g * m->fuel[i * nt + j] / w; /* eq. 6 */
            double *r = A + np * NP;
            r[0] = pma, r[1] = cm * pma, r[2] = cm * cm * pma;
            r[3] = -pma * pma, r[4] = -cm * pma * pma, r[5] = -1.0, r[6] = -cm * cm;
            y[np] = pme;
            pw[np] = w;
            pt[np] = T;
            fuel[np] = m->fuel[i * nt + j];
            ++np;
        }
    }
    if (np < NP) {
        free(A);
        return pt__error(PT_E_INFEASIBLE, "%s: only %zu feasible map points, 7 parameters", fn, np);
    }
    double scale[NP], x[NP];
    for (size_t k = 0; k < NP; ++k) {
        double s2 = 0.0;
        for (size_t i = 0; i < np; ++i) s2 += A[i * NP + k] * A[i * NP + k];
        scale[k] = sqrt(s2 / (double)np);
        if (!(scale[k] > 0.0)) scale[k] = 1.0;
        for (size_t i = 0; i < np; ++i) A[i * NP + k] /= scale[k];
    }
    int ok = qr_solve(A, y, np, x);
    for (size_t k = 0; k < NP; ++k) x[k] /= scale[k];
    if (!ok) {
        free(A);
        return pt__error(PT_E_INFEASIBLE, "%s: the fit is singular (the map's points do not determine 7 parameters)", fn);
    }
    pt_engine *e = willans_from_map(m, x, vd, stroke, z);
    if (!e) {
        free(A);
        return pt__error(PT_E_NOMEM, "%s: out of memory", fn);
    }
    /* keep the full-load curve within the fitted model's maximum torque */
    for (size_t i = 0; i < nw; ++i) {
        double cm = e->wl.k_cm * e->w.v[i];
        double e0 = x[0] + cm * (x[1] + cm * x[2]), e1 = x[3] + x[4] * cm;
        if (e1 > 0.0) {
            double tw = (e0 * e0 / (4.0 * e1) - pt__willans_pmloss(&e->wl, cm)) / e->wl.k_p * (1.0 - 1e-9);
            if (e->tmax[i] > tw && tw > 0.0) e->tmax[i] = tw;
        }
    }
    pt_status s = pt__engine_prepare(e);
    if (s == PT_OK) s = pt__engine_check_willans(e, "");
    if (s != PT_OK) {
        free(A);
        pt__engine_destroy(e);
        return pt__error_prefix(PT_E_INFEASIBLE, "pt_engine_fit_willans: the fitted model is not physical");
    }
    double se = 0.0, sf = 0.0;
    for (size_t i = 0; i < np; ++i) {
        double d = pt__engine_fuel_raw(e, pw[i], pt[i]) - fuel[i];
        se += d * d;
        sf += fuel[i] * fuel[i];
    }
    free(A);
    s = pt__engine_finish(e);
    if (s != PT_OK) {
        pt__engine_destroy(e);
        return s;
    }
    if (out_rms) *out_rms = sqrt(se / (double)np);
    if (out_rel) *out_rel = sf > 0.0 ? sqrt(se / sf) : 0.0;
    *out = e;
    return PT_OK;
}
