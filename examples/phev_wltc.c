/* phev_wltc: paper 001's TMED diesel plug-in hybrid on WLTC, repeated until
 * charge sustaining (the charge-depleting test of a PHEV).
 *
 *   phev_wltc [VEHICLE.json]     (default examples/vehicles/paper001_tmed_phev.json)
 *
 * The vehicle starts with the battery at the top of its window and drives
 * WLTC after WLTC, each starting at the SOC where the last ended, until a
 * cycle is charge sustaining (|dSOC * E_battery| < 0.5 % of its fuel energy,
 * the strategy in its charge-sustaining phase). It prints, per cycle, fuel,
 * SOC and electric energy, then the electric range (distance before the
 * first engine start), the charge-depleting range and fuel, and the
 * charge-sustaining fuel. It also checks its results (energy audits closed
 * to 1e-9, an electric range, a charge-sustaining cycle reached) and exits
 * 1 if a check fails, so it runs as a test. */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include <powertrain.h>

enum { MAX_CYCLES = 12 };

static double fig(const pt_backward *sim, pt_backward_figure_id f)
{
    double v = 0.0;
    pt_backward_figure(&v, sim, f);
    return v;
}

static int fail(const char *what)
{
    fprintf(stderr, "phev_wltc: %s: %s\n", what, pt_last_error());
    return 1;
}

int main(int argc, char **argv)
{
    const char *path = argc > 1 ? argv[1] : "examples/vehicles/paper001_tmed_phev.json";
    pt_powertrain *p = NULL;
    pt_cycle *wltc = NULL;
    pt_backward *sim = NULL;
    if (pt_powertrain_new_from_file(&p, path) != PT_OK) return fail(path);
    if (pt_cycle_new_builtin(&wltc, "WLTC_3b") != PT_OK || pt_backward_new(&sim, p) != PT_OK) return fail("setup");
    double density = 0.0;
    int bad = 0;
    double soc = -1.0; /* the strategy's default: the top of the window for "cd_cs" */
    double dist_total = 0.0, ev_range = -1.0, cd_range = 0.0, cd_fuel_g = 0.0, cd_dist = 0.0;
    double cd_kwh = 0.0, cs_l100 = -1.0, fuel_cd_l = 0.0;
    printf("%-5s %10s %10s %8s %8s %12s %12s %7s\n", "cycle", "km", "fuel g", "soc0", "soc1", "L/100 km",
           "kWh/100 km", "starts");
    int cs_cycle = -1;
    for (int k = 1; k <= MAX_CYCLES; ++k) {
        if (pt_backward_run(sim, wltc, soc, PT_BACKWARD_DEFAULT) != PT_OK) return fail("run");
        double km = fig(sim, PT_BWF_DISTANCE_M) / 1000.0, fuel = fig(sim, PT_BWF_FUEL_G);
        double s0 = fig(sim, PT_BWF_SOC_INITIAL), s1 = fig(sim, PT_BWF_SOC_FINAL);
        double l100 = fig(sim, PT_BWF_FUEL_L_PER_100KM), kwh = fig(sim, PT_BWF_ELECTRIC_KWH_PER_100KM);
        printf("%-5d %10.3f %10.2f %8.4f %8.4f %12.3f %12.3f %7.0f\n", k, km, fuel, s0, s1, l100, kwh,
               fig(sim, PT_BWF_ENGINE_STARTS));
        if (fig(sim, PT_BWF_AUDIT_REL_ERROR) > 1e-9) {
            fprintf(stderr, "phev_wltc: cycle %d: energy audit error %g\n", k, fig(sim, PT_BWF_AUDIT_REL_ERROR));
            bad = 1;
        }
        if (fig(sim, PT_BWF_MISSES) > 0) printf("      (%g steps missed)\n", fig(sim, PT_BWF_MISSES));
        if (ev_range < 0.0 && fig(sim, PT_BWF_ENGINE_STARTS) > 0) ev_range = dist_total + fig(sim, PT_BWF_ELECTRIC_RANGE_M);
        cd_range += fig(sim, PT_BWF_CD_DISTANCE_M);
        double fuel_j = fig(sim, PT_BWF_FUEL_ENERGY_J);
        /* the net chemical energy released stands for dSOC * E_battery */
        bool sustaining = fig(sim, PT_BWF_CD_DISTANCE_M) == 0.0 &&
                          fabs(fig(sim, PT_BWF_BATTERY_CHEMICAL_J)) < 0.005 * fuel_j;
        dist_total += km * 1000.0;
        if (sustaining) {
            cs_cycle = k;
            cs_l100 = l100;
            break;
        }
        cd_fuel_g += fuel;
        cd_dist += km;
        cd_kwh += kwh * km / 100.0;
        if (l100 > 0.0 && fuel > 0.0) density = fuel / (l100 * km / 100.0); /* g/L */
        soc = s1;
    }
    if (density > 0.0) fuel_cd_l = cd_fuel_g / density;
    printf("\nelectric range (no engine start)   %8.2f km\n", ev_range < 0.0 ? dist_total / 1000.0 : ev_range / 1000.0);
    printf("charge-depleting range             %8.2f km\n", cd_range / 1000.0);
    if (cs_cycle > 0) {
        printf("charge-depleting cycles 1..%d       %8.2f km, fuel %.3f L/100 km, electric %.2f kWh/100 km\n",
               cs_cycle - 1, cd_dist, cd_dist > 0 ? fuel_cd_l / cd_dist * 100.0 : 0.0,
               cd_dist > 0 ? cd_kwh / cd_dist * 100.0 : 0.0);
        printf("charge-sustaining fuel (cycle %d)   %8.3f L/100 km\n", cs_cycle, cs_l100);
    } else {
        fprintf(stderr, "phev_wltc: no charge-sustaining cycle within %d\n", MAX_CYCLES);
        bad = 1;
    }
    /* the same from the charge-sustaining iteration on one WLTC */
    if (pt_backward_run(sim, wltc, -1.0, PT_BACKWARD_CHARGE_SUSTAINING) != PT_OK) return fail("charge-sustaining run");
    printf("charge-sustaining fuel (iterated)  %8.3f L/100 km (SOC %.4f -> %.4f, %g runs)\n",
           fig(sim, PT_BWF_FUEL_L_PER_100KM), fig(sim, PT_BWF_SOC_INITIAL), fig(sim, PT_BWF_SOC_FINAL),
           fig(sim, PT_BWF_CS_ITERATIONS));
    if (ev_range == 0.0) {
        fprintf(stderr, "phev_wltc: no electric range\n");
        bad = 1;
    }
    if (fig(sim, PT_BWF_AUDIT_REL_ERROR) > 1e-9) bad = 1;
    pt_backward_free(sim);
    pt_cycle_free(wltc);
    pt_powertrain_free(p);
    return bad;
}
