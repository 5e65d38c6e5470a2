/* The quasi-static operating point conserves energy where the component
 * inertias enter it (no rotating-mass factor): torque balances of braking
 * steps checked by hand (paper 001 eq. 1 with the inertia terms). */
#include "pt_test.h"

static const char conv[] =
    "{\"type\": \"powertrain\", \"architecture\": \"conventional\","
    " \"vehicle\": {\"mass_kg\": 1200, \"wheel_radius_m\": 0.3, \"wheel_inertia_kg_m2\": 2.0,"
    "   \"drag_coefficient\": 0.32, \"frontal_area_m2\": 2.1, \"rolling_resistance_coefficient\": 0.012},"
    " \"engine\": {\"builtin\": \"engine_si41_geo_1l\", \"inertia_kg_m2\": 0.2},"
    " \"gearbox\": {\"ratios\": [3.5, 2.0, 1.3, 1.0, 0.8], \"final_drive_ratio\": 4.0, \"efficiency\": 0.95,"
    "   \"inertia_kg_m2\": 0.05},"
    " \"accessories\": {\"mechanical_w\": 400}}";

static void braking_coupled(void)
{
    pt_powertrain *p;
    CHECK_OK(pt_powertrain_new_from_json(&p, conv, sizeof conv - 1));
    double op[PT_OP_CHANNEL_COUNT];
    /* 10 m/s, -1 m/s^2, 2nd gear: input speed 10/0.3*8 = 266.7 rad/s > idle, the engine is
     * coupled under fuel cut-off and absorbs T_e = T_shaft + J_e w' + P_acc/w */
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 10.0, -1.0, 0.0, 2, 0.0));
    double i = 8.0, eta = 0.95, w = 10.0 / 0.3, w_in = w * i, dw_in = -1.0 / 0.3 * i;
    double tw = op[PT_OP_WHEEL_TORQUE], b = op[PT_OP_BRAKE_TORQUE], te = op[PT_OP_ENGINE_TORQUE];
    CHECK(tw < 0.0);
    CHECK_NEAR(op[PT_OP_ENGINE_SPEED], w_in, 1e-9);
    /* gearbox input torque of what reaches the wheels before the brakes (reverse flow: x eta / i) */
    double t_gi = (tw + b) * eta / i;
    CHECK_REL(te, t_gi + 0.05 * dw_in + 0.2 * dw_in + 400.0 / w_in, 1e-12);
    /* 2 m/s: input speed 53.3 rad/s < idle: the clutch is open, the brakes take the demand
     * and what the gearbox input inertia releases, J |w'| driving the gearbox (x i eta) */
    CHECK_OK(pt_powertrain_operating_point(op, PT_OP_CHANNEL_COUNT, p, 2.0, -1.0, 0.0, 2, 0.0));
    double b2 = op[PT_OP_BRAKE_TORQUE];
    CHECK_REL(b2, -0.05 * dw_in * i * eta - op[PT_OP_WHEEL_TORQUE], 1e-12);
    CHECK_NEAR(op[PT_OP_ENGINE_SPEED], 1000.0 * 3.14159265358979 / 30.0, 1e-6); /* idling */
    pt_powertrain_free(p);
}

static const char p2[] =
    "{\"type\": \"powertrain\", \"architecture\": \"p2\","
    " \"vehicle\": {\"mass_kg\": 1400, \"wheel_radius_m\": 0.33,"
    "   \"drag_coefficient\": 0.33, \"frontal_area_m2\": 2.6, \"rolling_resistance_coefficient\": 0.01},"
    " \"engine\": \"engine_ci60_mercedes_1p7l\","
    " \"motor\": {\"rated_power_w\": 30000, \"peak_power_w\": 50000, \"base_speed_rad_s\": 200,"
    "   \"max_speed_rad_s\": 700, \"efficiency\": 0.92, \"inertia_kg_m2\": 2.0},"
    " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
    " \"gearbox\": {\"ratios\": [3.6, 2.1, 1.4, 1.0, 0.8], \"final_drive_ratio\": 3.9, \"efficiency\": 0.96}}";

static void braking_motor_inertia(void)
{
    /* Down a 10 % grade accelerating at 0.5 m/s^2: the wheels brake, but the heavy rotor needs
     * more torque than the braking gives (J w' > |T|), so the motor drives whatever the
     * regenerative share: no friction braking, and the motor torque meets the rotor's need. */
    pt_powertrain *p;
    CHECK_OK(pt_powertrain_new_from_json(&p, p2, sizeof p2 - 1));
    double a[PT_OP_CHANNEL_COUNT], b[PT_OP_CHANNEL_COUNT];
    CHECK_OK(pt_powertrain_operating_point(a, PT_OP_CHANNEL_COUNT, p, 5.0, 0.5, -0.1, 1, 0.0));
    CHECK_OK(pt_powertrain_operating_point(b, PT_OP_CHANNEL_COUNT, p, 5.0, 0.5, -0.1, 1, 1.0));
    CHECK(a[PT_OP_WHEEL_TORQUE] < 0.0);
    CHECK(a[PT_OP_MOTOR_TORQUE] > 0.0);
    CHECK_NEAR(a[PT_OP_MOTOR_TORQUE], b[PT_OP_MOTOR_TORQUE], 1e-12);
    CHECK_NEAR(a[PT_OP_BRAKE_TORQUE], 0.0, 1e-12);
    double i = 3.6 * 3.9, eta = 0.96;
    double t_in = a[PT_OP_WHEEL_TORQUE] * eta / i, dw_in = 0.5 / 0.33 * i;
    CHECK_REL(a[PT_OP_MOTOR_TORQUE], t_in + 2.0 * dw_in, 1e-12);
    pt_powertrain_free(p);
}

int main(void)
{
    braking_coupled();
    braking_motor_inertia();
    return pt_test_done("powertrain_op");
}
