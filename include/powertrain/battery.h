/**
 * @file powertrain/battery.h
 * @brief Battery pack as an internal-resistance (Rint) equivalent circuit.
 *
 * Open-circuit voltage Voc(SOC) in series with a resistance R(SOC) (one for
 * discharge, one for charge), paper 002 eq. 11-13. Sign convention: current
 * and terminal power are positive when discharging. The JSON gives module
 * values; the pack has modules_in_series × strings_in_parallel modules:
 * Voc, voltage limits × series; R × series / parallel; capacity and current
 * limits × parallel; power limits × series × parallel.
 * SOC is a fraction in [0, 1]. See docs/models.md and docs/json.md.
 */
#ifndef POWERTRAIN_BATTERY_H
#define POWERTRAIN_BATTERY_H

#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/param.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** Opaque, immutable battery pack. @since 0.1 */
typedef struct pt_battery pt_battery;

/** Bits of the per-point flags of pt_battery_current_array(); 0 = fine. @since 0.1 */
typedef enum pt_battery_flag {
    PT_BATTERY_FLAG_POWER = 1, /**< discharge power beyond Voc^2/(4R): no current gives it */
    PT_BATTERY_FLAG_LIMIT = 2, /**< current, voltage or power limit exceeded */
    PT_BATTERY_FLAG_SOC = 4,   /**< SOC outside [0, 1] (evaluated at the nearest edge) */
    PT_BATTERY_FLAG_INPUT = 8  /**< an input is not finite */
} pt_battery_flag;

/** Scalar properties for pt_battery_param() (pack values). X(ENUM, value, "name", "unit", "doc"). @since 0.1 */
#define PT_BATTERY_PARAM_LIST(X)                                                                        \
    X(PT_BATTERY_CAPACITY_AH, 0, "capacity_ah", "A.h", "pack capacity")                                 \
    X(PT_BATTERY_COULOMBIC_EFFICIENCY, 1, "coulombic_efficiency", "", "charge efficiency (eq. 13)")     \
    X(PT_BATTERY_SOC_MIN, 2, "soc_min", "", "lower operating SOC")                                      \
    X(PT_BATTERY_SOC_MAX, 3, "soc_max", "", "upper operating SOC")                                      \
    X(PT_BATTERY_MIN_VOLTAGE_V, 4, "min_voltage_v", "V", "lowest terminal voltage")                     \
    X(PT_BATTERY_MAX_VOLTAGE_V, 5, "max_voltage_v", "V", "highest terminal voltage")                    \
    X(PT_BATTERY_MAX_DISCHARGE_CURRENT_A, 6, "max_discharge_current_a", "A",                            \
      "PT_E_NOT_FOUND when not set")                                                                    \
    X(PT_BATTERY_MAX_CHARGE_CURRENT_A, 7, "max_charge_current_a", "A", "PT_E_NOT_FOUND when not set")   \
    X(PT_BATTERY_MAX_DISCHARGE_POWER_W, 8, "max_discharge_power_w", "W", "PT_E_NOT_FOUND when not set") \
    X(PT_BATTERY_MAX_CHARGE_POWER_W, 9, "max_charge_power_w", "W", "PT_E_NOT_FOUND when not set")       \
    X(PT_BATTERY_MODULES_IN_SERIES, 10, "modules_in_series", "", "modules_in_series")                   \
    X(PT_BATTERY_STRINGS_IN_PARALLEL, 11, "strings_in_parallel", "", "strings_in_parallel")             \
    X(PT_BATTERY_MASS_KG, 12, "mass_kg", "kg", "module mass × module count")                            \
    X(PT_BATTERY_ENERGY_J, 13, "energy_j", "J", "open-circuit energy from SOC 0 to 1")

/** The enum of PT_BATTERY_PARAM_LIST. @since 0.1 */
typedef enum pt_battery_param_id {
#define PT_BATTERY_PARAM_LIST_ENUM_(e, v, name, unit, doc) e = v,
    PT_BATTERY_PARAM_LIST(PT_BATTERY_PARAM_LIST_ENUM_)
#undef PT_BATTERY_PARAM_LIST_ENUM_
} pt_battery_param_id;

/**
 * Build a battery from a JSON document of "type": "battery" (docs/json.md).
 * @param[out] out  the new battery, or NULL on failure
 * @param[in]  json,len  the document
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_PARSE; PT_E_SCHEMA; PT_E_RANGE
 *         (e.g. an SOC axis not spanning [0, 1], a temperature outside the
 *         axis); PT_E_NOT_FOUND (unknown built-in); PT_E_LIMIT (size limits);
 *         PT_E_NOMEM. The message names the JSON pointer.
 * @since 0.1
 */
PT_API pt_status pt_battery_new_from_json(pt_battery **out, const char *json, size_t len);

/**
 * Build a battery from a JSON file.
 * @return as pt_battery_new_from_json(), and PT_E_IO; the message starts with the path.
 * @since 0.1
 */
PT_API pt_status pt_battery_new_from_file(pt_battery **out, const char *path);

/**
 * Build a built-in battery by name, e.g. "battery_nimh6_insight".
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_NOT_FOUND (the message lists
 *         the built-in batteries); PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_battery_new_builtin(pt_battery **out, const char *name);

/**
 * Write the battery as JSON; building from it gives an identical battery.
 * @param[out] buf,cap,needed  caller buffer; *needed = size with the NUL
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_BUFFER_TOO_SMALL; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_battery_to_json(char *buf, size_t cap, size_t *needed, const pt_battery *battery);

/** Free a battery; NULL is accepted. @since 0.1 */
PT_API void pt_battery_free(pt_battery *battery);

/**
 * A new battery with the capacity scaled (paper 002 Sec. 2.3): capacity ×
 * factor, open-circuit voltage kept, resistances ÷ factor; current and power
 * limits and mass × factor. Same as the JSON key "capacity_factor".
 * @param[in] factor  a finite number > 0
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a bad factor; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_battery_scale_capacity(pt_battery **out, const pt_battery *battery, double factor);

/**
 * A new battery with another number of modules in series: voltages,
 * resistance, power limits, energy and mass scale with the count.
 * @param[in] modules_in_series  1 .. 100000
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a bad count; PT_E_NOMEM.
 * @since 0.1
 */
PT_API pt_status pt_battery_scale_series(pt_battery **out, const pt_battery *battery, int32_t modules_in_series);

/**
 * A scalar property (pack value).
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown id; PT_E_NOT_FOUND
 *         for a limit that is not set (*out = 0).
 * @since 0.1
 */
PT_API pt_status pt_battery_param(double *out, const pt_battery *battery, pt_battery_param_id which);

/**
 * Open-circuit voltage and resistances at an SOC (pack values).
 * @param[out] out_voc_v, out_r_dis_ohm, out_r_chg_ohm  any may be NULL
 * @return PT_OK; PT_E_INVALID_ARG for NULL battery; PT_E_RANGE for an SOC
 *         outside [0, 1] or not finite (values at the nearest edge).
 * @since 0.1
 */
PT_API pt_status pt_battery_open_circuit(double *out_voc_v, double *out_r_dis_ohm, double *out_r_chg_ohm,
                                         const pt_battery *battery, double soc);

/**
 * Current for a terminal power (paper 002 eq. 11):
 * I = (Voc - sqrt(Voc^2 - 4 R P)) / (2 R), R = R_dis for P >= 0, R_chg for P < 0.
 * @param[out] out_current_a  current, A (discharge positive); always finite:
 *             Voc/(2R) when the power is beyond Voc^2/(4R)
 * @param[in]  soc      state of charge
 * @param[in]  power_w  terminal power, W (discharge positive)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for an SOC outside
 *         [0, 1] or a non-finite input; PT_E_INFEASIBLE for a discharge power
 *         beyond Voc^2/(4R) (the message gives the limit) or a current,
 *         voltage or power limit exceeded (the current is still the eq. 11
 *         value; the message names the limit).
 * @since 0.1
 */
PT_API pt_status pt_battery_current(double *out_current_a, const pt_battery *battery, double soc, double power_w);

/**
 * pt_battery_current() at n points: the fast path (no allocation).
 * @param[out] out_current_a  n currents (always finite)
 * @param[out] out_flags      n ::pt_battery_flag bit sets, or NULL
 * @return PT_OK if every point is fine, else the status of the first that is
 *         not (message naming its index); every output is written.
 *         PT_E_INVALID_ARG for NULL.
 * @since 0.1
 */
PT_API pt_status pt_battery_current_array(double *out_current_a, int32_t *out_flags, const pt_battery *battery,
                                          const double *soc, const double *power_w, size_t n);

/**
 * Terminal voltage V = Voc - R I (R_dis for I >= 0, R_chg for I < 0).
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for an SOC outside
 *         [0, 1] or a non-finite input.
 * @since 0.1
 */
PT_API pt_status pt_battery_terminal_voltage(double *out_v, const pt_battery *battery, double soc, double current_a);

/**
 * pt_battery_terminal_voltage() at n points.
 * @param[out] out_v  n voltages (always finite; a non-finite current gives 0)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE naming the first bad
 *         point (every output is written).
 * @since 0.1
 */
PT_API pt_status pt_battery_terminal_voltage_array(double *out_v, const pt_battery *battery, const double *soc,
                                                   const double *current_a, size_t n);

/**
 * SOC change over dt at a constant current (paper 002 eq. 12-13):
 * dSOC = -eta(I) I dt / (3600 Q), eta = 1 when discharging (I >= 0), the
 * coulombic efficiency when charging.
 * @param[out] out_dsoc  SOC change (fraction)
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for a non-finite input
 *         or dt < 0 (*out_dsoc = 0).
 * @since 0.1
 */
PT_API pt_status pt_battery_soc_step(double *out_dsoc, const pt_battery *battery, double current_a, double dt_s);

/**
 * pt_battery_soc_step() at n currents with one dt.
 * @return as pt_battery_soc_step(), naming the first bad index; every output is written.
 * @since 0.1
 */
PT_API pt_status pt_battery_soc_step_array(double *out_dsoc, const pt_battery *battery, const double *current_a,
                                           size_t n, double dt_s);

/**
 * Terminal power limits at an SOC: the largest discharge power (>= 0) and
 * the largest charge power (returned <= 0, as a terminal power), bounded by
 * Voc^2/(4R), the current limits, the voltage limits and the power limits.
 * @param[out] out_max_discharge_w, out_max_charge_w  either may be NULL
 * @return PT_OK; PT_E_INVALID_ARG for NULL battery; PT_E_RANGE for an SOC
 *         outside [0, 1] or not finite (values at the nearest edge).
 * @since 0.1
 */
PT_API pt_status pt_battery_power_limits(double *out_max_discharge_w, double *out_max_charge_w,
                                         const pt_battery *battery, double soc);

/**
 * pt_battery_power_limits() at n SOCs.
 * @return as pt_battery_power_limits(), naming the first bad index.
 * @since 0.1
 */
PT_API pt_status pt_battery_power_limits_array(double *out_max_discharge_w, double *out_max_charge_w,
                                               const pt_battery *battery, const double *soc, size_t n);

/**
 * Open-circuit energy between two SOCs: 3600 Q ∫ Voc(s) ds from soc_from to
 * soc_to, J (negative when soc_to < soc_from); exact for the piecewise-
 * linear Voc.
 * @return PT_OK; PT_E_INVALID_ARG for NULL; PT_E_RANGE for an SOC outside [0, 1].
 * @since 0.1
 */
PT_API pt_status pt_battery_energy(double *out_j, const pt_battery *battery, double soc_from, double soc_to);

PT_END_DECLS

#endif /* POWERTRAIN_BATTERY_H */
