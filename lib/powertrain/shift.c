/* The gear-shift policy, one home for the forward and the backward
 * simulations (docs/models.md "Gear choice"): the gearbox's shift map with
 * its hysteresis (pt__gb_shift) where the document gives one, else a rule on
 * the engine speed (the motor speed for a BEV or series hybrid) with a least
 * time in gear between two changes, and forced downshifts when the engine
 * would fall below its launch speed. The thresholds are those of a
 * conventional automatic's economy schedule: upshift from 45 % of the rated
 * speed at light load to 85 % at full load, downshift near the launch speed,
 * kick-down at full pedal (cf. Guzzella & Sciarretta, Vehicle Propulsion
 * Systems, 3rd ed., §3.3: gear choice by speed and load). */
#include "powertrain/model.h"

#include "components/coupler.h"
#include "components/engine.h"
#include "components/gearbox.h"
#include "components/motor.h"

static double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

double pt__powertrain_launch_speed(const pt_powertrain *p)
{
    const pt_engine *e = p->engine;
    return e ? (e->min_run_w > e->idle_w ? e->min_run_w : e->idle_w) : 0.0;
}

int pt__powertrain_next_gear(const pt_powertrain *p, int g, double v, double load, double time_in_gear_s)
{
    const pt_gearbox *gb = p->gearbox;
    int n = gb->n;
    if (n == 1) return 0;
    double ww = v / p->radius;
    if (v <= 0.0) return 0;
    load = clamp01(load);
    if (gb->has_shift) return pt__gb_shift(gb, g, ww, load);
    double s1 = p->coupler ? p->coupler->s1 : 1.0, s2 = p->coupler ? p->coupler->s2 : 1.0;
    bool dwell = time_in_gear_s >= PT_SHIFT_DWELL_S;
    if (p->engine && p->arch != PT_ARCH_SERIES) {
        const pt_engine *e = p->engine;
        double lw = pt__powertrain_launch_speed(p);
        double w_up = (0.45 + 0.4 * load) * e->rated_speed_w;
        if (w_up < 1.5 * lw) w_up = 1.5 * lw;
        double w_down = 1.15 * lw;
        double w = s1 * ww * gb->total[g];
        if (g > 0 && w < lw) { /* forced: below the launch speed */
            while (g > 0 && s1 * ww * gb->total[g] < w_down) --g;
            return g;
        }
        if (!dwell) return g;
        if (g + 1 < n && w > w_up && s1 * ww * gb->total[g + 1] > 1.2 * lw) return g + 1;
        if (g > 0 && w < w_down) return g - 1;
        if (g > 0 && load > 0.9 && s1 * ww * gb->total[g - 1] < 0.8 * e->rated_speed_w) return g - 1; /* kick-down */
        return g;
    }
    const pt_motor *m = p->motor;
    double w = s2 * ww * gb->total[g];
    if (w > 0.95 * m->max_speed && g + 1 < n) return g + 1;
    if (!dwell) return g;
    if (g + 1 < n && w > 0.6 * m->max_speed) return g + 1;
    if (g > 0 && s2 * ww * gb->total[g - 1] < 0.45 * m->max_speed) return g - 1;
    return g;
}

const char *pt__powertrain_shift_policy_name(const pt_powertrain *p)
{
    if (p->gearbox->n == 1) return "single_gear";
    return p->gearbox->has_shift ? "shift_map" : (p->engine && p->arch != PT_ARCH_SERIES ? "engine_speed_rule"
                                                                                          : "motor_speed_rule");
}
