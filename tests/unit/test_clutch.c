/* Clutch: the Coulomb model in each state, the open/slipping/locked
 * transitions, a two-inertia engagement whose friction loss matches the
 * textbook kinetic-energy loss, efficiency by power direction, JSON round
 * trip and bad inputs with their exact messages. */
#include <stdlib.h>

#include "components/clutch.h"
#include "pt_test.h"

static pt_clutch *make(const char *json)
{
    pt_clutch *c = NULL;
    pt_status s = pt_clutch_new_from_json(&c, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "make: %s: %s\n", pt_status_name(s), pt_last_error());
    CHECK(s == PT_OK && c != NULL);
    return c;
}

static void test_states(void)
{
    pt_clutch *c = make("{\"type\": \"clutch\", \"torque_capacity_nm\": 300}");
    if (!c) return;
    double t, to, cap, inertia;
    pt_clutch_state st;
    CHECK_OK(pt_clutch_capacity(&cap, &inertia, c));
    CHECK(cap == 300.0 && inertia == 0.0);
    /* open: nothing passes, whatever the torque and slip */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_OPEN, 1.0, 250.0, 200.0, 50.0));
    CHECK(t == 0.0 && to == 0.0 && st == PT_CLUTCH_OPEN);
    /* locked within capacity: passes the input torque */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, 200.0, 150.0, 150.0));
    CHECK(t == 200.0 && to == 200.0 && st == PT_CLUTCH_LOCKED);
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, -300.0, 150.0, 150.0)); /* at capacity */
    CHECK(t == -300.0 && st == PT_CLUTCH_LOCKED);
    /* locked beyond capacity: breaks loose, capacity in the input's direction */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, 400.0, 150.0, 150.0));
    CHECK(t == 300.0 && st == PT_CLUTCH_SLIPPING);
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, -400.0, 150.0, 150.0));
    CHECK(t == -300.0 && st == PT_CLUTCH_SLIPPING);
    /* partial engagement scales the capacity: 0.5 * 300 = 150 < 200 */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 0.5, 200.0, 150.0, 150.0));
    CHECK(t == 150.0 && st == PT_CLUTCH_SLIPPING);
    /* slipping: capacity * engagement * sign(slip), independent of t_in */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 0.6, 20.0, 100.0, 80.0));
    CHECK_NEAR(t, 180.0, 1e-12);
    CHECK(st == PT_CLUTCH_SLIPPING);
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 0.6, 20.0, 80.0, 100.0));
    CHECK_NEAR(t, -180.0, 1e-12);
    /* zero slip: sticks if the input torque is within capacity, else slips */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 0.6, 100.0, 90.0, 90.0));
    CHECK(t == 100.0 && st == PT_CLUTCH_LOCKED);
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 0.6, -250.0, 90.0, 90.0));
    CHECK_NEAR(t, -180.0, 1e-12);
    CHECK(st == PT_CLUTCH_SLIPPING);
    /* slip loss T * slip */
    double p;
    CHECK_OK(pt_clutch_slip_loss(&p, c, 180.0, 20.0));
    CHECK_NEAR(p, 3600.0, 1e-12);
    CHECK_OK(pt_clutch_slip_loss(&p, c, -180.0, -20.0));
    CHECK_NEAR(p, 3600.0, 1e-12);
    CHECK_ERR(pt_clutch_slip_loss(&p, c, 180.0, -20.0), PT_E_RANGE,
              "clutch: friction torque 180 N m acts against the slip -20 rad/s (Coulomb friction acts in the "
              "direction of slip)");
    CHECK(p == 0.0);
    pt_clutch_free(c);

    /* a zero-slip band (Karnopp): |slip| <= 0.5 sticks */
    c = make("{\"torque_capacity_nm\": 300, \"lock_slip_rad_s\": 0.5}");
    if (!c) return;
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 1.0, 100.0, 100.3, 100.0));
    CHECK(t == 100.0 && st == PT_CLUTCH_LOCKED);
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_SLIPPING, 1.0, 100.0, 100.6, 100.0));
    CHECK(t == 300.0 && st == PT_CLUTCH_SLIPPING);
    pt_clutch_free(c);
}

static void test_efficiency_direction(void)
{
    pt_clutch *c = make("{\"torque_capacity_nm\": 300, \"efficiency\": 0.97, \"inertia_kg_m2\": 0.05}");
    if (!c) return;
    double t, to, cap, in;
    pt_clutch_state st;
    CHECK_OK(pt_clutch_capacity(&cap, &in, c));
    CHECK(in == 0.05);
    /* input drives: eta * T (paper 001 eq. 1, eta_c T_ci) */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, 200.0, 100.0, 100.0));
    CHECK_NEAR(to, 194.0, 1e-12);
    /* output drives the input (engine braking): the output gives T / eta */
    CHECK_OK(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, -200.0, 100.0, 100.0));
    CHECK_NEAR(to, -200.0 / 0.97, 1e-12);
    /* both directions lose power: P_in - P_out >= 0 */
    const double tins[2] = {200.0, -200.0};
    for (int k = 0; k < 2; ++k) {
        pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, tins[k], 100.0, 100.0);
        CHECK(t * 100.0 - to * 100.0 > 0.0);
    }
    pt_clutch_free(c);
}

/* Engaging a slipping clutch between two free inertias (J1 = 0.2 at 200
 * rad/s, J2 = 2 at 0) with no other torque: momentum is conserved and the
 * friction loss equals the kinetic-energy loss, 0.5 J1 J2 / (J1 + J2) dw^2
 * = 3636.36 J (textbook). The clutch then stays locked. */
static void test_two_inertia_engagement(void)
{
    pt_clutch *c = make("{\"torque_capacity_nm\": 100, \"lock_slip_rad_s\": 0.5}");
    if (!c) return;
    const double j1 = 0.2, j2 = 2.0, dt = 1e-4;
    double w1 = 200.0, w2 = 0.0, loss = 0.0;
    pt_clutch_state st = PT_CLUTCH_SLIPPING;
    int steps = 0, locked_at = -1, transitions = 0;
    for (; steps < 20000; ++steps) {
        double t, to, p;
        pt_clutch_state next;
        pt_clutch_torque(&t, &to, &next, c, st, 1.0, 0.0, w1, w2);
        if (next != st) ++transitions;
        if (next == PT_CLUTCH_LOCKED && locked_at < 0) {
            locked_at = steps;
            double w = (j1 * w1 + j2 * w2) / (j1 + j2); /* shafts join */
            loss += 0.5 * j1 * w1 * w1 + 0.5 * j2 * w2 * w2 - 0.5 * (j1 + j2) * w * w; /* residual slip */
            w1 = w2 = w;
        }
        st = next;
        if (st == PT_CLUTCH_SLIPPING) {
            CHECK_OK(pt_clutch_slip_loss(&p, c, t, w1 - w2));
            loss += p * dt;
            w1 -= t / j1 * dt;
            w2 += to / j2 * dt;
        }
    }
    double t_lock = 200.0 / (100.0 * (1.0 / j1 + 1.0 / j2)); /* 0.3636 s */
    CHECK(st == PT_CLUTCH_LOCKED && transitions == 1);
    CHECK_NEAR(locked_at * dt, t_lock, 1e-3);
    CHECK_NEAR(w1, 200.0 * j1 / (j1 + j2), 1e-9); /* momentum conserved: 18.18 rad/s */
    CHECK_REL(loss, 0.5 * j1 * j2 / (j1 + j2) * 200.0 * 200.0, 1e-3);
    pt_clutch_free(c);
}

static void test_round_trip_and_check(void)
{
    pt_clutch *c = make("{\"torque_capacity_nm\": 250.5, \"efficiency\": 0.99, \"inertia_kg_m2\": 0.01,"
                        " \"lock_slip_rad_s\": 0.1, \"source\": {\"note\": \"ignored\"}}"), *d = NULL;
    if (!c) return;
    char a[1024], b[1024];
    size_t na, nb;
    CHECK_OK(pt_clutch_to_json(a, sizeof a, &na, c));
    CHECK_OK(pt_clutch_new_from_json(&d, a, strlen(a)));
    CHECK_OK(pt_clutch_to_json(b, sizeof b, &nb, d));
    CHECK(strcmp(a, b) == 0);
    double t1, t2, o1, o2;
    pt_clutch_state s1, s2;
    pt_clutch_torque(&t1, &o1, &s1, c, PT_CLUTCH_SLIPPING, 0.7, 10.0, 50.0, 40.0);
    pt_clutch_torque(&t2, &o2, &s2, d, PT_CLUTCH_SLIPPING, 0.7, 10.0, 50.0, 40.0);
    CHECK(t1 == t2 && o1 == o2 && s1 == s2);
    pt_clutch_free(c);
    pt_clutch_free(d);
    char line[256];
    const char *doc = "{\"type\": \"clutch\", \"torque_capacity_nm\": 400, \"efficiency\": 0.98}";
    CHECK_OK(pt_check_json(line, sizeof line, &na, doc, strlen(doc)));
    CHECK(strcmp(line, "clutch: capacity 400 N m, efficiency 0.98") == 0);
}

static void expect_bad(const char *json, pt_status status, const char *msg)
{
    pt_clutch *c = (pt_clutch *)1;
    CHECK_ERR(pt_clutch_new_from_json(&c, json, strlen(json)), status, msg);
    CHECK(c == NULL);
}

static void test_bad_inputs(void)
{
    expect_bad("{\"type\": \"clutch\"}", PT_E_SCHEMA, "/torque_capacity_nm: required key is missing (expected a number > 0)");
    expect_bad("{\"torque_capacity_nm\": 0}", PT_E_RANGE, "/torque_capacity_nm: expected a number > 0, got 0");
    expect_bad("{\"torque_capacity_nm\": 300, \"efficiency\": 0}", PT_E_RANGE,
               "/efficiency: expected a number in (0, 1], got 0");
    expect_bad("{\"torque_capacity_nm\": 300, \"capacity\": 1}", PT_E_SCHEMA,
               "/capacity: unknown key (expected one of: type, torque_capacity_nm, efficiency, inertia_kg_m2, "
               "lock_slip_rad_s)");
    expect_bad("{\"torque_capacity_nm\": \"300\"}", PT_E_SCHEMA, "/torque_capacity_nm: expected a number > 0, got a string");
    pt_clutch *c = make("{\"torque_capacity_nm\": 300}");
    double t, to;
    pt_clutch_state st;
    CHECK_ERR(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.5, 1.0, 1.0, 1.0), PT_E_RANGE,
              "clutch: engagement = 1.5 is outside [0, 1]");
    CHECK(t == 0.0 && to == 0.0 && st == PT_CLUTCH_OPEN);
    CHECK_ERR(pt_clutch_torque(&t, &to, &st, c, (pt_clutch_state)7, 1.0, 1.0, 1.0, 1.0), PT_E_INVALID_ARG,
              "clutch: state 7 is not one of 0 (open), 1 (slipping), 2 (locked)");
    CHECK_ERR(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, NAN, 1.0, 1.0, 1.0), PT_E_RANGE,
              "clutch: engagement = nan is outside [0, 1]");
    CHECK_ERR(pt_clutch_torque(&t, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, 1.0, INFINITY, 1.0), PT_E_RANGE,
              "clutch: w_in = inf is not finite");
    CHECK_ERR(pt_clutch_torque(NULL, &to, &st, c, PT_CLUTCH_LOCKED, 1.0, 1.0, 1.0, 1.0), PT_E_INVALID_ARG,
              "pt_clutch_torque: NULL argument");
    pt_clutch_free(c);
    pt_clutch_free(NULL);
    CHECK_ERR(pt_clutch_new_builtin(&c, "nope"), PT_E_NOT_FOUND,
              "(root): no built-in clutch named \"nope\" (available: none)");
}

int main(void)
{
    test_states();
    test_efficiency_direction();
    test_two_inertia_engagement();
    test_round_trip_and_check();
    test_bad_inputs();
    return pt_test_done("clutch");
}
