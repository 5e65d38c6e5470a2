"""The workbench's input fields (powertrain.web.fields): each shows the
valid range of its key as docs/json.md states it, so the page and the
reference cannot drift apart; each points at a key the library reads."""
import json
import os
import re
import unittest

import powertrain
from powertrain.web import fields

HERE = os.path.dirname(os.path.abspath(__file__))
JSON_MD = os.path.join(HERE, "..", "..", "docs", "json.md")
HEV = os.path.join(HERE, "..", "..", "examples", "vehicles", "paper000_hev.json")
SECTIONS = {"vehicle": "## vehicle", "gearbox": "## gearbox", "motor": "## motor", "coupler": "## torque_coupler",
            "battery": "## battery", "engine": "## Engine", "targets": "## Performance targets"}
# the engine's rated power is set through its "scale" object (pt_engine_scale_power), whose
# json.md row describes the object; the field states the range of the value it takes
NOT_A_ROW = {"engine_power"}


def table_rows(text, heading):
    """{key: range cell} of the tables under a level-2 heading of json.md."""
    start = text.index("\n" + heading)
    end = text.find("\n## ", start + 1)
    section = text[start:end if end > 0 else len(text)]
    rows, col = {}, None
    for line in section.splitlines():
        if not line.startswith("|"):
            col = None
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if col is None:
            col = next((i for i, c in enumerate(cells) if c.startswith("range")), None)
            continue
        if col is None or set(cells[0]) <= set("-: "):
            continue
        for key in re.findall(r"`([a-z0-9_]+)`", cells[0]):
            rows.setdefault(key, cells[col])  # the first table that names a key (the models share keys)
    return rows


class TestFields(unittest.TestCase):
    def test_ranges_are_those_of_json_md(self):
        if not os.path.exists(JSON_MD):
            self.skipTest("docs/json.md is not here (an installed package)")
        with open(JSON_MD, encoding="utf-8") as f:
            text = f.read()
        checked = 0
        for f in fields.FIELDS:
            d = fields.BY_ID[f[0]]
            if d["id"] in NOT_A_ROW:
                continue
            component, key = d["pointer"].strip("/").split("/")[:2]
            rows = table_rows(text, SECTIONS[component])
            self.assertIn(key, rows, d["id"])
            # the range itself; what json.md adds after a ";" (the rule, the paper's symbol) stays there
            self.assertIn(d["range"], (rows[key], rows[key].split(";")[0]), d["id"])
            checked += 1
        self.assertEqual(checked, len(fields.FIELDS) - len(NOT_A_ROW))

    def test_every_field_is_read_by_the_library(self):
        # each field of paper 000's hybrid is found in the resolved document, and an edit of it
        # to an absurd value is refused by the library naming that field's pointer
        with open(HEV, encoding="utf-8") as f:
            doc = json.load(f)
        with powertrain.Powertrain.from_json(doc) as pt:
            from powertrain.web.api import resolve
            have = {v["id"] for v in fields.page_values(resolve(pt))}
        self.assertEqual(have, set(fields.BY_ID))
        for fid in sorted(fields.BY_ID):
            d = fields.BY_ID[fid]
            edited = fields.apply_edit(doc, fid, "-1")
            with self.assertRaises(powertrain.PowertrainError, msg=fid) as cm:
                powertrain.Powertrain.from_json(edited).close()
            self.assertTrue(cm.exception.message.startswith(d["pointer"]), (fid, cm.exception.message))


if __name__ == "__main__":
    unittest.main()
