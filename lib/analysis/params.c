/* The parameter and id tables of every family, generated from the X-macro
 * lists of the public headers, and the introspection API of
 * powertrain/param.h. The validation itself is lib/core/param.c. */
#include <math.h>
#include <string.h>

#include <powertrain/backward.h>
#include <powertrain/batch.h>
#include <powertrain/battery.h>
#include <powertrain/cycle.h>
#include <powertrain/dp.h>
#include <powertrain/dpmodel.h>
#include <powertrain/motor.h>
#include <powertrain/param.h>
#include <powertrain/perf.h>
#include <powertrain/powertrain.h>
#include <powertrain/sim.h>
#include <powertrain/sizing.h>

#include "analysis/params.h"
#include "core/error.h"

#define PARAM_ENTRY_(e, v, name, unit, lo, hi, flags, def, doc) \
    {e, #e, name, unit, lo, hi, (flags) | PT_PARAM_SETTABLE, def, doc},
#define ID_ENTRY_(e, v, name, unit, doc) {e, #e, name, unit, (double)NAN, (double)NAN, 0, (double)NAN, doc},

static const pt_param_info dp_param[] = {PT_DP_PARAM_LIST(PARAM_ENTRY_)};
static const pt_param_info dpmodel_param[] = {PT_DPMODEL_PARAM_LIST(PARAM_ENTRY_)};
static const pt_param_info dpmodel_figure[] = {PT_DPMODEL_FIGURE_LIST(ID_ENTRY_)};
static const pt_param_info dpmodel_series[] = {PT_DPMODEL_SERIES_LIST(ID_ENTRY_)};
static const pt_param_info sizing_param[] = {PT_SIZING_PARAM_LIST(PARAM_ENTRY_)};
static const pt_param_info sizing_field[] = {PT_SIZING_FIELD_LIST(ID_ENTRY_)};
static const pt_param_info sizing_sensitivity[] = {PT_SIZING_SENSITIVITY_LIST(ID_ENTRY_)};
static const pt_param_info sim_param[] = {PT_SIM_PARAM_LIST(PARAM_ENTRY_)};
static const pt_param_info sim_input[] = {PT_SIM_INPUT_LIST(PARAM_ENTRY_)};
static const pt_param_info sim_output[] = {PT_SIM_OUTPUT_LIST(ID_ENTRY_)};
static const pt_param_info sim_summary[] = {PT_SIM_SUMMARY_LIST(ID_ENTRY_)};
static const pt_param_info backward_channel[] = {PT_BACKWARD_CHANNEL_LIST(ID_ENTRY_)};
static const pt_param_info backward_figure[] = {PT_BACKWARD_FIGURE_LIST(ID_ENTRY_)};
static const pt_param_info batch_column[] = {PT_BATCH_COLUMN_LIST(ID_ENTRY_)};
static const pt_param_info op_channel[] = {PT_OP_CHANNEL_LIST(ID_ENTRY_)};
static const pt_param_info battery_param[] = {PT_BATTERY_PARAM_LIST(ID_ENTRY_)};
static const pt_param_info motor_param[] = {PT_MOTOR_PARAM_LIST(ID_ENTRY_)};
static const pt_param_info cycle_figure[] = {PT_CYCLE_FIGURE_LIST(ID_ENTRY_)};
static const pt_param_info cycle_column[] = {PT_CYCLE_COLUMN_LIST(ID_ENTRY_)};
static const pt_param_info op_mode[] = {PT_OP_MODE_LIST(ID_ENTRY_)};
static const pt_param_info op_reason[] = {PT_OP_REASON_LIST(ID_ENTRY_)};
static const pt_param_info backward_param[] = {PT_BACKWARD_PARAM_LIST(PARAM_ENTRY_)};
static const pt_param_info backward_ftp[] = {PT_BACKWARD_FTP_LIST(ID_ENTRY_)};
static const pt_param_info dp_handling[] = {PT_DP_HANDLING_LIST(ID_ENTRY_)};
static const pt_param_info architecture[] = {PT_ARCHITECTURE_LIST(ID_ENTRY_)};
static const pt_param_info drive_mode[] = {PT_DRIVE_MODE_LIST(ID_ENTRY_)};
static const pt_param_info perf_curve[] = {PT_PERF_CURVE_LIST(ID_ENTRY_)};
static const pt_param_info perf_match[] = {PT_PERF_MATCH_LIST(ID_ENTRY_)};
static const pt_param_info dp_grid[] = {PT_DP_GRID_LIST(ID_ENTRY_)};
static const pt_param_info vehicle_param[] = {PT_VEHICLE_PARAM_LIST(ID_ENTRY_)};

#define N_(a) (sizeof a / sizeof *a)
/* by family value; the message prefix and whether messages use the key */
const pt_param_table pt__param_tables[PT_FAMILY_COUNT] = {
    [PT_FAMILY_DP_PARAM] = {dp_param, N_(dp_param), "dp_param", "", false},
    [PT_FAMILY_DPMODEL_PARAM] = {dpmodel_param, N_(dpmodel_param), "dpmodel_param", "", false},
    [PT_FAMILY_DPMODEL_FIGURE] = {dpmodel_figure, N_(dpmodel_figure), "dpmodel_figure", "", false},
    [PT_FAMILY_DPMODEL_SERIES] = {dpmodel_series, N_(dpmodel_series), "dpmodel_series", "", false},
    [PT_FAMILY_SIZING_PARAM] = {sizing_param, N_(sizing_param), "sizing_param", "", false},
    [PT_FAMILY_SIZING_FIELD] = {sizing_field, N_(sizing_field), "sizing_field", "", false},
    [PT_FAMILY_SIZING_SENSITIVITY] = {sizing_sensitivity, N_(sizing_sensitivity), "sizing_sensitivity", "", false},
    [PT_FAMILY_SIM_PARAM] = {sim_param, N_(sim_param), "sim_param", "simulation: parameter ", true},
    [PT_FAMILY_SIM_INPUT] = {sim_input, N_(sim_input), "sim_input", "simulation: input ", true},
    [PT_FAMILY_SIM_OUTPUT] = {sim_output, N_(sim_output), "sim_output", "simulation: output ", true},
    [PT_FAMILY_SIM_SUMMARY] = {sim_summary, N_(sim_summary), "sim_summary", "", true},
    [PT_FAMILY_BACKWARD_CHANNEL] = {backward_channel, N_(backward_channel), "backward_channel", "", true},
    [PT_FAMILY_BACKWARD_FIGURE] = {backward_figure, N_(backward_figure), "backward_figure", "", true},
    [PT_FAMILY_BATCH_COLUMN] = {batch_column, N_(batch_column), "batch_column", "", true},
    [PT_FAMILY_OP_CHANNEL] = {op_channel, N_(op_channel), "op_channel", "", true},
    [PT_FAMILY_BATTERY_PARAM] = {battery_param, N_(battery_param), "battery_param", "", true},
    [PT_FAMILY_MOTOR_PARAM] = {motor_param, N_(motor_param), "motor_param", "", true},
    [PT_FAMILY_CYCLE_FIGURE] = {cycle_figure, N_(cycle_figure), "cycle_figure", "", true},
    [PT_FAMILY_CYCLE_COLUMN] = {cycle_column, N_(cycle_column), "cycle_column", "", true},
    [PT_FAMILY_OP_MODE] = {op_mode, N_(op_mode), "op_mode", "", true},
    [PT_FAMILY_OP_REASON] = {op_reason, N_(op_reason), "op_reason", "", true},
    [PT_FAMILY_BACKWARD_PARAM] = {backward_param, N_(backward_param), "backward_param", "pt_backward_set_param: ", true},
    [PT_FAMILY_BACKWARD_FTP] = {backward_ftp, N_(backward_ftp), "backward_ftp", "", true},
    [PT_FAMILY_DP_HANDLING] = {dp_handling, N_(dp_handling), "dp_handling", "", true},
    [PT_FAMILY_ARCHITECTURE] = {architecture, N_(architecture), "architecture", "", true},
    [PT_FAMILY_DRIVE_MODE] = {drive_mode, N_(drive_mode), "drive_mode", "", true},
    [PT_FAMILY_PERF_CURVE] = {perf_curve, N_(perf_curve), "perf_curve", "", true},
    [PT_FAMILY_PERF_MATCH] = {perf_match, N_(perf_match), "perf_match", "", true},
    [PT_FAMILY_DP_GRID] = {dp_grid, N_(dp_grid), "dp_grid", "", true},
    [PT_FAMILY_VEHICLE_PARAM] = {vehicle_param, N_(vehicle_param), "vehicle_param", "", true},
};

const char *pt__param_key(pt_param_family family, int32_t id)
{
    const pt_param_table *t = pt__param_table_of(family);
    const pt_param_info *pi = t ? pt__param_find(t, id) : NULL;
    return pi ? pi->name : NULL;
}

size_t pt_param_count(pt_param_family family)
{
    const pt_param_table *t = pt__param_table_of(family);
    return t ? t->n : 0;
}

static const pt_param_info *entry(pt_param_family family, size_t index)
{
    const pt_param_table *t = pt__param_table_of(family);
    return t && index < t->n ? &t->entries[index] : NULL;
}

pt_status pt_param_describe(int32_t *out_id, double *out_lo, double *out_hi, double *out_default, int32_t *out_flags,
                            pt_param_family family, size_t index)
{
    if (!pt__param_table_of(family)) return pt__error(PT_E_INVALID_ARG, "pt_param_describe: no family %d", (int)family);
    const pt_param_info *pi = entry(family, index);
    if (!pi)
        return pt__error(PT_E_NOT_FOUND, "pt_param_describe: index %zu: expected below %zu", index,
                        pt_param_count(family));
    if (out_id) *out_id = pi->id;
    if (out_lo) *out_lo = pi->lo;
    if (out_hi) *out_hi = pi->hi;
    if (out_default) *out_default = pi->def;
    if (out_flags) *out_flags = pi->flags;
    return PT_OK;
}

const char *pt_param_name(pt_param_family family, size_t index)
{
    const pt_param_info *pi = entry(family, index);
    return pi ? pi->name : NULL;
}

const char *pt_param_symbol(pt_param_family family, size_t index)
{
    const pt_param_info *pi = entry(family, index);
    return pi ? pi->symbol : NULL;
}

const char *pt_param_unit(pt_param_family family, size_t index)
{
    const pt_param_info *pi = entry(family, index);
    return pi ? pi->unit : NULL;
}

const char *pt_param_doc(pt_param_family family, size_t index)
{
    const pt_param_info *pi = entry(family, index);
    return pi ? pi->doc : NULL;
}

const char *pt_param_family_name(pt_param_family family)
{
    const pt_param_table *t = pt__param_table_of(family);
    return t ? t->key : NULL;
}

pt_status pt_param_lookup(int32_t *out_id, pt_param_family family, const char *name)
{
    const pt_param_table *t = pt__param_table_of(family);
    if (!out_id || !name || !t) return pt__error(PT_E_INVALID_ARG, "pt_param_lookup: NULL argument or unknown family");
    const pt_param_info *pi = pt__param_find_name(t, name);
    if (!pi) return pt__param_not_found(t, "pt_param_lookup", t->key, name);
    *out_id = pi->id;
    return PT_OK;
}

pt_status pt_param_check_value(pt_param_family family, int32_t id, double value)
{
    const pt_param_table *t = pt__param_table_of(family);
    if (!t) return pt__error(PT_E_INVALID_ARG, "pt_param_check_value: no family %d", (int)family);
    return pt__param_validate(t, id, value, "pt_param_check_value");
}
