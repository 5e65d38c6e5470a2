/**
 * @file powertrain/param.h
 * @brief One scheme for every parameter and id table: introspection by family.
 *
 * Each object's tunables (pt_dp_param, pt_dpmodel_param, pt_sizing_param,
 * pt_sim_param, pt_sim_input) and each of its id tables (figures, channels,
 * series, fields, outputs, columns) is generated from one X-macro list in its
 * header, e.g. PT_DP_PARAM_LIST. A parameter list entry reads
 *
 *     X(ENUM_NAME, value, "name", "unit", lo, hi, flags, default, "doc")
 *
 * and an id list entry X(ENUM_NAME, value, "name", "unit", "doc"). The
 * library builds from the same lists the tables these functions read and
 * the bounds every setter checks, so the enum, its names, units, bounds and
 * documentation cannot drift apart. Names are the snake_case keys the
 * Python binding and the CLI use ("soc_points", "fuel_g"); units follow the
 * FMI unit syntax ("g", "m/s", "N.m"; "" dimensionless).
 *
 * Families are addressed by a ::pt_param_family and an entry by its index
 * 0 .. pt_param_count() - 1 (not its id: ids may have gaps).
 */
#ifndef POWERTRAIN_PARAM_H
#define POWERTRAIN_PARAM_H

#include <math.h>
#include <stddef.h>
#include <stdint.h>
#include <powertrain/export.h>
#include <powertrain/status.h>

PT_BEGIN_DECLS

/** An unbounded side of a parameter's range, in the lists. @since 0.1 */
#define PT_PARAM_INF HUGE_VAL
/** A default the object derives (from the powertrain, the grid, ...); the setter takes NaN for it. @since 0.1 */
#define PT_PARAM_AUTO ((double)NAN)

/**
 * Flags of a parameter entry (ids of figures and channels have none).
 * @since 0.1
 */
typedef enum pt_param_flag {
    PT_PARAM_INTEGER = 1,   /**< integral values only */
    PT_PARAM_NAN_OK = 2,    /**< NaN is accepted and selects the derived default */
    PT_PARAM_NARROWED = 4,  /**< the object narrows these bounds further (its message says how), e.g. a gear up
                                 to the gearbox's count */
    PT_PARAM_SETTABLE = 8,  /**< a parameter or input with bounds (set by the family's setter); else an id */
    PT_PARAM_LO_OPEN = 16   /**< the lower bound itself is excluded: (lo, hi] */
} pt_param_flag;

/**
 * The families: X(name, value, "key", "what", setter). Values are stable ABI.
 * @since 0.1
 */
#define PT_PARAM_FAMILY_LIST(X)                                                                               \
    X(PT_FAMILY_DP_PARAM, 0, "dp_param", "pt_dp_param: solver parameters", "pt_dp_set_param")                 \
    X(PT_FAMILY_DPMODEL_PARAM, 1, "dpmodel_param", "pt_dpmodel_param: DP problem parameters",                 \
      "pt_dpmodel_set_param")                                                                                 \
    X(PT_FAMILY_DPMODEL_FIGURE, 2, "dpmodel_figure", "pt_dpmodel_figure_id: scalar results", "")              \
    X(PT_FAMILY_DPMODEL_SERIES, 3, "dpmodel_series", "pt_dpmodel_series_id: trajectories", "")                \
    X(PT_FAMILY_SIZING_PARAM, 4, "sizing_param", "pt_sizing_param: study parameters",                         \
      "pt_sizing_set_param")                                                                                  \
    X(PT_FAMILY_SIZING_FIELD, 5, "sizing_field", "pt_sizing_field: values of a point", "")                    \
    X(PT_FAMILY_SIZING_SENSITIVITY, 6, "sizing_sensitivity",                                                  \
      "pt_sizing_parameter: parameters of the sensitivity", "")                                               \
    X(PT_FAMILY_SIM_PARAM, 7, "sim_param", "pt_sim_param: forward simulation parameters",                     \
      "pt_sim_set_param")                                                                                     \
    X(PT_FAMILY_SIM_INPUT, 8, "sim_input", "pt_sim_input: forward simulation inputs", "pt_sim_set_input")     \
    X(PT_FAMILY_SIM_OUTPUT, 9, "sim_output", "pt_sim_output: forward simulation outputs", "")                 \
    X(PT_FAMILY_SIM_SUMMARY, 10, "sim_summary", "pt_sim_summary: pt_sim_run_cycle() figures", "")             \
    X(PT_FAMILY_BACKWARD_CHANNEL, 11, "backward_channel", "pt_backward_channel_id: time series", "")          \
    X(PT_FAMILY_BACKWARD_FIGURE, 12, "backward_figure", "pt_backward_figure_id: scalar results", "")          \
    X(PT_FAMILY_BATCH_COLUMN, 13, "batch_column", "pt_batch_column: result columns", "")                      \
    X(PT_FAMILY_OP_CHANNEL, 14, "op_channel", "pt_op_channel: operating-point channels", "")                  \
    X(PT_FAMILY_BATTERY_PARAM, 15, "battery_param", "pt_battery_param_id: pt_battery_param() properties", "") \
    X(PT_FAMILY_MOTOR_PARAM, 16, "motor_param", "pt_motor_param_id: pt_motor_param() properties", "")         \
    X(PT_FAMILY_CYCLE_FIGURE, 17, "cycle_figure", "pt_cycle_figure_id: key figures of a cycle", "")           \
    X(PT_FAMILY_CYCLE_COLUMN, 18, "cycle_column", "pt_cycle_column_id: columns of a cycle", "")               \
    X(PT_FAMILY_OP_MODE, 19, "op_mode", "pt_op_mode: operating modes", "")                                    \
    X(PT_FAMILY_OP_REASON, 20, "op_reason", "pt_op_reason: why an operating point is infeasible", "")         \
    X(PT_FAMILY_BACKWARD_PARAM, 21, "backward_param", "pt_backward_param: parameters of the runs",            \
      "pt_backward_set_param")                                                                                \
    X(PT_FAMILY_BACKWARD_FTP, 22, "backward_ftp", "pt_backward_ftp_id: FTP-75 figures", "")                   \
    X(PT_FAMILY_DP_HANDLING, 23, "dp_handling", "pt_dp_infeasible_handling: infeasible nodes in the DP", "")  \
    X(PT_FAMILY_ARCHITECTURE, 24, "architecture", "pt_architecture: how the components connect", "")          \
    X(PT_FAMILY_DRIVE_MODE, 25, "drive_mode", "pt_drive_mode: modes of the performance analyses", "")         \
    X(PT_FAMILY_PERF_CURVE, 26, "perf_curve", "pt_perf_curve_kind: curves of pt_perf_curve()", "")            \
    X(PT_FAMILY_PERF_MATCH, 27, "perf_match", "pt_perf_match_item: paper 000 component matching", "")        \
    X(PT_FAMILY_DP_GRID, 28, "dp_grid", "pt_dp_grid: where the DP's state nodes lie", "")                    \
    X(PT_FAMILY_VEHICLE_PARAM, 29, "vehicle_param", "pt_vehicle_param_id: pt_vehicle_param() properties", "")

/** A parameter or id family. @since 0.1 */
typedef enum pt_param_family {
#define PT_PARAM_FAMILY_ENUM_(name, value, key, what, setter) name = value,
    PT_PARAM_FAMILY_LIST(PT_PARAM_FAMILY_ENUM_)
#undef PT_PARAM_FAMILY_ENUM_
    PT_FAMILY_COUNT = 30
} pt_param_family;

/**
 * Number of entries of a family.
 * @return 0 for a value that is not a family.
 * @since 0.1
 */
PT_API size_t pt_param_count(pt_param_family family);

/**
 * The numbers of entry `index` of a family; each out-pointer may be NULL.
 * @param[out] out_id       its enum value (what the object's calls take)
 * @param[out] out_lo       lower bound, inclusive (-inf if none; NaN for an id)
 * @param[out] out_hi       upper bound, inclusive (+inf if none; NaN for an id)
 * @param[out] out_default  the default (NaN: derived by the object, or an id)
 * @param[out] out_flags    ::pt_param_flag bits
 * @return PT_OK; PT_E_INVALID_ARG for an unknown family; PT_E_NOT_FOUND
 *         for index >= pt_param_count().
 * @since 0.1
 */
PT_API pt_status pt_param_describe(int32_t *out_id, double *out_lo, double *out_hi, double *out_default,
                                   int32_t *out_flags, pt_param_family family, size_t index);

/**
 * The key of entry `index`, e.g. "soc_points" (static string; NULL for an
 * unknown family or an index out of range).
 * @since 0.1
 */
PT_API const char *pt_param_name(pt_param_family family, size_t index);

/** The C enum constant of entry `index`, e.g. "PT_DPM_SOC_POINTS" (as pt_param_name()). @since 0.1 */
PT_API const char *pt_param_symbol(pt_param_family family, size_t index);

/** The unit of entry `index` ("" dimensionless; as pt_param_name()). @since 0.1 */
PT_API const char *pt_param_unit(pt_param_family family, size_t index);

/** The one-line documentation of entry `index` (as pt_param_name()). @since 0.1 */
PT_API const char *pt_param_doc(pt_param_family family, size_t index);

/** The key of a family itself, e.g. "dpmodel_param" (NULL if unknown). @since 0.1 */
PT_API const char *pt_param_family_name(pt_param_family family);

/**
 * The id (enum value) of the entry named `name` (its key or its C symbol).
 * @return PT_OK; PT_E_INVALID_ARG for NULL or an unknown family;
 *         PT_E_NOT_FOUND for an unknown name (the message lists the keys).
 * @since 0.1
 */
PT_API pt_status pt_param_lookup(int32_t *out_id, pt_param_family family, const char *name);

/**
 * Check a value against the bounds of parameter `id` of a settable family,
 * as its setter does (without any narrowing by the object).
 * @return PT_OK; PT_E_INVALID_ARG for an unknown family or id, or an id
 *         family; PT_E_RANGE for a value outside its bounds, the message
 *         naming the parameter: "PT_DP_THREADS (threads): expected an
 *         integer in [1, 64], got 0".
 * @since 0.1
 */
PT_API pt_status pt_param_check_value(pt_param_family family, int32_t id, double value);

PT_END_DECLS

#endif /* POWERTRAIN_PARAM_H */
