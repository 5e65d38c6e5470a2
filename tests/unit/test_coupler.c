/* Torque coupler (paper 000): T3 = S1 T1 + S2 T2, w3 = w1/S1 = w2/S2, power
 * conservation with path efficiencies in both directions, splits and their
 * round trips, JSON round trip and bad inputs. */
#include <stdlib.h>

#include "components/coupler.h"
#include "pt_test.h"

static pt_coupler *make(const char *json)
{
    pt_coupler *c = NULL;
    pt_status s = pt_coupler_new_from_json(&c, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "make: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK && c != NULL);
    return c;
}

static void test_ideal_hand_values(void)
{
    pt_coupler *c = make("{\"type\": \"torque_coupler\", \"ratio_1\": 2, \"ratio_2\": 3}");
    if (!c) return;
    double w1, w2, t3, w3, t1, t2;
    CHECK_OK(pt_coupler_input_speeds(&w1, &w2, c, 100.0));
    CHECK(w1 == 200.0 && w2 == 300.0);
    /* T3 = 2*50 + 3*20 = 160 N m at 100 rad/s; 16 kW = 50*200 + 20*300 */
    CHECK_OK(pt_coupler_output(&t3, &w3, c, 50.0, 200.0, 20.0, 300.0));
    CHECK(t3 == 160.0 && w3 == 100.0);
    CHECK_REL(t3 * w3, 50.0 * 200.0 + 20.0 * 300.0, 1e-15);
    /* 60 of the 160 N m through input 2: T1 = 100/2, T2 = 60/3 */
    CHECK_OK(pt_coupler_split(&t1, &t2, c, 160.0, 100.0, 0.375));
    CHECK_NEAR(t1, 50.0, 1e-12);
    CHECK_NEAR(t2, 20.0, 1e-12);
    CHECK_OK(pt_coupler_split_t2(&t1, c, 160.0, 100.0, 20.0));
    CHECK_NEAR(t1, 50.0, 1e-12);
    /* limits: all through one input */
    CHECK_OK(pt_coupler_split(&t1, &t2, c, 160.0, 100.0, 0.0));
    CHECK(t1 == 80.0 && t2 == 0.0);
    CHECK_OK(pt_coupler_split(&t1, &t2, c, 160.0, 100.0, 1.0));
    CHECK(t1 == 0.0 && t2 == 160.0 / 3.0);
    /* shafts geared rigidly: incompatible speeds are refused */
    CHECK_ERR(pt_coupler_output(&t3, &w3, c, 50.0, 200.0, 20.0, 310.0), PT_E_INFEASIBLE,
              "torque_coupler: input speeds are not kinematically compatible: w1/S1 = 100 rad/s but w2/S2 = "
              "103.33333333333333 rad/s");
    CHECK(t3 == 0.0 && w3 == 0.0);
    pt_coupler_free(c);
}

/* T3 w3 = eta (T1 w1 + T2 w2) when both paths drive (1e-12 relative); a
 * path driven from the output receives eta times the power; losses >= 0. */
static void test_power_conservation(void)
{
    pt_coupler *c = make("{\"ratio_1\": 2.5, \"ratio_2\": 4.1, \"efficiency_1\": 0.93, \"efficiency_2\": 0.93}");
    if (!c) return;
    const double eta = 0.93;
    double t3, w3, w1, w2;
    CHECK_OK(pt_coupler_input_speeds(&w1, &w2, c, 87.0));
    CHECK_OK(pt_coupler_output(&t3, &w3, c, 120.0, w1, 45.0, w2));
    CHECK_REL(t3 * w3, eta * (120.0 * w1 + 45.0 * w2), 1e-12);
    /* the sweep: output speed both ways, output torque both ways, shares
     * inside and outside [0, 1] */
    int negative_loss = 0, mismatched = 0;
    for (int i = -2; i <= 2; ++i)
        for (int j = -3; j <= 3; ++j)
            for (int q = -4; q <= 8; ++q) {
                double ws = 40.0 * i, ts = 150.0 * j, share = 0.25 * q, t1, t2;
                pt_coupler_split(&t1, &t2, c, ts, ws, share);
                pt_coupler_input_speeds(&w1, &w2, c, ws);
                double p1 = t1 * w1, p2 = t2 * w2, p3 = ts * ws;
                if (p1 + p2 - p3 < -1e-9) ++negative_loss;
                /* path by path: driving delivers eta P_k, driven receives eta P3_k */
                double p31 = (1.0 - share) * ts * ws, p32 = share * ts * ws;
                double e1 = p1 > 0 ? eta * p1 : p1 / eta, e2 = p2 > 0 ? eta * p2 : p2 / eta;
                if (fabs(e1 - p31) > 1e-9 * (1 + fabs(p31)) || fabs(e2 - p32) > 1e-9 * (1 + fabs(p32))) ++mismatched;
                /* forward round trip: the inputs rebuild the demand */
                double t3b, w3b;
                pt_coupler_output(&t3b, &w3b, c, t1, w1, t2, w2);
                if (fabs(t3b - ts) > 1e-12 * (1 + fabs(ts)) || w3b != ws) ++mismatched;
            }
    CHECK(negative_loss == 0);
    CHECK(mismatched == 0);
    /* motor recuperating while the engine drives (paper 000 hybrid mode
     * with charging): T2 < 0 at w2 > 0 */
    CHECK_OK(pt_coupler_input_speeds(&w1, &w2, c, 50.0));
    CHECK_OK(pt_coupler_output(&t3, &w3, c, 100.0, w1, -30.0, w2));
    CHECK_REL(t3, 2.5 * 100.0 * eta + 4.1 * -30.0 / eta, 1e-15);
    CHECK_REL(t3 * w3, eta * 100.0 * w1 + -30.0 * w2 / eta, 1e-12);
    pt_coupler_free(c);
}

static void test_arrays(void)
{
    pt_coupler *c = make("{\"ratio_1\": 2, \"ratio_2\": 3, \"efficiency_1\": 0.9, \"efficiency_2\": 0.95}");
    if (!c) return;
    enum { N = 21 };
    double share[N], t1[N], t2[N];
    for (int k = 0; k < N; ++k) share[k] = -0.5 + 0.1 * k;
    CHECK_OK(pt_coupler_split_array(t1, t2, c, 300.0, 80.0, share, N));
    for (int k = 0; k < N; ++k) {
        double a, b;
        pt_coupler_split(&a, &b, c, 300.0, 80.0, share[k]);
        CHECK(a == t1[k] && b == t2[k]);
    }
    share[4] = NAN;
    CHECK_ERR(pt_coupler_split_array(t1, t2, c, 300.0, 80.0, share, N), PT_E_RANGE,
              "torque_coupler: share2[4] = nan is not finite");
    CHECK(t1[4] == 0.0 && t2[4] == 0.0 && t1[5] != 0.0);
    CHECK_ERR(pt_coupler_split_array(t1, t2, c, INFINITY, 80.0, share, N), PT_E_RANGE,
              "torque_coupler: t3 = inf is not finite");
    CHECK(t1[0] == 0.0 && t2[N - 1] == 0.0);
    pt_coupler_free(c);
}

static void test_round_trip_and_check(void)
{
    pt_coupler *c = make("{\"ratio_1\": 1.7, \"ratio_2\": 7.38, \"efficiency_1\": 0.96, \"efficiency_2\": 0.97}"),
               *d = NULL;
    if (!c) return;
    char a[1024], b[1024];
    size_t na, nb;
    CHECK_OK(pt_coupler_to_json(a, sizeof a, &na, c));
    CHECK_OK(pt_coupler_new_from_json(&d, a, strlen(a)));
    CHECK_OK(pt_coupler_to_json(b, sizeof b, &nb, d));
    CHECK(strcmp(a, b) == 0);
    double x1, x2, y1, y2;
    pt_coupler_split(&x1, &x2, c, -120.0, 33.0, 0.3);
    pt_coupler_split(&y1, &y2, d, -120.0, 33.0, 0.3);
    CHECK(x1 == y1 && x2 == y2);
    pt_coupler_free(c);
    pt_coupler_free(d);
    char line[256];
    const char *doc = "{\"type\": \"torque_coupler\", \"ratio_1\": 1, \"ratio_2\": 2.5}";
    CHECK_OK(pt_check_json(line, sizeof line, &na, doc, strlen(doc)));
    CHECK(strcmp(line, "torque_coupler: S1 1, S2 2.5, efficiencies 1 and 1") == 0);
}

static void expect_bad(const char *json, pt_status status, const char *msg)
{
    pt_coupler *c = (pt_coupler *)1;
    CHECK_ERR(pt_coupler_new_from_json(&c, json, strlen(json)), status, msg);
    CHECK(c == NULL);
}

static void test_bad_inputs(void)
{
    expect_bad("{\"type\": \"torque_coupler\", \"ratio_2\": 3}", PT_E_SCHEMA,
               "/ratio_1: required key is missing (expected a number in (0, 1000])");
    expect_bad("{\"ratio_1\": 2, \"ratio_2\": -3}", PT_E_RANGE, "/ratio_2: expected a number in (0, 1000], got -3");
    expect_bad("{\"ratio_1\": 2, \"ratio_2\": 3, \"efficiency_1\": 1.5}", PT_E_RANGE,
               "/efficiency_1: expected a number in (0, 1], got 1.5");
    expect_bad("{\"ratio_1\": 2, \"ratio_2\": 3, \"efficiency\": 0.9}", PT_E_SCHEMA,
               "/efficiency: unknown key (did you mean \"efficiency_1\"?)");
    expect_bad("{\"type\": \"coupler\", \"ratio_1\": 2, \"ratio_2\": 3}", PT_E_SCHEMA,
               "/type: expected \"torque_coupler\", got \"coupler\"");
    pt_coupler *c = make("{\"ratio_1\": 2, \"ratio_2\": 3}");
    double a, b;
    CHECK_ERR(pt_coupler_output(&a, &b, c, NAN, 1.0, 1.0, 1.5), PT_E_RANGE, "torque_coupler: t1 = nan is not finite");
    CHECK_ERR(pt_coupler_input_speeds(&a, &b, c, -INFINITY), PT_E_RANGE, "torque_coupler: w3 = -inf is not finite");
    CHECK(a == 0.0 && b == 0.0);
    CHECK_ERR(pt_coupler_split(&a, &b, c, 1.0, 1.0, INFINITY), PT_E_RANGE, "torque_coupler: share2 = inf is not finite");
    CHECK_ERR(pt_coupler_split_t2(&a, c, 1.0, 1.0, NAN), PT_E_RANGE, "torque_coupler: t2 = nan is not finite");
    CHECK_ERR(pt_coupler_split(NULL, &b, c, 1.0, 1.0, 0.5), PT_E_INVALID_ARG, "pt_coupler_split: NULL argument");
    pt_coupler_free(c);
    pt_coupler_free(NULL);
}

int main(void)
{
    test_ideal_hand_values();
    test_power_conservation();
    test_arrays();
    test_round_trip_and_check();
    test_bad_inputs();
    return pt_test_done("coupler");
}
