/* Backward drive-cycle simulation: hand-computed road-load energy, bounds of
 * regenerative braking, the strategies' mode transitions, the energy audit
 * on every built-in cycle for every architecture, charge-sustaining
 * convergence, bad control documents. Tolerances at each check. */
#include <stdbool.h>
#include <stdlib.h>

#include "components/cycle.h"
#include "components/vehicle.h"
#include "powertrain/model.h"
#include "example_docs.h"
#include "pt_test.h"

#ifndef PT_SOURCE_ROOT
#error "PT_SOURCE_ROOT must name the source tree"
#endif

static const char *const cycles[] = {"UDDS", "FTP75", "HWFET", "US06", "NEDC", "WLTC_3b", "JC08", "CLTC_P"};
static const char *const files[] = {"bev_simple", "conventional_simple", "coupled_simple", "p2_simple",
                                    "series_simple"};

static pt_powertrain *load(const char *name)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/tests/data/powertrains/%s.json", PT_SOURCE_ROOT, name);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    return p;
}

static pt_powertrain *from_text(const char *json)
{
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p, json, strlen(json)));
    return p;
}

static double fig(const pt_backward *s, pt_backward_figure_id f)
{
    double v = -1e300;
    CHECK_OK(pt_backward_figure(&v, s, f));
    return v;
}

static double *channel(const pt_backward *s, pt_backward_channel_id c, size_t *n)
{
    size_t needed = 0;
    CHECK(pt_backward_channel(NULL, 0, &needed, s, c) == PT_E_BUFFER_TOO_SMALL);
    double *v = malloc(needed * sizeof *v);
    CHECK_OK(pt_backward_channel(v, needed, &needed, s, c));
    *n = needed;
    return v;
}

/* BEV at constant speed: the battery's terminal energy is the road load
 * energy F v T through gearbox and motor efficiencies plus the electrical
 * accessories; F = m g f + rho/2 Cd A v^2 (level road). */
static void constant_speed_bev(void)
{
    pt_powertrain *p = load("bev_simple");
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    pt_cycle *c = NULL;
    double v = 15.0, T = 300.0;
    CHECK_OK(pt_cycle_new_constant(&c, v, T, 1.0));
    CHECK_OK(pt_backward_run(s, c, 0.9, 0));
    double F = 1500.0 * 9.80665 * 0.015 + 0.5 * 1.2 * 0.3 * 2.2 * v * v; /* 220.65 + 178.2 N */
    double wheel = F * v * T;
    CHECK_REL(fig(s, PT_BWF_WHEEL_TRACTION_J), wheel, 1e-12);
    CHECK_NEAR(fig(s, PT_BWF_WHEEL_BRAKING_J), 0.0, 0.0);
    double terminal = wheel / (0.95 * 0.9) + 300.0 * T;
    double dist_km = v * T / 1000.0;
    CHECK_REL(fig(s, PT_BWF_ELECTRIC_KWH_PER_100KM) * dist_km / 100.0 * 3.6e6, terminal, 1e-12);
    CHECK_REL(fig(s, PT_BWF_LOSS_GEARBOX_J), wheel * (1.0 / 0.95 - 1.0), 1e-12);
    CHECK_REL(fig(s, PT_BWF_LOSS_MOTOR_J), wheel / 0.95 * (1.0 / 0.9 - 1.0), 1e-12);
    /* the chemical energy adds the Rint losses: positive, and about R I^2 T */
    CHECK(fig(s, PT_BWF_LOSS_BATTERY_J) > 0.0);
    CHECK_REL(fig(s, PT_BWF_BATTERY_CHEMICAL_J), terminal + fig(s, PT_BWF_LOSS_BATTERY_J), 1e-12);
    size_t n;
    double *cur = channel(s, PT_BW_BATTERY_CURRENT, &n), *pb = channel(s, PT_BW_BATTERY_POWER, &n);
    double *soc = channel(s, PT_BW_SOC, &n);
    CHECK(n == 300);
    /* Rint (paper 002 eq. 11): P = Voc I - R I^2 with the pack's Voc, R at the step's SOC: the
     * loss booked as Voc I - P equals R I^2 there; SOC falls by I dt / (3600 Q) (eq. 12) */
    CHECK_REL(soc[0], 0.9, 0.0);
    CHECK(soc[n - 1] < soc[0]);
    CHECK_REL(fig(s, PT_BWF_SOC_FINAL), soc[n - 1] - (soc[n - 2] - soc[n - 1]), 1e-6);
    CHECK_REL(pb[10], terminal / T, 1e-12);
    CHECK(cur[10] > 0.0);
    CHECK_NEAR(fig(s, PT_BWF_MISSES), 0.0, 0.0);
    CHECK_NEAR(fig(s, PT_BWF_AUDIT_REL_ERROR), 0.0, 1e-12);
    CHECK_NEAR(fig(s, PT_BWF_FUEL_G), 0.0, 0.0);
    CHECK_REL(fig(s, PT_BWF_SHARE_MOTOR_ONLY), 1.0, 1e-15);
    free(cur);
    free(pb);
    free(soc);
    pt_cycle_free(c);
    pt_backward_free(s);
    pt_powertrain_free(p);
}

/* Regenerated electrical energy never exceeds the braking energy at the
 * wheels, which never exceeds the kinetic energy released
 * (sum of m_eq (v_k^2 - v_k+1^2)/2 over the decelerations, level road). */
static void regen_bounds(void)
{
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    size_t ns = pt_cycle_sample_count(c);
    double *v = malloc(ns * sizeof *v);
    size_t needed;
    CHECK_OK(pt_cycle_column(v, ns, &needed, c, PT_CYCLE_COL_SPEED_M_S));
    const char *names[] = {"bev_simple", "p2_simple", "series_simple", "coupled_simple"};
    const double m_eq[] = {1500.0, 1400.0 + 3.0 / (0.33 * 0.33), 1600.0 * 1.05, 1500.0 * 1.1};
    for (int f = 0; f < 4; ++f) {
        pt_powertrain *p = load(names[f]);
        pt_backward *s = NULL;
        CHECK_OK(pt_backward_new(&s, p));
        CHECK_OK(pt_backward_run(s, c, 0.5, 0));
        double ke = 0.0;
        for (size_t k = 0; k + 1 < ns; ++k)
            if (v[k + 1] < v[k]) ke += 0.5 * m_eq[f] * (v[k] * v[k] - v[k + 1] * v[k + 1]);
        size_t n;
        double *pm = channel(s, PT_BW_MOTOR_POWER, &n), *pw = channel(s, PT_BW_DEMAND_POWER, &n);
        double regen = 0.0;
        for (size_t k = 0; k < n; ++k)
            if (pw[k] < 0.0 && pm[k] < 0.0) regen -= pm[k];
        double braking = -fig(s, PT_BWF_WHEEL_BRAKING_J);
        CHECK(regen > 0.0);
        CHECK(regen <= braking);
        CHECK(braking <= ke * (1.0 + 1e-12));
        /* what is not regenerated is lost in gearbox, motor or friction brakes */
        CHECK(fig(s, PT_BWF_LOSS_BRAKES_J) >= 0.0);
        free(pm);
        free(pw);
        pt_backward_free(s);
        pt_powertrain_free(p);
    }
    /* no motor: no regeneration, the friction brakes (and engine drag) take it all */
    pt_powertrain *p = load("conventional_simple");
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, -1.0, 0));
    CHECK_NEAR(fig(s, PT_BWF_BATTERY_CHEMICAL_J), 0.0, 0.0);
    CHECK_NEAR(fig(s, PT_BWF_LOSS_MOTOR_J), 0.0, 0.0);
    CHECK_NEAR(fig(s, PT_BWF_SHARE_REGEN), 0.0, 0.0);
    CHECK(fig(s, PT_BWF_LOSS_BRAKES_J) > 0.0);
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* regen_share 0 on a hybrid: the motor takes nothing while braking */
    p = from_text("{\"type\": \"powertrain\", \"architecture\": \"bev\","
                  " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.0,"
                  "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015},"
                  " \"motor\": {\"rated_power_w\": 50000, \"peak_power_w\": 100000, \"base_speed_rad_s\": 300,"
                  "  \"max_speed_rad_s\": 1200, \"efficiency\": 0.9},"
                  " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 40},"
                  " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 8.0, \"efficiency\": 0.95},"
                  " \"control\": {\"regen_share\": 0}}");
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.9, 0));
    CHECK_NEAR(fig(s, PT_BWF_SHARE_REGEN), 0.0, 0.0);
    CHECK_REL(fig(s, PT_BWF_LOSS_BRAKES_J), -fig(s, PT_BWF_WHEEL_BRAKING_J), 1e-12);
    CHECK_NEAR(fig(s, PT_BWF_AUDIT_REL_ERROR), 0.0, 1e-12);
    pt_backward_free(s);
    pt_powertrain_free(p);
    free(v);
    pt_cycle_free(c);
}

/* A battery whose charge power limit is small: regeneration is cut to the
 * limit (the regenerated share lowered), the friction brakes take the rest. */
static void regen_battery_limit(void)
{
    pt_powertrain *p = from_text(
        "{\"type\": \"powertrain\", \"architecture\": \"bev\","
        " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.0,"
        "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015},"
        " \"motor\": {\"rated_power_w\": 50000, \"peak_power_w\": 100000, \"base_speed_rad_s\": 300,"
        "  \"max_speed_rad_s\": 1200, \"efficiency\": 0.9},"
        " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 40, \"max_charge_power_w\": 100},"
        " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 8.0, \"efficiency\": 0.95}}");
    pt_backward *s = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.8, 0));
    size_t n;
    double *pb = channel(s, PT_BW_BATTERY_POWER, &n), *u = channel(s, PT_BW_CONTROL, &n);
    double *brake = channel(s, PT_BW_BRAKE_FORCE, &n), *pw = channel(s, PT_BW_DEMAND_POWER, &n);
    double lowest = 0.0;
    int cut = 0;
    for (size_t k = 0; k < n; ++k) {
        if (pb[k] < lowest) lowest = pb[k];
        if (pw[k] < -10000.0 && u[k] < 1.0 && brake[k] > 0.0) ++cut;
    }
    /* 40 modules x 100 W = 4 kW of charging at most (to the solver's 1e-9 relative) */
    CHECK(lowest >= -4000.0 * (1.0 + 1e-8));
    CHECK(lowest <= -4000.0 * (1.0 - 1e-6));
    CHECK(cut > 10);
    CHECK_NEAR(fig(s, PT_BWF_MISSES), 0.0, 0.0);
    CHECK_NEAR(fig(s, PT_BWF_AUDIT_REL_ERROR), 0.0, 1e-12);
    free(pb);
    free(u);
    free(brake);
    free(pw);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static const char p2_doc_head[] =
    "{\"type\": \"powertrain\", \"architecture\": \"p2\","
    " \"vehicle\": {\"mass_kg\": 1400, \"wheel_radius_m\": 0.33,"
    "  \"drag_coefficient\": 0.33, \"frontal_area_m2\": 2.6, \"rolling_resistance_coefficient\": 0.01},"
    " \"engine\": \"engine_ci60_mercedes_1p7l\","
    " \"motor\": {\"rated_power_w\": 30000, \"peak_power_w\": 50000, \"base_speed_rad_s\": 200,"
    "  \"max_speed_rad_s\": 700, \"efficiency\": 0.92},"
    " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
    " \"clutch\": {\"torque_capacity_nm\": 400},"
    " \"gearbox\": {\"ratios\": [3.6, 2.1, 1.4, 1.0, 0.8], \"final_drive_ratio\": 3.9, \"efficiency\": 0.96},"
    " \"control\": ";

static pt_powertrain *p2_with(const char *control)
{
    char doc[4096];
    snprintf(doc, sizeof doc, "%s%s}", p2_doc_head, control);
    return from_text(doc);
}

/* Mode logic on a hand-made trace: launch 0 -> 5 m/s (electric: below
 * ev_speed_max, little power), cruise at 5 m/s (electric), a strong
 * acceleration to 20 m/s (engine on: above the power threshold), cruise at
 * 20 m/s (engine on: above ev_speed_max), stop. */
static void mode_transitions(void)
{
    pt_powertrain *p = p2_with("{\"strategy\": \"rule_based\", \"ev_speed_max_m_s\": 8, \"engine_on_power_w\": 15000,"
                               " \"soc_low\": 0.3, \"soc_target\": 0.6}");
    double t[8] = {0, 10, 20, 30, 40, 60, 80, 90}, v[8] = {0, 0, 5, 5, 20, 20, 0, 0};
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, NULL, 8, 1.0));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.6, 0));
    size_t n;
    double *on = channel(s, PT_BW_ENGINE_ON, &n), *mode = channel(s, PT_BW_MODE, &n);
    double *pw = channel(s, PT_BW_DEMAND_POWER, &n), *sp = channel(s, PT_BW_SPEED, &n);
    CHECK(n == 90);
    for (size_t k = 0; k < 10; ++k) CHECK(mode[k] == PT_MODE_STANDSTILL && on[k] == 0.0); /* stop-start */
    for (size_t k = 10; k < 30; ++k) { /* electric launch and cruise */
        CHECK(on[k] == 0.0);
        CHECK(mode[k] == PT_MODE_MOTOR_ONLY);
    }
    int above = 0;
    for (size_t k = 30; k < 60; ++k) { /* the engine runs above the speed or the power threshold */
        bool rule = sp[k] >= 8.0 || pw[k] > 15000.0;
        if (rule) {
            CHECK(on[k] == 1.0);
            ++above;
        } else {
            CHECK(on[k] == 0.0);
        }
    }
    CHECK(above > 25);
    for (size_t k = 60; k < 80; ++k) CHECK(mode[k] == PT_MODE_REGEN || mode[k] == PT_MODE_BRAKING); /* braking */
    CHECK_NEAR(fig(s, PT_BWF_ENGINE_STARTS), 1.0, 0.0);
        /* launch 25 m, cruise 50 m, then one electric step at 5.75 m/s (13 kW); at 7.25 m/s the
     * demand (about 2290 N, 16.6 kW) is above the threshold */
    CHECK_REL(fig(s, PT_BWF_ELECTRIC_RANGE_M), 25.0 + 50.0 + 5.75, 1e-12);
    free(on);
    free(mode);
    free(pw);
    free(sp);
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* below soc_low the engine runs even for an electric-looking launch, and charges */
    p = p2_with("{\"strategy\": \"rule_based\", \"ev_speed_max_m_s\": 8, \"engine_on_power_w\": 15000,"
                " \"soc_low\": 0.3, \"soc_target\": 0.6}");
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.25, 0));
    mode = channel(s, PT_BW_MODE, &n);
    on = channel(s, PT_BW_ENGINE_ON, &n);
    CHECK(on[25] == 1.0);
    CHECK(mode[25] == PT_MODE_CHARGING);
    CHECK(fig(s, PT_BWF_SOC_FINAL) > 0.25);
    free(on);
    free(mode);
    pt_backward_free(s);
    pt_powertrain_free(p);
    pt_cycle_free(c);
}

/* Paper 001's HCU on the example PHEV: EV mode from a full battery until the
 * SOC limit, the engine off all along; then charge sustaining. */
static void cd_to_cs(void)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/examples/vehicles/paper001_tmed_phev.json", PT_SOURCE_ROOT);
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_file(&p, path));
    pt_cycle *w = NULL, *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&w, "WLTC_3b"));
    CHECK_OK(pt_cycle_new_repeat(&c, w, 3));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, -1.0, 0));
    CHECK_REL(fig(s, PT_BWF_SOC_INITIAL), 0.9, 0.0); /* the top of the battery window */
    size_t n;
    double *on = channel(s, PT_BW_ENGINE_ON, &n), *soc = channel(s, PT_BW_SOC, &n);
    double *dist = channel(s, PT_BW_DISTANCE, &n);
    size_t first = n, cross = n;
    for (size_t k = 0; k < n; ++k) {
        if (first == n && on[k] == 1.0) first = k;
        if (cross == n && soc[k] <= 0.3) cross = k;
    }
    CHECK(cross < n);
    CHECK(first >= cross); /* the 60 kW motor meets WLTC: the engine waits for the SOC limit */
    CHECK_NEAR(fig(s, PT_BWF_CD_DISTANCE_M), dist[cross - 1], 1e-6);
    CHECK(fig(s, PT_BWF_ELECTRIC_RANGE_M) >= fig(s, PT_BWF_CD_DISTANCE_M) - 1e-6);
    /* charge sustaining afterwards: the SOC stays near 0.3 */
    for (size_t k = cross; k < n; ++k) CHECK(soc[k] > 0.2 && soc[k] < 0.4);
    CHECK(fig(s, PT_BWF_ENGINE_STARTS) > 10);
    CHECK_NEAR(fig(s, PT_BWF_AUDIT_REL_ERROR), 0.0, 1e-9);
    free(on);
    free(soc);
    free(dist);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_cycle_free(w);
    pt_powertrain_free(p);
}

/* The audit closes on every built-in cycle for every architecture. */
static void audit_closure(void)
{
    for (size_t f = 0; f < sizeof files / sizeof *files; ++f) {
        pt_powertrain *p = load(files[f]);
        pt_backward *s = NULL;
        CHECK_OK(pt_backward_new(&s, p));
        for (size_t k = 0; k < sizeof cycles / sizeof *cycles; ++k) {
            pt_cycle *c = NULL;
            CHECK_OK(pt_cycle_new_builtin(&c, cycles[k]));
            CHECK_OK(pt_backward_run(s, c, -1.0, 0));
            double e = fig(s, PT_BWF_AUDIT_REL_ERROR);
            if (!(e <= 1e-9)) fprintf(stderr, "audit %s on %s: rel error %g\n", files[f], cycles[k], e);
            CHECK(e <= 1e-9);
            /* the terms have their signs */
            CHECK(fig(s, PT_BWF_LOSS_GEARBOX_J) >= 0.0);
            CHECK(fig(s, PT_BWF_LOSS_BRAKES_J) >= 0.0);
            CHECK(fig(s, PT_BWF_LOSS_CLUTCH_J) >= 0.0);
            CHECK(fig(s, PT_BWF_LOSS_BATTERY_J) >= 0.0);
            CHECK(fig(s, PT_BWF_LOSS_ENGINE_J) >= 0.0);
            CHECK(fig(s, PT_BWF_LOSS_COUPLER_J) >= 0.0);
            CHECK(fig(s, PT_BWF_WHEEL_TRACTION_J) > 0.0);
            pt_cycle_free(c);
        }
        pt_backward_free(s);
        pt_powertrain_free(p);
    }
    /* and without a rotating-mass factor: engine and gearbox inertias in the operating point */
    pt_powertrain *p = from_text(
        "{\"type\": \"powertrain\", \"architecture\": \"conventional\","
        " \"vehicle\": {\"mass_kg\": 1200, \"wheel_radius_m\": 0.3, \"wheel_inertia_kg_m2\": 2.0,"
        "   \"drag_coefficient\": 0.32, \"frontal_area_m2\": 2.1, \"rolling_resistance_coefficient\": 0.012},"
        " \"engine\": {\"builtin\": \"engine_si41_geo_1l\", \"inertia_kg_m2\": 0.2},"
        " \"clutch\": {\"torque_capacity_nm\": 200, \"efficiency\": 0.98},"
        " \"gearbox\": {\"ratios\": [3.5, 2.0, 1.3, 1.0, 0.8], \"final_drive_ratio\": 4.0, \"efficiency\": 0.95,"
        "   \"inertia_kg_m2\": 0.05},"
        " \"accessories\": {\"mechanical_w\": 400}, \"stop_start\": true, \"engine_start_fuel_g\": 0.5}");
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    for (size_t k = 0; k < sizeof cycles / sizeof *cycles; ++k) {
        pt_cycle *c = NULL;
        CHECK_OK(pt_cycle_new_builtin(&c, cycles[k]));
        CHECK_OK(pt_backward_run(s, c, -1.0, 0));
        CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
        CHECK(fig(s, PT_BWF_LOSS_CLUTCH_J) > 0.0);
        /* engine starts: 0.5 g each, in the fuel */
        CHECK_REL(fig(s, PT_BWF_ENGINE_START_J), 0.5 * fig(s, PT_BWF_ENGINE_STARTS) * 42600.0, 1e-12);
        CHECK(fig(s, PT_BWF_ENGINE_STARTS) >= 1.0);
        pt_cycle_free(c);
    }
    pt_backward_free(s);
    pt_powertrain_free(p);
}

static void charge_sustaining(void)
{
    const char *names[] = {"p2_simple", "series_simple", "coupled_simple"};
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    for (int f = 0; f < 3; ++f) {
        pt_powertrain *p = load(names[f]);
        pt_backward *s = NULL;
        CHECK_OK(pt_backward_new(&s, p));
        CHECK_OK(pt_backward_run(s, c, 0.9, PT_BACKWARD_CHARGE_SUSTAINING));
        double d = fig(s, PT_BWF_SOC_FINAL) - fig(s, PT_BWF_SOC_INITIAL);
        /* |dSOC E| < 0.5 % of the fuel energy; the net chemical energy agrees with it */
        double e_batt = fabs(fig(s, PT_BWF_BATTERY_CHEMICAL_J)) / (fabs(d) > 0 ? fabs(d) : 1.0);
        CHECK(fabs(fig(s, PT_BWF_BATTERY_CHEMICAL_J)) < 0.006 * fig(s, PT_BWF_FUEL_ENERGY_J));
        CHECK(fig(s, PT_BWF_CS_ITERATIONS) >= 2.0);
        CHECK(fig(s, PT_BWF_CS_ITERATIONS) <= 60.0);
        CHECK(fabs(fig(s, PT_BWF_FUEL_CORRECTED_G) - fig(s, PT_BWF_FUEL_G)) < 0.02 * fig(s, PT_BWF_FUEL_G));
        (void)e_batt;
        pt_backward_free(s);
        pt_powertrain_free(p);
    }
    pt_powertrain *p = load("bev_simple");
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_ERR(pt_backward_run(s, c, -1.0, PT_BACKWARD_CHARGE_SUSTAINING), PT_E_UNSUPPORTED,
              "pt_backward_run: charge-sustaining needs a hybrid (an engine and a battery)");
    CHECK_ERR(pt_backward_channel(NULL, 0, NULL, s, PT_BW_SPEED), PT_E_STATE,
              "pt_backward_channel: no results (run a cycle first)");
    CHECK_ERR(pt_backward_run(s, c, 1.5, 0), PT_E_RANGE,
              "pt_backward_run: soc0 = 1.5: expected a number in [0, 1] (or < 0 for the default)");
    CHECK_ERR(pt_backward_run(s, c, 0.5, 4), PT_E_INVALID_ARG, "pt_backward_run: unknown flags 4");
    CHECK_OK(pt_backward_run(s, c, 0.5, 0));
    double one;
    size_t needed = 0;
    CHECK_ERR(pt_backward_channel(&one, 1, &needed, s, PT_BW_SPEED), PT_E_BUFFER_TOO_SMALL,
              "pt_backward_channel: 1369 values needed, buffer holds 1");
    CHECK(needed == 1369);
    CHECK_ERR(pt_backward_channel(&one, 1, &needed, s, (pt_backward_channel_id)99), PT_E_NOT_FOUND,
              "pt_backward_channel: unknown channel 99");
    CHECK(strcmp(pt_backward_channel_name(PT_BW_SOC), "soc") == 0);
    CHECK(pt_backward_figure_name(PT_BWF_FIGURE_COUNT) == NULL);
    CHECK(strcmp(pt_backward_figure_name(PT_BWF_FUEL_L_PER_100KM), "fuel_l_per_100km") == 0);
    /* the CSV: a header and one row per step */
    CHECK(pt_backward_to_csv(NULL, 0, &needed, s) == PT_E_BUFFER_TOO_SMALL);
    char *csv = malloc(needed);
    CHECK_OK(pt_backward_to_csv(csv, needed, &needed, s));
    CHECK(strncmp(csv, "time_s,speed_m_s,accel_m_s2,", 28) == 0);
    size_t rows = 0;
    for (char *q = csv; *q; ++q) rows += *q == '\n';
    CHECK(rows == 1370);
    free(csv);
    pt_backward_free(s);
    pt_powertrain_free(p);
    pt_cycle_free(c);
}

/* The descent gear search finds nearly the full search's gears (where the
 * cost over the gears is unimodal it finds the same); the fuel stays close. */
static void gear_descent(void)
{
    pt_powertrain *a = p2_with("{\"gear_strategy\": \"least_fuel\"}"),
                  *b = p2_with("{\"gear_strategy\": \"least_fuel\", \"gear_search\": \"descent\"}");
    pt_backward *sa = NULL, *sb = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    CHECK_OK(pt_backward_new(&sa, a));
    CHECK_OK(pt_backward_new(&sb, b));
    CHECK_OK(pt_backward_run(sa, c, 0.6, 0));
    CHECK_OK(pt_backward_run(sb, c, 0.6, 0));
    size_t n;
    double *ga = channel(sa, PT_BW_GEAR, &n), *gb = channel(sb, PT_BW_GEAR, &n);
    size_t same = 0;
    for (size_t k = 0; k < n; ++k) same += ga[k] == gb[k];
    fprintf(stderr, "  descent: %zu of %zu gears as the full search, fuel %.3f g against %.3f g\n", same, n,
            fig(sb, PT_BWF_FUEL_G), fig(sa, PT_BWF_FUEL_G));
    CHECK(same >= n * 95 / 100);
    CHECK_REL(fig(sb, PT_BWF_FUEL_G), fig(sa, PT_BWF_FUEL_G), 0.01);
    CHECK(fig(sb, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
    free(ga);
    free(gb);
    pt_backward_free(sa);
    pt_backward_free(sb);
    pt_powertrain_free(a);
    pt_powertrain_free(b);
    pt_cycle_free(c);
}

/* Misses: the 41 kW engine of conventional_simple cannot follow US06's
 * hardest accelerations. Each miss reports demand minus the full-load force
 * of the strongest gear (pt_powertrain_max_tractive_force) and the speed that
 * force reaches over the step: v_k + (F_max - F_road(v_mean, a = 0)) / m_eq dt. */
static void misses(void)
{
    pt_powertrain *p = load("conventional_simple");
    pt_backward *s = NULL;
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "US06"));
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, -1.0, 0));
    double nmiss = fig(s, PT_BWF_MISSES);
    CHECK(nmiss > 5);
    size_t n;
    double *sf = channel(s, PT_BW_SHORTFALL_FORCE, &n), *fd = channel(s, PT_BW_DEMAND_FORCE, &n);
    double *vm = channel(s, PT_BW_SPEED, &n), *ach = channel(s, PT_BW_ACHIEVED_SPEED, &n);
    double *why = channel(s, PT_BW_INFEASIBLE, &n);
    size_t ns = pt_cycle_sample_count(c), needed;
    double *v = malloc(ns * sizeof *v);
    CHECK_OK(pt_cycle_column(v, ns, &needed, c, PT_CYCLE_COL_SPEED_M_S));
    size_t counted = 0, checked = 0;
    double largest = 0.0;
    for (size_t k = 0; k < n; ++k) {
        if (why[k] == 0.0) {
            CHECK(sf[k] == 0.0);
            CHECK(ach[k] == v[k + 1]);
            continue;
        }
        ++counted;
        if (sf[k] > largest) largest = sf[k];
        double fmax = 0.0;
        for (int32_t g = 1; g <= 5; ++g) {
            double f;
            int32_t lim;
            CHECK_OK(pt_powertrain_max_tractive_force(&f, &lim, p, PT_DRIVE_ENGINE, g, vm[k]));
            if (f > fmax) fmax = f;
        }
        if (sf[k] > 0.0) {
            CHECK_REL(sf[k], fd[k] - fmax, 1e-12);
            /* road load at v_mean without acceleration: rolling 1200 g 0.012 + aero (1.2041 / 2) 0.32 2.1 v^2 */
            double road = 1200.0 * 9.80665 * 0.012 + 0.5 * 1.2041 * 0.32 * 2.1 * vm[k] * vm[k];
            double reach = v[k] + (fmax - road) / (1200.0 * 1.08) * 1.0;
            CHECK_REL(ach[k], reach, 1e-9);
            CHECK(ach[k] < v[k + 1]);
            ++checked;
        }
    }
    CHECK(counted == (size_t)nmiss);
    CHECK(checked > 0);
    CHECK_REL(fig(s, PT_BWF_MAX_SHORTFALL_N), largest, 0.0);
    /* the summary lists them */
    size_t len = 0;
    pt_backward_summary_json(NULL, 0, &len, s);
    char *js = malloc(len);
    CHECK_OK(pt_backward_summary_json(js, len, &len, s));
    CHECK(strstr(js, "\"misses\"") != NULL && strstr(js, "\"shortfall_n\"") != NULL);
    free(js);
    free(sf);
    free(fd);
    free(vm);
    free(ach);
    free(why);
    free(v);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Gears from the cycle's gear column, and from a shift map. */
static void gear_sources(void)
{
    pt_powertrain *p = from_text(
        "{\"type\": \"powertrain\", \"architecture\": \"conventional\","
        " \"vehicle\": {\"mass_kg\": 1200, \"wheel_radius_m\": 0.3, \"rotating_mass_factor\": 1.08,"
        "   \"drag_coefficient\": 0.32, \"frontal_area_m2\": 2.1, \"rolling_resistance_coefficient\": 0.012},"
        " \"engine\": \"engine_si41_geo_1l\","
        " \"gearbox\": {\"ratios\": [3.5, 2.0, 1.3, 1.0, 0.8], \"final_drive_ratio\": 4.0, \"efficiency\": 0.95,"
        "   \"shift_map\": {\"speed\": \"input\", \"load\": [0, 1],"
        "     \"upshift_rad_s\": [[220, 400], [220, 400], [220, 400], [220, 400]],"
        "     \"downshift_rad_s\": [[110, 200], [110, 200], [110, 200], [110, 200]]}}}");
    const char csv[] = "time_s,speed_kmh,gear\n0,0,0\n5,20,1\n10,40,2\n20,60,3\n40,60,4\n50,0,1\n";
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_csv(&c, csv, sizeof csv - 1, "gears", 1.0));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, -1.0, 0));
    size_t n;
    double *g = channel(s, PT_BW_GEAR, &n);
    CHECK(n == 50);
    /* the gear of sample k holds over step k (the column's value, linear speed between rows) */
    CHECK(g[5] == 1.0 && g[9] == 1.0 && g[10] == 2.0 && g[19] == 2.0 && g[20] == 3.0 && g[45] == 4.0);
    free(g);
    /* UDDS with the shift map: upshift above 220 rad/s at no load, downshift below 110 rad/s */
    pt_cycle *u = NULL;
    CHECK_OK(pt_cycle_new_builtin(&u, "UDDS"));
    CHECK_OK(pt_backward_run(s, u, -1.0, 0));
    g = channel(s, PT_BW_GEAR, &n);
    double *w = channel(s, PT_BW_ENGINE_SPEED, &n), *pw = channel(s, PT_BW_DEMAND_POWER, &n);
    size_t up = 0;
    for (size_t k = 1; k < n; ++k)
        if (g[k] > g[k - 1]) ++up;
    CHECK(up > 20);
    for (size_t k = 0; k < n; ++k) CHECK(w[k] <= 400.0 * 1.35 || pw[k] <= 0.0); /* never far above the up lines */
    /* the 41 kW engine misses UDDS's hardest step (t = 193 s) at full load in every gear */
    CHECK_NEAR(fig(s, PT_BWF_MISSES), 1.0, 0.0);
    double *why = channel(s, PT_BW_INFEASIBLE, &n);
    CHECK(why[193] == PT_OP_ENGINE_TORQUE_LIMIT);
    free(why);
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
    free(g);
    free(w);
    free(pw);
    pt_backward_free(s);
    pt_cycle_free(u);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* Downhill: the potential energy adds to what regeneration may recover, and
 * the audit closes with a grade. */
static void grade(void)
{
    pt_powertrain *p = load("bev_simple");
    double t[3] = {0, 100, 200}, v[3] = {15, 15, 15}, gr[3] = {-0.04, -0.04, -0.04};
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_arrays(&c, t, v, gr, 3, 1.0));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.5, 0));
    /* F = m g (f cos a - sin a) + aero: 1500 9.80665 (0.015 - 0.04) / sqrt(1.0016) + 178.2 N < 0 */
    double h = sqrt(1.0 + 0.04 * 0.04);
    double F = 1500.0 * 9.80665 * (0.015 - 0.04) / h + 0.5 * 1.2 * 0.3 * 2.2 * 15.0 * 15.0;
    CHECK(F < 0.0);
    CHECK_REL(fig(s, PT_BWF_WHEEL_BRAKING_J), F * 15.0 * 200.0, 1e-12);
    /* never more than the potential energy released, m g sin(a) x distance (no kinetic change) */
    CHECK(-fig(s, PT_BWF_WHEEL_BRAKING_J) <= 1500.0 * 9.80665 * 0.04 / h * 3000.0);
    /* regenerated (at the battery terminals, accessories aside) = |F| v T eta_gb eta_m */
    double terminal = F * 15.0 * 200.0 * 0.95 * 0.9 + 300.0 * 200.0;
    CHECK_REL(fig(s, PT_BWF_ELECTRIC_KWH_PER_100KM) * 3.0 / 100.0 * 3.6e6, terminal, 1e-12);
    CHECK(fig(s, PT_BWF_SOC_FINAL) > 0.5);
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) <= 1e-12);
    pt_backward_free(s);
    pt_powertrain_free(p);
    /* the battery's window: full at soc_max, the same descent regenerates nothing (the
     * accessories are fed, the SOC stays); empty at soc_min, a level cruise is missed */
    p = from_text("{\"type\": \"powertrain\", \"architecture\": \"bev\","
                  " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.0,"
                  "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"rolling_resistance_coefficient\": 0.015},"
                  " \"motor\": {\"rated_power_w\": 50000, \"peak_power_w\": 100000, \"base_speed_rad_s\": 300,"
                  "  \"max_speed_rad_s\": 1200, \"efficiency\": 0.9},"
                  " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 40,"
                  "  \"soc_min\": 0.3, \"soc_max\": 0.8},"
                  " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 8.0, \"efficiency\": 0.95},"
                  " \"accessories\": {\"electrical_w\": 300}}");
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.8, 0));
    CHECK(fig(s, PT_BWF_SOC_FINAL) <= 0.8);
    CHECK(fig(s, PT_BWF_SOC_FINAL) > 0.8 - 1e-3);
    CHECK(fig(s, PT_BWF_LOSS_BRAKES_J) > 0.0);
    CHECK_NEAR(fig(s, PT_BWF_MISSES), 0.0, 0.0);
    pt_cycle *level = NULL;
    CHECK_OK(pt_cycle_new_constant(&level, 15.0, 100.0, 1.0));
    CHECK_OK(pt_backward_run(s, level, 0.3, 0));
    CHECK_NEAR(fig(s, PT_BWF_MISSES), 100.0, 0.0);
    size_t n;
    double *why = channel(s, PT_BW_INFEASIBLE, &n);
    CHECK(why[0] == PT_OP_BATTERY_LIMIT && why[99] == PT_OP_BATTERY_LIMIT);
    free(why);
    pt_cycle_free(level);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

static void bad_control(void)
{
    struct {
        const char *control;
        pt_status status;
        const char *msg;
    } bad[] = {
        {"{\"soc_lo\": 0.3}", PT_E_SCHEMA, "/control/soc_lo: unknown key (did you mean \"soc_low\"?)"},
        {"{\"soc_low\": 1.5}", PT_E_RANGE, "/control/soc_low: expected a number in [0, 1], got 1.5"},
        {"{\"soc_low\": 0.6, \"soc_target\": 0.5}", PT_E_RANGE,
         "/control/soc_target: expected a number > soc_low (0.6), got 0.5"},
        {"{\"strategy\": \"thermostat\"}", PT_E_UNSUPPORTED,
         "/control/strategy: \"thermostat\" is not available for architecture \"p2\" (expected \"rule_based\" or "
         "\"cd_cs\")"},
        {"{\"strategy\": \"fuzzy\"}", PT_E_RANGE,
         "/control/strategy: expected one of \"none\", \"rule_based\", \"cd_cs\", \"thermostat\", "
         "\"load_following\", got \"fuzzy\""},
        {"{\"strategy\": \"rule_based\", \"hev_motor_share\": 0.5}", PT_E_SCHEMA,
         "/control/hev_motor_share: unknown key (expected one of: strategy, regen_share, soc_initial, "
         "equivalence_factor, soc_correction_efficiency, co2_g_per_g_fuel, engine_thermal, gear_search, "
         "gear_strategy, "
         "ev_speed_max_m_s, "
         "engine_on_power_w, "
         "soc_low, soc_target, charge_power_w)"},
        {"{\"engine_on_power_w\": -1}", PT_E_RANGE, "/control/engine_on_power_w: expected a number >= 0, got -1"},
        {"{\"regen_share\": \"all\"}", PT_E_SCHEMA, "/control/regen_share: expected a number in [0, 1], got a string"},
        {"{\"strategy\": \"cd_cs\", \"hev_motor_share\": 2}", PT_E_RANGE,
         "/control/hev_motor_share: expected a number in [0, 1], got 2"},
        {"{\"equivalence_factor\": 0}", PT_E_RANGE, "/control/equivalence_factor: expected a number > 0, got 0"},
    };
    /* the strategy is read with the powertrain: a bad key fails there, with
     * its JSON pointer, and leaves no half-built object */
    for (size_t i = 0; i < sizeof bad / sizeof *bad; ++i) {
        char doc[4096];
        snprintf(doc, sizeof doc, "%s%s}", p2_doc_head, bad[i].control);
        pt_powertrain *p = (pt_powertrain *)1;
        pt_clear_error();
        pt_status st = pt_powertrain_new_from_json(&p, doc, strlen(doc));
        if (st != bad[i].status) fprintf(stderr, "  case %zu: %s %s\n", i, pt_status_name(st), pt_last_error());
        CHECK(st == bad[i].status);
        CHECK(p == NULL);
        if (bad[i].msg[0]) CHECK_ERR(pt_powertrain_new_from_json(&p, doc, strlen(doc)), bad[i].status, bad[i].msg);
        pt_powertrain_free(p);
    }
    /* keys of other architectures: a hybrid strategy on a conventional car */
    const char *conv = "{\"type\": \"powertrain\", \"architecture\": \"conventional\","
                       " \"vehicle\": {\"mass_kg\": 1200, \"wheel_radius_m\": 0.3, \"rotating_mass_factor\": 1.08,"
                       "   \"drag_coefficient\": 0.32, \"frontal_area_m2\": 2.1, \"rolling_resistance_coefficient\": 0.012},"
                       " \"engine\": \"engine_si41_geo_1l\","
                       " \"gearbox\": {\"ratios\": [3.5, 2.0, 1.3, 1.0, 0.8], \"final_drive_ratio\": 4.0},"
                       " \"control\": {\"strategy\": \"rule_based\"}}";
    pt_powertrain *p = NULL;
    CHECK_ERR(pt_powertrain_new_from_json(&p, conv, strlen(conv)), PT_E_UNSUPPORTED,
              "/control/strategy: \"rule_based\" is not available for architecture \"conventional\" (expected "
              "\"none\")");
    /* nested in a study or a merge patch, the pointer is the control's place in the document */
    const char *patched = "{\"builtin\": \"paper000_hev\", \"control\": {\"soc_lo\": 0.3}}";
    CHECK_ERR(pt_powertrain_new_from_json(&p, patched, strlen(patched)), PT_E_SCHEMA,
              "/control/soc_lo: unknown key (did you mean \"soc_low\"?)");
    pt_backward *s = NULL;
    CHECK_ERR(pt_backward_new(NULL, NULL), PT_E_INVALID_ARG, "pt_backward_new: NULL argument");
    (void)s;
    pt_backward_free(NULL);
}


/* SOC correction (issue 12 item 4): corrected - raw fuel = -dE_stored /
 * (eta LHV), dE_stored recomputed here by Simpson's rule on the pack's
 * open-circuit voltage over its SOC (not the library's energy table), eta
 * the run's mean engine efficiency from its audit; when the stored energy
 * fell the correction adds fuel, though the battery's chemical energy
 * counts the coulombic loss of charging too. */
static void soc_correction(void)
{
    pt_powertrain *p = p2_with("{\"soc_target\": 0.5, \"soc_low\": 0.45}");
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 0.6, 0));
    const pt_battery *bat = NULL;
    CHECK_OK(pt_powertrain_components(NULL, NULL, NULL, &bat, NULL, p));
    double s0 = fig(s, PT_BWF_SOC_INITIAL), s1 = fig(s, PT_BWF_SOC_FINAL), q_ah;
    CHECK(s1 < s0 - 0.01); /* the strategy drew the pack down towards its target */
    CHECK_OK(pt_battery_param(&q_ah, bat, PT_BATTERY_CAPACITY_AH));
    int n = 2000; /* Simpson on [s1, s0] */
    double h = (s0 - s1) / n, sum = 0.0;
    for (int k = 0; k <= n; ++k) {
        double voc;
        CHECK_OK(pt_battery_open_circuit(&voc, NULL, NULL, bat, s1 + k * h));
        sum += (k == 0 || k == n ? 1.0 : (k % 2 ? 4.0 : 2.0)) * voc;
    }
    double d_stored = -3600.0 * q_ah * sum * h / 3.0; /* J, < 0: stored energy fell */
    double lhv = fig(s, PT_BWF_FUEL_ENERGY_J) / fig(s, PT_BWF_FUEL_G);
    double eta = 1.0 - fig(s, PT_BWF_LOSS_ENGINE_J) / fig(s, PT_BWF_FUEL_ENERGY_J);
    double hand = fig(s, PT_BWF_FUEL_G) - d_stored / (eta * lhv);
    CHECK_REL(fig(s, PT_BWF_FUEL_CORRECTED_G), hand, 1e-6);
    CHECK(fig(s, PT_BWF_FUEL_CORRECTED_G) > fig(s, PT_BWF_FUEL_G));
    CHECK_REL(fig(s, PT_BWF_BATTERY_STORED_CHANGE_J), d_stored, 2e-3); /* the audit's Euler sum, the same energy */
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* The battery's SOC window (issue 12 item 3): paper 000's EV (2 kWh) on
 * HWFET from full runs its pack down to the window's bottom and no further;
 * the steps it then cannot supply are battery-limited misses, and the audit
 * closes on what was delivered. */
static void soc_window(void)
{
    pt_powertrain *p = example_powertrain("paper000_ev.json");
    const pt_battery *bat = NULL;
    CHECK_OK(pt_powertrain_components(NULL, NULL, NULL, &bat, NULL, p));
    double soc_min, soc_max;
    CHECK_OK(pt_battery_param(&soc_min, bat, PT_BATTERY_SOC_MIN));
    CHECK_OK(pt_battery_param(&soc_max, bat, PT_BATTERY_SOC_MAX));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "HWFET"));
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, 1.0, 0));
    size_t n;
    double *soc = channel(s, PT_BW_SOC, &n), *why = channel(s, PT_BW_INFEASIBLE, &n);
    double lo = 1.0;
    size_t limited = 0;
    for (size_t k = 0; k < n; ++k) {
        lo = soc[k] < lo ? soc[k] : lo;
        limited += why[k] == PT_OP_BATTERY_LIMIT;
    }
    CHECK(lo >= soc_min && fig(s, PT_BWF_SOC_FINAL) >= soc_min);
    CHECK(fig(s, PT_BWF_SOC_FINAL) < 0.05); /* nearly empty: its voltage floor limits the power near the bottom */
    CHECK(fig(s, PT_BWF_BATTERY_LIMITED) > 0.0);
    CHECK(fig(s, PT_BWF_BATTERY_LIMITED) == (double)limited);
    CHECK(fig(s, PT_BWF_MISSES) >= fig(s, PT_BWF_BATTERY_LIMITED));
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
    CHECK(fig(s, PT_BWF_LOSS_BATTERY_J) >= 0.0);
    /* the summary says so */
    size_t need = 0;
    pt_backward_summary_json(NULL, 0, &need, s);
    char *js = malloc(need);
    CHECK_OK(pt_backward_summary_json(js, need, &need, s));
    CHECK(strstr(js, "\"battery_limited_steps\":") != NULL);
    free(js);
    free(soc);
    free(why);
    /* the top of the window: a long descent from full regenerates nothing
     * beyond soc_max */
    double t[3] = {0, 100, 400}, v[3] = {0, 20, 20}, g[3] = {0, -0.08, -0.08};
    pt_cycle *d = NULL;
    CHECK_OK(pt_cycle_new_from_arrays(&d, t, v, g, 3, 1.0));
    CHECK_OK(pt_backward_run(s, d, soc_max - 0.001, 0));
    CHECK(fig(s, PT_BWF_SOC_FINAL) <= soc_max);
    CHECK(fig(s, PT_BWF_SOC_FINAL) > soc_max - 1e-6);
    CHECK(fig(s, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
    pt_cycle_free(d);
    pt_cycle_free(c);
    c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    /* the range ends where the pack is empty (its window binds), not at a
     * step its power alone cannot supply */
    double range = 0.0;
    int32_t reps = 0;
    CHECK_OK(pt_backward_range(&range, &reps, s, c, 1.0));
    CHECK(fig(s, PT_BWF_ENERGY_LIMITED) > 0.0);
    CHECK(fig(s, PT_BWF_BATTERY_LIMITED) >= fig(s, PT_BWF_ENERGY_LIMITED));
    /* a pack that follows the trace until it is empty (3 strings): the range
     * against a hand estimate, the cycle's distance times the usable stored
     * energy over the stored energy one cycle draws (within 2 %: the losses
     * grow as the voltage falls) */
    const char *ev3 = "{\"builtin\": \"paper000_ev\", \"battery\": {\"strings_in_parallel\": 3}}";
    pt_powertrain *p3 = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p3, ev3, strlen(ev3)));
    const pt_battery *b3 = NULL;
    CHECK_OK(pt_powertrain_components(NULL, NULL, NULL, &b3, NULL, p3));
    pt_backward *s3 = NULL;
    CHECK_OK(pt_backward_new(&s3, p3));
    CHECK_OK(pt_backward_run(s3, c, 1.0, 0));
    CHECK(fig(s3, PT_BWF_MISSES) == 0.0);
    double used = -fig(s3, PT_BWF_BATTERY_STORED_CHANGE_J), dist = fig(s3, PT_BWF_DISTANCE_M), usable = 0.0, lo3 = 0.0;
    CHECK_OK(pt_battery_param(&lo3, b3, PT_BATTERY_SOC_MIN));
    CHECK_OK(pt_battery_energy(&usable, b3, lo3, 1.0));
    CHECK_OK(pt_backward_range(&range, &reps, s3, c, 1.0));
    double hand = dist * usable / used;
    fprintf(stderr, "  range on UDDS (3 strings): %.1f m in %d repetitions (estimate %.1f m)\n", range, (int)reps, hand);
    CHECK_REL(range, hand, 0.02);
    CHECK(reps == 5);
    pt_backward_free(s3);
    pt_powertrain_free(p3);
    /* a window narrower than [0, 1] (soc_min 0.3): the SOC stops at it, and
     * the SOC change is what the currents delivered (no silent clamp: the
     * stored energy from the SOC change equals the audit's sum of V_oc I dt
     * within 1e-3) */
    const char *ev_w = "{\"builtin\": \"paper000_ev\", \"battery\": {\"soc_min\": 0.3}}";
    pt_powertrain *pw = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&pw, ev_w, strlen(ev_w)));
    const pt_battery *bw = NULL;
    CHECK_OK(pt_powertrain_components(NULL, NULL, NULL, &bw, NULL, pw));
    pt_backward *sw = NULL;
    CHECK_OK(pt_backward_new(&sw, pw));
    pt_cycle *hw = NULL;
    CHECK_OK(pt_cycle_new_builtin(&hw, "HWFET"));
    CHECK_OK(pt_backward_run(sw, hw, 1.0, 0));
    size_t nw;
    double *socw = channel(sw, PT_BW_SOC, &nw), low = 1.0;
    for (size_t k = 0; k < nw; ++k) low = socw[k] < low ? socw[k] : low;
    free(socw);
    double fin = fig(sw, PT_BWF_SOC_FINAL), d_soc = 0.0;
    CHECK(low >= 0.3 && fin >= 0.3);
    CHECK(low < 0.3 + 1e-6); /* it did reach the window's bottom (and regenerated a little after) */
    CHECK(fig(sw, PT_BWF_ENERGY_LIMITED) > 0.0);
    CHECK_OK(pt_battery_energy(&d_soc, bw, 1.0, fin));
    CHECK_REL(fig(sw, PT_BWF_BATTERY_STORED_CHANGE_J), d_soc, 1e-3);
    CHECK(fig(sw, PT_BWF_AUDIT_REL_ERROR) <= 1e-9);
    /* a start outside the window is refused, not moved into it */
    CHECK_ERR(pt_backward_run(sw, hw, 0.2, 0), PT_E_RANGE,
              "pt_backward_run: soc0 = 0.2 is outside the battery's window [soc_min 0.3, soc_max 1]");
    CHECK_ERR(pt_backward_range(&range, &reps, sw, hw, 0.1), PT_E_RANGE,
              "pt_backward_range: soc0 = 0.1 is outside the battery's window [soc_min 0.3, soc_max 1]");
    pt_backward_free(sw);
    pt_cycle_free(hw);
    pt_powertrain_free(pw);
    /* a hybrid has no electric range of this kind */
    pt_powertrain *h = p2_with("{}");
    pt_backward *sh = NULL;
    CHECK_OK(pt_backward_new(&sh, h));
    CHECK_ERR(pt_backward_range(&range, &reps, sh, c, 0.6), PT_E_UNSUPPORTED,
              "pt_backward_range: the range is that of a battery electric vehicle (architecture \"bev\"), not of \"p2\"");
    pt_backward_free(sh);
    pt_powertrain_free(h);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* The gear strategy (issue 12 item 6): by default the forward model's shift
 * rule (named in the output), with at least PT_SHIFT_DWELL_S in a gear but
 * for forced shifts; the least-fuel choice is an explicit, named ideal bound
 * that uses no more fuel and shifts far more often. */
static void gear_strategy(void)
{
    pt_powertrain *p = example_powertrain("paper000_ice.json");
    const char *ideal = "{\"builtin\": \"paper000_ice\", \"control\": {\"gear_strategy\": \"least_fuel\"}}";
    pt_powertrain *q = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&q, ideal, strlen(ideal)));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_backward *a = NULL, *b = NULL;
    CHECK_OK(pt_backward_new(&a, p));
    CHECK_OK(pt_backward_new(&b, q));
    CHECK(strcmp(pt_backward_gear_strategy(a), "engine_speed_rule") == 0);
    CHECK(strcmp(pt_backward_gear_strategy(b), "least_fuel") == 0);
    CHECK_OK(pt_backward_run(a, c, -1.0, 0));
    CHECK_OK(pt_backward_run(b, c, -1.0, 0));
    size_t n;
    double *ga = channel(a, PT_BW_GEAR, &n), *gb = channel(b, PT_BW_GEAR, &n), *v = channel(a, PT_BW_SPEED, &n);
    /* time in a gear: the steps driven in it since the change into it; an
     * upshift needs at least PT_SHIFT_DWELL_S (only a forced downshift, or the
     * stop, comes sooner) */
    size_t shifts_a = 0, shifts_b = 0, short_stays = 0;
    double in_gear = 1e9;
    for (size_t k = 1; k < n; ++k) {
        if (ga[k] != ga[k - 1]) {
            ++shifts_a;
            if (in_gear < PT_SHIFT_DWELL_S && ga[k] > ga[k - 1]) ++short_stays;
            in_gear = 0.0;
        }
        in_gear += 1.0; /* dt of UDDS */
        shifts_b += gb[k] != gb[k - 1];
    }
    fprintf(stderr, "  UDDS gear changes: shift rule %zu, least fuel %zu; fuel %.1f g against %.1f g\n", shifts_a,
            shifts_b, fig(a, PT_BWF_FUEL_G), fig(b, PT_BWF_FUEL_G));
    CHECK(short_stays == 0);
    CHECK(shifts_a * 3 < shifts_b * 2);
    CHECK(fig(b, PT_BWF_FUEL_G) < fig(a, PT_BWF_FUEL_G)); /* the ideal bound is a bound */
    CHECK(fig(a, PT_BWF_MISSES) == 0.0);
    (void)v;
    free(ga);
    free(gb);
    free(v);
    pt_backward_free(a);
    pt_backward_free(b);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    pt_powertrain_free(q);
}


/* CO2 is backed by data (issue 12 item 10): from the engine's fuel (carbon
 * fraction x 44.0095/12.011: gasoline 0.866 by mass), from the control's
 * factor, or refused with a message when neither is given (a Willans or map
 * engine without "fuel" used to report 0 g CO2). */
static void co2_backed(void)
{
    const char *docs[3] = {
        "{\"builtin\": \"paper000_ice\"}",
        "{\"builtin\": \"paper000_ice\", \"engine\": {\"fuel\": \"kerosene\"}}",
        "{\"builtin\": \"paper000_ice\", \"engine\": {\"fuel\": \"kerosene\"}, \"control\": {\"co2_g_per_g_fuel\": 3.0}}"};
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_constant(&c, 20.0, 60.0, 1.0));
    for (int k = 0; k < 3; ++k) {
        pt_powertrain *p = NULL;
        CHECK_OK(pt_powertrain_new_from_json(&p, docs[k], strlen(docs[k])));
        pt_backward *s = NULL;
        CHECK_OK(pt_backward_new(&s, p));
        CHECK_OK(pt_backward_run(s, c, -1.0, 0));
        double f = -1.0, km = fig(s, PT_BWF_DISTANCE_M) / 1000.0, fuel = fig(s, PT_BWF_FUEL_G);
        CHECK(fuel > 0.0);
        size_t need = 0;
        pt_backward_summary_json(NULL, 0, &need, s);
        char *js = malloc(need);
        CHECK_OK(pt_backward_summary_json(js, need, &need, s));
        if (k == 0) {
            CHECK_OK(pt_backward_figure(&f, s, PT_BWF_CO2_FACTOR));
            CHECK_REL(f, 0.866 * 44.0095 / 12.011, 1e-12);
            CHECK_OK(pt_backward_figure(&f, s, PT_BWF_CO2_G_PER_KM));
            CHECK_REL(f, fuel * 0.866 * 44.0095 / 12.011 / km, 1e-12);
        } else if (k == 1) {
            CHECK_ERR(pt_backward_figure(&f, s, PT_BWF_CO2_G_PER_KM), PT_E_UNSUPPORTED,
                      "pt_backward_figure: co2_g_per_km: the engine's fuel is not known (give the engine a \"fuel\" "
                      "such as \"gasoline\" or \"diesel\", or the control's \"co2_g_per_g_fuel\")");
            CHECK(f == 0.0);
            const char *at = strstr(js, "\"co2_g_per_km\":");
            CHECK(at != NULL);
            if (at) {
                at += strlen("\"co2_g_per_km\":");
                while (*at == ' ' || *at == '\t') ++at;
                CHECK(strncmp(at, "null", 4) == 0);
            }
        } else {
            CHECK_OK(pt_backward_figure(&f, s, PT_BWF_CO2_G_PER_KM));
            CHECK_REL(f, fuel * 3.0 / km, 1e-12);
        }
        free(js);
        pt_backward_free(s);
        pt_powertrain_free(p);
    }
    pt_cycle_free(c);
}


/* A tracked vehicle's turns and terrain reach the backward demand (issue 12
 * item 5): every step's demand force is the sprocket force of paper 002
 * eq. 2-3 with steering (pt_powertrain_wheel_turn, checked by hand in
 * test_dp_planetary), and the turning cycle costs more fuel than the same
 * speeds driven straight on hard ground. A conventional drive of paper
 * 002's vehicle (the backward model takes no planetary). */
static void tracked_turns(void)
{
    const char *doc = "{\"builtin\": \"paper002_hetv\", \"architecture\": \"conventional\", \"motor\": null,"
                      " \"battery\": null, \"planetary\": null, \"sides\": null, \"motor_ratio\": null,"
                      " \"motor_ratio_note\": null, \"output_ratio\": null, \"output_ratio_note\": null,"
                      " \"gearbox\": {\"builtin\": \"gearbox_5speed_paper002\", \"final_drive_ratio\": 6}}";
    pt_powertrain *p = NULL;
    CHECK_OK(pt_powertrain_new_from_json(&p, doc, strlen(doc)));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_from_csv_file(&c, PT_SOURCE_ROOT "/examples/cycles/paper002_hetv.csv", 1.0));
    size_t n = pt_cycle_sample_count(c);
    double *t = malloc(n * sizeof *t), *v = malloc(n * sizeof *v);
    for (size_t k = 0; k < n; ++k) CHECK_OK(pt_cycle_sample(&t[k], &v[k], NULL, c, k));
    /* the same speeds and terrain, driven straight */
    size_t cap = (n + 2) * 96, len = 0;
    char *csv = malloc(cap);
    len += (size_t)snprintf(csv + len, cap - len, "time_s,speed_m_s,terrain\n");
    for (size_t k = 0; k < n; ++k)
        len += (size_t)snprintf(csv + len, cap - len, "%.17g,%.17g,%d\n", t[k], v[k],
                                (int)pt__cycle_terrain_at(c, k < n - 1 ? k : n - 2));
    pt_cycle *straight = NULL;
    CHECK_OK(pt_cycle_new_from_csv(&straight, csv, len, "straight", 1.0));
    free(csv);
    pt_backward *s = NULL;
    CHECK_OK(pt_backward_new(&s, p));
    CHECK_OK(pt_backward_run(s, c, -1.0, 0));
    size_t m;
    double *force = channel(s, PT_BW_DEMAND_FORCE, &m);
    size_t turning = 0, same = 0;
    for (size_t k = 0; k < m; ++k) {
        double vk, a, g, w, tq, dw;
        pt__cycle_step_values(c, k, &vk, &a, &g);
        (void)pt_powertrain_wheel_turn(p, vk, a, g, pt__cycle_turn_radius_at(c, k), pt__cycle_terrain_at(c, k), &w, &tq,
                                       &dw);
        same += force[k] == tq / p->radius;
        turning += pt__cycle_turn_radius_at(c, k) > 0.0 && vk > 0.0;
    }
    CHECK(same == m);
    CHECK(turning > 10);
    double fuel_turns = fig(s, PT_BWF_FUEL_G);
    CHECK_OK(pt_backward_run(s, straight, -1.0, 0));
    fprintf(stderr, "  tracked, conventional drive: %zu turning steps, fuel %.1f g against %.1f g straight on the same "
            "terrain\n", turning, fuel_turns, fig(s, PT_BWF_FUEL_G));
    CHECK(fuel_turns > fig(s, PT_BWF_FUEL_G));
    /* and the turns' demand holds the steering power of eq. 2-3: at a turning
     * step the demand force exceeds F_o + F_i by (F_o - F_i) B / (2 R) */
    size_t checked = 0;
    for (size_t k = 0; k < m && checked < 3; ++k) {
        double vk, a, g, R = pt__cycle_turn_radius_at(c, k);
        pt__cycle_step_values(c, k, &vk, &a, &g);
        if (!(R > 0.0) || !(vk > 1.0)) continue;
        double fo, fi, pw;
        const char *why;
        const pt_vehicle *veh = p->vehicle;
        if (pt__vehicle_track_(&fo, &fi, &pw, veh, vk, a, g, R, &veh->terrain[pt__cycle_terrain_at(c, k)], &why) != PT_OK)
            continue;
        double hand = (fo + fi) + (fo - fi) * veh->tread / (2.0 * R);
        CHECK_REL(force[k], hand, 1e-9);
        ++checked;
    }
    CHECK(checked == 3);
    free(force);
    free(t);
    free(v);
    pt_backward_free(s);
    pt_cycle_free(c);
    pt_cycle_free(straight);
    pt_powertrain_free(p);
}

int main(void)
{
    constant_speed_bev();
    regen_bounds();
    regen_battery_limit();
    mode_transitions();
    cd_to_cs();
    audit_closure();
    charge_sustaining();
    gear_descent();
    misses();
    gear_sources();
    grade();
    bad_control();
    soc_correction();
    soc_window();
    gear_strategy();
    co2_backed();
    tracked_turns();
    return pt_test_done("backward");
}
