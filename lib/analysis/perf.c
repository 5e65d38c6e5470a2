/* Dynamic performance (paper 000): top speed, gradeability, acceleration
 * time, curves and the equivalent mass. Matching, targets and the JSON
 * report are in perf_match.c.
 *
 * Road load on a level road: F_road(v) = F_f + F_w (paper 000, with the
 * vehicle's own rolling and aerodynamic forms, lib/components/vehicle_query.h).
 * Tractive force: pt__powertrain_max_force() (F_t = T i eta / r, paper 000,
 * with the torque coupling T3 = S1 T1 + S2 T2 in the hybrid mode). */
#include "analysis/perf_internal.h"

#include <math.h>
#include <string.h>

#include "components/vehicle_query.h"
#include "core/error.h"

#define SCAN_TOP 400    /* scan points per gear for the top speed */
#define SCAN_GRADE 160  /* scan points per gear for the maximum grade */
#define SCAN_ACCEL 256  /* scan points over [from, to] for the shift speeds */
#define PANELS 192      /* Gauss-Legendre panels over [from, to] */

static const char *const mode_names[] = {"electric", "engine", "hybrid"};

const char *pt__perf_mode_name(pt_drive_mode m)
{
    return (unsigned)m < 3 ? mode_names[m] : "unknown";
}

const char *pt_perf_limit_name(int32_t limit)
{
    switch (limit) {
    case PT_PERF_LIMIT_NONE: return "none";
    case PT_PERF_LIMIT_POWER: return "power";
    case PT_PERF_LIMIT_MOTOR_SPEED: return "motor_speed";
    case PT_PERF_LIMIT_ENGINE_SPEED: return "engine_speed";
    case PT_PERF_LIMIT_ADHESION: return "adhesion";
    }
    return "unknown";
}

/* ---- context ------------------------------------------------------------ */

pt_status pt__perf_ctx_init(pt_perf_ctx *c, const pt_powertrain *p, pt_drive_mode mode, int32_t flags,
                           const char *fn)
{
    if (!p) return pt__error(PT_E_INVALID_ARG, "%s: powertrain is NULL", fn);
    int32_t avail = 0;
    if (mode != PT_DRIVE_ELECTRIC && mode != PT_DRIVE_ENGINE && mode != PT_DRIVE_HYBRID)
        return pt__error(PT_E_INVALID_ARG, "%s: unknown drive mode %d", fn, (int)mode);
    pt_powertrain_has_mode(&avail, p, mode);
    if (!avail)
        return pt__error(PT_E_UNSUPPORTED, "%s: this powertrain has no %s mode", fn, mode_names[mode]);
    memset(c, 0, sizeof *c);
    c->p = p;
    c->v = p->vehicle;
    c->weight = pt__vehicle_weight_n(c->v);
    c->roll_const = pt__vehicle_rolling_const_n(c->v);
    c->mode = mode;
    c->ng = pt__powertrain_gears(p);
    c->adhesion = !(flags & PT_PERF_IGNORE_ADHESION);
    for (int g = 0; g < c->ng; ++g) {
        int32_t why;
        pt__powertrain_gear_limits(p, mode, g, &c->vlim[g], &why, &c->meq[g]);
        c->vlim_limit[g] = why == PT_OP_MOTOR_SPEED_LIMIT    ? PT_PERF_LIMIT_MOTOR_SPEED
                           : why == PT_OP_ENGINE_SPEED_LIMIT ? PT_PERF_LIMIT_ENGINE_SPEED
                                                             : PT_PERF_LIMIT_POWER;
    }
    return PT_OK;
}

double pt__perf_road(const pt_perf_ctx *c, double v) { return pt__vehicle_level_road_n(c->v, v); }

double pt__perf_force(const pt_perf_ctx *c, int g, double v)
{
    int32_t lim;
    if (v >= c->vlim[g]) return 0.0;
    return pt__powertrain_max_force(c->p, c->mode, g, v, &lim);
}

/* Usable force on a level road: tractive force bounded by adhesion. */
static double usable_force(const pt_perf_ctx *c, int g, double v)
{
    double f = pt__perf_force(c, g, v);
    if (c->adhesion) {
        double a = pt__vehicle_max_force_(c->v, v, 0.0);
        if (a < f) f = a;
    }
    return f;
}

double pt__perf_accel(const pt_perf_ctx *c, int g, double v)
{
    return (usable_force(c, g, v) - pt__perf_road(c, v)) / c->meq[g];
}

/* Gear of the largest acceleration among gears >= gmin. */
static int best_gear_from(const pt_perf_ctx *c, double v, int gmin, double *acc)
{
    int best = gmin;
    double ab = pt__perf_accel(c, gmin, v);
    for (int g = gmin + 1; g < c->ng; ++g) {
        double a = pt__perf_accel(c, g, v);
        if (a > ab + 1e-9 * fabs(ab)) { /* equal forces (both in constant power) keep the lower gear */
            ab = a;
            best = g;
        }
    }
    if (acc) *acc = ab;
    return best;
}

/* ---- top speed -------------------------------------------------------------- */

/* Highest steady speed in gear g (largest v with F >= F_road), or -1. */
double pt__perf_gear_top(const pt_perf_ctx *c, int g, int32_t *limit)
{
    double vl = c->vlim[g];
    if (!isfinite(vl)) vl = 1000.0; /* no speed limit: beyond any road vehicle (3600 km/h) */
    double hi = vl * (1.0 - 1e-12);
    double prev_v = hi, prev_e = pt__perf_force(c, g, hi) - pt__perf_road(c, hi);
    if (prev_e >= 0.0) {
        *limit = isfinite(c->vlim[g]) ? c->vlim_limit[g] : PT_PERF_LIMIT_POWER;
        return isfinite(c->vlim[g]) ? c->vlim[g] : hi;
    }
    for (int k = SCAN_TOP - 1; k >= 0; --k) {
        double v = hi * k / SCAN_TOP;
        double e = pt__perf_force(c, g, v) - pt__perf_road(c, v);
        if (e >= 0.0) {
            /* root of F_max(v) - F_road(v) in [v, prev_v] by bisection */
            double a = v, b = prev_v;
            for (int it = 0; it < 200 && b - a > 1e-13 * b; ++it) {
                double m = 0.5 * (a + b);
                if (pt__perf_force(c, g, m) - pt__perf_road(c, m) >= 0.0) a = m;
                else b = m;
            }
            *limit = PT_PERF_LIMIT_POWER;
            return a;
        }
        prev_v = v;
        prev_e = e;
    }
    (void)prev_e;
    *limit = PT_PERF_LIMIT_POWER;
    return -1.0;
}

double pt__perf_top_ctx(const pt_perf_ctx *c, int32_t *gear, int32_t *limit)
{
    double best = 0.0;
    *gear = 1;
    *limit = PT_PERF_LIMIT_POWER;
    for (int g = 0; g < c->ng; ++g) {
        int32_t lim;
        double v = pt__perf_gear_top(c, g, &lim);
        if (v > best) {
            best = v;
            *gear = g + 1;
            *limit = lim;
        }
    }
    return best;
}

pt_status pt_perf_top_speed(double *out_speed_m_s, int32_t *out_gear, int32_t *out_limit, const pt_powertrain *p,
                            pt_drive_mode mode)
{
    if (!out_speed_m_s) return pt__error(PT_E_INVALID_ARG, "pt_perf_top_speed: out_speed_m_s is NULL");
    *out_speed_m_s = 0.0;
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, 0, "pt_perf_top_speed");
    if (s != PT_OK) return s;
    int32_t bg, bl;
    *out_speed_m_s = pt__perf_top_ctx(&c, &bg, &bl);
    if (out_gear) *out_gear = bg;
    if (out_limit) *out_limit = bl;
    return PT_OK;
}

/* ---- gradeability ------------------------------------------------------- */

/* Residual of the steady force balance at angle a with the force F:
 * F - F_w - F_f(cos a) - W sin a. */
static double grade_residual(const pt_perf_ctx *c, double v, double f_drive, double a)
{
    return f_drive - pt__vehicle_aero_n(c->v, v) - pt__vehicle_rolling_n(c->v, v, cos(a)) - c->weight * sin(a);
}

/* Steepest steady grade at v with tractive force ft: exact angle from
 * D = f cos a + sin a, then the adhesion bound solved at its own grade. */
double pt__perf_grade_force(const pt_perf_ctx *c, double v, double ft, int32_t *limit)
{
    const pt_vehicle *veh = c->v;
    double W = c->weight, rc = c->roll_const, aero = pt__vehicle_aero_n(veh, v);
    /* f(v) multiplies cos a; roll_const (tracked, terrain 0) does not */
    double f = (pt__vehicle_rolling_n(veh, v, 1.0) - rc) / W;
    double D = (ft - aero - rc) / W;
    double h = sqrt(1.0 + f * f), a_force;
    bool any = D >= h;
    if (any) a_force = 0.5 * PT_PI;
    else a_force = asin(D < -h ? -1.0 : D / h) - atan(f); /* f cos a + sin a = h sin(a + atan f) */
    if (a_force < -0.5 * PT_PI) a_force = -0.5 * PT_PI;
    if (!c->adhesion) {
        *limit = any ? PT_PERF_LIMIT_NONE : PT_PERF_LIMIT_POWER;
        return a_force;
    }
    /* The adhesion limit is K cos(a) for every body and axle of
     * lib/components/vehicle.c (the normal load W cos a times a factor of
     * the speed alone), so the adhesion-bound balance
     *   K cos a = W f cos a + W sin a + F_w + F_c
     * is c cos a - sin a = E with c = K/W - f, E = (F_w + F_c)/W, i.e.
     * sqrt(1 + c^2) sin(atan(c) - a) = E:  a = atan(c) - asin(E / sqrt(1 + c^2)). */
    double K = pt__vehicle_max_force_(veh, v, 0.0);
    if (!any && K * cos(a_force) >= ft) {
        *limit = PT_PERF_LIMIT_POWER;
        return a_force;
    }
    double cc = K / W - f, E = (aero + rc) / W, hc = sqrt(1.0 + cc * cc);
    double a_adh = E >= hc ? -0.5 * PT_PI : atan(cc) - asin(E <= -hc ? -1.0 : E / hc);
    if (a_adh > a_force) a_adh = a_force; /* rounding at the switch point */
    if (a_adh < -0.5 * PT_PI) a_adh = -0.5 * PT_PI;
    /* the closed form holds only for K cos a: verify, else bisect */
    double res = grade_residual(c, v, pt__vehicle_max_force_(veh, v, tan(a_adh)), a_adh);
    if (fabs(res) > 1e-12 * W && a_adh > -0.5 * PT_PI) {
        double lo = -0.5 * PT_PI + 1e-9, hi = a_force;
        for (int it = 0; it < 100 && hi - lo > 1e-15; ++it) {
            double m = 0.5 * (lo + hi);
            if (grade_residual(c, v, pt__vehicle_max_force_(veh, v, tan(m)), m) >= 0.0) lo = m;
            else hi = m;
        }
        a_adh = lo;
    }
    *limit = PT_PERF_LIMIT_ADHESION;
    return a_adh;
}

/* Best-gear (g < 0) or one-gear grade angle at v. */
double pt__perf_grade_angle(const pt_perf_ctx *c, double v, int g, int *gear_used, int32_t *limit)
{
    int g0 = g < 0 ? 0 : g, g1 = g < 0 ? c->ng - 1 : g;
    double best = -HUGE_VAL;
    for (int k = g0; k <= g1; ++k) {
        int32_t lim;
        double a = pt__perf_grade_force(c, v, pt__perf_force(c, k, v), &lim);
        if (a > best + 1e-12) { /* a tie keeps the lower gear */
            best = a;
            *gear_used = k;
            *limit = lim;
        }
    }
    return best;
}

static void grade_outputs(double a, int32_t lim, double *out_grade, double *out_angle)
{
    /* tan of an angle within (-pi/2, pi/2); nothing bounds it: 0, limit NONE */
    if (out_grade) *out_grade = lim == PT_PERF_LIMIT_NONE ? 0.0 : (a <= -0.5 * PT_PI ? -1e6 : tan(a));
    if (out_angle) *out_angle = a;
}

static pt_status check_speed(double v, const char *fn)
{
    if (!(v >= 0.0) || !isfinite(v))
        return pt__error(PT_E_RANGE, "%s: speed must be finite and >= 0", fn);
    return PT_OK;
}

static pt_status check_gear(const pt_perf_ctx *c, int32_t gear, bool allow0, const char *fn)
{
    if (gear < (allow0 ? 0 : 1) || gear > c->ng)
        return pt__error(PT_E_RANGE, "%s: gear %d outside [%d, %d]%s", fn, (int)gear, allow0 ? 0 : 1, c->ng,
                        allow0 ? " (0: best gear)" : "");
    return PT_OK;
}

pt_status pt_perf_grade_at(double *out_grade, double *out_angle_rad, int32_t *out_gear, int32_t *out_limit,
                           const pt_powertrain *p, pt_drive_mode mode, double speed, int32_t gear, int32_t flags)
{
    const char *fn = "pt_perf_grade_at";
    if (!out_grade) return pt__error(PT_E_INVALID_ARG, "%s: out_grade is NULL", fn);
    *out_grade = 0.0;
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, flags, fn);
    if (s == PT_OK) s = check_speed(speed, fn);
    if (s == PT_OK) s = check_gear(&c, gear, true, fn);
    if (s != PT_OK) return s;
    int used = 0;
    int32_t lim = 0;
    double a = pt__perf_grade_angle(&c, speed, gear - 1, &used, &lim);
    grade_outputs(a, lim, out_grade, out_angle_rad);
    if (out_gear) *out_gear = used + 1;
    if (out_limit) *out_limit = lim;
    return PT_OK;
}

/* Maximum over speed in gear g: scan, then golden section around the best. */
static double gear_max_grade(const pt_perf_ctx *c, int g, double *speed, int32_t *limit)
{
    double vl = c->vlim[g];
    if (!isfinite(vl)) vl = 1000.0;
    double hi = vl * (1.0 - 1e-12), best = -HUGE_VAL;
    int kb = 0;
    int32_t lim;
    for (int k = 0; k <= SCAN_GRADE; ++k) {
        double v = hi * k / SCAN_GRADE;
        double a = pt__perf_grade_force(c, v, pt__perf_force(c, g, v), &lim);
        if (a > best) {
            best = a;
            kb = k;
        }
    }
    double a0 = hi * (kb > 0 ? kb - 1 : 0) / SCAN_GRADE, b0 = hi * (kb < SCAN_GRADE ? kb + 1 : SCAN_GRADE) / SCAN_GRADE;
    const double r = 0.5 * (sqrt(5.0) - 1.0);
    double x1 = b0 - r * (b0 - a0), x2 = a0 + r * (b0 - a0);
    double f1 = pt__perf_grade_force(c, x1, pt__perf_force(c, g, x1), &lim);
    double f2 = pt__perf_grade_force(c, x2, pt__perf_force(c, g, x2), &lim);
    for (int it = 0; it < 60 && b0 - a0 > 1e-9; ++it) {
        if (f1 >= f2) {
            b0 = x2; x2 = x1; f2 = f1;
            x1 = b0 - r * (b0 - a0);
            f1 = pt__perf_grade_force(c, x1, pt__perf_force(c, g, x1), &lim);
        } else {
            a0 = x1; x1 = x2; f1 = f2;
            x2 = a0 + r * (b0 - a0);
            f2 = pt__perf_grade_force(c, x2, pt__perf_force(c, g, x2), &lim);
        }
    }
    double vb = hi * kb / SCAN_GRADE, xm = f1 >= f2 ? x1 : x2, fm = f1 >= f2 ? f1 : f2;
    if (fm > best) {
        best = fm;
        vb = xm;
    }
    *speed = vb;
    pt__perf_grade_force(c, vb, pt__perf_force(c, g, vb), limit);
    return best;
}

double pt__perf_max_grade_ctx(const pt_perf_ctx *c, double *speed, int *gear, int32_t *limit)
{
    double best = -HUGE_VAL;
    for (int g = 0; g < c->ng; ++g) {
        double v;
        int32_t lim;
        double a = gear_max_grade(c, g, &v, &lim);
        if (a > best + 1e-12) { /* a tie keeps the lower gear */
            best = a;
            *speed = v;
            *gear = g;
            *limit = lim;
        }
    }
    return best;
}

pt_status pt_perf_max_grade(double *out_grade, double *out_angle_rad, double *out_speed_m_s, int32_t *out_gear,
                            int32_t *out_limit, const pt_powertrain *p, pt_drive_mode mode, int32_t flags)
{
    const char *fn = "pt_perf_max_grade";
    if (!out_grade) return pt__error(PT_E_INVALID_ARG, "%s: out_grade is NULL", fn);
    *out_grade = 0.0;
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, flags, fn);
    if (s != PT_OK) return s;
    double v = 0.0;
    int g = 0;
    int32_t lim = 0;
    double a = pt__perf_max_grade_ctx(&c, &v, &g, &lim);
    grade_outputs(a, lim, out_grade, out_angle_rad);
    if (out_speed_m_s) *out_speed_m_s = v;
    if (out_gear) *out_gear = g + 1;
    if (out_limit) *out_limit = lim;
    return PT_OK;
}

/* ---- acceleration --------------------------------------------------------- */

/* 3-point Gauss-Legendre on [a, b] of dt = dv/acc and dx = v dv/acc in gear
 * g, n panels; returns false where acc <= 0. */
static bool integrate(const pt_perf_ctx *c, int g, double a, double b, int n, double *t, double *x)
{
    static const double xi[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};
    static const double wi[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
    double h = (b - a) / n;
    for (int k = 0; k < n; ++k) {
        double m = a + (k + 0.5) * h;
        for (int q = 0; q < 3; ++q) {
            double v = m + 0.5 * h * xi[q];
            double acc = pt__perf_accel(c, g, v);
            if (!(acc > 0.0)) return false;
            *t += 0.5 * h * wi[q] / acc;
            *x += 0.5 * h * wi[q] * v / acc;
        }
    }
    return true;
}

/* Coasting during a shift (no tractive force): dv/dt = -F_road/m_eq, RK4. */
static void coast(const pt_perf_ctx *c, int g, double dt_total, double *v, double *x)
{
    const int n = 16;
    double dt = dt_total / n;
    for (int k = 0; k < n; ++k) {
        double v0 = *v;
        double k1 = -pt__perf_road(c, v0) / c->meq[g];
        double k2 = -pt__perf_road(c, fmax(v0 + 0.5 * dt * k1, 0.0)) / c->meq[g];
        double k3 = -pt__perf_road(c, fmax(v0 + 0.5 * dt * k2, 0.0)) / c->meq[g];
        double k4 = -pt__perf_road(c, fmax(v0 + dt * k3, 0.0)) / c->meq[g];
        double v1 = v0 + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
        if (v1 < 0.0) v1 = 0.0;
        *x += 0.5 * (v0 + v1) * dt; /* trapezoid: O(dt^2) on a nearly linear speed */
        *v = v1;
    }
}

pt_status pt__perf_accel_ctx(const pt_perf_ctx *c, double from, double to, double shift_time, double *time,
                            double *dist, double *shifts, size_t cap, size_t *nshift)
{
    double t = 0.0, x = 0.0, v = from, span = to - from, h = span / SCAN_ACCEL;
    double acc;
    int g = best_gear_from(c, from, 0, &acc);
    size_t ns = 0;
    *time = 0.0;
    if (dist) *dist = 0.0;
    for (int guard = 0; guard < 4 * PT_GEARBOX_MAX_GEARS; ++guard) {
        /* end of this gear: the first speed where a higher gear accelerates more */
        double end = to;
        int next = g;
        for (double u = v + h;; u += h) {
            if (u > to) u = to;
            int b = best_gear_from(c, u, g, NULL);
            if (b != g) {
                double lo = u - h < v ? v : u - h, hi = u;
                for (int it = 0; it < 60 && hi - lo > 1e-12 * hi; ++it) {
                    double m = 0.5 * (lo + hi);
                    if (best_gear_from(c, m, g, NULL) != g) hi = m;
                    else lo = m;
                }
                end = hi;
                next = best_gear_from(c, hi, g, NULL);
                break;
            }
            if (u >= to) break;
        }
        int n = (int)ceil(PANELS * (end - v) / span);
        if (n < 2) n = 2;
        if (end > v && !integrate(c, g, v, end, n, &t, &x)) {
            /* find where the acceleration ends, for the message */
            double u = v, hi = end;
            for (int it = 0; it < 200 && hi - u > 1e-12 * hi; ++it) { /* last speed with acc > 0 */
                double m = 0.5 * (u + hi);
                if (pt__perf_accel(c, g, m) > 0.0) u = m;
                else hi = m;
            }
            char a[32], b[32];
            return pt__error(PT_E_INFEASIBLE,
                            "pt_perf_accel_time: no acceleration beyond %s km/h in %s mode (cannot reach %s km/h)",
                            pt__fmt_double(a, round(u * 3.6 * 100.0) / 100.0), pt__perf_mode_name(c->mode),
                            pt__fmt_double(b, round(to * 3.6 * 1e6) / 1e6));
        }
        if (next == g) break; /* reached `to` */
        if (shifts && ns < cap) shifts[ns] = end;
        ++ns;
        v = end;
        if (shift_time > 0.0) {
            coast(c, next, shift_time, &v, &x);
            t += shift_time;
        }
        g = next;
    }
    *time = t;
    if (dist) *dist = x;
    *nshift = ns;
    return PT_OK;
}

pt_status pt_perf_accel_time(double *out_time_s, double *out_distance_m, double *out_shift_speeds, size_t cap,
                             size_t *needed, const pt_powertrain *p, pt_drive_mode mode, double from, double to,
                             double shift_time_s, int32_t flags)
{
    const char *fn = "pt_perf_accel_time";
    char a[32], b[32];
    if (!out_time_s) return pt__error(PT_E_INVALID_ARG, "%s: out_time_s is NULL", fn);
    *out_time_s = 0.0;
    if (out_distance_m) *out_distance_m = 0.0;
    if (needed) *needed = 0;
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, flags, fn);
    if (s != PT_OK) return s;
    if (!(from >= 0.0) || !(to > from) || !isfinite(to))
        return pt__error(PT_E_RANGE, "%s: expected 0 <= from < to (finite), got from %s m/s, to %s m/s", fn,
                        pt__fmt_double(a, from), pt__fmt_double(b, to));
    if (!(shift_time_s >= 0.0 && shift_time_s <= 10.0))
        return pt__error(PT_E_RANGE, "%s: shift time must be in [0, 10] s, got %s", fn, pt__fmt_double(a, shift_time_s));
    size_t ns = 0;
    double d = 0.0;
    s = pt__perf_accel_ctx(&c, from, to, shift_time_s, out_time_s, &d, out_shift_speeds, cap, &ns);
    if (s != PT_OK) return s;
    if (out_distance_m) *out_distance_m = d;
    if (needed) *needed = ns;
    if (out_shift_speeds && cap < ns)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "%s: %zu shift speeds, room for %zu", fn, ns, cap);
    return PT_OK;
}

/* ---- equivalent mass, curves ------------------------------------------- */

pt_status pt_perf_equivalent_mass(double *out_kg, const pt_powertrain *p, pt_drive_mode mode, int32_t gear)
{
    const char *fn = "pt_perf_equivalent_mass";
    if (!out_kg) return pt__error(PT_E_INVALID_ARG, "%s: out_kg is NULL", fn);
    *out_kg = 0.0;
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, 0, fn);
    if (s == PT_OK) s = check_gear(&c, gear, false, fn);
    if (s != PT_OK) return s;
    *out_kg = c.meq[gear - 1];
    return PT_OK;
}

double pt__perf_vmax_all(const pt_perf_ctx *c)
{
    double vm = 0.0;
    for (int g = 0; g < c->ng; ++g) {
        double vl = isfinite(c->vlim[g]) ? c->vlim[g] : 1000.0;
        if (vl > vm) vm = vl;
    }
    return vm;
}

pt_status pt_perf_curve(double *out_speed, double *out_value, size_t cap, size_t *needed, const pt_powertrain *p,
                        pt_drive_mode mode, pt_perf_curve_kind kind, int32_t gear, int32_t points, int32_t flags)
{
    const char *fn = "pt_perf_curve";
    pt_perf_ctx c;
    pt_status s = pt__perf_ctx_init(&c, p, mode, flags, fn);
    if (s != PT_OK) return s;
    if (points < 2 || points > 100000)
        return pt__error(PT_E_RANGE, "%s: points must be in [2, 100000], got %d", fn, (int)points);
    if (needed) *needed = (size_t)points;
    if ((unsigned)kind > PT_PERF_CURVE_GRADE_ANGLE) return pt__error(PT_E_RANGE, "%s: unknown curve kind %d", fn, (int)kind);
    s = check_gear(&c, gear, true, fn);
    if (s != PT_OK) return s;
    if (cap < (size_t)points)
        return pt__error(PT_E_BUFFER_TOO_SMALL, "%s: %d points, room for %zu", fn, (int)points, cap);
    if (!out_speed || !out_value) return pt__error(PT_E_INVALID_ARG, "%s: output array is NULL", fn);
    int g = gear - 1;
    double vend = g >= 0 && isfinite(c.vlim[g]) ? c.vlim[g] : pt__perf_vmax_all(&c);
    double W = c.weight;
    for (int32_t k = 0; k < points; ++k) {
        double v = vend * k / (points - 1), y = 0.0;
        if (k == points - 1) v = vend * (1.0 - 1e-12); /* the speed limit itself is excluded */
        int used;
        int32_t lim;
        switch (kind) {
        case PT_PERF_CURVE_TRACTIVE_FORCE:
        case PT_PERF_CURVE_DYNAMIC_FACTOR:
            if (g >= 0) y = pt__perf_force(&c, g, v);
            else
                for (int q = 0; q < c.ng; ++q) y = fmax(y, pt__perf_force(&c, q, v));
            if (kind == PT_PERF_CURVE_DYNAMIC_FACTOR) y = (y - pt__vehicle_aero_n(c.v, v)) / W; /* paper 000 */
            break;
        case PT_PERF_CURVE_ROAD_LOAD: y = pt__perf_road(&c, v); break;
        case PT_PERF_CURVE_ACCELERATION:
            if (g >= 0) y = pt__perf_accel(&c, g, v);
            else best_gear_from(&c, v, 0, &y);
            break;
        case PT_PERF_CURVE_GRADE_ANGLE:
            y = pt__perf_grade_angle(&c, v, g, &used, &lim) * (180.0 / PT_PI);
            break;
        }
        out_speed[k] = vend * k / (points - 1);
        out_value[k] = y;
    }
    return PT_OK;
}
