/* The engine's thermal state (lib/components/engine_thermal.c) and its use
 * by the backward simulation and the FTP-75 (backward.h): the heat balance
 * against its exact exponential and linear solutions, energy closure
 * (in = stored + ambient + radiator), the oil's viscosity line through its
 * two data points, the cold fuel of a Willans engine by hand, the limits
 * (a start at the thermostat temperature is bit-identical to a hot run; a
 * longer soak gives a colder bag 3; an endless soak makes bag 3 bag 1),
 * EPA's weighting recomputed from the bags, and bad inputs with their exact
 * messages. Tolerances at each check. */
#include <stdbool.h>
#include <stdlib.h>

#include "components/engine.h"
#include "components/engine_thermal.h"
#include "pt_test.h"

#define PI 3.14159265358979323846

#ifndef PT_SOURCE_ROOT
#error "PT_SOURCE_ROOT must name the source tree"
#endif

/* A Willans engine with a constant indicated efficiency e0 (e1 = 0): its
 * fuel is linear in torque, mdot = (T + T_loss) w / (e0 LHV). */
static const double E0 = 0.40, PML0 = 1.0e5, PML2 = 500.0, VD = 0.002, STROKE = 0.09, LHV = 43000.0;

static pt_engine *willans_engine(void)
{
    char js[2048];
    snprintf(js, sizeof js,
             "{\"type\":\"engine\",\"model\":\"willans\",\"name\":\"w\",\"speed_rad_s\":[100,300,600],"
             "\"max_torque_nm\":[150,200,170],\"e00\":%.17g,\"e01_s_per_m\":0,\"e02_s2_per_m2\":0,"
             "\"e10_per_pa\":0,\"e11_s_per_m_pa\":0,\"p_mloss0_pa\":%.17g,\"p_mloss2_pa_s2_per_m2\":%.17g,"
             "\"cylinders\":4,\"stroke_m\":%.17g,\"displacement_m3\":%.17g,\"fuel_lhv_j_g\":%.17g,"
             "\"fuel_density_g_l\":745,\"inertia_kg_m2\":0.15}",
             E0, PML0, PML2, STROKE, VD, LHV);
    pt_engine *e = NULL;
    CHECK_OK(pt_engine_new_from_json(&e, js, strlen(js)));
    return e;
}

static void model_of(pt_thermal_model *m, pt_engine *e, double c, double ua, double t_open)
{
    pt_engine_thermal t;
    pt__engine_thermal_defaults(&t);
    t.heat_capacity_j_k = c;
    t.ambient_ua_w_k = ua;
    t.thermostat_c = t_open;
    pt__thermal_prepare(m, &t, e);
}

/* C dT/dt = q - UA (T - Ta) from T0 = Ta: T(t) = Ta + q/UA (1 - exp(-t UA/C)),
 * in one interval or in 300 of 1 s (the exact solution composes); with UA
 * -> 0 the linear warm-up T0 + q t / C. */
static void ode_by_hand(void)
{
    pt_engine *e = willans_engine();
    pt_thermal_model m;
    model_of(&m, e, 80e3, 20.0, 130.0);
    double q = 5000.0, ta = 25.0, t = 300.0;
    double hand = ta + q / 20.0 * (1.0 - exp(-t * 20.0 / 80e3));
    double one = ta, many = ta;
    pt_thermal_flows f1 = {0}, fn = {0};
    pt__thermal_step(&m, q, ta, t, pt__thermal_decay(&m, t), &one, &f1);
    for (int k = 0; k < 300; ++k) pt__thermal_step(&m, q, ta, 1.0, pt__thermal_decay(&m, 1.0), &many, &fn);
    CHECK_NEAR(one, hand, 1e-9);
    CHECK_NEAR(many, hand, 1e-9);
    /* energy: in = stored + ambient (no radiator below the thermostat) */
    CHECK_NEAR(f1.in, q * t, 1e-6);
    CHECK_NEAR(f1.stored, 80e3 * (hand - ta), 1e-4);
    CHECK(f1.radiator == 0.0);
    CHECK_NEAR(fn.in - fn.stored - fn.ambient - fn.radiator, 0.0, 1e-6);
    CHECK_REL(fn.ambient, q * t - 80e3 * (hand - ta), 1e-9);
    /* linear limit: UA = 1e-6 W/K */
    model_of(&m, e, 80e3, 1e-6, 130.0);
    double lin = 20.0;
    pt__thermal_step(&m, q, 20.0, 600.0, pt__thermal_decay(&m, 600.0), &lin, NULL);
    CHECK_NEAR(lin, 20.0 + q * 600.0 / 80e3, 1e-6);
    /* soak: engine off, T - Ta decays by exp(-t UA / C) */
    model_of(&m, e, 80e3, 20.0, 90.0);
    double soak = 90.0;
    pt__thermal_step(&m, 0.0, 25.0, 600.0, pt__thermal_decay(&m, 600.0), &soak, NULL);
    CHECK_NEAR(soak, 25.0 + 65.0 * exp(-600.0 * 20.0 / 80e3), 1e-9);
    pt_engine_free(e);
}

/* The thermostat: T is held at T_open, the radiator takes the excess, and
 * heat in = stored + ambient + radiator to rounding. */
static void thermostat_and_closure(void)
{
    pt_engine *e = willans_engine();
    pt_thermal_model m;
    model_of(&m, e, 50e3, 15.0, 90.0);
    double T = 20.0;
    pt_thermal_flows f = {0};
    double opened = -1.0;
    for (int k = 0; k < 3000; ++k) {
        double q = 4000.0 + 2000.0 * sin(0.01 * k); /* a varying heat input above the loss at 90 C (1050 W) */
        pt__thermal_step(&m, q, 20.0, 1.0, pt__thermal_decay(&m, 1.0), &T, &f);
        if (opened < 0.0 && T >= 90.0) opened = k + 1.0;
        CHECK(T <= 90.0);
    }
    CHECK(T == 90.0);
    CHECK(opened > 0.0);
    CHECK(f.radiator > 0.0);
    CHECK_NEAR(f.stored, 50e3 * (90.0 - 20.0), 1e-6);
    CHECK_NEAR(f.in - f.stored - f.ambient - f.radiator, 0.0, 1e-9 * f.in);
    /* a warm-up time by hand for constant q: t = C/UA ln((T_eq - T0)/(T_eq - T_open)) */
    double q = 5000.0, teq = 20.0 + q / 15.0, t_hand = 50e3 / 15.0 * log((teq - 20.0) / (teq - 90.0));
    T = 20.0;
    int k = 0;
    while (T < 90.0 && k < 100000) {
        pt__thermal_step(&m, q, 20.0, 1.0, pt__thermal_decay(&m, 1.0), &T, NULL);
        ++k;
    }
    CHECK(fabs(k - t_hand) <= 1.0); /* reached within the 1 s step holding t_hand */
    pt_engine_free(e);
}

/* ASTM D341: the line passes through the oil's two points, so with the
 * thermostat at 100 C, phi(40) = (kv40 / kv100)^n; phi falls with T and is
 * exactly 1 at and above T_open. */
static void friction_factor(void)
{
    pt_engine *e = willans_engine();
    pt_thermal_model m;
    model_of(&m, e, 0.0, 0.0, 100.0);
    CHECK_NEAR(pt__thermal_friction_factor(&m, 40.0), pow(44.0 / 8.6, 0.24), 1e-12);
    CHECK(pt__thermal_friction_factor(&m, 100.0) == 1.0);
    CHECK(pt__thermal_friction_factor(&m, 120.0) == 1.0);
    double prev = 1e300;
    for (double T = -40.0; T < 100.0; T += 5.0) {
        double phi = pt__thermal_friction_factor(&m, T);
        CHECK(phi > 1.0 && phi < prev);
        prev = phi;
    }
    /* the default 90 C thermostat: 25 C gives phi = 1.63 (hand: Walther line through 44 and 8.6 mm^2/s) */
    model_of(&m, e, 0.0, 0.0, 90.0);
    CHECK_NEAR(pt__thermal_friction_factor(&m, 25.0), 1.634, 0.002);
    /* defaults by displacement: C = 40 kJ/K and UA = 9 W/K per litre */
    CHECK_NEAR(m.c_j_k, 40e3 * 2.0, 1e-9);
    CHECK_NEAR(m.ua_w_k, 9.0 * 2.0, 1e-12);
    pt_engine_free(e);
}

/* Cold fuel of the linear Willans engine by hand: dT = T_loss (phi - 1),
 * T_loss = p_mloss(c_m) V_d / (4 pi); d mdot = dT w / (e0 LHV). */
static void cold_fuel_by_hand(void)
{
    pt_engine *e = willans_engine();
    pt_thermal_model m;
    model_of(&m, e, 0.0, 0.0, 90.0);
    double w = 250.0, T = 40.0, temp = 30.0;
    double cm = STROKE / PI * w, tloss = (PML0 + PML2 * cm * cm) * VD / (4.0 * PI);
    double phi = pt__thermal_friction_factor(&m, temp);
    double hot = 0.0;
    CHECK_OK(pt_engine_fuel_rate(&hot, e, w, T));
    CHECK_REL(hot, (T + tloss) * w / (E0 * LHV), 1e-12);
    double extra = pt__thermal_extra_fuel(&m, e, temp, w, T, hot);
    CHECK_REL(extra, tloss * (phi - 1.0) * w / (E0 * LHV), 1e-9);
    CHECK(pt__thermal_extra_fuel(&m, e, 90.0, w, T, hot) == 0.0); /* warm */
    CHECK(pt__thermal_extra_fuel(&m, e, temp, w, -tloss, 0.0) == 0.0); /* fuel cut-off */
    /* heat in: the coolant share of the fuel power, and motoring work when driven */
    CHECK_NEAR(pt__thermal_heat_in(&m, true, w, T, hot), 0.30 * hot * LHV, 1e-9);
    CHECK_NEAR(pt__thermal_heat_in(&m, true, w, -10.0, 0.0), 10.0 * w, 1e-9);
    CHECK(pt__thermal_heat_in(&m, false, w, T, hot) == 0.0);
    pt_engine_free(e);
}

/* ---- through the backward simulation -------------------------------------- */

/* The test conventional car's document with `control` (", \"control\": ...")
 * added before its last brace, into full (9000 bytes). */
static const char *conventional_doc(char *full, const char *control)
{
    char path[1024], doc[8192];
    snprintf(path, sizeof path, "%s/tests/data/powertrains/conventional_simple.json", PT_SOURCE_ROOT);
    FILE *f = fopen(path, "rb");
    CHECK(f != NULL);
    size_t n = f ? fread(doc, 1, sizeof doc - 1, f) : 0;
    if (f) fclose(f);
    doc[n] = 0;
    char *end = strrchr(doc, '}');
    if (end) *end = 0;
    snprintf(full, 9000, "%s%s}", doc, control ? control : "");
    return full;
}

static pt_powertrain *conventional(const char *control)
{
    char full[9000];
    conventional_doc(full, control);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p, full, strlen(full)));
    return p;
}

static double fig(const pt_backward *s, pt_backward_figure_id f)
{
    double v = -1e300;
    CHECK_OK(pt_backward_figure(&v, s, f));
    return v;
}

static double ftp(const pt_backward *s, pt_backward_ftp_id f)
{
    double v = -1e300;
    CHECK_OK(pt_backward_ftp_figure(&v, s, f));
    return v;
}

static double *chan(const pt_backward *s, pt_backward_channel_id c, size_t *n)
{
    size_t needed = 0;
    pt_backward_channel(NULL, 0, &needed, s, c);
    double *v = malloc((needed ? needed : 1) * sizeof *v);
    CHECK_OK(pt_backward_channel(v, needed, &needed, s, c));
    *n = needed;
    return v;
}

/* A start at the thermostat temperature is the hot run, bit for bit; a cold
 * start costs fuel equal to the cold-fuel figure, closes its audit and its
 * heat balance, and warms to the thermostat. */
static void backward_limits(void)
{
    pt_powertrain *p = conventional(NULL);
    pt_cycle *cy = NULL;
    CHECK_OK(pt_cycle_new_builtin(&cy, "UDDS"));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0));
    double hot = fig(s, PT_BWF_FUEL_G);
    size_t n = 0, n2 = 0;
    double *f_hot = chan(s, PT_BW_FUEL_RATE, &n);
    CHECK(fig(s, PT_BWF_ENGINE_TEMP_INITIAL_C) == 90.0 && fig(s, PT_BWF_ENGINE_WARMUP_S) == 0.0);
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_THERMAL, 1.0));
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_TEMP_INITIAL_C, 90.0));
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0));
    CHECK(fig(s, PT_BWF_FUEL_G) == hot);
    double *f_warm = chan(s, PT_BW_FUEL_RATE, &n2);
    double *temp = chan(s, PT_BW_ENGINE_TEMP, &n2);
    bool same = n == n2;
    for (size_t k = 0; same && k < n; ++k) same = f_warm[k] == f_hot[k] && temp[k] == 90.0;
    CHECK(same);
    CHECK(fig(s, PT_BWF_ENGINE_COLD_FUEL_G) == 0.0);
    free(f_warm);
    free(temp);
    /* cold start at 20 C */
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_TEMP_INITIAL_C, 20.0));
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0));
    double cold = fig(s, PT_BWF_FUEL_G), extra = fig(s, PT_BWF_ENGINE_COLD_FUEL_G);
    CHECK(extra > 0.0);
    CHECK_REL(cold - hot, extra, 1e-9); /* the same points, only the friction added */
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) < 1e-9);
    double in = fig(s, PT_BWF_ENGINE_HEAT_IN_J), st = fig(s, PT_BWF_ENGINE_HEAT_STORED_J);
    CHECK_NEAR(in - st - fig(s, PT_BWF_ENGINE_HEAT_AMBIENT_J) - fig(s, PT_BWF_ENGINE_HEAT_RADIATOR_J), 0.0, 1e-9 * in);
    double c = 40e3 * 1.0; /* the built-in engine: 1.0 L */
    CHECK_REL(st, c * (fig(s, PT_BWF_ENGINE_TEMP_FINAL_C) - 20.0), 1e-9);
    double *t2 = chan(s, PT_BW_ENGINE_TEMP, &n2);
    CHECK(t2[0] == 20.0);
    bool rising = true;
    for (size_t k = 1; k < n2; ++k) rising = rising && t2[k] >= t2[k - 1] - 0.05; /* cools only a little in fuel cut-off */
    CHECK(rising);
    double warm = fig(s, PT_BWF_ENGINE_WARMUP_S);
    fprintf(stderr, "  UDDS from 20 C: fuel %.1f g against %.1f g hot (+%.2f %%), thermostat open at %.0f s\n", cold,
            hot, 100.0 * (cold / hot - 1.0), warm);
    CHECK(warm > 0.0 && warm < 1369.0);
    CHECK(t2[(size_t)warm] == 90.0 && t2[(size_t)warm - 1] < 90.0);
    free(t2);
    free(f_hot);
    /* back to hot: the results of the first run again */
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_THERMAL, 0.0));
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0));
    CHECK(fig(s, PT_BWF_FUEL_G) == hot);
    pt_backward_free(s);
    pt_cycle_free(cy);
    pt_powertrain_free(p);
}

static void ftp75(void)
{
    pt_powertrain *p = conventional(NULL);
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_ERR(pt_backward_ftp_figure(&(double){0}, s, PT_FTP_BAG1_FUEL_G), PT_E_STATE,
              "pt_backward_ftp_figure: no FTP-75 results (run pt_backward_ftp75)");
    CHECK_OK(pt_backward_ftp75(s, -1.0));
    double b1 = ftp(s, PT_FTP_BAG1_FUEL_G), b2 = ftp(s, PT_FTP_BAG2_FUEL_G), b3 = ftp(s, PT_FTP_BAG3_FUEL_G);
    double d1 = ftp(s, PT_FTP_BAG1_DISTANCE_M), d2 = ftp(s, PT_FTP_BAG2_DISTANCE_M), d3 = ftp(s, PT_FTP_BAG3_DISTANCE_M);
    /* EPA's weighting (40 CFR 600.113) by hand from the bags */
    double comp = 0.43 * (b1 + b2) / (d1 + d2) + 0.57 * (b3 + b2) / (d3 + d2);
    CHECK_REL(ftp(s, PT_FTP_COMPOSITE_FUEL_G_PER_KM), comp * 1000.0, 1e-12);
    CHECK_REL(ftp(s, PT_FTP_COMPOSITE_CO2_G_PER_KM), comp * 1000.0 * fig(s, PT_BWF_CO2_FACTOR), 1e-12);
    /* the bags: bag 1 + bag 2 is the UDDS, bag 1 = bag 3's 505 s (5.78 km), bag 3 cheaper than cold bag 1 */
    CHECK_NEAR(d1, d3, 1e-9);
    CHECK_REL(d1 + d2, fig(s, PT_BWF_DISTANCE_M), 1e-12);
    CHECK_REL(b1 + b2, fig(s, PT_BWF_FUEL_G), 1e-12);
    CHECK_NEAR(d1 / 1000.0, 5.78, 0.01);
    CHECK(b3 < b1 && b3 >= ftp(s, PT_FTP_BAG1_HOT_FUEL_G));
    CHECK(ftp(s, PT_FTP_COLD_START_SHARE) > 0.0);
    CHECK(ftp(s, PT_FTP_TEMP_BAG1_START_C) == 25.0);
    /* the warm bags (cold less the cold engine's extra fuel) are a hot run's: its fuel per distance */
    pt_backward *hs = NULL;
    pt_cycle *udds = NULL;
    CHECK_OK(pt_cycle_new_builtin(&udds, "UDDS"));
    CHECK_OK(pt_backward_new(&hs, p));
    CHECK_OK(pt_backward_run(hs, udds, -1.0, 0));
    CHECK_REL(ftp(s, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM), fig(hs, PT_BWF_FUEL_G) / fig(hs, PT_BWF_DISTANCE_M) * 1000.0,
              1e-12);
    pt_backward_free(hs);
    double t3 = ftp(s, PT_FTP_TEMP_BAG3_START_C), tend = ftp(s, PT_FTP_TEMP_BAG2_END_C);
    CHECK_NEAR(t3, 25.0 + (tend - 25.0) * exp(-600.0 * 9.0 / 40e3), 1e-9); /* the soak, C/UA = 4444 s */
    fprintf(stderr, "  FTP-75: bags %.1f / %.1f / %.1f g (bag 1 hot %.1f g), composite %.2f g/km against %.2f hot "
            "(+%.2f %%), bag 3 from %.1f C\n", b1, b2, b3, ftp(s, PT_FTP_BAG1_HOT_FUEL_G), comp * 1000.0,
            ftp(s, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM), 100.0 * ftp(s, PT_FTP_COLD_START_SHARE), t3);
    /* longer soaks: colder bag 3, more fuel; an endless one: bag 3 is bag 1 */
    double prev_t = t3, prev_b = b3;
    const double soaks[] = {1800.0, 7200.0, 1e6};
    for (int i = 0; i < 3; ++i) {
        CHECK_OK(pt_backward_set_param(s, PT_BWP_FTP_SOAK_S, soaks[i]));
        CHECK_OK(pt_backward_ftp75(s, -1.0));
        CHECK(ftp(s, PT_FTP_TEMP_BAG3_START_C) < prev_t);
        CHECK(ftp(s, PT_FTP_BAG3_FUEL_G) > prev_b);
        prev_t = ftp(s, PT_FTP_TEMP_BAG3_START_C);
        prev_b = ftp(s, PT_FTP_BAG3_FUEL_G);
    }
    CHECK(prev_t == 25.0);
    CHECK(prev_b == ftp(s, PT_FTP_BAG1_FUEL_G));
    /* a start at the thermostat with no soak: every bag hot, the composite the hot one exactly */
    CHECK_OK(pt_backward_set_param(s, PT_BWP_FTP_SOAK_S, 0.0));
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_TEMP_INITIAL_C, 90.0));
    CHECK_OK(pt_backward_ftp75(s, -1.0));
    CHECK(ftp(s, PT_FTP_BAG1_FUEL_G) == ftp(s, PT_FTP_BAG1_HOT_FUEL_G));
    CHECK(ftp(s, PT_FTP_BAG3_FUEL_G) == ftp(s, PT_FTP_BAG1_HOT_FUEL_G));
    CHECK(ftp(s, PT_FTP_COMPOSITE_FUEL_G_PER_KM) == ftp(s, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM));
    CHECK(ftp(s, PT_FTP_COLD_START_SHARE) == 0.0);
    /* the hot composite is the hot UDDS per distance (bag 1 = bag 3) */
    pt_cycle *cy = NULL;
    CHECK_OK(pt_cycle_new_builtin(&cy, "UDDS"));
    double hot_ftp = ftp(s, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM);
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0)); /* hot: engine_thermal is still 0 */
    CHECK(fig(s, PT_BWF_FUEL_G) / fig(s, PT_BWF_DISTANCE_M) * 1000.0 == hot_ftp);
    CHECK(pt_backward_ftp_figure(&(double){0}, s, PT_FTP_BAG1_FUEL_G) == PT_E_STATE); /* a run clears them */
    pt_cycle_free(cy);
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* a parallel hybrid: the cold engine runs the warm engine's points there too (SOC path and all) */
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/data/powertrains/p2_simple.json", PT_SOURCE_ROOT);
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, udds, -1.0, 0));
    double hot_fuel = fig(s, PT_BWF_FUEL_G), hot_soc = fig(s, PT_BWF_SOC_FINAL);
    CHECK_OK(pt_backward_ftp75(s, -1.0));
    CHECK(fig(s, PT_BWF_SOC_FINAL) == hot_soc);
    CHECK_REL(fig(s, PT_BWF_FUEL_G) - fig(s, PT_BWF_ENGINE_COLD_FUEL_G), hot_fuel, 1e-12);
    CHECK(fig(s, PT_BWF_ENGINE_COLD_FUEL_G) > 0.0);
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) < 1e-9);
    fprintf(stderr, "  p2 hybrid FTP-75: composite %.2f g/km against %.2f hot (+%.2f %%), %.0f engine starts\n",
            ftp(s, PT_FTP_COMPOSITE_FUEL_G_PER_KM), ftp(s, PT_FTP_HOT_COMPOSITE_FUEL_G_PER_KM),
            100.0 * ftp(s, PT_FTP_COLD_START_SHARE), fig(s, PT_BWF_ENGINE_STARTS));
    pt_backward_free(s);
    pt_powertrain_free(p);
    pt_cycle_free(udds);
}

static void bad_inputs(void)
{
    pt_powertrain *p = conventional(NULL);
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_ERR(pt_backward_set_param(s, PT_BWP_ENGINE_TEMP_INITIAL_C, NAN), PT_E_RANGE,
              "pt_backward_set_param: engine_temp_initial_c = nan: expected a number in [-50, 150]");
    CHECK_ERR(pt_backward_set_param(s, PT_BWP_AMBIENT_C, INFINITY), PT_E_RANGE,
              "pt_backward_set_param: ambient_c = inf: expected a number in [-50, 60]");
    CHECK_ERR(pt_backward_set_param(s, PT_BWP_FTP_SOAK_S, -1.0), PT_E_RANGE,
              "pt_backward_set_param: ftp_soak_s = -1: expected a number in [0, 1000000]");
    CHECK_ERR(pt_backward_set_param(s, PT_BWP_ENGINE_THERMAL, 0.5), PT_E_RANGE,
              "pt_backward_set_param: engine_thermal = 0.5: expected 0 (hot) or 1 (from the initial temperature)");
    CHECK_ERR(pt_backward_set_param(s, (pt_backward_param)99, 1.0), PT_E_NOT_FOUND,
              "pt_backward_set_param: unknown parameter 99");
    CHECK_ERR(pt_backward_set_param(NULL, PT_BWP_AMBIENT_C, 1.0), PT_E_INVALID_ARG,
              "pt_backward_set_param: NULL argument");
    double v = 0.0;
    CHECK_OK(pt_backward_get_param(&v, s, PT_BWP_FTP_SOAK_S));
    CHECK(v == 600.0);
    CHECK(pt_backward_param_name(PT_BWP_COUNT) == NULL);
    CHECK(strcmp(pt_backward_ftp_figure_name(PT_FTP_COMPOSITE_CO2_G_PER_KM), "composite_co2_g_per_km") == 0);
    CHECK_ERR(pt_backward_ftp75(s, NAN), PT_E_RANGE,
              "pt_backward_ftp75: soc0 = nan: expected a number in [0, 1] (or < 0 for the default)");
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* JSON: the control's "engine_thermal" */
    struct {
        const char *control, *msg;
    } bad[] = {
        {", \"control\": {\"engine_thermal\": {\"heat_capacity\": 5e4}}",
         "/control/engine_thermal/heat_capacity: unknown key (expected one of: heat_capacity_j_k, ambient_ua_w_k, "
         "coolant_heat_share, thermostat_c, friction_exponent, oil_kv40_mm2_s, oil_kv100_mm2_s)"},
        {", \"control\": {\"engine_thermal\": {\"thermostat_c\": 200}}",
         "/control/engine_thermal/thermostat_c: expected a number in [40, 130], got 200"},
        {", \"control\": {\"engine_thermal\": {\"coolant_heat_share\": 1}}",
         "/control/engine_thermal/coolant_heat_share: expected a number in (0, 1), got 1"},
        {", \"control\": {\"engine_thermal\": {\"oil_kv40_mm2_s\": 8, \"oil_kv100_mm2_s\": 9}}",
         "/control/engine_thermal/oil_kv100_mm2_s: expected a number < oil_kv40_mm2_s (8; oil thins as it warms), "
         "got 9"},
        {", \"control\": {\"engine_thermal\": 3}", "/control/engine_thermal: expected an object, got a number"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof *bad; ++i) {
        char full[9000];
        conventional_doc(full, bad[i].control);
        pt_powertrain *q = (pt_powertrain *)1;
        pt_clear_error();
        pt_status st = pt_powertrain_new_from_json(&q, full, strlen(full));
        CHECK(st != PT_OK && q == NULL);
        if (strcmp(pt_last_error(), bad[i].msg) != 0)
            fprintf(stderr, "  case %zu: expected \"%s\"\n           got \"%s\"\n", i, bad[i].msg, pt_last_error());
        CHECK(strcmp(pt_last_error(), bad[i].msg) == 0);
    }
    /* a given heat capacity is used, and the summary names the model and its parameters */
    p = conventional(", \"control\": {\"engine_thermal\": {\"heat_capacity_j_k\": 20000, \"ambient_ua_w_k\": 5}}");
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_set_param(s, PT_BWP_ENGINE_THERMAL, 1.0));
    pt_cycle *cy = NULL;
    CHECK_OK(pt_cycle_new_builtin(&cy, "HWFET"));
    CHECK_OK(pt_backward_run(s, cy, -1.0, 0));
    CHECK_REL(fig(s, PT_BWF_ENGINE_HEAT_STORED_J), 20000.0 * (fig(s, PT_BWF_ENGINE_TEMP_FINAL_C) - 25.0), 1e-9);
    char buf[65536];
    size_t needed = 0;
    CHECK_OK(pt_backward_summary_json(buf, sizeof buf, &needed, s));
    CHECK(strstr(buf, "\"model\":\t\"lumped\"") != NULL);
    CHECK(strstr(buf, "\"heat_capacity_j_k\":\t20000,") != NULL);
    CHECK(strstr(buf, "\"ambient_ua_w_k\":\t5,") != NULL);
    pt_cycle_free(cy);
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* implausible but legal: accepted with a warning naming the key */
    p = conventional(", \"control\": {\"engine_thermal\": {\"heat_capacity_j_k\": 40}}");
    CHECK(p != NULL);
    CHECK(pt_warning_count() == 1);
    if (pt_warning_count() >= 1)
        CHECK(strcmp(pt_warning_text(0), "/control/engine_thermal/heat_capacity_j_k: 40 J/K for a 1 L engine is 0.04 "
                                         "kJ/K per litre (typical 25-60): kJ/K given as J/K?") == 0);
    if (pt_warning_count() >= 1) fprintf(stderr, "  warning: %s\n", pt_warning_text(0));
    pt_powertrain_free(p);
    p = conventional(NULL);
    CHECK(pt_warning_count() == 0);
    pt_powertrain_free(p);
    /* no engine: no FTP cold start */
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/data/powertrains/bev_simple.json", PT_SOURCE_ROOT);
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_ERR(pt_backward_ftp75(s, -1.0), PT_E_UNSUPPORTED,
              "pt_backward_ftp75: the FTP-75's cold start needs an engine (architecture \"bev\" has none; run the "
              "UDDS)");
    pt_backward_free(s);
    pt_powertrain_free(p);
}

int main(void)
{
    ode_by_hand();
    thermostat_and_closure();
    friction_factor();
    cold_fuel_by_hand();
    backward_limits();
    ftp75();
    bad_inputs();
    return pt_test_done("engine_thermal");
}
