/**
 * @file powertrain/motor.h
 * @brief Electric machine (motor/generator with its inverter): torque
 *        envelope, losses, electrical power and its inverse.
 *
 * Sign conventions: speed in rad/s and torque in N·m on the shaft;
 * mechanical power T·w > 0 is motoring, T·w < 0 is generating. Electrical
 * power is positive when drawn from the DC bus. The machine is symmetric in
 * speed: at w < 0 every limit applies to -T.
 *
 * Envelope: either from rated power, peak power, base speed and maximum
 * speed (constant torque up to the base speed, then constant power; paper
 * 000, paper 001) or from a table of continuous torque against speed, with
 * the peak curve = overtorque_factor × continuous (ADVISOR). Electrical
 * power is P_el = T·w + P_loss(w, T); with a constant efficiency this is
 * P_el = T·w/η when motoring and T·w·η when generating (paper 002 eq. 10).
 * See docs/models.md and docs/json.md.
 */
#ifndef POWERTRAIN_MOTOR_H
#define POWERTRAIN_MOTOR_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable electric machine. @since 0.1 */
typedef struct pt_motor pt_motor;

/** Which torque envelope a query uses. @since 0.1 */
typedef enum pt_motor_envelope {
    PT_MOTOR_PEAK = 0,      /**< short-term (peak) torque */
    PT_MOTOR_CONTINUOUS = 1 /**< continuous (rated) torque */
} pt_motor_envelope;

/** Bits of the per-point flags of the array queries; 0 = inside. @since 0.1 */
typedef enum pt_motor_flag {
    PT_MOTOR_FLAG_TORQUE = 1, /**< |T| beyond the envelope at that speed */
    PT_MOTOR_FLAG_SPEED = 2,  /**< |w| beyond the maximum speed */
    PT_MOTOR_FLAG_INPUT = 4   /**< speed, torque or power not finite */
} pt_motor_flag;

/** Scalar properties for pt_motor_param(). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_MOTOR_PARAM_LIST(X)                                                                            \
    X(PT_MOTOR_MAX_SPEED_RAD_S, 0, "max_speed_rad_s", "rad/s", "maximum speed")                           \
    X(PT_MOTOR_PEAK_TORQUE_NM, 1, "peak_torque_nm", "N.m", "largest peak motoring torque (at low speed)") \
    X(PT_MOTOR_CONT_TORQUE_NM, 2, "continuous_torque_nm", "N.m", "largest continuous motoring torque")    \
    X(PT_MOTOR_PEAK_POWER_W, 3, "peak_power_w", "W", "largest T·w on the peak envelope")                  \
    X(PT_MOTOR_CONT_POWER_W, 4, "continuous_power_w", "W", "largest T·w on the continuous envelope")      \
    X(PT_MOTOR_INERTIA_KG_M2, 5, "inertia_kg_m2", "kg.m2", "rotor inertia J")                             \
    X(PT_MOTOR_TIME_CONSTANT_S, 6, "time_constant_s", "s", "first-order torque lag time constant")        \
    X(PT_MOTOR_MASS_KG, 7, "mass_kg", "kg", "mass (motor + inverter)")

/** The enum of PT_MOTOR_PARAM_LIST. @since 0.1 */
typedef enum pt_motor_param_id {
#define PT_MOTOR_PARAM_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_MOTOR_PARAM_LIST(PT_MOTOR_PARAM_LIST_ENUM_)
#undef PT_MOTOR_PARAM_LIST_ENUM_
} pt_motor_param_id;

/**
 * Build a motor from a JSON document of "type": "motor" (docs/json.md).
 * @param[out] out  the new motor, or NULL on failure
 * @param[in]  json,len  the document (need not be NUL-terminated)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA (missing,
 *         unknown or mistyped key); PT_E_RANGE (value out of range, curve not
 *         starting at zero speed, map not covering the envelope); PT_E_NOT_FOUND
 *         (unknown built-in name); PT_E_LIMIT (document or array beyond the
 *         library's size limits); PT_E_NOMEM. The message names the JSON pointer.
 * @since 0.1
 */
PT_API pt_status pt_motor_new_from_json(pt_motor **out, const char *json, size_t len);

/**
 * Build a motor from a JSON file.
 * @param[out] out   the new motor, or NULL on failure
 * @param[in]  path  file name
 * @return as pt_motor_new_from_json(), and PT_E_IO if the file cannot be read;
 *         the message starts with the path.
 * @since 0.1
 */
PT_API pt_status pt_motor_new_from_file(pt_motor **out, const char *path);

/**
 * Build a built-in motor by name, e.g. "motor_pm25_mannesmann_sachs".
 * @param[out] out   the new motor, or NULL on failure
 * @param[in]  name  built-in name
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_NOT_FOUND (the message lists
 *         the built-in motors); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_motor_new_builtin(pt_motor **out, const char *name);

/**
 * Write the motor as JSON; building from it gives an identical motor.
 * @param[out] buf,cap,needed  caller buffer; *needed = size with the NUL
 * @param[in]  motor  the motor
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_motor_to_json(char *buf, size_t cap, size_t *needed, const pt_motor *motor);

/** Free a motor; NULL is accepted. @since 0.1 */
PT_API void pt_motor_free(pt_motor *motor);

/**
 * A new motor scaled from `motor`: torques × torque_factor (paper 002:
 * linear torque scaling; the efficiency map is kept at normalised torque,
 * so losses scale by the same factor; inertia and mass × torque_factor),
 * speeds × speed_factor (efficiency kept at normalised speed; powers scale
 * by both factors). The same as the JSON keys "torque_factor"/"speed_factor".
 * @param[out] out  the new motor, or NULL on failure
 * @param[in]  motor  the original (unchanged)
 * @param[in]  torque_factor,speed_factor  finite numbers > 0
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a factor that is
 *         not finite and > 0; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_motor_scale(pt_motor **out, const pt_motor *motor, double torque_factor,
                                double speed_factor);

/**
 * A scalar property.
 * @param[out] out    the value
 * @param[in]  motor  the motor
 * @param[in]  which  a ::pt_motor_param_id
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown id.
 * @since 0.1
 */
PT_API pt_status pt_motor_param(double *out, const pt_motor *motor, pt_motor_param_id which);

/**
 * Largest motoring torque (>= 0) at a speed: the torque magnitude available
 * with T·w >= 0 (for w < 0 the torque itself is -out).
 * @param[out] out    torque, N·m; 0 beyond the maximum speed
 * @param[in]  speed_rad_s  speed
 * @param[in]  envelope     PT_MOTOR_PEAK or PT_MOTOR_CONTINUOUS
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown envelope;
 *         PT_E_RANGE for |speed| > maximum speed or a non-finite speed
 *         (*out = 0).
 * @since 0.1
 */
PT_API pt_status pt_motor_max_torque(double *out, const pt_motor *motor, double speed_rad_s,
                                     pt_motor_envelope envelope);

/**
 * Largest generating torque at a speed, as a number <= 0 (the most negative
 * torque allowed for w >= 0; for w < 0 the limit applies to -T).
 * @return as pt_motor_max_torque().
 * @since 0.1
 */
PT_API pt_status pt_motor_min_torque(double *out, const pt_motor *motor, double speed_rad_s,
                                     pt_motor_envelope envelope);

/**
 * pt_motor_max_torque() and pt_motor_min_torque() at n speeds.
 * @param[out] out_max  n motoring limits (>= 0), or NULL
 * @param[out] out_min  n generating limits (<= 0), or NULL
 * @return PT_OK; PT_E_INVALID_ARG for NULL (speeds, or both outputs) or an
 *         unknown envelope; PT_E_RANGE naming the first speed beyond the
 *         maximum (those points give 0; all outputs are written).
 * @since 0.1
 */
PT_API pt_status pt_motor_torque_limits_array(double *out_max, double *out_min, const pt_motor *motor,
                                              const double *speed_rad_s, size_t n,
                                              pt_motor_envelope envelope);

/**
 * Efficiency at (speed, torque): P_mech/P_el when motoring, P_el/P_mech
 * when generating; 0 where T·w = 0. When generating at low torque the losses
 * can exceed the mechanical power, giving an efficiency <= 0 (the machine
 * then draws power although braking). Points outside the envelope use the
 * efficiency map clamped to its edges.
 * @param[out] out  efficiency (fraction)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite input
 *         (*out = 0).
 * @since 0.1
 */
PT_API pt_status pt_motor_efficiency(double *out, const pt_motor *motor, double speed_rad_s, double torque_nm);

/**
 * pt_motor_efficiency() at n points.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE naming the first
 *         non-finite point (its output is 0; all outputs are written).
 * @since 0.1
 */
PT_API pt_status pt_motor_efficiency_array(double *out, const pt_motor *motor, const double *speed_rad_s,
                                           const double *torque_nm, size_t n);

/**
 * Electrical power at (speed, torque): P_el = T·w + P_loss (paper 002 eq. 10).
 * @param[out] out  power drawn from the DC bus, W (negative when charging);
 *                  always finite: a point outside the envelope is evaluated
 *                  with the loss map clamped to its edges, a non-finite
 *                  input gives 0
 * @param[in]  envelope  the envelope the point is checked against
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown envelope;
 *         PT_E_RANGE for |speed| > maximum speed or a non-finite input;
 *         PT_E_INFEASIBLE for a torque beyond the envelope at that speed (the
 *         message gives the limit).
 * @since 0.1
 */
PT_API pt_status pt_motor_electric_power(double *out, const pt_motor *motor, double speed_rad_s,
                                         double torque_nm, pt_motor_envelope envelope);

/**
 * pt_motor_electric_power() at n points: the fast path (no allocation).
 * @param[out] out_power  n powers, W (always finite)
 * @param[out] out_flags  n ::pt_motor_flag bit sets, or NULL
 * @return PT_OK if every point is inside; otherwise the status of the first
 *         point outside (PT_E_RANGE or PT_E_INFEASIBLE, message naming its
 *         index); every output is written either way. PT_E_INVALID_ARG for
 *         NULL or an unknown envelope.
 * @since 0.1
 */
PT_API pt_status pt_motor_electric_power_array(double *out_power, int32_t *out_flags, const pt_motor *motor,
                                               const double *speed_rad_s, const double *torque_nm, size_t n,
                                               pt_motor_envelope envelope);

/**
 * Inverse of pt_motor_electric_power(): the shaft torque that draws
 * power_w from the bus at a speed, inside the envelope. P_el(T) is
 * piecewise linear in T at a fixed speed, so the answer is exact; the
 * first solution going out from T = 0 is returned (P_el can fall again at
 * large generating torque where losses grow faster than the power absorbed).
 * @param[out] out  torque, N·m; when infeasible, the envelope torque on the
 *                  side of the request
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown envelope;
 *         PT_E_RANGE for |speed| > maximum speed or a non-finite input;
 *         PT_E_INFEASIBLE when no torque in the envelope gives that power (the
 *         message gives the reachable power).
 * @since 0.1
 */
PT_API pt_status pt_motor_torque_from_power(double *out, const pt_motor *motor, double speed_rad_s,
                                            double power_w, pt_motor_envelope envelope);

/**
 * pt_motor_torque_from_power() at n points.
 * @param[out] out_torque  n torques
 * @param[out] out_flags   n ::pt_motor_flag bit sets (PT_MOTOR_FLAG_TORQUE:
 *                         power not reachable), or NULL
 * @return PT_OK, or the status of the first failing point (message naming
 *         its index); every output is written. PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_motor_torque_from_power_array(double *out_torque, int32_t *out_flags, const pt_motor *motor,
                                                  const double *speed_rad_s, const double *power_w, size_t n,
                                                  pt_motor_envelope envelope);

/**
 * Torque to accelerate the rotor: T = J·dw/dt (paper 002 eq. 9).
 * @param[out] out  torque, N·m
 * @param[in]  accel_rad_s2  angular acceleration
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite input.
 * @since 0.1
 */
PT_API pt_status pt_motor_inertia_torque(double *out, const pt_motor *motor, double accel_rad_s2);

/**
 * First-order torque lag (paper 001): the torque after dt when the command
 * is held, T + (T_cmd - T)(1 - exp(-dt/tau)); T_cmd itself when tau = 0.
 * @param[out] out  torque after dt, N·m
 * @param[in]  torque_nm      present torque
 * @param[in]  command_nm     commanded torque
 * @param[in]  dt_s           time step, >= 0
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite input
 *         or dt < 0.
 * @since 0.1
 */
PT_API pt_status pt_motor_torque_response(double *out, const pt_motor *motor, double torque_nm,
                                          double command_nm, double dt_s);

PT_END_DECLS

#endif /* POWERTRAIN_MOTOR_H */
