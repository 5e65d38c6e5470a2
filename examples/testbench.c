/* A test bench driving libpowertrain's forward simulation the way an FMI
 * master drives a co-simulation slave: it sets parameters, initialises, then
 * in a loop sets the pedals from its own controller, steps and reads the
 * outputs; halfway it takes a snapshot, runs on, restores and checks that
 * the replay is bit-identical; it finishes by terminating.
 *
 * The bench's own controller is a proportional speed controller on a
 * 0 -> 60 km/h -> 0 profile (not the library's built-in driver): the
 * pedals are the bench's outputs, as on a real test stand.
 *
 *   testbench [VEHICLE.json]     (default: a built-in-component P2 hybrid)
 * Exit status 0 when the run follows the profile (RMS error < 3 km/h) and
 * the replay after the restore is identical. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <powertrain.h>

static const char *const default_vehicle =
    "{\"type\": \"powertrain\", \"architecture\": \"p2\","
    " \"vehicle\": {\"mass_kg\": 1400, \"wheel_radius_m\": 0.33, \"drag_coefficient\": 0.33,"
    "  \"frontal_area_m2\": 2.6, \"rolling_resistance_coefficient\": 0.01},"
    " \"engine\": \"engine_ci60_mercedes_1p7l\","
    " \"motor\": {\"rated_power_w\": 30000, \"peak_power_w\": 50000, \"base_speed_rad_s\": 200,"
    "  \"max_speed_rad_s\": 700, \"efficiency\": 0.92, \"time_constant_s\": 0.05},"
    " \"battery\": {\"builtin\": \"battery_li7_saft\", \"modules_in_series\": 30},"
    " \"clutch\": {\"torque_capacity_nm\": 400},"
    " \"gearbox\": {\"ratios\": [3.6, 2.1, 1.4, 1.0, 0.8], \"final_drive_ratio\": 3.9, \"efficiency\": 0.96}}";

#define TRY(call)                                                                          \
    do {                                                                                   \
        pt_status s_ = (call);                                                             \
        if (s_ != PT_OK) {                                                                 \
            fprintf(stderr, "testbench: %s: %s: %s\n", #call, pt_status_name(s_), pt_last_error()); \
            exit(1);                                                                       \
        }                                                                                  \
    } while (0)

/* the bench's speed profile, m/s */
static double profile(double t)
{
    if (t < 5.0) return 0.0;
    if (t < 20.0) return (t - 5.0) / 15.0 * 60.0 / 3.6;
    if (t < 40.0) return 60.0 / 3.6;
    if (t < 55.0) return (55.0 - t) / 15.0 * 60.0 / 3.6;
    return 0.0;
}

typedef struct bench_log {
    double speed[8000], fuel[8000];
    int n;
} bench_log;

/* Run from the sim's current time to t_end with the bench's controller. */
static double run(pt_sim *sim, int32_t id_speed, int32_t id_fuel, double t_end, bench_log *log, double *se, int *ns)
{
    double t = 0.0;
    TRY(pt_sim_get_output(&t, sim, PT_SIM_OUT_TIME));
    log->n = 0;
    while (t < t_end - 1e-9) {
        double v;
        TRY(pt_sim_get_output(&v, sim, (pt_sim_output)id_speed));
        double err = profile(t + 0.01) - v;
        double u = 0.6 * err; /* pedal per m/s of error */
        double ff = profile(t + 0.01) > 0.0 ? 0.08 : 0.0; /* roughly the road load */
        double acc = u + ff > 0.0 ? fmin(u + ff, 1.0) : 0.0;
        double brk = u + ff < 0.0 ? fmin(-(u + ff), 1.0) : 0.0;
        if (profile(t + 0.01) == 0.0 && v < 0.3) brk = 0.5; /* hold at rest */
        TRY(pt_sim_set_input(sim, PT_SIM_IN_ACCEL_PEDAL, acc));
        TRY(pt_sim_set_input(sim, PT_SIM_IN_BRAKE_PEDAL, brk));
        TRY(pt_sim_step(sim));
        TRY(pt_sim_get_output(&t, sim, PT_SIM_OUT_TIME));
        TRY(pt_sim_get_output(&v, sim, (pt_sim_output)id_speed));
        double e = (profile(t) - v) * 3.6;
        *se += e * e;
        ++*ns;
        if (log->n < 8000) {
            log->speed[log->n] = v;
            TRY(pt_sim_get_output(&log->fuel[log->n], sim, (pt_sim_output)id_fuel));
            ++log->n;
        }
    }
    return t;
}

int main(int argc, char **argv)
{
    pt_powertrain *p = NULL;
    if (argc > 1) TRY(pt_powertrain_new_from_file(&p, argv[1]));
    else TRY(pt_powertrain_new_from_json(&p, default_vehicle, strlen(default_vehicle)));
    pt_sim *sim = NULL;
    TRY(pt_sim_new(&sim, p));
    /* configure by name, as a bench reading its channel list would */
    int32_t id_dt, id_soc, id_speed, id_fuel;
    TRY(pt_sim_param_id(&id_dt, "dt_s"));
    TRY(pt_sim_param_id(&id_soc, "initial_soc"));
    TRY(pt_sim_output_id(&id_speed, "speed_m_s"));
    TRY(pt_sim_output_id(&id_fuel, "fuel_used_g"));
    TRY(pt_sim_setup(sim));
    TRY(pt_sim_set_param(sim, (pt_sim_param)id_dt, 0.01));
    TRY(pt_sim_set_param(sim, (pt_sim_param)id_soc, 0.5));
    TRY(pt_sim_initialise(sim));

    static bench_log first, second;
    double se = 0.0, se_dummy = 0.0;
    int ns = 0, ns_dummy = 0;
    run(sim, id_speed, id_fuel, 30.0, &first, &se, &ns);
    /* snapshot mid-run */
    size_t need = 0;
    if (pt_sim_snapshot(NULL, 0, &need, sim) != PT_E_BUFFER_TOO_SMALL) return 1;
    char *snap = malloc(need);
    TRY(pt_sim_snapshot(snap, need, &need, sim));
    run(sim, id_speed, id_fuel, 60.0, &first, &se, &ns);
    double out[PT_SIM_OUT_COUNT];
    TRY(pt_sim_get_outputs(out, PT_SIM_OUT_COUNT, sim));
    /* restore and replay the second half */
    TRY(pt_sim_restore(sim, snap, need));
    run(sim, id_speed, id_fuel, 60.0, &second, &se_dummy, &ns_dummy);
    int same = first.n == second.n && memcmp(first.speed, second.speed, sizeof(double) * (size_t)first.n) == 0 &&
               memcmp(first.fuel, second.fuel, sizeof(double) * (size_t)first.n) == 0;
    TRY(pt_sim_terminate(sim));
    double rms = sqrt(se / ns);
    printf("testbench: 60 s profile, RMS speed error %.3f km/h, distance %.1f m, fuel %.2f g, final SOC %.4f, "
           "replay after restore %s\n",
           rms, out[PT_SIM_OUT_DISTANCE], out[PT_SIM_OUT_FUEL_USED], out[PT_SIM_OUT_SOC],
           same ? "identical" : "DIFFERENT");
    free(snap);
    pt_sim_free(sim);
    pt_powertrain_free(p);
    return same && rms < 3.0 ? 0 : 1;
}
