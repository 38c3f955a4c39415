"""greenpack: the Green's-function stress response of soft-sphere packings, from Python.

Lengths in the diameter d, forces in k d, stress in k/d (docs/FORMAT.md). The keywords of
make_packing, relax and respond are the flags of `greenpack packing` and `greenpack respond`
(underscores for dashes), with the same defaults, checks, messages and bits. Computation runs
with the GIL released; threads=N caps the worker threads of that call (results do not depend
on it). Bad input raises InputError (a ValueError; FileError for files), a failed computation
ComputationError (a RuntimeError).
"""
import os

from ._greenpack import (ComputationError, FileError, InputError, Packing, Response, ResponseRun,
                         boussinesq_stress, convection_wave_stress, cut_features, export, export_packing,
                         fit_convection_wave, fit_line, fit_power_law, import_packing, load_packing, make_packing,
                         read_particles, read_results, relax, respond)
from . import _greenpack

__all__ = ["ComputationError", "FileError", "InputError", "Packing", "Response", "ResponseRun",
           "boussinesq_stress", "convection_wave_stress", "cut_features", "export", "export_packing",
           "fit_convection_wave", "fit_line", "fit_power_law", "import_packing", "load_packing", "make_packing",
           "read_particles", "read_results", "relax", "respond", "run"]


def run(workflow, out, *, cache=None, set=(), accuracy=None, quiet=True, threads=None):
    """Runs a workflow file as `greenpack run` does (same checks, cache, outputs and bits) and
    returns read_results(out/results.h5) with 'status' (0 done, 1 some realisation failed:
    see 'failures') and 'out' (the output folder) added."""
    args = [os.fspath(workflow), "--out", os.fspath(out)] + (["--quiet"] if quiet else [])
    if cache is not None:
        args += ["--cache", os.fspath(cache)]
    for assignment in set:
        args += ["--set", assignment]
    if accuracy is not None:
        args += ["--accuracy", accuracy]
    status = _greenpack._run_command(args, threads)
    if status == 130:
        raise KeyboardInterrupt("greenpack.run interrupted; finished stages are cached, run again to resume")
    results = read_results(os.path.join(os.fspath(out), "results.h5"))
    results["status"] = status
    results["out"] = os.fspath(out)
    return results
