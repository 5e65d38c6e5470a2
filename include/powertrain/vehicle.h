/**
 * @file powertrain/vehicle.h
 * @brief The vehicle body: road load, inertial force, adhesion limit, dynamic
 *        factor (wheeled), and the inner/outer track forces of a tracked
 *        vehicle with turning (paper 002 eq. 2-3).
 *
 * A vehicle is built from a JSON document `{"type": "vehicle", "body":
 * "wheeled" | "tracked", ...}` (keys in docs/json.md, equations in
 * docs/models.md). Conventions of every query:
 *
 * - **speed** in m/s, finite and >= 0 (reverse driving is not modelled);
 * - **acceleration** in m/s^2, any finite value;
 * - **grade** as a fraction, grade = tan(alpha) (0.1 is a 10 % grade, rising
 *   5.71 degrees); it is converted exactly: sin(alpha) = grade/sqrt(1+grade^2),
 *   cos(alpha) = 1/sqrt(1+grade^2); any finite value;
 * - forces in N at the wheels (or sprockets), positive when they oppose the
 *   motion; power in W.
 *
 * The inertial force uses the vehicle's equivalent mass: either
 * `rotating_mass_factor` * mass (the factor then covers every rotating part,
 * engine and motor included), or mass + (wheel + driveline inertia)/r^2. In
 * the second form the powertrain layer adds the engine and motor inertias
 * reflected through its gears; pt_vehicle_equivalent_mass() gives the mass
 * including such an extra inertia.
 *
 * A tracked vehicle answers the wheeled queries too, for straight running on
 * its first terrain (terrain id 0).
 */
#ifndef POWERTRAIN_VEHICLE_H
#define POWERTRAIN_VEHICLE_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable vehicle body. @since 0.1 */
typedef struct pt_vehicle pt_vehicle;

/** The kind of running gear. @since 0.1 */
typedef enum pt_vehicle_body {
    PT_VEHICLE_WHEELED = 0, /**< wheels, `"body": "wheeled"` (default) */
    PT_VEHICLE_TRACKED = 1  /**< two tracks, skid steered, `"body": "tracked"` */
} pt_vehicle_body;

/**
 * Build a vehicle from a JSON document (text of len bytes).
 * @param[out] out  the new vehicle, or NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer; PT_E_PARSE for bad
 *         JSON; PT_E_SCHEMA for a missing, unknown or wrongly typed key, or
 *         road-load keys of both forms (coast-down and Cd/A/f); PT_E_RANGE for
 *         a value out of its range; PT_E_NOT_FOUND for an unknown built-in
 *         name; PT_E_NOMEM. The message names the JSON pointer.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_new_from_json(pt_vehicle **out, const char *json, size_t len);

/**
 * Build a vehicle from a JSON file.
 * @return as pt_vehicle_new_from_json(), and PT_E_IO or PT_E_LIMIT when the
 *         file cannot be read; the message starts with the path.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_new_from_file(pt_vehicle **out, const char *path);

/** Free a vehicle; NULL is accepted. @since 0.1 */
PT_API void pt_vehicle_free(pt_vehicle *vehicle);

/**
 * Write the vehicle as a JSON document that rebuilds an identical vehicle
 * (every key written, defaults included).
 * @param[out] buf     caller buffer of cap bytes (may be NULL if cap is 0)
 * @param[out] needed  bytes needed including the NUL (may be NULL)
 * @return PT_OK; PT_E_BUFFER_TOO_SMALL with *needed set; PT_E_INVALID_ARG
 *         for a NULL vehicle; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_to_json(char *buf, size_t cap, size_t *needed, const pt_vehicle *vehicle);

/**
 * The kind of running gear.
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_get_body(pt_vehicle_body *out, const pt_vehicle *vehicle);

/**
 * Properties of a vehicle, pt_vehicle_param_of() (by id) and
 * pt_vehicle_param() (by name): X(ENUM, value, "name", "unit", "doc"),
 * family PT_FAMILY_VEHICLE_PARAM (powertrain/param.h).
 * @since 0.1
 */
#define PT_VEHICLE_PARAM_LIST(X)                                                                            \
    X(PT_VEHICLE_MASS_KG, 0, "mass_kg", "kg", "test mass")                                                  \
    X(PT_VEHICLE_EQUIVALENT_MASS_KG, 1, "equivalent_mass_kg", "kg",                                         \
      "mass in the inertial force, the wheels' and driveline's inertia included")                           \
    X(PT_VEHICLE_DRIVE_RADIUS_M, 2, "drive_radius_m", "m", "wheel or sprocket radius")                      \
    X(PT_VEHICLE_GRADE, 3, "grade", "", "the default road grade, tan(alpha)")                               \
    X(PT_VEHICLE_ADHESION_COEFFICIENT, 4, "adhesion_coefficient", "", "tyre-road adhesion")                 \
    X(PT_VEHICLE_AERO_N_S2_M2, 5, "aero_n_s2_m2", "N.s2/m2", "F_aero / v^2")                                \
    X(PT_VEHICLE_ROLL_A_N, 6, "roll_a_n", "N", "rolling resistance on the flat a + b v + c v^2: a")         \
    X(PT_VEHICLE_ROLL_B_N_S_M, 7, "roll_b_n_s_m", "N.s/m", "b (terrain 0 for a tracked vehicle)")           \
    X(PT_VEHICLE_ROLL_C_N_S2_M2, 8, "roll_c_n_s2_m2", "N.s2/m2", "c")                                       \
    X(PT_VEHICLE_TERRAIN_COUNT, 9, "terrain_count", "", "terrains of a tracked vehicle (0 for a wheeled one)")

/** The enum of PT_VEHICLE_PARAM_LIST. @since 0.1 */
typedef enum pt_vehicle_param_id {
#define PT_VEHICLE_PARAM_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_VEHICLE_PARAM_LIST(PT_VEHICLE_PARAM_LIST_ENUM_)
#undef PT_VEHICLE_PARAM_LIST_ENUM_
    PT_VEHICLE_PARAM_COUNT = 10
} pt_vehicle_param_id;

/**
 * A property of the vehicle by id (PT_VEHICLE_PARAM_LIST).
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer or an unknown id.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_param_of(double *out, const pt_vehicle *vehicle, pt_vehicle_param_id which);

/**
 * The same by its name in PT_VEHICLE_PARAM_LIST ("mass_kg",
 * "equivalent_mass_kg", "drive_radius_m", "grade", "adhesion_coefficient",
 * "aero_n_s2_m2", "roll_a_n", "roll_b_n_s_m", "roll_c_n_s2_m2",
 * "terrain_count").
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer; PT_E_NOT_FOUND for an
 *         unknown name (the message lists the names).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_param(double *out, const pt_vehicle *vehicle, const char *name);

/**
 * The mass that multiplies the acceleration in the inertial force, with an
 * extra rotating inertia reflected to the wheel (or sprocket) axle added:
 * m_eq + extra / r^2. The powertrain layer passes the sum of J * i^2 of its
 * engine, motor and gears (i = speed ratio from that part to the wheel).
 * @param[in] extra_inertia_kg_m2  >= 0, reflected to the wheel axle
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer; PT_E_RANGE for a
 *         negative or non-finite extra inertia; PT_E_UNSUPPORTED for an
 *         extra inertia > 0 when the vehicle gives `rotating_mass_factor`
 *         (which already includes every rotating part).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_equivalent_mass(double *out_kg, const pt_vehicle *vehicle, double extra_inertia_kg_m2);

/**
 * The four parts of the road load at one point: rolling resistance
 * F_roll = (a + b v + c v^2) cos(alpha), aerodynamic drag F_aero = k v^2,
 * grade resistance F_grade = m g sin(alpha) and inertial force
 * F_inertia = m_eq * acceleration (docs/models.md). Any output may be NULL.
 * @return PT_OK; PT_E_INVALID_ARG for a NULL vehicle; PT_E_RANGE for a
 *         negative or non-finite speed or a non-finite acceleration or
 *         grade (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_forces(double *out_roll_n, double *out_aero_n, double *out_grade_n,
                                   double *out_inertia_n, const pt_vehicle *vehicle, double speed_m_s,
                                   double accel_m_s2, double grade);

/**
 * pt_vehicle_forces() at n points. Any output may be NULL; acceleration NULL
 * means 0 everywhere; grade NULL means the vehicle's default grade.
 * @return as pt_vehicle_forces(), and PT_E_INVALID_ARG for a NULL speed
 *         array with n > 0 (or, for the functions with one output, a NULL
 *         output); on PT_E_RANGE the message names the first bad index and
 *         the outputs at bad points are 0 (the other points are computed).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_forces_array(double *out_roll_n, double *out_aero_n, double *out_grade_n,
                                         double *out_inertia_n, const pt_vehicle *vehicle,
                                         const double *speed_m_s, const double *accel_m_s2,
                                         const double *grade, size_t n);

/**
 * Total tractive force demand at the wheels, F = F_roll + F_aero + F_grade +
 * F_inertia, and the power demand F * speed. Any output may be NULL.
 * @return as pt_vehicle_forces().
 * @since 0.1
 */
PT_API pt_status pt_vehicle_tractive_force(double *out_force_n, double *out_power_w, const pt_vehicle *vehicle,
                                           double speed_m_s, double accel_m_s2, double grade);

/**
 * pt_vehicle_tractive_force() at n points: the fast path (no allocation).
 * Acceleration NULL means 0; grade NULL means the default grade.
 * @return as pt_vehicle_forces_array().
 * @since 0.1
 */
PT_API pt_status pt_vehicle_tractive_force_array(double *out_force_n, double *out_power_w,
                                                 const pt_vehicle *vehicle, const double *speed_m_s,
                                                 const double *accel_m_s2, const double *grade, size_t n);

/**
 * The largest tractive force the tyre-road (track-ground) adhesion allows:
 * phi * (normal load on the driven wheels). Without load transfer it is
 * phi * x * m g cos(alpha) with x the driven-axle load share (paper 000's
 * phi m g b/L); with `cg_height_m` and `wheelbase_m` the load transfer of
 * Wong (Theory of Ground Vehicles, ch. 3) is included. It depends on speed
 * only through the rolling resistance coefficient in the load transfer.
 * @return as pt_vehicle_forces() (there is no acceleration).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_max_tractive_force(double *out_force_n, const pt_vehicle *vehicle, double speed_m_s,
                                               double grade);

/**
 * pt_vehicle_max_tractive_force() at n points; grade NULL means the default.
 * @return as pt_vehicle_forces_array().
 * @since 0.1
 */
PT_API pt_status pt_vehicle_max_tractive_force_array(double *out_force_n, const pt_vehicle *vehicle,
                                                     const double *speed_m_s, const double *grade, size_t n);

/**
 * The dynamic factor D = (F_t - F_aero) / (m g) of paper 000 for a tractive
 * force F_t at a speed.
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer; PT_E_RANGE for a
 *         negative or non-finite speed or a non-finite force (*out is 0).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_dynamic_factor(double *out_d, const pt_vehicle *vehicle, double speed_m_s,
                                           double tractive_force_n);

/**
 * pt_vehicle_dynamic_factor() at n points.
 * @return as pt_vehicle_forces_array().
 * @since 0.1
 */
PT_API pt_status pt_vehicle_dynamic_factor_array(double *out_d, const pt_vehicle *vehicle, const double *speed_m_s,
                                                 const double *tractive_force_n, size_t n);

/**
 * The id of a tracked vehicle's terrain by its name (ids are the positions
 * in the `terrains` array, from 0).
 * @return PT_OK; PT_E_INVALID_ARG for a NULL pointer; PT_E_UNSUPPORTED for
 *         a wheeled vehicle; PT_E_NOT_FOUND for an unknown name (the message
 *         lists the names).
 * @since 0.1
 */
PT_API pt_status pt_vehicle_terrain_id(int32_t *out, const pt_vehicle *vehicle, const char *name);

/**
 * Forces on the outer and inner tracks of a tracked vehicle (paper 002
 * eq. 2-3, in the dimensionally consistent form of docs/models.md), their
 * sum and the sprocket power F_o v_o + F_i v_i with the track speeds
 * v_o,i = v (1 +- B/(2R)). Any output may be NULL.
 * @param[in] radius_m  turning radius of the vehicle's centre; 0 or
 *            +-INFINITY is straight running; otherwise |R| >= B/2 (the sign,
 *            the turning direction, does not change the forces).
 * @param[in] terrain   terrain id (0 = the first terrain of the document)
 * @return PT_OK; PT_E_INVALID_ARG for a NULL vehicle or an unknown terrain
 *         id; PT_E_UNSUPPORTED for a wheeled vehicle; PT_E_RANGE for a bad
 *         speed, acceleration or grade, a non-finite radius or
 *         0 < |R| < B/2 (outputs 0); PT_E_INFEASIBLE when the turn cannot be
 *         driven: the lateral acceleration v^2/R exceeds mu_max g (the
 *         vehicle skids) or the inner track would lift (rollover) - the
 *         outputs are then finite, computed with the inner track load and
 *         the lateral-resistance factor clamped at 0.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_track_forces(double *out_outer_n, double *out_inner_n, double *out_sum_n,
                                         double *out_power_w, const pt_vehicle *vehicle, double speed_m_s,
                                         double accel_m_s2, double grade, double radius_m, int32_t terrain);

/**
 * pt_vehicle_track_forces() at n points: acceleration NULL means 0, grade
 * NULL the default grade, radius NULL straight running, terrain NULL
 * terrain 0 everywhere (the drive-cycle layer passes one terrain id per step).
 * @return as pt_vehicle_track_forces(); the first failing index is reported
 *         and the other points are still computed.
 * @since 0.1
 */
PT_API pt_status pt_vehicle_track_forces_array(double *out_outer_n, double *out_inner_n, double *out_sum_n,
                                               double *out_power_w, const pt_vehicle *vehicle,
                                               const double *speed_m_s, const double *accel_m_s2,
                                               const double *grade, const double *radius_m,
                                               const int32_t *terrain, size_t n);

PT_END_DECLS

#endif /* POWERTRAIN_VEHICLE_H */
