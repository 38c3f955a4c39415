"""One bidisperse packing from elsewhere through every door: the same particles as a minimal
HDF5 file, LAMMPS data and extended XYZ, read by `greenpack respond` and by the module. Each
door is refused until the packing is relaxed (it is not in equilibrium as written), then
gives the same bits as every other door; the response is checked against independent truths:
the linear solve against the nonlinear re-relaxation (O(delta_d) apart), the sum of the
per-particle stress changes against the global virial change that the plane sum rule
predicts, and maps carrying both particle sizes."""
import h5py
import numpy as np
import pytest

import greenpack
from conftest import run_cli

CELLS = 3
L = (4 * CELLS ** 3 * np.pi / (6 * 0.742)) ** (1 / 3)  # an FCC box at phi = 0.742 for d = 1


def particles():
    """FCC sites (so the relaxed packing is rigid), jittered, with diameters 1 and 1.08 at random."""
    rng = np.random.default_rng(11)
    cells = np.indices((CELLS,) * 3).reshape(3, -1).T
    basis = np.array([[0, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5], [0, 0.5, 0.5]])
    sites = ((cells[:, None, :] + basis[None, :, :]).reshape(-1, 3) + 0.25) * (L / CELLS)
    positions = sites + rng.uniform(-0.03, 0.03, sites.shape)
    diameters = np.where(rng.random(len(sites)) < 0.5, 1.0, 1.08)  # bidisperse
    return positions, diameters


def write_all(d):
    pos, dia = particles()
    with h5py.File(d / "p.h5", "w") as f:
        f["positions"] = pos
        f["diameters"] = dia
        f.attrs["L"] = L
    rows = [f"{i + 1} 1 {s!r} 1.0 {x!r} {y!r} {z!r}" for i, ((x, y, z), s) in enumerate(zip(pos, dia))]
    (d / "p.data").write_text(f"made here\n\n{len(pos)} atoms\n1 atom types\n\n0 {L!r} xlo xhi\n0 {L!r} ylo yhi\n"
                              f"0 {L!r} zlo zhi\n\nAtoms # sphere\n\n" + "\n".join(rows) + "\n")
    lines = [str(len(pos)), f'Lattice="{L!r} 0 0 0 {L!r} 0 0 0 {L!r}" Properties=species:S:1:pos:R:3:diameter:R:1 pbc="T T T"']
    lines += [f"X {x!r} {y!r} {z!r} {s!r}" for (x, y, z), s in zip(pos, dia)]
    (d / "p.xyz").write_text("\n".join(lines) + "\n")
    return ["p.h5", "p.data", "p.xyz"]


@pytest.fixture(scope="module")
def doors(tmp_path_factory):
    d = tmp_path_factory.mktemp("doors")
    return d, write_all(d)


ARGS = ["--method", "both", "--delta-d", "1e-4", "--depths", "1.5", "--coarse-graining", "0.5,0.75"]
KWARGS = dict(method="both", delta_d=[1e-4], depths=[1.5], coarse_graining=[0.5, 0.75])


def test_respond_refuses_each_door_out_of_equilibrium_then_relaxes(doors):
    d, names = doors
    for name in names:
        proc = run_cli("respond", name, *ARGS, check=False, cwd=d)
        assert proc.returncode == 2, proc.stderr
        assert f"{name}: the packing is not in equilibrium" in proc.stderr
        run_cli("respond", name, *ARGS, "--relax", "--out", f"r-{name}.h5", cwd=d)
    first = h5py.File(d / f"r-{names[0]}.h5", "r")
    for name in names[1:]:
        other = h5py.File(d / f"r-{name}.h5", "r")
        for run in ("run_0", "run_1"):
            for item in ("displacement", "stress"):
                np.testing.assert_array_equal(other["response"][run][item][()], first["response"][run][item][()])


def test_the_module_reads_every_door_like_respond(doors):
    d, names = doors
    for name in names:
        with pytest.raises(greenpack.FileError, match="not in equilibrium"):
            greenpack.load_packing(str(d / name))
        packing = greenpack.load_packing(str(d / name), require_equilibrium=False)
        np.testing.assert_array_equal(packing.diameters, particles()[1])
        response = greenpack.respond(packing, packing_path=name, relax=True, **KWARGS)
        with h5py.File(d / f"r-{name}.h5", "r") as cli:
            for i, run in enumerate(response.runs):
                np.testing.assert_array_equal(run.displacement, cli["response"][f"run_{i}"]["displacement"][()])
                np.testing.assert_array_equal(run.stress, cli["response"][f"run_{i}"]["stress"][()])


@pytest.fixture(scope="module")
def bidisperse_response():
    pos, dia = particles()
    packing = greenpack.relax(pos, dia, L)
    return packing, greenpack.respond(packing, **KWARGS)


def test_a_bidisperse_response_linear_against_nonlinear(bidisperse_response):
    _, response = bidisperse_response
    linear, nonlinear = response.runs
    scale = np.abs(linear.displacement).max()
    assert scale > 0
    assert nonlinear.contacts_broken == 0 and nonlinear.contacts_made == 0
    # Two solvers, one physics: they differ at O(delta_d) relative.
    assert np.abs(nonlinear.displacement - linear.displacement).max() < 1e-2 * scale


def test_a_bidisperse_response_sums_to_its_virial_change(bidisperse_response):
    packing, response = bidisperse_response
    linear = response.runs[0]
    # sigma_i = (1 / (2V)) sum_j r_ij f_ij with V = L^3 / N: the particle sum times V is the
    # change of the global virial W, computed here from the forces of the inflated state.
    pos, dia = packing.positions, packing.diameters.copy()
    for s in response.sources:
        dia[s] += 1e-4
    def virial(positions, diameters):
        w = np.zeros(6)
        for i in range(len(positions)):
            r = positions - positions[i]
            r -= L * np.round(r / L)
            dist = np.linalg.norm(r, axis=1)
            dij = (diameters + diameters[i]) / 2
            m = (dist < dij) & (dist > 0)
            f = (dij[m] - dist[m])[:, None] * r[m] / dist[m][:, None]  # force of i on j, k = 1
            rr = r[m]
            w += 0.5 * np.array([(rr[:, a] * f[:, b]).sum() for a, b in
                                 ((0, 0), (1, 1), (2, 2), (0, 1), (0, 2), (1, 2))])
        return w
    after = virial(pos + linear.displacement, dia)
    before = virial(pos, packing.diameters)
    V = L ** 3 / packing.N
    got = linear.stress.sum(axis=0) * V
    np.testing.assert_allclose(got, after - before, rtol=2e-3, atol=1e-3 * np.abs(after - before).max())


def test_a_bidisperse_response_has_maps(bidisperse_response):
    _, response = bidisperse_response
    assert response.slab == 1.0
    mean = response.runs[0].depths[0]["mean"]["value"]
    assert np.isfinite(mean).sum() > 0
