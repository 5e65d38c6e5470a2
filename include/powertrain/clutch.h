/**
 * @file powertrain/clutch.h
 * @brief Dry friction clutch (the engine clutch of paper 001's TMED): open,
 *        slipping or locked, Coulomb friction with a torque capacity.
 *
 * Model (textbook dry clutch with Coulomb friction, e.g. Guzzella &
 * Sciarretta, "Vehicle Propulsion Systems", sec. 4.1; the stick/slip switch
 * with a zero-slip band is Karnopp's, J. Dyn. Sys. Meas. Control 107 (1985)):
 * - open: no torque;
 * - slipping (slip = w_in - w_out != 0): the friction torque is
 *   T = capacity * engagement * sign(slip), whatever the input torque;
 * - locked (both sides turn together): the clutch passes the input torque T
 *   = T_in as long as |T_in| <= capacity * engagement, otherwise it breaks
 *   loose and slips with T = capacity * engagement * sign(T_in).
 * A slipping clutch whose |slip| is within lock_slip_rad_s sticks (becomes
 * locked) when the input torque is within the capacity.
 * The output side receives eta * T when power flows from input to output
 * (T * w_out >= 0) and T / eta otherwise (paper 001 eq. 1: eta_c T_ci - T_co
 * = J_c dw_c/dt), so the efficiency loss is never negative. The friction
 * (slip) loss is T * slip >= 0.
 *
 * JSON ("type": "clutch"): see docs/json.md.
 */
#ifndef POWERTRAIN_CLUTCH_H
#define POWERTRAIN_CLUTCH_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable clutch model. @since 0.1 */
typedef struct pt_clutch pt_clutch;

/** Engagement state of a clutch. @since 0.1 */
typedef enum pt_clutch_state {
    PT_CLUTCH_OPEN = 0,     /**< disengaged: no torque */
    PT_CLUTCH_SLIPPING = 1, /**< engaged with slip: Coulomb friction torque */
    PT_CLUTCH_LOCKED = 2,   /**< engaged without slip: passes the input torque */
    PT_CLUTCH_STATE_FORCE_INT32_ = 0x7fffffff
} pt_clutch_state;

/**
 * Build a clutch from a JSON document.
 * @param[out] out  the new clutch, or NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA;
 *         PT_E_RANGE (the message names the JSON pointer); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_clutch_new_from_json(pt_clutch **out, const char *json, size_t len);

/** As pt_clutch_new_from_json() for a file; PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_clutch_new_from_file(pt_clutch **out, const char *path);

/**
 * The built-in clutch `name`.
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_clutch_new_builtin(pt_clutch **out, const char *name);

/** Free a clutch; NULL is accepted. @since 0.1 */
PT_API void pt_clutch_free(pt_clutch *clutch);

/**
 * The model as JSON; it rebuilds an identical clutch.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_clutch_to_json(char *buf, size_t cap, size_t *needed, const pt_clutch *clutch);

/**
 * Torque capacity (fully engaged) and inertia.
 * @param[out] out_capacity_nm  N m
 * @param[out] out_inertia      kg m^2 (may be NULL)
 * @return PT_OK; PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_clutch_capacity(double *out_capacity_nm, double *out_inertia, const pt_clutch *clutch);

/**
 * Torque through the clutch in a state (the model above).
 * @param[out] out_t_friction  torque the clutch takes from the input shaft
 *                             (T_ci of paper 001), N m
 * @param[out] out_t_out       torque delivered to the output shaft (T_co
 *                             without the clutch inertia term), N m
 * @param[out] out_state       the resulting state: a locked clutch whose
 *                             capacity is exceeded reports SLIPPING, a
 *                             slipping clutch that sticks reports LOCKED
 * @param[in]  state           the state before the call (commanded)
 * @param[in]  engagement      actuator engagement fraction, 0..1 (scales
 *                             the capacity; ignored when open)
 * @param[in]  t_in            torque offered by the input side, N m
 * @param[in]  w_in,w_out      input and output speeds, rad/s
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown state; PT_E_RANGE
 *         for an engagement outside [0, 1] or a non-finite value (outputs
 *         are then 0 and *out_state OPEN).
 * @since 0.1
 */
PT_API pt_status pt_clutch_torque(double *out_t_friction, double *out_t_out, pt_clutch_state *out_state,
                                  const pt_clutch *clutch, pt_clutch_state state, double engagement, double t_in,
                                  double w_in, double w_out);

/**
 * Friction loss rate of a slipping clutch: P = T * slip, where slip =
 * w_in - w_out (0 when locked or open).
 * @param[out] out_power_w  W, >= 0
 * @param[in]  t_friction   friction torque from pt_clutch_torque(), N m
 * @param[in]  slip         w_in - w_out, rad/s
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite
 *         value or a torque acting against the slip (T * slip < 0, which
 *         Coulomb friction cannot do; *out_power_w is then 0).
 * @since 0.1
 */
PT_API pt_status pt_clutch_slip_loss(double *out_power_w, const pt_clutch *clutch, double t_friction, double slip);

PT_END_DECLS

#endif /* POWERTRAIN_CLUTCH_H */
