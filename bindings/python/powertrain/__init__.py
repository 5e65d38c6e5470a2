"""libpowertrain for Python: vehicle powertrain simulation and hybrid energy
management, over the library's C ABI with ctypes (standard library only;
results are numpy arrays when numpy is importable, lists otherwise).

    import powertrain
    print(powertrain.__version__)
    print(powertrain.check(open("vehicle.json").read()))
"""
from ._errors import *  # noqa: F401,F403  (the exception classes)
from ._errors import PowertrainError
from ._native import lib as _lib
from .core import Table1D, Table2D, builtin_text, builtins, check, check_file, document_types
from .engine import Engine

__version__ = _lib.pt_version_string().decode()
version_number = _lib.pt_version_number()
library_path = _lib.path

__all__ = ["PowertrainError", "Engine", "Table1D", "Table2D", "builtins", "builtin_text", "check", "check_file",
           "document_types", "__version__"]
