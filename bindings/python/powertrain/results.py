"""Named results: what a call returns as several values, each named with its
unit (a named tuple, so `power_w, speed = engine.rated_power()` still works
and `engine.rated_power().power_w` reads as what it is)."""
from collections import namedtuple

# the names of pt_op_reason (powertrain.h): why an operating point is infeasible
from ._params import family

OP_REASONS = family("op_reason").names  # pt_op_reason by id, from the library's table

RatedPower = namedtuple("RatedPower", "power_w speed_rad_s")
OptimalPoint = namedtuple("OptimalPoint", "speed_rad_s torque_nm fuel_rate_g_s")
WillansFit = namedtuple("WillansFit", "engine rms_error_g_s relative_rms_error")
OpenCircuit = namedtuple("OpenCircuit", "voltage_v resistance_discharge_ohm resistance_charge_ohm")
PowerLimits = namedtuple("PowerLimits", "discharge_w charge_w")
Flagged = namedtuple("Flagged", "values flags")
CycleSample = namedtuple("CycleSample", "time_s speed_m_s grade")
CycleStep = namedtuple("CycleStep", "speed_m_s accel_m_s2 grade")
GearEfficiency = namedtuple("GearEfficiency", "forward reverse")
ShaftPoint = namedtuple("ShaftPoint", "speed_rad_s torque_nm")
ClutchTorque = namedtuple("ClutchTorque", "friction_torque_nm output_torque_nm state")
CouplerOutput = namedtuple("CouplerOutput", "torque_nm speed_rad_s")
CouplerSpeeds = namedtuple("CouplerSpeeds", "input1_rad_s input2_rad_s")
CouplerSplit = namedtuple("CouplerSplit", "input1_torque_nm input2_torque_nm")
EnginePoint = namedtuple("EnginePoint", "engine_speed_rad_s engine_torque_nm motor_torque_nm")
EnginePoints = namedtuple("EnginePoints", "engine_speed_rad_s engine_torque_nm motor_torque_nm feasible")
TractiveForce = namedtuple("TractiveForce", "force_n limit")
Curve = namedtuple("Curve", "speed_m_s value")
TargetsCheck = namedtuple("TargetsCheck", "failures text")
Range = namedtuple("Range", "range_m repetitions")
Infeasibility = namedtuple("Infeasibility", "stage reason")


class Table(dict):
    """Per-step results: column name -> values (numpy arrays when numpy is
    present, lists otherwise), every column of one length. ``to_pandas()``
    gives a pandas DataFrame (pandas needed); ``rows()`` dicts per step."""

    def __init__(self, columns):
        super().__init__(columns)
        lengths = {len(v) for v in self.values()}
        if len(lengths) > 1:
            raise ValueError("columns of different lengths: %s" % {k: len(v) for k, v in self.items()})

    def __len__(self):  # the steps, not the columns
        return len(next(iter(self.values()))) if dict.__len__(self) else 0

    @property
    def columns(self):
        return list(self.keys())

    def rows(self):
        """One dict per step."""
        keys = self.columns
        return [dict(zip(keys, vals)) for vals in zip(*(self[k] for k in keys))]

    def to_pandas(self):
        """A pandas DataFrame of the columns (ImportError without pandas)."""
        try:
            import pandas
        except ImportError:
            raise ImportError("to_pandas() needs pandas (Debian: apt-get install python3-pandas); "
                              "the columns are available as they are (numpy arrays or lists)") from None
        return pandas.DataFrame({k: list(v) if not hasattr(v, "dtype") else v for k, v in self.items()})
