/* Rint battery: eq. 11 current against hand values, the Voc^2/(4R) limit,
 * power limits, eq. 12-13 SOC steps and coulombic asymmetry, stored energy,
 * temperature selection, pack scaling, scaling laws, round trips and
 * bad-input messages. */
#include <stdlib.h>

#include "components/battery.h"
#include "pt_test.h"

static pt_battery *battery_from(const char *json)
{
    pt_battery *b = NULL;
    pt_status s = pt_battery_new_from_json(&b, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "battery_from: %s\n", pt_last_error());
    CHECK(s == PT_OK);
    return b;
}

/* Module: Voc 10/12/13 V at SOC 0/0.5/1, R_dis 0.02/0.01/0.01, R_chg
 * 0.03/0.02/0.01 ohm, 5 Ah. Pack 10 series x 2 parallel: Voc x 10, R x 5,
 * 10 Ah, 80..140 V, 200 A discharge, 100 A charge. */
static const char *HAND =
    "{\"type\": \"battery\", \"soc\": [0, 0.5, 1], \"voc_v\": [10, 12, 13], \"r_dis_ohm\": [0.02, 0.01, 0.01],"
    " \"r_chg_ohm\": [0.03, 0.02, 0.01], \"capacity_ah\": 5, \"coulombic_efficiency\": 0.9,"
    " \"modules_in_series\": 10, \"strings_in_parallel\": 2, \"min_voltage_v\": 8, \"max_voltage_v\": 14,"
    " \"max_discharge_current_a\": 100, \"max_charge_current_a\": 50, \"module_mass_kg\": 1.5}";

static void test_pack_values(void)
{
    pt_battery *b = battery_from(HAND);
    if (!b) return;
    double v, rd, rc;
    CHECK_OK(pt_battery_open_circuit(&v, &rd, &rc, b, 0.5));
    CHECK_REL(v, 120.0, 1e-15);
    CHECK_REL(rd, 0.05, 1e-15);
    CHECK_REL(rc, 0.1, 1e-15);
    CHECK_OK(pt_battery_open_circuit(&v, NULL, NULL, b, 0.25)); /* linear between nodes */
    CHECK_REL(v, 110.0, 1e-15);
    /* SOC edges are nodes; beyond them PT_E_RANGE at the edge value */
    CHECK_OK(pt_battery_open_circuit(&v, NULL, NULL, b, 0.0));
    CHECK(v == 100.0);
    CHECK_OK(pt_battery_open_circuit(&v, NULL, NULL, b, 1.0));
    CHECK(v == 130.0);
    CHECK_ERR(pt_battery_open_circuit(&v, NULL, NULL, b, 1.1), PT_E_RANGE, "battery: SOC = 1.1 is outside [0, 1]");
    CHECK(v == 130.0);
    CHECK_ERR(pt_battery_open_circuit(&v, NULL, NULL, b, NAN), PT_E_RANGE, "battery: SOC = nan is not finite");
    CHECK(v == 100.0);
    double x;
    CHECK_OK(pt_battery_param(&x, b, PT_BATTERY_CAPACITY_AH));
    CHECK(x == 10.0);
    CHECK_OK(pt_battery_param(&x, b, PT_BATTERY_MAX_VOLTAGE_V));
    CHECK(x == 140.0);
    CHECK_OK(pt_battery_param(&x, b, PT_BATTERY_MAX_DISCHARGE_CURRENT_A));
    CHECK(x == 200.0);
    CHECK_OK(pt_battery_param(&x, b, PT_BATTERY_MASS_KG));
    CHECK(x == 30.0);
    CHECK_ERR(pt_battery_param(&x, b, PT_BATTERY_MAX_CHARGE_POWER_W), PT_E_NOT_FOUND,
              "battery: max_charge_power_w is not set");
    CHECK(x == 0.0);
    pt_battery_free(b);
}

static void test_current_eq11(void)
{
    pt_battery *b = battery_from(HAND);
    if (!b) return;
    double i, v;
    /* 10 kW at SOC 0.5: I = (120 - sqrt(120^2 - 4·0.05·10^4)) / 0.1 = 86.4466 A */
    CHECK_OK(pt_battery_current(&i, b, 0.5, 10000.0));
    CHECK_REL(i, (120.0 - sqrt(12400.0)) / 0.1, 1e-13);
    CHECK_REL(120.0 * i - 0.05 * i * i, 10000.0, 1e-14); /* P = Voc I - R I^2 */
    CHECK_OK(pt_battery_terminal_voltage(&v, b, 0.5, i));
    CHECK_REL(v * i, 10000.0, 1e-14);
    {
        const double s3[3] = {0.5, 0.5, 1.2}, i3[3] = {i, -40.0, 1.0};
        double v3[3];
        CHECK_ERR(pt_battery_terminal_voltage_array(v3, b, s3, i3, 3), PT_E_RANGE, "battery: SOC[2] = 1.2 is outside [0, 1]");
        CHECK(v3[0] == v);
        CHECK_REL(v3[1], 120.0 + 0.1 * 40.0, 1e-15); /* charging raises the voltage by R_chg |I| */
        CHECK_REL(v3[2], 130.0 - 0.05 * 1.0, 1e-15);   /* evaluated at SOC 1 */
    }
    /* charging 5 kW uses R_chg = 0.1: I = -10^4 / (120 + sqrt(14400 + 2000)) */
    CHECK_OK(pt_battery_current(&i, b, 0.5, -5000.0));
    CHECK_REL(i, -10000.0 / (120.0 + sqrt(16400.0)), 1e-14);
    CHECK_REL(120.0 * i - 0.1 * i * i, -5000.0, 1e-14);
    CHECK_OK(pt_battery_current(&i, b, 0.5, 0.0));
    CHECK(i == 0.0);
    /* beyond Voc^2/(4R) = 72 kW: infeasible, the current at the maximum */
    CHECK_ERR(pt_battery_current(&i, b, 0.5, 80000.0), PT_E_INFEASIBLE,
              "battery: power = 80000 W is beyond the largest discharge power Voc^2/(4R) = 72000 W at SOC 0.5");
    CHECK_REL(i, 1200.0, 1e-15);
    /* within Voc^2/4R but beyond the 200 A limit: eq. 11 current, flagged */
    CHECK_ERR(pt_battery_current(&i, b, 0.5, 50000.0), PT_E_INFEASIBLE,
              "battery: power = 50000 W at SOC 0.5 is beyond the discharge current limit (536.6750419289201 A against "
              "200 A)");
    CHECK_REL(i, (120.0 - sqrt(4400.0)) / 0.1, 1e-13);
    /* charging 20 kW at SOC 1: 130 V + R·I would exceed 140 V (and 100 A) */
    CHECK(pt_battery_current(&i, b, 1.0, -20000.0) == PT_E_INFEASIBLE);
    CHECK_ERR(pt_battery_current(&i, b, 1.5, 1000.0), PT_E_RANGE, "battery: SOC = 1.5 is outside [0, 1]");
    CHECK(isfinite(i));
    CHECK_ERR(pt_battery_current(&i, b, 0.5, INFINITY), PT_E_RANGE,
              "battery: point (SOC = 0.5, power = inf W) is not finite");
    CHECK(i == 0.0);
    /* energy consistency over a sweep: P_terminal = Voc I - I^2 R, in both directions */
    double worst = 0.0;
    for (int k = 0; k <= 100; ++k)
        for (int j = -20; j <= 20; ++j) {
            double soc = k / 100.0, p = 1000.0 * j, voc, rd, rc;
            pt_battery_current(&i, b, soc, p);
            pt_battery_open_circuit(&voc, &rd, &rc, b, soc);
            double r = i >= 0 ? rd : rc, e = fabs(voc * i - i * i * r - p);
            if (e > worst) worst = e;
        }
    CHECK(worst < 1e-9); /* W, on powers up to 20 kW */
    /* the array form is the single form, with flags */
    const double soc[5] = {0.5, 0.5, 0.5, 2.0, NAN}, pw[5] = {10000.0, 80000.0, 50000.0, 1.0, 1.0};
    double ia[5], is;
    int32_t f[5];
    CHECK_ERR(pt_battery_current_array(ia, f, b, soc, pw, 5), PT_E_INFEASIBLE,
              "battery: power[1] = 80000 W is beyond the largest discharge power Voc^2/(4R) = 72000 W at SOC 0.5");
    CHECK(f[0] == 0 && f[1] == PT_BATTERY_FLAG_POWER && f[2] == PT_BATTERY_FLAG_LIMIT && f[3] == PT_BATTERY_FLAG_SOC &&
          f[4] == PT_BATTERY_FLAG_INPUT);
    for (int k = 0; k < 5; ++k) {
        CHECK(isfinite(ia[k]));
        pt_battery_current(&is, b, soc[k], pw[k]);
        CHECK(is == ia[k]);
    }
    pt_battery_free(b);
}

static void test_power_limits(void)
{
    pt_battery *b = battery_from(HAND);
    if (!b) return;
    double hi, lo;
    /* SOC 0.5: discharge limited by 200 A: 120·200 - 0.05·200^2 = 22 kW;
     * charge by 100 A: -(120·100 + 0.1·100^2) = -13 kW */
    CHECK_OK(pt_battery_power_limits(&hi, &lo, b, 0.5));
    CHECK_REL(hi, 22000.0, 1e-15);
    CHECK_REL(lo, -13000.0, 1e-15);
    /* at the limits the current query is feasible, just beyond it is not */
    double i;
    CHECK_OK(pt_battery_current(&i, b, 0.5, hi));
    CHECK_REL(i, 200.0, 1e-12);
    CHECK_OK(pt_battery_current(&i, b, 0.5, lo));
    CHECK_REL(i, -100.0, 1e-12);
    CHECK(pt_battery_current(&i, b, 0.5, hi * 1.001) == PT_E_INFEASIBLE);
    /* SOC 1 (Voc 130 V, R_chg 0.05): charge limited by the voltage, |I| <= (140 - 130)/0.05 = 200 A,
     * then by 100 A: -(130·100 + 0.05·100^2) = -13.5 kW */
    CHECK_OK(pt_battery_power_limits(&hi, &lo, b, 1.0));
    CHECK_REL(lo, -13500.0, 1e-15);
    /* without current limits: discharge at the voltage limit, (100 - 80)/0.1 = 200 A at SOC 0 */
    pt_battery *u = battery_from("{\"soc\": [0, 1], \"voc_v\": [10, 13], \"r_dis_ohm\": [0.01, 0.01],"
                                 " \"r_chg_ohm\": [0.01, 0.01], \"capacity_ah\": 5, \"max_voltage_v\": 13.5,"
                                 " \"min_voltage_v\": 2}");
    if (u) {
        /* SOC 0: I = min(Voc/2R = 500, (10 - 2)/0.01 = 800) -> Voc^2/4R = 2500 W */
        CHECK_OK(pt_battery_power_limits(&hi, &lo, u, 0.0));
        CHECK_REL(hi, 2500.0, 1e-15);
        /* charge: (13.5 - 10)/0.01 = 350 A -> 10·350 + 0.01·350^2 = 4725 W */
        CHECK_REL(lo, -4725.0, 1e-13);
        /* SOC 1: Voc 13 V: (13.5 - 13)/0.01 = 50 A -> 650 + 25 */
        CHECK_OK(pt_battery_power_limits(&hi, &lo, u, 1.0));
        CHECK_REL(lo, -675.0, 1e-13);
        const double socs[3] = {0.0, 1.0, -0.5};
        double his[3], los[3];
        CHECK_ERR(pt_battery_power_limits_array(his, los, u, socs, 3), PT_E_RANGE,
                  "battery: SOC[2] = -0.5 is outside [0, 1]");
        CHECK_REL(his[0], 2500.0, 1e-15);
        CHECK_REL(los[1], -675.0, 1e-13);
        CHECK(his[2] == his[0]);
    }
    pt_battery_free(u);
    pt_battery_free(b);
}

static void test_soc_and_energy(void)
{
    pt_battery *b = battery_from(HAND);
    if (!b) return;
    double d;
    /* eq. 12: 10 A for 36 s from 10 Ah is 0.01 of charge */
    CHECK_OK(pt_battery_soc_step(&d, b, 10.0, 36.0));
    CHECK_REL(d, -0.01, 1e-15);
    /* eq. 13: charging stores 0.9 of the charge */
    CHECK_OK(pt_battery_soc_step(&d, b, -10.0, 36.0));
    CHECK_REL(d, 0.009, 1e-15);
    /* a charge/discharge round trip of the same charge loses 10 % of it */
    double up, down;
    pt_battery_soc_step(&up, b, -50.0, 72.0);
    pt_battery_soc_step(&down, b, 50.0, 72.0);
    CHECK_REL(up + down, -0.1 * 0.1, 1e-13);
    CHECK_ERR(pt_battery_soc_step(&d, b, 10.0, -1.0), PT_E_RANGE,
              "battery: SOC step needs a finite current and dt >= 0 with a finite product, got current = 10 A, dt = -1 s");
    /* finite inputs whose product overflows: refused, not an infinite SOC change */
    d = 1.0;
    CHECK_ERR(pt_battery_soc_step(&d, b, 1e200, 1e200), PT_E_RANGE,
              "battery: SOC step needs a finite current and dt >= 0 with a finite product, got current = 1e+200 A, dt = 1e+200 s");
    CHECK(d == 0.0);
    const double cur[3] = {10.0, -10.0, NAN};
    double ds[3];
    CHECK_ERR(pt_battery_soc_step_array(ds, b, cur, 3, 36.0), PT_E_RANGE,
              "battery: SOC step needs a finite current and dt >= 0 with a finite product, got current[2] = nan A, dt = 36 s");
    CHECK_REL(ds[0], -0.01, 1e-15);
    CHECK_REL(ds[1], 0.009, 1e-15);
    CHECK(ds[2] == 0.0);
    /* discharging the whole 10 Ah at 100 A takes 360 s, in 1 s steps */
    double soc = 1.0;
    for (int k = 0; k < 360; ++k) {
        pt_battery_soc_step(&d, b, 100.0, 1.0);
        soc += d;
    }
    CHECK_NEAR(soc, 0.0, 1e-12);
    /* stored energy: 3600·10·(0.5·(100 + 120)/2 + 0.5·(120 + 130)/2) = 4.23 MJ */
    double e;
    CHECK_OK(pt_battery_energy(&e, b, 0.0, 1.0));
    CHECK_REL(e, 4.23e6, 1e-15);
    CHECK_OK(pt_battery_param(&d, b, PT_BATTERY_ENERGY_J));
    CHECK_REL(d, 4.23e6, 1e-15);
    /* inside segments: 3600·10·(0.25·(110 + 120)/2 + 0.25·(120 + 125)/2) */
    CHECK_OK(pt_battery_energy(&e, b, 0.25, 0.75));
    CHECK_REL(e, 36000.0 * (28.75 + 30.625), 1e-14);
    CHECK_OK(pt_battery_energy(&e, b, 0.75, 0.25));
    CHECK_REL(e, -36000.0 * (28.75 + 30.625), 1e-14);
    CHECK_ERR(pt_battery_energy(&e, b, 0.5, 1.2), PT_E_RANGE, "battery: SOC = 1.2 is outside [0, 1]");
    /* the open-circuit energy of a small discharge is Voc·I·dt (to first order) */
    double i;
    pt_battery_current(&i, b, 0.5, 1000.0);
    pt_battery_soc_step(&d, b, i, 1.0);
    pt_battery_energy(&e, b, 0.5 + d, 0.5);
    CHECK_REL(e, 120.0 * i * 1.0, 1e-4);
    pt_battery_free(b);
}

static void test_scaling(void)
{
    pt_battery *b = battery_from(HAND), *c2 = NULL, *s20 = NULL;
    if (!b) return;
    CHECK_OK(pt_battery_scale_capacity(&c2, b, 2.0));
    CHECK_OK(pt_battery_scale_series(&s20, b, 20));
    if (!c2 || !s20) return;
    double v1, r1, v2, r2, x, y;
    /* capacity: Voc kept, R halved, Q doubled (paper 002) */
    pt_battery_open_circuit(&v1, &r1, NULL, b, 0.3);
    pt_battery_open_circuit(&v2, &r2, NULL, c2, 0.3);
    CHECK(v1 == v2);
    CHECK_REL(r2, r1 / 2, 1e-15);
    pt_battery_param(&x, c2, PT_BATTERY_CAPACITY_AH);
    CHECK(x == 20.0);
    /* twice the capacity carries twice the power at the same current density */
    pt_battery_current(&x, b, 0.3, 5000.0);
    pt_battery_current(&y, c2, 0.3, 10000.0);
    CHECK_REL(y, 2 * x, 1e-13);
    pt_battery_power_limits(&x, NULL, b, 0.3);
    pt_battery_power_limits(&y, NULL, c2, 0.3);
    CHECK_REL(y, 2 * x, 1e-14);
    /* series: 20 modules instead of 10: twice Voc and R, the same current for twice the power */
    pt_battery_open_circuit(&v2, &r2, NULL, s20, 0.3);
    CHECK_REL(v2, 2 * v1, 1e-15);
    CHECK_REL(r2, 2 * r1, 1e-15);
    pt_battery_current(&x, b, 0.3, 5000.0);
    pt_battery_current(&y, s20, 0.3, 10000.0);
    CHECK_REL(y, x, 1e-13);
    pt_battery_energy(&x, b, 0.0, 1.0);
    pt_battery_energy(&y, s20, 0.0, 1.0);
    CHECK_REL(y, 2 * x, 1e-15);
    /* the JSON key gives the same battery */
    char *j = malloc(strlen(HAND) + 40);
    snprintf(j, strlen(HAND) + 40, "%.*s, \"capacity_factor\": 2}", (int)strlen(HAND) - 1, HAND);
    pt_battery *k = battery_from(j);
    if (k) {
        char t1[4096], t2[4096];
        CHECK_OK(pt_battery_to_json(t1, sizeof t1, NULL, k));
        CHECK_OK(pt_battery_to_json(t2, sizeof t2, NULL, c2));
        CHECK(strcmp(t1, t2) == 0);
    }
    free(j);
    pt_battery *z = (pt_battery *)1;
    CHECK_ERR(pt_battery_scale_capacity(&z, b, -1.0), PT_E_RANGE,
              "pt_battery_scale_capacity: factor: expected a number > 0, got -1");
    CHECK(z == NULL);
    CHECK_ERR(pt_battery_scale_series(&z, b, 0), PT_E_RANGE,
              "pt_battery_scale_series: modules_in_series: expected an integer in [1, 100000], got 0");
    pt_battery_free(k);
    pt_battery_free(c2);
    pt_battery_free(s20);
    pt_battery_free(b);
}

static void test_builtins(void)
{
    pt_battery *n = NULL, *l = NULL;
    CHECK_OK(pt_battery_new_builtin(&n, "battery_nimh6_insight"));
    CHECK_OK(pt_battery_new_builtin(&l, "battery_li7_saft"));
    if (!n || !l) return;
    double v, rd, rc, x;
    /* Insight pack: 20 modules of ESS_NIMH6 */
    CHECK_OK(pt_battery_open_circuit(&v, &rd, &rc, n, 0.5));
    CHECK_REL(v, 20 * 7.6909, 1e-15);
    CHECK_REL(rd, 20 * 0.0268, 1e-15);
    CHECK_REL(rc, 20 * 0.0196, 1e-15);
    CHECK_OK(pt_battery_param(&x, n, PT_BATTERY_COULOMBIC_EFFICIENCY));
    CHECK(x == 0.905);
    CHECK_OK(pt_battery_param(&x, n, PT_BATTERY_CAPACITY_AH));
    CHECK(x == 6.0);
    /* Li7 at 25 C is the 25 C row, x 25 modules */
    CHECK_OK(pt_battery_open_circuit(&v, &rd, NULL, l, 0.4));
    CHECK_REL(v, 25 * 10.554, 1e-15);
    CHECK_REL(rd, 25 * 0.01479, 1e-15);
    CHECK_OK(pt_battery_param(&x, l, PT_BATTERY_CAPACITY_AH));
    CHECK(x == 7.035);
    /* halfway between the 0 C and 25 C rows */
    pt_battery *h = battery_from("{\"builtin\": \"battery_li7_saft\", \"temperature_c\": 12.5, \"modules_in_series\": 1}");
    if (h) {
        CHECK_OK(pt_battery_open_circuit(&v, &rd, NULL, h, 0.0));
        CHECK_REL(v, (10.32 + 9.372) / 2, 1e-15);
        CHECK_REL(rd, (0.1257 + 0.216) / 2, 1e-15);
        CHECK_OK(pt_battery_param(&x, h, PT_BATTERY_CAPACITY_AH));
        CHECK_REL(x, (5.943 + 7.035) / 2, 1e-15);
        CHECK_OK(pt_battery_param(&x, h, PT_BATTERY_COULOMBIC_EFFICIENCY));
        CHECK_REL(x, (0.968 + 0.99) / 2, 1e-15);
    }
    pt_battery_free(h);
    /* the last row is used exactly at the top of the axis */
    h = battery_from("{\"builtin\": \"battery_li7_saft\", \"temperature_c\": 41, \"modules_in_series\": 1}");
    if (h) {
        CHECK_OK(pt_battery_open_circuit(&v, &rd, &rc, h, 0.2));
        CHECK(v == 10.32 && rd == 0.0246 && rc == 0.0216);
        CHECK_OK(pt_battery_param(&x, h, PT_BATTERY_CAPACITY_AH));
        CHECK(x == 7.405);
    }
    pt_battery_free(h);
    pt_battery *bad = (pt_battery *)1;
    const char *cold = "{\"builtin\": \"battery_li7_saft\", \"temperature_c\": 50}";
    CHECK_ERR(pt_battery_new_from_json(&bad, cold, strlen(cold)), PT_E_RANGE,
              "/temperature_c: expected a number in [0, 41] (temperature_axis_c), got 50");
    CHECK(bad == NULL);
    pt_battery_free(n);
    pt_battery_free(l);
}

static void round_trip(const pt_battery *b)
{
    size_t need = 0;
    CHECK(pt_battery_to_json(NULL, 0, &need, b) == PT_E_BUFFER_TOO_SMALL);
    char *t1 = malloc(need), *t2 = malloc(need);
    CHECK_OK(pt_battery_to_json(t1, need, NULL, b));
    pt_battery *r = NULL;
    CHECK_OK(pt_battery_new_from_json(&r, t1, strlen(t1)));
    if (r) {
        CHECK_OK(pt_battery_to_json(t2, need, NULL, r));
        CHECK(strcmp(t1, t2) == 0);
        for (int k = 0; k <= 20; ++k) {
            double a, c, soc = k / 20.0;
            pt_battery_current(&a, b, soc, 100.0 * (k - 10));
            pt_battery_current(&c, r, soc, 100.0 * (k - 10));
            CHECK(a == c);
        }
    }
    pt_battery_free(r);
    free(t1);
    free(t2);
}

static void test_round_trips(void)
{
    pt_battery *a = battery_from(HAND), *n = NULL, *l = NULL, *s = NULL;
    CHECK_OK(pt_battery_new_builtin(&n, "battery_nimh6_insight"));
    CHECK_OK(pt_battery_new_builtin(&l, "battery_li7_saft"));
    if (l) CHECK_OK(pt_battery_scale_capacity(&s, l, 1.7));
    if (a) round_trip(a);
    if (n) round_trip(n);
    if (l) round_trip(l);
    if (s) round_trip(s);
    pt_battery_free(a);
    pt_battery_free(n);
    pt_battery_free(l);
    pt_battery_free(s);
}

static void bad(const char *json, pt_status status, const char *msg)
{
    pt_battery *b = (pt_battery *)1;
    CHECK_ERR(pt_battery_new_from_json(&b, json, strlen(json)), status, msg);
    CHECK(b == NULL);
}

#define CELL "\"voc_v\": [10, 12], \"r_dis_ohm\": [0.01, 0.01], \"r_chg_ohm\": [0.01, 0.01], \"capacity_ah\": 5"

static void test_bad_inputs(void)
{
    bad("{\"type\": \"motor\"}", PT_E_SCHEMA, "/type: expected \"battery\", got \"motor\"");
    bad("{\"soc\": [0.1, 1], " CELL ", \"max_voltage_v\": 14}", PT_E_RANGE,
        "/soc/0: expected 0 (the axis spans SOC 0 to 1), got 0.1");
    bad("{\"soc\": [0, 0.9], " CELL ", \"max_voltage_v\": 14}", PT_E_RANGE,
        "/soc/1: expected 1 (the axis spans SOC 0 to 1), got 0.9");
    bad("{\"soc\": [0, 1.5], " CELL ", \"max_voltage_v\": 14}", PT_E_RANGE,
        "/soc/1: expected a number in [0, 1], got 1.5");
    bad("{\"soc\": [0, 1], \"voc_v\": [10, 12, 13], \"r_dis_ohm\": [0.01, 0.01], \"r_chg_ohm\": [0.01, 0.01],"
        " \"capacity_ah\": 5, \"max_voltage_v\": 14}",
        PT_E_SCHEMA, "/voc_v: expected 2 numbers (one per soc point), got 3");
    bad("{\"soc\": [0, 1], \"voc_v\": [10, 12], \"r_dis_ohm\": [0.01, 0], \"r_chg_ohm\": [0.01, 0.01],"
        " \"capacity_ah\": 5, \"max_voltage_v\": 14}",
        PT_E_RANGE, "/r_dis_ohm/1: expected a number > 0, got 0");
    bad("{\"soc\": [0, 1], " CELL "}", PT_E_SCHEMA, "/max_voltage_v: required key is missing (expected a number > 0)");
    bad("{\"soc\": [0, 1], " CELL ", \"max_voltage_v\": 14, \"min_voltage_v\": 15}", PT_E_RANGE,
        "/max_voltage_v: expected a number > 15 (min_voltage_v), got 14");
    bad("{\"soc\": [0, 1], " CELL ", \"max_voltage_v\": 14, \"coulombic_efficiency\": 1.1}", PT_E_RANGE,
        "/coulombic_efficiency: expected a number in (0, 1], got 1.1");
    bad("{\"soc\": [0, 1], " CELL ", \"max_voltage_v\": 14, \"modules_in_series\": 2.5}", PT_E_RANGE,
        "/modules_in_series: expected an integer in [1, 100000], got 2.5");
    bad("{\"soc\": [0, 1], " CELL ", \"max_voltage_v\": 14, \"soc_min\": 0.8, \"soc_max\": 0.2}", PT_E_RANGE,
        "/soc_max: expected a number > 0.8 (soc_min), got 0.2");
    bad("{\"soc\": [0, 1], " CELL ", \"max_voltage_v\": 14, \"capacity\": 5}", PT_E_SCHEMA,
        "/capacity: unknown key (did you mean \"capacity_ah\"?)");
    bad("{\"soc\": [0, 1], \"temperature_axis_c\": [0, 25], \"voc_v\": [[10, 12], [10, 12]],"
        " \"r_dis_ohm\": [[0.01, 0.01], [0.01, 0.01]], \"r_chg_ohm\": [[0.01, 0.01], [0.01, 0.01]],"
        " \"capacity_ah\": 5, \"max_voltage_v\": 14}",
        PT_E_SCHEMA, "/temperature_c: required key is missing (expected the temperature, C, at which to use the tables)");
    bad("{\"soc\": [0, 1], \"temperature_axis_c\": [0, 25], \"temperature_c\": 10, \"voc_v\": [10, 12],"
        " \"r_dis_ohm\": [[0.01, 0.01], [0.01, 0.01]], \"r_chg_ohm\": [[0.01, 0.01], [0.01, 0.01]],"
        " \"capacity_ah\": 5, \"max_voltage_v\": 14}",
        PT_E_SCHEMA, "/voc_v/0: expected an array of 2 numbers, got a number");
    bad("{\"soc\": [0, 1], \"temperature_axis_c\": [0, 25], \"temperature_c\": 10, \"voc_v\": [[10, 12], [10, 12]],"
        " \"r_dis_ohm\": [[0.01, 0.01], [0.01, 0.01]], \"r_chg_ohm\": [[0.01, 0.01], [0.01, 0.01]],"
        " \"capacity_ah\": [5, 6, 7], \"max_voltage_v\": 14}",
        PT_E_SCHEMA, "/capacity_ah: expected 2 numbers (one per temperature_axis_c point), got 3");
    bad("\"battery_nope\"", PT_E_NOT_FOUND,
        "(root): no built-in battery named \"battery_nope\" (available: \"battery_li7_saft\", \"battery_nimh6_insight\")");
    CHECK_ERR(pt_battery_new_from_json(NULL, "{}", 2), PT_E_INVALID_ARG, "battery: out is NULL");
    /* pt_check_json describes a battery: 10 x 2 modules, 10 Ah, 100-130 V, 4.23 MJ = 1.175 kWh, so a
     * nominal (mean open-circuit) 1175 Wh / 10 Ah = 117.5 V; 20 modules of 1.5 kg */
    char line[256];
    CHECK_OK(pt_check_json(line, sizeof line, NULL, HAND, strlen(HAND)));
    CHECK(strcmp(line, "battery (Rint): 10 x 2 modules, 10.00 Ah, 100.0-130.0 V open circuit (nominal 117.5 V), 1.175 kWh, 30 kg") == 0);
    pt_battery_free(NULL);
}

int main(void)
{
    test_pack_values();
    test_current_eq11();
    test_power_limits();
    test_soc_and_energy();
    test_scaling();
    test_builtins();
    test_round_trips();
    test_bad_inputs();
    return pt_test_done("test_battery");
}
