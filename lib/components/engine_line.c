/* Engine: rated power and the optimal operating line (for each brake power
 * the minimum-fuel, i.e. best-efficiency, speed and torque; paper 001
 * Fig. 10), computed once at construction. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/engine.h"
#include "core/error.h"


void pt__engine_rated(const pt_engine *e, double *out_p, double *out_w)
{
    /* P = T_max(w) w (eq. 3); on a segment T_max = a + s w, so P has its
     * vertex at w = -a / (2 s) when s < 0. Candidates: the range ends, the
     * nodes and the vertices inside the range. */
    double lo = e->min_run_w, hi = e->max_w;
    double best_p = -1.0, best_w = lo;
    const double *w = e->w.v, *t = e->tmax;
    for (size_t i = 0; i < e->w.n + 2; ++i) {
        double c;
        if (i == e->w.n) c = lo;
        else if (i == e->w.n + 1) c = hi;
        else c = w[i];
        if (c >= lo && c <= hi) {
            double p = pt__engine_tmax_at(e, c) * c;
            if (p > best_p) best_p = p, best_w = c;
        }
        if (i + 1 < e->w.n) {
            double s = (t[i + 1] - t[i]) / (w[i + 1] - w[i]);
            if (s < 0.0) {
                double a = t[i] - s * w[i], v = -a / (2.0 * s);
                if (v > w[i] && v < w[i + 1] && v >= lo && v <= hi) {
                    double p = pt__engine_tmax_at(e, v) * v;
                    if (p > best_p) best_p = p, best_w = v;
                }
            }
        }
    }
    *out_p = best_p;
    *out_w = best_w;
}

/* The optimal line, exactly (issue 16). For each brake power P the line
 * point minimises the fuel rate (equivalently the fuel per unit power) along
 * the hyperbola T = P / w, over the speeds [max(min running, first map
 * speed), max speed] where P / w is within the full-load curve (the
 * rounding of a computed crossing is absorbed by the envelope checks' 1e-9
 * band).
 *
 * Map engines: the speed range splits at the map's speed nodes, at the
 * speeds P / t_j where the hyperbola crosses a torque row, and where it
 * meets the full-load curve (P = w T_max(w), a quadratic on each speed
 * segment of the piecewise-linear curve). On each piece the point stays in
 * one cell of the bilinear map, where the fuel rate is
 *   f = z00 + c10 x + c01 y + c11 x y,  x = (w - w_i)/dw,  y = (T - t_j)/dt,
 * i.e. f(w) = a + b w + g / w on T = P / w, with its only stationary point
 * w* = sqrt(g / b) (a minimum when b, g > 0; f'' = 2 g / w^3). Below the
 * lowest torque row with the fuel cut-off the fuel is the row's value (linear
 * in w) times the share (T - T_d)/(t_0 - T_d) closing it to 0 at the drag
 * torque T_d (linear in w): a ratio of polynomials whose stationary points
 * are the real roots of a quartic. The minimum is at a piece end or a
 * stationary point, so comparing those candidates is exact: no grid, no
 * tolerance but rounding.
 *
 * Willans engines (paper 002 eq. 6-8) are smooth in speed: the candidates
 * are the ends of the feasible intervals and the zeros of d(fuel)/dw (from
 * the implicit derivative of eq. 8's root), bracketed by its sign on
 * WILLANS_SAMPLES intervals and refined to rounding by false position. Two
 * minima closer than one sample interval would be seen as one (the unit test
 * test_engine_line checks the built-in and generic engines against a dense
 * search). */

#define WILLANS_SAMPLES 16

/* Best candidate so far: the least fuel (the first found on ties). */
typedef struct line_best {
    double f, w;
} line_best;

static void consider(line_best *b, double w, double f)
{
    if (f < b->f) b->f = f, b->w = w;
}

/* Polynomial helpers: c[0] + c[1] x + ... (degree <= 4). */
static double poly_eval(const double *c, int deg, double x)
{
    double v = c[deg];
    for (int k = deg - 1; k >= 0; --k) v = v * x + c[k];
    return v;
}

/* Real roots of c in (a, b), ascending, into r (at most deg): between the
 * roots of the derivative the polynomial is monotone, so each such interval
 * holds at most one root, found by Newton steps kept inside the bracket
 * (bisection where a step leaves it) to rounding. */
static int poly_roots(const double *c, int deg, double a, double b, double *r)
{
    while (deg > 0 && c[deg] == 0.0) --deg;
    if (deg == 0) return 0;
    if (deg == 1) {
        double x = -c[0] / c[1];
        if (x > a && x < b) r[0] = x;
        return x > a && x < b;
    }
    double d[4] = {0}, cr[4];
    for (int k = 1; k <= deg; ++k) d[k - 1] = k * c[k];
    int nd = poly_roots(d, deg - 1, a, b, cr), n = 0;
    double lo = a, flo = poly_eval(c, deg, a);
    for (int k = 0; k <= nd; ++k) {
        double hi = k < nd ? cr[k] : b, fhi = poly_eval(c, deg, hi);
        if ((flo < 0.0 && fhi > 0.0) || (flo > 0.0 && fhi < 0.0)) {
            double x0 = lo, x1 = hi, x = 0.5 * (lo + hi);
            for (int it = 0; it < 100; ++it) {
                double fx = poly_eval(c, deg, x);
                if (fx == 0.0) break;
                if ((fx < 0.0) == (flo < 0.0)) x0 = x;
                else x1 = x;
                double dx = poly_eval(d, deg - 1, x), xn = dx != 0.0 ? x - fx / dx : x0;
                if (!(xn > x0 && xn < x1)) xn = 0.5 * (x0 + x1);
                if (xn == x || !(xn > x0 && xn < x1)) break;
                x = xn;
            }
            r[n++] = x;
        } else if (fhi == 0.0 && hi < b) {
            r[n++] = hi;
        }
        lo = hi, flo = fhi;
    }
    return n;
}

/* Speeds in [u0, u1] (one speed segment, T_max = ta + ts w) where
 * P <= w T_max(w): up to two intervals into iv, returns their count. The
 * line keeps within the full-load curve; the 1e-9 band of the envelope
 * checks only absorbs the rounding of the crossing. */
static int feasible_on_segment(double ta, double ts, double P, double u0, double u1, double iv[2][2])
{
    const double A = ts, B = ta;
    double r1 = -HUGE_VAL, r2 = HUGE_VAL; /* q(w) = A w^2 + B w - P >= 0 */
    if ((A * u0 + B) * u0 >= P && (A * u1 + B) * u1 >= P && (A <= 0.0 || 2.0 * A * u0 + B >= 0.0)) {
        iv[0][0] = u0, iv[0][1] = u1; /* feasible at both ends, concave or rising between */
        return 1;
    }
    int inside; /* 1: feasible between r1 and r2; 0: outside them */
    if (A == 0.0) {
        if (B > 0.0) r1 = P / B, r2 = HUGE_VAL, inside = 1;
        else if (P <= 0.0) inside = 1;
        else return 0;
    } else {
        double D = B * B + 4.0 * A * P;
        if (D < 0.0) {
            if (A < 0.0) return 0;
            r1 = r2 = 0.0, inside = 0; /* convex, no root: all feasible */
        } else {
            double q = -0.5 * (B + copysign(sqrt(D), B));
            double x1 = q / A, x2 = q != 0.0 ? -P / q : 0.0;
            r1 = x1 < x2 ? x1 : x2, r2 = x1 < x2 ? x2 : x1;
            inside = A < 0.0;
        }
    }
    int n = 0;
    if (inside) {
        double a = u0 > r1 ? u0 : r1, b = u1 < r2 ? u1 : r2;
        if (a <= b) iv[n][0] = a, iv[n][1] = b, ++n;
    } else {
        if (u0 <= r1) iv[n][0] = u0, iv[n][1] = u1 < r1 ? u1 : r1, ++n;
        if (u1 >= r2) iv[n][0] = u0 > r2 ? u0 : r2, iv[n][1] = u1, ++n;
        if (n == 2 && iv[0][1] >= iv[1][0]) iv[0][1] = iv[1][1], n = 1;
    }
    return n;
}

/* The fuel along T = P / w on speed segment i, in torque cell j (j = -1:
 * below the lowest row): f(w) = a + bw w + g / w in a cell; below the row
 * with the cut-off, the row's fuel p0 + p1 w times the share
 * (P / w - q0 - q1 w) / (t_0 - q0 - q1 w) (see pt_engine_map_fuel_at). */
typedef struct map_piece_fn {
    int cut;                /* 1: below the lowest row */
    double a, bw, g;        /* in a cell */
    double p0, p1, q0, q1;  /* below the lowest row */
    double t0, P;
    int cutoff;             /* below the row: 1 with the fuel cut-off, 0 the row held */
} map_piece_fn;

static double piece_fuel(const map_piece_fn *m, double w)
{
    if (!m->cut) {
        double f = m->a + m->bw * w + m->g / w;
        return f > 0.0 ? f : 0.0;
    }
    double v = m->p0 + m->p1 * w;
    v = v > 0.0 ? v : 0.0;
    if (!m->cutoff) return v;
    double T = m->P / w, dr = m->q0 + m->q1 * w, span = m->t0 - dr;
    double share = span > 0.0 ? (T - dr) / span : (T > dr ? 1.0 : 0.0);
    return v * (share > 0.0 ? share : 0.0);
}

/* The least corner of cell (i, j): a bilinear interpolation is a convex
 * combination of its corners, so the fuel in the cell is not below it. */
static double cell_min(const pt_engine *e, size_t i, int j)
{
    const double *c0 = e->fuel + i * e->t.n + j, *c1 = c0 + e->t.n;
    double a = c0[0] < c0[1] ? c0[0] : c0[1], b = c1[0] < c1[1] ? c1[0] : c1[1];
    return a < b ? a : b;
}

static void piece_setup(map_piece_fn *m, const pt_engine *e, size_t i, int j, double P)
{
    const size_t nt = e->t.n;
    const double *z = e->fuel + i * nt, wi = e->w.v[i], iw = e->wlut.seg[i].inv;
    m->P = P;
    m->t0 = e->t.v[0];
    if (j < 0) {
        m->cut = 1, m->cutoff = e->motoring_cut != 0;
        m->p1 = (z[nt] - z[0]) * iw, m->p0 = z[0] - m->p1 * wi;
        m->q1 = e->wseg[i].ddrag * iw, m->q0 = e->wseg[i].drag - m->q1 * wi;
        return;
    }
    const double *c0 = z + j, *c1 = c0 + nt;
    double it = e->tlut.seg[j].inv, tj = e->t.v[j];
    double c10 = c1[0] - c0[0], c01 = c0[1] - c0[0], c11 = c1[1] - c1[0] - c0[1] + c0[0], e11 = c11 * iw * it;
    m->cut = 0;
    m->a = c0[0] - c10 * iw * wi - c01 * it * tj + e11 * (P + wi * tj);
    m->bw = c10 * iw - e11 * tj;
    m->g = (c01 * it - e11 * wi) * P;
}

/* The candidates of one piece (v0, v1] (and v0 when first): the end and the
 * stationary points inside. */
static void piece_candidates(const map_piece_fn *m, double v0, double v1, int first, line_best *b)
{
    if (first) consider(b, v0, piece_fuel(m, v0));
    consider(b, v1, piece_fuel(m, v1));
    if (!m->cut) {
        if (m->bw > 0.0 && m->g > 0.0) { /* f' = bw - g / w^2 = 0, f'' = 2 g / w^3 > 0 */
            double ws = sqrt(m->g / m->bw);
            if (ws > v0 && ws < v1) consider(b, ws, piece_fuel(m, ws));
        }
        return;
    }
    if (!m->cutoff) return; /* the row's fuel held: linear in w */
    /* fuel N(w) / D(w) = (p0 + p1 w)(P - q0 w - q1 w^2) / (w (t_0 - q0 - q1 w)):
     * stationary where N' D - N D' = 0 (a quartic) */
    double p0 = m->p0, p1 = m->p1, q0 = m->q0, q1 = m->q1, P = m->P;
    double N[4] = {p0 * P, p1 * P - p0 * q0, -p0 * q1 - p1 * q0, -p1 * q1};
    double D[3] = {0.0, m->t0 - q0, -q1};
    double dN[3] = {N[1], 2.0 * N[2], 3.0 * N[3]}, dD[2] = {D[1], 2.0 * D[2]};
    double c[5] = {0};
    for (int k = 0; k < 3; ++k)
        for (int n = 0; n < 3; ++n) c[k + n] += dN[k] * D[n];
    for (int k = 0; k < 4; ++k)
        for (int n = 0; n < 2; ++n) c[k + n] -= N[k] * dD[n];
    double r[4];
    int nr = poly_roots(c, 4, v0, v1, r);
    for (int k = 0; k < nr; ++k) consider(b, r[k], piece_fuel(m, r[k]));
}

/* The map line point at power P over [lo, hi]: each speed segment's
 * feasible speeds walked from high torque to low, one piece per torque
 * cell crossed. */
static void map_line_point(const pt_engine *e, double P, double lo, double hi, line_best *b)
{
    const size_t nw = e->w.n, nt = e->t.n;
    const double *wv = e->w.v, *tv = e->t.v, top = tv[nt - 1];
    for (size_t i = 0; i + 1 < nw; ++i) {
        double u0 = wv[i] > lo ? wv[i] : lo, u1 = wv[i + 1] < hi ? wv[i + 1] : hi;
        if (!(u0 <= u1)) continue;
        double ts = e->wseg[i].dtmax * e->wlut.seg[i].inv, ta = e->wseg[i].tmax - ts * wv[i];
        double iv[2][2];
        int niv = feasible_on_segment(ta, ts, P, u0, u1, iv);
        for (int q = 0; q < niv; ++q) {
            double v0 = iv[q][0], z = iv[q][1], T0 = P / v0;
            int j = T0 < tv[0] ? -1 : (int)pt__engine_segment(&e->t, &e->tlut, T0 < top ? T0 : top);
            for (int first = 1;; first = 0) {
                /* the piece ends where T falls to the cell's lower row */
                double ws = j >= 0 && tv[j] > 0.0 ? P / tv[j] : HUGE_VAL, v1 = ws < z ? ws : z;
                /* inside a cell (not above the top row, where the map is
                 * extended), a piece that cannot beat the best is skipped */
                if (j < 0 || (j == (int)nt - 2 && P / v0 > top) || cell_min(e, i, j) < b->f) {
                    map_piece_fn m;
                    piece_setup(&m, e, i, j, P);
                    piece_candidates(&m, v0, v1, first, b);
                }
                if (!(v1 < z)) break;
                v0 = v1, --j;
            }
        }
    }
}

/* Willans: fuel rate at (w, P / w), and the sign-carrying derivative of the
 * fuel rate in w along the hyperbola. With Q(p) = e1 p^2 - e0 p + c = 0
 * (eq. 8), dp/dw = -Q_w / Q_p, d(p w)/dw = p - w Q_w / Q_p, and Q_p =
 * -sqrt(disc) < 0 on the physical root: the derivative has the sign of
 * w Q_w - p Q_p. */
static double willans_slope(const pt_engine *e, double P, double w)
{
    const pt_engine_willans *p = &e->wl;
    double cm = p->k_cm * w;
    double e0 = p->e00 + cm * (p->e01 + cm * p->e02), e1 = p->e10 + p->e11 * cm;
    double pme = p->k_p * P / w;
    int ok;
    double pma = pt__willans_pma(p, cm, pme, &ok);
    if (!(pma > 0.0)) return 0.0;
    double Qp = 2.0 * e1 * pma - e0;
    double de0 = p->k_cm * (p->e01 + 2.0 * p->e02 * cm), de1 = p->e11 * p->k_cm;
    double dc = -pme / w + 2.0 * p->pml2 * cm * p->k_cm;
    double Qw = de1 * pma * pma - de0 * pma + dc;
    return w * Qw - pma * Qp;
}

static void willans_interval(const pt_engine *e, double P, double a, double b, line_best *best)
{
    consider(best, a, pt__engine_willans_fuel(e, a, P / a));
    consider(best, b, pt__engine_willans_fuel(e, b, P / b));
    double h = (b - a) / WILLANS_SAMPLES, x0 = a, s0 = willans_slope(e, P, a);
    for (int m = 1; m <= WILLANS_SAMPLES; ++m) {
        double x1 = m == WILLANS_SAMPLES ? b : a + h * m, s1 = willans_slope(e, P, x1);
        if (s0 < 0.0 && s1 > 0.0) {
            /* a minimum in (x0, x1): false position (Illinois) on the slope */
            double l = x0, r = x1, sl = s0, sr = s1, x = l;
            int side = 0;
            for (int it = 0; it < 100; ++it) {
                x = (l * sr - r * sl) / (sr - sl);
                if (!(x > l && x < r)) x = 0.5 * (l + r);
                if (!(x > l && x < r)) break;
                double sx = willans_slope(e, P, x);
                if (sx == 0.0) break;
                if (sx < 0.0) {
                    l = x, sl = sx;
                    if (side == -1) sr *= 0.5;
                    side = -1;
                } else {
                    r = x, sr = sx;
                    if (side == 1) sl *= 0.5;
                    side = 1;
                }
                if (r - l <= 4e-16 * r) break;
            }
            consider(best, x, pt__engine_willans_fuel(e, x, P / x));
        }
        x0 = x1, s0 = s1;
    }
}

/* The Willans line point at power P over [lo, hi]: the feasible speeds
 * (joined across speed segments: the fuel is smooth there) and their
 * stationary points. */
static void willans_line_point(const pt_engine *e, double P, double lo, double hi, line_best *b)
{
    const double *wv = e->w.v;
    double a = HUGE_VAL, z = -HUGE_VAL; /* the open feasible interval */
    for (size_t i = 0; i + 1 < e->w.n; ++i) {
        double u0 = wv[i] > lo ? wv[i] : lo, u1 = wv[i + 1] < hi ? wv[i + 1] : hi;
        if (!(u0 <= u1)) continue;
        double ts = e->wseg[i].dtmax * e->wlut.seg[i].inv, ta = e->wseg[i].tmax - ts * wv[i];
        double iv[2][2];
        int niv = feasible_on_segment(ta, ts, P, u0, u1, iv);
        for (int q = 0; q < niv; ++q) {
            if (a <= z && iv[q][0] <= z) { /* continues the open interval */
                z = iv[q][1];
                continue;
            }
            if (a <= z) willans_interval(e, P, a, z, b);
            a = iv[q][0], z = iv[q][1];
        }
    }
    if (a <= z) willans_interval(e, P, a, z, b);
}

void pt__engine_fill_line(pt_engine *e)
{
    /* measured speeds only: below the first speed_rad_s point the data are
     * extrapolated (constant BSFC, full load held), which would flatter it */
    double lo = e->min_run_w > e->w.v[0] ? e->min_run_w : e->w.v[0], hi = e->max_w;
    for (int k = 0; k < PT_ENGINE_LINE_N; ++k) {
        double P = k == PT_ENGINE_LINE_N - 1 ? e->rated_power_w : e->rated_power_w * k / (PT_ENGINE_LINE_N - 1);
        double bw = e->rated_speed_w, T;
        if (k == PT_ENGINE_LINE_N - 1) {
            /* the rated point: the one speed that delivers the rated power
             * (the 1e-9 tolerance band around it is not searched) */
            T = pt__engine_tmax_at(e, bw);
        } else {
            line_best b = {HUGE_VAL, lo};
            /* the previous power's speed first: near the optimum, it lets the
             * map search skip the cells that cannot beat it */
            double wp = e->line_w[k > 0 ? k - 1 : 0], Tp = P / wp;
            if (k > 0 && Tp <= pt__engine_tmax_at(e, wp))
                b = (line_best){pt__engine_fuel_raw(e, wp, Tp), wp};
            if (e->model == PT_ENGINE_WILLANS) willans_line_point(e, P, lo, hi, &b);
            else map_line_point(e, P, lo, hi, &b);
            bw = b.w, T = P / bw;
            /* a speed at a computed full-load crossing may lie a rounding
             * error outside the band: held to it, as the envelope checks accept */
            double tm = pt__engine_tmax_at(e, bw) * (1.0 + PT_ENGINE_TMAX_RTOL);
            if (T > tm) T = tm;
        }
        e->line_p[k] = P;
        e->line_w[k] = bw;
        e->line_t[k] = T;
        e->line_f[k] = pt__engine_fuel_raw(e, bw, T);
    }
}

#define LUT_MAX_BUCKETS 4096

void pt__engine_lut_free(pt_engine_lut *l)
{
    free(l->seg);
    free(l->b);
    *l = (pt_engine_lut){0};
}

static pt_status fill_lut(pt_engine_lut *l, const pt_axis *a)
{
    pt__engine_lut_free(l);
    if (!a->v) return PT_OK;
    size_t n = a->n;
    l->seg = malloc((n - 1) * sizeof *l->seg);
    if (!l->seg) return pt__error(PT_E_NOMEM, "engine: out of memory");
    double minseg = HUGE_VAL, span = a->v[n - 1] - a->v[0];
    for (size_t i = 0; i + 1 < n; ++i) {
        double d = a->v[i + 1] - a->v[i];
        l->seg[i] = (pt_engine_seg){a->v[i], 1.0 / d};
        if (d < minseg) minseg = d;
    }
    /* buckets 4x narrower than the shortest segment: at most one node each */
    double want = ceil(4.0 * span / minseg);
    if (!(want <= LUT_MAX_BUCKETS)) return PT_OK; /* binary search */
    size_t nb = (size_t)want;
    l->b = malloc(nb * sizeof *l->b);
    if (!l->b) return pt__error(PT_E_NOMEM, "engine: out of memory");
    double bw = span / (double)nb;
    size_t i = 0;
    for (size_t k = 0; k < nb; ++k) {
        double start = a->v[0] + bw * (double)k;
        while (i + 2 < n && a->v[i + 1] < start) ++i; /* last segment starting before the bucket */
        /* a point at or above the next node is in the next segment (none after the last) */
        l->b[k] = (pt_engine_bucket){i + 2 < n ? a->v[i + 1] : HUGE_VAL, i};
    }
    l->nb = nb;
    l->ib = 1.0 / bw;
    l->kmax = (double)(nb - 1);
    return PT_OK;
}

/* The curves per speed segment and the fuel grid with its torque
 * differences (see pt_engine_wseg and pt_engine.cell). */
static pt_status fill_curves(pt_engine *e)
{
    size_t nw = e->w.n, nt = e->t.n;
    free(e->wseg);
    free(e->cell);
    e->cell = NULL;
    e->wseg = malloc((nw - 1) * sizeof *e->wseg);
    if (!e->wseg) return pt__error(PT_E_NOMEM, "engine: out of memory");
    for (size_t i = 0; i + 1 < nw; ++i) {
        pt_engine_wseg *s = &e->wseg[i];
        s->tmax = e->tmax[i];
        s->dtmax = e->tmax[i + 1] - e->tmax[i];
        s->drag = e->drag ? e->drag[i] : 0.0;
        s->ddrag = e->drag ? e->drag[i + 1] - e->drag[i] : 0.0;
    }
    if (!e->fuel) return PT_OK;
    e->cell = malloc(2 * nw * nt * sizeof *e->cell);
    if (!e->cell) return pt__error(PT_E_NOMEM, "engine: out of memory");
    for (size_t i = 0; i < nw; ++i)
        for (size_t j = 0; j < nt; ++j) {
            const double *z = e->fuel + i * nt + j;
            e->cell[2 * (i * nt + j)] = z[0];
            e->cell[2 * (i * nt + j) + 1] = j + 1 < nt ? z[1] - z[0] : 0.0;
        }
    return PT_OK;
}

pt_status pt__engine_prepare(pt_engine *e)
{
    e->inv_w0 = 1.0 / e->w.v[0];
    pt_status s = fill_lut(&e->wlut, &e->w);
    if (s == PT_OK) s = fill_lut(&e->tlut, &e->t);
    return s == PT_OK ? fill_curves(e) : s;
}

pt_status pt__engine_finish(pt_engine *e)
{
    pt_status s = pt__engine_prepare(e);
    if (s != PT_OK) return s;
    pt__engine_rated(e, &e->rated_power_w, &e->rated_speed_w);
    pt__engine_fill_line(e);
    return PT_OK;
}

pt_status pt_engine_optimal_point(double *out_w, double *out_t, double *out_f, const pt_engine *e, double P)
{
    if (out_w) *out_w = 0.0;
    if (out_t) *out_t = 0.0;
    if (out_f) *out_f = 0.0;
    if (!e) return pt__error(PT_E_INVALID_ARG, "pt_engine_optimal_point: engine is NULL");
    char b1[32], b2[32];
    pt_status s = PT_OK;
    if (!(P >= 0.0) || !isfinite(P)) {
        s = pt__error(PT_E_RANGE, "engine: power %s W: expected a finite number >= 0", pt__fmt_double(b1, P));
        P = 0.0;
    } else if (P > e->rated_power_w) {
        s = pt__error(PT_E_INFEASIBLE, "engine: power %s W is above the rated power %s W", pt__fmt_double(b1, P),
                     pt__fmt_double(b2, e->rated_power_w));
        P = e->rated_power_w;
    }
    double w, T;
    double x = P / e->rated_power_w * (PT_ENGINE_LINE_N - 1);
    int k = (int)x;
    if (k >= PT_ENGINE_LINE_N - 1) {
        w = e->line_w[PT_ENGINE_LINE_N - 1];
        T = e->line_t[PT_ENGINE_LINE_N - 1];
    } else if (P == 0.0) {
        w = e->line_w[0];
        T = 0.0;
    } else {
        double fr = (P - e->line_p[k]) / (e->line_p[k + 1] - e->line_p[k]);
        w = e->line_w[k] + fr * (e->line_w[k + 1] - e->line_w[k]);
        T = P / w;
        if (T > pt__engine_tmax_at(e, w) * (1.0 + PT_ENGINE_TMAX_RTOL)) {
            /* the higher-power neighbour's speed can always deliver P */
            w = e->line_w[k + 1];
            T = P / w;
        }
        /* line points on the full-load curve may lie within its 1e-9
         * tolerance band above it (the search accepts them), so P is met
         * within the band and clamped only beyond it */
        double tm = pt__engine_tmax_at(e, w) * (1.0 + PT_ENGINE_TMAX_RTOL);
        if (T > tm) T = tm;
    }
    if (out_w) *out_w = w;
    if (out_t) *out_t = T;
    if (out_f) *out_f = pt__engine_fuel_raw(e, w, T);
    return s;
}

pt_status pt_engine_optimal_line(double *out_p, double *out_w, double *out_t, double *out_f, size_t cap,
                                 size_t *needed, const pt_engine *e)
{
    if (needed) *needed = 0;
    if (!e) return pt__error(PT_E_INVALID_ARG, "pt_engine_optimal_line: engine is NULL");
    if (needed) *needed = PT_ENGINE_LINE_N;
    if (cap < PT_ENGINE_LINE_N)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "pt_engine_optimal_line: capacity %zu is too small: %d points",
                        cap, PT_ENGINE_LINE_N);
    size_t sz = sizeof e->line_p;
    if (out_p) memcpy(out_p, e->line_p, sz);
    if (out_w) memcpy(out_w, e->line_w, sz);
    if (out_t) memcpy(out_t, e->line_t, sz);
    if (out_f) memcpy(out_f, e->line_f, sz);
    return PT_OK;
}
