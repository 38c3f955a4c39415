"""greenpack export: every format read back by a reader that shares none of the writer's code
(an extended-XYZ parser written here, xml.etree + h5py for XDMF, LAMMPS itself for the dump),
against the response file's own datasets and contact counts computed here by brute force."""
import os
import pathlib
import shlex
import shutil
import subprocess
import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

from conftest import run_cli

RUN = 1  # run_1: the nonlinear response (methods outer: linear, nonlinear)
STRESS = ["sxx", "syy", "szz", "sxy", "sxz", "syz"]


def brute_force_contacts(pos, diam, L):
    """Contact counts (r_ij < (d_i + d_j)/2, minimum image) and rattlers (fewer than 4
    contacts, removed iteratively), over all pairs."""
    sep = pos[None, :, :] - pos[:, None, :]
    sep -= L * np.round(sep / L)
    r = np.sqrt((sep ** 2).sum(-1))
    touch = r < 0.5 * (diam[:, None] + diam[None, :])
    np.fill_diagonal(touch, False)
    degree = touch.sum(1)
    alive = np.ones(len(pos), bool)
    while True:
        z = (touch & alive[None, :] & alive[:, None]).sum(1)
        drop = alive & (z < 4)
        if not drop.any():
            break
        alive &= ~drop
    return degree, (~alive).astype(int)


@pytest.fixture(scope="module")
def truth(response_files):
    packing, response = response_files
    with h5py.File(packing, "r") as p, h5py.File(response, "r") as r:
        pos = p["packing/positions"][()]
        diam = p["packing/diameters"][()]
        L = float(p["packing"].attrs["L"])
        run = r[f"response/run_{RUN}"]
        assert run.attrs["method"] in ("nonlinear", b"nonlinear")
        disp = run["displacement"][()]
        stress = run["stress"][()]
        sources = r["response/sources"][()].astype(int)
    contacts, rattler = brute_force_contacts(pos, diam, L)
    source = np.zeros(len(pos), int)
    source[sources] = 1
    assert source.sum() > 1  # radius 1: the central particle and its neighbours
    columns = {"x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2], "diameter": diam,
               "dx": disp[:, 0], "dy": disp[:, 1], "dz": disp[:, 2],
               "contacts": contacts, "rattler": rattler, "source": source}
    columns.update({name: stress[:, k] for k, name in enumerate(STRESS)})
    return {"L": L, "N": len(pos), "columns": columns}


def assert_columns_equal(got, truth):
    """Every column exactly (the exports write shortest round-trip digits)."""
    assert set(got) == set(truth["columns"]), sorted(set(got) ^ set(truth["columns"]))
    for name, want in truth["columns"].items():
        np.testing.assert_array_equal(np.asarray(got[name], dtype=float), np.asarray(want, dtype=float), err_msg=name)


def parse_extxyz(path):
    """A minimal extended-XYZ reader: count line, key=value comment line (shell-like quoting),
    Properties=name:type:count:..., then whitespace-separated columns."""
    lines = pathlib.Path(path).read_text().splitlines()
    n = int(lines[0])
    info = dict(item.split("=", 1) for item in shlex.split(lines[1]))
    spec = info["Properties"].split(":")
    props = [(spec[i], spec[i + 1], int(spec[i + 2])) for i in range(0, len(spec), 3)]
    rows = [line.split() for line in lines[2:2 + n]]
    assert len(rows) == n and len(lines) == n + 2
    out, col = {}, 0
    for name, kind, count in props:
        conv = {"R": float, "I": int, "S": str}[kind]
        out[name] = [[conv(row[col + k]) for row in rows] for k in range(count)]
        col += count
    assert all(len(row) == col for row in rows)
    return info, out


def test_extxyz_reads_back_exactly(response_files, truth, tmp_path):
    out = tmp_path / "r.xyz"
    run_cli("export", response_files[1], "--format", "extxyz", "--run", RUN, "--out", out)
    info, props = parse_extxyz(out)
    L = truth["L"]
    assert [float(v) for v in info["Lattice"].split()] == [L, 0, 0, 0, L, 0, 0, 0, L]
    assert info["pbc"] == "T T T"
    assert dict(u.split(":") for u in info["units"].split()) == {
        "position": "d", "diameter": "d", "displacement": "d", "stress": "k/d",
        "contacts": "1", "rattler": "1", "source": "1"}
    assert set(props["species"][0]) == {"X"}
    got = {"x": props["pos"][0], "y": props["pos"][1], "z": props["pos"][2], "diameter": props["diameter"][0],
           "contacts": props["contacts"][0], "rattler": props["rattler"][0], "source": props["source"][0]}
    got.update({c: props["displacement"][k] for k, c in enumerate(["dx", "dy", "dz"])})
    got.update({c: props["stress"][k] for k, c in enumerate(STRESS)})
    assert_columns_equal(got, truth)


def test_xdmf_reads_back_through_its_hdf5(response_files, truth, tmp_path):
    out = tmp_path / "view" / "r.xdmf"
    out.parent.mkdir()
    run_cli("export", response_files[1], "--format", "xdmf", "--run", RUN, "--out", out)
    grid = ET.parse(out).getroot().find("Domain/Grid")
    topology = grid.find("Topology")
    assert topology.get("TopologyType") == "Polyvertex" and int(topology.get("NumberOfElements")) == truth["N"]

    def read_item(item):
        file, dataset = item.text.strip().split(":", 1)
        assert not os.path.isabs(file)  # relative: the pair of files moves together
        with h5py.File(out.parent / file, "r") as h:
            data = h[dataset][()]
            assert isinstance(h[dataset].attrs.get("unit", ""), str)  # UTF-8 strings read as str
        assert list(data.shape) == [int(v) for v in item.get("Dimensions").split()]
        return data

    got = {}
    pos = read_item(grid.find("Geometry/DataItem"))
    got.update({"x": pos[:, 0], "y": pos[:, 1], "z": pos[:, 2]})
    units = {}
    for a in grid.findall("Attribute"):
        data = read_item(a.find("DataItem"))
        units[a.get("Name")] = a.find("Information[@Name='unit']").get("Value")
        if a.get("AttributeType") == "Vector":
            got.update({f"d{c}": data[:, k] for k, c in enumerate("xyz")})
        else:
            got[a.get("Name")] = data
    assert units["displacement"] == "d" and units["sxx"] == "k/d" and units["contacts"] == "1"
    assert_columns_equal(got, truth)


LAMMPS_READER = """atom_style charge
region box block 0 1 0 1 0 1
create_box 1 box
mass 1 1.0
read_dump {dump} 0 x y z q vx vy vz ix iy iz box yes add yes &
  label q diameter label vx dx label vy dy label vz dz label ix contacts label iy rattler label iz source
write_dump all custom first.txt id x y z q vx vy vz ix iy iz modify format float %.17g sort id
read_dump {dump} 0 vx vy vz fx fy fz label vx sxx label vy syy label vz szz label fx sxy label fy sxz label fz syz
write_dump all custom second.txt id vx vy vz fx fy fz modify format float %.17g sort id
"""


def read_lammps_text_dump(path):
    lines = pathlib.Path(path).read_text().splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("ITEM: ATOMS"))
    names = lines[start].split()[2:]
    rows = np.array([[float(v) for v in line.split()] for line in lines[start + 1:]])
    bounds = [[float(v) for v in lines[i].split()] for i in range(start - 3, start)]
    return bounds, {name: rows[:, k] for k, name in enumerate(names)}


@pytest.mark.skipif(shutil.which("lmp") is None, reason="LAMMPS (lmp) is not installed")
def test_lammps_dump_reads_back_in_lammps(response_files, truth, tmp_path):
    dump = tmp_path / "r.dump"
    run_cli("export", response_files[1], "--format", "lammps-dump", "--run", RUN, "--out", dump)
    (tmp_path / "in.read").write_text(LAMMPS_READER.format(dump=dump))
    proc = subprocess.run(["lmp", "-in", "in.read", "-log", "none", "-screen", "none"], cwd=tmp_path,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    bounds, first = read_lammps_text_dump(tmp_path / "first.txt")
    _, second = read_lammps_text_dump(tmp_path / "second.txt")
    assert bounds == [[0.0, truth["L"]]] * 3
    np.testing.assert_array_equal(first["id"], np.arange(1, truth["N"] + 1))
    renamed = {"q": "diameter", "vx": "dx", "vy": "dy", "vz": "dz", "ix": "contacts", "iy": "rattler", "iz": "source"}
    got = {renamed.get(k, k): v for k, v in first.items() if k != "id"}
    got.update({c: second[k] for k, c in zip(["vx", "vy", "vz", "fx", "fy", "fz"], STRESS)})
    assert_columns_equal(got, truth)


def test_packing_file_exports_its_own_stress_and_contacts(response_files, truth, tmp_path):
    out = tmp_path / "p.xyz"
    run_cli("export", response_files[0], "--format", "extxyz", "--out", out)
    info, props = parse_extxyz(out)
    assert info["Properties"].startswith("species:S:1:pos:R:3:diameter:R:1:stress:R:6")
    assert "displacement" not in props and "source" not in props
    np.testing.assert_array_equal(props["contacts"][0], truth["columns"]["contacts"])
    np.testing.assert_array_equal(props["rattler"][0], truth["columns"]["rattler"])
    assert sum(props["stress"][0]) > 0  # compressed: positive normal stress


def test_export_refuses_to_overwrite_its_input(response_files, tmp_path):
    copy = tmp_path / "r.h5"
    shutil.copy(response_files[1], copy)
    before = copy.read_bytes()
    proc = run_cli("export", copy, "--format", "extxyz", "--out", copy, check=False)
    assert proc.returncode == 2 and "greenpack never writes over its input" in proc.stderr
    assert copy.read_bytes() == before


def test_export_names_a_missing_packing_and_takes_one_given(response_files, tmp_path):
    copy = tmp_path / "r.h5"
    shutil.copy(response_files[1], copy)
    proc = run_cli("export", copy, "--format", "lammps-dump", "--out", tmp_path / "r.dump", check=False, cwd=tmp_path)
    assert proc.returncode == 2 and "its packing file 'p.h5'" in proc.stderr and "--packing" in proc.stderr
    run_cli("export", copy, "--format", "lammps-dump", "--out", tmp_path / "r.dump", "--packing", response_files[0])
    assert (tmp_path / "r.dump").exists()


def test_export_rejects_a_run_the_file_does_not_have(response_files, tmp_path):
    proc = run_cli("export", response_files[1], "--format", "xdmf", "--run", 2, "--out", tmp_path / "x.xdmf", check=False)
    assert proc.returncode == 2 and "run 2 asked for, the file has 2" in proc.stderr
