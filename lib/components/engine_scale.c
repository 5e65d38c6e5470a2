/* Engine scaling: by rated power (map: torque and fuel scaled at the same
 * speeds, paper 001 "scaled by various engine power"; Willans: through the
 * displacement), and the Willans scalings of paper 002 by displacement and
 * bore-to-stroke ratio at constant nondimensional parameters. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain/engine.h>

#include "components/engine.h"
#include "core/error.h"
#include "core/units.h"

static void scale_axis(pt_axis *a, double k)
{
    for (size_t i = 0; i < a->n; ++i) a->v[i] *= k;
    a->inv_step /= k; /* a uniform axis stays uniform */
}

static pt_status bad_value(const char *fn, const char *what, double x)
{
    char b[32];
    return pt__error(PT_E_RANGE, "%s: %s %s: expected a finite number > 0", fn, what, pt__fmt_double(b, x));
}

/* The end of every scaling: a scaled engine must pass everything its
 * constructor checks, so it is written to JSON and read back (the message
 * names the scaling and the key out of range). Takes c; *out on success. */
static pt_status finish_scaled(pt_engine **out, pt_engine *c, const char *fn)
{
    pt_status s = pt__engine_finish(c);
    size_t need = 0;
    char *text = NULL;
    if (s == PT_OK && pt_engine_to_json(NULL, 0, &need, c) == PT_E_BUFFER_TOO_SMALL)
        s = (text = malloc(need + 1)) ? PT_OK : pt__error(PT_E_NOMEM, "%s: out of memory", fn);
    if (s == PT_OK) s = pt_engine_to_json(text, need + 1, &need, c);
    pt_engine *back = NULL;
    if (s == PT_OK && pt_engine_new_from_json(&back, text, strlen(text)) != PT_OK) {
        char what[96];
        snprintf(what, sizeof what, "%s: the scaled engine", fn);
        s = pt__error_prefix(PT_E_RANGE, what);
    }
    pt_engine_free(back);
    free(text);
    if (s != PT_OK) {
        pt__engine_destroy(c);
        return s;
    }
    *out = c;
    return PT_OK;
}

/* A map's torque axis and drag times kt, its fuel rate times kf (a BSFC map
 * is converted again exactly as the constructor does, at the new nodes). */
static void scale_map(pt_engine *c, double kt, double kf)
{
    scale_axis(&c->t, kt);
    size_t nf = c->w.n * c->t.n;
    for (size_t i = 0; i < nf; ++i) c->fuel[i] *= kf;
    if (c->bsfc)
        for (size_t i = 0; i < c->w.n; ++i)
            for (size_t j = 0; j < c->t.n; ++j)
                c->fuel[i * c->t.n + j] = c->bsfc[i * c->t.n + j] * c->t.v[j] * c->w.v[i] / 3.6e6;
    for (size_t i = 0; i < c->w.n; ++i) c->drag[i] *= kt;
}

/* Geometric rescaling of either model: every length times ks (Willans:
 * the stroke), so every speed is divided by ks (same mean piston speed
 * c_m = S w / pi, eq. 7); torque times kt at the same c_m (a map: its torque
 * axis, full load and drag), inertia times ki. A map's fuel rate follows the
 * power at the same efficiency, times kt / ks (fuel'(w/ks, kt T) = kt/ks
 * fuel(w, T): BSFC kept at the same c_m and BMEP). */
static pt_status rescale(pt_engine **out, const pt_engine *e, double vd, double ks, double kt, double ki,
                         const char *fn)
{
    pt_engine *c = pt__engine_clone(e);
    if (!c) return pt__error(PT_E_NOMEM, "engine: out of memory");
    scale_axis(&c->w, 1.0 / ks);
    for (size_t i = 0; i < c->w.n; ++i) c->tmax[i] *= kt;
    c->stall_w /= ks;
    c->min_run_w /= ks;
    c->idle_w /= ks;
    c->max_w /= ks;
    if (c->max_w > pt__axis_hi(&c->w)) c->max_w = pt__axis_hi(&c->w); /* rounding */
    if (c->idle_w < c->stall_w) c->idle_w = c->stall_w;
    if (c->idle_w > c->max_w) c->idle_w = c->max_w;
    c->inertia_kg_m2 *= ki;
    c->displacement_m3 = vd;
    if (c->model == PT_ENGINE_WILLANS) {
        c->wl.stroke_m *= ks;
        c->wl.k_cm = c->wl.stroke_m / PT_PI;
        c->wl.k_p = 4.0 * PT_PI / vd;
    } else {
        scale_map(c, kt, kt / ks);
    }
    return finish_scaled(out, c, fn);
}

static double bore_to_stroke(const pt_engine *e)
{
    const pt_engine_willans *p = &e->wl;
    return sqrt(4.0 * e->displacement_m3 / ((double)p->cylinders * PT_PI * p->stroke_m)) / p->stroke_m;
}

pt_status pt_engine_scale_displacement(pt_engine **out, const pt_engine *e, double vd)
{
    static const char fn[] = "pt_engine_scale_displacement";
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", fn);
    *out = NULL;
    if (!e) return pt__error(PT_E_INVALID_ARG, "%s: engine is NULL", fn);
    if (e->model != PT_ENGINE_WILLANS && !(e->displacement_m3 > 0.0))
        return pt__error(PT_E_UNSUPPORTED,
                        "%s: map engine \"%s\" has no displacement (give displacement_l, or use pt_engine_scale_power)",
                        fn, e->name);
    if (!(vd > 0.0) || !isfinite(vd)) return bad_value(fn, "displacement_m3", vd);
    double kv = vd / e->displacement_m3;
    /* constant bore-to-stroke ratio and cylinder count (geometric
     * similarity, paper 002): every length times kv^(1/3); torque ~ V_d at
     * the same p_me (eq. 6) and c_m; inertia ~ mass * length^2 ~ kv^(5/3).
     * The same for a map: BMEP and BSFC kept at the same mean piston speed. */
    return rescale(out, e, vd, cbrt(kv), kv, pow(kv, 5.0 / 3.0), fn);
}

pt_status pt_engine_scale_bore_to_stroke(pt_engine **out, const pt_engine *e, double ratio)
{
    static const char fn[] = "pt_engine_scale_bore_to_stroke";
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", fn);
    *out = NULL;
    if (!e) return pt__error(PT_E_INVALID_ARG, "%s: engine is NULL", fn);
    if (e->model != PT_ENGINE_WILLANS)
        return pt__error(PT_E_UNSUPPORTED, "%s: engine \"%s\" is a map engine", fn, e->name);
    if (!(ratio > 0.0) || !isfinite(ratio)) return bad_value(fn, "bore-to-stroke ratio", ratio);
    /* V_d = z pi/4 r^2 S^3 fixed => S ~ r^(-2/3) */
    double stroke = e->wl.stroke_m * pow(bore_to_stroke(e) / ratio, 2.0 / 3.0);
    return rescale(out, e, e->displacement_m3, stroke / e->wl.stroke_m, 1.0, 1.0, fn);
}

pt_status pt_engine_scale_power(pt_engine **out, const pt_engine *e, double power)
{
    static const char fn[] = "pt_engine_scale_power";
    if (!out) return pt__error(PT_E_INVALID_ARG, "%s: out is NULL", fn);
    *out = NULL;
    if (!e) return pt__error(PT_E_INVALID_ARG, "%s: engine is NULL", fn);
    if (!(power > 0.0) || !isfinite(power)) return bad_value(fn, "power", power);
    double k = power / e->rated_power_w;
    if (e->model == PT_ENGINE_WILLANS) /* rated power ~ V_d^(2/3) at constant B/S */
        return pt_engine_scale_displacement(out, e, e->displacement_m3 * pow(k, 1.5));
    pt_engine *c = pt__engine_clone(e);
    if (!c) return pt__error(PT_E_NOMEM, "engine: out of memory");
    /* torque and fuel rate times k at the same speeds: fuel'(w, k T) =
     * k fuel(w, T), so BSFC'(w, k T) = BSFC(w, T) (bsfc_g_kwh kept as is) */
    scale_map(c, k, k);
    for (size_t i = 0; i < c->w.n; ++i) c->tmax[i] *= k;
    c->inertia_kg_m2 *= k;
    c->displacement_m3 *= k;
    return finish_scaled(out, c, fn);
}
