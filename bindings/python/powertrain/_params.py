"""The library's parameter and id tables (include/powertrain/param.h), read
at import time: every name -> id table, count and offset of the binding
comes from here, none is copied by hand.

    from ._params import family
    fig = family("dpmodel_figure")
    fig.ids["fuel_g"], fig.names[0], fig.count, fig.entry("fuel_g").unit
"""
import collections
import ctypes
import math

from ._native import check as _check, lib

Entry = collections.namedtuple("Entry", "id name symbol unit lo hi default flags doc")

# pt_param_flag bits
INTEGER, NAN_OK, NARROWED, SETTABLE, LO_OPEN = 1, 2, 4, 8, 16


class Family:
    """One family: entries in table order, ids by name, names by id."""

    def __init__(self, key, entries):
        self.key = key
        self.entries = entries
        self.ids = {e.name: e.id for e in entries}
        self.count = len(entries)
        # by id (ids are 0..n-1 for the id families; parameters may start at 1)
        self.names = [e.name for e in sorted(entries, key=lambda e: e.id)]
        self._by_name = {e.name: e for e in entries}

    def entry(self, name):
        try:
            return self._by_name[name]
        except KeyError:
            raise KeyError("unknown %s %r (known: %s)" % (self.key, name, ", ".join(sorted(self.ids)))) from None

    def name_of(self, id_):
        for e in self.entries:
            if e.id == id_:
                return e.name
        raise KeyError("no %s with id %d" % (self.key, id_))


def _text(fn, f, i):
    v = fn(f, i)
    return v.decode("utf-8") if v is not None else ""


def _read(f):
    entries = []
    for i in range(lib.pt_param_count(f)):
        id_, flags = ctypes.c_int32(), ctypes.c_int32()
        lo, hi, dflt = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_param_describe(ctypes.byref(id_), ctypes.byref(lo), ctypes.byref(hi), ctypes.byref(dflt),
                                     ctypes.byref(flags), f, i))
        entries.append(Entry(id_.value, _text(lib.pt_param_name, f, i), _text(lib.pt_param_symbol, f, i),
                             _text(lib.pt_param_unit, f, i), lo.value, hi.value,
                             None if math.isnan(dflt.value) else dflt.value, flags.value, _text(lib.pt_param_doc, f, i)))
    return Family(lib.pt_param_family_name(f).decode(), entries)


def _all():
    out, f = {}, 0
    while lib.pt_param_family_name(f) is not None:
        fam = _read(f)
        out[fam.key] = fam
        f += 1
    return out


FAMILIES = _all()


def family(key):
    """The Family of a key of powertrain/param.h's PT_PARAM_FAMILY_LIST ("dp_param", "sim_output", ...)."""
    return FAMILIES[key]
