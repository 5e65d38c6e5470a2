/* Internal: the vehicle body struct and its inline evaluators, for the
 * powertrain and DP layers. Everything is precomputed at construction so an
 * evaluation is a handful of multiplications:
 *
 *   F_roll    = (roll_a + roll_b v + roll_c v^2) cos(alpha) + roll_const
 *   F_aero    = aero_k v^2
 *   F_grade   = weight sin(alpha)                (weight = m g)
 *   F_inertia = m_eq a
 *
 * (roll_const = 2 (R_c + R_b) of terrain 0 for a tracked vehicle, else 0;
 * these straight-running forms hold for both bodies, terrain 0.)
 * Inputs are NOT validated here (the public functions do that): speed >= 0
 * and finite, grade finite. m_eq excludes the engine/motor/gear inertias,
 * which the powertrain adds as J_extra / r^2 (see pt_vehicle_equivalent_mass)
 * unless has_delta (the rotating-mass factor already covers them). */
#ifndef PT_COMPONENTS_VEHICLE_H
#define PT_COMPONENTS_VEHICLE_H

#include <math.h>
#include <stdbool.h>
#include <stdint.h>

#include <powertrain/vehicle.h>

#include "components/vehicle_query.h"
#include "core/json.h"

#define PT_VEHICLE_MAX_TERRAINS 16
#define PT_VEHICLE_NAME_MAX 32

typedef enum pt_driven_axle { PT_AXLE_ALL = 0, PT_AXLE_FRONT = 1, PT_AXLE_REAR = 2 } pt_driven_axle;

typedef struct pt_terrain {
    char name[PT_VEHICLE_NAME_MAX];
    double f_r;          /* rolling resistance coefficient of the tracks */
    bool f_r_given;      /* f_r set by the terrain (else the vehicle's) */
    double r_c, r_b;     /* compaction, bulldozing resistance per track, N */
    double mu_max;       /* lateral resistance coefficient at R = B/2 */
} pt_terrain;

struct pt_vehicle {
    pt_vehicle_body body;
    double mass, g, weight; /* kg, m/s^2, N */
    /* inertia */
    bool has_delta;
    double delta, j_wheel, j_driveline; /* -, kg m^2, kg m^2 */
    double radius;                      /* wheel or sprocket radius, m */
    double m_eq;                        /* mass in F_inertia, kg */
    /* road load, as given */
    bool coast_down;
    double cd, area, rho, f0, f1, f2; /* Cd/A/f form */
    double cd_a, cd_b, cd_c;          /* coast-down form (any sign; the force is checked positive) */
    double cd_check_kmh;              /* the coast-down force is positive on [0, this] km/h */
    /* road load, precomputed (terrain 0 for tracked) */
    double roll_a, roll_b, roll_c, roll_const, aero_k;
    double grade; /* default road grade, tan(alpha) */
    /* adhesion */
    double phi;
    pt_driven_axle axle;
    double axle_share;           /* static share of the weight on the driven axle */
    bool load_transfer;
    double cg_height, wheelbase; /* m (cg_height is also h of a tracked vehicle) */
    /* tracked (paper 002) */
    double tread, track_length, s_o; /* B, l, s_o in m */
    int32_t nterrain;
    pt_terrain terrain[PT_VEHICLE_MAX_TERRAINS];
};

/* sin and cos of alpha for grade = tan(alpha), exactly. */
static inline void pt__vehicle_trig(double grade, double *s, double *c)
{
    double h = sqrt(1.0 + grade * grade);
    *s = grade / h;
    *c = 1.0 / h;
}

static inline double pt__vehicle_roll_(const pt_vehicle *v, double speed, double cos_a)
{
    return (v->roll_a + (v->roll_b + v->roll_c * speed) * speed) * cos_a + v->roll_const;
}

static inline double pt__vehicle_aero_(const pt_vehicle *v, double speed) { return v->aero_k * speed * speed; }

/* Total tractive force demand at the wheels (straight running, terrain 0):
 * the fast path for the powertrain and DP layers. */
static inline double pt__vehicle_force_(const pt_vehicle *v, double speed, double accel, double grade)
{
    double s, c;
    pt__vehicle_trig(grade, &s, &c);
    return pt__vehicle_roll_(v, speed, c) + pt__vehicle_aero_(v, speed) + v->weight * s + v->m_eq * accel;
}

/* Build a vehicle from a nested JSON value (object, built-in name or
 * {"builtin": ...}) at JSON pointer `path`: for documents that embed one. */
pt_status pt__vehicle_build_item(pt_vehicle **out, const cJSON *item, const char *path);

/* describe function for pt_check_json ("vehicle") */
pt_status pt__vehicle_describe(char *line, size_t cap, const cJSON *doc);


/* Track forces (tracked only, inputs validated except the feasibility):
 * returns PT_OK or PT_E_INFEASIBLE (with no message set: the caller writes
 * it; *why is "skid" or "rollover"); outputs always finite. radius is 0 or
 * inf for straight running, else |radius| >= B/2. */
pt_status pt__vehicle_track_(double *outer, double *inner, double *power, const pt_vehicle *v, double speed,
                            double accel, double grade, double radius, const pt_terrain *t, const char **why);

/* The force at the vehicle speed V that carries both tracks' power (paper
 * 002 eq. 2-3, track speeds V_o,i = V (1 +- B/(2R))): P / V = (F_o + F_i) +
 * (F_o - F_i) B/(2R), steering included; F_o + F_i when straight (R 0 or inf).
 * Finite at V = 0 (the limit of P/V). */
double pt__vehicle_track_drive_force_(const pt_vehicle *v, double outer, double inner, double radius);

#endif
