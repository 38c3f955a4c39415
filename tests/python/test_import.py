"""Import of foreign packings (LAMMPS data, extended XYZ): values against files written here
and by LAMMPS itself, every check with its file:line message, and a polydisperse packing
imported, relaxed and responding."""
import shutil
import subprocess

import numpy as np
import pytest

import greenpack

L = 4.5
POSITIONS = np.array([[0.5, 0.5, 0.5], [1.6, 0.5, 0.5], [0.5, 1.7, 0.4], [-0.25, 4.0, 2.0], [3.0, 3.0, 4.75]])
DIAMETERS = np.array([1.0, 1.1, 0.9, 1.05, 0.95])
WRAPPED = POSITIONS % L


def lammps_data(rows, style="sphere", box=(0.0, L), extra="", count=None):
    lo, hi = box
    lines = ["made by hand", "", f"{len(rows) if count is None else count} atoms", "1 atom types", "",
             f"{lo} {hi} xlo xhi", f"{lo} {hi} ylo yhi", f"{lo} {hi} zlo zhi", extra, "",
             f"Atoms # {style}", ""] + rows
    return "\n".join(lines) + "\n"


def sphere_rows(positions=POSITIONS, diameters=DIAMETERS, shift=0.0):
    return [f"{i + 1} 1 {d!r} 1.0 {x + shift!r} {y + shift!r} {z + shift!r} 0 0 0"
            for i, ((x, y, z), d) in enumerate(zip(positions, diameters))]


def test_lammps_sphere_data_reads_its_values(tmp_path):
    f = tmp_path / "p.data"
    # Shifted box [-1, L - 1): positions relative to the lower corner, wrapped.
    f.write_text(lammps_data(sphere_rows(shift=-1.0)[::-1], box=(-1.0, L - 1.0)))  # ids out of order
    got = greenpack.read_particles(str(f))
    assert got["L"] == L
    np.testing.assert_allclose(got["positions"], WRAPPED, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(got["diameters"], DIAMETERS)


def test_lammps_atomic_data_with_and_without_a_diameter_column(tmp_path):
    f = tmp_path / "a.data"
    rows = [f"{i + 1} 1 {x!r} {y!r} {z!r} {d!r}" for i, ((x, y, z), d) in enumerate(zip(POSITIONS, DIAMETERS))]
    f.write_text(lammps_data(rows, style="atomic"))
    np.testing.assert_array_equal(greenpack.read_particles(str(f))["diameters"], DIAMETERS)
    rows = [f"{i + 1} 1 {x!r} {y!r} {z!r}" for i, (x, y, z) in enumerate(POSITIONS)]
    f.write_text(lammps_data(rows, style="atomic"))
    np.testing.assert_array_equal(greenpack.read_particles(str(f))["diameters"], np.ones(5))


@pytest.mark.parametrize("rows, extra, box, message", [
    ([r.replace(" 1.1 ", " -1.1 ") for r in sphere_rows()], "", (0.0, L), "p.data:14: diameter -1.1 is not positive"),
    (sphere_rows(POSITIONS[[0, 1, 2, 3, 0]]), "", (0.0, L), "p.data:17: the centre coincides with that of line 13"),
    (sphere_rows()[:4], "", (0.0, L), "ends after 4 of 5 atoms"),
    ([r + " 7" for r in sphere_rows()], "", (0.0, L), "p.data:13: 11 columns"),
    (sphere_rows(), "0.1 0 0 xy xz yz", (0.0, L), "p.data:9: a tilted (triclinic) box"),
    ([r.replace(" 0.5 0.5 0.5 ", " 0.5 nan 0.5 ", 1) for r in sphere_rows()], "", (0.0, L), "p.data:13: coordinate nan"),
    ([sphere_rows()[0]] * 5, "", (0.0, L), "p.data:14: atom id 1 repeats line 13"),
])
def test_lammps_data_checks_name_file_and_line(tmp_path, rows, extra, box, message):
    f = tmp_path / "p.data"
    f.write_text(lammps_data(rows, extra=extra, box=box, count=5))
    with pytest.raises(greenpack.FileError, match=message.replace("(", r"\(").replace(")", r"\)")):
        greenpack.read_particles(str(f))


def extxyz(positions=POSITIONS, diameters=DIAMETERS, lattice=f"{L} 0 0 0 {L} 0 0 0 {L}", props="species:S:1:pos:R:3:radius:R:1:tag:I:1"):
    lines = [str(len(positions)), f'Lattice="{lattice}" Properties={props} pbc="T T T" note="a \\"quoted\\" word"']
    lines += [f"Ar {x!r} {y!r} {z!r} {d / 2!r} {i}" for i, ((x, y, z), d) in enumerate(zip(positions, diameters))]
    return "\n".join(lines) + "\n"


def test_extxyz_reads_its_values_radius_as_half_diameter(tmp_path):
    f = tmp_path / "p.xyz"
    f.write_text(extxyz())
    got = greenpack.read_particles(str(f))
    np.testing.assert_allclose(got["positions"], WRAPPED, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(got["diameters"], DIAMETERS)


@pytest.mark.parametrize("kwargs, message", [
    ({"lattice": f"{L} 0 0 0 {L} 0 0 0 4.0"}, "p.xyz:2: Lattice=.* is not a cube"),
    ({"props": "species:S:1:radius:R:1:tag:I:1"}, "p.xyz:2: Properties has no pos:R:3"),
    ({"props": "species:S:1:pos:R:3:radius:R:1"}, "p.xyz:3: 6 columns, Properties says 5"),
    ({"diameters": np.array([1.0, 1.1, 0.0, 1.0, 1.0])}, "p.xyz:5: diameter 0 is not positive"),
])
def test_extxyz_checks_name_file_and_line(tmp_path, kwargs, message):
    f = tmp_path / "p.xyz"
    f.write_text(extxyz(**kwargs))
    with pytest.raises(greenpack.FileError, match=message):
        greenpack.read_particles(str(f))


@pytest.mark.skipif(shutil.which("lmp") is None, reason="LAMMPS (lmp) is not installed")
def test_a_data_file_written_by_lammps(tmp_path):
    (tmp_path / "in.make").write_text(
        "atom_style sphere\nregion b block -2 3 -2 3 -2 3\ncreate_box 1 b\n"
        "create_atoms 1 random 40 4821 b\n"
        "variable d atom 0.9+0.2*random(0,1,77)\nset type 1 diameter v_d\n"
        "write_data made.data\nwrite_dump all custom made.dump id x y z diameter modify sort id format float %.17g\n")
    proc = subprocess.run(["lmp", "-in", "in.make", "-log", "none", "-screen", "none"], cwd=tmp_path,
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    lines = (tmp_path / "made.dump").read_text().splitlines()
    rows = np.array([[float(v) for v in line.split()] for line in lines[9:]])
    got = greenpack.read_particles(str(tmp_path / "made.data"))
    assert got["L"] == 5.0
    np.testing.assert_allclose(got["positions"], (rows[:, 1:4] + 2.0) % 5.0, rtol=0, atol=1e-14)
    np.testing.assert_allclose(got["diameters"], rows[:, 4], rtol=1e-15)
    assert np.ptp(got["diameters"]) > 0.05  # polydisperse


def test_an_imported_polydisperse_packing_relaxes_and_responds(tmp_path):
    rng = np.random.default_rng(3)
    side = 5
    Lbox = 4.4
    grid = (np.indices((side,) * 3).reshape(3, -1).T + 0.5) * (Lbox / side) + rng.uniform(-0.03, 0.03, (side ** 3, 3))
    diameters = rng.uniform(0.9, 1.1, side ** 3)
    f = tmp_path / "poly.xyz"
    f.write_text(extxyz(grid, diameters, lattice=f"{Lbox} 0 0 0 {Lbox} 0 0 0 {Lbox}"))
    packing = greenpack.import_packing(str(f), f_tol=1e-13)
    assert packing.stats["max_force"] < 1e-13
    np.testing.assert_array_equal(packing.diameters, diameters)
    response = greenpack.respond(packing, delta_d=[1e-3], depths=[1.5])
    assert response.slab == 1.0  # not a lattice
    u = response.runs[0].displacement
    assert np.isfinite(u).all() and np.abs(u).max() > 0
