"""One exception class per pt_status, all deriving from PowertrainError.

The class name is the status name in CamelCase (PT_E_RANGE -> RangeError).
Two carry a "Pt" prefix to stay clear of Python built-ins (PtIOError,
PtMemoryError); each also derives from the matching built-in where one
fits (ValueError, LookupError, OSError, MemoryError)."""


class PowertrainError(Exception):
    """A libpowertrain call failed. `status` is the PT_ name, `code` the number,
    `message` the library's pt_last_error()."""

    def __init__(self, code, status, message):
        super().__init__("%s: %s" % (status, message))
        self.code = code
        self.status = status
        self.message = message


class InvalidArgError(PowertrainError, ValueError): pass
class PtMemoryError(PowertrainError, MemoryError): pass
class ParseError(PowertrainError, ValueError): pass
class SchemaError(PowertrainError, ValueError): pass
class RangeError(PowertrainError, ValueError): pass
class PtIOError(PowertrainError, OSError): pass
class BufferTooSmallError(PowertrainError): pass
class NotFoundError(PowertrainError, LookupError): pass
class InfeasibleError(PowertrainError): pass
class StateError(PowertrainError): pass
class CancelledError(PowertrainError): pass
class UnsupportedError(PowertrainError): pass
class LimitError(PowertrainError): pass
class InternalError(PowertrainError): pass


BY_STATUS = {
    "PT_E_INVALID_ARG": InvalidArgError,
    "PT_E_NOMEM": PtMemoryError,
    "PT_E_PARSE": ParseError,
    "PT_E_SCHEMA": SchemaError,
    "PT_E_RANGE": RangeError,
    "PT_E_IO": PtIOError,
    "PT_E_BUFFER_TOO_SMALL": BufferTooSmallError,
    "PT_E_NOT_FOUND": NotFoundError,
    "PT_E_INFEASIBLE": InfeasibleError,
    "PT_E_STATE": StateError,
    "PT_E_CANCELLED": CancelledError,
    "PT_E_UNSUPPORTED": UnsupportedError,
    "PT_E_LIMIT": LimitError,
    "PT_E_INTERNAL": InternalError,
}


def error_for(code, status, message):
    return BY_STATUS.get(status, PowertrainError)(code, status, message)
