/**
 * @file powertrain/planetary.h
 * @brief Simple planetary gear set (sun, carrier, ring) as the speed coupler
 *        of paper 002: engine, motor and output each on one member.
 *
 * k is the ring-to-sun ratio (teeth of the ring / teeth of the sun, k > 1;
 * paper 002 Table 1: 2.546).
 *
 * Kinematics, the Willis equation (paper 002 eq. 18):
 *     w_s = w_c (1 + k) - w_r k.
 *
 * Torques, steady state without inertia (paper 002 eq. 19), sign
 * convention: this API gives *external* torques, the torque each member
 * receives from what is attached to it (engine, motor or load), positive in
 * the direction of positive speed. Equilibrium and the Willis equation give
 *     tau_s : tau_c : tau_r = 1 : -(1 + k) : k,   tau_s + tau_c + tau_r = 0,
 * and with no losses the power balance tau_s w_s + tau_c w_c + tau_r w_r = 0.
 * Paper 002 writes magnitudes with the carrier counted the other way
 * (T_s = tau_s, T_r = tau_r, T_c = -tau_c): T_s = T_r / k, T_c = T_r (1 + k)/k
 * and T_s w_s + T_r w_r = T_c w_c.
 *
 * Role queries (pt_planetary_engine_point) take the output torque t_out as
 * the torque the output member delivers to the load (tau_out = -t_out) and
 * return the engine and motor torques they must apply (their tau). The
 * efficiency eta is lumped on the output: when the output receives power
 * (t_out*w_out > 0, or = 0 with t_out >= 0) both input torques are the ideal
 * ones divided by eta, otherwise multiplied by eta, so that
 * P_engine + P_motor = P_out / eta (driving) or eta * P_out (driven). This
 * simplification ignores circulating power inside the set.
 *
 * JSON ("type": "planetary"): see docs/json.md.
 */
#ifndef POWERTRAIN_PLANETARY_H
#define POWERTRAIN_PLANETARY_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable planetary gear set. @since 0.1 */
typedef struct pt_planetary pt_planetary;

/** Member of a planetary gear set (JSON: "sun", "carrier", "ring"). @since 0.1 */
typedef enum pt_pg_member {
    PT_PG_SUN = 0,
    PT_PG_CARRIER = 1,
    PT_PG_RING = 2,
    PT_PG_MEMBER_FORCE_INT32_ = 0x7fffffff
} pt_pg_member;

/**
 * Build a planetary gear set from a JSON document.
 * @param[out] out  the new gear set, or NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA;
 *         PT_E_RANGE (k not > 1, two roles on one member, a limit not > 0;
 *         the message names the JSON pointer); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_planetary_new_from_json(pt_planetary **out, const char *json, size_t len);

/** As pt_planetary_new_from_json() for a file; PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_planetary_new_from_file(pt_planetary **out, const char *path);

/**
 * The built-in planetary gear set `name` (e.g. "planetary_paper002").
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_planetary_new_builtin(pt_planetary **out, const char *name);

/** Free a gear set; NULL is accepted. @since 0.1 */
PT_API void pt_planetary_free(pt_planetary *planetary);

/**
 * The model as JSON; it rebuilds an identical gear set.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_planetary_to_json(char *buf, size_t cap, size_t *needed, const pt_planetary *planetary);

/**
 * The member carrying each role.
 * @param[out] out_engine,out_motor,out_output  members (any may be NULL)
 * @return PT_OK; PT_E_INVALID_ARG for a NULL gear set.
 * @since 0.1
 */
PT_API pt_status pt_planetary_roles(pt_pg_member *out_engine, pt_pg_member *out_motor, pt_pg_member *out_output,
                                    const pt_planetary *planetary);

/**
 * The speed of one member from the other two (Willis, eq. 18).
 * @param[out] out_w    speed of `unknown`, rad/s
 * @param[in]  unknown  the member to solve for; its argument below is ignored
 * @param[in]  w_sun,w_carrier,w_ring  speeds, rad/s
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown member;
 *         PT_E_RANGE for a non-finite known speed (*out_w is then 0).
 * @since 0.1
 */
PT_API pt_status pt_planetary_speed(double *out_w, const pt_planetary *planetary, pt_pg_member unknown,
                                    double w_sun, double w_carrier, double w_ring);

/**
 * All three external torques from the torque on one member (ideal,
 * eq. 19; the efficiency is not applied here).
 * @param[out] out_t_sun,out_t_carrier,out_t_ring  N m
 * @param[in]  known   the member whose torque is given
 * @param[in]  torque  its external torque, N m
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown member;
 *         PT_E_RANGE for a non-finite torque (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_planetary_torques(double *out_t_sun, double *out_t_carrier, double *out_t_ring,
                                      const pt_planetary *planetary, pt_pg_member known, double torque);

/**
 * Check member speeds against the speed limits (|w| <= limit).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE naming the first
 *         member (sun, carrier, ring order) over its limit, with its role
 *         and the limit, or a non-finite speed.
 * @since 0.1
 */
PT_API pt_status pt_planetary_check_speeds(const pt_planetary *planetary, double w_sun, double w_carrier,
                                           double w_ring);

/**
 * Engine operating point from the output demand and the motor speed (what
 * paper 002's DP does: the motor speed is the control).
 * @param[out] out_w_engine  speed of the engine member, rad/s (eq. 18)
 * @param[out] out_t_engine  torque the engine applies to its member, N m
 * @param[out] out_t_motor   torque the motor applies to its member, N m
 * @param[in]  w_out, t_out  output member speed (rad/s) and the torque it
 *                           delivers to the load (N m)
 * @param[in]  w_motor       motor member speed, rad/s
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite
 *         input (outputs 0) or a member over its speed limit (outputs are
 *         computed; the message names the member and the limit).
 * @since 0.1
 */
PT_API pt_status pt_planetary_engine_point(double *out_w_engine, double *out_t_engine, double *out_t_motor,
                                           const pt_planetary *planetary, double w_out, double t_out,
                                           double w_motor);

/**
 * pt_planetary_engine_point() over a grid of n motor speeds for one output
 * demand (the DP control grid). No allocation.
 * @param[out] out_w_engine,out_t_engine,out_t_motor  n values each
 * @param[out] out_feasible  n flags, 1 if every member is within its speed
 *                           limit, else 0 (may be NULL)
 * @return PT_OK if every point is feasible; PT_E_INVALID_ARG for NULL;
 *         PT_E_RANGE for non-finite w_out/t_out (all outputs 0, flags 0) or
 *         naming the first infeasible or non-finite index (every point is
 *         still filled, a non-finite motor speed gives 0).
 * @since 0.1
 */
PT_API pt_status pt_planetary_engine_points(double *out_w_engine, double *out_t_engine, double *out_t_motor,
                                            int32_t *out_feasible, const pt_planetary *planetary, double w_out,
                                            double t_out, const double *w_motor, size_t n);

PT_END_DECLS

#endif /* POWERTRAIN_PLANETARY_H */
