"""Loading libpowertrain with ctypes and declaring every C function.

The library is looked for, in order: the path in the PT_LIBRARY environment
variable; the location recorded at install time (_install.py, written by
``meson install``); a build tree next to this package (build/lib); the
system's library search path. A library of another major version is refused.
"""
import ctypes
import ctypes.util
import os

from . import _errors

EXPECTED_MAJOR = 0

c_double_p = ctypes.POINTER(ctypes.c_double)
c_size_t_p = ctypes.POINTER(ctypes.c_size_t)
c_char_pp = ctypes.POINTER(ctypes.c_char_p)
status = ctypes.c_int32
handle = ctypes.c_void_p
handle_p = ctypes.POINTER(ctypes.c_void_p)

# name: (restype, [argtypes]). Every exported function is listed; the abi
# test suite fails if one is missing.
FUNCTIONS = {
    # status.h
    "pt_status_name": (ctypes.c_char_p, [status]),
    "pt_status_description": (ctypes.c_char_p, [status]),
    "pt_last_error": (ctypes.c_char_p, []),
    "pt_last_status": (status, []),
    "pt_clear_error": (None, []),
    # version.h
    "pt_version_string": (ctypes.c_char_p, []),
    "pt_version_number": (ctypes.c_int32, []),
    # table.h
    "pt_table1d_new": (status, [handle_p, c_double_p, c_double_p, ctypes.c_size_t, ctypes.c_int32]),
    "pt_table1d_new_from_json": (status, [handle_p, ctypes.c_char_p, ctypes.c_size_t]),
    "pt_table1d_free": (None, [handle]),
    "pt_table1d_eval": (status, [c_double_p, handle, ctypes.c_double]),
    "pt_table1d_eval_array": (status, [c_double_p, handle, c_double_p, ctypes.c_size_t]),
    "pt_table2d_new": (status, [handle_p, c_double_p, ctypes.c_size_t, c_double_p, ctypes.c_size_t,
                                c_double_p, ctypes.c_int32]),
    "pt_table2d_new_from_json": (status, [handle_p, ctypes.c_char_p, ctypes.c_size_t]),
    "pt_table2d_free": (None, [handle]),
    "pt_table2d_eval": (status, [c_double_p, handle, ctypes.c_double, ctypes.c_double]),
    "pt_table2d_eval_array": (status, [c_double_p, handle, c_double_p, c_double_p, ctypes.c_size_t]),
    # builtin.h
    "pt_builtin_count": (ctypes.c_size_t, []),
    "pt_builtin_info": (status, [c_char_pp, c_char_pp, c_char_pp, ctypes.c_size_t]),
    "pt_builtin_text": (status, [ctypes.c_char_p, ctypes.c_size_t, c_size_t_p, ctypes.c_char_p, ctypes.c_char_p]),
    # check.h
    "pt_check_json": (status, [ctypes.c_char_p, ctypes.c_size_t, c_size_t_p, ctypes.c_char_p, ctypes.c_size_t]),
    "pt_check_file": (status, [ctypes.c_char_p, ctypes.c_size_t, c_size_t_p, ctypes.c_char_p]),
    "pt_check_types": (ctypes.c_char_p, []),
    # engine.h
    "pt_engine_new_from_json": (status, [handle_p, ctypes.c_char_p, ctypes.c_size_t]),
    "pt_engine_new_from_file": (status, [handle_p, ctypes.c_char_p]),
    "pt_engine_new_builtin": (status, [handle_p, ctypes.c_char_p]),
    "pt_engine_to_json": (status, [ctypes.c_char_p, ctypes.c_size_t, c_size_t_p, handle]),
    "pt_engine_free": (None, [handle]),
    "pt_engine_get_model": (status, [ctypes.POINTER(ctypes.c_int32), handle]),
    "pt_engine_rated_power": (status, [c_double_p, c_double_p, handle]),
    "pt_engine_speed_limits": (status, [c_double_p, c_double_p, c_double_p, c_double_p, handle]),
    "pt_engine_properties": (status, [c_double_p, c_double_p, c_double_p, c_double_p, c_double_p, handle]),
    "pt_engine_willans_parameters": (status, [c_double_p, c_double_p, c_double_p, ctypes.POINTER(ctypes.c_int32),
                                              handle]),
    "pt_engine_max_torque": (status, [c_double_p, handle, ctypes.c_double]),
    "pt_engine_max_torque_array": (status, [c_double_p, handle, c_double_p, ctypes.c_size_t]),
    "pt_engine_drag_torque": (status, [c_double_p, handle, ctypes.c_double]),
    "pt_engine_drag_torque_array": (status, [c_double_p, handle, c_double_p, ctypes.c_size_t]),
    "pt_engine_fuel_rate": (status, [c_double_p, handle, ctypes.c_double, ctypes.c_double]),
    "pt_engine_fuel_rate_array": (status, [c_double_p, handle, c_double_p, c_double_p, ctypes.c_size_t]),
    "pt_engine_bsfc": (status, [c_double_p, handle, ctypes.c_double, ctypes.c_double]),
    "pt_engine_bsfc_array": (status, [c_double_p, handle, c_double_p, c_double_p, ctypes.c_size_t]),
    "pt_engine_efficiency": (status, [c_double_p, handle, ctypes.c_double, ctypes.c_double]),
    "pt_engine_efficiency_array": (status, [c_double_p, handle, c_double_p, c_double_p, ctypes.c_size_t]),
    "pt_engine_optimal_point": (status, [c_double_p, c_double_p, c_double_p, handle, ctypes.c_double]),
    "pt_engine_optimal_line": (status, [c_double_p, c_double_p, c_double_p, c_double_p, ctypes.c_size_t,
                                        c_size_t_p, handle]),
    "pt_engine_torque_response": (status, [c_double_p, handle, ctypes.c_double, ctypes.c_double,
                                           ctypes.c_double]),
    "pt_engine_scale_power": (status, [handle_p, handle, ctypes.c_double]),
    "pt_engine_scale_displacement": (status, [handle_p, handle, ctypes.c_double]),
    "pt_engine_scale_bore_to_stroke": (status, [handle_p, handle, ctypes.c_double]),
    "pt_engine_fit_willans": (status, [handle_p, c_double_p, c_double_p, handle, ctypes.c_double,
                                       ctypes.c_double, ctypes.c_int32]),
}


def _candidates():
    env = os.environ.get("PT_LIBRARY")
    if env:
        yield env
        return
    try:
        from . import _install  # written by meson install
        yield _install.LIBRARY
    except ImportError:
        pass
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.normpath(os.path.join(here, "..", "..", ".."))
    for build in ("build", "builddir", "_build"):
        yield os.path.join(root, build, "lib", "libpowertrain.so.%d" % EXPECTED_MAJOR)
    found = ctypes.util.find_library("powertrain")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path + " (missing)")
            continue
        try:
            lib = ctypes.CDLL(path)
        except OSError as e:
            tried.append("%s (%s)" % (path, e))
            continue
        lib.pt_version_number.restype = ctypes.c_int32
        number = lib.pt_version_number()
        if number // 10000 != EXPECTED_MAJOR:
            raise ImportError("libpowertrain at %s is version %d.%d, this binding needs major version %d"
                              % (path, number // 10000, number // 100 % 100, EXPECTED_MAJOR))
        for name, (restype, argtypes) in FUNCTIONS.items():
            fn = getattr(lib, name)
            fn.restype = restype
            fn.argtypes = argtypes
        lib.path = path
        return lib
    raise ImportError("libpowertrain not found; set PT_LIBRARY to the library's path. Tried: "
                      + "; ".join(tried or ["nothing"]))


lib = _load()


def check(code):
    """Raise the exception class of a non-zero status, carrying pt_last_error()."""
    if code != 0:
        raise _errors.error_for(code, lib.pt_status_name(code).decode(), lib.pt_last_error().decode("utf-8", "replace"))
    return code


def call_text(fn, *args):
    """Call a `(char *buf, size_t cap, size_t *needed, ...)` function and return the text."""
    needed = ctypes.c_size_t(0)
    cap = 1024
    while True:
        buf = ctypes.create_string_buffer(cap)
        code = fn(buf, cap, ctypes.byref(needed), *args)
        if code == -7 and needed.value > cap:  # PT_E_BUFFER_TOO_SMALL
            cap = needed.value
            continue
        check(code)
        return buf.value.decode("utf-8")


def doubles(values):
    """A ctypes double array from any sequence (or numpy array)."""
    values = list(values) if not hasattr(values, "tolist") else values.tolist()
    return (ctypes.c_double * len(values))(*values)
