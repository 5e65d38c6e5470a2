/* Planetary gear set (paper 002 eq. 18-19): Willis kinematics at hand
 * points, torque ratios and the power balance, the engine point from the
 * motor speed (the DP's control), speed limits, the array form, JSON round
 * trip and bad inputs. */
#include <stdlib.h>

#include "components/gearbox.h"
#include "components/planetary.h"
#include "pt_test.h"

static const char *paper =
    "{\"type\": \"planetary\", \"ring_to_sun_ratio\": 2.546, \"engine\": \"carrier\", \"motor\": \"sun\","
    " \"output\": \"ring\"}";

static pt_planetary *make(const char *json)
{
    pt_planetary *p = NULL;
    pt_status s = pt_planetary_new_from_json(&p, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "make: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK && p != NULL);
    return p;
}

static void test_willis(void)
{
    pt_planetary *p = make(paper);
    if (!p) return;
    double w;
    /* 1: w_c = 100, w_r = 50: w_s = 100*3.546 - 50*2.546 = 354.6 - 127.3 = 227.3 */
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_SUN, 0.0, 100.0, 50.0));
    CHECK_NEAR(w, 227.3, 1e-12);
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_CARRIER, 227.3, 0.0, 50.0));
    CHECK_NEAR(w, 100.0, 1e-12);
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_RING, 227.3, 100.0, -1e300)); /* ignored argument */
    CHECK_NEAR(w, 50.0, 1e-12);
    /* 2: carrier held: the sun turns k times the ring, backwards */
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_SUN, 0.0, 0.0, 100.0));
    CHECK_NEAR(w, -254.6, 1e-12);
    /* 3: ring held: the sun turns 1 + k times the carrier */
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_SUN, 0.0, 100.0, 0.0));
    CHECK_NEAR(w, 354.6, 1e-12);
    /* 4: all members together (locked set) */
    CHECK_OK(pt_planetary_speed(&w, p, PT_PG_RING, 77.0, 77.0, 0.0));
    CHECK_NEAR(w, 77.0, 1e-12);
    pt_planetary_free(p);
}

static void test_torques_and_power(void)
{
    pt_planetary *p = make(paper);
    if (!p) return;
    const double k = 2.546;
    double ts, tc, tr;
    /* eq. 19 with T_r = 254.6: T_s = 100, T_c = 354.6 (external carrier torque -354.6) */
    CHECK_OK(pt_planetary_torques(&ts, &tc, &tr, p, PT_PG_RING, 254.6));
    CHECK_NEAR(ts, 100.0, 1e-12);
    CHECK_NEAR(-tc, 254.6 * (1.0 + k) / k, 1e-12);
    CHECK(tr == 254.6);
    const pt_pg_member m[3] = {PT_PG_SUN, PT_PG_CARRIER, PT_PG_RING};
    int bad = 0;
    for (int i = 0; i < 3; ++i)
        for (int j = -3; j <= 3; ++j) {
            double tau = 123.4 * j;
            pt_planetary_torques(&ts, &tc, &tr, p, m[i], tau);
            if (fabs(ts + tc + tr) > 1e-12 * (1 + fabs(tau))) ++bad; /* equilibrium */
            if (fabs(tr - k * ts) > 1e-12 * (1 + fabs(tau))) ++bad;   /* T_s = T_r / k */
            /* power balance T_s w_s + T_r w_r = T_c w_c (paper sign) at any
             * kinematically consistent speeds */
            for (int q = -2; q <= 2; ++q) {
                double wc = 60.0 * q + 5.0, wr = -40.0 * q + 90.0, ws;
                pt_planetary_speed(&ws, p, PT_PG_SUN, 0.0, wc, wr);
                double lhs = ts * ws + tr * wr, rhs = -tc * wc;
                if (fabs(lhs - rhs) > 1e-12 * (fabs(ts * ws) + fabs(tr * wr) + 1e-300)) ++bad;
            }
        }
    CHECK(bad == 0);
    pt_planetary_free(p);
}

/* Paper 002's DP step: output (ring) 50 rad/s and 1000 N m, motor (sun)
 * speed as the control; the engine (carrier) follows from eq. 18-19. */
static void test_engine_point(void)
{
    pt_planetary *p = make(paper);
    if (!p) return;
    const double k = 2.546;
    double we, te, tm;
    CHECK_OK(pt_planetary_engine_point(&we, &te, &tm, p, 50.0, 1000.0, 227.3));
    CHECK_NEAR(we, 100.0, 1e-12);
    CHECK_NEAR(te, 1000.0 * (1.0 + k) / k, 1e-9); /* 1392.77 N m */
    CHECK_NEAR(tm, -1000.0 / k, 1e-9);            /* the sun reacts: -392.77 N m */
    CHECK_REL(te * we + tm * 227.3, 1000.0 * 50.0, 1e-12);
    pt_planetary_free(p);

    /* with efficiency 0.96 in both directions, and another layout */
    const char *docs[2] = {
        "{\"ring_to_sun_ratio\": 2.546, \"engine\": \"carrier\", \"motor\": \"sun\", \"output\": \"ring\","
        " \"efficiency\": 0.96}",
        "{\"ring_to_sun_ratio\": 1.8, \"engine\": \"sun\", \"motor\": \"ring\", \"output\": \"carrier\","
        " \"efficiency\": 0.96}",
    };
    for (int d = 0; d < 2; ++d) {
        p = make(docs[d]);
        if (!p) continue;
        int bad = 0;
        for (int i = -3; i <= 3; ++i)
            for (int j = -2; j <= 2; ++j)
                for (int q = -5; q <= 5; ++q) {
                    double wo = 30.0 * i, to = 400.0 * j, wm = 70.0 * q;
                    pt_planetary_engine_point(&we, &te, &tm, p, wo, to, wm);
                    double pin = te * we + tm * wm, pout = to * wo;
                    double want = pout > 0 ? pout / 0.96 : pout * 0.96;
                    if (fabs(pin - want) > 1e-12 * (fabs(te * we) + fabs(tm * wm) + 1.0)) ++bad;
                    if (pin - pout < -1e-9) ++bad; /* never creates energy */
                }
        CHECK(bad == 0);
        pt_planetary_free(p);
    }
}

/* Paper 002's chain, eq. 18-20: ring (sprocket side) demand, motor speed on
 * the sun, carrier to the crankshaft through the 5-speed gearbox at 0.95.
 * Energy: eta_gb * P_crank + P_motor = P_ring when driving. */
static void test_paper002_chain(void)
{
    pt_planetary *p = NULL;
    pt_gearbox *g = NULL;
    CHECK_OK(pt_planetary_new_builtin(&p, "planetary_paper002"));
    CHECK_OK(pt_gearbox_new_builtin(&g, "gearbox_5speed_paper002"));
    if (!p || !g) return;
    const double k = 2.546, w_ring = 40.0, t_ring = 3000.0, w_sun = 150.0;
    double wc, tc, tm;
    CHECK_OK(pt_planetary_engine_point(&wc, &tc, &tm, p, w_ring, t_ring, w_sun));
    CHECK_NEAR(wc, (150.0 + k * 40.0) / (1.0 + k), 1e-12); /* eq. 18 solved for the carrier */
    double we, te;
    CHECK_OK(pt_gearbox_input(&we, &te, g, 2, wc, tc)); /* eq. 20 */
    CHECK_NEAR(we, wc * 2.087, 1e-12);
    CHECK_REL(te, tc / (2.087 * 0.95), 1e-15);
    CHECK_REL(0.95 * te * we + tm * w_sun, t_ring * w_ring, 1e-12);
    pt_planetary_free(p);
    pt_gearbox_free(g);
}

static void test_limits_and_arrays(void)
{
    pt_planetary *p = make("{\"ring_to_sun_ratio\": 2.546, \"engine\": \"carrier\", \"motor\": \"sun\","
                           " \"output\": \"ring\", \"speed_limit_rad_s\": {\"sun\": 600, \"carrier\": 300}}");
    if (!p) return;
    double we, te, tm;
    CHECK_OK(pt_planetary_check_speeds(p, 600.0, -300.0, 1e6)); /* the ring has no limit */
    CHECK_ERR(pt_planetary_check_speeds(p, 601.0, 0.0, 0.0), PT_E_RANGE,
              "planetary: sun (motor) speed 601 rad/s exceeds its limit of 600 rad/s");
    /* motor at 500 with the ring at 50: carrier (500 + 127.3)/3.546 = 176.9, fine;
     * the ring at 250: carrier (500 + 636.5)/3.546 = 320.5 > 300 */
    CHECK_OK(pt_planetary_engine_point(&we, &te, &tm, p, 50.0, 100.0, 500.0));
    CHECK_ERR(pt_planetary_engine_point(&we, &te, &tm, p, 250.0, 100.0, 500.0), PT_E_RANGE,
              "planetary: carrier (engine) speed 320.50197405527354 rad/s exceeds its limit of 300 rad/s");
    CHECK_NEAR(we, 320.50197405527354, 1e-9); /* still computed */
    /* the DP grid: 261 motor speeds over [-600, 600] */
    enum { N = 261 };
    double wm[N], wea[N], tea[N], tma[N];
    int32_t ok[N];
    for (int i = 0; i < N; ++i) wm[i] = -600.0 + 1200.0 * i / (N - 1);
    CHECK_OK(pt_planetary_engine_points(wea, tea, tma, ok, p, 120.0, 800.0, wm, N));
    int first_bad = -1, mismatch = 0, feasible = 0;
    for (int i = 0; i < N; ++i) {
        pt_status si = pt_planetary_engine_point(&we, &te, &tm, p, 120.0, 800.0, wm[i]);
        if (we != wea[i] || te != tea[i] || tm != tma[i] || (si == PT_OK) != (ok[i] == 1)) ++mismatch;
        if (ok[i] == 0 && first_bad < 0) first_bad = i;
        feasible += ok[i];
    }
    CHECK(mismatch == 0);
    /* carrier = (w_s + 305.52)/3.546 within [-300, 300]: w_s <= 758.3 always,
     * w_s >= -1369.3 always: every point is feasible for the carrier; the
     * sun limit is the grid itself. So tighten: the ring at 400 rad/s */
    CHECK(feasible == N && first_bad < 0);
    pt_clear_error();
    pt_status s = pt_planetary_engine_points(wea, tea, tma, ok, p, 400.0, 800.0, wm, N);
    /* carrier = (w_s + 1018.4)/3.546 <= 300 needs w_s <= 45.4: from index
     * ceil((45.4 + 600) / 1200 * 260) = 140 on, infeasible */
    feasible = 0;
    first_bad = -1;
    for (int i = 0; i < N; ++i) {
        feasible += ok[i];
        if (!ok[i] && first_bad < 0) first_bad = i;
    }
    CHECK(s == PT_E_RANGE && first_bad == 140 && feasible == 140);
    /* w_s = -600 + 1200*140/260 = 46.15: carrier (46.15 + 1018.4)/3.546 = 300.21 */
    CHECK(strcmp(pt_last_error(), "planetary: point 140: carrier (engine) speed 300.21259056792053 rad/s exceeds "
                                  "its limit of 300 rad/s") == 0);
    wm[3] = NAN;
    CHECK_ERR(pt_planetary_engine_points(wea, tea, tma, NULL, p, 400.0, 800.0, wm, 4), PT_E_RANGE,
              "planetary: point 3: w_motor = nan is not finite");
    CHECK(wea[3] == 0.0);
    CHECK_ERR(pt_planetary_engine_points(wea, tea, tma, ok, p, NAN, 800.0, wm, 4), PT_E_RANGE,
              "planetary: w_out = nan is not finite");
    CHECK(ok[0] == 0 && wea[0] == 0.0);
    pt_planetary_free(p);
}

static void test_round_trip_check_builtin(void)
{
    pt_planetary *p = make("{\"ring_to_sun_ratio\": 2.2, \"engine\": \"ring\", \"motor\": \"carrier\","
                           " \"output\": \"sun\", \"efficiency\": 0.98, \"speed_limit_rad_s\": {\"ring\": 500}}"),
                 *q = NULL;
    if (!p) return;
    char a[1024], b[1024];
    size_t na, nb;
    CHECK_OK(pt_planetary_to_json(a, sizeof a, &na, p));
    CHECK_OK(pt_planetary_new_from_json(&q, a, strlen(a)));
    CHECK_OK(pt_planetary_to_json(b, sizeof b, &nb, q));
    CHECK(strcmp(a, b) == 0);
    pt_pg_member e, m, o;
    CHECK_OK(pt_planetary_roles(&e, &m, &o, q));
    CHECK(e == PT_PG_RING && m == PT_PG_CARRIER && o == PT_PG_SUN);
    double x[3], y[3];
    CHECK(pt_planetary_engine_point(&x[0], &x[1], &x[2], p, 100.0, 50.0, 450.0) ==
          pt_planetary_engine_point(&y[0], &y[1], &y[2], q, 100.0, 50.0, 450.0));
    CHECK(x[0] == y[0] && x[1] == y[1] && x[2] == y[2]);
    pt_planetary_free(p);
    pt_planetary_free(q);
    char line[256];
    CHECK_OK(pt_check_json(line, sizeof line, &na, paper, strlen(paper)));
    CHECK(strcmp(line, "planetary: k = 2.546, engine on carrier, motor on sun, output on ring, efficiency 1") == 0);
    CHECK_OK(pt_planetary_new_builtin(&p, "planetary_paper002"));
    if (p) {
        double w;
        CHECK_OK(pt_planetary_engine_point(&w, &x[1], &x[2], p, 50.0, 1000.0, 227.3));
        CHECK_NEAR(w, 100.0, 1e-12);
    }
    pt_planetary_free(p);
}

static void expect_bad(const char *json, pt_status status, const char *msg)
{
    pt_planetary *p = (pt_planetary *)1;
    CHECK_ERR(pt_planetary_new_from_json(&p, json, strlen(json)), status, msg);
    CHECK(p == NULL);
}

static void test_bad_inputs(void)
{
    expect_bad("{\"ring_to_sun_ratio\": 1, \"engine\": \"carrier\", \"motor\": \"sun\", \"output\": \"ring\"}",
               PT_E_RANGE, "/ring_to_sun_ratio: expected a number in (1, 1000], got 1");
    expect_bad("{\"ring_to_sun_ratio\": 2.5, \"engine\": \"carrier\", \"motor\": \"carrier\", \"output\": \"ring\"}",
               PT_E_RANGE, "/motor: expected a member other than \"carrier\" (it carries the engine), got \"carrier\"");
    expect_bad("{\"ring_to_sun_ratio\": 2.5, \"engine\": \"planet\", \"motor\": \"sun\", \"output\": \"ring\"}",
               PT_E_RANGE, "/engine: expected one of \"sun\", \"carrier\", \"ring\", got \"planet\"");
    expect_bad("{\"ring_to_sun_ratio\": 2.5, \"engine\": \"carrier\", \"motor\": \"sun\"}", PT_E_SCHEMA,
               "/output: expected one of \"sun\", \"carrier\", \"ring\", got nothing");
    expect_bad("{\"ring_to_sun_ratio\": 2.5, \"engine\": \"carrier\", \"motor\": \"sun\", \"output\": \"ring\","
               " \"speed_limit_rad_s\": {\"sun\": 0}}",
               PT_E_RANGE, "/speed_limit_rad_s/sun: expected a number > 0, got 0");
    expect_bad("{\"ring_to_sun_ratio\": 2.5, \"engine\": \"carrier\", \"motor\": \"sun\", \"output\": \"ring\","
               " \"speed_limit_rad_s\": {\"suns\": 10}}",
               PT_E_SCHEMA, "/speed_limit_rad_s/suns: unknown key (did you mean \"sun\"?)");
    pt_planetary *p = make(paper);
    double a, b, c;
    CHECK_ERR(pt_planetary_speed(&a, p, (pt_pg_member)3, 1.0, 1.0, 1.0), PT_E_INVALID_ARG,
              "planetary: member 3 is not one of 0 (sun), 1 (carrier), 2 (ring)");
    CHECK_ERR(pt_planetary_speed(&a, p, PT_PG_SUN, 1.0, NAN, 1.0), PT_E_RANGE, "planetary: w_carrier = nan is not finite");
    CHECK(a == 0.0);
    CHECK_ERR(pt_planetary_torques(&a, &b, &c, p, PT_PG_RING, INFINITY), PT_E_RANGE,
              "planetary: torque = inf is not finite");
    CHECK_ERR(pt_planetary_engine_point(&a, &b, &c, p, 1.0, 1.0, NAN), PT_E_RANGE,
              "planetary: w_motor = nan is not finite");
    CHECK(a == 0.0 && b == 0.0 && c == 0.0);
    pt_planetary_free(p);
    pt_planetary_free(NULL);
}

int main(void)
{
    test_willis();
    test_torques_and_power();
    test_engine_point();
    test_paper002_chain();
    test_limits_and_arrays();
    test_round_trip_check_builtin();
    test_bad_inputs();
    return pt_test_done("planetary");
}
