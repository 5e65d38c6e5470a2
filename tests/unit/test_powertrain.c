/* The powertrain model: operating points of each architecture against hand
 * calculations from the component equations, power balances, braking,
 * full-load tractive force, architecture checks and the JSON round trip.
 * The vehicles are the files in tests/data/powertrains. */
#include <stdlib.h>

#include "pt_test.h"
#include <stdbool.h>
#include <powertrain/builtin.h>

static const char *data_dir;

static pt_powertrain *load(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", data_dir, name);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

static void op(double *v, const pt_powertrain *p, double speed, double accel, double grade, int gear, double u)
{
    CHECK_OK(pt_powertrain_operating_point(v, PT_OP_CHANNEL_COUNT, p, speed, accel, grade, gear, u));
}

/* Road load of a vehicle with a rotating-mass factor 1: m g f cos + 0.5 rho Cd A v^2 + m g sin + m a. */
static double road_force(double m, double f, double rho, double cd, double a, double v, double accel, double grade)
{
    double c = 1.0 / sqrt(1.0 + grade * grade), s = grade * c;
    return m * 9.80665 * (f * c + s) + 0.5 * rho * cd * a * v * v + m * accel;
}

static void test_bev(void)
{
    pt_powertrain *p = load("bev_simple.json");
    double v[PT_OP_CHANNEL_COUNT];
    /* 20 m/s on the flat: F = 1500 g 0.015 + 0.5 1.2 0.3 2.2 400 = 220.65 + 158.4 N */
    double F = road_force(1500, 0.015, 1.2, 0.3, 2.2, 20.0, 0.0, 0.0);
    CHECK_NEAR(F, 379.049625, 1e-9);
    op(v, p, 20.0, 0.0, 0.0, 1, 1.0);
    CHECK_NEAR(v[PT_OP_WHEEL_SPEED], 20.0 / 0.32, 1e-12);
    CHECK_NEAR(v[PT_OP_WHEEL_TORQUE], F * 0.32, 1e-9);
    CHECK_NEAR(v[PT_OP_MOTOR_SPEED], 20.0 / 0.32 * 8.0, 1e-9);             /* 500 rad/s */
    CHECK_NEAR(v[PT_OP_MOTOR_TORQUE], F * 0.32 / (8.0 * 0.95), 1e-9);      /* T_w / (i eta) */
    CHECK_NEAR(v[PT_OP_MOTOR_POWER], F * 20.0 / 0.95 / 0.9, 1e-6);         /* eq. 10 */
    CHECK_NEAR(v[PT_OP_BATTERY_POWER], F * 20.0 / 0.95 / 0.9 + 300.0, 1e-6); /* + accessories */
    CHECK(v[PT_OP_FUEL_RATE] == 0.0 && v[PT_OP_ENGINE_ON] == 0.0);
    CHECK(v[PT_OP_MODE] == PT_MODE_MOTOR_ONLY && v[PT_OP_INFEASIBLE] == PT_OP_FEASIBLE);
    /* braking at -1 m/s^2 from 20 m/s, all regenerated: P_el = P_wheel eta_gb eta_m */
    double Fb = road_force(1500, 0.015, 1.2, 0.3, 2.2, 20.0, -1.0, 0.0);
    op(v, p, 20.0, -1.0, 0.0, 1, 1.0);
    CHECK_NEAR(v[PT_OP_MOTOR_POWER], Fb * 20.0 * 0.95 * 0.9, 1e-6);
    CHECK_NEAR(v[PT_OP_BRAKE_TORQUE], 0.0, 1e-9);
    CHECK(v[PT_OP_MODE] == PT_MODE_REGEN);
    /* half regenerated: the friction brakes take the other half of the wheel torque */
    op(v, p, 20.0, -1.0, 0.0, 1, 0.5);
    CHECK_NEAR(v[PT_OP_MOTOR_POWER], 0.5 * Fb * 20.0 * 0.95 * 0.9, 1e-6);
    CHECK_NEAR(v[PT_OP_BRAKE_TORQUE], -0.5 * Fb * 0.32, 1e-9);
    /* hard braking beyond the generating limit: 100 kW / 500 rad/s = 200 N m at the motor */
    op(v, p, 20.0, -6.0, 0.0, 1, 1.0);
    CHECK_NEAR(v[PT_OP_MOTOR_TORQUE], -200.0, 1e-9);
    double Fh = road_force(1500, 0.015, 1.2, 0.3, 2.2, 20.0, -6.0, 0.0);
    double wheel_regen = -200.0 * 8.0 / 0.95; /* torque at the wheels from the motor, reverse flow */
    CHECK_NEAR(v[PT_OP_BRAKE_TORQUE], wheel_regen - Fh * 0.32, 1e-6);
    /* the envelope: 2.5 m/s^2 at 20 m/s needs more than the 200 N m peak */
    op(v, p, 20.0, 3.0, 0.0, 1, 1.0);
    CHECK(v[PT_OP_INFEASIBLE] == PT_OP_MOTOR_TORQUE_LIMIT);
    /* standstill: nothing but the accessories */
    op(v, p, 0.0, 0.0, 0.0, 1, 1.0);
    CHECK(v[PT_OP_MODE] == PT_MODE_STANDSTILL && v[PT_OP_MOTOR_POWER] == 0.0);
    CHECK_NEAR(v[PT_OP_BATTERY_POWER], 300.0, 1e-12);
    /* full-load force: peak torque 100 kW / 300 rad/s below the base speed, power above */
    double force;
    int32_t limit;
    CHECK_OK(pt_powertrain_max_tractive_force(&force, &limit, p, PT_DRIVE_ELECTRIC, 1, 5.0));
    CHECK_NEAR(force, (100000.0 / 300.0) * 8.0 * 0.95 / 0.32, 1e-6);
    CHECK_OK(pt_powertrain_max_tractive_force(&force, &limit, p, PT_DRIVE_ELECTRIC, 1, 30.0));
    CHECK_NEAR(force * 30.0, 100000.0 * 0.95, 1e-6); /* constant power region: F v = P eta */
    CHECK_OK(pt_powertrain_max_tractive_force(&force, &limit, p, PT_DRIVE_ELECTRIC, 1, 50.0));
    CHECK(force == 0.0 && limit == PT_OP_MOTOR_SPEED_LIMIT); /* 50/0.32*8 = 1250 rad/s > 1200 */
    CHECK_ERR(pt_powertrain_max_tractive_force(&force, &limit, p, PT_DRIVE_ENGINE, 1, 5.0), PT_E_UNSUPPORTED,
              "pt_powertrain_max_tractive_force: architecture \"bev\" has no engine mode");
    CHECK_ERR(pt_powertrain_operating_point(v, PT_OP_CHANNEL_COUNT, p, 10.0, 0.0, 0.0, 2, 1.0), PT_E_RANGE,
              "pt_powertrain_operating_point: gear 2 outside [1, 1]");
    /* beyond the physical ranges (issue 20: 1e154 m/s gave inf channels with PT_OK) */
    const double bad_args[][3] = {{1e154, 0, 0}, {200.001, 0, 0}, {10, 1e6, 0}, {10, 0, 1.5}, {-1, 0, 0}};
    for (int k = 0; k < 5; ++k)
        CHECK_ERR(pt_powertrain_operating_point(v, PT_OP_CHANNEL_COUNT, p, bad_args[k][0], bad_args[k][1],
                                                bad_args[k][2], 1, 1.0), PT_E_RANGE,
                  "pt_powertrain_operating_point: expected speed in [0, 200] m/s, acceleration in [-100, 100] m/s^2, "
                  "grade in [-1, 1] and a finite control");
    pt_powertrain_free(p);
}

static void test_conventional(void)
{
    pt_powertrain *p = load("conventional_simple.json");
    pt_engine *e;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    double v[PT_OP_CHANNEL_COUNT];
    /* 15 m/s in 3rd: engine speed w i / r, torque T_w / (i eta) + accessory torque */
    double m_eq = 1200 * 1.08;
    double F = 1200 * 9.80665 * 0.012 + 0.5 * 1.2041 * 0.32 * 2.1 * 225.0 + m_eq * 0.5;
    op(v, p, 15.0, 0.5, 0.0, 3, 0.0);
    double we = 15.0 / 0.3 * 1.3 * 4.0, te = F * 0.3 / (1.3 * 4.0 * 0.95) + 400.0 / we;
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], we, 1e-9);
    CHECK_NEAR(v[PT_OP_ENGINE_TORQUE], te, 1e-9);
    double fuel;
    CHECK_OK(pt_engine_fuel_rate(&fuel, e, we, te));
    CHECK_NEAR(v[PT_OP_FUEL_RATE], fuel, 1e-12);
    CHECK(v[PT_OP_MODE] == PT_MODE_ENGINE_ONLY);
    /* standstill: the engine idles with the accessory load (no stop-start by default) */
    op(v, p, 0.0, 0.0, 0.0, 1, 0.0);
    double idle;
    CHECK_OK(pt_engine_speed_limits(NULL, NULL, &idle, NULL, e));
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], idle, 1e-12);
    CHECK_OK(pt_engine_fuel_rate(&fuel, e, idle, 400.0 / idle));
    CHECK_NEAR(v[PT_OP_FUEL_RATE], fuel, 1e-12);
    CHECK(v[PT_OP_FUEL_RATE] > 0.0);
    /* gentle deceleration in 3rd: the engine torque is negative but above its
     * drag (part throttle), so it is fuelled at the map's value; no braking */
    double drag3;
    op(v, p, 15.0, -0.3, 0.0, 3, 0.0);
    CHECK_OK(pt_engine_drag_torque(&drag3, e, v[PT_OP_ENGINE_SPEED]));
    CHECK(v[PT_OP_ENGINE_TORQUE] < 0.0 && v[PT_OP_ENGINE_TORQUE] > drag3);
    CHECK_OK(pt_engine_fuel_rate(&fuel, e, v[PT_OP_ENGINE_SPEED], v[PT_OP_ENGINE_TORQUE]));
    CHECK(fuel > 0.0);
    CHECK_NEAR(v[PT_OP_FUEL_RATE], fuel, 1e-12);
    CHECK(v[PT_OP_BRAKE_TORQUE] == 0.0);
    /* hard braking in 3rd: the engine is held at its drag torque, fuel cut-off,
     * the friction brakes take the rest */
    op(v, p, 15.0, -2.0, 0.0, 3, 0.0);
    CHECK_NEAR(v[PT_OP_ENGINE_TORQUE], drag3, 1e-9);
    CHECK(v[PT_OP_FUEL_RATE] == 0.0);
    CHECK(v[PT_OP_BRAKE_TORQUE] > 0.0);
    /* launch below the minimum running speed: the clutch slips */
    op(v, p, 0.5, 1.0, 0.0, 1, 0.0);
    CHECK(v[PT_OP_CLUTCH_LOSS] > 0.0);
    CHECK(v[PT_OP_ENGINE_SPEED] > 0.5 / 0.3 * 3.5 * 4.0);
    pt_engine_free(e);
    pt_powertrain_free(p);
}

/* Parallel hybrids: the motor takes the share u of the gearbox input torque. */
static void test_p2_split(void)
{
    pt_powertrain *p = load("p2_simple.json");
    double v[PT_OP_CHANNEL_COUNT], ve[PT_OP_CHANNEL_COUNT];
    op(v, p, 20.0, 0.4, 0.02, 4, 0.3);
    op(ve, p, 20.0, 0.4, 0.02, 4, 1.0);
    /* same shaft: engine and motor speeds equal the gearbox input speed */
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], v[PT_OP_MOTOR_SPEED], 1e-12);
    CHECK_NEAR(v[PT_OP_MOTOR_SPEED], 20.0 / 0.33 * 1.0 * 3.9, 1e-9);
    /* torque balance at the shaft (inertias included): in EV mode the motor
     * gives everything; with u = 0.3 it gives 0.3 of the load torque, the
     * engine the rest plus its own inertia and the accessories */
    double T_load = ve[PT_OP_MOTOR_TORQUE] - 0.05 * 0.4 / 0.33 * 3.9; /* minus the rotor inertia term */
    CHECK_NEAR(v[PT_OP_MOTOR_TORQUE], 0.3 * T_load + 0.05 * 0.4 / 0.33 * 3.9, 1e-9);
    double w = v[PT_OP_ENGINE_SPEED];
    double je = 0.214726;
    CHECK_NEAR(v[PT_OP_ENGINE_TORQUE], 0.7 * T_load + je * 0.4 / 0.33 * 3.9 + 500.0 / w, 1e-6);
    CHECK(v[PT_OP_MODE] == PT_MODE_HYBRID && ve[PT_OP_MODE] == PT_MODE_MOTOR_ONLY);
    CHECK(ve[PT_OP_FUEL_RATE] == 0.0 && v[PT_OP_FUEL_RATE] > 0.0);
    /* charging: u < 0, the engine gives more than the load, the battery takes power */
    op(v, p, 20.0, 0.0, 0.0, 4, -0.5);
    CHECK(v[PT_OP_MOTOR_POWER] < 0.0 && v[PT_OP_MODE] == PT_MODE_CHARGING);
    CHECK_NEAR(v[PT_OP_BATTERY_POWER], v[PT_OP_MOTOR_POWER] + 200.0, 1e-9);
    /* a control above 1 is meaningless */
    op(v, p, 20.0, 0.0, 0.0, 4, 1.5);
    CHECK(v[PT_OP_INFEASIBLE] == PT_OP_CONTROL_RANGE);
    /* hybrid full-load force is the sum of the two at the same speed */
    double fe, fm, fh;
    int32_t lim;
    CHECK_OK(pt_powertrain_max_tractive_force(&fe, &lim, p, PT_DRIVE_ENGINE, 2, 15.0));
    CHECK_OK(pt_powertrain_max_tractive_force(&fm, &lim, p, PT_DRIVE_ELECTRIC, 2, 15.0));
    CHECK_OK(pt_powertrain_max_tractive_force(&fh, &lim, p, PT_DRIVE_HYBRID, 2, 15.0));
    CHECK_NEAR(fh, fe + fm, 1e-9 * fh);
    pt_powertrain_free(p);
}

/* Torque coupler (paper 000): w_e = S1 w3, w_m = S2 w3, power through each path times its efficiency. */
static void test_torque_coupled(void)
{
    pt_powertrain *p = load("coupled_simple.json");
    double v[PT_OP_CHANNEL_COUNT];
    op(v, p, 25.0, 0.0, 0.0, 2, 0.4);
    double w3 = 25.0 / 0.32 * 1.8 * 4.1;
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], 0.7 * w3, 1e-9);
    CHECK_NEAR(v[PT_OP_MOTOR_SPEED], 1.0 * w3, 1e-9);
    /* power balance at the coupler output: P3 = eta1 P1 + eta2 P2, P3 = T3 w3 */
    double T3 = v[PT_OP_WHEEL_TORQUE] / (1.8 * 4.1 * 0.92);
    double p1 = (v[PT_OP_ENGINE_TORQUE] - 0.0) * v[PT_OP_ENGINE_SPEED];
    double p2 = v[PT_OP_MOTOR_TORQUE] * v[PT_OP_MOTOR_SPEED];
    CHECK_NEAR(0.97 * p1 + 0.98 * p2, T3 * w3, 1e-6 * T3 * w3);
    CHECK_NEAR(0.98 * p2, 0.4 * T3 * w3, 1e-6 * T3 * w3);
    pt_powertrain_free(p);
}

static void test_series(void)
{
    pt_powertrain *p = load("series_simple.json");
    pt_engine *e;
    CHECK_OK(pt_engine_new_builtin(&e, "engine_si41_geo_1l"));
    double rated, ws, wt, tt, ft;
    CHECK_OK(pt_engine_rated_power(&rated, NULL, e));
    double v[PT_OP_CHANNEL_COUNT];
    op(v, p, 18.0, 0.0, 0.0, 1, 0.5);
    /* the engine on its optimal line at half the rated power */
    CHECK_OK(pt_engine_optimal_point(&wt, &tt, &ft, e, 0.5 * rated));
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED] * v[PT_OP_ENGINE_TORQUE], 0.5 * rated, 1e-6 * rated);
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], wt, 1e-3 * wt);
    /* generator: eq. 10 generating, P_el = T w eta (negative) */
    CHECK_NEAR(v[PT_OP_GENERATOR_POWER], -0.5 * rated * 0.93, 1e-6 * rated);
    CHECK_NEAR(v[PT_OP_BATTERY_POWER], v[PT_OP_MOTOR_POWER] + v[PT_OP_GENERATOR_POWER], 1e-9);
    op(v, p, 18.0, 0.0, 0.0, 1, 0.0);
    CHECK(v[PT_OP_ENGINE_ON] == 0.0 && v[PT_OP_MODE] == PT_MODE_MOTOR_ONLY);
    (void)ws;
    pt_engine_free(e);
    pt_powertrain_free(p);
}

/* Speed coupling (paper 002): Willis (eq. 18), torques (eq. 19), the engine
 * through the gearbox (eq. 20), and the power balance. */
static void test_planetary(void)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/../../../examples/vehicles/paper002_hetv_no_final_drive.json", data_dir);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    pt_motor *m;
    CHECK_OK(pt_motor_new_builtin(&m, "motor_pm25_mannesmann_sachs"));
    double wmax;
    CHECK_OK(pt_motor_param(&wmax, m, PT_MOTOR_MAX_SPEED_RAD_S));
    const double k = 2.546, r = 0.26, i1 = 4.428, eta = 0.95, rm = 8.0; /* motor_ratio of the file */
    double v[PT_OP_CHANNEL_COUNT];
    /* at 6 m/s a motor speed of -0.2 w_max turns the carrier backwards */
    op(v, p, 6.0, 0.0, 0.0, 2, -0.2);
    CHECK(v[PT_OP_INFEASIBLE] == PT_OP_ENGINE_SPEED_LIMIT);
    op(v, p, 10.0, 0.0, 0.0, 1, -0.02);
    double wr = 10.0 / r, ws = -0.02 * wmax / rm, wc = (ws + k * wr) / (1.0 + k);
    CHECK(v[PT_OP_INFEASIBLE] == PT_OP_FEASIBLE);
    CHECK_NEAR(v[PT_OP_MOTOR_SPEED], ws * rm, 1e-9);
    CHECK_NEAR(v[PT_OP_ENGINE_SPEED], wc * i1, 1e-9);
    double tr = v[PT_OP_WHEEL_TORQUE] / 2.0; /* two sides share the sprocket torque */
    CHECK_NEAR(v[PT_OP_MOTOR_TORQUE], -tr / k / rm, 1e-9);
    CHECK_NEAR(v[PT_OP_ENGINE_TORQUE], 2.0 * tr * (1.0 + k) / k / (i1 * eta), 1e-9);
    /* power: engine through the gearbox plus both motors = the sprockets' power */
    double pe = v[PT_OP_ENGINE_TORQUE] * v[PT_OP_ENGINE_SPEED], pm = 2.0 * v[PT_OP_MOTOR_TORQUE] * v[PT_OP_MOTOR_SPEED];
    CHECK_NEAR(pe * eta + pm, v[PT_OP_WHEEL_TORQUE] * v[PT_OP_WHEEL_SPEED], 1e-6 * pe);
    CHECK(v[PT_OP_MODE] == PT_MODE_HYBRID); /* motor spinning backwards against its torque: motoring */
    /* motor only: carrier locked, w_sun = -k w_ring, the motors carry all the power */
    wr = 6.0 / r;
    op(v, p, 6.0, 0.0, 0.0, 2, -2.0);
    CHECK(v[PT_OP_ENGINE_ON] == 0.0 && v[PT_OP_FUEL_RATE] == 0.0);
    CHECK_NEAR(v[PT_OP_MOTOR_SPEED], -k * wr * rm, 1e-9);
    CHECK_NEAR(2.0 * v[PT_OP_MOTOR_TORQUE] * v[PT_OP_MOTOR_SPEED], v[PT_OP_WHEEL_TORQUE] * wr, 1e-6);
    CHECK(v[PT_OP_MODE] == PT_MODE_MOTOR_ONLY);
    /* charging: the motor turns forwards against its reaction torque */
    op(v, p, 6.0, 0.0, 0.0, 1, 0.3);
    CHECK(v[PT_OP_MOTOR_POWER] < 0.0 && v[PT_OP_MODE] == PT_MODE_CHARGING);
    pt_motor_free(m);
    pt_powertrain_free(p);
}

static void test_documents(void)
{
    pt_powertrain *p = (pt_powertrain *)1;
    const char *no_engine = "{\"architecture\": \"p2\", \"vehicle\": {\"mass_kg\": 1000, \"wheel_radius_m\": 0.3,"
                            " \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2, \"rolling_resistance_coefficient\": 0.01},"
                            " \"motor\": {\"rated_power_w\": 1e4, \"peak_power_w\": 2e4, \"base_speed_rad_s\": 100,"
                            " \"max_speed_rad_s\": 500, \"efficiency\": 0.9}, \"battery\": \"battery_nimh6_insight\","
                            " \"gearbox\": {\"ratios\": [1], \"final_drive_ratio\": 5}}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, no_engine, strlen(no_engine)), PT_E_SCHEMA,
              "/engine: required for architecture \"p2\"");
    CHECK(p == NULL);
    const char *extra = "{\"architecture\": \"bev\", \"engine\": \"engine_si41_geo_1l\"}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, extra, strlen(extra)), PT_E_SCHEMA,
              "/vehicle: required key is missing (expected a vehicle object)");
    const char *arch = "{\"architecture\": \"steam\"}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, arch, strlen(arch)), PT_E_RANGE,
              "/architecture: expected one of \"bev\", \"conventional\", \"torque_coupled\", \"p2\", \"series\", \"planetary\", got \"steam\"");
    /* round trip: the written document rebuilds the same model */
    const char *files[] = {"bev_simple.json", "conventional_simple.json", "p2_simple.json", "coupled_simple.json",
                           "series_simple.json"};
    for (size_t f = 0; f < 5; ++f) {
        pt_powertrain *a = load(files[f]), *b = NULL;
        size_t n1 = 0, n2 = 0;
        pt_powertrain_to_json(NULL, 0, &n1, a);
        char *t1 = malloc(n1);
        CHECK_OK(pt_powertrain_to_json(t1, n1, &n1, a));
        CHECK_OK(pt_powertrain_new_from_json(&b, t1, strlen(t1)));
        pt_powertrain_to_json(NULL, 0, &n2, b);
        char *t2 = malloc(n2);
        CHECK_OK(pt_powertrain_to_json(t2, n2, &n2, b));
        CHECK(n1 == n2 && strcmp(t1, t2) == 0);
        double va[PT_OP_CHANNEL_COUNT], vb[PT_OP_CHANNEL_COUNT];
        op(va, a, 12.0, 0.3, 0.01, 1, 0.5);
        op(vb, b, 12.0, 0.3, 0.01, 1, 0.5);
        CHECK(memcmp(va, vb, sizeof va) == 0);
        free(t1);
        free(t2);
        pt_powertrain_free(a);
        pt_powertrain_free(b);
    }
}

/* Every built-in powertrain and the document it writes are the same model, to
 * the bit: each component writes the same JSON again after the round trip and
 * the operating points agree bit for bit. (The writer once printed numbers
 * through cJSON's 15-digit shortcut, which keeps 15 digits whenever they are
 * within an epsilon: a battery capacity scaled by 1.75 came back 1 ulp off.) */
static char *component_text(const void *obj, pt_status (*fn)(char *, size_t, size_t *, const void *))
{
    size_t n = 0;
    if (!obj) return NULL;
    fn(NULL, 0, &n, obj);
    char *t = malloc(n);
    if (t && fn(t, n, &n, obj) != PT_OK) t[0] = 0;
    return t;
}

static bool same_text(char *a, char *b)
{
    bool same = (!a && !b) || (a && b && strcmp(a, b) == 0);
    free(a);
    free(b);
    return same;
}

typedef pt_status (*to_json_fn)(char *, size_t, size_t *, const void *);

static void test_builtin_round_trip(void)
{
    int checked = 0;
    for (size_t i = 0; i < pt_builtin_count(); ++i) {
        const char *kind = NULL, *name = NULL;
        CHECK_OK(pt_builtin_info(&kind, &name, NULL, i));
        if (strcmp(kind, "powertrain") != 0) continue;
        pt_powertrain *a = NULL, *b = NULL;
        CHECK_OK(pt_powertrain_new_builtin(&a, name));
        size_t n = 0;
        pt_powertrain_to_json(NULL, 0, &n, a);
        char *t = malloc(n);
        CHECK_OK(pt_powertrain_to_json(t, n, &n, a));
        CHECK_OK(pt_powertrain_new_from_json(&b, t, strlen(t)));
        free(t);
        if (!a || !b) continue;
        const pt_vehicle *va, *vb;
        const pt_engine *ea, *eb;
        const pt_motor *ma, *mb;
        const pt_battery *ba, *bb;
        const pt_gearbox *ga, *gb;
        CHECK_OK(pt_powertrain_components(&va, &ea, &ma, &ba, &ga, a));
        CHECK_OK(pt_powertrain_components(&vb, &eb, &mb, &bb, &gb, b));
        bool same = same_text(component_text(va, (to_json_fn)pt_vehicle_to_json), component_text(vb, (to_json_fn)pt_vehicle_to_json)) &&
                    same_text(component_text(ea, (to_json_fn)pt_engine_to_json), component_text(eb, (to_json_fn)pt_engine_to_json)) &&
                    same_text(component_text(ma, (to_json_fn)pt_motor_to_json), component_text(mb, (to_json_fn)pt_motor_to_json)) &&
                    same_text(component_text(ba, (to_json_fn)pt_battery_to_json), component_text(bb, (to_json_fn)pt_battery_to_json)) &&
                    same_text(component_text(ga, (to_json_fn)pt_gearbox_to_json), component_text(gb, (to_json_fn)pt_gearbox_to_json));
        if (!same) printf("built-in %s: a component's JSON differs after the round trip\n", name);
        CHECK(same);
        for (double soc = 0.05; soc < 1.0; soc += 0.1) {
            double x, y;
            if (ba) {
                double r1, c1, r2, c2;
                CHECK_OK(pt_battery_open_circuit(&x, &r1, &c1, ba, soc));
                CHECK_OK(pt_battery_open_circuit(&y, &r2, &c2, bb, soc));
                CHECK(x == y && r1 == r2 && c1 == c2);
                CHECK_OK(pt_battery_param(&x, ba, PT_BATTERY_CAPACITY_AH));
                CHECK_OK(pt_battery_param(&y, bb, PT_BATTERY_CAPACITY_AH));
                CHECK(x == y);
            }
        }
        ++checked;
        pt_powertrain_free(a);
        pt_powertrain_free(b);
    }
    printf("built-in powertrains round-tripped bit for bit: %d\n", checked);
    CHECK(checked >= 5);
}

/* No NaN or Inf in any channel, for any architecture, over a wide grid of
 * speeds, accelerations, grades, gears and controls, feasible or not. */
static void test_all_channels_finite(void)
{
    const char *files[] = {"bev_simple.json", "conventional_simple.json", "p2_simple.json", "coupled_simple.json",
                           "series_simple.json"};
    const double speeds[] = {0.0, 1e-9, 0.3, 5.0, 20.0, 45.0, 80.0, 200.0};
    const double accels[] = {-12.0, -1.0, 0.0, 1e-12, 0.5, 4.0, 20.0};
    const double grades[] = {-1.0, -0.1, 0.0, 0.3, 1.0};
    const double controls[] = {-3.0, -1.0, 0.0, 0.5, 1.0, 1.0000001, 5.0};
    long points = 0, bad = 0;
    for (size_t f = 0; f < 5; ++f) {
        pt_powertrain *p = load(files[f]);
        int32_t gears = 0;
        pt_powertrain_info(NULL, &gears, p);
        for (int g = 1; g <= gears; ++g)
            for (size_t a = 0; a < sizeof speeds / sizeof *speeds; ++a)
                for (size_t b = 0; b < sizeof accels / sizeof *accels; ++b)
                    for (size_t c = 0; c < sizeof grades / sizeof *grades; ++c)
                        for (size_t d = 0; d < sizeof controls / sizeof *controls; ++d) {
                            double v[PT_OP_CHANNEL_COUNT];
                            if (pt_powertrain_operating_point(v, PT_OP_CHANNEL_COUNT, p, speeds[a], accels[b],
                                                              grades[c], g, controls[d]) != PT_OK) {
                                ++bad;
                                continue;
                            }
                            ++points;
                            for (int k = 0; k < PT_OP_CHANNEL_COUNT; ++k)
                                if (!isfinite(v[k])) {
                                    if (bad < 5)
                                        fprintf(stderr, "%s gear %d v %g a %g grade %g u %g: channel %d = %g\n",
                                                files[f], g, speeds[a], accels[b], grades[c], controls[d], k, v[k]);
                                    ++bad;
                                }
                        }
        double force;
        int32_t limit;
        for (int mode = 0; mode < 3; ++mode)
            for (int g = 1; g <= gears; ++g)
                for (size_t a = 0; a < sizeof speeds / sizeof *speeds; ++a)
                    if (pt_powertrain_max_tractive_force(&force, &limit, p, (pt_drive_mode)mode, g, speeds[a]) == PT_OK) {
                        ++points;
                        if (!isfinite(force) || force < 0) ++bad;
                    }
        pt_powertrain_free(p);
    }
    CHECK(bad == 0);
    CHECK(points > 10000);
}

int main(int argc, char **argv)
{
    data_dir = argc > 1 ? argv[1] : "tests/data/powertrains";
    test_bev();
    test_conventional();
    test_p2_split();
    test_torque_coupled();
    test_series();
    test_documents();
    test_planetary();
    test_all_channels_finite();
    test_builtin_round_trip();
    return pt_test_done("test_powertrain");
}
