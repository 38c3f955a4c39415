"""Shared fixtures of the Python tests: the greenpack binary and small packings made by it."""
import os
import pathlib
import subprocess

import pytest

# A workflow of one 3-cell configuration, two realisations, both methods, two depths: seconds.
TINY_WORKFLOW = """name = "tiny"
[packing]
cells = 3
configs = { A = 10 }
[ensemble]
realisations = 2
seed = 4
[perturb]
delta_d = [1e-3]
method = "both"
[stress]
depths = [1.2, 1.7]
[output]
figures = []
"""


def greenpack_binary():
    path = os.environ.get("GREENPACK_BINARY")
    if not path:
        pytest.skip("GREENPACK_BINARY is not set (ctest sets it)")
    return path


def run_cli(*args, check=True, cwd=None):
    """Runs the greenpack binary; returns the CompletedProcess (text)."""
    proc = subprocess.run([greenpack_binary(), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    if check and proc.returncode != 0:
        raise AssertionError(f"greenpack {' '.join(map(str, args))} exited {proc.returncode}: {proc.stderr}")
    return proc


@pytest.fixture(scope="session")
def response_files(tmp_path_factory):
    """A defected 3-cell packing (N = 98) and its linear and nonlinear response to a source of
    radius 1 (several inflated particles): (packing path, response path)."""
    d = tmp_path_factory.mktemp("response")
    packing = d / "p.h5"
    response = d / "r.h5"
    run_cli("packing", "--cells", 3, "--remove", 10, "--seed", 2, "--out", packing)
    # The packing named relative to the folder, as a user in it would: the response file
    # records 'p.h5'.
    run_cli("respond", "p.h5", "--method", "both", "--delta-d", "1e-3", "--depths", "1.5", "--radius", 1,
            "--out", response, cwd=d)
    return pathlib.Path(packing), pathlib.Path(response)
