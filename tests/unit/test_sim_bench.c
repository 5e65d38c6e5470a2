/* Bench modes of the stepping API (include/powertrain/sim.h): the gear
 * commanded from outside, the dynamometer (wheel speed imposed, hub torque
 * reported), the illegal combinations, snapshots in these modes, and the
 * new outputs (hub torque, terminal voltage, trace miss) against hand
 * calculations on tests/data/powertrains (round-number vehicles).
 * Usage: test_sim_bench DATA_DIR (tests/data). */
#include <stdlib.h>

#include "analysis/sim.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/vehicle.h"
#include "powertrain/model.h"
#include "pt_test.h"

static const char *data_dir = "tests/data";

static pt_powertrain *load(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/powertrains/%s", data_dir, name);
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_file(&p, path);
    if (s != PT_OK) fprintf(stderr, "load %s: %s\n", name, pt_last_error());
    CHECK(s == PT_OK);
    return p;
}

static pt_sim *started(const pt_powertrain *p, double v0)
{
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, v0));
    CHECK_OK(pt_sim_initialise(s));
    return s;
}

static double out(const pt_sim *s, pt_sim_output id)
{
    double v = NAN;
    CHECK_OK(pt_sim_get_output(&v, s, id));
    return v;
}

/* Gear command on the 5-speed conventional car: the commanded gear is used
 * from the next step and held whatever the shift strategy would choose
 * (the engine speed is then v / r x total ratio of that gear, the clutch
 * locked); <= 0 hands back to the strategy; a gear the gearbox lacks, a
 * fractional gear or NaN is refused with the range in the message. */
static void test_gear_command(void)
{
    pt_powertrain *p = load("conventional_simple.json");
    if (!p) return;
    const double r = p->radius, *tot = p->gearbox->total;
    pt_sim *s = started(p, 15.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.2));
    CHECK_OK(pt_sim_step(s));
    int strategy_gear = (int)out(s, PT_SIM_OUT_GEAR);
    int cmd = strategy_gear == 2 ? 3 : 2;
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, cmd));
    for (int k = 0; k < 300; ++k) {
        CHECK_OK(pt_sim_step(s));
        CHECK(out(s, PT_SIM_OUT_GEAR) == cmd);
    }
    double v = out(s, PT_SIM_OUT_SPEED);
    CHECK(out(s, PT_SIM_OUT_CLUTCH_STATE) == PT_CLUTCH_LOCKED);
    CHECK_REL(out(s, PT_SIM_OUT_ENGINE_SPEED), v / r * tot[cmd - 1], 1e-12);
    printf("gear command: strategy gear %d at 15 m/s, commanded %d held for 3 s (engine %.1f rad/s)\n", strategy_gear,
           cmd, out(s, PT_SIM_OUT_ENGINE_SPEED));
    /* first gear under full load for 10 s: the strategy would upshift, the command holds it (rev limiter) */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 1));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
    for (int k = 0; k < 1000; ++k) {
        CHECK_OK(pt_sim_step(s));
        CHECK(out(s, PT_SIM_OUT_GEAR) == 1);
    }
    CHECK(out(s, PT_SIM_OUT_ENGINE_SPEED) <= p->engine->max_w * 1.01);
    /* back to the strategy: it leaves first gear at this speed */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 0));
    for (int k = 0; k < 300; ++k) CHECK_OK(pt_sim_step(s));
    CHECK(out(s, PT_SIM_OUT_GEAR) > 1);
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_GEAR, 6), PT_E_RANGE,
              "simulation: input gear_command: expected a number <= 0 (the shift strategy) or a whole gear 1..5, got 6");
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_GEAR, 2.5), PT_E_RANGE,
              "simulation: input gear_command: expected a number <= 0 (the shift strategy) or a whole gear 1..5, got 2.5");
    CHECK(pt_sim_set_input(s, PT_SIM_IN_GEAR, NAN) == PT_E_RANGE);
    /* any value <= 0 is the strategy, however large (fuzz finding: -1e300 was cast to int, UB and a
     * read far outside the gear table) */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, -1e300));
    double before = out(s, PT_SIM_OUT_GEAR);
    CHECK_OK(pt_sim_step(s));
    CHECK(out(s, PT_SIM_OUT_GEAR) >= 1 && fabs(out(s, PT_SIM_OUT_GEAR) - before) <= 1);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 0));
    double g;
    CHECK_OK(pt_sim_get_input(&g, s, PT_SIM_IN_GEAR));
    CHECK(g == 0.0); /* refused values changed nothing */
    pt_sim_free(s);
    pt_powertrain_free(p);

    p = load("bev_simple.json"); /* one gear */
    if (!p) return;
    s = started(p, 0.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 1));
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_GEAR, 2), PT_E_RANGE,
              "simulation: input gear_command: expected a number <= 0 (the shift strategy) or a whole gear 1..1, got 2");
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Dynamometer on the simple BEV (constant motor efficiency 0.9, gearbox
 * 0.95, 300 W accessories): at an imposed constant wheel speed the speed is
 * exactly it, the distance w r t, the hub torque T_m i eta_gb, and the hub
 * power (P_bat - 300 W) x 0.9 x 0.95 (energy balance, motor and gearbox
 * losses by hand). Braking on the dynamometer: the hub torque is the brake
 * demand, -pedal m a_max r, whatever share the motor regenerates. The
 * terminal power is V I (Rint, paper 002 eq. 11). */
static void test_dyno(void)
{
    pt_powertrain *p = load("bev_simple.json");
    if (!p) return;
    const double r = p->radius, i = p->gearbox->total[0], w = 20.0 / r;
    pt_sim *s = started(p, 20.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, w));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.3));
    double e_bat = 0.0, e_hub = 0.0, worst_v = 0.0;
    for (int k = 0; k < 1000; ++k) {
        CHECK_OK(pt_sim_step(s));
        double hub = out(s, PT_SIM_OUT_WHEEL_TORQUE), tm = out(s, PT_SIM_OUT_MOTOR_TORQUE);
        double pb = out(s, PT_SIM_OUT_BATTERY_POWER);
        CHECK_REL(hub, tm * i * 0.95, 1e-12);
        CHECK_REL(hub * w, (pb - 300.0) * 0.9 * 0.95, 1e-9);
        CHECK_REL(pb, out(s, PT_SIM_OUT_BATTERY_VOLTAGE) * out(s, PT_SIM_OUT_BATTERY_CURRENT), 1e-9);
        double dv = fabs(out(s, PT_SIM_OUT_SPEED) - 20.0);
        if (dv > worst_v) worst_v = dv;
        e_bat += pb * 0.01;
        e_hub += hub * w * 0.01;
    }
    CHECK(worst_v < 1e-12);
    CHECK_REL(out(s, PT_SIM_OUT_DISTANCE), 20.0 * 10.0, 1e-9);
    CHECK(out(s, PT_SIM_OUT_ACCEL) == 0.0);
    CHECK(out(s, PT_SIM_OUT_WHEEL_TORQUE) > 100.0); /* the motor drives against the dynamometer */
    printf("dynamometer: 10 s at %.2f rad/s, hub torque %.1f N m, %.0f J from the battery, %.0f J at the hubs\n", w,
           out(s, PT_SIM_OUT_WHEEL_TORQUE), e_bat, e_hub);
    CHECK_REL(e_hub, (e_bat - 300.0 * 10.0) * 0.9 * 0.95, 1e-9);
    /* braking */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.0));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_BRAKE_PEDAL, 0.25));
    double fb = 0.25 * p->vehicle->mass * 8.0;
    for (int k = 0; k < 200; ++k) {
        CHECK_OK(pt_sim_step(s));
        CHECK_REL(out(s, PT_SIM_OUT_WHEEL_TORQUE), -fb * r, 1e-12);
    }
    CHECK(out(s, PT_SIM_OUT_MOTOR_TORQUE) < 0.0 && out(s, PT_SIM_OUT_BATTERY_POWER) < 0.0); /* regenerating */
    /* a speed ramp on the dynamometer: the speed follows the imposed one exactly */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_BRAKE_PEDAL, 0.0));
    for (int k = 1; k <= 100; ++k) {
        CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, w + 0.01 * k));
        CHECK_OK(pt_sim_step(s));
        CHECK_NEAR(out(s, PT_SIM_OUT_SPEED), (w + 0.01 * k) * r, 1e-12);
        CHECK_NEAR(out(s, PT_SIM_OUT_ACCEL), r, 1e-9); /* 0.01 rad/s per 10 ms step */
    }
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Road against dynamometer: the built-in driver cruising at 20 m/s on a
 * flat road settles where the hub torque balances the road load, F_road r
 * = (m g f_r + rho/2 Cd A v^2) r by hand; the same pedal on the
 * dynamometer at 20 / r rad/s gives that hub torque again. Tolerance 0.5 %:
 * the driver's residual acceleration after 60 s. */
static void test_dyno_road_load(void)
{
    pt_powertrain *p = load("bev_simple.json");
    if (!p) return;
    const double r = p->radius;
    double f_road = 1500.0 * p->vehicle->g * 0.015 + 0.5 * 1.2 * 0.3 * 2.2 * 20.0 * 20.0;
    pt_sim *s = started(p, 20.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, 20.0));
    for (int k = 0; k < 6000; ++k) CHECK_OK(pt_sim_step(s));
    double road_hub = out(s, PT_SIM_OUT_WHEEL_TORQUE), pedal = out(s, PT_SIM_OUT_ACCEL_PEDAL);
    CHECK_REL(road_hub, f_road * r, 5e-3);
    CHECK(out(s, PT_SIM_OUT_MISS) == 0.0);
    pt_sim_free(s);

    s = started(p, 20.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, 20.0 / r));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, pedal));
    for (int k = 0; k < 2000; ++k) CHECK_OK(pt_sim_step(s));
    double dyno_hub = out(s, PT_SIM_OUT_WHEEL_TORQUE);
    CHECK_REL(dyno_hub, f_road * r, 5e-3);
    printf("road load at 20 m/s: %.2f N m by hand, %.2f on the road (driver), %.2f on the dynamometer (pedal %.4f)\n",
           f_road * r, road_hub, dyno_hub, pedal);
    CHECK(out(s, PT_SIM_OUT_MISS) == 0.0); /* no driver, no miss */
    pt_sim_free(s);

    /* the miss flag: a start towards 30 m/s cannot follow a step in the target */
    s = started(p, 0.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, 30.0));
    CHECK_OK(pt_sim_step(s));
    CHECK(out(s, PT_SIM_OUT_MISS) == 1.0);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* The driver and the dynamometer together: refused by the step (PT_E_STATE,
 * the state unchanged) and by a whole cycle; an imposed speed above 200 m/s
 * is out of range. */
static void test_illegal(void)
{
    pt_powertrain *p = load("bev_simple.json");
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    if (!p || !c) return;
    pt_sim *s = started(p, 10.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, 10));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, 31.25));
    pt_sim_state before = s->s;
    CHECK_ERR(pt_sim_step(s), PT_E_STATE,
              "simulation: the built-in driver (input target_speed_m_s = 10) and the dynamometer (input "
              "wheel_speed_rad_s = 31.25) are both on: set one of them < 0");
    CHECK(memcmp(&before, &s->s, sizeof before) == 0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, -1));
    CHECK_ERR(pt_sim_run_cycle(NULL, 0, NULL, 0, NULL, s, c, 1), PT_E_STATE,
              "pt_sim_run_cycle: the dynamometer is on (input wheel_speed_rad_s >= 0): a cycle is driven by the "
              "built-in driver; set wheel_speed_rad_s < 0 first");
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, 700), PT_E_RANGE,
              "simulation: input wheel_speed_rad_s: expected a number <= 625 rad/s (200 m/s; < 0: off), got 700");
    CHECK_OK(pt_sim_step(s));
    pt_sim_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* A snapshot taken on the dynamometer with a commanded gear continues
 * bit-identically (the new inputs are part of the state). */
static void test_snapshot_modes(void)
{
    pt_powertrain *p = load("p2_simple.json");
    if (!p) return;
    pt_sim *s = started(p, 12.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_WHEEL_SPEED, 12.0 / p->radius));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 2));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.6));
    for (int k = 0; k < 150; ++k) CHECK_OK(pt_sim_step(s));
    size_t n = 0;
    CHECK(pt_sim_snapshot(NULL, 0, &n, s) == PT_E_BUFFER_TOO_SMALL);
    char *snap = malloc(n);
    CHECK_OK(pt_sim_snapshot(snap, n, &n, s));
    enum { N = 300 };
    static double a[N][PT_SIM_OUT_COUNT], b[N][PT_SIM_OUT_COUNT];
    for (int k = 0; k < N; ++k) {
        if (k == 100) CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 0));
        CHECK_OK(pt_sim_step(s));
        CHECK_OK(pt_sim_get_outputs(a[k], PT_SIM_OUT_COUNT, s));
    }
    CHECK_OK(pt_sim_restore(s, snap, n));
    double g;
    CHECK_OK(pt_sim_get_input(&g, s, PT_SIM_IN_GEAR));
    CHECK(g == 2.0);
    for (int k = 0; k < N; ++k) {
        if (k == 100) CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_GEAR, 0));
        CHECK_OK(pt_sim_step(s));
        CHECK_OK(pt_sim_get_outputs(b[k], PT_SIM_OUT_COUNT, s));
    }
    CHECK(memcmp(a, b, sizeof a) == 0);
    free(snap);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Mode request on the hybrids: electric keeps the engine off on a light
 * cruise (no fuel, the battery pays the hub energy and more: losses) but
 * lets it in when the pedal asks more than the motor has; engine mode runs
 * the engine while moving and burns fuel; the series genset follows the
 * request the same way; a request to a non-hybrid, or not 0/1/2, is
 * refused. */
static void cruise(const pt_powertrain *p, double mode, int steps, double *fuel, int *engine_steps, double *e_bat,
                   double *e_hub)
{
    pt_sim *s = started(p, 15.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_MODE, mode));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, 15.0));
    *engine_steps = 0;
    *e_bat = *e_hub = 0.0;
    for (int k = 0; k < steps; ++k) {
        CHECK_OK(pt_sim_step(s));
        *engine_steps += out(s, PT_SIM_OUT_ENGINE_ON) != 0.0;
        *e_bat += out(s, PT_SIM_OUT_BATTERY_POWER) * 0.01;
        *e_hub += out(s, PT_SIM_OUT_WHEEL_TORQUE) * out(s, PT_SIM_OUT_SPEED) / p->radius * 0.01;
    }
    *fuel = out(s, PT_SIM_OUT_FUEL_USED);
    pt_sim_free(s);
}

static void test_mode_request(void)
{
    pt_powertrain *p = load("p2_simple.json"), *se = load("series_simple.json"), *bev = load("bev_simple.json");
    if (!p || !se || !bev) return;
    double fuel, e_bat, e_hub;
    int on;
    cruise(p, 1, 3000, &fuel, &on, &e_bat, &e_hub);
    printf("p2_simple, 30 s at 15 m/s: electric: engine on %d steps, fuel %.2f g, battery %.0f J for %.0f J at the hubs\n",
           on, fuel, e_bat, e_hub);
    CHECK(on == 0 && fuel == 0.0);
    CHECK(e_hub > 0.0 && e_bat > e_hub);
    cruise(p, 2, 3000, &fuel, &on, &e_bat, &e_hub);
    printf("  engine: engine on %d of 3000 steps, fuel %.2f g, battery %.0f J\n", on, fuel, e_bat);
    CHECK(on >= 2999 && fuel > 1.0);
    /* electric, but the full pedal asks more than the motor has: the engine joins */
    pt_sim *s = started(p, 5.0);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_MODE, 1));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
    int joined = 0;
    for (int k = 0; k < 100; ++k) {
        CHECK_OK(pt_sim_step(s));
        joined += out(s, PT_SIM_OUT_ENGINE_ON) != 0.0;
    }
    CHECK(joined > 0);
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_MODE, 1.5), PT_E_RANGE,
              "simulation: input mode_request: expected a number 0 (the strategy), 1 (electric) or 2 (engine), got 1.5");
    pt_sim_free(s);
    cruise(se, 1, 1000, &fuel, &on, &e_bat, &e_hub);
    CHECK(on == 0 && fuel == 0.0);
    cruise(se, 2, 1000, &fuel, &on, &e_bat, &e_hub);
    CHECK(on == 1000 && fuel > 0.0);
    s = started(bev, 0.0);
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_MODE, 2), PT_E_RANGE,
              "simulation: input mode_request: expected a number 0 (this powertrain is not a hybrid), got 2");
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_MODE, 0));
    pt_sim_free(s);
    pt_powertrain_free(p);
    pt_powertrain_free(se);
    pt_powertrain_free(bev);
}

int main(int argc, char **argv)
{
    if (argc > 1) data_dir = argv[1];
    test_gear_command();
    test_dyno();
    test_dyno_road_load();
    test_illegal();
    test_snapshot_modes();
    test_mode_request();
    return pt_test_done("sim_bench");
}
