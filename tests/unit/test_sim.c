/* Forward simulation: the state machine (every illegal call refused with
 * PT_E_STATE and no change), bit-identical continuation after a snapshot,
 * the coast-down against its closed form, full-load acceleration against
 * the full-load force, the engine stall below 500 rpm, the torque lags
 * against 1 - exp(-t/tau), the fuel tank running dry, trace following on
 * the eight built-in cycles, and the fuel against a quasi-static estimate
 * from the same operating points.
 * Usage: test_sim DATA_DIR (tests/data). */
#include <stdlib.h>

#include "analysis/sim.h"
#include "components/clutch.h"
#include "components/coupler.h"
#include "components/cycle.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"
#include "components/vehicle.h"
#include "powertrain/model.h"
#include "pt_test.h"

static const char *data_dir = "tests/data";
static const char *const cycles[8] = {"UDDS", "FTP75", "HWFET", "US06", "NEDC", "WLTC_3b", "JC08", "CLTC_P"};

static char *slurp(const char *name)
{
    char path[512];
    snprintf(path, sizeof path, "%s/powertrains/%s", data_dir, name);
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    char *b = malloc(1 << 20);
    size_t n = fread(b, 1, (1 << 20) - 1, f);
    fclose(f);
    b[n] = 0;
    return b;
}

/* A powertrain file with one substring replaced (to patch a component). */
static pt_powertrain *load(const char *name, const char *from, const char *to)
{
    char *b = slurp(name);
    CHECK(b != NULL);
    if (!b) return NULL;
    if (from) {
        char *at = strstr(b, from);
        CHECK(at != NULL);
        if (!at) {
            free(b);
            return NULL;
        }
        char *o = malloc(strlen(b) + strlen(to) + 1);
        size_t k = (size_t)(at - b);
        memcpy(o, b, k);
        strcpy(o + k, to);
        strcat(o, at + strlen(from));
        free(b);
        b = o;
    }
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, b, strlen(b));
    if (s != PT_OK) fprintf(stderr, "load %s: %s\n", name, pt_last_error());
    CHECK(s == PT_OK);
    free(b);
    return p;
}

static pt_powertrain *from_text(const char *json)
{
    pt_powertrain *p = NULL;
    pt_status s = pt_powertrain_new_from_json(&p, json, strlen(json));
    if (s != PT_OK) fprintf(stderr, "from_text: %s\n", pt_last_error());
    CHECK(s == PT_OK);
    return p;
}

static pt_sim *ready(const pt_powertrain *p)
{
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    CHECK_OK(pt_sim_setup(s));
    return s;
}

/* The BEV of bev_simple.json with 10 strings of its 40-module pack: its own
 * 1.9 kWh pack (40 x 7.2 V x 6.5 A h) runs empty within a few kilometres,
 * so the longer cycles cannot be driven with it. */
#define BEV_BIG_PACK NULL, NULL /* bev_simple.json has a 19 kWh pack (10 strings) */

/* ---- state machine -------------------------------------------------------------- */

/* Every public call in every phase: allowed ones succeed, the others return
 * PT_E_STATE and leave the whole state byte for byte as it was. */
static void test_state_machine(void)
{
    pt_powertrain *p = load("p2_simple.json", NULL, NULL);
    if (!p) return;
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    enum { SETUP, SETP, INIT, SETIN, STEP, SNAP, RESTORE, TERM, RUN, GETOUT, GETIN, NCALL };
    static const char *const names[NCALL] = {"setup", "set_param", "initialise", "set_input", "step", "snapshot",
                                             "restore", "terminate", "run_cycle", "get_output", "get_input"};
    /* allowed[phase][call] per docs/testbench.md */
    static const int allowed[5][NCALL] = {
        /* CREATED     */ {1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0},
        /* SETUP       */ {0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0},
        /* INITIALISED */ {0, 0, 0, 1, 1, 1, 1, 1, 1, 1, 1},
        /* STEPPING    */ {0, 0, 0, 1, 1, 1, 1, 1, 0, 1, 1},
        /* TERMINATED  */ {0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 1},
    };
    pt_cycle *cy = NULL;
    CHECK_OK(pt_cycle_new_constant(&cy, 5.0, 3.0, 1.0));
    char snap[4096];
    size_t need = 0;
    for (int phase = 0; phase < 5; ++phase) {
        for (int call = 0; call < NCALL; ++call) {
            /* bring the simulation to `phase` */
            CHECK_OK(pt_sim_reset(s));
            if (phase >= PT_SIM_SETUP) CHECK_OK(pt_sim_setup(s));
            if (phase >= PT_SIM_INITIALISED) CHECK_OK(pt_sim_initialise(s));
            if (phase >= PT_SIM_STEPPING) CHECK_OK(pt_sim_step(s));
            if (phase >= PT_SIM_TERMINATED) CHECK_OK(pt_sim_terminate(s));
            int32_t ph = -1;
            CHECK_OK(pt_sim_phase_of(&ph, s));
            CHECK(ph == phase);
            /* a snapshot to restore (taken in a phase that allows it, from a twin) */
            pt_sim *twin = ready(p);
            CHECK_OK(pt_sim_initialise(twin));
            CHECK_OK(pt_sim_snapshot(snap, sizeof snap, &need, twin));
            pt_sim_free(twin);
            pt_sim_state before = s->s;
            double x = 0.0, sum[PT_SIM_SUM_COUNT];
            pt_status st = PT_OK;
            switch (call) {
            case SETUP: st = pt_sim_setup(s); break;
            case SETP: st = pt_sim_set_param(s, PT_SIM_P_DT, 0.02); break;
            case INIT: st = pt_sim_initialise(s); break;
            case SETIN: st = pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.5); break;
            case STEP: st = pt_sim_step(s); break;
            case SNAP: st = pt_sim_snapshot(snap, sizeof snap, &need, s); break;
            case RESTORE: st = pt_sim_restore(s, snap, need); break;
            case TERM: st = pt_sim_terminate(s); break;
            case RUN: st = pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, cy, 1); break;
            case GETOUT: st = pt_sim_get_output(&x, s, PT_SIM_OUT_SPEED); break;
            case GETIN: st = pt_sim_get_input(&x, s, PT_SIM_IN_GRADE); break;
            }
            if (allowed[phase][call]) {
                if (st != PT_OK) fprintf(stderr, "phase %d %s: %s\n", phase, names[call], pt_last_error());
                CHECK(st == PT_OK);
            } else {
                if (st != PT_E_STATE) fprintf(stderr, "phase %d %s: expected PT_E_STATE, got %s\n", phase, names[call],
                                              pt_status_name(st));
                CHECK(st == PT_E_STATE);
                CHECK(memcmp(&before, &s->s, sizeof before) == 0);
            }
        }
    }
    /* the message names the state and the allowed ones */
    CHECK_OK(pt_sim_reset(s));
    CHECK_ERR(pt_sim_step(s), PT_E_STATE, "pt_sim_step: not allowed in state CREATED (allowed in INITIALISED, STEPPING)");
    CHECK_ERR(pt_sim_set_param(s, PT_SIM_P_DT, 0.1), PT_E_STATE,
              "pt_sim_set_param: not allowed in state CREATED (allowed in SETUP)");
    /* reset restores the defaults */
    CHECK_OK(pt_sim_setup(s));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_DT, 0.05));
    CHECK_OK(pt_sim_reset(s));
    double dt;
    CHECK_OK(pt_sim_get_param(&dt, s, PT_SIM_P_DT));
    CHECK(dt == 0.01);
    /* refused values change nothing */
    CHECK_OK(pt_sim_setup(s));
    pt_sim_state before = s->s;
    CHECK_ERR(pt_sim_set_param(s, PT_SIM_P_DT, 0.0), PT_E_RANGE,
              "simulation: parameter dt_s: expected a number in (0, 1], got 0");
    CHECK_ERR(pt_sim_set_param(s, PT_SIM_P_INITIAL_SOC, NAN), PT_E_RANGE,
              "simulation: parameter initial_soc: expected a number in [0, 1], got nan");
    CHECK_ERR(pt_sim_set_param(s, (pt_sim_param)99, 1.0), PT_E_NOT_FOUND,
              "pt_sim_set_param: no parameter id 99 (0..11)");
    CHECK(memcmp(&before, &s->s, sizeof before) == 0);
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_SOC_LOW, 0.5));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_SOC_HIGH, 0.4));
    CHECK_ERR(pt_sim_initialise(s), PT_E_RANGE, "simulation: parameter soc_high (0.4) must be above soc_low (0.5)");
    int32_t ph;
    CHECK_OK(pt_sim_phase_of(&ph, s));
    CHECK(ph == PT_SIM_SETUP);
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_SOC_HIGH, 0.55));
    CHECK_OK(pt_sim_initialise(s));
    before = s->s;
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.5), PT_E_RANGE,
              "simulation: input accel_pedal: expected a number in [0, 1], got 1.5");
    CHECK_ERR(pt_sim_set_input(s, PT_SIM_IN_GRADE, INFINITY), PT_E_RANGE,
              "simulation: input grade: expected a number in [-1, 1], got inf");
    CHECK(memcmp(&before, &s->s, sizeof before) == 0);
    /* names and ids */
    int32_t id = -1;
    CHECK_OK(pt_sim_output_id(&id, "battery_current_a"));
    CHECK(id == PT_SIM_OUT_BATTERY_CURRENT);
    CHECK_OK(pt_sim_input_id(&id, "brake_pedal"));
    CHECK(id == PT_SIM_IN_BRAKE_PEDAL);
    CHECK_OK(pt_sim_param_id(&id, "fuel_tank_g"));
    CHECK(id == PT_SIM_P_FUEL_TANK_G);
    for (int k = 0; k < PT_SIM_OUT_COUNT; ++k) {
        CHECK_OK(pt_sim_output_id(&id, pt_sim_output_name(k)));
        CHECK(id == k);
    }
    CHECK(pt_sim_output_name(PT_SIM_OUT_COUNT) == NULL && pt_sim_input_name(-1) == NULL);
    CHECK_ERR(pt_sim_input_id(&id, "throttle"), PT_E_NOT_FOUND,
              "simulation: no input named \"throttle\"; the inputs are \"accel_pedal\", \"brake_pedal\", \"grade\", "
              "\"target_speed_m_s\", \"target_accel_m_s2\", \"clutch\", "
              "\"gear_command\", \"wheel_speed_rad_s\", \"mode_request\"");
    pt_sim_free(s);
    pt_cycle_free(cy);
    pt_powertrain_free(p);
}

/* ---- snapshots ------------------------------------------------------------------ */

static void drive(pt_sim *s, const pt_cycle *c, double t_end, double *trace, size_t cap, size_t *n)
{
    *n = 0;
    double t;
    CHECK_OK(pt_sim_get_output(&t, s, PT_SIM_OUT_TIME));
    while (t < t_end - 1e-9) {
        double v;
        pt_cycle_speed_at(&v, c, t + 0.01);
        pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, v);
        CHECK_OK(pt_sim_step(s));
        double out[PT_SIM_OUT_COUNT];
        CHECK_OK(pt_sim_get_outputs(out, PT_SIM_OUT_COUNT, s));
        if (*n + PT_SIM_OUT_COUNT <= cap) {
            memcpy(trace + *n, out, sizeof out);
            *n += PT_SIM_OUT_COUNT;
        }
        t = out[PT_SIM_OUT_TIME];
    }
}

static void test_snapshot(void)
{
    pt_powertrain *p = load("p2_simple.json", NULL, NULL);
    pt_powertrain *q = load("bev_simple.json", NULL, NULL);
    if (!p || !q) return;
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_sim *s = ready(p);
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SOC, 0.32)); /* the HCU switches modes often near soc_low */
    CHECK_OK(pt_sim_initialise(s));
    size_t cap = 200 * 100 * PT_SIM_OUT_COUNT, n1, n2;
    double *a = malloc(cap * sizeof *a), *b = malloc(cap * sizeof *b);
    size_t need = 0;
    CHECK(pt_sim_snapshot(NULL, 0, &need, s) == PT_E_BUFFER_TOO_SMALL);
    CHECK(need == 40 + sizeof(pt_sim_state));
    char *snap = malloc(need);
    drive(s, c, 150.0, a, cap, &n1);
    CHECK_OK(pt_sim_snapshot(snap, need, &need, s));
    drive(s, c, 350.0, a, cap, &n1);
    CHECK_OK(pt_sim_restore(s, snap, need));
    drive(s, c, 350.0, b, cap, &n2);
    CHECK(n1 == n2 && n1 == 200 * 100 * PT_SIM_OUT_COUNT);
    CHECK(memcmp(a, b, n1 * sizeof *a) == 0); /* bit-identical continuation */
    /* the run did something: the engine started and the mode changed */
    int starts = 0;
    for (size_t k = PT_SIM_OUT_COUNT; k < n1; k += PT_SIM_OUT_COUNT)
        starts += a[k + PT_SIM_OUT_ENGINE_ON] > a[k - PT_SIM_OUT_COUNT + PT_SIM_OUT_ENGINE_ON];
    CHECK(starts >= 1);
    /* refusals */
    pt_sim *o = ready(q);
    CHECK_OK(pt_sim_initialise(o));
    pt_sim_state before = o->s;
    CHECK_ERR(pt_sim_restore(o, snap, need), PT_E_INVALID_ARG,
              "pt_sim_restore: the snapshot is of another powertrain (vehicle)");
    char msg[128];
    snprintf(msg, sizeof msg, "pt_sim_restore: snapshot of %zu bytes, expected %zu", need - 1, need);
    CHECK_ERR(pt_sim_restore(s, snap, need - 1), PT_E_INVALID_ARG, msg);
    snap[4] = 1;
    snprintf(msg, sizeof msg, "pt_sim_restore: the snapshot is of another version (1), this library reads version %u",
             PT_SIM_SNAPSHOT_VERSION);
    CHECK_ERR(pt_sim_restore(s, snap, need), PT_E_INVALID_ARG, msg);
    snap[4] = (char)PT_SIM_SNAPSHOT_VERSION;
    double nan = NAN;
    memcpy(snap + 40 + offsetof(pt_sim_state, v), &nan, sizeof nan);
    CHECK_ERR(pt_sim_restore(s, snap, need), PT_E_RANGE, "pt_sim_restore: the snapshot is corrupted (checksum mismatch)");
    CHECK(memcmp(&before, &o->s, sizeof before) == 0);
    /* a rejected step leaves the state unchanged */
    pt_sim_free(o);
    free(snap);
    free(a);
    free(b);
    pt_sim_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    pt_powertrain_free(q);
}

/* ---- physics ---------------------------------------------------------------------- */

/* Coast-down, pedals released, no inertias but the mass (rotating-mass
 * factor 1): m dv/dt = -(A + C v^2), A = f m g, C = rho Cd A_f / 2, whose
 * solution is v(t) = sqrt(A/C) tan(atan(v0 sqrt(C/A)) - sqrt(A C) t / m)
 * until it stops at t_stop = m atan(v0 sqrt(C/A)) / sqrt(A C). Heun's method
 * at 10 ms is second order: the speed agrees to 1e-5 m/s. */
static void test_coast_down(void)
{
    pt_powertrain *p = from_text(
        "{\"type\": \"powertrain\", \"architecture\": \"bev\","
        " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.0,"
        "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"air_density_kg_m3\": 1.2,"
        "  \"rolling_resistance_coefficient\": 0.015},"
        " \"motor\": {\"rated_power_w\": 50000, \"peak_power_w\": 100000, \"base_speed_rad_s\": 300,"
        "  \"max_speed_rad_s\": 1200, \"efficiency\": 0.9},"
        " \"battery\": {\"builtin\": \"battery_nimh6_insight\", \"modules_in_series\": 40},"
        " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 8.0, \"efficiency\": 0.95}}");
    if (!p) return;
    pt_sim *s = ready(p);
    double v0 = 30.0, m = 1500.0, A = 0.015 * m * p->vehicle->g, C = 0.5 * 1.2 * 0.3 * 2.2;
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, v0));
    CHECK_OK(pt_sim_initialise(s));
    double k = sqrt(C / A), tstop = m * atan(v0 * k) / sqrt(A * C), worst = 0.0;
    for (int n = 1; n * 0.01 < tstop - 1.0; ++n) {
        CHECK_OK(pt_sim_step(s));
        double v, t;
        pt_sim_get_output(&v, s, PT_SIM_OUT_SPEED);
        pt_sim_get_output(&t, s, PT_SIM_OUT_TIME);
        double exact = tan(atan(v0 * k) - sqrt(A * C) * t / m) / k;
        if (fabs(v - exact) > worst) worst = fabs(v - exact);
    }
    printf("coast-down: %.0f s to stop from %.0f m/s, worst speed error %.3g m/s\n", tstop, v0, worst);
    CHECK(worst < 1e-5);
    /* then it stops and stays stopped (no rolling back) */
    for (int n = 0; n < 300; ++n) CHECK_OK(pt_sim_step(s));
    double v;
    pt_sim_get_output(&v, s, PT_SIM_OUT_SPEED);
    CHECK(v == 0.0);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Full pedal: the acceleration of one step is (F_max - F_road)/m_eff with
 * F_max of pt_powertrain_max_tractive_force (the same component limits)
 * and m_eff = m_eq + J_in i^2 eta / r^2 (paper 001 eq. 1-2 reflected to
 * the wheel). Relative tolerance 2e-3: the force is held over the step
 * while the road load and the motor's envelope move with the speed. */
static void test_full_load(void)
{
    /* BEV: motor only, no inertias but the mass */
    pt_powertrain *p = load("bev_simple.json", BEV_BIG_PACK);
    pt_powertrain *h = load("p2_simple.json", NULL, NULL);
    if (!p || !h) return;
    double speeds[3] = {5.0, 15.0, 30.0};
    for (int k = 0; k < 3; ++k) {
        pt_sim *s = ready(p);
        CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, speeds[k]));
        CHECK_OK(pt_sim_initialise(s));
        CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
        CHECK_OK(pt_sim_step(s));
        double a, f;
        int32_t lim;
        pt_sim_get_output(&a, s, PT_SIM_OUT_ACCEL);
        CHECK_OK(pt_powertrain_max_tractive_force(&f, &lim, p, PT_DRIVE_ELECTRIC, 1, speeds[k]));
        double road = pt__vehicle_force_(p->vehicle, speeds[k], 0.0, 0.0);
        double expect = (f - road) / p->vehicle->m_eq;
        printf("full load BEV at %g m/s: a = %.5f m/s^2, (F_max - F_road)/m = %.5f\n", speeds[k], a, expect);
        CHECK_REL(a, expect, 2e-3);
        pt_sim_free(s);
    }
    /* P2 in HEV: engine and motor at full load, engine clutch locked */
    pt_sim *s = ready(h);
    double v0 = 15.0;
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, v0));
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
    int g = s->s.gear;
    CHECK_OK(pt_sim_step(s));
    double a, f, on, cl;
    int32_t lim;
    pt_sim_get_output(&a, s, PT_SIM_OUT_ACCEL);
    pt_sim_get_output(&on, s, PT_SIM_OUT_ENGINE_ON);
    pt_sim_get_output(&cl, s, PT_SIM_OUT_CLUTCH_STATE);
    CHECK(on == 1.0 && cl == PT_CLUTCH_LOCKED);
    CHECK_OK(pt_powertrain_max_tractive_force(&f, &lim, h, PT_DRIVE_HYBRID, g + 1, v0));
    double i = h->gearbox->total[g], r = h->radius;
    double j_in = h->gearbox->inertia[g] + h->motor->spec.inertia_kg_m2 + h->engine->inertia_kg_m2;
    double m_eff = h->vehicle->m_eq + j_in * i * i * h->gearbox->eta_fwd[g] / (r * r);
    double expect = (f - pt__vehicle_force_(h->vehicle, v0, 0.0, 0.0)) / m_eff;
    printf("full load P2 (HEV, gear %d) at %g m/s: a = %.5f m/s^2, (F_max - F_road)/m_eff = %.5f\n", g + 1, v0, a,
           expect);
    CHECK_REL(a, expect, 2e-3);
    pt_sim_free(s);
    pt_powertrain_free(p);
    pt_powertrain_free(h);
}

/* Paper 001: the engine stops below 500 rpm. An idling engine with the
 * bench's clutch closed on a braked car is pulled down and stalls; with
 * the clutch open it idles on; the automatic clutch never stalls it. */
static void test_stall(void)
{
    pt_powertrain *p = load("conventional_simple.json", NULL, NULL);
    if (!p) return;
    pt_sim *s = ready(p);
    CHECK_OK(pt_sim_initialise(s));
    double on, w, st;
    pt_sim_get_output(&on, s, PT_SIM_OUT_ENGINE_ON);
    CHECK(on == 1.0); /* idling (no stop-start) */
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_BRAKE_PEDAL, 1.0));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_CLUTCH, 0.0)); /* open */
    for (int n = 0; n < 200; ++n) CHECK_OK(pt_sim_step(s));
    pt_sim_get_output(&w, s, PT_SIM_OUT_ENGINE_SPEED);
    CHECK_REL(w, p->engine->idle_w, 0.01);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_CLUTCH, 1.0)); /* closed on the braked car */
    double last_w = w;
    int steps = 0;
    for (; steps < 500; ++steps) {
        pt_sim_get_output(&w, s, PT_SIM_OUT_ENGINE_SPEED);
        CHECK_OK(pt_sim_step(s));
        pt_sim_get_output(&on, s, PT_SIM_OUT_ENGINE_ON);
        if (on == 0.0) break;
        last_w = w;
    }
    pt_sim_get_output(&st, s, PT_SIM_OUT_STALLED);
    double v;
    pt_sim_get_output(&v, s, PT_SIM_OUT_SPEED);
    printf("stall: after %d steps, last engine speed %.1f rpm\n", steps + 1, last_w * 30.0 / 3.14159265358979323846);
    CHECK(on == 0.0 && st == 1.0 && v == 0.0);
    CHECK(last_w >= p->engine->stall_w && steps < 100);
    /* with the automatic clutch the UDDS never stalls it, and the locked
     * engine does not run below its 1000 rpm minimum running speed but for
     * the clutch's 5 % hysteresis and one step of braking (< 4 % in first
     * gear at 8 m/s^2): at least 0.9 x 1000 rpm */
    pt_sim_free(s);
    s = ready(p);
    CHECK_OK(pt_sim_initialise(s));
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    size_t rows = 0;
    CHECK(pt_sim_run_cycle(NULL, 0, (double *)&rows, 0, &rows, s, c, 1) == PT_E_BUFFER_TOO_SMALL);
    double *ser = malloc(rows * PT_SIM_OUT_COUNT * sizeof *ser);
    CHECK_OK(pt_sim_run_cycle(NULL, 0, ser, rows * PT_SIM_OUT_COUNT, &rows, s, c, 1));
    double wmin = 1e9;
    for (size_t k = 0; k < rows; ++k) {
        const double *o = ser + k * PT_SIM_OUT_COUNT;
        CHECK(o[PT_SIM_OUT_STALLED] == 0.0);
        if (o[PT_SIM_OUT_CLUTCH_STATE] == PT_CLUTCH_LOCKED && o[PT_SIM_OUT_ENGINE_SPEED] < wmin)
            wmin = o[PT_SIM_OUT_ENGINE_SPEED];
    }
    printf("UDDS conventional: lowest engine speed with the clutch locked %.0f rpm\n", wmin * 30.0 / 3.14159265358979323846);
    CHECK(wmin >= 0.9 * p->engine->min_run_w);
    free(ser);
    pt_cycle_free(c);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* First-order lags: the motor torque after a pedal step is
 * T_cmd (1 - exp(-t/tau)) (constant-torque region, so T_cmd is constant),
 * to 1e-9 relative; one engine step is T_cmd + (T0 - T_cmd) exp(-dt/tau). */
static void test_lags(void)
{
    pt_powertrain *p = load("bev_simple.json", "\"efficiency\": 0.9}", "\"efficiency\": 0.9, \"time_constant_s\": 0.2}");
    if (!p) return;
    pt_sim *s = ready(p);
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.3));
    double tcmd = 0.3 * 100000.0 / 300.0, worst = 0.0; /* pedal x peak power / base speed */
    for (int n = 1; n <= 150; ++n) {
        CHECK_OK(pt_sim_step(s));
        double tm;
        pt_sim_get_output(&tm, s, PT_SIM_OUT_MOTOR_TORQUE);
        double e = fabs(tm - tcmd * (1.0 - exp(-n * 0.01 / 0.2))) / tcmd;
        if (e > worst) worst = e;
    }
    printf("motor lag: worst relative deviation from 1 - exp(-t/tau): %.3g\n", worst);
    CHECK(worst < 1e-9);
    pt_sim_free(s);
    pt_powertrain_free(p);

    p = load("conventional_simple.json", "\"engine_si41_geo_1l\"",
             "{\"builtin\": \"engine_si41_geo_1l\", \"torque_time_constant_s\": 0.3}");
    if (!p) return;
    s = ready(p);
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, 15.0));
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
    for (int n = 0; n < 20; ++n) {
        double t0 = s->s.t_e, w = s->s.w_e;
        CHECK(s->s.clutch == PT_CLUTCH_LOCKED);
        CHECK_OK(pt_sim_step(s));
        double full = pt__engine_tmax_at(p->engine, w); /* full pedal: the command is the full load */
        CHECK_REL(s->s.t_e, full + (t0 - full) * exp(-0.01 / 0.3), 1e-12);
    }
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Paper 001's HCU on the P2: a light cruise is electric; below soc_low the
 * engine runs and charges (motor torque < 0, battery power < 0); full pedal
 * is hybrid (both driving). */
static void test_hcu(void)
{
    pt_powertrain *p = load("p2_simple.json", NULL, NULL);
    if (!p) return;
    /* the vehicle's rule_based strategy (control.c, as the backward model):
     * electric below ev_speed_max_m_s (25 km/h) at light load above
     * soc_low; charging below soc_low */
    double socs[2] = {0.6, 0.25}, kmh[2] = {20.0, 50.0};
    for (int k = 0; k < 2; ++k) {
        pt_sim *s = ready(p);
        CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, kmh[k] / 3.6));
        CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SOC, socs[k]));
        CHECK_OK(pt_sim_initialise(s));
        CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, kmh[k] / 3.6));
        for (int n = 0; n < 500; ++n) CHECK_OK(pt_sim_step(s));
        double o[PT_SIM_OUT_COUNT];
        CHECK_OK(pt_sim_get_outputs(o, PT_SIM_OUT_COUNT, s));
        printf("HCU at %.0f km/h, SOC %.2f: mode %g, engine %g, motor %.1f N m, battery %.0f W\n", kmh[k], socs[k],
               o[PT_SIM_OUT_MODE], o[PT_SIM_OUT_ENGINE_ON], o[PT_SIM_OUT_MOTOR_TORQUE], o[PT_SIM_OUT_BATTERY_POWER]);
        CHECK_NEAR(o[PT_SIM_OUT_SPEED], kmh[k] / 3.6, 0.01);
        if (k == 0) {
            CHECK(o[PT_SIM_OUT_MODE] == PT_MODE_MOTOR_ONLY && o[PT_SIM_OUT_ENGINE_ON] == 0.0);
            CHECK(o[PT_SIM_OUT_CLUTCH_STATE] == PT_CLUTCH_OPEN && o[PT_SIM_OUT_BATTERY_POWER] > 0.0);
        } else {
            CHECK(o[PT_SIM_OUT_MODE] == PT_MODE_CHARGING && o[PT_SIM_OUT_ENGINE_ON] == 1.0);
            CHECK(o[PT_SIM_OUT_MOTOR_TORQUE] < 0.0 && o[PT_SIM_OUT_BATTERY_POWER] < 0.0);
            CHECK(o[PT_SIM_OUT_CLUTCH_STATE] == PT_CLUTCH_LOCKED);
        }
        /* full pedal: both drive */
        CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_TARGET_SPEED, -1.0));
        CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 1.0));
        CHECK_OK(pt_sim_step(s));
        CHECK_OK(pt_sim_get_outputs(o, PT_SIM_OUT_COUNT, s));
        CHECK(o[PT_SIM_OUT_MODE] == PT_MODE_HYBRID && o[PT_SIM_OUT_MOTOR_TORQUE] > 0.0);
        pt_sim_free(s);
    }
    pt_powertrain_free(p);
}

/* Regenerative braking: a light brake is all regenerative (no friction),
 * a full brake puts the motor at its generating limit and the friction
 * brakes make up the rest of mass x brake_max_decel. */
static void test_regen(void)
{
    pt_powertrain *p = load("bev_simple.json", BEV_BIG_PACK);
    if (!p) return;
    pt_sim *s = ready(p);
    double v0 = 20.0;
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SPEED, v0));
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_INITIAL_SOC, 0.6)); /* room to charge (a BEV starts full by default) */
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_BRAKE_PEDAL, 0.05));
    CHECK_OK(pt_sim_step(s));
    double o[PT_SIM_OUT_COUNT];
    CHECK_OK(pt_sim_get_outputs(o, PT_SIM_OUT_COUNT, s));
    CHECK(o[PT_SIM_OUT_MODE] == PT_MODE_REGEN && o[PT_SIM_OUT_BATTERY_POWER] < 0.0);
    CHECK_NEAR(o[PT_SIM_OUT_BRAKE_FORCE], 0.0, 1e-9); /* rounding of demand - regenerated force */
    /* the wheel braking force of the motor equals the demand 0.05 x 1500 x 8 */
    const pt_gearbox *gb = p->gearbox;
    double f_motor = -o[PT_SIM_OUT_MOTOR_TORQUE] * gb->total[0] / gb->eta_rev[0] / p->radius;
    CHECK_REL(f_motor, 0.05 * 1500.0 * 8.0, 1e-9);
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_BRAKE_PEDAL, 1.0));
    CHECK_OK(pt_sim_step(s));
    CHECK_OK(pt_sim_get_outputs(o, PT_SIM_OUT_COUNT, s));
    double v = o[PT_SIM_OUT_SPEED], vprev = v - o[PT_SIM_OUT_ACCEL] * 0.01;
    double wm0 = vprev / p->radius * gb->total[0];
    double tgen = pt__motor_tgen(p->motor, wm0, 0);
    CHECK_REL(-o[PT_SIM_OUT_MOTOR_TORQUE], tgen, 1e-9);
    f_motor = tgen * gb->total[0] / gb->eta_rev[0] / p->radius;
    CHECK_REL(o[PT_SIM_OUT_BRAKE_FORCE], 1.0 * 1500.0 * 8.0 - f_motor, 1e-9);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Energy: with lossless motor and gearbox, no road load and no accessories,
 * the electrical energy drawn at the motor equals the kinetic energy gained,
 * 1/2 m v^2, to 0.2 % (the torque is held over each step while the speed
 * moves: an O(dt) difference, a dt / (2 t) relative error). */
static void test_energy(void)
{
    pt_powertrain *p = from_text(
        "{\"type\": \"powertrain\", \"architecture\": \"bev\","
        " \"vehicle\": {\"mass_kg\": 1500, \"wheel_radius_m\": 0.32, \"rotating_mass_factor\": 1.0,"
        "  \"drag_coefficient\": 0.3, \"frontal_area_m2\": 2.2, \"air_density_kg_m3\": 1e-9,"
        "  \"rolling_resistance_coefficient\": 0},"
        " \"motor\": {\"rated_power_w\": 50000, \"peak_power_w\": 100000, \"base_speed_rad_s\": 300,"
        "  \"max_speed_rad_s\": 1200, \"efficiency\": 1},"
        " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 40},"
        " \"gearbox\": {\"ratios\": [1.0], \"final_drive_ratio\": 8.0, \"efficiency\": 1}}");
    if (!p) return;
    pt_sim *s = ready(p);
    CHECK_OK(pt_sim_initialise(s));
    CHECK_OK(pt_sim_set_input(s, PT_SIM_IN_ACCEL_PEDAL, 0.4));
    double e_el = 0.0;
    for (int n = 0; n < 1000; ++n) {
        CHECK_OK(pt_sim_step(s));
        double pb;
        pt_sim_get_output(&pb, s, PT_SIM_OUT_BATTERY_POWER);
        e_el += pb * 0.01;
    }
    double v;
    pt_sim_get_output(&v, s, PT_SIM_OUT_SPEED);
    double ke = 0.5 * 1500.0 * v * v;
    printf("energy: %.1f kJ drawn, %.1f kJ kinetic at %.2f m/s\n", e_el / 1e3, ke / 1e3, v);
    CHECK_REL(e_el, ke, 2e-3);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* Paper 001: the run stops when the fuel used reaches the tank's content. */
static void test_fuel_tank(void)
{
    pt_powertrain *p = load("conventional_simple.json", NULL, NULL);
    if (!p) return;
    pt_cycle *c = NULL;
    CHECK_OK(pt_cycle_new_builtin(&c, "UDDS"));
    pt_sim *s = ready(p);
    CHECK_OK(pt_sim_set_param(s, PT_SIM_P_FUEL_TANK_G, 100.0));
    CHECK_OK(pt_sim_initialise(s));
    double sum[PT_SIM_SUM_COUNT];
    CHECK_OK(pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, c, 1));
    printf("tank of 100 g: empty after %.1f s and %.0f m\n", sum[PT_SIM_SUM_DURATION_S], sum[PT_SIM_SUM_DISTANCE_M]);
    CHECK(sum[PT_SIM_SUM_FUEL_EMPTY] == 1.0);
    CHECK(sum[PT_SIM_SUM_FUEL_KG] == 0.1);
    CHECK(sum[PT_SIM_SUM_DURATION_S] < 1369.0 && sum[PT_SIM_SUM_DURATION_S] > 10.0);
    pt_sim_state before = s->s;
    pt_clear_error();
    CHECK(pt_sim_step(s) == PT_E_INFEASIBLE);
    CHECK(strstr(pt_last_error(), "the fuel tank is empty") != NULL);
    CHECK(memcmp(&before, &s->s, sizeof before) == 0);
    double on;
    pt_sim_get_output(&on, s, PT_SIM_OUT_ENGINE_ON);
    CHECK(on == 0.0);
    pt_sim_free(s);
    pt_cycle_free(c);
    pt_powertrain_free(p);
}

/* The values the step reads once at pt_sim_new (pt_sim_fixed, through the
 * components' query functions) against the vehicle files' numbers and the
 * components' own fields. */
static void test_fixed_values(void)
{
    static const double ratios[5] = {3.5, 2.0, 1.3, 1.0, 0.8};
    pt_powertrain *p = load("conventional_simple.json", NULL, NULL);
    if (!p) return;
    pt_sim *s = NULL;
    CHECK_OK(pt_sim_new(&s, p));
    const pt_sim_fixed *fx = &s->fx;
    CHECK(fx->gears == 5);
    for (int g = 0; g < 5; ++g) {
        CHECK_REL(fx->total[g], ratios[g] * 4.0, 1e-15); /* gear x final drive 4.0 */
        CHECK_NEAR(fx->eta_fwd[g], 0.95, 1e-15);
    }
    CHECK(fx->s1 == 1.0 && fx->s2 == 1.0 && fx->eta1 == 1.0 && fx->eta2 == 1.0); /* no coupler */
    CHECK_NEAR(fx->mass, 1200.0, 0.0);
    CHECK_REL(fx->m_eq, 1.08 * 1200.0, 1e-15); /* rotating-mass factor 1.08 */
    CHECK(fx->m_max_w == 0.0);                  /* no motor */
    const pt_engine *e = p->engine;
    CHECK(fx->e_idle_w == e->idle_w && fx->e_stall_w == e->stall_w && fx->e_max_w == e->max_w);
    CHECK(fx->j_e == (e->inertia_kg_m2 > PT_SIM_J_E_MIN ? e->inertia_kg_m2 : PT_SIM_J_E_MIN));
    /* no clutch given: the virtual one, twice the engine's peak full-load torque + 1 N m, lossless */
    double tpk = 0.0;
    for (size_t k = 0; k < e->w.n; ++k) tpk = e->tmax[k] > tpk ? e->tmax[k] : tpk;
    CHECK(tpk > 0.0);
    CHECK_NEAR(fx->cl_capacity, 2.0 * tpk + 1.0, 0.0);
    CHECK(fx->cl_eta == 1.0 && fx->cl_lock_slip == 0.0);
    pt_sim_free(s);
    pt_powertrain_free(p);

    p = load("p2_simple.json", NULL, NULL);
    if (!p) return;
    CHECK_OK(pt_sim_new(&s, p));
    fx = &s->fx;
    CHECK_NEAR(fx->cl_capacity, 400.0, 0.0); /* the file's clutch */
    CHECK_NEAR(fx->cl_eta, p->clutch->eta, 0.0);
    CHECK_NEAR(fx->cl_lock_slip, p->clutch->lock_slip, 0.0);
    CHECK_NEAR(fx->m_max_w, 700.0, 0.0); /* the motor's max_speed_rad_s */
    CHECK_REL(fx->total[0], 3.6 * 3.9, 1e-15);
    pt_sim_free(s);
    pt_powertrain_free(p);
}

/* ---- cycles -------------------------------------------------------------------------- */

/* The motor's share of the gearbox-input torque T3 = S1 eta1 T1 + S2 eta2 T2
 * (paper 000; 1 and 1 for a P2), the control value of pt__powertrain_eval. */
static double motor_share(const pt_powertrain *p, double te_shaft, double tm)
{
    double s1 = p->coupler ? p->coupler->s1 : 1.0, s2 = p->coupler ? p->coupler->s2 : 1.0;
    double e1 = p->coupler ? p->coupler->eta1 : 1.0, e2 = p->coupler ? p->coupler->eta2 : 1.0;
    double te = te_shaft * (p->clutch ? p->clutch->eta : 1.0);
    double t1 = te >= 0.0 ? s1 * e1 * te : s1 * te / e1, t2 = p->motor ? (tm >= 0.0 ? s2 * e2 * tm : s2 * tm / e2) : 0.0;
    return t1 + t2 != 0.0 ? t2 / (t1 + t2) : 0.0;
}

/* Quasi-static fuel along the simulation's own trajectory: at every step
 * pt__powertrain_eval at the step's mean speed and its acceleration, in the
 * simulation's gear, with the motor's share of the gearbox-input torque the
 * HCU chose (1 with the engine off), plus the starts. */
static double quasi_static_fuel(const pt_powertrain *p, const double *ser, size_t rows, double dt)
{
    double fuel = 0.0;
    for (size_t k = 1; k < rows; ++k) {
        const double *o = ser + k * PT_SIM_OUT_COUNT, *q = o - PT_SIM_OUT_COUNT;
        double v = 0.5 * (o[PT_SIM_OUT_SPEED] + q[PT_SIM_OUT_SPEED]), a = o[PT_SIM_OUT_ACCEL];
        int g = (int)q[PT_SIM_OUT_GEAR] - 1;
        double w, t, dw;
        pt__powertrain_wheel(p, v, a, 0.0, &w, &t, &dw);
        double u = 1.0;
        if (p->arch == PT_ARCH_SERIES) { /* the genset's brake power over its rated power */
            double we = o[PT_SIM_OUT_ENGINE_SPEED];
            u = o[PT_SIM_OUT_ENGINE_ON] > 0.5 ? (o[PT_SIM_OUT_ENGINE_TORQUE] - p->acc_mech_w / we) * we /
                                                    p->engine->rated_power_w
                                              : 0.0;
        } else if (o[PT_SIM_OUT_ENGINE_ON] > 0.5 && o[PT_SIM_OUT_CLUTCH_STATE] != PT_CLUTCH_OPEN) {
            double we = o[PT_SIM_OUT_ENGINE_SPEED];
            u = motor_share(p, o[PT_SIM_OUT_ENGINE_TORQUE] - p->acc_mech_w / we, o[PT_SIM_OUT_MOTOR_TORQUE]);
        }
        pt_op op;
        pt__powertrain_eval(p, w, t, dw, g, u, &op);
        fuel += op.v[PT_OP_FUEL_RATE] * dt;
        if (o[PT_SIM_OUT_ENGINE_ON] > q[PT_SIM_OUT_ENGINE_ON]) fuel += p->start_fuel_g;
    }
    return fuel;
}

/* The same estimate on the cycle's own steps (its mean speed and
 * acceleration over each sample interval, as a backward simulation takes
 * them), with the gear and torque split the simulation had in the middle
 * of the interval: this also holds the driver's small speed errors and
 * the HCU's switching within an interval against the simulation. */
static double cycle_step_fuel(const pt_powertrain *p, const pt_cycle *c, const double *ser, size_t rows, double dt)
{
    double fuel = 0.0;
    size_t per = (size_t)(c->dt_s / dt + 0.5);
    for (size_t k = 0; k + 1 < c->n; ++k) {
        size_t r = k * per + per / 2;
        if (r >= rows) break;
        const double *o = ser + r * PT_SIM_OUT_COUNT;
        double w, t, dw;
        pt__powertrain_wheel(p, c->v_mean_m_s[k], c->accel_m_s2[k], c->grade_mean[k], &w, &t, &dw);
        double u = 1.0;
        if (p->arch == PT_ARCH_SERIES) { /* the genset's brake power over its rated power */
            double we = o[PT_SIM_OUT_ENGINE_SPEED];
            u = o[PT_SIM_OUT_ENGINE_ON] > 0.5 ? (o[PT_SIM_OUT_ENGINE_TORQUE] - p->acc_mech_w / we) * we /
                                                    p->engine->rated_power_w
                                              : 0.0;
        } else if (o[PT_SIM_OUT_ENGINE_ON] > 0.5 && o[PT_SIM_OUT_CLUTCH_STATE] != PT_CLUTCH_OPEN) {
            double we = o[PT_SIM_OUT_ENGINE_SPEED];
            u = motor_share(p, o[PT_SIM_OUT_ENGINE_TORQUE] - p->acc_mech_w / we, o[PT_SIM_OUT_MOTOR_TORQUE]);
        }
        pt_op op;
        pt__powertrain_eval(p, w, t, dw, (int)o[PT_SIM_OUT_GEAR] - 1, u, &op);
        fuel += op.v[PT_OP_FUEL_RATE] * c->dt_s;
    }
    for (size_t r = 1; r < rows; ++r) /* the starts */
        if (ser[r * PT_SIM_OUT_COUNT + PT_SIM_OUT_ENGINE_ON] > ser[(r - 1) * PT_SIM_OUT_COUNT + PT_SIM_OUT_ENGINE_ON])
            fuel += p->start_fuel_g;
    return fuel;
}

static void test_cycles(void)
{
    pt_powertrain *pts[5] = {load("p2_simple.json", NULL, NULL), load("bev_simple.json", BEV_BIG_PACK),
                             load("conventional_simple.json", NULL, NULL), load("coupled_simple.json", NULL, NULL),
                             load("series_simple.json", NULL, NULL)};
    const char *names[5] = {"p2_simple", "bev_simple (10 strings)", "conventional_simple", "coupled_simple",
                            "series_simple"};
    for (int k = 0; k < 5; ++k) {
        if (!pts[k]) continue;
        for (int j = 0; j < 8; ++j) {
            pt_cycle *c = NULL;
            CHECK_OK(pt_cycle_new_builtin(&c, cycles[j]));
            pt_sim *s = ready(pts[k]);
            CHECK_OK(pt_sim_initialise(s));
            size_t rows = 0;
            pt_sim_run_cycle(NULL, 0, (double *)&rows, 0, &rows, s, c, 1);
            double *ser = malloc(rows * PT_SIM_OUT_COUNT * sizeof *ser), sum[PT_SIM_SUM_COUNT];
            CHECK_OK(pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, ser, rows * PT_SIM_OUT_COUNT, &rows, s, c, 1));
            double dist = 0.0;
            pt_cycle_figure(&dist, c, PT_CYCLE_DISTANCE_M);
            double qs = quasi_static_fuel(pts[k], ser, rows, 0.01);
            double qc = cycle_step_fuel(pts[k], c, ser, rows, 0.01);
            double fuel = sum[PT_SIM_SUM_FUEL_KG] * 1000.0;
            printf("%-24s %-8s rms %.3f km/h, max %.2f km/h, distance %.0f m (cycle %.0f), fuel %.1f g "
                   "(quasi-static %.1f g, %+.2f %%; on the cycle's steps %.1f g, %+.2f %%), final SOC %.3f\n",
                   names[k], cycles[j], sum[PT_SIM_SUM_RMS_ERROR_KMH], sum[PT_SIM_SUM_MAX_ERROR_KMH],
                   sum[PT_SIM_SUM_DISTANCE_M], dist, fuel, qs, fuel > 0 ? 100.0 * (fuel - qs) / qs : 0.0,
                   qc, fuel > 0 ? 100.0 * (fuel - qc) / qc : 0.0, sum[PT_SIM_SUM_FINAL_SOC]);
            /* the brief's aim, under 1 km/h, for the P2 and the BEV; the
             * conventional car (1 l, 41 kW), the torque-coupled and the
             * series hybrids lack the power for parts of US06 (and the 1 l
             * car for WLTC) */
            CHECK(sum[PT_SIM_SUM_RMS_ERROR_KMH] < (k < 2 ? 1.0 : 3.0));
            CHECK_REL(sum[PT_SIM_SUM_DISTANCE_M], dist, k < 2 ? 0.005 : 0.02);
            /* on the cycle's steps, for the P2, within 2 % (measured:
             * within 1.2 %; the conventional car differs by up to 3 %: at
             * launch a 1 s step's mean point slips its clutch differently) */
            if (k == 0) CHECK_REL(fuel, qc, 0.02);
            /* fuel: the same operating points give the same fuel within
             * 1.5 % (measured: within 1 % for the P2, 0.05 % for the
             * conventional and torque-coupled cars). What differs: the
             * quasi-static point takes the step's mean speed and a constant
             * acceleration, the simulation integrates within the step; at
             * launch the engine runs at its actual (governed) speed here, at
             * exactly the launch speed there; where the engine's inertia
             * torque is counted (engine torque there, the reflected inertia
             * of the vehicle equation here). */
            if (pts[k]->engine) CHECK_REL(fuel, qs, 0.015);
            else CHECK(fuel == 0.0);
            free(ser);
            pt_sim_free(s);
            pt_cycle_free(c);
        }
        pt_powertrain_free(pts[k]);
    }
}

/* Trace following with the lags of paper 001 switched on (engine 0.3 s,
 * motor 0.05 s): the driver still follows UDDS and WLTC within 1 km/h RMS. */
static void test_cycles_with_lags(void)
{
    pt_powertrain *p = load("p2_simple.json", "{\"builtin\": \"engine_ci60_mercedes_1p7l\"}",
                            "{\"builtin\": \"engine_ci60_mercedes_1p7l\", \"torque_time_constant_s\": 0.3}");
    if (!p) return;
    pt_powertrain *q = NULL;
    {
        /* and the motor's: patch the written-out document */
        size_t need = 0;
        pt_powertrain_to_json(NULL, 0, &need, p);
        char *b = malloc(need + 64);
        CHECK_OK(pt_powertrain_to_json(b, need + 1, &need, p));
        char *m = strstr(b, "\"motor\"");
        char *at = m ? strstr(m, "\"time_constant_s\":") : NULL;
        CHECK(at != NULL);
        if (at) {
            char *num = at + strlen("\"time_constant_s\":");
            while (*num == ' ' || *num == '\t') ++num;
            CHECK(*num == '0' && num[1] != '.');
            memmove(num + 4, num + 1, strlen(num + 1) + 1);
            memcpy(num, "0.05", 4);
            q = from_text(b);
        }
        free(b);
    }
    const char *names[2] = {"UDDS", "WLTC_3b"};
    for (int j = 0; j < 2 && q; ++j) {
        pt_cycle *c = NULL;
        CHECK_OK(pt_cycle_new_builtin(&c, names[j]));
        pt_sim *s = ready(q);
        CHECK_OK(pt_sim_initialise(s));
        double sum[PT_SIM_SUM_COUNT];
        CHECK_OK(pt_sim_run_cycle(sum, PT_SIM_SUM_COUNT, NULL, 0, NULL, s, c, 1));
        printf("p2_simple with lags (engine 0.3 s, motor 0.05 s) %-8s rms %.3f km/h, max %.2f km/h, fuel %.1f g\n",
               names[j], sum[PT_SIM_SUM_RMS_ERROR_KMH], sum[PT_SIM_SUM_MAX_ERROR_KMH], sum[PT_SIM_SUM_FUEL_KG] * 1e3);
        CHECK(sum[PT_SIM_SUM_RMS_ERROR_KMH] < 1.0);
        pt_sim_free(s);
        pt_cycle_free(c);
    }
    pt_powertrain_free(q);
    pt_powertrain_free(p);
}

int main(int argc, char **argv)
{
    if (argc > 1) data_dir = argv[1];
    test_state_machine();
    test_fixed_values();
    test_snapshot();
    test_coast_down();
    test_full_load();
    test_stall();
    test_lags();
    test_fuel_tank();
    test_hcu();
    test_regen();
    test_energy();
    test_cycles();
    test_cycles_with_lags();
    return pt_test_done("sim");
}
