/* bench_dp's yardstick: see dp_reference.h. */
#include "dp_reference.h"

#include <math.h>
#include <stdlib.h>

/* Cost-to-go of one row at x: the penalty beyond the grid (with a 1e-9
 * step tolerance), else linear between nodes (all finite). */
static inline double interp(const double *J, int32_t nx, double x_min, double x_max, double inv_dx, double eps,
                            double pen, double x)
{
    if (!(x >= x_min - eps && x <= x_max + eps)) return pen;
    double p = (x - x_min) * inv_dx;
    int32_t i = (int32_t)p;
    if (i < 0) i = 0;
    if (i > nx - 2) i = nx - 2;
    double t = p - i, a = J[i], b = J[i + 1];
    return a + t * (b - a);
}

int ref_solve(ref_result *out, const ref_problem *p, int32_t nx, double x_min, double x_max, double x0, double f_lo,
              double f_hi, double pen, double *J)
{
    const int32_t N = p->N, nu = p->nu;
    const double dx = (x_max - x_min) / (nx - 1), inv_dx = 1.0 / dx, eps = 1e-9 * dx;
    ref_cell *cell = malloc((size_t)nx * sizeof *cell);
    double *xs = malloc((size_t)nx * sizeof *xs);
    double pb[REF_CONTROLS], fu[REF_CONTROLS];
    for (int32_t i = 0; i < nx; ++i) {
        xs[i] = x_min + i * dx;
        cell[i] = ref_cell_at(xs[i]);
    }
    double *JN = J + (size_t)N * nx;
    for (int32_t i = 0; i < nx; ++i) JN[i] = (xs[i] >= f_lo - eps && xs[i] <= f_hi + eps) ? 0.0 : pen;
    for (int32_t k = N - 1; k >= 0; --k) {
        int32_t m = 0; /* the controls feasible somewhere at this stage */
        for (int32_t j = 0; j < nu; ++j)
            if (p->p_b[(size_t)k * nu + j] == p->p_b[(size_t)k * nu + j]) {
                pb[m] = p->p_b[(size_t)k * nu + j];
                fu[m++] = p->fuel[(size_t)k * nu + j];
            }
        const double *Jn = J + (size_t)(k + 1) * nx;
        double *Jk = J + (size_t)k * nx;
        for (int32_t i = 0; i < nx; ++i) {
            double best = HUGE_VAL;
            for (int32_t a = 0; a < m; ++a) {
                double xn = ref_step(&cell[i], xs[i], pb[a], p->dtq, p->i_max);
                if (xn != xn) continue;
                double c = fu[a] + interp(Jn, nx, x_min, x_max, inv_dx, eps, pen, xn);
                best = c < best ? c : best;
            }
            Jk[i] = best < pen ? best : pen;
        }
    }
    out->backward_cost = interp(J, nx, x_min, x_max, inv_dx, eps, pen, x0);
    double x = x0, total = 0.0;
    int rc = out->backward_cost < pen ? 0 : -1;
    for (int32_t k = 0; k < N && rc == 0; ++k) {
        ref_cell c = ref_cell_at(x);
        double best = HUGE_VAL, xb = x, fb = 0.0;
        for (int32_t j = 0; j < nu; ++j) {
            double q = p->p_b[(size_t)k * nu + j];
            if (q != q) continue;
            double xn = ref_step(&c, x, q, p->dtq, p->i_max);
            if (xn != xn) continue;
            double v = p->fuel[(size_t)k * nu + j] + interp(J + (size_t)(k + 1) * nx, nx, x_min, x_max, inv_dx, eps, pen, xn);
            if (v < best) {
                best = v;
                xb = xn;
                fb = p->fuel[(size_t)k * nu + j];
            }
        }
        if (best == HUGE_VAL) rc = -1;
        total += fb;
        x = xb;
    }
    out->cost = total;
    out->soc_final = x;
    free(cell);
    free(xs);
    return rc;
}
