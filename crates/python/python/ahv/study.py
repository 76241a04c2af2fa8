"""Design studies from Python: ``ahv.study.run(path, out=dir, client=None)``,
``ahv.study.sensitivity(path)``, ``ahv.study.optimize(path)`` and ``ahv.study.table(out)``
(the table as a ``pandas.DataFrame``).

The same study file, the same output folder and the same bytes as ``ahv study --study PATH
--out DIR``: ``designs.csv`` (one row per design), ``study.json`` and ``chunks/`` (one JSON
document per chunk of designs, and ``plan.json``). A rerun on the same folder reuses every
finished chunk of the same study, whichever of the CLI or Python wrote it.

Without a client the chunks run in this process, each chunk's designs in parallel on the
extension's thread pool (or a pool of ``threads``). With a ``dask.distributed.Client`` every
missing chunk is one task: the worker imports this wheel and calls the same pipeline on the
study's plan (a JSON document that carries the resolved base configuration, so workers need no
file) on a pool of the worker's own thread count (worker processes sharing a machine would
otherwise each start a pool of every core), and returns the chunk's document; the client
writes each chunk as it arrives (so an interrupted cluster run resumes too) and renders the
table from the documents in chunk order. The bytes do not depend on the
cluster, the number of workers or the order in which the chunks finish.

On a multi-node cluster the code is the same: build the ``Client`` from ``dask-jobqueue``
(``SLURMCluster``, ``PBSCluster``, ...) or from a Kubernetes operator, with this wheel
installed on every worker; see ``docs/studies.md``.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any, Optional

from ahv import _ahv
from ahv._ahv import InputError

__all__ = ["run", "sensitivity", "optimize", "table", "DEFAULT_SENSITIVITY_METRICS"]


def _run_chunk(plan_json: str, chunk: int, threads: Optional[int] = None) -> str:
    """One chunk of designs on a pool of ``threads`` (``None``: the global pool, every core)."""
    return _ahv._study_run_chunk(plan_json, chunk, threads)


def _worker_threads() -> int:
    """The threads of the Dask workers in this process: the share of the machine that the
    chunks running here may use (a worker process has one worker; a ``processes=False``
    cluster has them all in one process, and their chunks share one pool)."""
    from dask.distributed import get_worker

    own = int(get_worker().state.nthreads)
    try:
        from distributed.worker import WORKER_ANY_RUNNING, Worker

        running = [w for w in list(Worker._instances) if w.status in WORKER_ANY_RUNNING]
        here = sum(int(w.state.nthreads) for w in running)
    except (ImportError, AttributeError):
        here = 0
    return max(own, here)


def _run_chunk_on_worker(plan_json: str, chunk: int, threads: Optional[int] = None) -> str:
    """One chunk of designs on the Dask worker that runs this task, on a pool of ``threads``
    (``None``: the threads of the workers in this process, so that worker processes sharing a
    machine do not each start a pool of every core)."""
    if threads is None:
        threads = _worker_threads()
    return _ahv._study_run_chunk(plan_json, chunk, threads)


def _write(path: Path, text: str) -> None:
    """Writes ``text`` atomically: a temporary file in the same folder, fsync, rename."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def run(
    path: "str | os.PathLike[str]",
    *,
    out: "str | os.PathLike[str]",
    client: Optional[Any] = None,
    threads: Optional[int] = None,
) -> dict[str, Any]:
    """Runs the study file ``path`` into the folder ``out`` (resuming a run found there).

    The same folder and bytes as ``ahv study --study PATH --out DIR``: ``designs.csv``,
    ``study.json`` and ``chunks/`` (one JSON document per chunk, and ``plan.json``). A rerun
    on the same folder reuses every finished chunk of the same study.

    Parameters
    ----------
    path : str or os.PathLike
        The study file (TOML; its base configuration file is relative to its folder).
    out : str or os.PathLike
        The output folder (created if missing).
    client : dask.distributed.Client, optional
        ``None`` (in-process) or a Dask client (one task per missing chunk).
    threads : int, optional
        The threads of each chunk's pool, 1 to 1024 (``None``: in-process, every core, as
        ``ahv study`` without ``--threads``; on Dask, the threads of the workers in the
        process that runs the chunk); the bytes do not depend on it.

    Returns
    -------
    dict
        ``designs_csv`` and ``study_json`` (the paths of the two files, str), ``chunks``
        (how many chunks there are) and ``chunks_resumed`` (how many were reused).

    Raises
    ------
    ahv.InputError
        For a bad ``threads``, a bad study file (every problem: field, value, allowed
        range), an ``out`` that is not a folder or a folder holding another study's chunks.

    Examples
    --------
    >>> r = ahv.study.run("study.toml", out="study_out")  # doctest: +SKIP
    >>> ahv.study.table("study_out").shape  # doctest: +SKIP
    """
    if threads is not None:
        _ahv._check_threads(threads)
    plan, n = _ahv._study_plan(os.fspath(path))
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError(f"out {out}: exists and is not a folder")
    chunks_dir = out / "chunks"
    chunks_dir.mkdir(parents=True, exist_ok=True)
    plan_path = chunks_dir / "plan.json"
    if plan_path.exists():
        if plan_path.read_text(encoding="utf-8") != plan:
            raise InputError(
                f"out {out}: holds the chunks of another study ({plan_path} differs); "
                f"use another out or delete {chunks_dir}"
            )
    else:
        _write(plan_path, plan)

    texts: list[Optional[str]] = [None] * n
    for k in range(n):
        f = chunks_dir / _ahv._study_chunk_file_name(k)
        if f.is_file():
            t = f.read_text(encoding="utf-8")
            if _ahv._study_chunk_ok(plan, k, t):
                texts[k] = t
    todo = [k for k in range(n) if texts[k] is None]
    resumed = n - len(todo)

    def done(k: int, text: str) -> None:
        _write(chunks_dir / _ahv._study_chunk_file_name(k), text)
        texts[k] = text

    if client is None:
        for k in todo:
            done(k, _run_chunk(plan, k, threads))
    elif todo:
        from dask.distributed import as_completed

        plan_future = client.scatter(plan, broadcast=True)
        futures = client.map(
            _run_chunk_on_worker, [plan_future] * len(todo), todo, threads=threads, pure=False
        )
        chunk_of = {f.key: k for f, k in zip(futures, todo)}
        for fut in as_completed(futures):
            done(chunk_of[fut.key], fut.result())

    csv, summary = _ahv._study_outputs(plan, [t for t in texts if t is not None])
    _write(out / "designs.csv", csv)
    _write(out / "study.json", summary)
    return {
        "designs_csv": str(out / "designs.csv"),
        "study_json": str(out / "study.json"),
        "chunks": n,
        "chunks_resumed": resumed,
    }


#: The metrics of :func:`sensitivity` without ``metrics`` (those of ``ahv study sensitivity``).
DEFAULT_SENSITIVITY_METRICS = (
    "max_l_over_d",
    "dcm_dalpha_per_deg",
    "dcn_dbeta_per_deg",
    "dcl_dbeta_per_deg",
    "volume_m3",
    "wetted_area_m2",
)


def _pandas() -> Any:
    try:
        import pandas as pd
    except ImportError as e:
        raise ImportError("this ahv.study function returns a DataFrame: pip install ahv[pandas]") from e
    return pd


def table(out: "str | os.PathLike[str]") -> Any:
    """The table ``designs.csv`` of a study run as a ``pandas.DataFrame``.

    The run of :func:`run` or ``ahv study``: one row per design, the parameters under their
    configuration paths, every metric column (numbers as float, an empty cell as NaN beside
    its status column) and the status words as strings.

    Parameters
    ----------
    out : str or os.PathLike
        The study's output folder (or the path of its ``designs.csv``).

    Returns
    -------
    pandas.DataFrame
        One row per design; the units are in the column names (``_m``, ``_deg``, ...).

    Raises
    ------
    ImportError
        Without pandas (``pip install ahv[pandas]``).
    FileNotFoundError
        When the folder has no ``designs.csv``.
    """
    pd = _pandas()
    p = Path(out)
    if p.is_dir():
        p = p / "designs.csv"
    words = {"status"}
    header = p.read_text(encoding="utf-8").splitlines()[0].split(",")
    words |= {h for h in header if h.startswith(("trim_status_", "engine_status_", "inside_corridor_"))}
    return pd.read_csv(p, dtype={w: "string" for w in words if w in header}, keep_default_na=False,
                       na_values={h: [""] for h in header if h not in words})


def sensitivity(
    path: "str | os.PathLike[str]",
    *,
    design: Optional[int] = None,
    metrics: Optional["list[str] | tuple[str, ...]"] = None,
    steps: "tuple[float, ...] | list[float]" = (0.1, 0.05, 0.025),
    threads: Optional[int] = None,
) -> Any:
    """Central-difference sensitivities of the study's metrics to its parameters.

    As ``ahv study sensitivity``: the same library call (``Study::sensitivities``), one
    pipeline run per perturbed design at the study's fidelity.

    Parameters
    ----------
    path : str or os.PathLike
        The study file (TOML).
    design : int, optional
        The study design to differentiate at (default: the base configuration's values).
    metrics : list of str, optional
        Metric columns (default :data:`DEFAULT_SENSITIVITY_METRICS`).
    steps : sequence of float
        Step fractions of each parameter's range, largest first, each in (0, 0.5].
    threads : int, optional
        Threads of the pool (default: every core); the numbers do not depend on it.

    Returns
    -------
    pandas.DataFrame
        One row per (parameter, metric, step): ``parameter``, ``metric``, ``fraction``,
        ``step`` (the step in the parameter's unit), ``derivative`` at that step (NaN where a
        perturbed design has no value), ``finest_derivative`` and ``relative_change`` (the
        convergence figure between the two finest steps).

    Raises
    ------
    ahv.InputError
        For a bad study file, a ``design`` out of range, a bad ``threads`` or bad steps.
    ImportError
        Without pandas (``pip install ahv[pandas]``).
    """
    import json

    pd = _pandas()
    plan, _ = _ahv._study_plan(os.fspath(path))
    parsed = json.loads(plan)
    if design is None:
        values = _ahv._study_base_values(plan)
    else:
        designs = parsed["designs"]
        if not (isinstance(design, int) and 0 <= design < len(designs)):
            raise InputError(f"design {design!r}: the study has designs 0 to {len(designs) - 1}")
        values = designs[design]
    metrics = list(metrics) if metrics is not None else list(DEFAULT_SENSITIVITY_METRICS)
    if threads is not None:
        raise_if_bad_threads(threads)
    fractions = [float(f) for f in steps]
    sens = json.loads(_ahv._study_sensitivities(plan, values, metrics, fractions))
    rows = []
    for s in sens:
        for f, st in zip(fractions, s["steps"]):
            rows.append({
                "parameter": s["parameter"], "metric": s["metric"], "fraction": f,
                "step": st.get("step"), "derivative": st.get("derivative"),
                "finest_derivative": s["derivative"], "relative_change": s["relative_change"],
            })
    df = pd.DataFrame(rows)
    for c in ["fraction", "step", "derivative", "finest_derivative", "relative_change"]:
        df[c] = pd.to_numeric(df[c])
    return df


def raise_if_bad_threads(threads: Any) -> None:
    """Checks a ``threads`` argument.

    Parameters
    ----------
    threads : int
        The thread count to check.

    Raises
    ------
    ahv.InputError
        Unless ``threads`` is an integer 1 to 1024 (naming the value and the range).
    """
    _ahv._check_threads(threads)


def optimize(
    path: "str | os.PathLike[str]",
    *,
    out: "Optional[str | os.PathLike[str]]" = None,
    threads: Optional[int] = None,
) -> dict[str, Any]:
    """The compass search of the study's ``[optimize]`` section, as ``ahv study optimize``.

    The same library call (``Study::optimize``) and, with ``out``, the same files.

    Parameters
    ----------
    path : str or os.PathLike
        The study file (TOML) with an ``[optimize]`` section (objective, sense, constraints).
    out : str or os.PathLike, optional
        A folder to write ``optimize.json`` and ``optimize.md`` into (atomically; the CLI's bytes).
    threads : int, optional
        Threads of the pool (default: every core); the result does not depend on it.

    Returns
    -------
    dict
        The keys of ``optimize.json`` (``spec``, ``base``, ``optimum``, ``improved``,
        ``base_feasible``, ``stop``, ``history``), plus ``history_frame``: the search history
        as a ``pandas.DataFrame`` (``poll``, one column per parameter path, ``objective``,
        ``feasible``) when pandas is installed.

    Raises
    ------
    ahv.InputError
        For a bad study file, a study without an ``[optimize]`` section, a bad ``threads``
        or an ``out`` that is not a folder.
    """
    import json

    if threads is not None:
        raise_if_bad_threads(threads)
    plan, _ = _ahv._study_plan(os.fspath(path))
    text, report = _ahv._study_optimize(plan, threads)
    if out is not None:
        d = Path(out)
        if d.exists() and not d.is_dir():
            raise InputError(f"out {d}: exists and is not a folder")
        d.mkdir(parents=True, exist_ok=True)
        _write(d / "optimize.json", text)
        _write(d / "optimize.md", report)
    r: dict[str, Any] = json.loads(text)
    paths = [p["path"] for p in json.loads(plan)["parameters"]]
    try:
        import pandas as pd
    except ImportError:
        return r
    r["history_frame"] = pd.DataFrame(
        [{"poll": h["poll"], **dict(zip(paths, h["parameters"])), "objective": h["objective"],
          "feasible": h["feasible"]} for h in r["history"]]
    )
    return r
