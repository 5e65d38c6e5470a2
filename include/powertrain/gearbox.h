/**
 * @file powertrain/gearbox.h
 * @brief Stepped gearbox with final drive: ratios, efficiencies that depend
 *        on the direction of power flow, input inertia and a shift map.
 *
 * Gears are numbered from 1 (1st gear = the largest ratio) to
 * pt_gearbox_gear_count(). The total ratio of gear g is
 * i = ratio[g] * final_drive_ratio, input speed = i * output speed.
 * "Input" is the engine/motor side, "output" the wheel side (after the final
 * drive). Torques are those the shaft carries, positive in the direction of
 * positive speed.
 *
 * Power flow (textbook quasi-static gearbox, e.g. Guzzella & Sciarretta,
 * "Vehicle Propulsion Systems", ch. 3; paper 002 sec. 2.1.3 uses a constant
 * efficiency 0.95): when the input drives the output (output power
 * T_out*w_out > 0, or = 0 with T_out >= 0) T_in = T_out / (i * eta_fwd);
 * when the output drives the input (regenerative braking, engine braking)
 * T_in = T_out * eta_rev / i. Losses are therefore never negative. With
 * the JSON keys drag_torque_nm / drag_torque_nm_per_rad_s a no-load drag
 * torque T_0 = c0 + c1 |w_in| (opposing the rotation, 0 at rest) is added
 * at the input in both directions (the output functions subtract it first).
 *
 * A torque converter ("torque_converter") and a continuously variable
 * ratio ("cvt") are read with the gearbox and used by the powertrain's
 * operating point (conventional architecture); the per-gear queries below
 * give the gear's own ratio and losses, without the converter.
 *
 * JSON ("type": "gearbox"): see docs/json.md.
 */
#ifndef POWERTRAIN_GEARBOX_H
#define POWERTRAIN_GEARBOX_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable gearbox model. @since 0.1 */
typedef struct pt_gearbox pt_gearbox;

/**
 * Build a gearbox from a JSON document (or a built-in name, see builtin.h).
 * @param[out] out  the new gearbox, or NULL on failure
 * @param[in]  json,len  the document (need not be NUL-terminated)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA for a
 *         missing, unknown or wrongly typed key; PT_E_RANGE for a value out
 *         of range (ratios not > 0 or not strictly decreasing, efficiency not
 *         in (0, 1], shift lines without hysteresis); PT_E_NOMEM. The message
 *         names the JSON pointer.
 * @since 0.1
 */
PT_API pt_status pt_gearbox_new_from_json(pt_gearbox **out, const char *json, size_t len);

/** As pt_gearbox_new_from_json() for a file; PT_E_IO if unreadable. @since 0.1 */
PT_API pt_status pt_gearbox_new_from_file(pt_gearbox **out, const char *path);

/**
 * The built-in gearbox `name` (e.g. "gearbox_5speed_paper002").
 * @return PT_OK; PT_E_NOT_FOUND (the message lists the names); PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_gearbox_new_builtin(pt_gearbox **out, const char *name);

/** Free a gearbox; NULL is accepted. @since 0.1 */
PT_API void pt_gearbox_free(pt_gearbox *gearbox);

/**
 * The model as JSON; it rebuilds an identical gearbox.
 * @param[out] buf,cap,needed  caller buffer
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL with
 *         *needed set; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_gearbox_to_json(char *buf, size_t cap, size_t *needed, const pt_gearbox *gearbox);

/** Number of gears (>= 1); 0 for NULL. @since 0.1 */
PT_API int32_t pt_gearbox_gear_count(const pt_gearbox *gearbox);

/**
 * Total ratio of a gear: gear ratio times final drive ratio.
 * @param[out] out_ratio  input speed / output speed
 * @param[in]  gear       1 .. pt_gearbox_gear_count()
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a gear that does
 *         not exist (*out_ratio is then 0).
 * @since 0.1
 */
PT_API pt_status pt_gearbox_ratio(double *out_ratio, const pt_gearbox *gearbox, int32_t gear);

/**
 * Total efficiency of a gear (gear efficiency times final drive efficiency)
 * in each power-flow direction.
 * @param[out] out_forward  input driving the output
 * @param[out] out_reverse  output driving the input
 * @return as pt_gearbox_ratio().
 * @since 0.1
 */
PT_API pt_status pt_gearbox_efficiency(double *out_forward, double *out_reverse, const pt_gearbox *gearbox,
                                       int32_t gear);

/**
 * Rotational inertia of the gearbox in a gear, referred to the input shaft.
 * @param[out] out_inertia  kg m^2
 * @return as pt_gearbox_ratio().
 * @since 0.1
 */
PT_API pt_status pt_gearbox_inertia(double *out_inertia, const pt_gearbox *gearbox, int32_t gear);

/**
 * Input shaft speed and torque needed for an output speed and torque
 * (backward direction): w_in = i * w_out; T_in = T_out / (i * eta_fwd) when
 * the input drives, T_out * eta_rev / i when the output drives; plus the
 * drag torque where one is given.
 * @param[out] out_w_in  rad/s
 * @param[out] out_t_in  N m
 * @param[in]  gear      1 .. gear count
 * @param[in]  w_out     output (wheel side) speed, rad/s
 * @param[in]  t_out     output torque, N m
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a gear that does
 *         not exist or a non-finite input (outputs are then 0).
 * @since 0.1
 */
PT_API pt_status pt_gearbox_input(double *out_w_in, double *out_t_in, const pt_gearbox *gearbox, int32_t gear,
                                  double w_out, double t_out);

/**
 * Output speed and torque from the input shaft speed and torque (forward
 * direction): w_out = w_in / i; T_out = T_in * i * eta_fwd when the input
 * drives (T_in*w_in > 0, or = 0 with T_in >= 0), T_in * i / eta_rev
 * otherwise. The exact inverse of pt_gearbox_input().
 * @return as pt_gearbox_input().
 * @since 0.1
 */
PT_API pt_status pt_gearbox_output(double *out_w_out, double *out_t_out, const pt_gearbox *gearbox, int32_t gear,
                                   double w_in, double t_in);

/**
 * pt_gearbox_input() at n points: point k uses gear gears[k] and
 * (w_out[k], t_out[k]). No allocation; the fast path.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE naming the first
 *         bad index (a gear that does not exist or a non-finite value: that
 *         point's outputs are 0, the others are computed).
 * @since 0.1
 */
PT_API pt_status pt_gearbox_input_array(double *out_w_in, double *out_t_in, const pt_gearbox *gearbox,
                                        const int32_t *gears, const double *w_out, const double *t_out, size_t n);

/** pt_gearbox_output() at n points; statuses as pt_gearbox_input_array(). @since 0.1 */
PT_API pt_status pt_gearbox_output_array(double *out_w_out, double *out_t_out, const pt_gearbox *gearbox,
                                         const int32_t *gears, const double *w_in, const double *t_in, size_t n);

/**
 * The gear the shift map selects from the current gear, the output speed and
 * the load (accelerator position, 0..1). Upshift from gear g while the
 * output speed is above the upshift line g->g+1 at that load; otherwise
 * downshift while it is below the downshift line g->g-1. Every downshift
 * line lies below its upshift line (checked at construction), so a constant
 * speed and load never makes the gear hunt: calling again with the returned
 * gear returns the same gear. Several gears may be skipped in one call.
 * The load is clamped to the map's load axis; a negative speed is taken by
 * its magnitude.
 * @param[out] out_gear      the selected gear
 * @param[in]  current_gear  1 .. gear count
 * @param[in]  w_out         output speed, rad/s
 * @param[in]  load          accelerator position or load fraction
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a gear that does
 *         not exist or a non-finite input (*out_gear is then current_gear
 *         clamped to the gears); PT_E_UNSUPPORTED if the gearbox has no
 *         shift map.
 * @since 0.1
 */
PT_API pt_status pt_gearbox_shift(int32_t *out_gear, const pt_gearbox *gearbox, int32_t current_gear,
                                  double w_out, double load);

PT_END_DECLS

#endif /* POWERTRAIN_GEARBOX_H */
