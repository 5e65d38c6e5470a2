"""A vehicle from its spec sheet: conventional, hybrid or BEV (include/powertrain/spec.h).

    doc = powertrain.spec_to_powertrain({"type": "spec_sheet", "test_weight_lb": 3375, ...})
    print(doc["defaults_notes"])                 # what the builder chose
    car = powertrain.powertrain_from_spec(spec)  # a Powertrain

A spec may be a dict, a JSON str or bytes (docs/json.md "spec_sheet").
"""
import json

from ._native import call_text, lib
from .powertrain_ import Powertrain


def _bytes(spec):
    if isinstance(spec, dict):
        return json.dumps(spec).encode()
    return spec.encode() if isinstance(spec, str) else bytes(spec)


def spec_to_powertrain(spec):
    """The powertrain document (a dict) the spec sheet builds, with its "defaults_notes"."""
    data = _bytes(spec)
    return json.loads(call_text(lib.pt_spec_to_powertrain_json, data, len(data)))


def powertrain_from_spec(spec):
    """A Powertrain built from a spec sheet."""
    return Powertrain._from_json_text(lib.pt_powertrain_new_from_spec_json, _bytes(spec))
