"""summary.json and profiles.csv of a real run against their documented specs
(docs/schema/summary.schema.json, docs/schema/profiles.columns.json): the JSON by the schema
(schema_subset.py, which must also reject what the schema forbids), the CSV read back with
Python's csv module and every number compared bit for bit with results.h5 read by h5py."""
import csv
import json
import math
import pathlib

import h5py
import pytest

from conftest import TINY_WORKFLOW, run_cli
from schema_subset import validate

SCHEMA_DIR = pathlib.Path(__file__).resolve().parents[2] / "docs" / "schema"


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    d = tmp_path_factory.mktemp("outputs")
    (d / "w.toml").write_text(TINY_WORKFLOW)
    run_cli("run", d / "w.toml", "--out", d / "out", "--cache", d / "cache", "--quiet")
    return d / "out"


def schema():
    return json.loads((SCHEMA_DIR / "summary.schema.json").read_text())


def test_summary_json_matches_its_schema(run_dir):
    validate(json.loads((run_dir / "summary.json").read_text()), schema())


@pytest.mark.parametrize("damage", [
    lambda s: s.pop("ranks"),                                             # a required field missing
    lambda s: s.update(extra=1),                                          # a field the schema lacks
    lambda s: s["configs"][0].update(removed="5"),                        # a number as a string
    lambda s: s["configs"][0]["responses"][0]["depths"][0].update(shape="double-ish"),  # not a shape word
    lambda s: s["configs"][0]["responses"][0]["sum_rule"].update(delta_T=[0.0, 1.0]),   # not a triple
    lambda s: s["configs"][0]["z"].update(n=-1),                          # a negative count
])
def test_the_schema_rejects_a_damaged_summary(run_dir, damage):
    summary = json.loads((run_dir / "summary.json").read_text())
    damage(summary)
    with pytest.raises(ValueError):
        validate(summary, schema())


def csv_rows(run_dir):
    with open(run_dir / "profiles.csv", newline="") as f:
        return list(csv.reader(f, strict=True))


def test_profiles_csv_header_is_the_column_spec(run_dir):
    spec = json.loads((SCHEMA_DIR / "profiles.columns.json").read_text())
    assert csv_rows(run_dir)[0] == [c["name"] for c in spec["columns"]]


def number(field):
    return math.nan if field == "" else float(field)


def digits(text):
    """The significant digits of a decimal number's text: '1.50e-04' -> '15'."""
    mantissa = text.lower().split("e")[0].lstrip("+-").replace(".", "")
    return mantissa.strip("0") or "0"


def same(a, b):
    return (math.isnan(a) and math.isnan(b)) or a == b


def test_profiles_csv_numbers_are_exactly_those_of_results_h5(run_dir):
    rows = csv_rows(run_dir)[1:]
    expected = []
    with h5py.File(run_dir / "results.h5", "r") as f:
        configs = f["results/configs"]
        for name in sorted(configs, key=lambda n: configs[n].attrs["index"]):
            c = configs[name]
            for i in range(c.attrs["responses"]):
                r = c[f"response_{i}"]
                method = r.attrs["method"]  # a UTF-8 attribute: str in h5py
                for k in range(r.attrs["depths"]):
                    d = r[f"depth_{k}"]
                    for kind in ("cut", "radial"):
                        p = d[kind]
                        error = p["error"][()] if "error" in p else [math.nan] * len(p["x"])
                        for x, v, e in zip(p["x"][()], p["value"][()], error):
                            expected.append((name, method, r.attrs["delta_d"], kind, d.attrs["depth"], x, v, e))
    assert len(rows) == len(expected) > 0
    for row, want in zip(rows, expected):
        assert row[0] == want[0] and row[1] == want[1] and row[3] == want[3]
        for got, value in zip([row[2]] + row[4:], [want[2]] + list(want[4:])):
            assert same(number(got), float(value)), (row, want)
            # Shortest round-trip digits: those of repr, the shortest text that reads back the same
            # (the notations differ: C++ writes 1e-04 where Python writes 0.0001).
            if not math.isnan(value):
                assert digits(got) == digits(repr(float(value))), (got, value)
