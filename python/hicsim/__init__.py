"""hicsim: the hic-sim scenario simulator for hybrid impedance control, from Python.

A thin layer over the same C++ libraries as the ``hic-sim`` command line (docs/python.md):

    import hicsim
    s = hicsim.Scenario.load("scenarios/peg_in_hole.json").with_params(Bf=300)
    r = hicsim.run(s)
    print(r.outcome, r.stages)
    r.trace["F1"]            # numpy array, one value per trace row
    r.to_pandas()            # a DataFrame (needs pandas)
    hicsim.check_duality(s)["ok"]
    hicsim.check_duality(env="Be + Ke/s", manipulator="M*s + B", mode="force",
                         params={"Be": 20, "Ke": 2000, "M": 1, "B": 50})

Reports (``run(...).summary``, ``check_duality``, ``analyze``, ``diff``) have the fields of
the CLI's ``--json`` output (docs/trace-format.md, docs/duality.md, docs/analysis.md,
docs/diff.md), as dicts and lists. Invalid input raises :class:`InputError`, a ValueError
whose ``pointer`` attribute is the JSON pointer of the bad value.
"""
from __future__ import annotations

import json
import os
import sys
import tempfile
from typing import Any, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np



def _compiled_for_another_python(error: ImportError) -> ImportError:
    """An ImportError naming the Python the compiled part was built for and this one, when
    that is why _core does not load (rather than "partially initialized module")."""
    here = os.path.dirname(os.path.abspath(__file__))
    tags = sorted({name.split(".")[1] for name in os.listdir(here)
                   if name.startswith("_core.") and name.endswith(".so") and name.count(".") >= 2})
    running = f"{sys.version_info.major}.{sys.version_info.minor}"
    if not tags or sys.implementation.cache_tag in " ".join(tags):
        return error
    built = ", ".join(f"{t.split('-')[0]} {t.split('-')[1][0]}.{t.split('-')[1][1:]}"
                      if t.count("-") >= 1 and t.split("-")[1][1:].isdigit() else t for t in tags)
    return ImportError(
        f"hicsim's compiled part (in {here}) was built for {built}, but this is "
        f"{sys.implementation.name} {running} ({sys.executable}): run it with that Python, or "
        f"build hicsim for this one (pip install . with it, or cmake -DPython3_EXECUTABLE="
        f"{sys.executable}); docs/python.md")


try:
    from . import _core
except ImportError as _error:
    _explained = _compiled_for_another_python(_error)
    if _explained is _error:
        raise
    raise _explained from None  # the original says "partially initialized module": misleading
from ._core import Chain, InputError, Scenario, Trace
from . import metrics
from .plotting import plot_bode, plot_figure, plot_path3d, plot_trace
from .reports import AnalysisReport, DiffReport, DualityReport, complex_array

__all__ = [
    "InputError", "DesignCheckError", "Scenario", "Trace", "Outcome", "RunResult", "run",
    "check_duality", "analyze", "diff", "read_trace", "sweep", "sweep_grid", "design",
    "DesignResult", "__version__",
    "Chain", "AnalysisReport", "DualityReport", "DiffReport", "metrics", "plot_trace",
    "plot_figure", "plot_path3d", "plot_bode",
]
__version__: str = _core.__version__

# Defaults of hicsim.diff: those of `hic-sim diff` (analysis/trace_diff.h), kept there.
DEFAULT_ATOL: float = _core.DEFAULT_ATOL
DEFAULT_RTOL: float = _core.DEFAULT_RTOL


class Outcome:
    """How a run ended (engine/outcome.h): ``status`` ("completed", "stage timed out",
    "guard never fired", "solver failed", "diverged", "plant failed", "interrupted"),
    ``message``, ``time`` (s) and ``stage``. ``str(outcome)`` is the status."""

    __slots__ = ("status", "message", "time", "stage")

    def __init__(self, status: str, message: str, time: float, stage: str) -> None:
        self.status = status
        self.message = message
        self.time = time
        self.stage = stage

    @property
    def ok(self) -> bool:
        """True when the run completed."""
        return self.status == "completed"

    def __str__(self) -> str:
        return self.status

    def __repr__(self) -> str:
        return (f"Outcome(status={self.status!r}, time={self.time!r}, stage={self.stage!r}, "
                f"message={self.message!r})")

    def __eq__(self, other: object) -> bool:
        if isinstance(other, str):
            return self.status == other
        if isinstance(other, Outcome):
            return (self.status, self.message, self.time, self.stage) == (
                other.status, other.message, other.time, other.stage)
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]


class RunResult:
    """One run of a scenario, kept in memory.

    ``trace``: dict column name -> numpy array, in the trace file's column order: ``t`` (s),
    ``stage`` (str) and the plant's columns (docs/trace-format.md). ``summary``: the dict of
    ``hic-sim run --json`` (its ``trace.path`` is "": nothing was written). ``outcome``,
    ``stages`` (list of {"name", "entered"}), ``ok``."""

    def __init__(self, scenario: Scenario, raw: Dict[str, Any]) -> None:
        self.scenario = scenario
        self.summary: Dict[str, Any] = raw["summary"]
        names = np.asarray(raw["stage_names"], dtype=str)
        trace: Dict[str, np.ndarray] = {"t": raw["t"], "stage": names[raw["stage_codes"]]}
        for name, column in zip(raw["columns"], raw["values"]):
            trace[name] = column
        self.trace = trace
        o = self.summary["outcome"]
        self.outcome = Outcome(o["status"], o["message"], o["time"], o["stage"])

    @property
    def ok(self) -> bool:
        return self.outcome.ok

    @property
    def stages(self) -> List[Dict[str, Any]]:
        """The stages entered, in order: {"name": ..., "entered": t in s}."""
        return self.summary["stages"]

    @property
    def columns(self) -> List[str]:
        return list(self.trace)

    def __len__(self) -> int:
        return len(self.trace["t"])

    def to_pandas(self, index: Optional[str] = None):
        """The trace as a pandas DataFrame (one column per trace column); ``index="t"`` (or
        another column's name) makes that column the index."""
        return _data_frame(self.trace, index, "RunResult.to_pandas()")

    @property
    def stage_metrics(self) -> List[Dict[str, Any]]:
        """Per stage visit, in order: {"stage", "entered", "left", "samples", "axes": [per
        axis metrics]} (``summary["stage_metrics"]``; empty for an interrupted run)."""
        return self.summary.get("stage_metrics", [])

    def plot(self, columns: Optional[Sequence[str]] = None, x: str = "t", title: str = "",
             fig=None):
        """The trace's columns against time through matplotlib, as ``hic-sim plot``
        (:func:`hicsim.plot_trace`): one panel per unit, the stages marked."""
        return plot_trace(self, columns, x, title or self.scenario.name, fig)

    def _repr_html_(self) -> str:
        return _run_html(self)

    def to_structured(self) -> np.ndarray:
        """The trace as a numpy structured array (stage as a fixed-width string)."""
        dtype = [(name, column.dtype) for name, column in self.trace.items()]
        out = np.empty(len(self), dtype=dtype)
        for name, column in self.trace.items():
            out[name] = column
        return out

    def __repr__(self) -> str:
        return (f"<hicsim.RunResult {self.scenario.name!r}: {self.outcome.status}, "
                f"{len(self)} rows x {len(self.trace)} columns>")


RunResult.stage_metrics.__doc__ = (RunResult.stage_metrics.__doc__ or "") + "\n\n" + metrics.TEXT


def _data_frame(columns: Mapping[str, Any], index: Optional[str], what: str):
    try:
        import pandas
    except ImportError as e:  # pandas is optional
        raise ImportError(f"{what} needs pandas (Debian: python3-pandas)") from e
    frame = pandas.DataFrame(dict(columns))
    if index is not None:
        if index not in frame.columns:
            raise KeyError(f"no column {index!r} to index by (columns: {', '.join(frame.columns)})")
        frame = frame.set_index(index)
    return frame


def _run_html(r: "RunResult") -> str:
    from .reports import _esc, _number, _verdict, table_html
    status = _esc(r.outcome.status)
    head = (f"<b>{_esc(r.scenario.name)}</b>: {_verdict(r.ok, status, status)}"
            f" at t = {_number(r.outcome.time)} s, {len(r)} rows &times; {len(r.trace)} columns"
            + (f"<br>{_esc(r.outcome.message)}" if r.outcome.message else ""))
    stages = [[_esc(s["name"]), _number(s["entered"])] for s in r.stages]
    rows = []
    for m in r.stage_metrics:
        for a in m["axes"]:
            position = a["mode"] == "position"
            rows.append([_esc(m["stage"]), _esc(a["axis"]), _esc(a["mode"]),
                         _number(a["rms_position_error"] if position else a["rms_force_error"]),
                         _number(a["max_position_error"] if position else a["max_force_error"]),
                         _number(a["peak_force"]), _esc(a["step_quantity"]),
                         _number(a["overshoot_percent"]), _number(a["settling_time"])])
    return (head + table_html(["stage", "entered (s)"], stages)
            + (table_html(["stage", "axis", "mode", "RMS error", "max error", "peak |F| (N)",
                           "step in", "overshoot (%)", "settling (s)"], rows,
                          "stage metrics (help(hicsim.metrics))") if rows else ""))


def _scenario_html(s: Scenario) -> str:
    from .reports import _esc, _number, table_html
    params = [[_esc(k), _number(v), "override" if k in s.overrides else ""]
              for k, v in s.parameters.items()]
    head = (f"<b>{_esc(s.name)}</b> ({_esc(s.file or s.base_dir)})<br>{_esc(s.description)}<br>"
            f"{s.axes} axes, {_number(s.duration)} s at {_number(s.sample_rate)} Hz; stages: "
            f"{_esc(', '.join(s.stages))}")
    return head + table_html(["parameter", "value", ""], params)


Scenario._repr_html_ = _scenario_html  # type: ignore[attr-defined]


def _trace_to_dict(trace: Trace) -> Dict[str, np.ndarray]:
    """The columns as numpy arrays: float64, or str for text columns (the stage)."""
    return {name: np.asarray(trace.column(name)) for name in trace.names}


def _trace_to_pandas(trace: Trace, index: Optional[str] = None):
    """The columns as a DataFrame; ``index="t"`` makes a column the index."""
    return _data_frame(_trace_to_dict(trace), index, "Trace.to_pandas()")


Trace.to_dict = _trace_to_dict  # type: ignore[attr-defined]
Trace.to_pandas = _trace_to_pandas  # type: ignore[attr-defined]


class DesignCheckError(RuntimeError):
    """``run(..., strict=True)`` refused: a design check of check-duality failed (as
    ``hic-sim run --strict``, exit 1). ``reasons``: one line per failed axis."""

    def __init__(self, reasons: List[str]):
        super().__init__("design check failed: " + "; ".join(reasons))
        self.reasons = reasons


def run(scenario: Scenario, every: Optional[int] = None, *, strict: bool = False,
        allow_long: bool = False) -> RunResult:
    """Runs ``scenario`` from its initial state to the end (or the first failure), in memory,
    through the library's one run pipeline (the checks of check-duality, then the run), as
    ``hic-sim run``.

    ``every``: one trace row every N controller samples (default: the scenario's
    ``output.every``, as ``hic-sim run``); the last sample is always kept. ``strict``: a failed
    design check raises DesignCheckError instead of running (``run --strict``); otherwise the
    failures are warnings in ``summary["design_checks"]``. A failed run is a result with
    ``outcome.ok`` False, not an exception; a design that cannot be simulated raises
    InputError. A run above the CLI's size limits (1e8 controller samples, or a trace of over
    4 GiB as CSV; docs/reliability.md) raises InputError unless ``allow_long``.

    Ctrl-C (SIGINT, a notebook's interrupt) stops the run within a few ms: the signal's
    exception (KeyboardInterrupt) is raised with the rows up to the stop kept as its
    ``partial_result`` attribute, a RunResult whose outcome is "interrupted". The GIL is
    released while it runs: Python threads run variants in parallel (one Scenario may be
    shared by all of them)."""
    if every is not None and every < 1:
        raise ValueError("every must be a positive number of samples")
    raw = _core.run(scenario, every or 0, bool(strict), bool(allow_long))
    if "refused" in raw:
        _raise_interrupt(raw.get("interrupt"), None)
        raise DesignCheckError(list(raw["refused"]))
    result = RunResult(scenario, raw)
    _raise_interrupt(raw.pop("interrupt", None), result)
    return result


def _raise_interrupt(exception: Optional[BaseException], partial: Any) -> None:
    """Re-raises what a signal handler raised during a C++ call, with what was done so far."""
    if exception is None:
        return
    exception.partial_result = partial  # type: ignore[attr-defined]
    raise exception


def check_duality(scenario: Optional[Scenario] = None, *, env: Optional[str] = None,
                  manipulator: Optional[str] = None, mode: Optional[str] = None,
                  params: Optional[Mapping[str, float]] = None) -> DualityReport:
    """The duality principle (section III-C), realizability and stability, as
    ``hic-sim check-duality --json``: {"ok": bool, "checks": [...]}.

    Either every stage and axis of ``scenario`` (with the sampled-data verdict at its rate),
    or one pair: ``check_duality(env="Be + Ke/s", manipulator="M*s + B", mode="force",
    params={...})``. A :class:`DualityReport` (a dict; the closed-loop poles as complex
    arrays)."""
    pair = (env, manipulator, mode)
    if scenario is not None:
        if any(x is not None for x in pair) or params is not None:
            raise TypeError("give either a scenario or env/manipulator/mode, not both "
                            "(use scenario.with_params for a scenario's parameters)")
        return _duality_report(_core.check_duality_scenario(scenario))
    if any(x is None for x in pair):
        raise TypeError("give a scenario, or all of env, manipulator and mode")
    return _duality_report(_core.check_duality_pair(env, manipulator, mode, dict(params or {})))


def _duality_report(raw: Dict[str, Any]) -> DualityReport:
    for check in raw["checks"]:
        check["poles"] = complex_array(check["poles"])
    return DualityReport(raw)


def analyze(scenario: Scenario, *, omega: Optional[Sequence[float]] = None,
            start: float = 0.1, stop: float = 1e4, points: int = 400, edges: bool = True,
            sampled: bool = True) -> AnalysisReport:
    """The closed loops of every stage and axis, as ``hic-sim analyze --json`` (poles, zeros,
    DC gains, bandwidth, sampled-data verdict, stability edges; docs/analysis.md), as an
    :class:`AnalysisReport` (a dict): poles, zeros and eigenvalues are complex numpy arrays;
    each transfer function has ``"discrete"``, its zero-order-hold equivalent H(z) at the
    controller's period (``"sample_time"``, s; ``"numerator"``/``"denominator"`` highest
    power of z first, as ``scipy.signal.dlti(num, den, dt=sample_time)`` takes them;
    ``None`` for an improper H(s), which has none); and
    ``"frequency_response": {"omega": array (rad/s), "curves": {name: complex array}}``
    on ``omega`` (default: ``points`` log-spaced from ``start`` to ``stop`` rad/s, the CLI's
    grid). Curve names are "<stage>.<axis>.<tf>" and, with ``sampled``,
    "<stage>.<axis>.<tf>.sampled" (the discrete command responses; NaN above Nyquist).

    Ctrl-C stops it within a few ms (between two axes, or two pieces of 64 frequencies):
    the signal's exception (KeyboardInterrupt) is raised with ``partial_result`` None (an
    analysis is not kept half done; without a large ``omega`` it is redone in well under a
    second). There is no design computation (``hic-sim design``) in hicsim yet."""
    grid = np.ascontiguousarray(_core.log_grid(start, stop, points) if omega is None
                                else np.asarray(omega, dtype=float).ravel(), dtype=float)
    raw = _core.analyze(scenario, grid, edges, sampled)
    _raise_interrupt(raw.pop("interrupt", None), None)
    report = raw["report"]
    sample_time = 1.0 / float(report["sample_rate"])
    for axis, realisations in zip(report["axes"], raw["zoh"]):
        for transfer, zoh in zip(axis["transfer_functions"], realisations):
            _complex_roots(transfer)
            transfer["discrete"] = None if zoh is None else _z_transfer(zoh, sample_time)
        sampled_data = axis["sampled_data"]
        for key in ("eigenvalues", "hidden_eigenvalues"):
            sampled_data[key] = complex_array(sampled_data[key])
    for joint in (report.get("joint_space") or {}).get("joints", []):
        for loop in joint["loops"]:
            loop["poles"] = complex_array(loop["poles"])
    report["frequency_response"] = {"omega": raw["omega"], "curves": raw["responses"]}
    return AnalysisReport(report)


def _complex_roots(transfer: Dict[str, Any]) -> None:
    transfer["poles"] = complex_array(transfer["poles"])
    transfer["zeros"] = complex_array(transfer["zeros"])
    for d in transfer["dominant_poles"]:
        d["pole"] = complex(*d["pole"])


def _z_transfer(zoh: Tuple[np.ndarray, ...], sample_time: float) -> Dict[str, Any]:
    """H(z) = Cd (zI - Ad)^-1 Bd + Dd of the library's exact ZOH realisation
    (algebra/state_space.h: discretize_zoh), formed as scipy.signal.ss2tf does:
    den = det(zI - Ad), num = det(zI - Ad + Bd Cd) + (Dd - 1) den."""
    A, B, C, D = zoh
    if A.size == 0:  # a constant gain
        return {"method": "zoh", "sample_time": sample_time, "numerator": np.array([D[0, 0]]),
                "denominator": np.array([1.0]), "coefficient_order": "highest power first",
                "poles": np.array([], dtype=complex)}
    den = np.poly(A)
    num = np.poly(A - B @ C) + (D[0, 0] - 1.0) * den
    return {"method": "zoh", "sample_time": sample_time, "numerator": np.real(num),
            "denominator": np.real(den), "coefficient_order": "highest power first",
            "poles": np.linalg.eigvals(A)}


TraceLike = Union[str, "os.PathLike[str]", RunResult, Trace, Mapping[str, Any], np.ndarray]


def read_trace(path: Union[str, "os.PathLike[str]"]) -> Trace:
    """Reads a trace CSV (docs/trace-format.md) as hic-sim diff does, exactly: every number
    is the very double written (std::from_chars of the shortest round-trip decimals, where
    pandas' default parser is 1 ulp off for some). ``trace["F1"]`` (or ``.column``) a numeric
    column as a float64 array, a text column (the stage) as a list; ``.to_dict()`` every
    column as a numpy array (as ``RunResult.trace``), ``.to_pandas(index=None)``."""
    return _core.read_trace(os.fspath(path))


def _columns_of(data: Any) -> Iterable:
    if isinstance(data, np.ndarray) and data.dtype.names:
        return ((name, data[name]) for name in data.dtype.names)
    if hasattr(data, "to_dict") and hasattr(data, "columns"):  # a pandas DataFrame
        return ((str(name), data[name].to_numpy()) for name in data.columns)
    return data.items()


def _as_trace(data: Any, label: str) -> Trace:
    if isinstance(data, Trace):
        return data
    if isinstance(data, (str, os.PathLike)):
        return read_trace(data)
    if isinstance(data, RunResult):
        source = f"<run of {data.scenario.name}>"
        data = data.trace
    else:
        source = label
    columns = []
    for name, values in _columns_of(data):
        array = np.asarray(values)
        if array.dtype.kind in "biuf":
            columns.append((str(name), np.ascontiguousarray(array, dtype=np.float64)))
        else:
            columns.append((str(name), [str(v) for v in array.ravel()]))
    return _core.make_trace(source, columns)


def diff(expected: TraceLike, actual: TraceLike, *, atol: Optional[float] = None,
         rtol: Optional[float] = None,
         tolerances: Optional[Mapping[str, Mapping[str, float]]] = None,
         interpolate: bool = False, ignore: Sequence[str] = ()) -> DiffReport:
    """Compares two traces inside a tolerance tube, as ``hic-sim diff --json``
    (docs/diff.md): a sample passes when |actual - expected| <= atol + rtol * range of the
    expected column. The result's "same" is the verdict.

    ``expected``/``actual``: a trace file path, a RunResult, a dict of arrays, a numpy
    structured array, a pandas DataFrame, or a Trace. ``tolerances``: per column
    {"F1": {"atol": 1e-3}, ...}; ``interpolate`` reads the actual trace at the expected
    times; ``ignore`` lists columns to leave out."""
    return DiffReport(_core.diff(_as_trace(expected, "<expected>"), _as_trace(actual, "<actual>"),
                      DEFAULT_ATOL if atol is None else float(atol),
                      DEFAULT_RTOL if rtol is None else float(rtol),
                      {str(k): dict(v) for k, v in (tolerances or {}).items()},
                      bool(interpolate), [str(c) for c in ignore]))


SweepLike = Union[str, "os.PathLike[str]", Mapping[str, Any]]


def _sweep_source(sweep: SweepLike, label: str) -> Tuple[str, str, str, str]:
    """(path, text, label, base_dir) for _core: a file, or a document whose relative scenario
    paths are read from the working directory."""
    if isinstance(sweep, Mapping):
        return "", json.dumps(sweep, default=_json_default), label, os.getcwd()
    return os.fsdecode(sweep), "", "", ""


def _json_default(value: Any) -> Any:
    if isinstance(value, (np.generic, np.ndarray)):
        return value.tolist()
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    raise TypeError(f"a value of type {type(value).__name__} has no JSON form")


def sweep_grid(sweep: SweepLike) -> Dict[str, np.ndarray]:
    """The values each grid parameter of the sweep takes (docs/sweep.md): ``linspace`` equals
    ``numpy.linspace`` and ``logspace`` ``numpy.geomspace``, bit for bit."""
    return {name: np.asarray(values, dtype=float)
            for name, values in _core.sweep_grid(*_sweep_source(sweep, "<dict>")).items()}


def _progress_callback(progress: Any):
    """(callback, close) for a progress argument: True a tqdm bar when tqdm is installed (a
    line on stderr otherwise), a callable itself, False none."""
    if progress is False or progress is None:
        return None, lambda: None
    if callable(progress):
        return progress, lambda: None
    try:
        from tqdm.auto import tqdm
    except ImportError:
        def line(done: int, failed: int, total: int) -> None:
            print(f"\rsweep: {done}/{total}, {failed} not completed", end="", file=sys.stderr)
        return line, lambda: print(file=sys.stderr)
    bar: List[Any] = []

    def update(done: int, failed: int, total: int) -> None:
        if not bar:
            bar.append(tqdm(total=total, unit="variant"))
        bar[0].n = done
        bar[0].set_postfix(failed=failed, refresh=False)
        bar[0].refresh()

    return update, lambda: bar and bar[0].close()


def _read_results(csv: str):
    try:
        import pandas
    except ImportError as e:  # pandas is optional
        raise ImportError("hicsim.sweep needs pandas (Debian: python3-pandas)") from e
    # round_trip: the shortest decimals the sweep writes read back to the very doubles.
    return pandas.read_csv(csv, float_precision="round_trip")


def sweep(sweep: SweepLike, jobs: Optional[int] = None, progress: Any = True,
          out: Union[None, str, "os.PathLike[str]"] = None):
    """Runs a parameter study (docs/sweep.md) as ``hic-sim sweep`` does and returns its
    results as a pandas DataFrame: the columns of the CLI's ``results.csv``, the same values
    bit for bit, one row per variant in index order.

    ``sweep``: a sweep file, or a dict shaped like one (relative scenario paths from the
    working directory). ``jobs``: worker threads (default: all cores). ``progress``: True a
    tqdm bar when tqdm is installed (Debian python3-tqdm; a line on stderr otherwise), a
    callable ``progress(done, failed, total)``, or False. ``out``: a directory that keeps
    ``results.csv``/``results.jsonl``; a sweep started there before (and stopped) continues
    where it stopped, and one of another sweep is an InputError. Without ``out`` the results
    live in a temporary directory that is removed.

    Ctrl-C stops the workers within a few ms; the signal's exception (KeyboardInterrupt) is
    raised with ``partial_result``, the DataFrame of the variants finished (also in ``out``,
    to be continued by the same call)."""
    if jobs is not None and int(jobs) < 1:
        raise ValueError("jobs must be a positive number of threads")
    callback, close = _progress_callback(progress)
    with tempfile.TemporaryDirectory(prefix="hicsim-sweep-") as scratch:
        out_dir = os.fsdecode(out) if out is not None else scratch
        try:
            report = _core.sweep(*_sweep_source(sweep, "<dict>"), out_dir, int(jobs or 0),
                                 callback)
        finally:
            close()
        table = _read_results(report["csv"])
    _raise_interrupt(report.pop("interrupt", None), table)
    return table


DesignLike = Union[str, "os.PathLike[str]", Mapping[str, Any]]


class DesignResult:
    """A design study (docs/design.md), as ``hic-sim design`` computes it.

    ``x``, ``y``: the values of the chart's two free parameters (``x_name``, ``y_name``, the
    first two of the design file); ``through``: the values at which the chart holds any further
    free parameter (the optimiser's optimum; empty for two). ``free``: every free parameter's
    name, in the file's order. ``feasible`` (bool), ``objective``, ``worst_radius`` (the largest spectral
    radius over the environments) and ``passivity_margin`` (b minus Colgate-Schenkel's required
    damping, N s/m): arrays of shape ``(len(y), len(x))``, ``[j, i]`` at ``(x[i], y[j])``, as the
    chart draws them. ``report``: the dict of ``hic-sim design --json``, bit for bit. ``best``:
    its chosen design (``report["best"]``, None when nothing is feasible). ``scenario``: the
    ready-to-run Scenario of the chosen design (None when nothing is feasible). ``warnings``:
    the report's warnings (edge of the grid, simulation and prediction apart, ...)."""

    def __init__(self, raw: Dict[str, Any]) -> None:
        grid = raw["grid"]
        self.x_name: str = grid["x_name"]
        self.y_name: str = grid["y_name"]
        self.x: np.ndarray = grid["x"]
        self.y: np.ndarray = grid["y"]
        self.report: Dict[str, Any] = raw["report"]
        self.free: List[str] = [f["name"] for f in self.report["free"]]
        self.through: Dict[str, float] = dict(self.report["grid"]["through"])
        self.feasible: np.ndarray = grid["feasible"].astype(bool)
        self.objective: np.ndarray = grid["objective"]
        self.worst_radius: np.ndarray = grid["worst_radius"]
        self.passivity_margin: np.ndarray = grid["passivity_margin"]
        self.best: Optional[Dict[str, Any]] = self.report.get("best")
        self.warnings: List[str] = list(self.report.get("warnings", []))
        text = raw["scenario"]
        self.scenario: Optional[Scenario] = (
            None if text is None else Scenario.from_json(text, f"<design {self.report['design']}>"))

    @property
    def ok(self) -> bool:
        """True when some candidate of the grid meets every constraint."""
        return self.scenario is not None

    def __repr__(self) -> str:
        best = ("no feasible design" if self.best is None else "best " + ", ".join(
            f"{name}={self.best[name]:.6g}" for name in self.free))
        return (f"DesignResult({self.report['design']!r}: {int(self.feasible.sum())} of "
                f"{self.feasible.size} feasible, {best})")


def design(design: DesignLike, jobs: Optional[int] = None, *, verify: bool = True) -> DesignResult:
    """Runs a design study (docs/design.md) as ``hic-sim design`` does: the search (the grid
    over the two free parameters, or the bounded optimiser over all of them and then the chart's
    grid through its optimum), the chosen design in detail against every environment of the
    range and, unless ``verify`` is False (or the file says so), its verification by simulation.

    ``design``: a design file, or a dict shaped like one (its relative scenario path from the
    working directory). ``jobs``: worker threads (default: all cores); the result is the same
    for any number. Raises hicsim.InputError for a bad file, naming its JSON pointer.

    Ctrl-C stops the search at its next candidate; the signal's exception (KeyboardInterrupt) is
    raised, with ``partial_result`` None."""
    if jobs is not None and int(jobs) < 1:
        raise ValueError("jobs must be a positive number of threads")
    raw = _core.design(*_sweep_source(design, "<dict>"), int(jobs or 0), bool(verify))
    _raise_interrupt(raw.pop("interrupt", None), None)
    return DesignResult(raw)
