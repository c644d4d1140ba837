"""ecodrive: predictive eco-driving of connected dual-motor battery electric cars.

Python bindings of the ecodrive Rust library: the car (:class:`Vehicle`),
traffic scenarios (:class:`Scenario`), the closed loop (:func:`simulate`),
the OCP solver (:func:`solve_ocp`), drive-cycle baselines (:func:`baseline`)
and Monte Carlo sweeps (:func:`sweep`). Numpy arrays in and out; SI units
everywhere (m, s, kg, N, N·m, rad/s, W, V, A); positive battery power
discharges, positive torque propels the car.

The GIL is released during solves and runs. Bad input raises ``ValueError``
or ``OSError`` with the messages of the ``ecodrive`` command-line tool; a
solve that is required to succeed raises :class:`SolverError`.
"""

from __future__ import annotations

from os import PathLike
from typing import Any, Callable, Dict, Optional, Tuple, Union

from ._ecodrive import (
    Controller,
    InternalError,
    OcpSolution,
    Plan,
    Scenario,
    SimResult,
    SolverError,
    Vehicle,
    __version__,
    baseline,
    simulate,
    solve_ocp,
)
from . import _ecodrive

__all__ = [
    "Controller",
    "InternalError",
    "OcpSolution",
    "Plan",
    "Scenario",
    "SimResult",
    "SolverError",
    "Vehicle",
    "__version__",
    "baseline",
    "simulate",
    "solve_ocp",
    "sweep",
]


def _table(columns: Dict[str, Any], output: str) -> Any:
    if output not in ("auto", "pandas", "pyarrow", "numpy"):
        raise ValueError(
            f"output: expected 'auto', 'pandas', 'pyarrow' or 'numpy', found {output!r}"
        )
    if output in ("auto", "pandas"):
        try:
            import pandas
        except ImportError:
            if output == "pandas":
                raise ImportError("sweep(output='pandas') needs pandas: pip install pandas") from None
        else:
            return pandas.DataFrame(columns)
    if output in ("auto", "pyarrow"):
        try:
            import pyarrow
        except ImportError:
            if output == "pyarrow":
                raise ImportError("sweep(output='pyarrow') needs pyarrow: pip install pyarrow") from None
        else:
            return pyarrow.table(columns)
    return columns


def sweep(
    grid: Union[Dict[str, Any], str, "PathLike[str]"],
    vehicle: Optional[Vehicle] = None,
    *,
    shard: Union[None, str, Tuple[int, int]] = None,
    threads: Optional[int] = None,
    deterministic: bool = True,
    planned_split: bool = False,
    progress: Optional[Callable[[int, int], Any]] = None,
    output: str = "auto",
) -> Any:
    """Monte Carlo sweep: scenarios × prediction-noise configurations × seeds.

    The same runs as ``ecodrive sweep`` (``docs/UNCERTAINTY.md``), in
    parallel on ``threads`` worker threads (default: all cores), with the GIL
    released. Each run's result depends only on its configuration and seed,
    never on the thread count, the order or the shard.

    Args:
        grid: a dict ``{"scenarios": [...], "noise": [{"sigma_mps2": σ,
            "mu_mps2": μ, "phase_s": P_s}, ...], "seeds": N,
            "master_seed": S}`` or the path of a grid TOML file.
        vehicle: a :class:`Vehicle` (``None``: the defaults).
        shard: run only shard ``"I/N"`` (or ``(I, N)``, 1-based) of the grid:
            the runs whose index r has ``r mod N == I - 1``.
        threads: worker threads.
        deterministic: remove the wall-time budgets (results independent
            of machine load; ``ecodrive sweep --timed`` keeps them).
        planned_split: apply the OCP's planned split.
        progress: called as ``progress(done, total)`` after each run (from
            worker threads); an exception it raises is re-raised at the end.
        output: ``"auto"`` (a pandas DataFrame when pandas is installed,
            else a pyarrow Table when pyarrow is, else a dict of numpy
            arrays), ``"pandas"``, ``"pyarrow"`` or ``"numpy"``.

    Returns:
        One row per run, the columns of ``sweep.csv``: the configuration
        (``run_index``, ``scenario``, ``noise``, ``noise_kind``,
        ``sigma_mps2``, ``mu_mps2``, ``phase_s``, ``seed_index``, ``seed``),
        every ``summary.json`` metric, ``hard_gap_infeasible_updates`` and
        ``wall_s``.
    """
    columns = _ecodrive._sweep(
        grid,
        vehicle,
        shard=shard,
        threads=threads,
        deterministic=deterministic,
        planned_split=planned_split,
        progress=progress,
    )
    return _table(columns, output)

