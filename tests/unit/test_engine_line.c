/* The exact optimal operating line (engine_line.c) against an independent
 * brute-force search of the same engines: the built-in maps (SI41 with the
 * fuel cut-off below its lowest torque row, CI60 whose torque axis starts at
 * 0), Willans fits of both, the four generic technologies, and a map with
 * the "continue" fuel policy.
 *
 * The reference minimises the fuel rate pt__engine_fuel_raw(w, P / w) over
 * the feasible speeds (P / w within the full load; the line stays inside it,
 * the envelope checks' 1e-9 band only absorbing rounding) by a dense grid
 * (DENSE speeds), then zooms on the best grid points (grids of ZOOM points
 * on +-h around the best point so far, h shrinking 4-fold, until it is
 * 1e-13 of the speed). Tolerances:
 * - no speed of the dense grid has less fuel than the line: the exact method
 *   compares the true candidates, so only rounding separates them
 *   (relative 1e-12, the closed forms against the evaluator);
 * - the zoomed reference is within 1e-9 (relative) of the line: at an interior
 *   minimum the zoom converges to rounding, at a kink (a cell edge, the full
 *   load) its last step of 1e-13 w changes the fuel by well under 1e-9;
 * - the line point delivers its power (T w = P to 1e-12) inside the envelope. */
#include <stdlib.h>

#include "components/engine.h"
#include "pt_test.h"

enum { DENSE = 2049, ZOOM = 17 };

static double ref_fuel(const pt_engine *e, double P, double w)
{
    double T = P / w;
    if (P > 0.0 && T > pt__engine_tmax_at(e, w)) return HUGE_VAL;
    return pt__engine_fuel_raw(e, w, T);
}

/* least fuel near w0 (a grid point of step h): grids of ZOOM points on
 * +-h around the best point so far, h shrinking 4-fold each time */
static double zoom(const pt_engine *e, double P, double w0, double h, double lo, double hi)
{
    double best = ref_fuel(e, P, w0), bw = w0;
    while (h > 1e-13 * bw) {
        double c = bw, step = 2.0 * h / (ZOOM - 1);
        for (int m = 0; m < ZOOM; ++m) {
            double w = c - h + step * m;
            if (w < lo || w > hi) continue;
            double f = ref_fuel(e, P, w);
            if (f < best) best = f, bw = w;
        }
        h = 2.0 * step;
    }
    return best;
}

static void check_engine(const char *label, const pt_engine *e)
{
    double lo = e->min_run_w > e->w.v[0] ? e->min_run_w : e->w.v[0], hi = e->max_w, h = (hi - lo) / (DENSE - 1);
    double worst_dense = 0.0, worst_zoom = 0.0;
    int fails = pt_test_failed;
    static double f[DENSE];
    for (int k = 1; k < PT_ENGINE_LINE_N - 1; k += 3) {
        double P = e->line_p[k], w = e->line_w[k], T = e->line_t[k], fl = e->line_f[k];
        CHECK_REL(T * w, P, 1e-12);
        CHECK(w >= lo && w <= hi);
        CHECK(T <= pt__engine_tmax_at(e, w) * (1.0 + PT_ENGINE_TMAX_RTOL));
        CHECK_REL(fl, pt__engine_fuel_raw(e, w, T), 1e-15);
        double fd = HUGE_VAL;
        for (int m = 0; m < DENSE; ++m) {
            f[m] = ref_fuel(e, P, m == DENSE - 1 ? hi : lo + h * m);
            if (f[m] < fd) fd = f[m];
        }
        /* zoom from the best few local minima of the grid */
        double fz = fd;
        for (int pass = 0; pass < 4; ++pass) {
            int bm = -1;
            for (int m = 0; m < DENSE; ++m)
                if (f[m] < HUGE_VAL && (bm < 0 || f[m] < f[bm])) bm = m;
            if (bm < 0) break;
            double z = zoom(e, P, bm == DENSE - 1 ? hi : lo + h * bm, h, lo, hi);
            if (z < fz) fz = z;
            for (int m = bm - 2; m <= bm + 2; ++m)
                if (m >= 0 && m < DENSE) f[m] = HUGE_VAL;
        }
        CHECK(fl <= fd * (1.0 + 1e-12));
        CHECK_REL(fl, fz, 1e-9);
        if ((fl - fd) / fd > worst_dense) worst_dense = (fl - fd) / fd;
        if (fabs(fl - fz) / fz > worst_zoom) worst_zoom = fabs(fl - fz) / fz;
    }
    /* zero power: the least idle fuel over the speeds */
    double f0 = HUGE_VAL;
    for (int m = 0; m < DENSE; ++m) {
        double x = pt__engine_fuel_raw(e, m == DENSE - 1 ? hi : lo + h * m, 0.0);
        if (x < f0) f0 = x;
    }
    CHECK(e->line_t[0] == 0.0);
    CHECK(e->line_f[0] <= f0 * (1.0 + 1e-12));
    /* rated power: the rated point on the full-load curve */
    int r = PT_ENGINE_LINE_N - 1;
    CHECK(e->line_w[r] == e->rated_speed_w);
    CHECK_REL(e->line_t[r], pt__engine_tmax_at(e, e->rated_speed_w), 1e-15);
    printf("%-28s line above the dense grid by at most %.2e, off the zoomed search by at most %.2e%s\n", label,
           worst_dense, worst_zoom, pt_test_failed > fails ? "  FAILED" : "");
}

int main(void)
{
    const char *maps[] = {"engine_si41_geo_1l", "engine_ci60_mercedes_1p7l"};
    for (int i = 0; i < 2; ++i) {
        pt_engine *e, *fit;
        CHECK_OK(pt_engine_new_builtin(&e, maps[i]));
        if (!e) continue;
        check_engine(maps[i], e);
        CHECK_OK(pt_engine_fit_willans(&fit, NULL, NULL, e, 0.0, 0.084, 4));
        if (fit) check_engine("  its Willans fit", fit);
        pt_engine_free(fit);
        pt_engine_free(e);
    }
    const char *gen[] = {"engine_generic_na_si", "engine_generic_turbo_si", "engine_generic_atkinson_si",
                         "engine_generic_diesel"};
    for (int i = 0; i < 4; ++i) {
        pt_engine *e;
        CHECK_OK(pt_engine_new_builtin(&e, gen[i]));
        if (e) check_engine(gen[i], e);
        pt_engine_free(e);
    }
    /* the SI41 map with the fuel held below its lowest row (no cut-off) */
    {
        pt_engine *e;
        const char *doc = "{\"type\": \"engine\", \"builtin\": \"engine_si41_geo_1l\", \"motoring_fuel\": \"continue\"}";
        pt_status s = pt_engine_new_from_json(&e, doc, strlen(doc));
        CHECK_OK(s);
        if (e) {
            CHECK(e->motoring_cut == 0);
            check_engine("SI41, fuel held when motored", e);
        }
        pt_engine_free(e);
    }
    return pt_test_done("engine_line");
}
