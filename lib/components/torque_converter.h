/* Internal: the hydrodynamic torque converter with lock-up clutch, a part of
 * the gearbox (gearbox JSON key "torque_converter"; docs/json.md,
 * docs/models.md "Torque converter").
 *
 * Pump (impeller, engine side) at w_p, turbine (gearbox input) at w_t, speed
 * ratio SR = w_t / w_p in [0, 1]. The converter's two characteristics
 * (Gillespie, Fundamentals of Vehicle Dynamics, sec. 2 "torque converters";
 * Naunheimer et al., Automotive Transmissions, 2nd ed., sec. 7.4):
 *   capacity factor  K(SR) = w_p / sqrt(T_p)      (eq. TC1)
 *   torque ratio     TR(SR) = T_t / T_p           (eq. TC2)
 *   slip loss        P_loss = T_p w_p - T_t w_t = T_p w_p (1 - TR SR) (eq. TC3)
 * K and TR are tables over SR (linear between nodes). The first node is at
 * SR = 0 (stall), the last below 1; from the last node to SR = 1 the
 * capacity 1/K^2 falls linearly to 0 (no torque at equal speeds) with TR
 * held, so SR -> 1 is the no-load limit. K non-decreasing and TR
 * non-increasing make the turbine capacity factor
 * g(SR) = w_t / sqrt(T_t) = SR K(SR) / sqrt(TR(SR)) strictly increasing, so a
 * turbine point has exactly one pump point (pt__tc_pump_point). */
#ifndef PT_COMPONENTS_TORQUE_CONVERTER_H
#define PT_COMPONENTS_TORQUE_CONVERTER_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "core/json.h"

#define PT_TC_MAX_NODES 64

typedef struct pt_tconv {
    size_t n;                    /* table nodes, 2..PT_TC_MAX_NODES */
    double sr[PT_TC_MAX_NODES];  /* speed ratio, sr[0] = 0, strictly increasing, < 1 */
    double tr[PT_TC_MAX_NODES];  /* torque ratio, > 0, non-increasing */
    double k[PT_TC_MAX_NODES];   /* capacity factor, rad/s / sqrt(N m), > 0, non-decreasing */
    double g[PT_TC_MAX_NODES];   /* derived: turbine capacity factor sr k / sqrt(tr) */
    bool generic;                /* built from the generic shape (written back as such) */
    double k_stall;              /* K(0) */
    int32_t lock_min_gear;       /* lock-up clutch closes from this gear (1-based) ... */
    double lock_speed;           /* ... at gearbox output speeds >= this, rad/s */
} pt_tconv;

/* Read o["torque_converter"] if present (*present says so). */
pt_status pt__tc_read(pt_tconv *tc, pt_jobj *o, int32_t gears, bool *present);
/* Write it back under key "torque_converter" of obj. */
bool pt__tc_write(cJSON *obj, const pt_tconv *tc);

/* Is the lock-up clutch closed in gear index idx (0-based) at output speed
 * w_out (the schedule; the operating point adds the coast rule)? */
static inline bool pt__tc_locked(const pt_tconv *tc, int idx, double w_out)
{
    return idx + 1 >= tc->lock_min_gear && w_out >= tc->lock_speed;
}

/* K and TR at speed ratio sr in [0, 1] (eq. TC1-TC2 tables, the tail to 1). */
void pt__tc_curves(const pt_tconv *tc, double sr, double *k, double *tr);

/* Pump point for a turbine point: turbine speed w_t >= 0 and torque
 * T_t >= 0 (the turbine driven). Solves g(SR) = w_t / sqrt(T_t): the segment
 * by binary search on the node values, inside it a Newton step kept in the
 * bracket (bisection when it leaves), at most 64 iterations; the tail in
 * closed form. T_t = 0: SR = 1, w_p = w_t, T_p = 0. Returns SR. */
double pt__tc_pump_point(const pt_tconv *tc, double w_t, double T_t, double *w_p, double *T_p);

/* Both speeds given (w_p > 0, 0 <= w_t <= w_p): the pump and turbine torques
 * by eq. TC1-TC2 (an idling engine loading the converter). */
void pt__tc_torques(const pt_tconv *tc, double w_p, double w_t, double *T_p, double *T_t);

#endif
