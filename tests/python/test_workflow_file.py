"""The workflow key packing.file: the workflow's one packing is a file, relative to the workflow
file, through the reader `respond` uses. Its response is that of `greenpack respond` on the
same file to the bit (one realisation: the ensemble mean is the realisation's own); a packing in
equilibrium is kept bit for bit (the relax stage takes no FIRE step), one out of it is relaxed
to relax.f_tol (checked by a brute-force force sum); the packing cache follows the file's
content, not its name or time stamp."""
import json
import os
import shutil

import h5py
import numpy as np

from conftest import run_cli

WORKFLOW = """name = "from_file"
[packing]
file = "{file}"
[perturb]
delta_d = [1e-4]
[stress]
depths = [1.5]
coarse_graining = [0.5, 0.75]
[output]
figures = []
"""
RESPOND = ["--delta-d", "1e-4", "--depths", "1.5", "--coarse-graining", "0.5,0.75"]


def workflow(folder, file):
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "w.toml").write_text(WORKFLOW.format(file=file))
    return folder / "w.toml"


def outcomes(out):
    return json.loads((out / "summary.json").read_text())["stage_outcomes"]


def test_a_packing_file_as_the_workflows_packing(tmp_path):
    data = tmp_path / "study" / "data"
    data.mkdir(parents=True)
    run_cli("packing", "--cells", 3, "--remove", 5, "--seed", 2, "--out", data / "p.h5")
    run_cli("export", data / "p.h5", "--format", "extxyz", "--out", data / "mine.xyz")
    w = workflow(tmp_path / "study", "data/mine.xyz")
    run_cli("run", w, "--out", "out", "--cache", "cache", "--quiet", cwd=tmp_path)  # not run from study/
    run_cli("respond", data / "mine.xyz", *RESPOND, "--out", tmp_path / "r.h5")
    with h5py.File(tmp_path / "out" / "results.h5", "r") as res, h5py.File(tmp_path / "r.h5", "r") as r, \
            h5py.File(data / "p.h5", "r") as p:
        config = res["results/configs/mine"]
        assert config.attrs["realisations_ok"] == 1
        np.testing.assert_array_equal(config["response_0/depth_0/cut/value"][()],
                                      r["response/run_0/depth_0/cut/value"][()])
        cached = h5py.File(tmp_path / "out" / config["packing_files"][0].decode(), "r")
        np.testing.assert_array_equal(cached["packing/positions"][()], p["packing/positions"][()])
        assert cached["packing"].attrs["iterations"] == 0  # already in equilibrium: kept as it is
    assert outcomes(tmp_path / "out")["relax"] == {"computed": 1}

    # The same bytes under another name and a later time stamp: the cached packing.
    shutil.copy(data / "mine.xyz", data / "copy.xyz")
    os.utime(data / "copy.xyz", (1e9, 1e9))
    w2 = workflow(tmp_path / "second", "../study/data/copy.xyz")
    run_cli("run", w2, "--out", "out2", "--cache", "cache", "--quiet", cwd=tmp_path)
    assert outcomes(tmp_path / "out2")["relax"] == {"cached": 1}
    # Other bytes under the first name: computed again.
    lines = (data / "mine.xyz").read_text().split("\n")
    cols = lines[2].split()
    cols[1] = repr(float(cols[1]) + 1e-3)
    lines[2] = " ".join(cols)
    (data / "mine.xyz").write_text("\n".join(lines))
    run_cli("run", w, "--out", "out3", "--cache", "cache", "--quiet", cwd=tmp_path)
    assert outcomes(tmp_path / "out3")["relax"] == {"computed": 1}
    with h5py.File(tmp_path / "out3" / "results.h5", "r") as res:
        packing = res["results/configs/mine/packing_files"][0].decode()
        with h5py.File(tmp_path / "out3" / packing, "r") as cached:
            assert cached["packing"].attrs["iterations"] > 0  # moved by 1e-3 d: relaxed by the workflow
            pos, dia, L = cached["packing/positions"][()], cached["packing/diameters"][()], cached["packing"].attrs["L"]
    sep = pos[None, :, :] - pos[:, None, :]
    sep -= L * np.round(sep / L)
    r = np.sqrt((sep ** 2).sum(-1))
    np.fill_diagonal(r, np.inf)
    overlap = np.clip(0.5 * (dia[:, None] + dia[None, :]) - r, 0, None)
    assert np.linalg.norm(((overlap / r)[:, :, None] * sep).sum(1), axis=1).max() < 1e-13
