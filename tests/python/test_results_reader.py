"""greenpack.read_results goes through the C++ reader and gives every item of results.h5 under
its name: compared item by item with h5py's own reading of the file (a reader that shares none
of greenpack's code). The index maps labels to groups: each row's config, method, delta_d and
depth are checked against the group it names, and each realisation's seed against its packing
file. A file without the index (written before it) still reads; an index that disagrees with
the groups is refused."""
import shutil

import h5py
import numpy as np
import pytest

import greenpack
from conftest import TINY_WORKFLOW, run_cli

SKIPPED = {"format", "version", "index", "realisations", "units"}  # not in the dict, or checked apart


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("reader")
    (d / "w.toml").write_text(TINY_WORKFLOW.replace("configs = { A = 10 }", "configs = { A = 10, B = 20 }")
                             .replace("[stress]\n", "[stress]\ncoarse_graining = [0.5, 0.75]\n"))
    run_cli("run", "w.toml", "--out", "out", "--cache", "cache", "--quiet", cwd=d)
    return d


def same(got, want, where):
    if isinstance(want, (bytes, str)):
        assert got == (want.decode() if isinstance(want, bytes) else want), where
    elif isinstance(want, np.ndarray) and want.dtype.kind in "OSU":
        assert list(got) == [w.decode() if isinstance(w, bytes) else w for w in want.tolist()], where
    else:
        np.testing.assert_array_equal(np.asarray(got, dtype=float), np.asarray(want, dtype=float), err_msg=where)


def compare(group, d, where):
    for name, value in group.attrs.items():
        if name in SKIPPED or name.endswith("_unit"):
            continue
        assert name in d, f"{where}: attribute {name} missing"
        same(d[name], value, f"{where}@{name}")
    for name, item in group.items():
        if name in SKIPPED:
            continue
        assert name in d, f"{where}: {name} missing"
        if isinstance(item, h5py.Group):
            compare(item, d[name], f"{where}/{name}")
        elif name == "seeds":  # uint64 seeds, stored as the bits of int64
            np.testing.assert_array_equal(np.asarray(d[name], dtype=np.uint64), item[()].astype(np.uint64))
        else:
            same(d[name], item[()], f"{where}/{name}")


def test_every_item_of_the_file_under_its_name(run):
    results = greenpack.read_results(str(run / "out" / "results.h5"))
    with h5py.File(run / "out" / "results.h5", "r") as f:
        compare(f["results"], results, "/results")


def test_the_index_maps_labels_to_groups(run):
    results = greenpack.read_results(str(run / "out" / "results.h5"))
    rows = results["index"]
    assert len(rows) == 2 * 2 * 2  # configs x (linear, nonlinear) x depths
    with h5py.File(run / "out" / "results.h5", "r") as f:
        for row in rows:
            group = f["results"][row["group"]]
            response = group.parent
            assert group.attrs["depth"] == row["depth"] and response.attrs["delta_d"] == row["delta_d"]
            assert response.attrs["method"] == row["method"] and response.parent.name == f"/results/configs/{row['config']}"
            node = results
            for part in row["group"].split("/"):
                node = node[part]
            np.testing.assert_array_equal(node["cut"]["value"], group["cut/value"][()])
        assert [r["config"] for r in results["realisations"]] == ["A", "A", "B", "B"]
        for r in results["realisations"]:
            with h5py.File(run / "out" / r["packing_file"], "r") as p:
                assert np.uint64(r["seed"]) == np.int64(p["packing"].attrs["seed"]).astype(np.uint64)
        assert len({r["seed"] for r in results["realisations"]}) == 4


def test_a_file_without_the_index_reads_and_a_wrong_index_is_refused(run, tmp_path):
    old = tmp_path / "old" / "results.h5"
    old.parent.mkdir()
    shutil.copy(run / "out" / "results.h5", old)
    with h5py.File(old, "a") as f:
        del f["results/index"], f["results/realisations"]
        for c in ("A", "B"):
            del f[f"results/configs/{c}/seeds"]
    results = greenpack.read_results(str(old))
    assert len(results["index"]) == 8 and results["realisations"][0]["seed"] is None
    bad = tmp_path / "bad" / "results.h5"
    bad.parent.mkdir()
    shutil.copy(run / "out" / "results.h5", bad)
    with h5py.File(bad, "a") as f:
        depth = f["results/index/depth"]
        depth[0] = depth[0] + 1.0
    with pytest.raises(greenpack.FileError, match="index disagrees"):
        greenpack.read_results(str(bad))
    proc = run_cli("render", bad.parent, "--figure", "table", check=False)
    assert proc.returncode == 2 and "index disagrees" in proc.stderr
