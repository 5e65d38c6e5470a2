/* Internal: the engine component (map and Willans models) for the
 * powertrain and DP layers. Not API; the public surface is
 * include/powertrain/engine.h.
 *
 * Both models share one speed axis `w` (rad/s) carrying the full-load torque
 * tmax[i]; the map model adds the closed-throttle (drag) torque drag[i] on the
 * same axis and the fuel-rate grid fuel[i*nt + j] (g/s) at (w[i], t[j]).
 * The Willans model computes drag and fuel from paper 002 eq. 6-8.
 *
 * For DP and simulation loops: pt__engine_fuel_point() (envelope check and
 * fuel in one inline call, no messages), pt__engine_tmax_at(),
 * pt__engine_drag_at(), the optimal line arrays line_p/w/t/f, and the limits
 * stall_w, min_run_w, max_w. Handles are immutable after construction.
 *
 * The raw evaluators below do no limit checks (the callers check
 * pt__engine_check_point first, or accept the documented clamping):
 *   speed  is clamped to [w[0], w[n-1]] for table look-ups;
 *   torque below the map's lowest torque row holds that row; above the top
 *          row the last segment is extended linearly (only reachable where
 *          the full-load curve exceeds the grid, as in the CI60 map);
 *   fuel   is never negative. */
#ifndef PT_COMPONENTS_ENGINE_H
#define PT_COMPONENTS_ENGINE_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/engine.h>

#include "components/engine_query.h"
#include "components/locate.h"
#include "core/json.h"
#include "core/table.h"

#define PT_ENGINE_LINE_N 257      /* powers on the optimal operating line, 0..rated */
#define PT_ENGINE_TMAX_RTOL 1e-9  /* torque up to tmax*(1+rtol) counts as feasible */

typedef struct pt_engine_willans {
    double e00, e01, e02, e10, e11; /* eq. 8: e0 = e00 + e01 cm + e02 cm^2 (-, s/m, s^2/m^2);
                                       e1 = e10 + e11 cm (1/Pa, s/(m Pa)) */
    double pml0, pml2;              /* p_mloss = pml0 + pml2 cm^2 (Pa, Pa s^2/m^2) */
    double stroke_m;
    int32_t cylinders;
    double k_cm; /* c_m = k_cm * w, k_cm = S/pi (eq. 7) */
    double k_p;  /* p = k_p * T, k_p = 4 pi / V_d (eq. 6) */
} pt_engine_willans;

/* Look-up aids of an axis (built by pt__engine_prepare): seg[i] holds the
 * node v[i] and 1/(v[i+1] - v[i]); bucket k of width 1/ib (narrower than
 * the shortest segment, so it holds at most one node) starts in segment
 * b[k].i, and a point at or above b[k].split (that node, or +inf) lies in
 * the next one, so a look-up is one multiplication, one truncation, one
 * bucket load and one comparison. nb = 0: binary search instead. */
typedef struct pt_engine_bucket {
    double split;
    size_t i;
} pt_engine_bucket;

typedef struct pt_engine_seg {
    double v, inv;
} pt_engine_seg;

typedef struct pt_engine_lut {
    pt_engine_seg *seg;
    pt_engine_bucket *b;
    size_t nb;
    double ib, kmax; /* kmax = nb - 1 */
} pt_engine_lut;

/* Curves on speed segment i: the node values and their differences to the
 * next node (a[i] + f * d[i] is the interpolation of the stored nodes, the
 * same value as a[i] + f * (a[i+1] - a[i])). */
typedef struct pt_engine_wseg {
    double tmax, dtmax, drag, ddrag;
} pt_engine_wseg;

struct pt_engine {
    pt_engine_model model;
    char *name;       /* "" if none */
    char *fuel_name;  /* "" if none */
    pt_axis w;        /* speed axis, rad/s */
    double *tmax;     /* full-load torque at w[i], N*m */
    double *drag;     /* map: closed-throttle torque at w[i] (<= 0); Willans: NULL */
    pt_engine_lut wlut; /* look-up aids for w (set by pt__engine_prepare) */
    pt_engine_wseg *wseg; /* full load and drag per speed segment (set by pt__engine_prepare) */
    /* map model */
    pt_axis t;        /* torque axis, N*m (>= 0) */
    double *fuel;     /* fuel rate g/s, fuel[i*t.n + j] */
    double *bsfc;     /* the map as given in g/kWh (NULL if given as fuel rate) */
    pt_engine_lut tlut; /* look-up aids for t */
    double *cell;       /* per grid node {fuel[i*t.n + j], fuel[i*t.n + j + 1] - fuel[i*t.n + j]}
                           (set by pt__engine_prepare; the last column's difference is 0) */
    double inv_w0;      /* 1 / w[0] */
    /* Willans model */
    pt_engine_willans wl;
    /* common */
    double displacement_m3; /* 0 = not given (map only) */
    double lhv_j_g, density_g_l, inertia_kg_m2, tau_s;
    double stall_w, min_run_w, idle_w, max_w;
    int32_t motoring_cut; /* 1: fuel cut at the drag torque (maps: closed to it below the lowest row); 0: continue */
    /* derived at construction */
    double rated_power_w, rated_speed_w;
    double line_p[PT_ENGINE_LINE_N], line_w[PT_ENGINE_LINE_N], line_t[PT_ENGINE_LINE_N],
        line_f[PT_ENGINE_LINE_N];
};

/* Segment i of axis a holding x (x within the axis; NaN gives segment 0):
 * the bucket's segment plus one comparison, or a branch-free binary search
 * (no mispredicted branches on random queries). */
static inline size_t pt__engine_segment(const pt_axis *a, const pt_engine_lut *l, double x)
{
    if (l->nb) {
        double p = (x - a->v[0]) * l->ib;
        p = p > 0.0 ? p : 0.0; /* selects (maxsd, minsd), not branches */
        p = p < l->kmax ? p : l->kmax;
        const pt_engine_bucket *b = &l->b[(size_t)(int64_t)p]; /* via int64: one cvttsd2si on x86-64 */
        return b->i + (size_t)(x >= b->split);
    }
    const double *v = a->v;
    size_t len = a->n - 1, i = 0;
    while (len > 1) {
        size_t half = len / 2;
        i = v[i + half] <= x ? i + half : i;
        len -= half;
    }
    return i;
}

/* Segment of x and the fraction along it; a node gives fraction 0, so
 * nodes are reproduced exactly. */
static inline size_t pt__engine_locate(const pt_axis *a, const pt_engine_lut *l, double x, double *f)
{
    size_t i = pt__engine_segment(a, l, x);
    *f = (x - l->seg[i].v) * l->seg[i].inv;
    return i;
}

/* Full-load torque at w (clamped to the axis). */
static inline double pt__engine_tmax_at(const pt_engine *e, double w)
{
    w = pt__clamp(w, pt__axis_lo(&e->w), pt__axis_hi(&e->w));
    double f;
    size_t i = pt__engine_locate(&e->w, &e->wlut, w, &f);
    return e->wseg[i].tmax + f * e->wseg[i].dtmax;
}

/* Willans friction mean pressure p_mloss(c_m), paper 002 eq. 8. */
static inline double pt__willans_pmloss(const pt_engine_willans *p, double cm)
{
    return p->pml0 + p->pml2 * cm * cm;
}

/* Willans drag torque T = -p_mloss V_d / (4 pi) (eq. 6 and 8 with p_ma = 0). */
static inline double pt__engine_willans_drag(const pt_engine *e, double w)
{
    return -pt__willans_pmloss(&e->wl, e->wl.k_cm * w) / e->wl.k_p;
}

/* Closed-throttle (drag) torque at w: the map's curve (clamped), or the
 * Willans line's. */
static inline double pt__engine_drag_at(const pt_engine *e, double w)
{
    if (e->model == PT_ENGINE_WILLANS) return pt__engine_willans_drag(e, w);
    w = pt__clamp(w, pt__axis_lo(&e->w), pt__axis_hi(&e->w));
    double f;
    size_t i = pt__engine_locate(&e->w, &e->wlut, w, &f);
    return e->wseg[i].drag + f * e->wseg[i].ddrag;
}

/* Willans mean fuel pressure p_ma for mean effective pressure pme at c_m:
 * the root of e1 p_ma^2 - e0 p_ma + (p_me + p_mloss) = 0 (eq. 8) that tends
 * to the Willans line p_ma = (p_me + p_mloss)/e0 as e1 -> 0, written as
 * 2c/(e0 + sqrt(e0^2 - 4 e1 c)) (no cancellation, e1 = 0 allowed).
 * *ok = 0 if the discriminant is negative (torque above the model's
 * maximum; the value at the maximum is returned). p_ma = 0 for c <= 0. */
static inline double pt__willans_pma(const pt_engine_willans *p, double cm, double pme, int *ok)
{
    double e0 = p->e00 + cm * (p->e01 + cm * p->e02);
    double e1 = p->e10 + p->e11 * cm;
    double c = pme + pt__willans_pmloss(p, cm);
    *ok = 1;
    if (!(c > 0.0)) return 0.0;
    double disc = e0 * e0 - 4.0 * e1 * c;
    if (disc < 0.0) {
        *ok = 0;
        disc = 0.0;
        c = e0 * e0 / (4.0 * e1);
    }
    return 2.0 * c / (e0 + sqrt(disc));
}

/* Map fuel rate given the speed segment (i, fx) of w clamped to the axis:
 * the last segment extended above the top row, constant BSFC below the
 * first speed, never < 0. Below the lowest torque row T0: with "cut" the
 * fuel falls linearly from the row's value to 0 at the drag torque T_d
 * (the Willans line, Guzzella & Sciarretta eq. 3.35: fuel power linear in
 * torque at fixed speed, zero at the motoring torque), and the fuel is cut
 * at T <= T_d, where the wheels drive the engine; with "continue" the row's
 * fuel is held (the engine keeps fuelling when motored). Written with
 * selects rather than branches (random queries). */
PT_HOT_INLINE double pt_engine_map_fuel_at(const pt_engine *e, size_t i, double fx, double w, double T)
{
    const double *tv = e->t.v;
    size_t nt = e->t.n;
    double tq = T > tv[0] ? T : tv[0], top = tv[nt - 1];
    /* the segment of tq within the axis; above it the top segment, extended */
    size_t j = pt__engine_segment(&e->t, &e->tlut, tq < top ? tq : top);
    double fy = (tq - e->tlut.seg[j].v) * e->tlut.seg[j].inv;
    const double *c0 = e->cell + 2 * (i * nt + j); /* {z, dz} at (i, j) */
    const double *c1 = c0 + 2 * nt;                /* and at (i + 1, j) */
    double a = c0[0] + fy * c0[1];
    double b = c1[0] + fy * c1[1];
    double v = a + fx * (b - a);
    v = w < e->w.v[0] ? v * (w * e->inv_w0) : v; /* below the map: constant BSFC (fuel per revolution) */
    v = v > 0.0 ? v : 0.0;
    /* below the lowest row with "cut": the Willans closure to 0 at the drag torque */
    double drag = e->wseg[i].drag + fx * e->wseg[i].ddrag, span = tv[0] - drag;
    double share = span > 0.0 ? (T - drag) / span : (T > drag ? 1.0 : 0.0);
    share = share < 0.0 ? 0.0 : share;
    return ((T < tv[0]) & (e->motoring_cut != 0)) ? v * share : v;
}

/* Willans fuel rate (g/s) at (w, T): eq. 6 solved for the fuel mass flow.
 * It is 0 at and below the drag torque (p_me <= -p_mloss: the fuel cut-off
 * where the wheels drive the engine) and positive above it, negative
 * torques included (part throttle while decelerating). */
static inline double pt__engine_willans_fuel(const pt_engine *e, double w, double T)
{
    int ok;
    double pma = pt__willans_pma(&e->wl, e->wl.k_cm * w, e->wl.k_p * T, &ok);
    return pma * w / (e->wl.k_p * e->lhv_j_g);
}

/* Fuel rate (g/s) at (w, T), no limit checks (see the file comment). */
static inline double pt__engine_fuel_raw(const pt_engine *e, double w, double T)
{
    if (e->model == PT_ENGINE_WILLANS) return pt__engine_willans_fuel(e, w, T);
    double wc = pt__clamp(w, pt__axis_lo(&e->w), pt__axis_hi(&e->w)), fx;
    size_t i = pt__engine_locate(&e->w, &e->wlut, wc, &fx);
    return pt_engine_map_fuel_at(e, i, fx, w, T);
}

/* The fast path of the array queries and of DP: fuel rate at (w, T) into *f
 * and 0 if the point is inside the operating envelope (stall <= w <= max
 * speed, drag <= T <= full load * (1 + 1e-9)); nonzero (and *f untouched)
 * otherwise. One speed look-up serves the full-load, drag and fuel tables.
 * The model-specific forms serve loops over one engine. */
static inline int pt__engine_map_fuel_point(const pt_engine *e, double w, double T, double *f)
{
    if (!(w >= e->stall_w && w <= e->max_w)) return 1;
    double w0 = e->w.v[0], wc = w < w0 ? w0 : w, fx;
    size_t i = pt__engine_locate(&e->w, &e->wlut, wc, &fx);
    const pt_engine_wseg *s = &e->wseg[i];
    double tm = s->tmax + fx * s->dtmax, dr = s->drag + fx * s->ddrag;
    if (!(T <= tm * (1.0 + PT_ENGINE_TMAX_RTOL) && T >= dr)) return 1;
    *f = pt_engine_map_fuel_at(e, i, fx, w, T);
    return 0;
}

static inline int pt__engine_willans_fuel_point(const pt_engine *e, double w, double T, double *f)
{
    if (!(w >= e->stall_w && w <= e->max_w)) return 1;
    double w0 = e->w.v[0], wc = w < w0 ? w0 : w, fx;
    size_t i = pt__engine_locate(&e->w, &e->wlut, wc, &fx);
    double tm = e->wseg[i].tmax + fx * e->wseg[i].dtmax;
    double dr = pt__engine_willans_drag(e, w);
    if (!(T <= tm * (1.0 + PT_ENGINE_TMAX_RTOL) && T >= dr)) return 1;
    *f = pt__engine_willans_fuel(e, w, T);
    return 0;
}

static inline int pt__engine_fuel_point(const pt_engine *e, double w, double T, double *f)
{
    return e->model == PT_ENGINE_WILLANS ? pt__engine_willans_fuel_point(e, w, T, f)
                                         : pt__engine_map_fuel_point(e, w, T, f);
}

/* Speed of the optimal operating line at brake power pe in [0, rated]
 * (the line tabulated at PT_ENGINE_LINE_N powers, interpolated linearly):
 * the speed a genset runs at for that power. */
static inline double pt__engine_line_speed(const pt_engine *e, double pe)
{
    double x = pe / e->rated_power_w * (PT_ENGINE_LINE_N - 1);
    x = x < 0.0 ? 0.0 : (x > PT_ENGINE_LINE_N - 1 ? PT_ENGINE_LINE_N - 1 : x);
    int i = (int)x;
    if (i > PT_ENGINE_LINE_N - 2) i = PT_ENGINE_LINE_N - 2;
    double f = x - i;
    return e->line_w[i] + f * (e->line_w[i + 1] - e->line_w[i]);
}

/* 0 if (w, T) is inside the operating envelope, else the status a query
 * returns: PT_E_RANGE (speed not finite, below the stall speed or above the
 * maximum speed; torque not finite) or PT_E_INFEASIBLE (torque above full
 * load or below the drag torque). *limit gets the violated limit. */
pt_status pt__engine_check_point(const pt_engine *e, double w, double T, double *limit, int *which);

/* Rated power over [min_running, max] speed, exact for the piecewise-linear
 * full-load curve. */
void pt__engine_rated(const pt_engine *e, double *out_p, double *out_w);
/* Fill the optimal operating line (engine_line.c). */
void pt__engine_fill_line(pt_engine *e);
/* Look-up aids and per-segment curves (before any evaluator is used; again
 * after the axes, curves or grid change). */
pt_status pt__engine_prepare(pt_engine *e);
void pt__engine_lut_free(pt_engine_lut *l);
/* Finish construction: validate physics shared by both models, rated power
 * and optimal line. Returns a status with message on failure. */
pt_status pt__engine_finish(pt_engine *e);
/* Willans validity over [stall, max speed]: e0 > 0, p_mloss >= 0, full load
 * within eq. 8's real roots. Messages use JSON pointers under opath. */
pt_status pt__engine_check_willans(const pt_engine *e, const char *opath);
/* Deep copy (for scaled handles); NULL on allocation failure. */
pt_engine *pt__engine_clone(const pt_engine *e);
void pt__engine_destroy(void *obj);
/* An engine from a JSON value (object, built-in name or merge patch) at
 * JSON pointer `path`: for the powertrain layer's "engine" keys. */
pt_status pt__engine_from_item(pt_engine **out, const cJSON *item, const char *path);
/* Exactly one of keys a and b (or neither when !required); *which 0, 1 or -1. */
pt_status pt__engine_one_of(pt_jobj *o, const char *a, const char *b, bool required, int *which);
/* displacement_l or displacement_m3 into e->displacement_m3 (0 if neither and !required). */
pt_status pt__engine_read_displacement(pt_engine *e, pt_jobj *o, bool required);
/* The keys of a "model": "generic" engine (engine_generic.c): fills a
 * Willans engine (axis, full load, parameters, fuel, inertia, displacement)
 * from technology, rated power and displacement; *idle_default gets the
 * technology's idle speed. */
pt_status pt__engine_generic_read(pt_engine *e, pt_jobj *o, double *idle_default);
/* Rated speed and stroke of generic technology ti (pt__engine_generic_technology
 * order) for a power, displacement, cylinder count and bore-to-stroke ratio
 * (<= 0: the defaults); PT_E_RANGE naming opath/rated_power_w when its mean
 * piston speed is implausible. The outputs are written either way. */
pt_status pt__engine_generic_rated(double *out_w, double *out_stroke, size_t ti, double power, double vd,
                                  int32_t cylinders, double bore_to_stroke, const char *opath);
/* Name of generic technology i (0, 1, ...), NULL past the last. */
const char *pt__engine_generic_technology(size_t i);
/* describe function for pt_check_json ("engine") */
pt_status pt__engine_describe(char *line, size_t cap, const cJSON *doc);

#endif
