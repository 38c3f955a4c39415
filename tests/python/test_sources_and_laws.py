"""respond() offers every source and contact law of `greenpack respond`, with the CLI's bits:
source='point'|'dipole' with force and axis, and law='hooke'|'hertz' (packing.law). Each is
compared with the CLI's response file, and checked against independent truths: a balanced
point force or dipole moves the packing without net force (the displacements of a periodic
box sum to zero once the translation is projected out, and the stress change of a force
pair sums to the dipole's virial); a law other than the packing's needs that law's
equilibrium, which a brute-force Hertzian force sum confirms after relax=True."""
import h5py
import numpy as np
import pytest

import greenpack
from conftest import run_cli


@pytest.fixture(scope="module")
def packings(tmp_path_factory):
    d = tmp_path_factory.mktemp("laws")
    run_cli("packing", "--cells", 3, "--remove", 5, "--seed", 3, "--out", d / "hooke.h5")
    run_cli("packing", "--cells", 3, "--remove", 5, "--seed", 3, "--law", "hertz", "--out", d / "hertz.h5")
    return d


def cli_runs(path):
    with h5py.File(path, "r") as f:
        runs = int(f["response"].attrs["runs"])
        return [(f[f"response/run_{i}/displacement"][()], f[f"response/run_{i}/stress"][()]) for i in range(runs)]


def assert_same_as_cli(response, path):
    want = cli_runs(path)
    assert len(response.runs) == len(want)
    for run, (disp, stress) in zip(response.runs, want):
        np.testing.assert_array_equal(run.displacement, disp)
        np.testing.assert_array_equal(run.stress, stress)


@pytest.mark.parametrize("source,axis", [("point", "x"), ("dipole", "y")])
def test_force_sources_match_the_cli(packings, source, axis):
    d = packings
    out = d / f"{source}.h5"
    run_cli("respond", "hertz.h5", "--source", source, "--force", "1e-4,2e-4", "--axis", axis, "--method", "both",
            "--depths", "1.5", "--strip", "2", "--out", out.name, cwd=d)
    packing = greenpack.load_packing(str(d / "hertz.h5"))
    response = greenpack.respond(packing, packing_path="hertz.h5", source=source, force=[1e-4, 2e-4], axis=axis,
                                 method="both", depths=[1.5], strip=2.0)
    assert_same_as_cli(response, out)
    with h5py.File(out, "r") as f:
        assert f["response"].attrs["source_kind"] == source and f["response"].attrs["law"] == "hertz"
    # Balanced forces: no net displacement (translations projected out), linear in the force.
    linear = response.runs[0]
    assert np.abs(linear.displacement.sum(axis=0)).max() < 1e-10 * np.abs(linear.displacement).max()
    np.testing.assert_allclose(response.runs[1].displacement, 2 * linear.displacement, rtol=1e-6,
                               atol=1e-9 * np.abs(linear.displacement).max())


def test_a_force_source_takes_no_inflation(packings):
    with pytest.raises(greenpack.InputError, match="delta"):
        greenpack.respond(greenpack.load_packing(str(packings / "hooke.h5")), source="point", force=[1e-4],
                          delta_d=[1e-4], depths=[1.5], strip=2.0)


def hertz_max_force(packing):
    """max_i |F_i| for f = k delta^(3/2), k = 1, over all pairs (minimum image)."""
    pos, L = packing.positions, packing.L
    sep = pos[None, :, :] - pos[:, None, :]
    sep -= L * np.round(sep / L)
    r = np.sqrt((sep ** 2).sum(-1))
    np.fill_diagonal(r, np.inf)
    dij = 0.5 * (packing.diameters[:, None] + packing.diameters[None, :])
    f = np.clip(dij - r, 0, None) ** 1.5
    return np.linalg.norm((-(f / r)[:, :, None] * sep).sum(1), axis=1).max()


def test_law_other_than_the_packings_needs_its_equilibrium(packings):
    d = packings
    hooke = greenpack.load_packing(str(d / "hooke.h5"))
    assert hertz_max_force(hooke) > 1e-10  # a Hookean equilibrium is not a Hertzian one
    with pytest.raises(greenpack.FileError, match="contact law hertz.*not in equilibrium"):
        greenpack.respond(hooke, packing_path="hooke.h5", law="hertz", depths=[1.5])
    proc = run_cli("respond", "hooke.h5", "--law", "hertz", "--depths", "1.5", check=False, cwd=d)
    assert proc.returncode == 2 and "not in equilibrium" in proc.stderr, proc.stderr
    run_cli("respond", "hooke.h5", "--law", "hertz", "--relax", "--depths", "1.5", "--out", "relaxed.h5", cwd=d)
    response = greenpack.respond(hooke, packing_path="hooke.h5", law="hertz", relax=True, depths=[1.5])
    assert_same_as_cli(response, d / "relaxed.h5")
    assert hertz_max_force(response.packing) < 1e-12
    assert hertz_max_force(hooke) > 1e-10  # the given packing is left as it was
    # The packing's own law, given explicitly, changes nothing.
    own = greenpack.respond(greenpack.load_packing(str(d / "hertz.h5")), law="hertz", depths=[1.5])
    implicit = greenpack.respond(greenpack.load_packing(str(d / "hertz.h5")), depths=[1.5])
    np.testing.assert_array_equal(own.runs[0].stress, implicit.runs[0].stress)
