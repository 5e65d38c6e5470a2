/* Generic engines by technology ("model": "generic"): a Willans engine
 * (paper 002 eq. 4-8) per unit displacement, built from the rated power and
 * the displacement alone (cylinders and bore-to-stroke ratio optional).
 *
 * The model is the Willans line in mean effective pressures against the
 * mean piston speed (Guzzella & Sciarretta, Vehicle Propulsion Systems, 3rd
 * ed., sec. 3.2; Guzzella & Onder, Introduction to Modeling and Control of
 * Internal Combustion Engine Systems, 2nd ed., sec. 2.3):
 *     p_me = e p_ma - p_mloss(c_m),  p_mloss = p_0 + k_2 c_m^2,
 * with e the slope of the line and p_0 the losses at zero load: friction
 * (about 1 bar at low piston speed, G&S; Heywood, Internal Combustion Engine
 * Fundamentals, 1988, sec. 13.5: tfmep = 0.97 + 0.15 N + 0.05 N^2 bar, N in
 * 1000 rpm) plus, for throttled SI engines, the pumping work at light load.
 * The full-load curve is a normalised BMEP curve against the speed over the
 * rated speed, of the technology's level (NA SI 11-13 bar, turbo SI 18-22,
 * diesel 18-20, Atkinson 9.5-10.5); the rated speed follows from the rated
 * power, the displacement and the BMEP at the rated point,
 * w_r = 4 pi P / (V_d p_me,r) (eq. 6). Docs: docs/models.md "Generic
 * engines", with the peak and part-load efficiency of each technology. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "components/engine.h"
#include "core/error.h"
#include "core/units.h"

#define NSHAPE 7

typedef struct tech {
    const char *name, *fuel;
    double e00;       /* slope of the Willans line (-) */
    double e10;       /* its fall with the load, e1 of eq. 8 (1/Pa): knock-limited spark, enrichment */
    double pml0;      /* losses at zero load and c_m = 0: friction + part-load pumping (Pa) */
    double pml2;      /* friction growth with the piston speed (Pa s^2/m^2) */
    double pme_max;   /* peak full-load BMEP (Pa) */
    double x[NSHAPE]; /* speed / rated speed */
    double f[NSHAPE]; /* full-load BMEP / pme_max */
    double bore_to_stroke, idle_rpm, lhv_j_g, density_g_l;
} tech;

/* Willans parameters (docs/models.md "Generic engines"): p0 is friction
 * (about 1 bar, G&S; Heywood sec. 13.5) plus the throttled SI engine's
 * pumping work at zero load; because that falls with the load, the line's
 * slope e0 exceeds the indicated efficiency (~0.4); e1 brings the peak
 * efficiency into the published range. e0, e1, p0 of na_si and turbo_si
 * were chosen within those ranges on the HWFET results of EPA's 2022
 * development set (docs/validation-epa.md); atkinson_si and diesel from the
 * published ranges only.
 * Shapes: NA SI, a torque plateau near 60 % of the rated speed; turbo SI,
 * the low-end torque plateau from about 25 % of the rated speed (1500 rpm)
 * to 70 %; diesel, 35-65 %. Rated point at x = 1, maximum speed at 1.1 (SI)
 * and 1.1 (diesel, the governor's cut-off). Fuel: US certification gasoline
 * (Tier 2 E0, LHV 42.6 MJ/kg, 743 g/L) and diesel (LHV 42.8 MJ/kg, 835 g/L,
 * as ADVISOR's CI data). */
static const tech techs[] = {
    {"na_si", "gasoline", 0.48, 0.9e-8, 1.5e5, 800.0, 12.0e5,
     {0.15, 0.3, 0.45, 0.6, 0.8, 1.0, 1.1}, {0.80, 0.88, 0.95, 1.0, 0.98, 0.92, 0.82},
     0.9, 700.0, 43000.0, 743.0},
    {"turbo_si", "gasoline", 0.46, 0.7e-8, 1.8e5, 800.0, 21.0e5,
     {0.15, 0.25, 0.45, 0.7, 0.85, 1.0, 1.1}, {0.55, 0.95, 1.0, 1.0, 0.95, 0.86, 0.76},
     0.9, 700.0, 43000.0, 743.0},
    {"atkinson_si", "gasoline", 0.52, 0.8e-8, 1.9e5, 800.0, 10.0e5,
     {0.15, 0.3, 0.45, 0.6, 0.8, 1.0, 1.1}, {0.80, 0.88, 0.95, 1.0, 0.98, 0.92, 0.82},
     0.85, 700.0, 43000.0, 743.0},
    {"diesel", "diesel", 0.48, 0.3e-8, 1.4e5, 600.0, 19.0e5,
     {0.2, 0.35, 0.5, 0.65, 0.85, 1.0, 1.1}, {0.55, 1.0, 1.0, 1.0, 0.9, 0.8, 0.6},
     0.85, 800.0, 42800.0, 835.0},
};
#define NTECH (sizeof techs / sizeof techs[0])

/* Default cylinder count of a displacement (typical of today's cars). */
static int32_t default_cylinders(double vd_l)
{
    return vd_l <= 1.25 ? 3 : vd_l <= 2.7 ? 4 : vd_l <= 4.2 ? 6 : vd_l <= 6.8 ? 8 : 12;
}

pt_status pt__engine_generic_rated(double *out_w, double *out_stroke, size_t ti, double power, double vd,
                                  int32_t cylinders, double bore_to_stroke, const char *opath)
{
    char path[PT_JSON_PATH_MAX], b1[32], b2[32], b3[32];
    const tech *t = &techs[ti < NTECH ? ti : 0];
    double r = bore_to_stroke > 0.0 ? bore_to_stroke : t->bore_to_stroke;
    int32_t z = cylinders > 0 ? cylinders : default_cylinders(vd * 1000.0);
    /* V_d = z pi/4 B^2 S, B = r S  =>  S = (4 V_d / (z pi r^2))^(1/3) */
    double stroke = cbrt(4.0 * vd / ((double)z * PT_PI * r * r));
    /* rated speed from P = T w, T = p_me V_d / (4 pi) (eq. 6) */
    double pme_r = t->pme_max * t->f[NSHAPE - 2], wr = 4.0 * PT_PI * power / (vd * pme_r);
    double cm_r = stroke * wr / PT_PI; /* eq. 7 */
    if (out_w) *out_w = wr;
    if (out_stroke) *out_stroke = stroke;
    if (cm_r < 6.0 || cm_r > 30.0)
        return pt__error(PT_E_RANGE,
                        "%s: %s W from %s L needs a mean piston speed of %s m/s at the rated point of a %s engine "
                        "(BMEP %s bar); expected 6 to 30 m/s (choose another technology or check the units)",
                        pt__json_path(path, opath, "rated_power_w"), pt__fmt_double(b1, power),
                        pt__fmt_double(b2, vd * 1000.0), pt__fmt_double(b3, round(cm_r * 10.0) / 10.0), t->name,
                        pt__fmt_double((char[32]){0}, pme_r / 1e5));
    return PT_OK;
}

pt_status pt__engine_generic_read(pt_engine *e, pt_jobj *o, double *idle_default)
{
    char path[PT_JSON_PATH_MAX];
    const char *names[NTECH];
    for (size_t i = 0; i < NTECH; ++i) names[i] = techs[i].name;
    int ti = 0;
    double power, r;
    pt_status s = pt__jenum(o, "technology", names, (int)NTECH, &ti);
    const tech *t = &techs[ti];
    if (s == PT_OK) s = pt__jnum(o, "rated_power_w", PT_IN_OC(0.0, 2e6), &power);
    if (s == PT_OK) s = pt__engine_read_displacement(e, o, true);
    if (s != PT_OK) return s;
    double vd = e->displacement_m3;
    pt_engine_willans *p = &e->wl;
    s = pt__jint_opt(o, "cylinders", 1, 32, default_cylinders(vd * 1000.0), &p->cylinders);
    if (s == PT_OK) s = pt__jnum_opt(o, "bore_to_stroke", PT_IN(0.5, 1.5), t->bore_to_stroke, &r);
    if (s == PT_OK) s = pt__jnum_opt(o, "fuel_lhv_j_g", PT_IN_OC(0.0, 2e5), t->lhv_j_g, &e->lhv_j_g);
    if (s == PT_OK) s = pt__jnum_opt(o, "fuel_density_g_l", PT_IN_OC(0.0, 2e4), t->density_g_l, &e->density_g_l);
    /* rotating parts and flywheel, about 0.08 kg m^2 per litre (a 2 L
     * four-cylinder with its flywheel: 0.15-0.2 kg m^2) */
    if (s == PT_OK) s = pt__jnum_opt(o, "inertia_kg_m2", PT_IN(0.0, PT_INERTIA_MAX), 80.0 * vd, &e->inertia_kg_m2);
    if (s == PT_OK) s = pt__jnum_opt(o, "torque_time_constant_s", PT_GE(0.0), 0.0, &e->tau_s);
    if (s != PT_OK) return s;
    if (!e->fuel_name[0]) {
        char *f = realloc(e->fuel_name, strlen(t->fuel) + 1);
        if (!f) return pt__error(PT_E_NOMEM, "engine: out of memory");
        e->fuel_name = strcpy(f, t->fuel);
    }
    /* the technology's Willans parameters, or the document's */
    s = pt__jnum_opt(o, "e00", PT_IN_OC(0.0, 1.0), t->e00, &p->e00);
    if (s == PT_OK) s = pt__jnum_opt(o, "p_mloss0_pa", PT_GE(0.0), t->pml0, &p->pml0);
    if (s == PT_OK) s = pt__jnum_opt(o, "p_mloss2_pa_s2_per_m2", PT_ANY, t->pml2, &p->pml2);
    if (s == PT_OK) s = pt__jnum_opt(o, "e10_per_pa", PT_ANY, t->e10, &p->e10);
    if (s != PT_OK) return s;
    double wr;
    s = pt__engine_generic_rated(&wr, &p->stroke_m, ti, power, vd, p->cylinders, r, o->path);
    if (s != PT_OK) return s;
    /* full-load curve: 500 rpm (the default stall speed, the first point's
     * BMEP held) and the shape's points above it */
    double w0 = pt__rpm_to_rad_s(500.0), wv[NSHAPE + 1], tv[NSHAPE + 1];
    size_t n = 0;
    wv[n] = w0;
    tv[n++] = t->f[0] * t->pme_max * vd / (4.0 * PT_PI);
    for (size_t i = 0; i < NSHAPE; ++i) {
        if (t->x[i] * wr <= w0 * 1.01) continue;
        wv[n] = t->x[i] * wr;
        tv[n++] = t->f[i] * t->pme_max * vd / (4.0 * PT_PI);
    }
    s = pt__axis_init(&e->w, wv, n, pt__json_path(path, o->path, "rated_power_w"));
    if (s != PT_OK) return s;
    e->tmax = malloc(n * sizeof *e->tmax);
    if (!e->tmax) return pt__error(PT_E_NOMEM, "engine: out of memory");
    memcpy(e->tmax, tv, n * sizeof *tv);
    *idle_default = pt__rpm_to_rad_s(t->idle_rpm);
    return PT_OK;
}

const char *pt__engine_generic_technology(size_t i) { return i < NTECH ? techs[i].name : NULL; }
