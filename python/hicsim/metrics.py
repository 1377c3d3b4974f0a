"""The per-stage, per-axis run metrics (docs/metrics.md), as ``help()`` shows them.

They are computed once by the simulation (src/engine/stage_metrics.h) and read alike by
``hic-sim run`` (``stage_metrics`` in ``--json``), :attr:`hicsim.RunResult.stage_metrics`
(``summary["stage_metrics"]``) and the sweep's ``<stage>.*`` columns (:func:`hicsim.sweep`):
the same numbers, bit for bit. They are taken on every controller sample (whatever ``every``
keeps in the trace) of the measured x, v, F and the commands xm, vm, Fm.

A *visit* is one stay in a stage: its samples from the entry (the sample at which the
transition into it fired, or the run's first sample) to the sample before the next
transition (or the run's last sample). A stage entered twice has two visits, measured apart;
a sweep row holds the stage's last visit and ``<stage>.visits`` counts them.

The tables below are those of docs/metrics.md (tests/python/test_notebook_helpers.py checks
that they are the same text). NaN (JSON null) marks a metric that does not apply.
"""
from typing import Dict, List, Tuple

# "Per axis and visit": (quantity, definition)
DEFINITIONS: List[Tuple[str, str]] = [
    ("tracking error `e`", "`x - xm` on a position axis (m), `F - Fm` on a force axis (N)"),
    ("RMS, max error", "`sqrt(mean e^2)` and `max |e|` over the visit's samples"),
    ("peak force", "`max |F|` over the visit (either mode)"),
    ("step quantity `y`", "`F` on a force axis; on a position axis `x`, or `v` when the velocity "
     "command at the visit's last sample is not zero: a ramp in `x` is a step in `v`"),
    ("step start", "the first sample of the visit at which `y`'s command differs from its value "
     "at the entry; the entry when the command never changes (a force stage entered with its "
     "command already set)"),
    ("step", "from `y0`, the measured `y` at the step start, to `y_end`, the command at the "
     "visit's last sample; no step when `|y_end - y0| <= 1 %` of `max(|y0|, |y_end|)` (the axis "
     "was already at its command): overshoot and settling are then `null` (NaN)"),
    ("overshoot", "`max(0, max sign(y_end - y0) (y - y_end))` over the samples from the step "
     "start, in `y`'s unit, and in % of `|y_end - y0|`"),
    ("settling time", "band: `|y - ym| <= 2 %` of `|y_end - y0|`. The time of the last sample "
     "from the step start outside the band, minus the step start (0 when only the start itself "
     "or no sample is outside). `null` (NaN) when the visit's last sample is outside: it never "
     "settled"),
]

# "Where they appear": (run --json / Python fields, sweep columns, unit)
FIELDS: List[Tuple[str, str, str]] = [
    ("`rms_position_error`, `max_position_error` (position axes)",
     "`<stage>.rms_x_error<i>`, `<stage>.max_x_error<i>`", "m"),
    ("`rms_force_error`, `max_force_error` (force axes)",
     "`<stage>.rms_F_error<i>`, `<stage>.max_F_error<i>`", "N"),
    ("`peak_force`", "`<stage>.max_abs_F<i>`", "N"),
    ("`step_quantity` (`\"x\"`, `\"v\"`, `\"F\"`), `step_time`, `step`", "", ""),
    ("`overshoot`", "`<stage>.overshoot<i>`", "m, m/s or N (the step quantity's)"),
    ("`overshoot_percent`", "`<stage>.overshoot_percent<i>`", "%"),
    ("`settling_time`", "`<stage>.settling<i>`", "s after the step start"),
]


def _text() -> str:
    lines = ["Per axis and visit:", ""]
    lines += [f"  {quantity}: {definition}" for quantity, definition in DEFINITIONS]
    lines += ["", "Fields (run summary / Python; sweep column; unit):", ""]
    lines += [f"  {field}; {column or '-'}; {unit or '-'}" for field, column, unit in FIELDS]
    return "\n".join(lines)


TEXT: str = _text()
__doc__ = (__doc__ or "") + "\n" + TEXT + "\n"

# The run summary's per-axis metric fields, by name: what each is (for docstrings and
# DataFrame column descriptions).
FIELD_UNITS: Dict[str, str] = {
    "rms_position_error": "m", "max_position_error": "m", "rms_force_error": "N",
    "max_force_error": "N", "peak_force": "N", "step_quantity": "", "step_time": "s",
    "step": "the step quantity's unit", "overshoot": "the step quantity's unit",
    "overshoot_percent": "%", "settling_time": "s",
}
