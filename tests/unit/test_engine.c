/* Engine: map and Willans models against hand calculations (paper 001
 * eq. 3-5, paper 002 eq. 6-8), consistency of BSFC, efficiency and fuel
 * rate, the Willans fit, scaling laws, the optimal operating line, limits,
 * the JSON round trip and bad inputs with their exact messages. */
#include <stdlib.h>

#include "components/engine.h"
#include "pt_test.h"

#define PI 3.14159265358979323846

/* A small map: 3 speeds x 3 torques. */
static const char MAP3[] =
    "{\"type\":\"engine\",\"model\":\"map\",\"name\":\"test\",\"speed_rad_s\":[100,200,400],"
    "\"torque_nm\":[0,50,100],\"fuel_rate_g_s\":[[0.2,0.5,0.9],[0.4,1.0,1.8],[0.8,2.0,3.6]],"
    "\"max_torque_nm\":[80,100,90],\"closed_throttle_torque_nm\":[-10,-15,-25],\"fuel_lhv_j_g\":43000,"
    "\"fuel_density_g_l\":750,\"inertia_kg_m2\":0.1,\"stall_speed_rad_s\":50,\"min_running_speed_rad_s\":100";

/* Willans parameters used by the hand calculations (SI units). */
enum { NPAR = 7 };
static const double WP[NPAR] = {0.42, 0.004, -0.0002, 1e-8, 1e-10, 1.2e5, 800.0};
static const double W_VD = 0.002, W_S = 0.09, W_LHV = 42800.0;

static char *willans_json(const double *p, const char *extra)
{
    char *s = malloc(2048);
    snprintf(s, 2048,
             "{\"type\":\"engine\",\"model\":\"willans\",\"name\":\"w\",\"speed_rad_s\":[100,300,600],"
             "\"max_torque_nm\":[150,200,170],\"e00\":%.17g,\"e01_s_per_m\":%.17g,\"e02_s2_per_m2\":%.17g,"
             "\"e10_per_pa\":%.17g,\"e11_s_per_m_pa\":%.17g,\"p_mloss0_pa\":%.17g,\"p_mloss2_pa_s2_per_m2\":%.17g,"
             "\"cylinders\":4,\"stroke_m\":%.17g,\"displacement_m3\":%.17g,\"fuel_lhv_j_g\":%.17g,"
             "\"fuel_density_g_l\":835,\"inertia_kg_m2\":0.15%s}",
             p[0], p[1], p[2], p[3], p[4], p[5], p[6], W_S, W_VD, W_LHV, extra);
    return s;
}

static pt_engine *from_text(const char *head, const char *tail)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s%s", head, tail);
    pt_engine *e = NULL;
    CHECK_OK(pt_engine_new_from_json(&e, buf, strlen(buf)));
    return e;
}

static char *to_json(const pt_engine *e)
{
    size_t needed = 0;
    CHECK(pt_engine_to_json(NULL, 0, &needed, e) == PT_E_BUFFER_TOO_SMALL);
    char *s = malloc(needed);
    CHECK_OK(pt_engine_to_json(s, needed, NULL, e));
    return s;
}

/* ---- built-ins: bilinear fuel rate by hand ------------------------------ */

static void test_builtin_bilinear(void)
{
    pt_engine *e;
    double f;
    /* SI41 is given as BSFC (g/kWh); fuel = BSFC*T*w/3.6e6 at each node
     * (eq. 3, 4), then bilinear. Point (180 rad/s, 30 N*m): rows 149.2 and
     * 220.9 rad/s, columns 27.2 and 33.8 N*m; BSFC 387.4, 331.1 / 350.1, 294.3. */
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    {
        double w0 = 149.2, w1 = 220.9, t0 = 27.2, t1 = 33.8, w = 180.0, T = 30.0;
        double f00 = 387.4 * t0 * w0 / 3.6e6, f01 = 331.1 * t1 * w0 / 3.6e6;
        double f10 = 350.1 * t0 * w1 / 3.6e6, f11 = 294.3 * t1 * w1 / 3.6e6;
        double a = (w - w0) / (w1 - w0), b = (T - t0) / (t1 - t0);
        double hand = (1 - a) * ((1 - b) * f00 + b * f01) + a * ((1 - b) * f10 + b * f11);
        CHECK_OK(pt_engine_fuel_rate(&f, e, w, T));
        CHECK_REL(f, hand, 1e-12);
        /* a node reproduces the shared file's fuel_rate_g_s (6 digits) */
        CHECK_OK(pt_engine_fuel_rate(&f, e, 364.1, 54.2));
        CHECK_NEAR(f, 1.35892, 1e-6);
        /* the map has no zero-torque row: below the 6.8 N*m row the fuel falls
         * linearly to 0 at the drag torque (Willans closure), so a light
         * negative torque above the drag (part throttle) burns fuel; at and
         * below the drag the fuel is cut (the wheels drive the engine) */
        double f0, f68, fneg, drag;
        CHECK_OK(pt_engine_fuel_rate(&f0, e, 300.0, 0.0));
        CHECK_OK(pt_engine_fuel_rate(&f68, e, 300.0, 6.8));
        CHECK_OK(pt_engine_drag_torque(&drag, e, 300.0));
        CHECK(drag < -5.0);
        CHECK_REL(f0, f68 * (0.0 - drag) / (6.8 - drag), 1e-12);
        CHECK_OK(pt_engine_fuel_rate(&fneg, e, 300.0, -5.0));
        CHECK_REL(fneg, f68 * (-5.0 - drag) / (6.8 - drag), 1e-12);
        CHECK(fneg > 0.0 && fneg < f0);
        CHECK_OK(pt_engine_fuel_rate(&f, e, 300.0, drag));
        CHECK(f == 0.0); /* motoring: fuel cut at the drag torque */
    }
    pt_engine_free(e);

    /* CI60 as fuel rate (g/s). Point (200 rad/s, 50 N*m): rows 1900 and
     * 2000 rpm, columns 35 and 40 ft*lbf; values 0.722, 0.791 / 0.761, 0.836. */
    CHECK_OK(pt_engine_new_builtin(&e, "engine_ci60_mercedes_1p7l"));
    {
        double w0 = 198.967535, w1 = 209.43951, t0 = 47.451301, t1 = 54.230058, w = 200.0, T = 50.0;
        double a = (w - w0) / (w1 - w0), b = (T - t0) / (t1 - t0);
        double hand = (1 - a) * ((1 - b) * 0.722 + b * 0.791) + a * ((1 - b) * 0.761 + b * 0.836);
        CHECK_OK(pt_engine_fuel_rate(&f, e, w, T));
        CHECK_REL(f, hand, 1e-12);
        /* zero torque is a measured row: 0.28 g/s at 2000 rpm */
        CHECK_OK(pt_engine_fuel_rate(&f, e, 209.43951, 0.0));
        CHECK_NEAR(f, 0.28, 1e-15);
        /* above the grid's top torque (183.03) the last segment is extended:
         * at 2200 rpm (230.383461 rad/s) the top two values are 2.489, 2.58 */
        double fe;
        CHECK_OK(pt_engine_fuel_rate(&fe, e, 230.383461, 186.0));
        CHECK_REL(fe, 2.58 + (2.58 - 2.489) * (186.0 - 183.026445) / (183.026445 - 176.247688), 1e-9);
        /* 1000-1200 rpm is below the map: constant BSFC (fuel ~ speed) */
        double fl, fm;
        CHECK_OK(pt_engine_fuel_rate(&fl, e, 110.0, 40.0));
        CHECK_OK(pt_engine_fuel_rate(&fm, e, 125.663706, 40.0));
        CHECK_REL(fl, fm * 110.0 / 125.663706, 1e-12);
    }
    pt_engine_free(e);
}

/* ---- BSFC, efficiency and fuel rate agree ------------------------------- */

static void check_consistency(const char *name)
{
    pt_engine *e;
    CHECK_OK(pt_engine_new_builtin(&e, name));
    double lhv, wmin, wmax;
    CHECK_OK(pt_engine_properties(NULL, NULL, &lhv, NULL, NULL, e));
    CHECK_OK(pt_engine_speed_limits(NULL, &wmin, NULL, &wmax, e));
    double lo_eta = 1.0, hi_eta = 0.0;
    int n = 0;
    for (int i = 0; i <= 40; ++i) {
        double w = i == 40 ? wmax : wmin + (wmax - wmin) * i / 40.0, tm;
        CHECK_OK(pt_engine_max_torque(&tm, e, w));
        for (int j = 1; j <= 30; ++j) {
            double T = tm * j / 30.0, f, b, eta;
            CHECK_OK(pt_engine_fuel_rate(&f, e, w, T));
            CHECK_OK(pt_engine_bsfc(&b, e, w, T));
            CHECK_OK(pt_engine_efficiency(&eta, e, w, T));
            CHECK_REL(b * T * w / 3.6e6, f, 1e-12);      /* eq. 4 */
            CHECK_REL(eta * f * lhv, T * w, 1e-12);      /* eq. 5, general form */
            CHECK_REL(eta, 3.6e6 / (b * lhv), 1e-12);    /* eq. 5 with BSFC */
            if (eta < lo_eta) lo_eta = eta;
            if (eta > hi_eta) hi_eta = eta;
            ++n;
        }
    }
    CHECK(n == 41 * 30);
    CHECK(lo_eta > 0.0);
    CHECK(hi_eta < 0.5);
    printf("%s: efficiency over the feasible map in [%.4f, %.4f]\n", name, lo_eta, hi_eta);
    pt_engine_free(e);
}

static void test_eq5_constant(void)
{
    /* eq. 5: eta = 1/(BSFC * 0.0119531), i.e. LHV = 0.0119531 * 3.6e6 J/g */
    char tail[128];
    snprintf(tail, sizeof tail, ",\"fuel_lhv_j_g\":%.17g}", 0.0119531 * 3.6e6);
    char head[sizeof MAP3];
    memcpy(head, MAP3, sizeof MAP3);
    char *p = strstr(head, ",\"fuel_lhv_j_g\":43000");
    memmove(p, p + strlen(",\"fuel_lhv_j_g\":43000"), strlen(p + strlen(",\"fuel_lhv_j_g\":43000")) + 1);
    pt_engine *e = from_text(head, tail);
    double b, eta;
    CHECK_OK(pt_engine_bsfc(&b, e, 250.0, 60.0));
    CHECK_OK(pt_engine_efficiency(&eta, e, 250.0, 60.0));
    CHECK_REL(eta, 1.0 / (b * 0.0119531), 1e-12);
    pt_engine_free(e);
}

/* ---- Willans by hand ----------------------------------------------------- */

static double hand_willans_fuel(const double *p, double w, double T)
{
    double cm = W_S / PI * w;                     /* eq. 7 */
    double pme = 4.0 * PI * T / W_VD;             /* eq. 6 */
    double e0 = p[0] + p[1] * cm + p[2] * cm * cm; /* eq. 8 */
    double e1 = p[3] + p[4] * cm;
    double pml = p[5] + p[6] * cm * cm;
    double pma = e1 == 0.0 ? (pme + pml) / e0
                           : (e0 - sqrt(e0 * e0 - 4.0 * e1 * (pme + pml))) / (2.0 * e1); /* smaller root */
    return pma * W_VD * w / (4.0 * PI * W_LHV); /* eq. 6 for mdot */
}

static void test_willans_hand(void)
{
    char *js = willans_json(WP, "");
    pt_engine *e = NULL;
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    /* (300 rad/s, 100 N*m): c_m = 8.5944 m/s, p_me = 628.3 kPa, e0 = 0.43960,
     * e1 = 1.0859e-8 1/Pa, p_mloss = 179.09 kPa, p_ma = 1.92855 MPa,
     * mdot = p_ma V_d w / (4 pi LHV) = 2.1514 g/s. */
    double f;
    CHECK_OK(pt_engine_fuel_rate(&f, e, 300.0, 100.0));
    CHECK_REL(f, hand_willans_fuel(WP, 300.0, 100.0), 1e-10);
    CHECK_NEAR(f, 2.1514, 1e-4); /* the figures above, worked by hand */
    for (int i = 0; i < 5; ++i) {
        double w = 120.0 + 110.0 * i, T = 20.0 + 30.0 * i;
        CHECK_OK(pt_engine_fuel_rate(&f, e, w, T));
        CHECK_REL(f, hand_willans_fuel(WP, w, T), 1e-10);
    }
    /* drag torque: p_me = -p_mloss at zero fuel, T = -p_mloss V_d / (4 pi) */
    double d, cm = W_S / PI * 400.0;
    CHECK_OK(pt_engine_drag_torque(&d, e, 400.0));
    CHECK_REL(d, -(WP[5] + WP[6] * cm * cm) * W_VD / (4.0 * PI), 1e-12);
    CHECK_OK(pt_engine_fuel_rate(&f, e, 400.0, -1.0));
    CHECK_REL(f, hand_willans_fuel(WP, 400.0, -1.0), 1e-10); /* above the drag: part throttle, fuelled */
    CHECK(f > 0.0);
    CHECK_OK(pt_engine_fuel_rate(&f, e, 400.0, d));
    CHECK(f == 0.0); /* at the drag torque: p_ma = 0, the fuel cut */
    {
        /* the array form agrees exactly with the point form */
        double Wa[50], Ta[50], fa[50], fp;
        for (int k = 0; k < 50; ++k) {
            Wa[k] = 105.0 + 9.7 * k;
            Ta[k] = -20.0 + 3.3 * k;
        }
        CHECK_OK(pt_engine_fuel_rate_array(fa, e, Wa, Ta, 50));
        for (int k = 0; k < 50; ++k) {
            CHECK_OK(pt_engine_fuel_rate(&fp, e, Wa[k], Ta[k]));
            CHECK(fp == fa[k]);
        }
    }
    {
        /* refused points (evaluated after the loop): the point form's value
         * at the nearest envelope point, the first one's status and count */
        const double Wr[] = {300.0, 300.0, 1e4, 300.0, 300.0, 200.0}, Tr[] = {100.0, 1e4, 10.0, -1e4, 50.0, 10.0};
        double fr[6], fp;
        CHECK(pt_engine_fuel_rate_array(fr, e, Wr, Tr, 6) == PT_E_INFEASIBLE);
        CHECK(strstr(pt_last_error(), "point 1: torque") != NULL);
        CHECK(strstr(pt_last_error(), "(3 of 6 points outside") != NULL);
        for (int k = 0; k < 6; ++k) {
            pt_status s = pt_engine_fuel_rate(&fp, e, Wr[k], Tr[k]);
            CHECK((s == PT_OK) == (k == 0 || k == 4 || k == 5));
            CHECK(fp == fr[k]);
        }
    }
    pt_engine_free(e);

    /* "continue": eq. 8 down to zero fuel at the drag torque */
    js = willans_json(WP, ",\"motoring_fuel\":\"continue\"");
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    CHECK_OK(pt_engine_drag_torque(&d, e, 400.0));
    CHECK_OK(pt_engine_fuel_rate(&f, e, 400.0, d));
    CHECK_NEAR(f, 0.0, 1e-15);
    CHECK_OK(pt_engine_fuel_rate(&f, e, 400.0, d / 2.0));
    CHECK_REL(f, hand_willans_fuel(WP, 400.0, d / 2.0), 1e-10);
    CHECK(f > 0.0);
    pt_engine_free(e);

    /* e1 = 0: the Willans line, p_ma = (p_me + p_mloss)/e0 */
    const double lin[NPAR] = {0.4, 0.003, 0.0, 0.0, 0.0, 1.5e5, 500.0};
    js = willans_json(lin, "");
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    CHECK_OK(pt_engine_fuel_rate(&f, e, 250.0, 120.0));
    CHECK_REL(f, hand_willans_fuel(lin, 250.0, 120.0), 1e-12);
    pt_engine_free(e);
}

/* ---- the fit --------------------------------------------------------------- */

/* A map engine whose fuel-rate grid comes from the Willans model p. */
static pt_engine *map_from_willans(const double *p)
{
    enum { NW = 9, NT = 10 };
    char *buf = malloc(65536);
    size_t n = 0;
    n += (size_t)snprintf(buf + n, 65536 - n,
                          "{\"type\":\"engine\",\"model\":\"map\",\"displacement_m3\":%.17g,\"speed_rad_s\":[", W_VD);
    double w[NW], t[NT];
    for (int i = 0; i < NW; ++i) {
        w[i] = 110.0 + 60.0 * i;
        n += (size_t)snprintf(buf + n, 65536 - n, "%s%.17g", i ? "," : "", w[i]);
    }
    n += (size_t)snprintf(buf + n, 65536 - n, "],\"torque_nm\":[");
    for (int j = 0; j < NT; ++j) {
        t[j] = 20.0 * j;
        n += (size_t)snprintf(buf + n, 65536 - n, "%s%.17g", j ? "," : "", t[j]);
    }
    n += (size_t)snprintf(buf + n, 65536 - n, "],\"fuel_rate_g_s\":[");
    for (int i = 0; i < NW; ++i) {
        for (int j = 0; j < NT; ++j)
            n += (size_t)snprintf(buf + n, 65536 - n, "%s%.17g", j ? "," : (i ? "],[" : "["),
                                  hand_willans_fuel(p, w[i], t[j]));
    }
    n += (size_t)snprintf(buf + n, 65536 - n, "]],\"max_torque_nm\":[");
    for (int i = 0; i < NW; ++i) n += (size_t)snprintf(buf + n, 65536 - n, "%s%d", i ? "," : "", 150 + 3 * i);
    n += (size_t)snprintf(buf + n, 65536 - n, "],\"closed_throttle_torque_nm\":[");
    for (int i = 0; i < NW; ++i) n += (size_t)snprintf(buf + n, 65536 - n, "%s%d", i ? "," : "", -10 - 2 * i);
    snprintf(buf + n, 65536 - n, "],\"fuel_lhv_j_g\":%.17g,\"fuel_density_g_l\":835,\"inertia_kg_m2\":0.15}", W_LHV);
    pt_engine *e = NULL;
    CHECK_OK(pt_engine_new_from_json(&e, buf, strlen(buf)));
    free(buf);
    return e;
}

static void test_fit(void)
{
    /* exact recovery: the map is generated from a Willans engine */
    pt_engine *m = map_from_willans(WP), *w = NULL;
    double rms = -1, rel = -1, p[NPAR], s, r;
    int32_t z;
    CHECK_OK(pt_engine_fit_willans(&w, &rms, &rel, m, 0.0, W_S, 4));
    CHECK(rms >= 0.0 && rms < 1e-9);
    CHECK(rel < 1e-9);
    CHECK_OK(pt_engine_willans_parameters(p, &s, &r, &z, w));
    for (int k = 0; k < NPAR; ++k) CHECK_REL(p[k], WP[k], 1e-7);
    CHECK(s == W_S && z == 4);
    printf("fit of a Willans-generated map: rms %.3g g/s, relative %.3g\n", rms, rel);
    /* off the grid the fitted engine reproduces the generating model */
    double f;
    CHECK_OK(pt_engine_fuel_rate(&f, w, 333.0, 77.0));
    CHECK_REL(f, hand_willans_fuel(WP, 333.0, 77.0), 1e-7);
    pt_engine_free(w);
    CHECK_ERR(pt_engine_fit_willans(&w, NULL, NULL, m, 0.0, -1.0, 4), PT_E_RANGE,
              "pt_engine_fit_willans: stroke_m -1: expected a finite number > 0");
    CHECK(w == NULL);
    pt_engine_free(m);

    /* the CI60 map: stroke 84 mm, 4 cylinders assumed (OM668-like; not in
     * the source). The residual does not depend on the stroke. */
    CHECK_OK(pt_engine_new_builtin(&m, "engine_ci60_mercedes_1p7l"));
    double rms2, rel2;
    CHECK_OK(pt_engine_fit_willans(&w, &rms, &rel, m, 0.0, 0.084, 4));
    printf("Willans fit to CI60: rms %.4f g/s, relative %.4f\n", rms, rel);
    /* stated: RMS 0.0448 g/s, 2.29 % of the RMS fuel rate (hot steady-state map) */
    CHECK(rms > 0.043 && rms < 0.047);
    CHECK(rel > 0.021 && rel < 0.024);
    pt_engine *w2;
    CHECK_OK(pt_engine_fit_willans(&w2, &rms2, &rel2, m, 0.0, 0.07, 4));
    CHECK_REL(rms2, rms, 1e-6);
    pt_engine_free(w2);
    pt_engine_model mod;
    CHECK_OK(pt_engine_get_model(&mod, w));
    CHECK(mod == PT_ENGINE_WILLANS);
    CHECK_ERR(pt_engine_fit_willans(&w2, NULL, NULL, w, 0.0, 0.084, 4), PT_E_UNSUPPORTED,
              "pt_engine_fit_willans: engine \"FC_CI60_emis (Willans fit)\" is not a map engine");
    pt_engine_free(w);
    pt_engine_free(m);

    /* the SI41 map (transient data; 3 cylinders, stroke 77 mm assumed): a
     * physical model, stated residual 8.0 % (RMS 0.128 g/s) */
    CHECK_OK(pt_engine_new_builtin(&m, "engine_si41_geo_1l"));
    CHECK_OK(pt_engine_fit_willans(&w, &rms, &rel, m, 0.0, 0.077, 3));
    printf("Willans fit to SI41: rms %.4f g/s, relative %.4f\n", rms, rel);
    CHECK(rel > 0.075 && rel < 0.085);
    CHECK_OK(pt_engine_willans_parameters(p, NULL, NULL, NULL, w));
    CHECK(p[0] > 0.25 && p[0] < 0.45); /* e00: indicated efficiency of a gasoline engine */
    CHECK(p[5] > 0.5e5 && p[5] < 3e5);  /* p_mloss0: friction mean pressure of 0.5-3 bar */
    pt_engine_free(w);
    pt_engine_free(m);
}

/* ---- scaling ------------------------------------------------------------- */

static void test_scaling(void)
{
    pt_engine *e, *s;
    double P0, P1, w0, w1;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    CHECK_OK(pt_engine_rated_power(&P0, &w0, e));
    CHECK_NEAR(P0, 68.7 * 596.9, 1e-9); /* at the last node (segment slope too steep for an inner maximum) */
    CHECK_OK(pt_engine_scale_power(&s, e, 60000.0));
    CHECK_OK(pt_engine_rated_power(&P1, &w1, s));
    CHECK_REL(P1, 60000.0, 1e-12);
    CHECK(w1 == w0);
    double k = 60000.0 / P0;
    for (int i = 0; i < 6; ++i) {
        double w = 150.0 + 80.0 * i, T = 10.0 + 11.0 * i, b0, b1, e0, e1, t0, t1;
        CHECK_OK(pt_engine_bsfc(&b0, e, w, T));
        CHECK_OK(pt_engine_bsfc(&b1, s, w, k * T));
        CHECK_REL(b1, b0, 1e-12); /* same BSFC at the same normalised load */
        CHECK_OK(pt_engine_efficiency(&e0, e, w, T));
        CHECK_OK(pt_engine_efficiency(&e1, s, w, k * T));
        CHECK_REL(e1, e0, 1e-12);
        CHECK_OK(pt_engine_max_torque(&t0, e, w));
        CHECK_OK(pt_engine_max_torque(&t1, s, w));
        CHECK_REL(t1, k * t0, 1e-12);
    }
    pt_engine_free(s);
    CHECK_ERR(pt_engine_scale_power(&s, e, -5.0), PT_E_RANGE, "pt_engine_scale_power: power -5: expected a finite number > 0");
    /* a map by displacement, 1 L -> 2 L (k = 2): geometric similarity, BMEP
     * and BSFC kept at the same mean piston speed: speeds / k^(1/3), torque
     * x k, rated power x k^(2/3), inertia x k^(5/3) */
    CHECK_OK(pt_engine_scale_displacement(&s, e, 0.002));
    {
        double ks = cbrt(2.0), P2, w2, inert0, inert1, vd;
        CHECK_OK(pt_engine_rated_power(&P2, &w2, s));
        CHECK_REL(P2, P0 * pow(2.0, 2.0 / 3.0), 1e-12);
        CHECK_REL(w2, w0 / ks, 1e-12);
        CHECK_OK(pt_engine_properties(&inert0, NULL, NULL, NULL, NULL, e));
        CHECK_OK(pt_engine_properties(&inert1, NULL, NULL, NULL, &vd, s));
        CHECK_REL(inert1, inert0 * pow(2.0, 5.0 / 3.0), 1e-12);
        CHECK_REL(vd, 0.002, 1e-15);
        for (int i = 0; i < 6; ++i) {
            double w = 150.0 + 80.0 * i, T = 10.0 + 11.0 * i, b0, b1;
            CHECK_OK(pt_engine_bsfc(&b0, e, w, T));
            CHECK_OK(pt_engine_bsfc(&b1, s, w / ks, 2.0 * T));
            CHECK_REL(b1, b0, 1e-12);
        }
    }
    pt_engine_free(s);
    /* from JSON: a built-in with "scale" */
    {
        const char js[] = "{\"builtin\": \"engine_si41_geo_1l\", \"scale\": {\"displacement_l\": 2}}";
        double P2;
        CHECK_OK(pt_engine_new_from_json(&s, js, strlen(js)));
        CHECK_OK(pt_engine_rated_power(&P2, NULL, s));
        CHECK_REL(P2, P0 * pow(2.0, 2.0 / 3.0), 1e-12);
        pt_engine_free(s);
        const char jp[] = "{\"builtin\": \"engine_si41_geo_1l\", \"scale\": {\"power_w\": 60000}}";
        CHECK_OK(pt_engine_new_from_json(&s, jp, strlen(jp)));
        CHECK_OK(pt_engine_rated_power(&P2, NULL, s));
        CHECK_REL(P2, 60000.0, 1e-12);
        pt_engine_free(s);
        const char j2[] = "{\"builtin\": \"engine_si41_geo_1l\", \"scale\": {\"displacement_l\": 2, \"power_w\": 1}}";
        s = (pt_engine *)1;
        CHECK_ERR(pt_engine_new_from_json(&s, j2, strlen(j2)), PT_E_SCHEMA,
                  "/scale: give one of displacement_l, displacement_m3 or power_w");
        CHECK(s == NULL);
        const char j3[] = "{\"builtin\": \"engine_si41_geo_1l\", \"scale\": {\"displacement_litres\": 2}}";
        CHECK_ERR(pt_engine_new_from_json(&s, j3, strlen(j3)), PT_E_SCHEMA,
                  "/scale/displacement_litres: unknown key (expected one of: displacement_l, displacement_m3, power_w)");
    }
    pt_engine_free(e);
    {
        const char nod[] = "{\"builtin\": \"engine_si41_geo_1l\", \"displacement_l\": null}";
        CHECK_OK(pt_engine_new_from_json(&e, nod, strlen(nod)));
        CHECK_ERR(pt_engine_scale_displacement(&s, e, 0.002), PT_E_UNSUPPORTED,
                  "pt_engine_scale_displacement: map engine \"FC_SI41_emis\" has no displacement (give displacement_l, "
                  "or use pt_engine_scale_power)");
        pt_engine_free(e);
    }

    /* Willans: displacement x2 at constant bore-to-stroke */
    char *js = willans_json(WP, "");
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    double kv = 2.0, ks = cbrt(kv), r0, r1, st0, st1, i0, i1;
    CHECK_OK(pt_engine_scale_displacement(&s, e, W_VD * kv));
    double par[NPAR];
    CHECK_OK(pt_engine_willans_parameters(par, &st0, &r0, NULL, e));
    CHECK_OK(pt_engine_willans_parameters(par, &st1, &r1, NULL, s));
    for (int j = 0; j < NPAR; ++j) CHECK(par[j] == WP[j]); /* nondimensional parameters kept */
    CHECK_REL(r1, r0, 1e-12);
    CHECK_REL(st1, st0 * ks, 1e-12);
    CHECK_OK(pt_engine_properties(&i0, NULL, NULL, NULL, NULL, e));
    CHECK_OK(pt_engine_properties(&i1, NULL, NULL, NULL, NULL, s));
    CHECK_REL(i1, i0 * pow(kv, 5.0 / 3.0), 1e-12);
    for (int i = 0; i < 5; ++i) {
        double w = 150.0 + 90.0 * i, ws = w / ks, T = 30.0 + 20.0 * i, t0, t1, f0, f1, e0, e1;
        CHECK_OK(pt_engine_max_torque(&t0, e, w));
        CHECK_OK(pt_engine_max_torque(&t1, s, ws));
        CHECK_REL(t1, kv * t0, 1e-12); /* torque ~ displacement at the same c_m */
        CHECK_OK(pt_engine_fuel_rate(&f0, e, w, T));
        CHECK_OK(pt_engine_fuel_rate(&f1, s, ws, kv * T));
        CHECK_REL(f1, f0 * kv / ks, 1e-12); /* same p_ma, mdot ~ p_ma V_d w */
        CHECK_OK(pt_engine_efficiency(&e0, e, w, T));
        CHECK_OK(pt_engine_efficiency(&e1, s, ws, kv * T));
        CHECK_REL(e1, e0, 1e-12);
    }
    CHECK_OK(pt_engine_rated_power(&P0, NULL, e));
    CHECK_OK(pt_engine_rated_power(&P1, NULL, s));
    CHECK_REL(P1, P0 * kv / ks, 1e-12); /* power ~ V_d^(2/3) */
    pt_engine_free(s);
    /* scale_power on Willans goes through the displacement */
    CHECK_OK(pt_engine_scale_power(&s, e, 150000.0));
    CHECK_OK(pt_engine_rated_power(&P1, NULL, s));
    CHECK_REL(P1, 150000.0, 1e-12);
    pt_engine_free(s);
    /* bore-to-stroke x1.2 at the same displacement */
    CHECK_OK(pt_engine_scale_bore_to_stroke(&s, e, r0 * 1.2));
    CHECK_OK(pt_engine_willans_parameters(par, &st1, &r1, NULL, s));
    CHECK_REL(r1, r0 * 1.2, 1e-12);
    CHECK_REL(st1, st0 * pow(1.0 / 1.2, 2.0 / 3.0), 1e-12);
    double vd1, t0, t1;
    CHECK_OK(pt_engine_properties(NULL, NULL, NULL, NULL, &vd1, s));
    CHECK_REL(vd1, W_VD, 1e-15);
    CHECK_OK(pt_engine_max_torque(&t0, e, 300.0));
    CHECK_OK(pt_engine_max_torque(&t1, s, 300.0 * st0 / st1));
    CHECK_REL(t1, t0, 1e-12);
    pt_engine_free(s);
    pt_engine_free(e);
}

/* ---- optimal operating line ---------------------------------------------- */

/* fuel_monotone: the map's fuel rises with torque at every speed, so the
 * minimum fuel must rise with power (not so for SI41, whose 1000 rpm row
 * falls from 0.353 g/s at 27.2 N*m to 0.346 g/s at 33.8 N*m in the source). */
static void check_line(pt_engine *e, const char *name, int fuel_monotone)
{
    enum { N = PT_ENGINE_LINE_N, CHECKS = 20001 };
    double P[N], W[N], T[N], F[N], stall, wmin, wmax, w0;
    size_t needed;
    CHECK_ERR(pt_engine_optimal_line(P, W, T, F, 10, &needed, e), PT_E_BUFFER_TOO_SMALL,
              "pt_engine_optimal_line: capacity 10 is too small: 257 points");
    CHECK(needed == N);
    CHECK_OK(pt_engine_optimal_line(P, W, T, F, N, &needed, e));
    CHECK_OK(pt_engine_speed_limits(&stall, &wmin, NULL, &wmax, e));
    w0 = e->w.v[0];
    double lo = wmin > w0 ? wmin : w0;
    double worst = 0.0;
    int monotone = 1, fuel_up = 1;
    for (int k = 0; k < N; ++k) {
        if (k > 0 && !(P[k] > P[k - 1])) monotone = 0;
        if (k > 0 && !(F[k] >= F[k - 1])) fuel_up = 0;
        if (k > 0) CHECK_REL(T[k] * W[k], P[k], 1e-9);
        double tm;
        CHECK_OK(pt_engine_max_torque(&tm, e, W[k]));
        CHECK(T[k] <= tm * (1.0 + 1e-9) && W[k] >= lo && W[k] <= wmax);
        /* the rated point: its torque is the full load (the only feasible
         * point, up to the 1e-9 tolerance band, so it is not compared) */
        if (k == N - 1) CHECK_REL(T[k], tm, 1e-9);
        if (k == 0 || k % 8 != 0 || k == N - 1) continue;
        /* no feasible point of the same power burns less (grid of 20001 speeds) */
        double eta_line, f;
        CHECK_OK(pt_engine_efficiency(&eta_line, e, W[k], T[k]));
        for (int m = 0; m < CHECKS; ++m) {
            double w = m == CHECKS - 1 ? wmax : lo + (wmax - lo) * m / (CHECKS - 1), t = P[k] / w;
            if (pt_engine_fuel_rate(&f, e, w, t) != PT_OK) continue; /* beyond full load */
            double eta = P[k] / (f * e->lhv_j_g);
            if (eta - eta_line > worst) worst = eta - eta_line;
        }
    }
    CHECK(monotone);
    if (fuel_monotone) CHECK(fuel_up);
    CHECK(worst <= 1e-6 * 0.5); /* efficiency, absolute */
    printf("%s optimal line: largest efficiency gain found off the line %.2g\n", name, worst);
    /* the query interpolates between line points and meets the power */
    for (int i = 1; i < 40; ++i) {
        double p = e->rated_power_w * i / 40.3, w, t, f, tm;
        CHECK_OK(pt_engine_optimal_point(&w, &t, &f, e, p));
        CHECK_REL(w * t, p, 1e-12);
        CHECK_OK(pt_engine_max_torque(&tm, e, w));
        CHECK(t <= tm * (1.0 + 1e-9));
        int k = (int)(p / e->rated_power_w * (N - 1));
        if (fuel_monotone) CHECK(f >= F[k] * (1.0 - 1e-9)); /* fuel along the line is non-decreasing */
    }
    double w, t, f;
    CHECK_OK(pt_engine_optimal_point(&w, &t, &f, e, P[100]));
    CHECK(w == W[100]);
    CHECK_NEAR(t, T[100], 1e-12 * T[100]);
}

static void test_optimal_line(void)
{
    pt_engine *e;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    check_line(e, "SI41", 0);
    double w, t, f;
    CHECK_ERR(pt_engine_optimal_point(&w, &t, &f, e, 5e4), PT_E_INFEASIBLE,
              "engine: power 50000 W is above the rated power 41007.03 W");
    CHECK(w == e->line_w[PT_ENGINE_LINE_N - 1]);
    CHECK_ERR(pt_engine_optimal_point(&w, &t, &f, e, -1.0), PT_E_RANGE,
              "engine: power -1 W: expected a finite number >= 0");
    pt_engine_free(e);
    CHECK_OK(pt_engine_new_builtin(&e, "engine_ci60_mercedes_1p7l"));
    check_line(e, "CI60", 1);
    pt_engine_free(e);
    char *js = willans_json(WP, "");
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    check_line(e, "Willans", 1);
    pt_engine_free(e);
    /* the generic engines (Willans, coarser search grid of 128 speeds) */
    static const char *const generic[] = {"engine_generic_na_si", "engine_generic_turbo_si",
                                          "engine_generic_atkinson_si", "engine_generic_diesel"};
    for (size_t i = 0; i < 4; ++i) {
        CHECK_OK(pt_engine_new_builtin(&e, generic[i]));
        check_line(e, generic[i], 1);
        pt_engine_free(e);
    }
}

/* ---- limits ---------------------------------------------------------------- */

static void test_limits(void)
{
    pt_engine *e = from_text(MAP3, "}");
    double v;
    CHECK_ERR(pt_engine_fuel_rate(&v, e, 40.0, 10.0), PT_E_RANGE,
              "engine: speed 40 rad/s is below the stall speed 50 rad/s (the engine stops)");
    CHECK(isfinite(v) && v > 0.0);
    CHECK_ERR(pt_engine_fuel_rate(&v, e, 450.0, 10.0), PT_E_RANGE,
              "engine: speed 450 rad/s is above the maximum speed 400 rad/s");
    CHECK_ERR(pt_engine_fuel_rate(&v, e, 200.0, 120.0), PT_E_INFEASIBLE,
              "engine: torque 120 N*m is above the full-load torque 100 N*m at 200 rad/s");
    CHECK_NEAR(v, 1.8, 1e-15); /* the value at full load */
    CHECK_ERR(pt_engine_fuel_rate(&v, e, 200.0, -20.0), PT_E_INFEASIBLE,
              "engine: torque -20 N*m is below the closed-throttle torque -15 N*m at 200 rad/s");
    CHECK(v == 0.0);
    CHECK_ERR(pt_engine_fuel_rate(&v, e, NAN, 10.0), PT_E_RANGE, "engine: speed nan rad/s is not finite");
    CHECK(isfinite(v));
    CHECK_ERR(pt_engine_efficiency(&v, e, 200.0, INFINITY), PT_E_RANGE, "engine: torque inf N*m is not finite");
    CHECK(isfinite(v));
    CHECK_ERR(pt_engine_bsfc(&v, e, 200.0, 0.0), PT_E_RANGE, "engine: BSFC is undefined at torque 0 N*m (no brake power)");
    CHECK_ERR(pt_engine_max_torque(&v, e, 30.0), PT_E_RANGE,
              "engine: speed 30 rad/s is below the stall speed 50 rad/s (the engine stops)");
    CHECK(v == 80.0);
    CHECK_OK(pt_engine_efficiency(&v, e, 200.0, -5.0));
    CHECK(v == 0.0); /* no brake power */
    /* between stall and the map's first speed: constant BSFC */
    CHECK_OK(pt_engine_fuel_rate(&v, e, 60.0, 50.0));
    CHECK_NEAR(v, 0.5 * 60.0 / 100.0, 1e-15);
    /* full-load tolerance 1e-9 relative */
    CHECK_OK(pt_engine_fuel_rate(&v, e, 200.0, 100.0 * (1.0 + 5e-10)));
    /* arrays: every output written, status of the first point outside */
    const double W[] = {150.0, 450.0, 200.0, 30.0}, T[] = {10.0, 10.0, 10.0, 10.0};
    double out[4];
    CHECK_ERR(pt_engine_fuel_rate_array(out, e, W, T, 4), PT_E_RANGE,
              "engine: point 1: speed 450 rad/s is above the maximum speed 400 rad/s (2 of 4 points outside the operating envelope)");
    for (int k = 0; k < 4; ++k) CHECK(isfinite(out[k]) && out[k] > 0.0);
    double one;
    CHECK_OK(pt_engine_fuel_rate(&one, e, 200.0, 10.0));
    CHECK(out[2] == one);
    CHECK_ERR(pt_engine_max_torque_array(out, e, W, 4), PT_E_RANGE,
              "engine: point 1: speed 450 rad/s is above the maximum speed 400 rad/s (2 of 4 points outside the operating envelope)");
    CHECK(out[1] == 90.0 && out[3] == 80.0);
    const double Tb[] = {10.0, 0.0, 10.0, 10.0}, Wb[] = {150.0, 200.0, 200.0, 300.0};
    CHECK_ERR(pt_engine_bsfc_array(out, e, Wb, Tb, 4), PT_E_RANGE,
              "engine: point 1: BSFC is undefined at torque 0 N*m (no brake power) (1 of 4 points)");
    /* the array forms agree with the point forms everywhere */
    double Wa[64], Ta[64], fa[64], ba[64], ea[64], ta[64], da[64];
    for (int k = 0; k < 64; ++k) {
        Wa[k] = 100.0 + 4.7 * k;
        Ta[k] = -8.0 + 1.3 * k;
    }
    CHECK_OK(pt_engine_fuel_rate_array(fa, e, Wa, Ta, 64));
    CHECK_OK(pt_engine_efficiency_array(ea, e, Wa, Ta, 64));
    CHECK_OK(pt_engine_max_torque_array(ta, e, Wa, 64));
    CHECK_OK(pt_engine_drag_torque_array(da, e, Wa, 64));
    for (int k = 0; k < 64; ++k) {
        double f, x, t, d;
        CHECK_OK(pt_engine_fuel_rate(&f, e, Wa[k], Ta[k]));
        CHECK(f == fa[k]);
        CHECK_OK(pt_engine_efficiency(&x, e, Wa[k], Ta[k]));
        CHECK(x == ea[k]);
        CHECK_OK(pt_engine_max_torque(&t, e, Wa[k]));
        CHECK(t == ta[k]);
        CHECK_OK(pt_engine_drag_torque(&d, e, Wa[k]));
        CHECK(d == da[k]);
        Ta[k] = 5.0 + 1.1 * k;
    }
    CHECK_OK(pt_engine_bsfc_array(ba, e, Wa, Ta, 64));
    for (int k = 0; k < 64; ++k) {
        double b;
        CHECK_OK(pt_engine_bsfc(&b, e, Wa[k], Ta[k]));
        CHECK(b == ba[k]);
    }
    /* torque lag: tau 0.2 s, step 0.1 s */
    pt_engine_free(e);
    e = from_text(MAP3, ",\"torque_time_constant_s\":0.2,\"motoring_fuel\":\"continue\"}");
    CHECK_OK(pt_engine_torque_response(&v, e, 10.0, 60.0, 0.1));
    CHECK_REL(v, 60.0 - 50.0 * exp(-0.5), 1e-15);
    CHECK_ERR(pt_engine_torque_response(&v, e, 10.0, 60.0, -0.1), PT_E_RANGE,
              "engine: time step -0.1 s: expected a finite number >= 0");
    /* motoring "continue": the zero-load fuel below zero torque */
    double f0;
    CHECK_OK(pt_engine_fuel_rate(&v, e, 200.0, -10.0));
    CHECK_OK(pt_engine_fuel_rate(&f0, e, 200.0, 0.0));
    CHECK(v == f0 && v == 0.4);
    pt_engine_free(e);
    CHECK_ERR(pt_engine_fuel_rate(&v, NULL, 200.0, 0.0), PT_E_INVALID_ARG, "pt_engine_fuel_rate: engine is NULL");
    pt_engine_free(NULL);
}

/* ---- round trip -------------------------------------------------------------- */

static void round_trip(pt_engine *e)
{
    char *a = to_json(e);
    pt_engine *b = NULL;
    CHECK_OK(pt_engine_new_from_json(&b, a, strlen(a)));
    if (!b) {
        free(a);
        return;
    }
    char *c = to_json(b);
    CHECK(strcmp(a, c) == 0);
    double wmin, wmax;
    CHECK_OK(pt_engine_speed_limits(NULL, &wmin, NULL, &wmax, e));
    for (int i = 0; i <= 20; ++i) {
        double w = i == 20 ? wmax : wmin + (wmax - wmin) * i / 20.0, tm, f1, f2;
        CHECK_OK(pt_engine_max_torque(&tm, e, w));
        for (int j = -2; j <= 10; ++j) {
            double T = tm * j / 10.0;
            pt_status s1 = pt_engine_fuel_rate(&f1, e, w, T), s2 = pt_engine_fuel_rate(&f2, b, w, T);
            CHECK(s1 == s2);
            CHECK_NEAR(f1, f2, 1e-13 * fabs(f1));
        }
    }
    CHECK(memcmp(e->line_w, b->line_w, sizeof e->line_w) == 0);
    free(a);
    free(c);
    pt_engine_free(b);
}

static void test_round_trip(void)
{
    pt_engine *e, *s;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    round_trip(e);
    CHECK_OK(pt_engine_scale_power(&s, e, 55000.0));
    round_trip(s);
    pt_engine_free(s);
    pt_engine_free(e);
    CHECK_OK(pt_engine_new_builtin(&e, "engine_ci60_mercedes_1p7l"));
    round_trip(e);
    CHECK_OK(pt_engine_fit_willans(&s, NULL, NULL, e, 0.0, 0.084, 4));
    round_trip(s);
    pt_engine_free(s);
    pt_engine_free(e);
    char *js = willans_json(WP, ",\"idle_speed_rad_s\":120");
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    free(js);
    round_trip(e);
    CHECK_OK(pt_engine_scale_displacement(&s, e, 0.0031));
    round_trip(s);
    pt_engine_free(s);
    pt_engine_free(e);
    /* bore_to_stroke input gives the stroke: S = (4 V_d / (z pi r^2))^(1/3) */
    const char b2s[] = "{\"builtin\":\"engine_si41_geo_1l\",\"torque_time_constant_s\":0.3}";
    CHECK_OK(pt_engine_new_from_json(&e, b2s, strlen(b2s)));
    double tau;
    CHECK_OK(pt_engine_properties(NULL, &tau, NULL, NULL, NULL, e));
    CHECK(tau == 0.3);
    pt_engine_free(e);
}

static void test_geometry(void)
{
    double p[NPAR], s, r;
    char *js = willans_json(WP, "");
    /* replace stroke_m by bore_to_stroke 1.1 */
    char *k = strstr(js, "\"stroke_m\":");
    char *end = strchr(k, ',');
    char buf[2048];
    snprintf(buf, sizeof buf, "%.*s\"bore_to_stroke\":1.1%s", (int)(k - js), js, end);
    free(js);
    pt_engine *e;
    CHECK_OK(pt_engine_new_from_json(&e, buf, strlen(buf)));
    CHECK_OK(pt_engine_willans_parameters(p, &s, &r, NULL, e));
    CHECK_REL(s, cbrt(4.0 * W_VD / (4.0 * PI * 1.1 * 1.1)), 1e-15);
    CHECK_REL(r, 1.1, 1e-12);
    pt_engine_free(e);
}

/* ---- describe and bad inputs ---------------------------------------------- */

static void test_describe(void)
{
    char line[256];
    size_t needed = 0;
    CHECK(pt_builtin_text(NULL, 0, &needed, "engine", "engine_si41_geo_1l") == PT_E_BUFFER_TOO_SMALL);
    char *text = malloc(needed);
    CHECK_OK(pt_builtin_text(text, needed, NULL, "engine", "engine_si41_geo_1l"));
    CHECK_OK(pt_check_json(line, sizeof line, NULL, text, strlen(text)));
    CHECK(strcmp(line, "engine (map) \"FC_SI41_emis\": 41.0 kW at 5700 rpm (596.9 rad/s), peak 80.9 N·m at 3477 rpm, 998-5700 rpm "
                       "(104.5-596.9 rad/s), 1 L") == 0);
    free(text);
    char *js = willans_json(WP, "");
    CHECK_OK(pt_check_json(line, sizeof line, NULL, js, strlen(js)));
    CHECK(strncmp(line, "engine (willans) \"w\": ", 22) == 0 && strstr(line, ", 2 L, 4 cylinders, bore/stroke 0.934"));
    free(js);
}

static void bad(const char *tail, pt_status st, const char *msg)
{
    char buf[4096];
    snprintf(buf, sizeof buf, "%s%s", MAP3, tail);
    pt_engine *e = (pt_engine *)1;
    CHECK_ERR(pt_engine_new_from_json(&e, buf, strlen(buf)), st, msg);
    CHECK(e == NULL);
}

static void test_bad_inputs(void)
{
    bad(",\"fuel_lhv_j_g\":1}", PT_E_SCHEMA, "/fuel_lhv_j_g: duplicate key");
    bad(",\"idle_speed_rads\":100}", PT_E_SCHEMA, "/idle_speed_rads: unknown key (did you mean \"idle_speed_rad_s\"?)");
    bad(",\"max_speed_rad_s\":450}", PT_E_RANGE, "/max_speed_rad_s: expected a number <= 400 (the last speed_rad_s point), got 450");
    bad(",\"min_running_speed_rad_s\":40}", PT_E_SCHEMA, "/min_running_speed_rad_s: duplicate key");
    bad(",\"idle_speed_rad_s\":40}", PT_E_RANGE,
        "/idle_speed_rad_s: expected a number in [50, 400] (stall to maximum speed), got 40");
    bad(",\"motoring_fuel\":\"off\"}", PT_E_RANGE, "/motoring_fuel: expected one of \"cut\", \"continue\", got \"off\"");
    bad(",\"bsfc_g_kwh\":[[1,2,3],[1,2,3],[1,2,3]]}", PT_E_SCHEMA,
        "/bsfc_g_kwh: give either fuel_rate_g_s or bsfc_g_kwh, not both");
    bad(",\"stroke_m\":0.08}", PT_E_SCHEMA,
        "/stroke_m: unknown key (expected one of: type, model, name, fuel, fuel_lhv_j_g, fuel_density_g_l, "
        "inertia_kg_m2, torque_time_constant_s, speed_rad_s, max_torque_nm, torque_nm, fuel_rate_g_s, "
        "closed_throttle_torque_nm, stall_speed_rad_s, min_running_speed_rad_s, max_speed_rad_s, idle_speed_rad_s, "
        "motoring_fuel, scale)");
    pt_engine *e;
    const char lhv[] = "{\"type\":\"engine\",\"model\":\"map\",\"speed_rad_s\":[100,200],\"torque_nm\":[0,50],"
                       "\"fuel_rate_g_s\":[[0.05,0.1],[0.2,0.4]],\"max_torque_nm\":[50,50],"
                       "\"closed_throttle_torque_nm\":[-5,-5],\"fuel_lhv_j_g\":43000,\"fuel_density_g_l\":750,"
                       "\"inertia_kg_m2\":0.1,\"stall_speed_rad_s\":50,\"min_running_speed_rad_s\":100}";
    CHECK_ERR(pt_engine_new_from_json(&e, lhv, strlen(lhv)), PT_E_RANGE,
              "/fuel_rate_g_s/0/1: brake efficiency 1.16 >= 1 at 100 rad/s, 50 N*m (check the units and fuel_lhv_j_g 43000)");
    const char mt[] = "{\"type\":\"engine\",\"model\":\"map\",\"speed_rad_s\":[100,200],\"torque_nm\":[0,50],"
                      "\"fuel_rate_g_s\":[[0.1,0.9],[0.2,1.4]],\"max_torque_nm\":[50,56],"
                      "\"closed_throttle_torque_nm\":[-5,-5],\"fuel_lhv_j_g\":43000,\"fuel_density_g_l\":750,"
                      "\"inertia_kg_m2\":0.1,\"stall_speed_rad_s\":50,\"min_running_speed_rad_s\":100}";
    CHECK_ERR(pt_engine_new_from_json(&e, mt, strlen(mt)), PT_E_RANGE,
              "/max_torque_nm/1: expected a number <= 55 (10 % above the top of torque_nm), got 56");
    char *js = willans_json(WP, ",\"bore_to_stroke\":1");
    CHECK_ERR(pt_engine_new_from_json(&e, js, strlen(js)), PT_E_SCHEMA,
              "/bore_to_stroke: give either stroke_m or bore_to_stroke, not both");
    free(js);
    const double hot[NPAR] = {0.42, 0.004, -0.0002, 1e-7, 0.0, 1.2e5, 800.0};
    js = willans_json(hot, "");
    CHECK_ERR(pt_engine_new_from_json(&e, js, strlen(js)), PT_E_RANGE,
              "/max_torque_nm/0: full-load torque 150 N*m at 100 rad/s is above the Willans maximum 53.36348083135194 N*m (eq. 8 has no real root)");
    free(js);
    const double neg[NPAR] = {0.42, -0.05, 0.0, 1e-8, 0.0, 1.2e5, 800.0};
    js = willans_json(neg, "");
    CHECK_ERR(pt_engine_new_from_json(&e, js, strlen(js)), PT_E_RANGE,
              "/e00: e0(c_m) = e00 + e01 c_m + e02 c_m^2 must be > 0 over the speed range; it is -0.4394366926962348 at 600 rad/s");
    free(js);
    /* nested in a larger document (the powertrain layer): pointers carry the parent */
    const char nest[] = "{\"engine\":{\"builtin\":\"engine_si41_geo_1l\",\"max_speed_rad_s\":700}}";
    cJSON *doc = NULL;
    CHECK_OK(pt__json_parse(&doc, nest, strlen(nest)));
    CHECK_ERR(pt__engine_from_item(&e, cJSON_GetObjectItemCaseSensitive(doc, "engine"), "/engine"), PT_E_RANGE,
              "/engine/max_speed_rad_s: expected a number <= 596.9 (the last speed_rad_s point), got 700");
    cJSON_Delete(doc);
    CHECK_ERR(pt_engine_new_builtin(&e, "engine_nope"), PT_E_NOT_FOUND,
              "(root): no built-in engine named \"engine_nope\" (available: \"engine_ci60_mercedes_1p7l\", \"engine_generic_atkinson_si\", "
              "\"engine_generic_diesel\", \"engine_generic_na_si\", \"engine_generic_turbo_si\", \"engine_si41_geo_1l\")");
}

/* The example engine of paper 002 (examples/vehicles/engine_paper002_235kw.json,
 * scripts/make_paper002.py) against paper 002 Table 2, which gives the engine
 * of the optimal HF, the sweep's 50 % displacement point: P_e,max = 148 kW,
 * T_e,max = 960 N·m, w_e,max = 220 rad/s, B/S = 1.21; scaled as the study
 * scales it (pt_engine_scale_displacement, constant B/S). Tolerances: 1 % on
 * torque and power, 2 % on speed; and the 235 kW of the paper's vehicle. */
static void test_paper002_table2(void)
{
    pt_engine *e = NULL, *h = NULL;
    CHECK_OK(pt_engine_new_from_file(&e, PT_SOURCE_ROOT "/examples/vehicles/engine_paper002_235kw.json"));
    if (!e) return;
    double vd = 0, p = 0, wp = 0, stall, wmin, idle, wmax, par[NPAR], bs = 0;
    CHECK_OK(pt_engine_properties(NULL, NULL, NULL, NULL, &vd, e));
    CHECK_OK(pt_engine_rated_power(&p, &wp, e));
    CHECK_REL(p, 235e3, 0.01); /* paper 002 Sec. 2.1: a 235 kW ICE */
    CHECK_OK(pt_engine_scale_displacement(&h, e, 0.5 * vd));
    if (!h) {
        pt_engine_free(e);
        return;
    }
    CHECK_OK(pt_engine_speed_limits(&stall, &wmin, &idle, &wmax, h));
    CHECK_REL(wmax, 220.0, 0.02);
    double tpeak = 0;
    for (int i = 0; i <= 2000; ++i) {
        double w = stall + (wmax - stall) * i / 2000.0, t;
        CHECK_OK(pt_engine_max_torque(&t, h, w));
        if (t > tpeak) tpeak = t;
    }
    CHECK_REL(tpeak, 960.0, 0.01);
    CHECK_OK(pt_engine_rated_power(&p, &wp, h));
    CHECK_REL(p, 148e3, 0.01);
    CHECK_OK(pt_engine_willans_parameters(par, NULL, &bs, NULL, h));
    CHECK_REL(bs, 1.21, 1e-9);
    printf("paper 002 engine at 50 %% displacement: %.1f N·m peak, %.1f rad/s max, %.2f kW at %.1f rad/s, "
           "B/S %.3f (Table 2: 960 N·m, 220 rad/s, 148 kW, 1.21)\n", tpeak, wmax, p / 1e3, wp, bs);
    pt_engine_free(h);
    pt_engine_free(e);
}

int main(void)
{
    test_builtin_bilinear();
    check_consistency("engine_si41_geo_1l");
    check_consistency("engine_ci60_mercedes_1p7l");
    test_eq5_constant();
    test_willans_hand();
    test_fit();
    test_scaling();
    test_optimal_line();
    test_limits();
    test_round_trip();
    test_geometry();
    test_describe();
    test_bad_inputs();
    test_paper002_table2();
    return pt_test_done("engine");
}
