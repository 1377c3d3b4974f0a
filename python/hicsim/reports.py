"""The report objects of hicsim: the dicts of the CLI's ``--json`` outputs (docs/duality.md,
docs/analysis.md, docs/diff.md), with their shapes typed (TypedDict, for type checkers and
editors) and an HTML form for notebooks (``_repr_html_``).

Each report is a ``dict`` subclass: ``report["ok"]`` works as before, and so do pickling,
``copy.deepcopy`` and ``json.dumps`` (after :func:`to_json_ready`, which turns the complex
arrays back into the CLI's ``[re, im]`` pairs).
"""
from __future__ import annotations

import html
import math
from typing import Any, Dict, Iterable, List, Optional, Sequence

import numpy as np

try:  # Python >= 3.8
    from typing import TypedDict
except ImportError:  # pragma: no cover
    TypedDict = dict  # type: ignore[assignment,misc]


# --- shapes ---------------------------------------------------------------------------------

class ImpedanceText(TypedDict):
    text: str       # as written in the scenario (analyze) or given (check_duality: "impedance")
    reduced: str    # the reduced rational function
    # the class (docs/duality.md): "inertial", "resistive", "capacitive", ...
    # (key "class"; not a valid Python name, so it is not listed here)


class DominantPole(TypedDict):
    pole: complex              # rad/s
    natural_frequency: float   # rad/s
    damping_ratio: float


class DiscreteTransfer(TypedDict):
    """The zero-order-hold equivalent H(z) of a transfer function at the controller's period."""
    method: str                 # "zoh"
    sample_time: float          # s, 1 / the scenario's sample rate
    numerator: np.ndarray       # highest power of z first (scipy.signal.dlti's order)
    denominator: np.ndarray     # monic
    coefficient_order: str      # "highest power first"
    poles: np.ndarray           # complex, the z-plane poles (eigenvalues of Ad)


class TransferFunction(TypedDict):
    name: str                   # "x/xm", "F/Fm", ...
    equation: str
    unit: str
    transfer_function: str      # H(s) as text, 17 digits
    coefficient_order: str      # "highest power first"
    numerator: List[float]
    denominator: List[float]
    poles: np.ndarray           # complex, rad/s
    zeros: np.ndarray           # complex, rad/s
    dc_gain: Any                # float, or "inf"/"-inf"
    dominant_poles: List[DominantPole]
    bandwidth: Optional[float]  # rad/s, None when it has none
    discrete: Optional[DiscreteTransfer]  # None for an improper H(s) (no ZOH equivalent)


class SampledData(TypedDict):
    sample_rate: float          # Hz
    robot_mass: float           # kg
    verdict: str                # "stable", "marginally stable", "unstable", ...
    stable: bool
    continuous_stable: bool
    spectral_radius: Optional[float]
    eigenvalues: np.ndarray     # complex, of the sampled loop (z plane)
    hidden_eigenvalues: np.ndarray
    hidden_spectral_radius: Optional[float]
    integrator_mode_excluded: bool
    message: str
    min_sample_rate: Optional[float]   # Hz, the smallest stable rate found
    stiffness: Optional[float]
    max_stiffness: Optional[float]
    edges_note: str


class AxisAnalysis(TypedDict):
    stage: str
    axis: int                   # 1-based
    mode: str                   # "position" or "force"
    environment: ImpedanceText
    manipulator: ImpedanceText
    transfer_functions: List[TransferFunction]
    sampled_data: SampledData


class FrequencyResponse(TypedDict):
    omega: np.ndarray           # rad/s
    curves: Dict[str, np.ndarray]  # "<stage>.<axis>.<tf>[.sampled]" -> complex values


class DualityCheck(TypedDict):
    stage: Optional[str]
    axis: int
    mode: str
    environment: Dict[str, str]  # impedance, reduced, class
    manipulator: Dict[str, str]
    realizable: bool
    dual: bool
    closed_loop_stable: bool
    steady_state_error: Optional[float]
    reason: str
    sampled_data: Optional[Dict[str, Any]]
    poles: np.ndarray            # complex, of the closed loop, rad/s


class StageAxisMetrics(TypedDict):
    """One axis of one stage visit (docs/metrics.md; help(hicsim.metrics))."""
    axis: int
    mode: str
    rms_position_error: Optional[float]  # m
    max_position_error: Optional[float]  # m
    rms_force_error: Optional[float]     # N
    max_force_error: Optional[float]     # N
    peak_force: float                    # N
    step_quantity: str                   # "x", "v" or "F"
    step_time: Optional[float]           # s
    step: Optional[float]
    overshoot: Optional[float]
    overshoot_percent: Optional[float]   # %
    settling_time: Optional[float]       # s after the step start


class StageMetrics(TypedDict):
    stage: str
    entered: float
    left: float
    samples: int
    axes: List[StageAxisMetrics]


# --- conversions ----------------------------------------------------------------------------

def complex_array(pairs: Iterable[Sequence[float]]) -> np.ndarray:
    """[[re, im], ...] (the JSON form) as a complex numpy array."""
    values = [complex(float(p[0]), float(p[1])) for p in pairs]
    return np.array(values, dtype=complex)


def to_json_ready(value: Any) -> Any:
    """A report with its numpy arrays and complex numbers back in the CLI's JSON form."""
    if isinstance(value, dict):
        return {k: to_json_ready(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_json_ready(v) for v in value]
    if isinstance(value, np.ndarray):
        return [to_json_ready(v) for v in value.tolist()]
    if isinstance(value, complex):
        return [value.real, value.imag]
    if isinstance(value, np.generic):
        return to_json_ready(value.item())
    return value


# --- HTML -----------------------------------------------------------------------------------

_STYLE = ("<style>.hicsim td,.hicsim th{padding:1px 6px;text-align:left;vertical-align:top}"
          ".hicsim .bad{color:#b00}</style>")


def _esc(value: Any) -> str:
    return html.escape(str(value))


def _number(value: Any, digits: int = 6) -> str:
    if value is None:
        return "&ndash;"
    if isinstance(value, str):
        return _esc(value)
    if isinstance(value, complex):
        if value.imag == 0:
            return _number(value.real, digits)
        sign = "+" if value.imag >= 0 else "&minus;"
        return f"{value.real:.{digits}g} {sign} {abs(value.imag):.{digits}g}j"
    if isinstance(value, float) and math.isnan(value):
        return "NaN"
    return f"{value:.{digits}g}" if isinstance(value, float) else _esc(value)


def roots_html(roots: Iterable[complex]) -> str:
    """A conjugate pair once, as a &plusmn; bj (as the CLI's text report)."""
    parts = []
    for r in roots:
        r = complex(r)
        tiny = 1e-12 * max(1.0, abs(r))
        if r.imag < -tiny:
            continue
        if r.imag > tiny:
            parts.append(f"{r.real:.6g} &plusmn; {r.imag:.6g}j")
        else:
            parts.append(f"{r.real:.6g}")
    return ", ".join(parts) or "none"


def _verdict(ok: bool, yes: str = "ok", no: str = "FAILED") -> str:
    return yes if ok else f'<span class="bad">{no}</span>'


def table_html(header: Sequence[str], rows: Iterable[Sequence[str]], caption: str = "") -> str:
    """An HTML table of already-escaped cells."""
    head = "".join(f"<th>{_esc(h)}</th>" for h in header)
    body = "".join("<tr>" + "".join(f"<td>{c}</td>" for c in row) + "</tr>" for row in rows)
    cap = f"<caption style='text-align:left'>{caption}</caption>" if caption else ""
    return f'{_STYLE}<table class="hicsim">{cap}<tr>{head}</tr>{body}</table>'


# --- the reports ----------------------------------------------------------------------------

class DualityReport(dict):
    """``check_duality``'s report: {"ok": bool, "checks": [DualityCheck, ...]}
    (docs/duality.md), poles as complex arrays."""

    @property
    def ok(self) -> bool:
        return bool(self["ok"])

    @property
    def checks(self) -> List[DualityCheck]:
        return self["checks"]

    def _repr_html_(self) -> str:
        rows = []
        for c in self.checks:
            sampled = c.get("sampled_data")
            rows.append([
                _esc(c.get("stage") or ""), _esc(c["axis"]), _esc(c["mode"]),
                _esc(c["environment"]["impedance"]) + f" <i>({_esc(c['environment']['class'])})</i>",
                _esc(c["manipulator"]["impedance"]) + f" <i>({_esc(c['manipulator']['class'])})</i>",
                _verdict(c["dual"], "yes", "no"), _verdict(c["realizable"], "yes", "no"),
                _verdict(c["closed_loop_stable"], "yes", "no"),
                _esc(sampled["verdict"]) if sampled else "&ndash;",
                roots_html(c["poles"]), _esc(c.get("reason", "")),
            ])
        return table_html(["stage", "axis", "mode", "Ze", "Zm", "dual", "realizable",
                           "stable", "sampled data", "closed-loop poles (rad/s)", "reason"],
                          rows, f"duality check: {_verdict(self.ok)}")


class AnalysisReport(dict):
    """``analyze``'s report (docs/analysis.md): the fields of ``hic-sim analyze --json`` with
    poles, zeros and eigenvalues as complex arrays, each transfer function's ``discrete``
    ZOH equivalent, and ``frequency_response``."""

    @property
    def ok(self) -> bool:
        return bool(self["ok"])

    @property
    def axes(self) -> List[AxisAnalysis]:
        return self["axes"]

    @property
    def sample_time(self) -> float:
        """The controller's period, s: the sample time of every ``discrete`` transfer."""
        return 1.0 / float(self["sample_rate"])

    @property
    def frequency_response(self) -> FrequencyResponse:
        return self["frequency_response"]

    def transfer(self, stage: str, axis: int, name: str) -> TransferFunction:
        """The transfer function ``name`` ("x/xm", "F/Fm", ...) of a stage's axis (1-based)."""
        for a in self.axes:
            if a["stage"] == stage and a["axis"] == axis:
                for t in a["transfer_functions"]:
                    if t["name"] == name:
                        return t
                names = [t["name"] for t in a["transfer_functions"]]
                raise KeyError(f"stage {stage!r} axis {axis} has no transfer {name!r} "
                               f"(it has {', '.join(names)})")
        raise KeyError(f"no stage {stage!r} with axis {axis}")

    def _repr_html_(self) -> str:
        rows = []
        for a in self.axes:
            s = a["sampled_data"]
            for k, t in enumerate(a["transfer_functions"]):
                first = k == 0
                rows.append([
                    _esc(a["stage"]) if first else "", _esc(a["axis"]) if first else "",
                    _esc(a["mode"]) if first else "", _esc(t["name"]),
                    roots_html(t["poles"]), roots_html(t["zeros"]), _number(t["dc_gain"]),
                    _number(t["bandwidth"]),
                    _verdict(s["stable"], _esc(s["verdict"]), _esc(s["verdict"])) if first else "",
                ])
        caption = (f"analysis of {_esc(self.get('scenario', ''))} at "
                   f"{_number(self.get('sample_rate'))} Hz: {_verdict(self.ok)}")
        return table_html(["stage", "axis", "mode", "transfer", "poles (rad/s)",
                           "zeros (rad/s)", "DC gain", "bandwidth (rad/s)", "sampled data"],
                          rows, caption)


class DiffReport(dict):
    """``diff``'s report (docs/diff.md): ``report["same"]`` is the verdict."""

    @property
    def same(self) -> bool:
        return bool(self["same"])

    def _repr_html_(self) -> str:
        rows = []
        for c in self.get("columns", []):
            if not isinstance(c, dict):
                continue
            rows.append([_esc(c.get("name", "")), _esc(c.get("kind", "")),
                         _verdict(c.get("passed", True), "passed", "FAILED"),
                         _number(c.get("max_deviation")), _number(c.get("allowed")),
                         _number(c.get("failures"))])
        return table_html(["column", "kind", "verdict", "max deviation", "allowed",
                           "failures"], rows,
                          f"diff: {_verdict(self.same, 'same', 'DIFFERENT')}")
