/* Torque converter (eq. TC1-TC3, lib/components/torque_converter.h), the
 * continuous CVT and the gearbox's drag losses: a converter point by hand,
 * stall, the SR -> 1 limit, the energy balance at a point and over cycles
 * (the audit, also with a cold start), a locked converter bit-identical to
 * direct drive, the idling engine loaded at rest, full load through the
 * converter, the CVT's ratio within bounds and on the best-efficiency
 * line, the spec sheet's choices, the forward model's warnings, and bad
 * inputs with their exact messages. Hand values: independent bisection on the pump speed (the
 * library solves for the speed ratio by Newton's method), see each test. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

#include "components/gearbox.h"
#include "pt_test.h"

/* K [10, 12, 20] and TR [2, 1.5, 1] at SR [0, 0.5, 0.9] */
#define TC_TABLE                                                                                           \
    "\"torque_converter\": {\"speed_ratio\": [0, 0.5, 0.9], \"torque_ratio\": [2, 1.5, 1.0],"            \
    " \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12, 20], \"lockup_min_gear\": 2, \"lockup_speed_rad_s\": 20}"

static pt_gearbox *gearbox(const char *json)
{
    pt_gearbox *g = NULL;
    pt_status s = pt_gearbox_new_from_json(&g, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "gearbox: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK);
    return g;
}

/* The turbine at 100 rad/s carrying 150 N m: w_t / sqrt(T_t) = 8.16497 lies
 * between the turbine capacity factors of the nodes SR 0.5 (12 x 0.5 /
 * sqrt(1.5) = 4.89898) and 0.9 (18), so SR solves
 * SR^2 (12 + 20 (SR - 0.5))^2 = (100^2 / 150) (1.5 - 1.25 (SR - 0.5)):
 * SR = 0.637705, K = 14.75409, TR = 1.327869, T_p = 150 / TR = 112.96293 N m,
 * w_p = 100 / SR = 156.81242 rad/s (bisection on w_p of T_t(w_p) = 150:
 * 156.8124191224515). Slip loss T_p w_p - T_t w_t = 2713.99008 W
 * = T_p w_p (1 - TR SR), efficiency 0.846788. */
static void hand_point(void)
{
    pt_gearbox *g = gearbox("{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], " TC_TABLE "}");
    if (!g) return;
    CHECK(g->has_tc);
    double wp, tp, sr = pt__tc_pump_point(&g->tc, 100.0, 150.0, &wp, &tp);
    CHECK_REL(wp, 156.8124191224515, 1e-12);
    CHECK_REL(sr, 100.0 / 156.8124191224515, 1e-12);
    CHECK_REL(tp, 112.96292845787983, 1e-12);
    double k, tr;
    pt__tc_curves(&g->tc, sr, &k, &tr);
    CHECK_REL(wp / sqrt(tp), k, 1e-12);         /* eq. TC1 */
    CHECK_REL(150.0 / tp, tr, 1e-12);           /* eq. TC2 */
    double loss = tp * wp - 150.0 * 100.0;      /* eq. TC3 */
    CHECK_REL(loss, 2713.9900826365556, 1e-9);
    CHECK_REL(loss, tp * wp * (1.0 - tr * sr), 1e-9);
    /* both speeds given: the same torques back */
    double tp2, tt2;
    pt__tc_torques(&g->tc, wp, 100.0, &tp2, &tt2);
    CHECK_REL(tp2, tp, 1e-12);
    CHECK_REL(tt2, 150.0, 1e-12);
    /* stall (w_t = 0): SR = 0, T_p = 150 / 2 = 75, w_p = 10 sqrt(75) = 86.60254 */
    sr = pt__tc_pump_point(&g->tc, 0.0, 150.0, &wp, &tp);
    CHECK(sr == 0.0);
    CHECK_REL(tp, 75.0, 1e-15);
    CHECK_REL(wp, 86.602540378443865, 1e-15);
    /* at every node the pump point returns the node */
    for (int i = 0; i < 3; ++i) {
        double s0[] = {0.0, 0.5, 0.9}, k0[] = {10, 12, 20}, t0[] = {2, 1.5, 1.0};
        double w_p = 200.0, T_p = (w_p / k0[i]) * (w_p / k0[i]);
        sr = pt__tc_pump_point(&g->tc, s0[i] * w_p, t0[i] * T_p, &wp, &tp);
        CHECK_NEAR(sr, s0[i], 1e-13);
        CHECK_REL(wp, w_p, 1e-12);
    }
    pt_gearbox_free(g);
}

/* Above the last node 1/K^2 falls linearly to 0 at SR = 1 (TR held at 1):
 * w_t = 100, T_t = 5: 0.1 SR^2 + 5 SR - 5 = 0, SR = 0.980762, w_p = 101.96152
 * (bisection: 101.9615242270663). As T_t -> 0, w_p -> w_t from above. */
static void coupling_limit(void)
{
    pt_gearbox *g = gearbox("{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], " TC_TABLE "}");
    if (!g) return;
    double wp, tp, sr = pt__tc_pump_point(&g->tc, 100.0, 5.0, &wp, &tp);
    CHECK_REL(wp, 101.9615242270663, 1e-12);
    CHECK_REL(sr, 0.9807621135331596, 1e-12);
    double prev = wp;
    for (double t = 1.0; t > 1e-12; t *= 0.1) {
        pt__tc_pump_point(&g->tc, 100.0, t, &wp, &tp);
        CHECK(wp >= 100.0 && wp <= prev);
        CHECK(tp * wp >= t * 100.0); /* no energy created */
        prev = wp;
    }
    CHECK_NEAR(prev, 100.0, 1e-8);
    sr = pt__tc_pump_point(&g->tc, 100.0, 0.0, &wp, &tp);
    CHECK(sr == 1.0 && wp == 100.0 && tp == 0.0);
    /* extreme but finite inputs stay finite: a torque of 1e-300 N m (w_t /
     * sqrt(T_t) = 1e152, B overflows) and of 1e12 N m */
    sr = pt__tc_pump_point(&g->tc, 100.0, 1e-300, &wp, &tp);
    CHECK(sr == 1.0 && wp == 100.0 && isfinite(tp));
    sr = pt__tc_pump_point(&g->tc, 1e-3, 1e12, &wp, &tp);
    CHECK(sr > 0.0 && sr < 1e-6 && isfinite(wp) && isfinite(tp) && wp > 1e6);
    /* continuous across the last node (turbine capacity factor 18) */
    double wa, wb;
    pt__tc_pump_point(&g->tc, 18.0 * (1.0 - 1e-9), 1.0, &wa, &tp);
    pt__tc_pump_point(&g->tc, 18.0 * (1.0 + 1e-9), 1.0, &wb, &tp);
    CHECK_NEAR(wa, 20.0, 1e-6);
    CHECK_NEAR(wb, 20.0, 1e-6);
    pt_gearbox_free(g);
}

/* Drag: T_in = T_out / (i eta) + 2 + 0.01 w_in. Gear 10:1, eta 0.95, output
 * 10 rad/s carrying 100 N m: w_in = 100, T_in = 10.526316 + 3 = 13.526316;
 * braking (-100 N m): T_in = -9.5 + 3 = -6.5; at no load the input gives
 * 3 N m x 100 rad/s = 300 W. The forward conversion is the inverse. */
static void drag_losses(void)
{
    pt_gearbox *g = gearbox("{\"type\": \"gearbox\", \"ratios\": [10], \"efficiency\": 0.95,"
                            " \"drag_torque_nm\": 2, \"drag_torque_nm_per_rad_s\": 0.01}");
    if (!g) return;
    double w, t, wo, to;
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 10.0, 100.0));
    CHECK_REL(w, 100.0, 1e-15);
    CHECK_REL(t, 100.0 / 9.5 + 3.0, 1e-15);
    CHECK_OK(pt_gearbox_output(&wo, &to, g, 1, w, t));
    CHECK_REL(to, 100.0, 1e-14);
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 10.0, -100.0));
    CHECK_REL(t, -6.5, 1e-15);
    CHECK_OK(pt_gearbox_output(&wo, &to, g, 1, w, t));
    CHECK_REL(to, -100.0, 1e-14);
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 10.0, 0.0));
    CHECK_REL(t * w, 300.0, 1e-15);
    /* the loss is never negative, either direction, any load */
    for (double tq = -500.0; tq <= 500.0; tq += 12.5) {
        CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 10.0, tq));
        CHECK(t * w - tq * 10.0 >= 0.0);
    }
    /* at rest no drag */
    CHECK_OK(pt_gearbox_input(&w, &t, g, 1, 0.0, 100.0));
    CHECK_REL(t, 100.0 / 9.5, 1e-15);
    /* JSON round trip keeps the keys */
    char buf[4096];
    CHECK_OK(pt_gearbox_to_json(buf, sizeof buf, NULL, g));
    pt_gearbox *h = gearbox(buf);
    if (h) {
        CHECK(h->has_drag && h->drag0[0] == 2.0 && h->drag1[0] == 0.01);
        CHECK_OK(pt_gearbox_input(&w, &t, h, 1, 10.0, 100.0));
        CHECK(t == 100.0 / 9.5 + 3.0 || fabs(t - (100.0 / 9.5 + 3.0)) < 1e-14);
    }
    pt_gearbox_free(h);
    pt_gearbox_free(g);
}

/* paper 000's ICE car with a gearbox given here (and a converter) */
static pt_powertrain *car(const char *gearbox_extra)
{
    char js[2048];
    snprintf(js, sizeof js,
             "{\"builtin\": \"paper000_ice\", \"gearbox\": {\"ratios\": [3.5, 2.0, 1.35, 1.0, 0.8],"
             " \"final_drive_ratio\": 4.1, \"efficiency\": 0.92%s}}", gearbox_extra);
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, js, strlen(js));
    if (s != PT_OK) fprintf(stderr, "car: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK);
    return p;
}

static double run(pt_powertrain *p, const char *cycle, pt_backward_figure_id f, double *audit, double *clutch)
{
    pt_backward *b = NULL;
    pt_cycle *c = NULL;
    double v = NAN;
    CHECK_OK(pt_backward_new(&b, p));
    CHECK_OK(pt_cycle_new_builtin(&c, cycle));
    CHECK_OK(pt_backward_run(b, c, -1.0, 0));
    CHECK_OK(pt_backward_figure(&v, b, f));
    if (audit) CHECK_OK(pt_backward_figure(audit, b, PT_BWF_AUDIT_REL_ERROR));
    if (clutch) CHECK_OK(pt_backward_figure(clutch, b, PT_BWF_LOSS_CLUTCH_J));
    pt_backward_free(b);
    pt_cycle_free(c);
    return v;
}

/* A converter locked in every gear at every speed is direct drive: the same
 * fuel, bit for bit; an open one closes the energy audit with its slip loss
 * and burns more fuel. */
static void locked_and_energy(void)
{
    pt_powertrain *plain = car(""), *locked = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\":"
                                                 " 15, \"lockup_min_gear\": 1, \"lockup_speed_rad_s\": 0}");
    pt_powertrain *open = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15,"
                              " \"lockup_min_gear\": 6}"); /* never locks in drive */
    pt_powertrain *sched = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15,"
                               " \"lockup_min_gear\": 2, \"lockup_speed_rad_s\": 20}");
    if (!plain || !locked || !open || !sched) goto done;
    const char *cycles[] = {"UDDS", "HWFET", "WLTC_3b"};
    for (int k = 0; k < 3; ++k) {
        double a0, a1, a2, c0, c1, c2, c3, a3;
        double f0 = run(plain, cycles[k], PT_BWF_FUEL_G, &a0, &c0);
        double f1 = run(locked, cycles[k], PT_BWF_FUEL_G, &a1, &c1);
        double f2 = run(open, cycles[k], PT_BWF_FUEL_G, &a2, &c2);
        double f3 = run(sched, cycles[k], PT_BWF_FUEL_G, &a3, &c3);
        CHECK(f1 == f0); /* bit-identical */
        CHECK(c1 == c0);
        CHECK(a2 <= 1e-9 && a3 <= 1e-9); /* energy closes with the slip loss */
        if (!(a2 <= 1e-9 && a3 <= 1e-9)) fprintf(stderr, "audit %s: %g %g\n", cycles[k], a2, a3);
        CHECK(c2 > c3 && c3 > c0);       /* slip losses */
        CHECK(f2 > f3 && f3 > f0);       /* cost fuel */
        printf("  %s: fuel %.2f g direct, %.2f scheduled lock-up, %.2f never locked; slip %.0f / %.0f kJ\n",
               cycles[k], f0, f3, f2, c3 / 1e3, c2 / 1e3);
    }
done:
    pt_powertrain_free(plain);
    pt_powertrain_free(locked);
    pt_powertrain_free(open);
    pt_powertrain_free(sched);
}

/* At rest in drive the idling engine turns the pump against the stalled
 * turbine: T_p = (w_idle / K(0))^2 (eq. TC1), all of it lost (w_t = 0);
 * below idle while braking it still pushes (creep) and the brakes take it. */
static void stall_at_idle(void)
{
    pt_powertrain *p = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15}");
    pt_powertrain *q = car("");
    if (!p || !q) goto done;
    double op[PT_OP_CHANNEL_COUNT], op0[PT_OP_CHANNEL_COUNT];
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 0.0, 0.0, 0.0, 1, 0.0));
    CHECK_OK(pt_powertrain_operating_point(op0, PT_OP_CHANNEL_COUNT, q, 0.0, 0.0, 0.0, 1, 0.0));
    double wi = op[PT_OP_ENGINE_SPEED], tp = (wi / 15.0) * (wi / 15.0);
    CHECK(wi == op0[PT_OP_ENGINE_SPEED]);
    CHECK_REL(op[PT_OP_ENGINE_TORQUE] - op0[PT_OP_ENGINE_TORQUE], tp, 1e-12); /* accessories in both */
    CHECK_REL(op[PT_OP_CLUTCH_LOSS], tp * wi, 1e-12);
    CHECK(op[PT_OP_FUEL_RATE] > op0[PT_OP_FUEL_RATE]);
    /* rolling at 1 m/s in 1st (turbine 44.8 rad/s, below idle) with the
     * brakes on: creep T_t = TR(SR) T_p at SR = w_t / w_idle */
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 1.0, -1.0, 0.0, 1, 0.0));
    double wt = 1.0 / 0.32 * 3.5 * 4.1;
    CHECK(wt < wi);
    const pt_gearbox *gb = NULL;
    CHECK_OK(pt_powertrain_components(NULL, NULL, NULL, NULL, &gb, p));
    double tp2, tt2;
    pt__tc_torques(&gb->tc, wi, wt, &tp2, &tt2);
    CHECK_REL(op[PT_OP_CLUTCH_LOSS], tp2 * wi - tt2 * wt, 1e-12);
    CHECK(op[PT_OP_BRAKE_TORQUE] > 0.0);
    CHECK(op[PT_OP_ENGINE_SPEED] == wi);
done:
    pt_powertrain_free(p);
    pt_powertrain_free(q);
}

/* The spec sheet gives automatics and CVTs a converter, K(0) = 0.4 w_rated /
 * sqrt(P / w_rated), and manuals none. */
static void spec_sheet(void)
{
#define SPEC_BODY                                                                                        \
    "{\"type\": \"spec_sheet\", \"test_weight_lb\": 3500, \"coast_down\": {\"a_lbf\": 30,"                    \
    " \"b_lbf_per_mph\": 0.1, \"c_lbf_per_mph2\": 0.02}, \"rated_power_w\": 150000,"                           \
    " \"displacement_l\": 2.5, \"transmission\": \"%s\", %s \"axle_ratio\": 3.5, \"nv_ratio_rpm_per_mph\": 25}"
    const char *types[] = {"automatic", "cvt", "manual"}, *gears[] = {"\"gears\": 8,", "", "\"gears\": 6,"};
    for (int k = 0; k < 3; ++k) {
        char js[1024];
        snprintf(js, sizeof js, SPEC_BODY, types[k], gears[k]);
        pt_powertrain *p = NULL;
        CHECK_OK(pt_powertrain_new_from_spec_json(&p, js, strlen(js)));
        if (!p) continue;
        const pt_gearbox *gb = NULL;
        const pt_engine *e = NULL;
        CHECK_OK(pt_powertrain_components(NULL, &e, NULL, NULL, &gb, p));
        CHECK(gb->has_tc == (k < 2));
        if (gb->has_tc) {
            double w_rated = 0.0, prated;
            CHECK_OK(pt_engine_rated_power(&prated, &w_rated, e));
            CHECK_REL(gb->tc.k_stall, 0.4 * w_rated / sqrt(150000.0 / w_rated), 1e-6);
            CHECK(gb->tc.lock_min_gear == (k == 0 ? 2 : 1));
        }
        pt_powertrain_free(p);
    }
}

static void bad_inputs(void)
{
    pt_gearbox *g = NULL;
#define BAD(tc, status, msg)                                                                                 \
    do {                                                                                                     \
        const char *js_ = "{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], \"torque_converter\": " tc "}";  \
        CHECK_ERR(pt_gearbox_new_from_json(&g, js_, strlen(js_)), status, msg);                              \
        CHECK(g == NULL);                                                                                    \
    } while (0)
    BAD("{\"speed_ratio\": [0, 0.5, 0.9], \"torque_ratio\": [2, 1.5, 1.6], \"capacity_factor_rad_s_per_sqrt_nm\": "
        "[10, 12, 20]}", PT_E_RANGE,
        "/torque_converter/torque_ratio/2: expected a number <= 1.5 (non-increasing over speed_ratio), got 1.6");
    BAD("{\"speed_ratio\": [0, 0.5, 0.9], \"torque_ratio\": [2, 1.5, 1], \"capacity_factor_rad_s_per_sqrt_nm\": "
        "[10, 9, 20]}", PT_E_RANGE,
        "/torque_converter/capacity_factor_rad_s_per_sqrt_nm/1: expected a number >= 10 (non-decreasing over "
        "speed_ratio), got 9");
    BAD("{\"speed_ratio\": [0.1, 0.5], \"torque_ratio\": [2, 1], \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12]}",
        PT_E_RANGE, "/torque_converter/speed_ratio/0: expected 0 (the table starts at stall), got 0.1");
    BAD("{\"speed_ratio\": [0, 0.9], \"torque_ratio\": [3, 1], \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12]}",
        PT_E_RANGE, "/torque_converter/torque_ratio: the efficiency torque_ratio x speed_ratio reaches 1.0125 between "
        "speed ratios 0 and 1; expected <= 1 (a converter cannot deliver more power than it takes)");
    BAD("{\"speed_ratio\": [0, 0.5], \"torque_ratio\": [2, 1.2], \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12]}",
        PT_E_RANGE, "/torque_converter/torque_ratio/1: expected a number <= 1 (the last node lies in the coupling "
        "range: the converter's efficiency TR SR stays <= 1 up to SR = 1), got 1.2");
    BAD("{\"speed_ratio\": [0, 1], \"torque_ratio\": [2, 1], \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12]}",
        PT_E_RANGE, "/torque_converter/speed_ratio/1: expected a number in [0, 1), got 1");
    BAD("{\"speed_ratio\": [0, 0.5], \"torque_ratio\": [2, 1], \"capacity_factor_rad_s_per_sqrt_nm\": [10, 12],"
        " \"stall_capacity_factor_rad_s_per_sqrt_nm\": 12}", PT_E_SCHEMA,
        "/torque_converter/stall_capacity_factor_rad_s_per_sqrt_nm: give the tables (speed_ratio, torque_ratio, "
        "capacity_factor_rad_s_per_sqrt_nm) or stall_capacity_factor_rad_s_per_sqrt_nm (the generic "
        "characteristic), not both");
    BAD("{}", PT_E_SCHEMA,
        "/torque_converter/stall_capacity_factor_rad_s_per_sqrt_nm: required key is missing (give "
        "stall_capacity_factor_rad_s_per_sqrt_nm for the generic characteristic, or the tables speed_ratio, "
        "torque_ratio and capacity_factor_rad_s_per_sqrt_nm)");
    BAD("{\"stall_capacity_factor_rad_s_per_sqrt_nm\": 12, \"lockup_min_gear\": 5}", PT_E_RANGE,
        "/torque_converter/lockup_min_gear: expected an integer in [1, 4], got 5");
    BAD("{\"stall_capacity_factor_rad_s_per_sqrt_nm\": 12, \"lockup_gear\": 2}", PT_E_SCHEMA,
        "/torque_converter/lockup_gear: unknown key (expected one of: stall_capacity_factor_rad_s_per_sqrt_nm, "
        "lockup_min_gear, lockup_speed_rad_s)");
    BAD("{\"stall_capacity_factor_rad_s_per_sqrt_nm\": -3}", PT_E_RANGE,
        "/torque_converter/stall_capacity_factor_rad_s_per_sqrt_nm: expected a number in (0, 10000], got -3");
    const char *js = "{\"type\": \"gearbox\", \"ratios\": [3, 2], \"drag_torque_nm\": -1}";
    CHECK_ERR(pt_gearbox_new_from_json(&g, js, strlen(js)), PT_E_RANGE,
              "/drag_torque_nm: expected a number in [0, 10000], got -1");
    /* inside a powertrain the pointer starts at /gearbox */
    pt_powertrain *p = NULL;
    js = "{\"builtin\": \"paper000_ice\", \"gearbox\": {\"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\":"
         " 12, \"lockup_speed\": 3}}}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, js, strlen(js)), PT_E_SCHEMA,
              "/gearbox/torque_converter/lockup_speed: unknown key (expected one of: "
              "stall_capacity_factor_rad_s_per_sqrt_nm, lockup_min_gear, lockup_speed_rad_s)");
    CHECK(p == NULL);
    js = "{\"builtin\": \"paper000_hev\", \"gearbox\": {\"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 12}}}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, js, strlen(js)), PT_E_UNSUPPORTED,
              "/gearbox/torque_converter: modelled in the conventional architecture only");
    CHECK(p == NULL);
#undef BAD
}

/* The model's JSON rebuilds the same converter, generic or tabulated. */
static void round_trip(void)
{
    const char *docs[] = {"{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], " TC_TABLE "}",
                          "{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], \"torque_converter\": "
                          "{\"stall_capacity_factor_rad_s_per_sqrt_nm\": 13.7}}"};
    for (int k = 0; k < 2; ++k) {
        pt_gearbox *g = gearbox(docs[k]), *h = NULL;
        if (!g) continue;
        char buf[4096];
        CHECK_OK(pt_gearbox_to_json(buf, sizeof buf, NULL, g));
        h = gearbox(buf);
        if (h) {
            CHECK(h->tc.n == g->tc.n && h->tc.lock_min_gear == g->tc.lock_min_gear &&
                  h->tc.lock_speed == g->tc.lock_speed);
            CHECK(memcmp(h->tc.k, g->tc.k, sizeof g->tc.k) == 0 && memcmp(h->tc.tr, g->tc.tr, sizeof g->tc.tr) == 0);
        }
        pt_gearbox_free(h);
        pt_gearbox_free(g);
    }
}

/* The forward simulation does not model the converter's slip or the drag:
 * it says so (a warning naming the key), it does not differ silently. */
static void forward_warns(void)
{
    pt_powertrain *p = car(", \"drag_torque_nm\": 1, \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15}");
    pt_powertrain *q = car("");
    pt_sim *sim = NULL;
    if (!p || !q) goto done;
    CHECK_OK(pt_sim_new(&sim, p));
    CHECK(pt_warning_count() == 2);
    CHECK(strncmp(pt_warning_text(0), "/gearbox/torque_converter: the forward simulation treats the torque converter as locked", 86) == 0);
    CHECK(strncmp(pt_warning_text(1), "/gearbox/drag_torque_nm: the forward simulation leaves out", 58) == 0);
    pt_sim_free(sim);
    sim = NULL;
    CHECK_OK(pt_sim_new(&sim, q));
    CHECK(pt_warning_count() == 0);
done:
    pt_sim_free(sim);
    pt_powertrain_free(p);
    pt_powertrain_free(q);
}

/* K(0) in rpm/sqrt(lbf ft) (150) is accepted with a warning naming the key */
static void plausibility(void)
{
    const char *js = "{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], \"torque_converter\": "
                     "{\"stall_capacity_factor_rad_s_per_sqrt_nm\": 150}}";
    pt_gearbox *g = gearbox(js);
    CHECK(pt_warning_count() == 1);
    CHECK(strcmp(pt_warning_text(0), "/torque_converter/stall_capacity_factor_rad_s_per_sqrt_nm: K(0) = 150 "
                                     "rad/s/sqrt(N m): given in rpm/sqrt(lbf ft)? (x 0.0899 converts)") == 0);
    pt_gearbox_free(g);
    g = gearbox("{\"type\": \"gearbox\", \"ratios\": [3, 2, 1], \"torque_converter\": "
                "{\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15}}");
    CHECK(pt_warning_count() == 0);
    pt_gearbox_free(g);
}

/* ---- CVT ------------------------------------------------------------------ */

#define CVT_GB ", \"cvt\": {\"min_input_speed_rad_s\": 130}"

static pt_powertrain *cvt_car(const char *extra)
{
    char js[2048];
    snprintf(js, sizeof js,
             "{\"builtin\": \"paper000_ice\", \"gearbox\": {\"ratios\": [2.6, 1.0, 0.4], \"final_drive_ratio\": 4.1,"
             " \"efficiency\": 0.92" CVT_GB "%s}}", extra);
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, js, strlen(js));
    if (s != PT_OK) fprintf(stderr, "cvt_car: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK);
    return p;
}

/* The ratio stays in [0.4, 2.6] x 4.1 at every point, the engine at or
 * above its 130 rad/s minimum (and the engine's 1000 rpm minimum running
 * speed) where the range allows; where nothing binds, the engine runs at
 * the speed of least fuel for that power (checked against the fuel at
 * speeds 3 % and 6 % either side, by the engine's own map), whatever gear
 * the caller names. */
static void cvt_ratio(void)
{
    pt_powertrain *p = cvt_car("");
    if (!p) return;
    const pt_engine *e = NULL;
    CHECK_OK(pt_powertrain_components(NULL, &e, NULL, NULL, NULL, p));
    double w_stall, w_min_run, w_idle, w_max;
    CHECK_OK(pt_engine_speed_limits(&w_stall, &w_min_run, &w_idle, &w_max, e));
    double lo = 0.4 * 4.1, hi = 2.6 * 4.1, w_floor = w_min_run > 130.0 ? w_min_run : 130.0;
    int on_line = 0;
    for (double v = 2.0; v <= 40.0; v += 2.0)
        for (double a = 0.0; a <= 1.5; a += 0.25) {
            double op[PT_OP_CHANNEL_COUNT], op3[PT_OP_CHANNEL_COUNT];
            CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, v, a, 0.0, 1, 0.0));
            CHECK_OK(pt_powertrain_operating_point(op3, PT_OP_CHANNEL_COUNT, p, v, a, 0.0, 3, 0.0));
            CHECK(memcmp(op, op3, sizeof op) == 0); /* the gear named does not matter */
            double w = op[PT_OP_WHEEL_SPEED], we = op[PT_OP_ENGINE_SPEED], i = we / w;
            if (op[PT_OP_CLUTCH_LOSS] > 0.0) { /* below the launch speed the clutch slips: the launch ratio */
                CHECK(we == w_min_run || we == w_idle);
                continue;
            }
            if (we > w_max) continue; /* beyond the top speed in any ratio: a miss */
            CHECK(i >= lo * (1.0 - 1e-12) && i <= hi * (1.0 + 1e-12));
            if (i < hi * (1.0 - 1e-9)) CHECK(we >= w_floor * (1.0 - 1e-12));
            bool free_ratio = i > lo * (1.0 + 1e-9) && i < hi * (1.0 - 1e-9) && we > w_floor * (1.0 + 1e-9);
            double tmax;
            CHECK_OK(pt_engine_max_torque(&tmax, e, we));
            if (!free_ratio || op[PT_OP_ENGINE_TORQUE] > 0.85 * tmax || op[PT_OP_INFEASIBLE] != 0) continue;
            /* least fuel at this power along the speed axis */
            double pe = op[PT_OP_ENGINE_TORQUE] * we, f0 = op[PT_OP_FUEL_RATE];
            for (int k = -2; k <= 2; ++k) {
                double ws = we * (1.0 + 0.03 * k), f;
                if (k == 0 || ws > w_max || ws < w_min_run) continue;
                CHECK_OK(pt_engine_fuel_rate(&f, e, ws, pe / ws));
                if (!(f0 <= f * 1.01))
                    fprintf(stderr, "cvt at %g m/s %g m/s2: %g g/s at %g rad/s, %g g/s at %g\n", v, a, f0, we, f, ws);
                CHECK(f0 <= f * 1.01); /* the line is tabulated at 257 powers: within 1 % */
            }
            ++on_line;
        }
    CHECK(on_line > 20);
    printf("  cvt: %d points on the best-efficiency line checked\n", on_line);
    /* coasting fast: the engine at its floor would need less than the
     * lowest ratio, so the lowest it is; coasting slowly, the highest */
    double op[PT_OP_CHANNEL_COUNT];
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 50.0, -0.5, 0.0, 1, 0.0));
    CHECK_REL(op[PT_OP_ENGINE_SPEED] / op[PT_OP_WHEEL_SPEED], lo, 1e-12);
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 12.0, -0.5, 0.0, 1, 0.0));
    CHECK_REL(op[PT_OP_ENGINE_SPEED] / op[PT_OP_WHEEL_SPEED], w_floor / (12.0 / 0.32), 1e-12);
    pt_powertrain_free(p);
}

/* The CVT's energy audit closes (with and without a converter); without
 * the cvt key the same ratios are a stepped gearbox again. */
static void cvt_energy(void)
{
    pt_powertrain *a = cvt_car(""), *b = cvt_car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15,"
                                                " \"lockup_min_gear\": 1, \"lockup_speed_rad_s\": 17}");
    if (!a || !b) goto done;
    const char *cycles[] = {"UDDS", "HWFET", "WLTC_3b"};
    for (int k = 0; k < 3; ++k) {
        double ea, eb, ca, cb;
        double fa = run(a, cycles[k], PT_BWF_FUEL_G, &ea, &ca), fb = run(b, cycles[k], PT_BWF_FUEL_G, &eb, &cb);
        CHECK(ea <= 1e-9 && eb <= 1e-9);
        if (!(ea <= 1e-9 && eb <= 1e-9)) fprintf(stderr, "cvt audit %s: %g %g\n", cycles[k], ea, eb);
        CHECK(fb > fa && cb > ca);
        printf("  cvt %s: fuel %.2f g, with a converter %.2f g\n", cycles[k], fa, fb);
    }
done:
    pt_powertrain_free(a);
    pt_powertrain_free(b);
}

static void cvt_bad_inputs(void)
{
    pt_gearbox *g = NULL;
    const char *js = "{\"type\": \"gearbox\", \"ratios\": [2.5], \"cvt\": {}}";
    CHECK_ERR(pt_gearbox_new_from_json(&g, js, strlen(js)), PT_E_SCHEMA,
              "/cvt: a CVT needs at least 2 ratios (its range: the first and the last)");
    js = "{\"type\": \"gearbox\", \"ratios\": [2.5, 0.4], \"efficiency\": [0.9, 0.92], \"cvt\": {}}";
    CHECK_ERR(pt_gearbox_new_from_json(&g, js, strlen(js)), PT_E_SCHEMA,
              "/efficiency: expected one number (a CVT has one set of losses for every ratio)");
    js = "{\"type\": \"gearbox\", \"ratios\": [2.5, 0.4], \"cvt\": {\"min_input_speed\": 100}}";
    CHECK_ERR(pt_gearbox_new_from_json(&g, js, strlen(js)), PT_E_SCHEMA,
              "/cvt/min_input_speed: unknown key (expected one of: min_input_speed_rad_s)");
    js = "{\"type\": \"gearbox\", \"ratios\": [2.5, 0.4], \"cvt\": {\"min_input_speed_rad_s\": -1}}";
    CHECK_ERR(pt_gearbox_new_from_json(&g, js, strlen(js)), PT_E_RANGE,
              "/cvt/min_input_speed_rad_s: expected a number in [0, 10000], got -1");
    CHECK(g == NULL);
    pt_powertrain *p = NULL;
    js = "{\"builtin\": \"paper000_hev\", \"gearbox\": {\"cvt\": {}}}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, js, strlen(js)), PT_E_UNSUPPORTED,
              "/gearbox/cvt: modelled in the conventional architecture only");
    CHECK(p == NULL);
}

/* Full load through the slipping converter: torque multiplication at
 * launch (more force than the clutch's launch at its launch speed, at most
 * TR(0) = 2 times the engine's peak torque through the gear), never more
 * power at the wheels than the engine's peak power; a locked gear gives the
 * plain gearbox's force exactly. */
static void full_load(void)
{
    pt_powertrain *p = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15,"
                           " \"lockup_min_gear\": 2, \"lockup_speed_rad_s\": 20}");
    pt_powertrain *q = car("");
    if (!p || !q) goto done;
    const pt_engine *e = NULL;
    CHECK_OK(pt_powertrain_components(NULL, &e, NULL, NULL, NULL, p));
    double pmax, wr, tpeak = 0.0;
    CHECK_OK(pt_engine_rated_power(&pmax, &wr, e));
    for (double w = 60.0; w <= 590.0; w += 1.0) {
        double t;
        CHECK_OK(pt_engine_max_torque(&t, e, w));
        if (t > tpeak) tpeak = t;
    }
    double i1 = 3.5 * 4.1, eta = 0.92, r = 0.32;
    for (double v = 0.5; v <= 8.0; v += 0.5) {
        double fc, fp;
        int32_t lc, lp;
        CHECK_OK(pt_powertrain_max_tractive_force(&fc, &lc, p, PT_DRIVE_ENGINE, 1, v));
        CHECK_OK(pt_powertrain_max_tractive_force(&fp, &lp, q, PT_DRIVE_ENGINE, 1, v));
        if (!(fc > fp) && v <= 4.0) fprintf(stderr, "full load at %g m/s: %g N, clutch %g N\n", v, fc, fp);
        if (v <= 4.0) CHECK(fc > fp); /* near coupling (higher speeds in 1st) the slip costs more than TR gives */
        CHECK(fc <= 2.0 * tpeak * i1 * eta / r * (1.0 + 1e-12));
        CHECK(fc * v <= pmax * (1.0 + 1e-9));
        if (v == 1.0) printf("  full load at 1 m/s in 1st: %.0f N through the converter, %.0f N by the clutch\n", fc, fp);
    }
    double fc, fp;
    int32_t lc, lp;
    CHECK_OK(pt_powertrain_max_tractive_force(&fc, &lc, p, PT_DRIVE_ENGINE, 2, 15.0)); /* 15 m/s: 46.9 rad/s > 20 */
    CHECK_OK(pt_powertrain_max_tractive_force(&fp, &lp, q, PT_DRIVE_ENGINE, 2, 15.0));
    CHECK(fc == fp);
done:
    pt_powertrain_free(p);
    pt_powertrain_free(q);
}

/* A cold start with the converter: the audit still closes, and the cold
 * engine's extra fuel is the only difference from the warm run (the same
 * points: the converter's pump point does not depend on the temperature). */
static void cold_start(void)
{
    pt_powertrain *p = car(", \"torque_converter\": {\"stall_capacity_factor_rad_s_per_sqrt_nm\": 15,"
                           " \"lockup_min_gear\": 2, \"lockup_speed_rad_s\": 20}");
    pt_backward *b = NULL;
    pt_cycle *c = NULL;
    if (!p) return;
    CHECK_OK(pt_backward_new(&b, p));
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    double hot, cold, extra, audit, slip_hot, slip_cold;
    CHECK_OK(pt_backward_run(b, c, -1.0, 0));
    CHECK_OK(pt_backward_figure(&hot, b, PT_BWF_FUEL_G));
    CHECK_OK(pt_backward_figure(&slip_hot, b, PT_BWF_LOSS_CLUTCH_J));
    CHECK_OK(pt_backward_set_param(b, PT_BWP_ENGINE_THERMAL, 1.0));
    CHECK_OK(pt_backward_set_param(b, PT_BWP_ENGINE_TEMP_INITIAL_C, 20.0));
    CHECK_OK(pt_backward_run(b, c, -1.0, 0));
    CHECK_OK(pt_backward_figure(&cold, b, PT_BWF_FUEL_G));
    CHECK_OK(pt_backward_figure(&extra, b, PT_BWF_ENGINE_COLD_FUEL_G));
    CHECK_OK(pt_backward_figure(&audit, b, PT_BWF_AUDIT_REL_ERROR));
    CHECK_OK(pt_backward_figure(&slip_cold, b, PT_BWF_LOSS_CLUTCH_J));
    CHECK(extra > 0.0);
    CHECK_REL(cold - hot, extra, 1e-9);
    CHECK(audit < 1e-9);
    CHECK(slip_cold == slip_hot);
    pt_backward_free(b);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

int main(void)
{
    cold_start();
    full_load();
    cvt_ratio();
    cvt_energy();
    cvt_bad_inputs();
    plausibility();
    forward_warns();
    hand_point();
    coupling_limit();
    drag_losses();
    locked_and_energy();
    stall_at_idle();
    spec_sheet();
    bad_inputs();
    round_trip();
    return pt_test_done("torque_converter");
}
