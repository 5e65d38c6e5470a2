"""libpowertrain for Python: vehicle powertrain simulation and hybrid energy
management, over the library's C ABI with ctypes (standard library only;
results are numpy arrays when numpy is importable, lists otherwise).

    import powertrain
    print(powertrain.__version__)
    print(powertrain.check(open("vehicle.json").read()))
    print(powertrain.check_file("vehicle.json").warnings)  # unlikely values
"""
from ._errors import *  # noqa: F401,F403  (the exception classes)
from ._errors import PowertrainError
from ._native import lib as _lib
from .driveline import Clutch, Coupler, Gearbox, Planetary
from .core import Description, Table1D, Table2D, builtin_text, builtins, check, check_file, document_types, last_warnings
from .dp import DP
from .vehicle import Vehicle
from .cycle import Cycle
from .motor import Motor
from .battery import Battery
from .engine import Engine
from .powertrain_ import Powertrain
from .sim import Sim
from .backward import BackwardSimulation
from .dpmodel import PowertrainDP, ecms, optimal_dp
from . import results, sizing
from .spec import powertrain_from_spec, spec_to_powertrain

__version__ = _lib.pt_version_string().decode()
version_number = _lib.pt_version_number()
library_path = _lib.path

__all__ = [
    "BackwardSimulation",
    "Battery",
    "Clutch",
    "Coupler",
    "Cycle",
    "DP",
    "Description",
    "Engine",
    "Gearbox",
    "Motor",
    "Planetary",
    "Powertrain",
    "PowertrainDP",
    "PowertrainError",
    "Sim",
    "Table1D",
    "Table2D",
    "Vehicle",
    "builtin_text",
    "builtins",
    "check",
    "check_file",
    "document_types",
    "last_warnings",
    "ecms",
    "optimal_dp",
    "powertrain_from_spec",
    "spec_to_powertrain",
    "__version__",
]
