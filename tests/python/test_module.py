"""The Python module against the command line (same seeds, same bits, same messages) and
against independent truths (brute-force forces, synthetic profiles, closed-form laws)."""
import threading
import time

import h5py
import numpy as np
import pytest

import greenpack
from conftest import TINY_WORKFLOW as WORKFLOW, run_cli
from test_export import parse_extxyz

def test_make_packing_has_the_cli_bits_for_any_thread_count(response_files):
    with h5py.File(response_files[0], "r") as f:
        want_pos = f["packing/positions"][()]
        want_diam = f["packing/diameters"][()]
        want_z = f["packing"].attrs["z"]
    for threads in (1, 2):
        p = greenpack.make_packing(cells=3, remove=10, seed=2, threads=threads)
        np.testing.assert_array_equal(p.positions, want_pos)
        np.testing.assert_array_equal(p.diameters, want_diam)
        assert p.stats["z"] == want_z and p.N == 98


def test_positions_are_read_only_views_that_keep_the_packing_alive():
    p = greenpack.make_packing(cells=2)
    a, b = p.positions, p.positions
    assert a.shape == (32, 3) and a.dtype == np.float64 and np.shares_memory(a, b)
    assert not a.flags.writeable
    del p
    assert np.isfinite(a).all() and (a >= 0).all()  # the owner lives while the view does


def test_respond_has_the_cli_bits(response_files):
    packing = greenpack.load_packing(str(response_files[0]))
    r = greenpack.respond(packing, packing_path="p.h5", method="both", delta_d=[1e-3], depths=[1.5], radius=1,
                          threads=2)
    with h5py.File(response_files[1], "r") as f:
        np.testing.assert_array_equal(r.sources, f["response/sources"][()].astype(int))
        assert len(r.runs) == f["response"].attrs["runs"] == 2
        for i, run in enumerate(r.runs):
            g = f[f"response/run_{i}"]
            assert run.method == g.attrs["method"]  # a UTF-8 attribute: str in h5py
            np.testing.assert_array_equal(run.displacement, g["displacement"][()])
            np.testing.assert_array_equal(run.stress, g["stress"][()])
            assert (run.contacts_broken, run.contacts_made) == (g.attrs["contacts_broken"], g.attrs["contacts_made"])
            np.testing.assert_array_equal(run.depths[0]["cut"]["value"], g["depth_0/cut/value"][()])
    assert r.runs[0].stress.shape == (98, 6) and r.runs[1].displacement.shape == (98, 3)


def test_bad_input_raises_the_cli_message():
    proc = run_cli("packing", "--cells", 2, "--phi", 1.5, check=False)
    assert proc.returncode == 2
    cli_message = proc.stderr.strip().removeprefix("greenpack: error: ")
    with pytest.raises(greenpack.InputError) as e:
        greenpack.make_packing(cells=2, phi=1.5)
    assert isinstance(e.value, ValueError) and str(e.value) == cli_message
    with pytest.raises(greenpack.InputError, match="unknown parameter 'cell'"):
        greenpack.make_packing(cell=2)
    with pytest.raises(greenpack.FileError, match="no such file"):
        greenpack.load_packing("/nonexistent/p.h5")


def test_computation_releases_the_gil():
    # While a relaxation runs in a worker thread, this thread keeps running: the longest pause
    # between its steps stays far below the relaxation's own time (holding the GIL, it would be
    # all of it). The call's time is measured inside the worker, so thread start-up and a fast
    # machine cannot make the comparison meaningless; the packing is large enough (~0.2 s) that
    # the interpreter's 5 ms switch interval is small beside it.
    timing = {}

    def relax_in_worker():
        begin = time.perf_counter()
        timing["packing"] = greenpack.make_packing(cells=8, remove=120, threads=1)
        timing["call"] = time.perf_counter() - begin

    worker = threading.Thread(target=relax_in_worker)
    last = time.perf_counter()
    longest = 0.0
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    worker.join()
    assert "packing" in timing
    assert timing["call"] > 0.05, f"the relaxation took {timing['call']:.3f} s, too short to tell"
    assert longest < 0.25 * timing["call"], (longest, timing["call"])


def brute_force_max_force(pos, diam, L, k=1.0):
    sep = pos[None, :, :] - pos[:, None, :]
    sep -= L * np.round(sep / L)
    r = np.sqrt((sep ** 2).sum(-1))
    np.fill_diagonal(r, np.inf)
    overlap = np.maximum(0.5 * (diam[:, None] + diam[None, :]) - r, 0)
    force = -(k * overlap / r)[:, :, None] * sep  # on i, from each j
    return np.abs(force.sum(1)).max()


def test_relax_reaches_equilibrium_of_a_polydisperse_packing():
    rng = np.random.default_rng(7)
    n, L = 64, 3.6
    grid = (np.indices((4, 4, 4)).reshape(3, -1).T + 0.5) * (L / 4)
    pos = (grid + rng.uniform(-0.05, 0.05, grid.shape)) % L
    diam = rng.uniform(0.95, 1.05, n)
    assert brute_force_max_force(pos, diam, L) > 1e-3  # overlapping at the start
    p = greenpack.relax(pos, diam, L, f_tol=1e-12)
    np.testing.assert_array_equal(p.diameters, diam)
    assert brute_force_max_force(p.positions, p.diameters, L) < 1e-11


def test_response_exports_as_the_cli_does(response_files, tmp_path):
    packing = greenpack.load_packing(str(response_files[0]))
    r = greenpack.respond(packing, packing_path="p.h5", method="both", delta_d=[1e-3], depths=[1.5], radius=1)
    r.export(str(tmp_path / "py.dump"), "lammps-dump", run=1)
    run_cli("export", response_files[1], "--format", "lammps-dump", "--run", 1, "--out", tmp_path / "cli.dump")
    assert (tmp_path / "py.dump").read_bytes() == (tmp_path / "cli.dump").read_bytes()
    greenpack.export(str(response_files[1]), str(tmp_path / "r.xyz"), "extxyz", run=1)
    _, props = parse_extxyz(tmp_path / "r.xyz")
    np.testing.assert_array_equal(np.array(props["stress"]).T, r.runs[1].stress)


def test_cut_features_of_two_gaussians_above_a_baseline():
    x = np.arange(-8, 8.01, 0.25)
    sigma = 0.8
    value = 0.3 + np.exp(-(x - 2) ** 2 / (2 * sigma ** 2)) + np.exp(-(x + 2) ** 2 / (2 * sigma ** 2))
    f = greenpack.cut_features(x, value, 4.0, baseline=0.3)
    assert f["shape"] == "double"
    assert f["delta_r_peak"] == pytest.approx(4.0, abs=0.01)
    assert f["W"] == pytest.approx(2 * np.sqrt(2 * np.log(2)) * sigma, rel=0.03)
    assert [p["x"] for p in f["maxima"]] == pytest.approx([-2.0, 2.0], abs=0.01)
    # Without the baseline the half heights sit lower: wider peaks, so the baseline is used.
    assert greenpack.cut_features(x, value, 4.0)["W"] > f["W"] * 1.1
    single = greenpack.cut_features(x, np.exp(-x ** 2 / 2), 4.0)
    assert single["shape"] == "single" and np.isnan(single["delta_r_peak"])
    with pytest.raises(greenpack.ComputationError):
        greenpack.cut_features(x[:3], value[:3], 4.0)  # too few samples: a flagged result, not a number


def test_fits_and_laws_against_closed_forms():
    h = np.array([2.0, 3.0, 4.0, 5.0, 7.0])
    fit = greenpack.fit_power_law(h, 0.3 * h ** 0.5)
    assert fit["exponent"] == pytest.approx(0.5, abs=1e-12) and fit["prefactor"] == pytest.approx(0.3, rel=1e-12)
    assert fit["against_half"]["verdict"] == "consistent with"
    assert fit["against_1"]["verdict"] == "excluded (p < 0.05)" and fit["against_1"]["dof"] == 3
    line = greenpack.fit_line(h, 1.5 + 0.25 * h)
    assert line["slope"] == pytest.approx(0.25, abs=1e-12) and line["dof"] == 3
    r = np.linspace(0, 5, 11)
    np.testing.assert_allclose(greenpack.boussinesq_stress(r, 3.0, 2.0),
                               3 * 2.0 / (2 * np.pi) * 27 / (9 + r ** 2) ** 2.5, rtol=1e-14)
    # The convection-wave form, written out here, and its fit recovering c', omega from it.
    h0, F, c, w = 3.0, 0.5, 0.7, 0.25
    x = np.linspace(-6, 6, 121)
    form = F / (2 * (2 * np.pi) ** 1.5 * w ** 2 * h0 ** 2) * (
        np.exp(-(x - c * h0) ** 2 / (2 * w ** 2 * h0 ** 2)) + np.exp(-(x + c * h0) ** 2 / (2 * w ** 2 * h0 ** 2)))
    np.testing.assert_allclose(greenpack.convection_wave_stress(x, h0, F, c, w), form, rtol=1e-13)
    cw = greenpack.fit_convection_wave(x, form, h0, F)
    assert cw["converged"] and cw["c_prime"] == pytest.approx(c, rel=1e-8) and cw["omega"] == pytest.approx(w, rel=1e-8)
    with pytest.raises(greenpack.InputError, match="weighting"):
        greenpack.fit_convection_wave(x, form, h0, F, weighting="heavy")


def test_run_has_the_cli_results(tmp_path):
    workflow = tmp_path / "tiny.toml"
    workflow.write_text(WORKFLOW)
    run_cli("run", workflow, "--out", tmp_path / "cli", "--cache", tmp_path / "cache_cli", "--quiet")
    results = greenpack.run(workflow, tmp_path / "py", cache=tmp_path / "cache_py", threads=1)
    assert results["status"] == 0 and results["workflow_name"] == "tiny"
    cli = greenpack.read_results(str(tmp_path / "cli" / "results.h5"))
    for key in ("response_0", "response_1"):
        for depth in ("depth_0", "depth_1"):
            np.testing.assert_array_equal(results["configs"]["A"][key][depth]["cut"]["value"],
                                          cli["configs"]["A"][key][depth]["cut"]["value"])
    assert results["configs"]["A"]["z"] == cli["configs"]["A"]["z"]
    assert isinstance(results["configs"]["A"]["packing_files"][0], str)
    with pytest.raises(greenpack.InputError, match="realisations"):
        greenpack.run(workflow, tmp_path / "bad", cache=tmp_path / "cache_py", set=["ensemble.realisations=0"])
