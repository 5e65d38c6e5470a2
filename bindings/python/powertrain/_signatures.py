"""The ctypes signatures of every PT_API function, generated from the public
headers by scripts/gen_python_sigs.py: do not edit (the abi suite fails when
this file is out of date or disagrees with the headers)."""
from ctypes import c_char_p, c_double, c_int32, c_size_t, c_void_p, CFUNCTYPE, POINTER

from ._handle import Handle

__all__ = ["BackwardHandle", "BatchHandle", "BatteryHandle", "ClutchHandle", "CouplerHandle", "CycleHandle", "DpHandle", "DpmodelHandle", "EngineHandle", "GearboxHandle", "MotorHandle", "PlanetaryHandle", "PowertrainHandle", "SimHandle", "SizingHandle", "Table1dHandle", "Table2dHandle", "VehicleHandle", "DP_MODEL_FN", "DP_STAGE_FN", "DP_RUN_FN", "DP_POINTS_FN", "PROGRESS_FN", "HANDLES", "FUNCTIONS"]


class BackwardHandle(Handle):
    _c_type = "pt_backward"


class BatchHandle(Handle):
    _c_type = "pt_batch"


class BatteryHandle(Handle):
    _c_type = "pt_battery"


class ClutchHandle(Handle):
    _c_type = "pt_clutch"


class CouplerHandle(Handle):
    _c_type = "pt_coupler"


class CycleHandle(Handle):
    _c_type = "pt_cycle"


class DpHandle(Handle):
    _c_type = "pt_dp"


class DpmodelHandle(Handle):
    _c_type = "pt_dpmodel"


class EngineHandle(Handle):
    _c_type = "pt_engine"


class GearboxHandle(Handle):
    _c_type = "pt_gearbox"


class MotorHandle(Handle):
    _c_type = "pt_motor"


class PlanetaryHandle(Handle):
    _c_type = "pt_planetary"


class PowertrainHandle(Handle):
    _c_type = "pt_powertrain"


class SimHandle(Handle):
    _c_type = "pt_sim"


class SizingHandle(Handle):
    _c_type = "pt_sizing"


class Table1dHandle(Handle):
    _c_type = "pt_table1d"


class Table2dHandle(Handle):
    _c_type = "pt_table2d"


class VehicleHandle(Handle):
    _c_type = "pt_vehicle"


HANDLES = {
    "pt_backward": BackwardHandle,
    "pt_batch": BatchHandle,
    "pt_battery": BatteryHandle,
    "pt_clutch": ClutchHandle,
    "pt_coupler": CouplerHandle,
    "pt_cycle": CycleHandle,
    "pt_dp": DpHandle,
    "pt_dpmodel": DpmodelHandle,
    "pt_engine": EngineHandle,
    "pt_gearbox": GearboxHandle,
    "pt_motor": MotorHandle,
    "pt_planetary": PlanetaryHandle,
    "pt_powertrain": PowertrainHandle,
    "pt_sim": SimHandle,
    "pt_sizing": SizingHandle,
    "pt_table1d": Table1dHandle,
    "pt_table2d": Table2dHandle,
    "pt_vehicle": VehicleHandle,
}

DP_MODEL_FN = CFUNCTYPE(c_int32, POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_int32, POINTER(c_double), POINTER(c_double), c_size_t, c_void_p)  # pt_dp_model_fn
DP_STAGE_FN = CFUNCTYPE(c_int32, POINTER(c_int32), POINTER(c_double), POINTER(c_int32), c_int32, c_int32, c_void_p)  # pt_dp_stage_fn
DP_RUN_FN = CFUNCTYPE(c_int32, POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_int32, c_int32, POINTER(c_double), POINTER(c_double), c_int32, c_int32, c_void_p)  # pt_dp_run_fn
DP_POINTS_FN = CFUNCTYPE(c_int32, POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_int32, POINTER(c_int32), POINTER(c_double), c_int32, c_void_p)  # pt_dp_points_fn
PROGRESS_FN = CFUNCTYPE(c_int32, c_int32, c_int32, c_void_p)  # pt_progress_fn

# name: (restype, [argtypes]), each under its C declaration.
FUNCTIONS = {
    # powertrain/backward.h
    # pt_status pt_backward_new(pt_backward **out, const pt_powertrain *powertrain)
    "pt_backward_new": (c_int32, [POINTER(BackwardHandle), PowertrainHandle]),
    # void pt_backward_free(pt_backward *sim)
    "pt_backward_free": (None, [BackwardHandle]),
    # pt_status pt_backward_run(pt_backward *sim, const pt_cycle *cycle, double soc0, int32_t flags)
    "pt_backward_run": (c_int32, [BackwardHandle, CycleHandle, c_double, c_int32]),
    # pt_status pt_backward_channel(double *buf, size_t cap, size_t *needed, const pt_backward *sim, pt_backward_channel_id channel)
    "pt_backward_channel": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), BackwardHandle, c_int32]),
    # const char *pt_backward_channel_name(pt_backward_channel_id channel)
    "pt_backward_channel_name": (c_char_p, [c_int32]),
    # pt_status pt_backward_figure(double *out_value, const pt_backward *sim, pt_backward_figure_id figure)
    "pt_backward_figure": (c_int32, [POINTER(c_double), BackwardHandle, c_int32]),
    # const char *pt_backward_figure_name(pt_backward_figure_id figure)
    "pt_backward_figure_name": (c_char_p, [c_int32]),
    # pt_status pt_backward_range(double *out_range_m, int32_t *out_cycles, pt_backward *sim, const pt_cycle *cycle, double soc0)
    "pt_backward_range": (c_int32, [POINTER(c_double), POINTER(c_int32), BackwardHandle, CycleHandle, c_double]),
    # const char *pt_backward_gear_strategy(const pt_backward *s)
    "pt_backward_gear_strategy": (c_char_p, [BackwardHandle]),
    # pt_status pt_backward_summary_json(char *buf, size_t cap, size_t *needed, const pt_backward *sim)
    "pt_backward_summary_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BackwardHandle]),
    # pt_status pt_backward_to_csv(char *buf, size_t cap, size_t *needed, const pt_backward *sim)
    "pt_backward_to_csv": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BackwardHandle]),
    # pt_status pt_backward_set_param(pt_backward *sim, pt_backward_param param, double value)
    "pt_backward_set_param": (c_int32, [BackwardHandle, c_int32, c_double]),
    # pt_status pt_backward_get_param(double *out_value, const pt_backward *sim, pt_backward_param param)
    "pt_backward_get_param": (c_int32, [POINTER(c_double), BackwardHandle, c_int32]),
    # const char *pt_backward_param_name(pt_backward_param param)
    "pt_backward_param_name": (c_char_p, [c_int32]),
    # pt_status pt_backward_ftp75(pt_backward *sim, double soc0)
    "pt_backward_ftp75": (c_int32, [BackwardHandle, c_double]),
    # pt_status pt_backward_ftp_figure(double *out_value, const pt_backward *sim, pt_backward_ftp_id figure)
    "pt_backward_ftp_figure": (c_int32, [POINTER(c_double), BackwardHandle, c_int32]),
    # const char *pt_backward_ftp_figure_name(pt_backward_ftp_id figure)
    "pt_backward_ftp_figure_name": (c_char_p, [c_int32]),
    # powertrain/batch.h
    # pt_status pt_batch_new(pt_batch **out)
    "pt_batch_new": (c_int32, [POINTER(BatchHandle)]),
    # void pt_batch_free(pt_batch *batch)
    "pt_batch_free": (None, [BatchHandle]),
    # pt_status pt_batch_add_powertrain(size_t *out_index, pt_batch *batch, const pt_powertrain *powertrain, const char *name)
    "pt_batch_add_powertrain": (c_int32, [POINTER(c_size_t), BatchHandle, PowertrainHandle, c_char_p]),
    # pt_status pt_batch_add_cycle(size_t *out_index, pt_batch *batch, const pt_cycle *cycle, const char *name)
    "pt_batch_add_cycle": (c_int32, [POINTER(c_size_t), BatchHandle, CycleHandle, c_char_p]),
    # pt_status pt_batch_run(pt_batch *batch, int32_t threads, pt_progress_fn progress, void *user_data)
    "pt_batch_run": (c_int32, [BatchHandle, c_int32, PROGRESS_FN, c_void_p]),
    # pt_status pt_batch_run_count(size_t *out_runs, const pt_batch *batch)
    "pt_batch_run_count": (c_int32, [POINTER(c_size_t), BatchHandle]),
    # pt_status pt_batch_result(double *out_values, size_t cap, size_t *out_vehicle, size_t *out_cycle, int32_t *out_status, const pt_batch *batch, size_t run)
    "pt_batch_result": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), POINTER(c_size_t), POINTER(c_int32), BatchHandle, c_size_t]),
    # pt_status pt_batch_message(char *buf, size_t cap, size_t *needed, const pt_batch *batch, size_t run)
    "pt_batch_message": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BatchHandle, c_size_t]),
    # pt_status pt_batch_to_csv(char *buf, size_t cap, size_t *needed, const pt_batch *batch)
    "pt_batch_to_csv": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BatchHandle]),
    # pt_status pt_batch_to_json(char *buf, size_t cap, size_t *needed, const pt_batch *batch)
    "pt_batch_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BatchHandle]),
    # const char *pt_batch_column_name(int32_t column)
    "pt_batch_column_name": (c_char_p, [c_int32]),
    # powertrain/battery.h
    # pt_status pt_battery_new_from_json(pt_battery **out, const char *json, size_t len)
    "pt_battery_new_from_json": (c_int32, [POINTER(BatteryHandle), c_char_p, c_size_t]),
    # pt_status pt_battery_new_from_file(pt_battery **out, const char *path)
    "pt_battery_new_from_file": (c_int32, [POINTER(BatteryHandle), c_char_p]),
    # pt_status pt_battery_new_builtin(pt_battery **out, const char *name)
    "pt_battery_new_builtin": (c_int32, [POINTER(BatteryHandle), c_char_p]),
    # pt_status pt_battery_to_json(char *buf, size_t cap, size_t *needed, const pt_battery *battery)
    "pt_battery_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), BatteryHandle]),
    # void pt_battery_free(pt_battery *battery)
    "pt_battery_free": (None, [BatteryHandle]),
    # pt_status pt_battery_scale_capacity(pt_battery **out, const pt_battery *battery, double factor)
    "pt_battery_scale_capacity": (c_int32, [POINTER(BatteryHandle), BatteryHandle, c_double]),
    # pt_status pt_battery_scale_series(pt_battery **out, const pt_battery *battery, int32_t modules_in_series)
    "pt_battery_scale_series": (c_int32, [POINTER(BatteryHandle), BatteryHandle, c_int32]),
    # pt_status pt_battery_param(double *out, const pt_battery *battery, pt_battery_param_id which)
    "pt_battery_param": (c_int32, [POINTER(c_double), BatteryHandle, c_int32]),
    # pt_status pt_battery_open_circuit(double *out_voc_v, double *out_r_dis_ohm, double *out_r_chg_ohm, const pt_battery *battery, double soc)
    "pt_battery_open_circuit": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), BatteryHandle, c_double]),
    # pt_status pt_battery_current(double *out_current_a, const pt_battery *battery, double soc, double power_w)
    "pt_battery_current": (c_int32, [POINTER(c_double), BatteryHandle, c_double, c_double]),
    # pt_status pt_battery_current_array(double *out_current_a, int32_t *out_flags, const pt_battery *battery, const double *soc, const double *power_w, size_t n)
    "pt_battery_current_array": (c_int32, [POINTER(c_double), POINTER(c_int32), BatteryHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_battery_terminal_voltage(double *out_v, const pt_battery *battery, double soc, double current_a)
    "pt_battery_terminal_voltage": (c_int32, [POINTER(c_double), BatteryHandle, c_double, c_double]),
    # pt_status pt_battery_terminal_voltage_array(double *out_v, const pt_battery *battery, const double *soc, const double *current_a, size_t n)
    "pt_battery_terminal_voltage_array": (c_int32, [POINTER(c_double), BatteryHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_battery_soc_step(double *out_dsoc, const pt_battery *battery, double current_a, double dt_s)
    "pt_battery_soc_step": (c_int32, [POINTER(c_double), BatteryHandle, c_double, c_double]),
    # pt_status pt_battery_soc_step_array(double *out_dsoc, const pt_battery *battery, const double *current_a, size_t n, double dt_s)
    "pt_battery_soc_step_array": (c_int32, [POINTER(c_double), BatteryHandle, POINTER(c_double), c_size_t, c_double]),
    # pt_status pt_battery_power_limits(double *out_max_discharge_w, double *out_max_charge_w, const pt_battery *battery, double soc)
    "pt_battery_power_limits": (c_int32, [POINTER(c_double), POINTER(c_double), BatteryHandle, c_double]),
    # pt_status pt_battery_power_limits_array(double *out_max_discharge_w, double *out_max_charge_w, const pt_battery *battery, const double *soc, size_t n)
    "pt_battery_power_limits_array": (c_int32, [POINTER(c_double), POINTER(c_double), BatteryHandle, POINTER(c_double), c_size_t]),
    # pt_status pt_battery_energy(double *out_j, const pt_battery *battery, double soc_from, double soc_to)
    "pt_battery_energy": (c_int32, [POINTER(c_double), BatteryHandle, c_double, c_double]),
    # powertrain/builtin.h
    # size_t pt_builtin_count(void)
    "pt_builtin_count": (c_size_t, []),
    # pt_status pt_builtin_info(const char **out_kind, const char **out_name, const char **out_summary, size_t index)
    "pt_builtin_info": (c_int32, [POINTER(c_char_p), POINTER(c_char_p), POINTER(c_char_p), c_size_t]),
    # pt_status pt_builtin_text(char *buf, size_t cap, size_t *needed, const char *kind, const char *name)
    "pt_builtin_text": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), c_char_p, c_char_p]),
    # powertrain/check.h
    # pt_status pt_check_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len)
    "pt_check_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), c_char_p, c_size_t]),
    # pt_status pt_check_file(char *buf, size_t cap, size_t *needed, const char *path)
    "pt_check_file": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), c_char_p]),
    # pt_status pt_check_json_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *json, size_t len)
    "pt_check_json_v2": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), POINTER(c_size_t), c_char_p, c_size_t]),
    # pt_status pt_check_file_v2(char *buf, size_t cap, size_t *needed, size_t *out_warnings, const char *path)
    "pt_check_file_v2": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), POINTER(c_size_t), c_char_p]),
    # const char *pt_check_types(void)
    "pt_check_types": (c_char_p, []),
    # powertrain/clutch.h
    # pt_status pt_clutch_new_from_json(pt_clutch **out, const char *json, size_t len)
    "pt_clutch_new_from_json": (c_int32, [POINTER(ClutchHandle), c_char_p, c_size_t]),
    # pt_status pt_clutch_new_from_file(pt_clutch **out, const char *path)
    "pt_clutch_new_from_file": (c_int32, [POINTER(ClutchHandle), c_char_p]),
    # pt_status pt_clutch_new_builtin(pt_clutch **out, const char *name)
    "pt_clutch_new_builtin": (c_int32, [POINTER(ClutchHandle), c_char_p]),
    # void pt_clutch_free(pt_clutch *clutch)
    "pt_clutch_free": (None, [ClutchHandle]),
    # pt_status pt_clutch_to_json(char *buf, size_t cap, size_t *needed, const pt_clutch *clutch)
    "pt_clutch_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), ClutchHandle]),
    # pt_status pt_clutch_capacity(double *out_capacity_nm, double *out_inertia, const pt_clutch *clutch)
    "pt_clutch_capacity": (c_int32, [POINTER(c_double), POINTER(c_double), ClutchHandle]),
    # pt_status pt_clutch_torque(double *out_t_friction, double *out_t_out, pt_clutch_state *out_state, const pt_clutch *clutch, pt_clutch_state state, double engagement, double t_in, double w_in, double w_out)
    "pt_clutch_torque": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_int32), ClutchHandle, c_int32, c_double, c_double, c_double, c_double]),
    # pt_status pt_clutch_slip_loss(double *out_power_w, const pt_clutch *clutch, double t_friction, double slip)
    "pt_clutch_slip_loss": (c_int32, [POINTER(c_double), ClutchHandle, c_double, c_double]),
    # powertrain/coupler.h
    # pt_status pt_coupler_new_from_json(pt_coupler **out, const char *json, size_t len)
    "pt_coupler_new_from_json": (c_int32, [POINTER(CouplerHandle), c_char_p, c_size_t]),
    # pt_status pt_coupler_new_from_file(pt_coupler **out, const char *path)
    "pt_coupler_new_from_file": (c_int32, [POINTER(CouplerHandle), c_char_p]),
    # pt_status pt_coupler_new_builtin(pt_coupler **out, const char *name)
    "pt_coupler_new_builtin": (c_int32, [POINTER(CouplerHandle), c_char_p]),
    # void pt_coupler_free(pt_coupler *coupler)
    "pt_coupler_free": (None, [CouplerHandle]),
    # pt_status pt_coupler_to_json(char *buf, size_t cap, size_t *needed, const pt_coupler *coupler)
    "pt_coupler_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), CouplerHandle]),
    # pt_status pt_coupler_output(double *out_t3, double *out_w3, const pt_coupler *coupler, double t1, double w1, double t2, double w2)
    "pt_coupler_output": (c_int32, [POINTER(c_double), POINTER(c_double), CouplerHandle, c_double, c_double, c_double, c_double]),
    # pt_status pt_coupler_input_speeds(double *out_w1, double *out_w2, const pt_coupler *coupler, double w3)
    "pt_coupler_input_speeds": (c_int32, [POINTER(c_double), POINTER(c_double), CouplerHandle, c_double]),
    # pt_status pt_coupler_split(double *out_t1, double *out_t2, const pt_coupler *coupler, double t3, double w3, double share2)
    "pt_coupler_split": (c_int32, [POINTER(c_double), POINTER(c_double), CouplerHandle, c_double, c_double, c_double]),
    # pt_status pt_coupler_split_t2(double *out_t1, const pt_coupler *coupler, double t3, double w3, double t2)
    "pt_coupler_split_t2": (c_int32, [POINTER(c_double), CouplerHandle, c_double, c_double, c_double]),
    # pt_status pt_coupler_split_array(double *out_t1, double *out_t2, const pt_coupler *coupler, double t3, double w3, const double *share2, size_t n)
    "pt_coupler_split_array": (c_int32, [POINTER(c_double), POINTER(c_double), CouplerHandle, c_double, c_double, POINTER(c_double), c_size_t]),
    # powertrain/cycle.h
    # pt_status pt_cycle_new_builtin(pt_cycle **out, const char *name)
    "pt_cycle_new_builtin": (c_int32, [POINTER(CycleHandle), c_char_p]),
    # pt_status pt_cycle_new_from_json(pt_cycle **out, const char *json, size_t len)
    "pt_cycle_new_from_json": (c_int32, [POINTER(CycleHandle), c_char_p, c_size_t]),
    # pt_status pt_cycle_new_from_file(pt_cycle **out, const char *path)
    "pt_cycle_new_from_file": (c_int32, [POINTER(CycleHandle), c_char_p]),
    # pt_status pt_cycle_open(pt_cycle **out, const char *what, const char *base_dir)
    "pt_cycle_open": (c_int32, [POINTER(CycleHandle), c_char_p, c_char_p]),
    # pt_status pt_cycle_new_from_csv(pt_cycle **out, const char *text, size_t len, const char *source, double dt_s)
    "pt_cycle_new_from_csv": (c_int32, [POINTER(CycleHandle), c_char_p, c_size_t, c_char_p, c_double]),
    # pt_status pt_cycle_new_from_csv_file(pt_cycle **out, const char *path, double dt_s)
    "pt_cycle_new_from_csv_file": (c_int32, [POINTER(CycleHandle), c_char_p, c_double]),
    # pt_status pt_cycle_new_from_arrays(pt_cycle **out, const double *time_s, const double *speed_m_s, const double *grade, size_t n, double dt_s)
    "pt_cycle_new_from_arrays": (c_int32, [POINTER(CycleHandle), POINTER(c_double), POINTER(c_double), POINTER(c_double), c_size_t, c_double]),
    # pt_status pt_cycle_new_constant(pt_cycle **out, double speed_m_s, double duration_s, double dt_s)
    "pt_cycle_new_constant": (c_int32, [POINTER(CycleHandle), c_double, c_double, c_double]),
    # pt_status pt_cycle_new_concat(pt_cycle **out, const pt_cycle *const *parts, size_t nparts, const int32_t *terrain)
    "pt_cycle_new_concat": (c_int32, [POINTER(CycleHandle), POINTER(CycleHandle), c_size_t, POINTER(c_int32)]),
    # pt_status pt_cycle_new_repeat(pt_cycle **out, const pt_cycle *cycle, int32_t count)
    "pt_cycle_new_repeat": (c_int32, [POINTER(CycleHandle), CycleHandle, c_int32]),
    # void pt_cycle_free(pt_cycle *cycle)
    "pt_cycle_free": (None, [CycleHandle]),
    # pt_status pt_cycle_to_json(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle)
    "pt_cycle_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), CycleHandle]),
    # pt_status pt_cycle_to_csv(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle)
    "pt_cycle_to_csv": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), CycleHandle]),
    # pt_status pt_cycle_describe(char *buf, size_t cap, size_t *needed, const pt_cycle *cycle)
    "pt_cycle_describe": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), CycleHandle]),
    # const char *pt_cycle_name(const pt_cycle *cycle)
    "pt_cycle_name": (c_char_p, [CycleHandle]),
    # size_t pt_cycle_sample_count(const pt_cycle *cycle)
    "pt_cycle_sample_count": (c_size_t, [CycleHandle]),
    # pt_status pt_cycle_figure(double *out, const pt_cycle *cycle, pt_cycle_figure_id which)
    "pt_cycle_figure": (c_int32, [POINTER(c_double), CycleHandle, c_int32]),
    # pt_status pt_cycle_column(double *buf, size_t cap, size_t *needed, const pt_cycle *cycle, pt_cycle_column_id which)
    "pt_cycle_column": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), CycleHandle, c_int32]),
    # pt_status pt_cycle_sample(double *out_time_s, double *out_speed_m_s, double *out_grade, const pt_cycle *cycle, size_t k)
    "pt_cycle_sample": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), CycleHandle, c_size_t]),
    # pt_status pt_cycle_step(double *out_mean_speed_m_s, double *out_accel_m_s2, double *out_grade, const pt_cycle *cycle, size_t k)
    "pt_cycle_step": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), CycleHandle, c_size_t]),
    # pt_status pt_cycle_speed_at(double *out_speed_m_s, const pt_cycle *cycle, double time_s)
    "pt_cycle_speed_at": (c_int32, [POINTER(c_double), CycleHandle, c_double]),
    # powertrain/dp.h
    # pt_status pt_dp_new(pt_dp **out, int32_t stages, int32_t controls, int32_t control_dims)
    "pt_dp_new": (c_int32, [POINTER(DpHandle), c_int32, c_int32, c_int32]),
    # void pt_dp_free(pt_dp *dp)
    "pt_dp_free": (None, [DpHandle]),
    # pt_status pt_dp_set_param(pt_dp *dp, pt_dp_param param, double value)
    "pt_dp_set_param": (c_int32, [DpHandle, c_int32, c_double]),
    # pt_status pt_dp_get_param(double *out_value, const pt_dp *dp, pt_dp_param param)
    "pt_dp_get_param": (c_int32, [POINTER(c_double), DpHandle, c_int32]),
    # pt_status pt_dp_param_bounds(double *out_min, double *out_max, pt_dp_param param)
    "pt_dp_param_bounds": (c_int32, [POINTER(c_double), POINTER(c_double), c_int32]),
    # pt_status pt_dp_set_controls(pt_dp *dp, const double *u, size_t n)
    "pt_dp_set_controls": (c_int32, [DpHandle, POINTER(c_double), c_size_t]),
    # pt_status pt_dp_set_modes(pt_dp *dp, int32_t modes, const int32_t *control_mode, size_t n_control_mode, const double *transition_cost, size_t n_transition_cost)
    "pt_dp_set_modes": (c_int32, [DpHandle, c_int32, POINTER(c_int32), c_size_t, POINTER(c_double), c_size_t]),
    # pt_status pt_dp_set_model(pt_dp *dp, pt_dp_model_fn model, void *user_data)
    "pt_dp_set_model": (c_int32, [DpHandle, DP_MODEL_FN, c_void_p]),
    # pt_status pt_dp_set_callbacks(pt_dp *dp, pt_dp_stage_fn stage, pt_dp_run_fn run, pt_dp_points_fn points, void *user_data)
    "pt_dp_set_callbacks": (c_int32, [DpHandle, DP_STAGE_FN, DP_RUN_FN, DP_POINTS_FN, c_void_p]),
    # pt_status pt_dp_set_progress(pt_dp *dp, pt_progress_fn progress, void *user_data)
    "pt_dp_set_progress": (c_int32, [DpHandle, PROGRESS_FN, c_void_p]),
    # pt_status pt_dp_solve(pt_dp *dp)
    "pt_dp_solve": (c_int32, [DpHandle]),
    # pt_status pt_dp_optimal_cost(double *out_cost, double *out_backward_cost, const pt_dp *dp)
    "pt_dp_optimal_cost": (c_int32, [POINTER(c_double), POINTER(c_double), DpHandle]),
    # pt_status pt_dp_trajectory(double *out_state, int32_t *out_control, double *out_stage_cost, size_t cap, size_t *needed, const pt_dp *dp)
    "pt_dp_trajectory": (c_int32, [POINTER(c_double), POINTER(c_int32), POINTER(c_double), c_size_t, POINTER(c_size_t), DpHandle]),
    # pt_status pt_dp_cost_to_go(double *out_value, const pt_dp *dp, int32_t stage, double x)
    "pt_dp_cost_to_go": (c_int32, [POINTER(c_double), DpHandle, c_int32, c_double]),
    # pt_status pt_dp_cost_to_go_mode(double *out_value, const pt_dp *dp, int32_t stage, int32_t mode, double x)
    "pt_dp_cost_to_go_mode": (c_int32, [POINTER(c_double), DpHandle, c_int32, c_int32, c_double]),
    # pt_status pt_dp_mode_trajectory(int32_t *out_mode, size_t cap, size_t *needed, const pt_dp *dp)
    "pt_dp_mode_trajectory": (c_int32, [POINTER(c_int32), c_size_t, POINTER(c_size_t), DpHandle]),
    # pt_status pt_dp_boundary(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp)
    "pt_dp_boundary": (c_int32, [POINTER(c_double), POINTER(c_double), c_size_t, POINTER(c_size_t), DpHandle]),
    # pt_status pt_dp_boundary_cost(double *out_low, double *out_high, size_t cap, size_t *needed, const pt_dp *dp, int32_t mode)
    "pt_dp_boundary_cost": (c_int32, [POINTER(c_double), POINTER(c_double), c_size_t, POINTER(c_size_t), DpHandle, c_int32]),
    # pt_status pt_dp_policy(int32_t *out_control, int32_t *out_mode, double *out_value, pt_dp *dp, int32_t stage, int32_t mode, double x)
    "pt_dp_policy": (c_int32, [POINTER(c_int32), POINTER(c_int32), POINTER(c_double), DpHandle, c_int32, c_int32, c_double]),
    # pt_status pt_dp_forward_from(double *out_state, int32_t *out_control, double *out_stage_cost, int32_t *out_mode, size_t cap, size_t *needed, double *out_cost, pt_dp *dp, double x0, int32_t mode0)
    "pt_dp_forward_from": (c_int32, [POINTER(c_double), POINTER(c_int32), POINTER(c_double), POINTER(c_int32), c_size_t, POINTER(c_size_t), POINTER(c_double), DpHandle, c_double, c_int32]),
    # pt_status pt_dp_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dp *dp)
    "pt_dp_infeasibility": (c_int32, [POINTER(c_int32), POINTER(c_int32), DpHandle]),
    # pt_status pt_dp_workers_used(int32_t *out_workers, const pt_dp *dp)
    "pt_dp_workers_used": (c_int32, [POINTER(c_int32), DpHandle]),
    # pt_status pt_dp_memory_bytes(size_t *out_bytes, const pt_dp *dp)
    "pt_dp_memory_bytes": (c_int32, [POINTER(c_size_t), DpHandle]),
    # powertrain/dpmodel.h
    # pt_status pt_dpmodel_new(pt_dpmodel **out, const pt_powertrain *powertrain, const pt_cycle *cycle)
    "pt_dpmodel_new": (c_int32, [POINTER(DpmodelHandle), PowertrainHandle, CycleHandle]),
    # void pt_dpmodel_free(pt_dpmodel *model)
    "pt_dpmodel_free": (None, [DpmodelHandle]),
    # pt_status pt_dpmodel_set_param(pt_dpmodel *model, pt_dpmodel_param param, double value)
    "pt_dpmodel_set_param": (c_int32, [DpmodelHandle, c_int32, c_double]),
    # pt_status pt_dpmodel_get_param(double *out_value, const pt_dpmodel *model, pt_dpmodel_param param)
    "pt_dpmodel_get_param": (c_int32, [POINTER(c_double), DpmodelHandle, c_int32]),
    # pt_status pt_dpmodel_set_progress(pt_dpmodel *model, pt_progress_fn progress, void *user_data)
    "pt_dpmodel_set_progress": (c_int32, [DpmodelHandle, PROGRESS_FN, c_void_p]),
    # pt_status pt_dpmodel_solve(pt_dpmodel *model)
    "pt_dpmodel_solve": (c_int32, [DpmodelHandle]),
    # pt_status pt_dpmodel_ecms(double *out_s, pt_dpmodel *model, double s)
    "pt_dpmodel_ecms": (c_int32, [POINTER(c_double), DpmodelHandle, c_double]),
    # pt_status pt_dpmodel_figure(double *out_value, const pt_dpmodel *model, pt_dpmodel_figure_id which)
    "pt_dpmodel_figure": (c_int32, [POINTER(c_double), DpmodelHandle, c_int32]),
    # pt_status pt_dpmodel_series(double *buf, size_t cap, size_t *needed, const pt_dpmodel *model, int32_t which)
    "pt_dpmodel_series": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), DpmodelHandle, c_int32]),
    # pt_status pt_dpmodel_infeasibility(int32_t *out_stage, int32_t *out_reason, const pt_dpmodel *model)
    "pt_dpmodel_infeasibility": (c_int32, [POINTER(c_int32), POINTER(c_int32), DpmodelHandle]),
    # int32_t pt_dpmodel_callback(double *x_next, double *cost, int32_t *infeasible, int32_t stage, const double *x, const double *u, size_t n, void *user_data)
    "pt_dpmodel_callback": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_int32, POINTER(c_double), POINTER(c_double), c_size_t, c_void_p]),
    # pt_status pt_dpmodel_precompute(double *buf, size_t cap, size_t *needed, pt_dpmodel *model)
    "pt_dpmodel_precompute": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), DpmodelHandle]),
    # powertrain/engine.h
    # pt_status pt_engine_new_from_json(pt_engine **out, const char *json, size_t len)
    "pt_engine_new_from_json": (c_int32, [POINTER(EngineHandle), c_char_p, c_size_t]),
    # pt_status pt_engine_new_from_file(pt_engine **out, const char *path)
    "pt_engine_new_from_file": (c_int32, [POINTER(EngineHandle), c_char_p]),
    # pt_status pt_engine_new_builtin(pt_engine **out, const char *name)
    "pt_engine_new_builtin": (c_int32, [POINTER(EngineHandle), c_char_p]),
    # pt_status pt_engine_to_json(char *buf, size_t cap, size_t *needed, const pt_engine *engine)
    "pt_engine_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), EngineHandle]),
    # void pt_engine_free(pt_engine *engine)
    "pt_engine_free": (None, [EngineHandle]),
    # pt_status pt_engine_get_model(pt_engine_model *out_model, const pt_engine *engine)
    "pt_engine_get_model": (c_int32, [POINTER(c_int32), EngineHandle]),
    # pt_status pt_engine_rated_power(double *out_power_w, double *out_speed_rad_s, const pt_engine *engine)
    "pt_engine_rated_power": (c_int32, [POINTER(c_double), POINTER(c_double), EngineHandle]),
    # pt_status pt_engine_speed_limits(double *out_stall, double *out_min_running, double *out_idle, double *out_max, const pt_engine *engine)
    "pt_engine_speed_limits": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), EngineHandle]),
    # pt_status pt_engine_properties(double *out_inertia_kg_m2, double *out_tau_s, double *out_lhv_j_g, double *out_density_g_l, double *out_displacement_m3, const pt_engine *engine)
    "pt_engine_properties": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), EngineHandle]),
    # pt_status pt_engine_willans_parameters(double *out_params, double *out_stroke_m, double *out_bore_to_stroke, int32_t *out_cylinders, const pt_engine *engine)
    "pt_engine_willans_parameters": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_int32), EngineHandle]),
    # pt_status pt_engine_max_torque(double *out_torque_nm, const pt_engine *engine, double speed_rad_s)
    "pt_engine_max_torque": (c_int32, [POINTER(c_double), EngineHandle, c_double]),
    # pt_status pt_engine_max_torque_array(double *out_torque_nm, const pt_engine *engine, const double *speed_rad_s, size_t n)
    "pt_engine_max_torque_array": (c_int32, [POINTER(c_double), EngineHandle, POINTER(c_double), c_size_t]),
    # pt_status pt_engine_drag_torque(double *out_torque_nm, const pt_engine *engine, double speed_rad_s)
    "pt_engine_drag_torque": (c_int32, [POINTER(c_double), EngineHandle, c_double]),
    # pt_status pt_engine_drag_torque_array(double *out_torque_nm, const pt_engine *engine, const double *speed_rad_s, size_t n)
    "pt_engine_drag_torque_array": (c_int32, [POINTER(c_double), EngineHandle, POINTER(c_double), c_size_t]),
    # pt_status pt_engine_fuel_rate(double *out_fuel_g_s, const pt_engine *engine, double speed_rad_s, double torque_nm)
    "pt_engine_fuel_rate": (c_int32, [POINTER(c_double), EngineHandle, c_double, c_double]),
    # pt_status pt_engine_fuel_rate_array(double *out_fuel_g_s, const pt_engine *engine, const double *speed_rad_s, const double *torque_nm, size_t n)
    "pt_engine_fuel_rate_array": (c_int32, [POINTER(c_double), EngineHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_engine_bsfc(double *out_bsfc_g_kwh, const pt_engine *engine, double speed_rad_s, double torque_nm)
    "pt_engine_bsfc": (c_int32, [POINTER(c_double), EngineHandle, c_double, c_double]),
    # pt_status pt_engine_bsfc_array(double *out_bsfc_g_kwh, const pt_engine *engine, const double *speed_rad_s, const double *torque_nm, size_t n)
    "pt_engine_bsfc_array": (c_int32, [POINTER(c_double), EngineHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_engine_efficiency(double *out_efficiency, const pt_engine *engine, double speed_rad_s, double torque_nm)
    "pt_engine_efficiency": (c_int32, [POINTER(c_double), EngineHandle, c_double, c_double]),
    # pt_status pt_engine_efficiency_array(double *out_efficiency, const pt_engine *engine, const double *speed_rad_s, const double *torque_nm, size_t n)
    "pt_engine_efficiency_array": (c_int32, [POINTER(c_double), EngineHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_engine_optimal_point(double *out_speed_rad_s, double *out_torque_nm, double *out_fuel_g_s, const pt_engine *engine, double power_w)
    "pt_engine_optimal_point": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), EngineHandle, c_double]),
    # pt_status pt_engine_optimal_line(double *out_power_w, double *out_speed_rad_s, double *out_torque_nm, double *out_fuel_g_s, size_t cap, size_t *needed, const pt_engine *engine)
    "pt_engine_optimal_line": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), c_size_t, POINTER(c_size_t), EngineHandle]),
    # pt_status pt_engine_torque_response(double *out_torque_nm, const pt_engine *engine, double torque_nm, double command_nm, double dt_s)
    "pt_engine_torque_response": (c_int32, [POINTER(c_double), EngineHandle, c_double, c_double, c_double]),
    # pt_status pt_engine_scale_power(pt_engine **out, const pt_engine *engine, double power_w)
    "pt_engine_scale_power": (c_int32, [POINTER(EngineHandle), EngineHandle, c_double]),
    # pt_status pt_engine_scale_displacement(pt_engine **out, const pt_engine *engine, double displacement_m3)
    "pt_engine_scale_displacement": (c_int32, [POINTER(EngineHandle), EngineHandle, c_double]),
    # pt_status pt_engine_scale_bore_to_stroke(pt_engine **out, const pt_engine *engine, double ratio)
    "pt_engine_scale_bore_to_stroke": (c_int32, [POINTER(EngineHandle), EngineHandle, c_double]),
    # pt_status pt_engine_fit_willans(pt_engine **out, double *out_rms_g_s, double *out_rel_rms, const pt_engine *map, double displacement_m3, double stroke_m, int32_t cylinders)
    "pt_engine_fit_willans": (c_int32, [POINTER(EngineHandle), POINTER(c_double), POINTER(c_double), EngineHandle, c_double, c_double, c_int32]),
    # powertrain/fmu.h
    # pt_status pt_fmu_export(const char *path, const pt_powertrain *powertrain, int32_t fmi_version, double step_s)
    "pt_fmu_export": (c_int32, [c_char_p, PowertrainHandle, c_int32, c_double]),
    # pt_status pt_fmu_model_description(char *buf, size_t cap, size_t *needed, const pt_powertrain *powertrain, int32_t fmi_version, double step_s)
    "pt_fmu_model_description": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), PowertrainHandle, c_int32, c_double]),
    # powertrain/gearbox.h
    # pt_status pt_gearbox_new_from_json(pt_gearbox **out, const char *json, size_t len)
    "pt_gearbox_new_from_json": (c_int32, [POINTER(GearboxHandle), c_char_p, c_size_t]),
    # pt_status pt_gearbox_new_from_file(pt_gearbox **out, const char *path)
    "pt_gearbox_new_from_file": (c_int32, [POINTER(GearboxHandle), c_char_p]),
    # pt_status pt_gearbox_new_builtin(pt_gearbox **out, const char *name)
    "pt_gearbox_new_builtin": (c_int32, [POINTER(GearboxHandle), c_char_p]),
    # void pt_gearbox_free(pt_gearbox *gearbox)
    "pt_gearbox_free": (None, [GearboxHandle]),
    # pt_status pt_gearbox_to_json(char *buf, size_t cap, size_t *needed, const pt_gearbox *gearbox)
    "pt_gearbox_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), GearboxHandle]),
    # int32_t pt_gearbox_gear_count(const pt_gearbox *gearbox)
    "pt_gearbox_gear_count": (c_int32, [GearboxHandle]),
    # pt_status pt_gearbox_ratio(double *out_ratio, const pt_gearbox *gearbox, int32_t gear)
    "pt_gearbox_ratio": (c_int32, [POINTER(c_double), GearboxHandle, c_int32]),
    # pt_status pt_gearbox_efficiency(double *out_forward, double *out_reverse, const pt_gearbox *gearbox, int32_t gear)
    "pt_gearbox_efficiency": (c_int32, [POINTER(c_double), POINTER(c_double), GearboxHandle, c_int32]),
    # pt_status pt_gearbox_inertia(double *out_inertia, const pt_gearbox *gearbox, int32_t gear)
    "pt_gearbox_inertia": (c_int32, [POINTER(c_double), GearboxHandle, c_int32]),
    # pt_status pt_gearbox_input(double *out_w_in, double *out_t_in, const pt_gearbox *gearbox, int32_t gear, double w_out, double t_out)
    "pt_gearbox_input": (c_int32, [POINTER(c_double), POINTER(c_double), GearboxHandle, c_int32, c_double, c_double]),
    # pt_status pt_gearbox_output(double *out_w_out, double *out_t_out, const pt_gearbox *gearbox, int32_t gear, double w_in, double t_in)
    "pt_gearbox_output": (c_int32, [POINTER(c_double), POINTER(c_double), GearboxHandle, c_int32, c_double, c_double]),
    # pt_status pt_gearbox_input_array(double *out_w_in, double *out_t_in, const pt_gearbox *gearbox, const int32_t *gears, const double *w_out, const double *t_out, size_t n)
    "pt_gearbox_input_array": (c_int32, [POINTER(c_double), POINTER(c_double), GearboxHandle, POINTER(c_int32), POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_gearbox_output_array(double *out_w_out, double *out_t_out, const pt_gearbox *gearbox, const int32_t *gears, const double *w_in, const double *t_in, size_t n)
    "pt_gearbox_output_array": (c_int32, [POINTER(c_double), POINTER(c_double), GearboxHandle, POINTER(c_int32), POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_gearbox_shift(int32_t *out_gear, const pt_gearbox *gearbox, int32_t current_gear, double w_out, double load)
    "pt_gearbox_shift": (c_int32, [POINTER(c_int32), GearboxHandle, c_int32, c_double, c_double]),
    # powertrain/motor.h
    # pt_status pt_motor_new_from_json(pt_motor **out, const char *json, size_t len)
    "pt_motor_new_from_json": (c_int32, [POINTER(MotorHandle), c_char_p, c_size_t]),
    # pt_status pt_motor_new_from_file(pt_motor **out, const char *path)
    "pt_motor_new_from_file": (c_int32, [POINTER(MotorHandle), c_char_p]),
    # pt_status pt_motor_new_builtin(pt_motor **out, const char *name)
    "pt_motor_new_builtin": (c_int32, [POINTER(MotorHandle), c_char_p]),
    # pt_status pt_motor_to_json(char *buf, size_t cap, size_t *needed, const pt_motor *motor)
    "pt_motor_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), MotorHandle]),
    # void pt_motor_free(pt_motor *motor)
    "pt_motor_free": (None, [MotorHandle]),
    # pt_status pt_motor_scale(pt_motor **out, const pt_motor *motor, double torque_factor, double speed_factor)
    "pt_motor_scale": (c_int32, [POINTER(MotorHandle), MotorHandle, c_double, c_double]),
    # pt_status pt_motor_param(double *out, const pt_motor *motor, pt_motor_param_id which)
    "pt_motor_param": (c_int32, [POINTER(c_double), MotorHandle, c_int32]),
    # pt_status pt_motor_max_torque(double *out, const pt_motor *motor, double speed_rad_s, pt_motor_envelope envelope)
    "pt_motor_max_torque": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_int32]),
    # pt_status pt_motor_min_torque(double *out, const pt_motor *motor, double speed_rad_s, pt_motor_envelope envelope)
    "pt_motor_min_torque": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_int32]),
    # pt_status pt_motor_torque_limits_array(double *out_max, double *out_min, const pt_motor *motor, const double *speed_rad_s, size_t n, pt_motor_envelope envelope)
    "pt_motor_torque_limits_array": (c_int32, [POINTER(c_double), POINTER(c_double), MotorHandle, POINTER(c_double), c_size_t, c_int32]),
    # pt_status pt_motor_efficiency(double *out, const pt_motor *motor, double speed_rad_s, double torque_nm)
    "pt_motor_efficiency": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_double]),
    # pt_status pt_motor_efficiency_array(double *out, const pt_motor *motor, const double *speed_rad_s, const double *torque_nm, size_t n)
    "pt_motor_efficiency_array": (c_int32, [POINTER(c_double), MotorHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_motor_electric_power(double *out, const pt_motor *motor, double speed_rad_s, double torque_nm, pt_motor_envelope envelope)
    "pt_motor_electric_power": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_double, c_int32]),
    # pt_status pt_motor_electric_power_array(double *out_power, int32_t *out_flags, const pt_motor *motor, const double *speed_rad_s, const double *torque_nm, size_t n, pt_motor_envelope envelope)
    "pt_motor_electric_power_array": (c_int32, [POINTER(c_double), POINTER(c_int32), MotorHandle, POINTER(c_double), POINTER(c_double), c_size_t, c_int32]),
    # pt_status pt_motor_torque_from_power(double *out, const pt_motor *motor, double speed_rad_s, double power_w, pt_motor_envelope envelope)
    "pt_motor_torque_from_power": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_double, c_int32]),
    # pt_status pt_motor_torque_from_power_array(double *out_torque, int32_t *out_flags, const pt_motor *motor, const double *speed_rad_s, const double *power_w, size_t n, pt_motor_envelope envelope)
    "pt_motor_torque_from_power_array": (c_int32, [POINTER(c_double), POINTER(c_int32), MotorHandle, POINTER(c_double), POINTER(c_double), c_size_t, c_int32]),
    # pt_status pt_motor_inertia_torque(double *out, const pt_motor *motor, double accel_rad_s2)
    "pt_motor_inertia_torque": (c_int32, [POINTER(c_double), MotorHandle, c_double]),
    # pt_status pt_motor_torque_response(double *out, const pt_motor *motor, double torque_nm, double command_nm, double dt_s)
    "pt_motor_torque_response": (c_int32, [POINTER(c_double), MotorHandle, c_double, c_double, c_double]),
    # powertrain/param.h
    # size_t pt_param_count(pt_param_family family)
    "pt_param_count": (c_size_t, [c_int32]),
    # pt_status pt_param_describe(int32_t *out_id, double *out_lo, double *out_hi, double *out_default, int32_t *out_flags, pt_param_family family, size_t index)
    "pt_param_describe": (c_int32, [POINTER(c_int32), POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_int32, c_size_t]),
    # const char *pt_param_name(pt_param_family family, size_t index)
    "pt_param_name": (c_char_p, [c_int32, c_size_t]),
    # const char *pt_param_symbol(pt_param_family family, size_t index)
    "pt_param_symbol": (c_char_p, [c_int32, c_size_t]),
    # const char *pt_param_unit(pt_param_family family, size_t index)
    "pt_param_unit": (c_char_p, [c_int32, c_size_t]),
    # const char *pt_param_doc(pt_param_family family, size_t index)
    "pt_param_doc": (c_char_p, [c_int32, c_size_t]),
    # const char *pt_param_family_name(pt_param_family family)
    "pt_param_family_name": (c_char_p, [c_int32]),
    # pt_status pt_param_lookup(int32_t *out_id, pt_param_family family, const char *name)
    "pt_param_lookup": (c_int32, [POINTER(c_int32), c_int32, c_char_p]),
    # pt_status pt_param_check_value(pt_param_family family, int32_t id, double value)
    "pt_param_check_value": (c_int32, [c_int32, c_int32, c_double]),
    # powertrain/perf.h
    # pt_status pt_perf_top_speed(double *out_speed_m_s, int32_t *out_gear, int32_t *out_limit, const pt_powertrain *powertrain, pt_drive_mode mode)
    "pt_perf_top_speed": (c_int32, [POINTER(c_double), POINTER(c_int32), POINTER(c_int32), PowertrainHandle, c_int32]),
    # pt_status pt_perf_grade_at(double *out_grade, double *out_angle_rad, int32_t *out_gear, int32_t *out_limit, const pt_powertrain *powertrain, pt_drive_mode mode, double speed_m_s, int32_t gear, int32_t flags)
    "pt_perf_grade_at": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_int32), POINTER(c_int32), PowertrainHandle, c_int32, c_double, c_int32, c_int32]),
    # pt_status pt_perf_max_grade(double *out_grade, double *out_angle_rad, double *out_speed_m_s, int32_t *out_gear, int32_t *out_limit, const pt_powertrain *powertrain, pt_drive_mode mode, int32_t flags)
    "pt_perf_max_grade": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_int32), POINTER(c_int32), PowertrainHandle, c_int32, c_int32]),
    # pt_status pt_perf_accel_time(double *out_time_s, double *out_distance_m, double *out_shift_speeds, size_t cap, size_t *needed, const pt_powertrain *powertrain, pt_drive_mode mode, double from_m_s, double to_m_s, double shift_time_s, int32_t flags)
    "pt_perf_accel_time": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), c_size_t, POINTER(c_size_t), PowertrainHandle, c_int32, c_double, c_double, c_double, c_int32]),
    # pt_status pt_perf_equivalent_mass(double *out_kg, const pt_powertrain *powertrain, pt_drive_mode mode, int32_t gear)
    "pt_perf_equivalent_mass": (c_int32, [POINTER(c_double), PowertrainHandle, c_int32, c_int32]),
    # pt_status pt_perf_curve(double *out_speed_m_s, double *out_value, size_t cap, size_t *needed, const pt_powertrain *powertrain, pt_drive_mode mode, pt_perf_curve_kind kind, int32_t gear, int32_t points, int32_t flags)
    "pt_perf_curve": (c_int32, [POINTER(c_double), POINTER(c_double), c_size_t, POINTER(c_size_t), PowertrainHandle, c_int32, c_int32, c_int32, c_int32, c_int32]),
    # pt_status pt_perf_match(double *out_values, size_t cap, const pt_powertrain *powertrain)
    "pt_perf_match": (c_int32, [POINTER(c_double), c_size_t, PowertrainHandle]),
    # pt_status pt_perf_report_json(char *buf, size_t cap, size_t *needed, int32_t *out_failures, const pt_powertrain *powertrain, int32_t mode, int32_t flags)
    "pt_perf_report_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), POINTER(c_int32), PowertrainHandle, c_int32, c_int32]),
    # pt_status pt_perf_check_text(char *buf, size_t cap, size_t *needed, int32_t *out_failures, const pt_powertrain *powertrain, int32_t flags)
    "pt_perf_check_text": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), POINTER(c_int32), PowertrainHandle, c_int32]),
    # const char *pt_perf_limit_name(int32_t limit)
    "pt_perf_limit_name": (c_char_p, [c_int32]),
    # powertrain/planetary.h
    # pt_status pt_planetary_new_from_json(pt_planetary **out, const char *json, size_t len)
    "pt_planetary_new_from_json": (c_int32, [POINTER(PlanetaryHandle), c_char_p, c_size_t]),
    # pt_status pt_planetary_new_from_file(pt_planetary **out, const char *path)
    "pt_planetary_new_from_file": (c_int32, [POINTER(PlanetaryHandle), c_char_p]),
    # pt_status pt_planetary_new_builtin(pt_planetary **out, const char *name)
    "pt_planetary_new_builtin": (c_int32, [POINTER(PlanetaryHandle), c_char_p]),
    # void pt_planetary_free(pt_planetary *planetary)
    "pt_planetary_free": (None, [PlanetaryHandle]),
    # pt_status pt_planetary_to_json(char *buf, size_t cap, size_t *needed, const pt_planetary *planetary)
    "pt_planetary_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), PlanetaryHandle]),
    # pt_status pt_planetary_roles(pt_pg_member *out_engine, pt_pg_member *out_motor, pt_pg_member *out_output, const pt_planetary *planetary)
    "pt_planetary_roles": (c_int32, [POINTER(c_int32), POINTER(c_int32), POINTER(c_int32), PlanetaryHandle]),
    # pt_status pt_planetary_speed(double *out_w, const pt_planetary *planetary, pt_pg_member unknown, double w_sun, double w_carrier, double w_ring)
    "pt_planetary_speed": (c_int32, [POINTER(c_double), PlanetaryHandle, c_int32, c_double, c_double, c_double]),
    # pt_status pt_planetary_torques(double *out_t_sun, double *out_t_carrier, double *out_t_ring, const pt_planetary *planetary, pt_pg_member known, double torque)
    "pt_planetary_torques": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), PlanetaryHandle, c_int32, c_double]),
    # pt_status pt_planetary_check_speeds(const pt_planetary *planetary, double w_sun, double w_carrier, double w_ring)
    "pt_planetary_check_speeds": (c_int32, [PlanetaryHandle, c_double, c_double, c_double]),
    # pt_status pt_planetary_engine_point(double *out_w_engine, double *out_t_engine, double *out_t_motor, const pt_planetary *planetary, double w_out, double t_out, double w_motor)
    "pt_planetary_engine_point": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), PlanetaryHandle, c_double, c_double, c_double]),
    # pt_status pt_planetary_engine_points(double *out_w_engine, double *out_t_engine, double *out_t_motor, int32_t *out_feasible, const pt_planetary *planetary, double w_out, double t_out, const double *w_motor, size_t n)
    "pt_planetary_engine_points": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_int32), PlanetaryHandle, c_double, c_double, POINTER(c_double), c_size_t]),
    # powertrain/powertrain.h
    # pt_status pt_powertrain_new_from_json(pt_powertrain **out, const char *json, size_t len)
    "pt_powertrain_new_from_json": (c_int32, [POINTER(PowertrainHandle), c_char_p, c_size_t]),
    # pt_status pt_powertrain_new_from_file(pt_powertrain **out, const char *path)
    "pt_powertrain_new_from_file": (c_int32, [POINTER(PowertrainHandle), c_char_p]),
    # pt_status pt_powertrain_new_builtin(pt_powertrain **out, const char *name)
    "pt_powertrain_new_builtin": (c_int32, [POINTER(PowertrainHandle), c_char_p]),
    # pt_status pt_powertrain_open(pt_powertrain **out, const char *what, const char *base_dir)
    "pt_powertrain_open": (c_int32, [POINTER(PowertrainHandle), c_char_p, c_char_p]),
    # void pt_powertrain_free(pt_powertrain *powertrain)
    "pt_powertrain_free": (None, [PowertrainHandle]),
    # pt_status pt_powertrain_to_json(char *buf, size_t cap, size_t *needed, const pt_powertrain *powertrain)
    "pt_powertrain_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), PowertrainHandle]),
    # pt_status pt_powertrain_components(const pt_vehicle **out_vehicle, const pt_engine **out_engine, const pt_motor **out_motor, const pt_battery **out_battery, const pt_gearbox **out_gearbox, const pt_powertrain *powertrain)
    "pt_powertrain_components": (c_int32, [POINTER(VehicleHandle), POINTER(EngineHandle), POINTER(MotorHandle), POINTER(BatteryHandle), POINTER(GearboxHandle), PowertrainHandle]),
    # pt_status pt_powertrain_info(pt_architecture *out_architecture, int32_t *out_gears, const pt_powertrain *powertrain)
    "pt_powertrain_info": (c_int32, [POINTER(c_int32), POINTER(c_int32), PowertrainHandle]),
    # pt_status pt_powertrain_has_mode(int32_t *out_available, const pt_powertrain *powertrain, pt_drive_mode mode)
    "pt_powertrain_has_mode": (c_int32, [POINTER(c_int32), PowertrainHandle, c_int32]),
    # pt_status pt_powertrain_operating_point(double *out_values, size_t cap, const pt_powertrain *powertrain, double speed_m_s, double accel_m_s2, double grade, int32_t gear, double control)
    "pt_powertrain_operating_point": (c_int32, [POINTER(c_double), c_size_t, PowertrainHandle, c_double, c_double, c_double, c_int32, c_double]),
    # pt_status pt_powertrain_max_tractive_force(double *out_force_n, int32_t *out_limit, const pt_powertrain *powertrain, pt_drive_mode mode, int32_t gear, double speed_m_s)
    "pt_powertrain_max_tractive_force": (c_int32, [POINTER(c_double), POINTER(c_int32), PowertrainHandle, c_int32, c_int32, c_double]),
    # powertrain/sim.h
    # pt_status pt_sim_new(pt_sim **out, const pt_powertrain *powertrain)
    "pt_sim_new": (c_int32, [POINTER(SimHandle), PowertrainHandle]),
    # void pt_sim_free(pt_sim *sim)
    "pt_sim_free": (None, [SimHandle]),
    # pt_status pt_sim_phase_of(int32_t *out_phase, const pt_sim *sim)
    "pt_sim_phase_of": (c_int32, [POINTER(c_int32), SimHandle]),
    # pt_status pt_sim_setup(pt_sim *sim)
    "pt_sim_setup": (c_int32, [SimHandle]),
    # pt_status pt_sim_set_param(pt_sim *sim, pt_sim_param id, double value)
    "pt_sim_set_param": (c_int32, [SimHandle, c_int32, c_double]),
    # pt_status pt_sim_get_param(double *out_value, const pt_sim *sim, pt_sim_param id)
    "pt_sim_get_param": (c_int32, [POINTER(c_double), SimHandle, c_int32]),
    # pt_status pt_sim_initialise(pt_sim *sim)
    "pt_sim_initialise": (c_int32, [SimHandle]),
    # pt_status pt_sim_set_input(pt_sim *sim, pt_sim_input id, double value)
    "pt_sim_set_input": (c_int32, [SimHandle, c_int32, c_double]),
    # pt_status pt_sim_get_input(double *out_value, const pt_sim *sim, pt_sim_input id)
    "pt_sim_get_input": (c_int32, [POINTER(c_double), SimHandle, c_int32]),
    # pt_status pt_sim_step(pt_sim *sim)
    "pt_sim_step": (c_int32, [SimHandle]),
    # pt_status pt_sim_get_output(double *out_value, const pt_sim *sim, pt_sim_output id)
    "pt_sim_get_output": (c_int32, [POINTER(c_double), SimHandle, c_int32]),
    # pt_status pt_sim_get_outputs(double *out_values, size_t cap, const pt_sim *sim)
    "pt_sim_get_outputs": (c_int32, [POINTER(c_double), c_size_t, SimHandle]),
    # pt_status pt_sim_snapshot(char *buf, size_t cap, size_t *needed, const pt_sim *sim)
    "pt_sim_snapshot": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), SimHandle]),
    # pt_status pt_sim_restore(pt_sim *sim, const char *buf, size_t len)
    "pt_sim_restore": (c_int32, [SimHandle, c_char_p, c_size_t]),
    # pt_status pt_sim_terminate(pt_sim *sim)
    "pt_sim_terminate": (c_int32, [SimHandle]),
    # pt_status pt_sim_reset(pt_sim *sim)
    "pt_sim_reset": (c_int32, [SimHandle]),
    # pt_status pt_sim_run_cycle(double *out_summary, size_t summary_cap, double *out_series, size_t series_cap, size_t *out_rows, pt_sim *sim, const pt_cycle *cycle, int32_t decimation)
    "pt_sim_run_cycle": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_double), c_size_t, POINTER(c_size_t), SimHandle, CycleHandle, c_int32]),
    # pt_status pt_sim_param_id(int32_t *out_id, const char *name)
    "pt_sim_param_id": (c_int32, [POINTER(c_int32), c_char_p]),
    # pt_status pt_sim_input_id(int32_t *out_id, const char *name)
    "pt_sim_input_id": (c_int32, [POINTER(c_int32), c_char_p]),
    # pt_status pt_sim_output_id(int32_t *out_id, const char *name)
    "pt_sim_output_id": (c_int32, [POINTER(c_int32), c_char_p]),
    # const char *pt_sim_param_name(int32_t id)
    "pt_sim_param_name": (c_char_p, [c_int32]),
    # const char *pt_sim_input_name(int32_t id)
    "pt_sim_input_name": (c_char_p, [c_int32]),
    # const char *pt_sim_output_name(int32_t id)
    "pt_sim_output_name": (c_char_p, [c_int32]),
    # powertrain/sizing.h
    # pt_status pt_sizing_new(pt_sizing **out, const pt_powertrain *base, const pt_cycle *cycle)
    "pt_sizing_new": (c_int32, [POINTER(SizingHandle), PowertrainHandle, CycleHandle]),
    # pt_status pt_sizing_new_from_json(pt_sizing **out, const char *json, size_t len)
    "pt_sizing_new_from_json": (c_int32, [POINTER(SizingHandle), c_char_p, c_size_t]),
    # pt_status pt_sizing_new_from_file(pt_sizing **out, const char *path)
    "pt_sizing_new_from_file": (c_int32, [POINTER(SizingHandle), c_char_p]),
    # void pt_sizing_free(pt_sizing *sizing)
    "pt_sizing_free": (None, [SizingHandle]),
    # pt_status pt_sizing_set_param(pt_sizing *sizing, pt_sizing_param param, double value)
    "pt_sizing_set_param": (c_int32, [SizingHandle, c_int32, c_double]),
    # pt_status pt_sizing_set_progress(pt_sizing *sizing, pt_progress_fn progress, void *user_data)
    "pt_sizing_set_progress": (c_int32, [SizingHandle, PROGRESS_FN, c_void_p]),
    # pt_status pt_sizing_get_param(double *out_value, const pt_sizing *sizing, pt_sizing_param param)
    "pt_sizing_get_param": (c_int32, [POINTER(c_double), SizingHandle, c_int32]),
    # pt_status pt_sizing_configuration(double *out, size_t cap, const pt_sizing *sizing, double displacement_factor, double motor_torque_factor)
    "pt_sizing_configuration": (c_int32, [POINTER(c_double), c_size_t, SizingHandle, c_double, c_double]),
    # pt_status pt_sizing_sweep(pt_sizing *sizing, const double *factors, size_t n, int32_t terrain)
    "pt_sizing_sweep": (c_int32, [SizingHandle, POINTER(c_double), c_size_t, c_int32]),
    # size_t pt_sizing_point_count(const pt_sizing *sizing)
    "pt_sizing_point_count": (c_size_t, [SizingHandle]),
    # pt_status pt_sizing_point(double *out, size_t cap, const pt_sizing *sizing, size_t i)
    "pt_sizing_point": (c_int32, [POINTER(c_double), c_size_t, SizingHandle, c_size_t]),
    # pt_status pt_sizing_optimum(size_t *out_index, const pt_sizing *sizing)
    "pt_sizing_optimum": (c_int32, [POINTER(c_size_t), SizingHandle]),
    # pt_status pt_sizing_sensitivity(double *out_fuel_change, int32_t *out_feasible, double *out_avg_per_10, pt_sizing *sizing, pt_sizing_parameter which, const double *changes, size_t n, double displacement_factor)
    "pt_sizing_sensitivity": (c_int32, [POINTER(c_double), POINTER(c_int32), POINTER(c_double), SizingHandle, c_int32, POINTER(c_double), c_size_t, c_double]),
    # pt_status pt_sizing_study_json(char *buf, size_t cap, size_t *needed, pt_sizing *sizing)
    "pt_sizing_study_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), SizingHandle]),
    # pt_status pt_sizing_study_points(double *buf, size_t cap, size_t *needed, pt_sizing *sizing)
    "pt_sizing_study_points": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), SizingHandle]),
    # pt_status pt_sizing_study_sensitivity(double *buf, size_t cap, size_t *needed, pt_sizing *sizing)
    "pt_sizing_study_sensitivity": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), SizingHandle]),
    # pt_status pt_sizing_study_changes(double *buf, size_t cap, size_t *needed, const pt_sizing *sizing)
    "pt_sizing_study_changes": (c_int32, [POINTER(c_double), c_size_t, POINTER(c_size_t), SizingHandle]),
    # powertrain/spec.h
    # pt_status pt_spec_to_powertrain_json(char *buf, size_t cap, size_t *needed, const char *json, size_t len)
    "pt_spec_to_powertrain_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), c_char_p, c_size_t]),
    # pt_status pt_powertrain_new_from_spec_json(pt_powertrain **out, const char *json, size_t len)
    "pt_powertrain_new_from_spec_json": (c_int32, [POINTER(PowertrainHandle), c_char_p, c_size_t]),
    # powertrain/status.h
    # const char *pt_status_name(pt_status status)
    "pt_status_name": (c_char_p, [c_int32]),
    # const char *pt_status_description(pt_status status)
    "pt_status_description": (c_char_p, [c_int32]),
    # const char *pt_last_error(void)
    "pt_last_error": (c_char_p, []),
    # pt_status pt_last_status(void)
    "pt_last_status": (c_int32, []),
    # void pt_clear_error(void)
    "pt_clear_error": (None, []),
    # size_t pt_warning_count(void)
    "pt_warning_count": (c_size_t, []),
    # const char *pt_warning_text(size_t index)
    "pt_warning_text": (c_char_p, [c_size_t]),
    # const char *pt_warning_pointer(size_t index)
    "pt_warning_pointer": (c_char_p, [c_size_t]),
    # powertrain/table.h
    # pt_status pt_table1d_new(pt_table1d **out, const double *x, const double *y, size_t n, pt_extrapolation policy)
    "pt_table1d_new": (c_int32, [POINTER(Table1dHandle), POINTER(c_double), POINTER(c_double), c_size_t, c_int32]),
    # void pt_table1d_free(pt_table1d *table)
    "pt_table1d_free": (None, [Table1dHandle]),
    # pt_status pt_table1d_eval(double *out_y, const pt_table1d *table, double x)
    "pt_table1d_eval": (c_int32, [POINTER(c_double), Table1dHandle, c_double]),
    # pt_status pt_table1d_eval_array(double *out_y, const pt_table1d *table, const double *x, size_t n)
    "pt_table1d_eval_array": (c_int32, [POINTER(c_double), Table1dHandle, POINTER(c_double), c_size_t]),
    # pt_status pt_table2d_new(pt_table2d **out, const double *x, size_t nx, const double *y, size_t ny, const double *z, pt_extrapolation policy)
    "pt_table2d_new": (c_int32, [POINTER(Table2dHandle), POINTER(c_double), c_size_t, POINTER(c_double), c_size_t, POINTER(c_double), c_int32]),
    # void pt_table2d_free(pt_table2d *table)
    "pt_table2d_free": (None, [Table2dHandle]),
    # pt_status pt_table2d_eval(double *out_z, const pt_table2d *table, double x, double y)
    "pt_table2d_eval": (c_int32, [POINTER(c_double), Table2dHandle, c_double, c_double]),
    # pt_status pt_table2d_eval_array(double *out_z, const pt_table2d *table, const double *x, const double *y, size_t n)
    "pt_table2d_eval_array": (c_int32, [POINTER(c_double), Table2dHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_table1d_new_from_json(pt_table1d **out, const char *json, size_t len)
    "pt_table1d_new_from_json": (c_int32, [POINTER(Table1dHandle), c_char_p, c_size_t]),
    # pt_status pt_table2d_new_from_json(pt_table2d **out, const char *json, size_t len)
    "pt_table2d_new_from_json": (c_int32, [POINTER(Table2dHandle), c_char_p, c_size_t]),
    # powertrain/vehicle.h
    # pt_status pt_vehicle_new_from_json(pt_vehicle **out, const char *json, size_t len)
    "pt_vehicle_new_from_json": (c_int32, [POINTER(VehicleHandle), c_char_p, c_size_t]),
    # pt_status pt_vehicle_new_from_file(pt_vehicle **out, const char *path)
    "pt_vehicle_new_from_file": (c_int32, [POINTER(VehicleHandle), c_char_p]),
    # void pt_vehicle_free(pt_vehicle *vehicle)
    "pt_vehicle_free": (None, [VehicleHandle]),
    # pt_status pt_vehicle_to_json(char *buf, size_t cap, size_t *needed, const pt_vehicle *vehicle)
    "pt_vehicle_to_json": (c_int32, [c_char_p, c_size_t, POINTER(c_size_t), VehicleHandle]),
    # pt_status pt_vehicle_get_body(pt_vehicle_body *out, const pt_vehicle *vehicle)
    "pt_vehicle_get_body": (c_int32, [POINTER(c_int32), VehicleHandle]),
    # pt_status pt_vehicle_param_of(double *out, const pt_vehicle *vehicle, pt_vehicle_param_id which)
    "pt_vehicle_param_of": (c_int32, [POINTER(c_double), VehicleHandle, c_int32]),
    # pt_status pt_vehicle_param(double *out, const pt_vehicle *vehicle, const char *name)
    "pt_vehicle_param": (c_int32, [POINTER(c_double), VehicleHandle, c_char_p]),
    # pt_status pt_vehicle_equivalent_mass(double *out_kg, const pt_vehicle *vehicle, double extra_inertia_kg_m2)
    "pt_vehicle_equivalent_mass": (c_int32, [POINTER(c_double), VehicleHandle, c_double]),
    # pt_status pt_vehicle_forces(double *out_roll_n, double *out_aero_n, double *out_grade_n, double *out_inertia_n, const pt_vehicle *vehicle, double speed_m_s, double accel_m_s2, double grade)
    "pt_vehicle_forces": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), VehicleHandle, c_double, c_double, c_double]),
    # pt_status pt_vehicle_forces_array(double *out_roll_n, double *out_aero_n, double *out_grade_n, double *out_inertia_n, const pt_vehicle *vehicle, const double *speed_m_s, const double *accel_m_s2, const double *grade, size_t n)
    "pt_vehicle_forces_array": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), VehicleHandle, POINTER(c_double), POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_vehicle_tractive_force(double *out_force_n, double *out_power_w, const pt_vehicle *vehicle, double speed_m_s, double accel_m_s2, double grade)
    "pt_vehicle_tractive_force": (c_int32, [POINTER(c_double), POINTER(c_double), VehicleHandle, c_double, c_double, c_double]),
    # pt_status pt_vehicle_tractive_force_array(double *out_force_n, double *out_power_w, const pt_vehicle *vehicle, const double *speed_m_s, const double *accel_m_s2, const double *grade, size_t n)
    "pt_vehicle_tractive_force_array": (c_int32, [POINTER(c_double), POINTER(c_double), VehicleHandle, POINTER(c_double), POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_vehicle_max_tractive_force(double *out_force_n, const pt_vehicle *vehicle, double speed_m_s, double grade)
    "pt_vehicle_max_tractive_force": (c_int32, [POINTER(c_double), VehicleHandle, c_double, c_double]),
    # pt_status pt_vehicle_max_tractive_force_array(double *out_force_n, const pt_vehicle *vehicle, const double *speed_m_s, const double *grade, size_t n)
    "pt_vehicle_max_tractive_force_array": (c_int32, [POINTER(c_double), VehicleHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_vehicle_dynamic_factor(double *out_d, const pt_vehicle *vehicle, double speed_m_s, double tractive_force_n)
    "pt_vehicle_dynamic_factor": (c_int32, [POINTER(c_double), VehicleHandle, c_double, c_double]),
    # pt_status pt_vehicle_dynamic_factor_array(double *out_d, const pt_vehicle *vehicle, const double *speed_m_s, const double *tractive_force_n, size_t n)
    "pt_vehicle_dynamic_factor_array": (c_int32, [POINTER(c_double), VehicleHandle, POINTER(c_double), POINTER(c_double), c_size_t]),
    # pt_status pt_vehicle_terrain_id(int32_t *out, const pt_vehicle *vehicle, const char *name)
    "pt_vehicle_terrain_id": (c_int32, [POINTER(c_int32), VehicleHandle, c_char_p]),
    # pt_status pt_vehicle_track_forces(double *out_outer_n, double *out_inner_n, double *out_sum_n, double *out_power_w, const pt_vehicle *vehicle, double speed_m_s, double accel_m_s2, double grade, double radius_m, int32_t terrain)
    "pt_vehicle_track_forces": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), VehicleHandle, c_double, c_double, c_double, c_double, c_int32]),
    # pt_status pt_vehicle_track_forces_array(double *out_outer_n, double *out_inner_n, double *out_sum_n, double *out_power_w, const pt_vehicle *vehicle, const double *speed_m_s, const double *accel_m_s2, const double *grade, const double *radius_m, const int32_t *terrain, size_t n)
    "pt_vehicle_track_forces_array": (c_int32, [POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), VehicleHandle, POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_double), POINTER(c_int32), c_size_t]),
    # powertrain/version.h
    # const char *pt_version_string(void)
    "pt_version_string": (c_char_p, []),
    # int32_t pt_version_number(void)
    "pt_version_number": (c_int32, []),
}
