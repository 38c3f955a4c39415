"""Export of a response computed on a relaxed copy (`respond --relax`, respond(relax=True)): the
relaxed packing is kept beside the response file and named by it, so the export pairs each
displacement with the positions it starts from. Checked by the extended-XYZ reader of
test_export.py, brute-force forces (the exported positions are in equilibrium, the file's
are not) and the response file's own datasets."""
import h5py
import numpy as np

import greenpack
from conftest import run_cli
from test_export import parse_extxyz

CELLS = 3
L = (4 * CELLS ** 3 * np.pi / (6 * 0.742)) ** (1 / 3)
ARGS = ["--method", "nonlinear", "--delta-d", "1e-3", "--depths", "1.5", "--coarse-graining", "0.5,0.75"]
KWARGS = dict(method="nonlinear", delta_d=[1e-3], depths=[1.5], coarse_graining=[0.5, 0.75])


def jittered_lammps_data(path):
    """FCC sites jittered by up to 0.03 d: rigid once relaxed, out of equilibrium as written."""
    rng = np.random.default_rng(5)
    cells = np.indices((CELLS,) * 3).reshape(3, -1).T
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    pos = ((cells[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25) * (L / CELLS)
    pos += rng.uniform(-0.03, 0.03, pos.shape)
    rows = [f"{i + 1} 1 {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(pos)]
    path.write_text(f"jittered\n\n{len(pos)} atoms\n1 atom types\n\n0 {L!r} xlo xhi\n0 {L!r} ylo yhi\n"
                    f"0 {L!r} zlo zhi\n\nAtoms # atomic\n\n" + "\n".join(rows) + "\n")
    return pos


def max_hooke_force(pos, L):
    """max_i |F_i| of unit spheres with k = 1 over all pairs (minimum image)."""
    sep = pos[None, :, :] - pos[:, None, :]
    sep -= L * np.round(sep / L)
    r = np.sqrt((sep ** 2).sum(-1))
    np.fill_diagonal(r, np.inf)
    overlap = np.clip(1.0 - r, 0, None)
    force = -(overlap / r)[:, :, None] * sep  # on i, away from each j it overlaps
    return np.abs(np.linalg.norm(force.sum(1), axis=1)).max()


def columns(path):
    _, props = parse_extxyz(path)
    return np.array(props["pos"]).T, np.array(props["displacement"]).T


def test_cli_export_of_a_relaxed_response(tmp_path):
    written = jittered_lammps_data(tmp_path / "p.data")
    assert max_hooke_force(written, L) > 1e-6  # not an equilibrium as written
    run_cli("respond", "p.data", *ARGS, "--relax", "--out", "r.h5", cwd=tmp_path)
    with h5py.File(tmp_path / "r.h5", "r") as r, h5py.File(tmp_path / "r.packing.h5", "r") as p:
        assert r["response"].attrs["packing_file"] == "r.packing.h5"
        relaxed = p["packing/positions"][()]
        displacement = r["response/run_0/displacement"][()]
    run_cli("export", "r.h5", "--format", "extxyz", "--out", "r.xyz", cwd=tmp_path)
    pos, disp = columns(tmp_path / "r.xyz")
    np.testing.assert_array_equal(pos, relaxed)
    np.testing.assert_array_equal(disp, displacement)
    assert max_hooke_force(pos, L) < 1e-12  # the state the displacements start from
    assert np.abs(pos - written).max() > 1e-4


def test_module_export_of_a_relaxed_response(tmp_path):
    jittered_lammps_data(tmp_path / "p.data")
    run_cli("respond", "p.data", *ARGS, "--relax", "--out", "cli.h5", cwd=tmp_path)
    run_cli("export", "cli.h5", "--format", "extxyz", "--out", "cli.xyz", cwd=tmp_path)
    packing = greenpack.load_packing(str(tmp_path / "p.data"), require_equilibrium=False)
    response = greenpack.respond(packing, packing_path="p.data", relax=True, **KWARGS)
    response.export(str(tmp_path / "direct.xyz"), "extxyz")
    response.save(str(tmp_path / "py.h5"))
    assert (tmp_path / "py.packing.h5").exists()
    greenpack.export(str(tmp_path / "py.h5"), str(tmp_path / "saved.xyz"), "extxyz")
    want_pos, want_disp = columns(tmp_path / "cli.xyz")
    for name in ("direct.xyz", "saved.xyz"):
        pos, disp = columns(tmp_path / name)
        np.testing.assert_array_equal(pos, want_pos)
        np.testing.assert_array_equal(disp, want_disp)
