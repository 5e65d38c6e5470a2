/**
 * @file powertrain/coupler.h
 * @brief Torque coupler of a parallel hybrid (paper 000): two inputs (1:
 *        engine, 2: motor) geared to one output shaft.
 *
 * Paper 000: T3 = S1*T1 + S2*T2 and w3 = w1/S1 = w2/S2, so that with no
 * losses T3*w3 = T1*w1 + T2*w2. Each input path k has an efficiency eta_k:
 * the path delivers S_k*eta_k*T_k to the output when input k drives (its
 * power T_k*w_k > 0, or = 0 with T_k >= 0) and S_k*T_k/eta_k when the output
 * drives input k (the motor recovering energy), so losses are never negative.
 * With both paths driving and eta_1 = eta_2 = eta: T3*w3 = eta*(T1*w1 + T2*w2).
 *
 * JSON ("type": "torque_coupler"): see docs/json.md.
 */
#ifndef POWERTRAIN_COUPLER_H
#define POWERTRAIN_COUPLER_H

#include <stddef.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable torque coupler. @since 0.1 */
typedef struct pt_coupler pt_coupler;

/**
 * Build a torque coupler from a JSON document.
 * @param[out] out  the new coupler, or NULL on failure
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA;
 *         PT_E_RANGE (the message names the JSON pointer); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_coupler_new_from_json(pt_coupler **out, const char *json, size_t len);

/** As pt_coupler_new_from_json() for a file; PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_coupler_new_from_file(pt_coupler **out, const char *path);

/**
 * The built-in coupler `name`.
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_coupler_new_builtin(pt_coupler **out, const char *name);

/** Free a coupler; NULL is accepted. @since 0.1 */
PT_API void pt_coupler_free(pt_coupler *coupler);

/**
 * The model as JSON; it rebuilds an identical coupler.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_coupler_to_json(char *buf, size_t cap, size_t *needed, const pt_coupler *coupler);

/**
 * Output torque and speed from the two inputs (forward direction).
 * @param[out] out_t3  output torque, N m
 * @param[out] out_w3  output speed w1/S1, rad/s
 * @param[in]  t1,w1   input 1 torque (N m) and speed (rad/s)
 * @param[in]  t2,w2   input 2 torque and speed
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite
 *         value; PT_E_INFEASIBLE when w1/S1 and w2/S2 differ by more than
 *         1e-9 of the larger (plus 1e-12 rad/s): the shafts are rigidly
 *         geared (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_coupler_output(double *out_t3, double *out_w3, const pt_coupler *coupler, double t1, double w1,
                                   double t2, double w2);

/**
 * Input speeds from the output speed: w1 = S1*w3, w2 = S2*w3.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite w3
 *         (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_coupler_input_speeds(double *out_w1, double *out_w2, const pt_coupler *coupler, double w3);

/**
 * Input torques that deliver the output torque t3 at speed w3 when the
 * share `share2` of t3 comes through input 2: path 2 delivers share2*t3,
 * path 1 (1 - share2)*t3 (share2 may lie outside [0, 1]: share2 > 1 means
 * input 1 absorbs torque, share2 < 0 input 2 does).
 * @param[out] out_t1,out_t2  input torques, N m
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite
 *         value (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_coupler_split(double *out_t1, double *out_t2, const pt_coupler *coupler, double t3, double w3,
                                  double share2);

/**
 * Input 1 torque that, with input 2 giving t2, delivers t3 at speed w3.
 * @param[out] out_t1  N m
 * @return as pt_coupler_split().
 * @since 0.1
 */
PT_API pt_status pt_coupler_split_t2(double *out_t1, const pt_coupler *coupler, double t3, double w3, double t2);

/**
 * pt_coupler_split() for one output demand and n shares (the control grid
 * of a DP over the torque split). No allocation.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for non-finite t3 or
 *         w3 (all outputs 0) or a non-finite share (naming the first index;
 *         that point's outputs are 0).
 * @since 0.1
 */
PT_API pt_status pt_coupler_split_array(double *out_t1, double *out_t2, const pt_coupler *coupler, double t3,
                                        double w3, const double *share2, size_t n);

PT_END_DECLS

#endif /* POWERTRAIN_COUPLER_H */
