"""afsmc from Python: scenarios, runs and their results, on the same C++ core as the CLI.

Adaptive fuzzy sliding mode control (AFSMC) of under-actuated nonlinear systems: the REMUS 100
AUV in depth and heading, the ball and beam, the cart-pole and TORA. A scenario is read and
validated by the CLI's own reader (the same keys, defaults and messages as ``afsmc run``), and a
run is the CLI's own simulation: its trajectory is bit-identical to ``trajectory.csv``.

    >>> import afsmc
    >>> s = afsmc.load_scenario("scenarios/paper-nominal.toml", overrides={"depth.k1": 0.2})
    >>> r = afsmc.run(s)
    >>> r.status, r.passed
    ('finished', True)
    >>> r.trajectory["z"][-1]            # numpy, over the run's own memory
    >>> r.metrics["depth"]["iae_m_s"]    # metrics.json as a dict

Every key is documented by ``afsmc schema`` (docs/scenarios.md, docs/plants.md); the outputs
in docs/outputs.md.
"""

from __future__ import annotations

import html
import json
import math
import operator
import os
import pathlib
import tempfile
import tomllib
import warnings
from collections.abc import Iterator, Mapping
from os import PathLike
from typing import Any, Union

from ._loading import load_extension

_afsmc = load_extension()
from ._afsmc import (  # noqa: E402
    CampaignError, MarginsError, OutputFolderRefused, ParameterError, ScenarioError, core)

__version__: str = _afsmc.__version__

__all__ = [
    "CampaignError",
    "CampaignResult",
    "MarginsError",
    "OutputFolderRefused",
    "ParameterError",
    "Result",
    "Scenario",
    "ScenarioError",
    "Trajectory",
    "Comparison",
    "campaign",
    "compare",
    "core",
    "load_scenario",
    "margins",
    "run",
    "__version__",
]

Overrides = Union[Mapping[str, Any], list, tuple, None]


def _numpy_scalar(value: Any) -> Any:
    """A numpy scalar or 0-d array (``np.float32(0.2)``, ``np.int64(3)``, ``np.bool_(True)``,
    ``np.array(0.5)``) as the Python bool, int or float it holds; anything else unchanged.
    Duck-typed (``dtype``, ``shape == ()``, ``item()``): numpy is not imported."""
    if (not isinstance(value, (bool, int, float, str)) and hasattr(value, "dtype")
            and getattr(value, "shape", None) == () and callable(getattr(value, "item", None))):
        item = value.item()
        if isinstance(item, (bool, int, float)):
            return item
    return value


def _toml_value(value: Any) -> str:
    """A Python value as the TOML text of a ``--set KEY=VALUE`` override."""
    value = _numpy_scalar(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"cannot give a {type(value).__name__} as a scenario value: {value!r}")


def _override_list(overrides: Overrides) -> list[str]:
    """``{"depth.k1": 0.2}`` or ``["depth.k1=0.2"]`` as the CLI's ``--set`` strings."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{k}={_toml_value(v)}" for k, v in overrides.items()]
    out = []
    for o in overrides:
        if not isinstance(o, str) or "=" not in o:
            raise TypeError(f"an override is 'KEY=VALUE' or a dict entry, got {o!r}")
        out.append(o)
    return out


class Scenario:
    """A validated scenario: every key of its plant with its value (defaults included).

    Read with :func:`load_scenario` or :meth:`Scenario.from_toml`. Keys are full paths, as in
    the scenario file and ``--set``: ``scenario["depth.afsmc.alpha1"]``. Setting a key
    (``scenario["depth.k1"] = 0.2``) re-validates the whole scenario, as ``--set`` does, and
    raises :class:`ScenarioError` (with ``file``, ``line``, ``column``, ``key``, ``message``)
    when the value is not accepted.
    """

    def __init__(self, text: str, source: str, overrides: list[str], handle: Any = None):
        self._text = text
        self._source = source
        self._overrides = list(overrides)
        self._handle = handle if handle is not None else _afsmc.read_scenario(text, source,
                                                                              self._overrides)
        self._values: dict | None = None

    @classmethod
    def from_toml(cls, text: str, source: str = "<string>",
                  overrides: Overrides = None) -> "Scenario":
        """The scenario a TOML text describes (``source`` names it in error messages)."""
        return cls(text, source, _override_list(overrides))

    @property
    def name(self) -> str:
        """The scenario's ``name`` key (names the CLI's default output folder)."""
        return self._handle.name

    @property
    def source(self) -> str:
        """The file (or text) the scenario was read from."""
        return self._source

    @property
    def overrides(self) -> list[str]:
        """The ``KEY=VALUE`` overrides applied on top of the file, in order."""
        return list(self._overrides)

    def to_toml(self) -> str:
        """The scenario as TOML, every value explicit: reading it back gives the same scenario
        (the CLI's ``scenario.resolved.toml``)."""
        return self._handle.to_toml()

    def to_dict(self) -> dict:
        """Every key and value, as nested dicts (a copy)."""
        return tomllib.loads(self.to_toml())

    def with_overrides(self, overrides: Overrides) -> "Scenario":
        """A new scenario: this one with more overrides (validated now)."""
        return Scenario(self._text, self._source, self._overrides + _override_list(overrides))

    def __getitem__(self, key: str) -> Any:
        if self._values is None:
            self._values = self.to_dict()
        node: Any = self._values
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(f"{key}: not a key of this scenario (afsmc schema lists them)")
            node = node[part]
        return node

    def __setitem__(self, key: str, value: Any) -> None:
        overrides = self._overrides + [f"{key}={_toml_value(value)}"]
        self._handle = _afsmc.read_scenario(self._text, self._source, overrides)
        self._overrides = overrides
        self._values = None

    def __repr__(self) -> str:
        return (f"afsmc.Scenario(name={self.name!r}, source={self._source!r}, "
                f"overrides={self._overrides!r})")


def load_scenario(path: Union[str, PathLike], overrides: Overrides = None) -> Scenario:
    """Reads and validates a scenario file, with ``overrides`` applied as the CLI's ``--set``
    (a dict ``{"depth.k1": 0.2}`` or a list ``["depth.k1=0.2"]``). Raises
    :class:`ScenarioError` naming the file, line, column and key of anything wrong, and
    TypeError for a ``path`` that is not a str or an os.PathLike."""
    if not isinstance(path, (str, PathLike)):
        raise TypeError(f"a scenario file is a str or an os.PathLike, not a {type(path).__name__}: "
                        f"{path!r}")
    path = os.fsdecode(os.fspath(path))
    o = _override_list(overrides)
    handle = _afsmc.read_scenario_file(path, o)  # the CLI's checks and messages
    with open(path, encoding="utf-8") as f:  # read and checked just now
        text = f.read()
    return Scenario(text, path, o, handle)


class Trajectory(Mapping):
    """A run's logged columns (``trajectory.csv``'s), each a read-only float64 numpy array over
    the run's own memory (no copy): ``trajectory["z"]``, ``trajectory["t"]``."""

    def __init__(self, handle: Any):
        self._handle = handle
        self._columns = list(handle.columns)
        self._arrays: dict = {}

    def __getitem__(self, name: str):
        if name not in self._arrays:
            self._arrays[name] = self._handle.column(name)
        return self._arrays[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self._columns)

    def __len__(self) -> int:
        return len(self._columns)

    @property
    def rows(self) -> int:
        """How many rows were logged."""
        return self._handle.rows

    @property
    def units(self) -> dict:
        """The unit of each column the run knows one for (SI: "s", "m", "rad", "N·m" …): the
        time, the plant's state, each channel's output, reference and actuator."""
        return dict(self._handle.column_units)

    def to_pandas(self):
        """The columns as a pandas DataFrame (pandas is optional: ImportError without it)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame({c: self[c] for c in self._columns})

    def __repr__(self) -> str:
        return f"afsmc.Trajectory({self.rows} rows × {len(self)} columns)"


def _shown(unit: str) -> tuple[float, str]:
    """The factor and unit a value in `unit` is shown in: radians as degrees."""
    if unit == "rad":
        return 180.0 / math.pi, "deg"
    if unit == "rad/s":
        return 180.0 / math.pi, "deg/s"
    return 1.0, unit


def _metric_cell(metrics: dict, prefix: str) -> str:
    """The metric whose key starts with `prefix`, with the unit its key ends in: "52.6 (deg·s)"."""
    for key, value in metrics.items():
        if key.startswith(prefix) and isinstance(value, (int, float)):
            unit = key[len(prefix):].replace("_per_", "/").replace("_", "·")
            return f"{value:.4g} ({html.escape(unit)})"
    return ""


class Result:
    """What a run gives: its ``status`` ("finished" or "diverged", with ``reason`` and the time
    ``t_end``), whether it ``passed`` its acceptance, its ``trajectory`` and its ``metrics``
    (metrics.json, as a dict)."""

    def __init__(self, scenario: Scenario, handle: Any):
        self.scenario = scenario
        self._handle = handle
        self.trajectory = Trajectory(handle)
        self._metrics: dict | None = None

    @property
    def status(self) -> str:
        return self._handle.status

    @property
    def reason(self) -> str:
        """Why the run diverged ("" when it finished)."""
        return self._handle.reason

    @property
    def t_end(self) -> float:
        """The time of the last control step [s]."""
        return self._handle.t_end

    @property
    def passed(self) -> bool:
        """Finished and within its acceptance (metrics.json's acceptance.passed)."""
        return self.status == "finished" and self._handle.acceptance_passed

    @property
    def metrics(self) -> dict:
        """metrics.json of the run, as the CLI writes it (docs/outputs.md), parsed."""
        if self._metrics is None:
            self._metrics = json.loads(self._handle.metrics_json())
        return self._metrics

    def save(self, out: Union[str, PathLike], *, force: bool = False,
             figures: bool = True) -> pathlib.Path:
        """Writes the folder ``afsmc run --out OUT`` writes (docs/outputs.md): trajectory.csv,
        metrics.json, scenario.resolved.toml, spectrum.csv, actuator_window.csv, and with
        ``figures`` the figures (gnuplot, the CLI's own). Published whole or not at all; a folder that is not an afsmc
        output is replaced only with ``force`` (OutputFolderRefused, a FileExistsError,
        otherwise), never the working folder or its parents. Figures that could not be drawn are
        named in a warning (the folder holds their scripts). Returns the folder."""
        failed = self._handle.save(os.fspath(out), force, figures)
        if failed:
            warnings.warn(f"{len(failed)} figure(s) not drawn: {', '.join(failed)}", stacklevel=2)
        return pathlib.Path(out)

    def plot(self):
        """A matplotlib figure of the run, one column per channel: the output against its
        reference (with the acceptance's tolerance band over the window it is judged on), and
        below it the actuator as the steps it is held in, its limits dashed.
        Angles in degrees; the axes in words with units. Returns the Figure."""
        import matplotlib.pyplot as plt

        channels = self._handle.channels
        words = self._handle.column_words
        t = self.trajectory["t"]
        fig, axes = plt.subplots(2, len(channels), figsize=(5.2 * len(channels), 5.6),
                                 sharex=True, squeeze=False, layout="constrained")
        for j, c in enumerate(channels):
            scale, unit = _shown(c["unit"])
            top = axes[0][j]
            top.plot(t, self.trajectory[c["reference"]] * scale, color="0.45", ls="--",
                     lw=1.2, label="reference")
            top.plot(t, self.trajectory[c["output"]] * scale, color="#0072b2", lw=1.4,
                     label=words.get(c["output"], f"{c['name']} ({c['output']})"))
            judged = self.metrics.get("acceptance", {}).get(c["name"], {})
            tolerance, since = judged.get("tolerance"), judged.get("judged_from_s")
            if tolerance is not None and since is not None:  # in the unit shown (deg for rad)
                window = t >= since
                reference = self.trajectory[c["reference"]][window] * scale
                top.fill_between(t[window], reference - tolerance, reference + tolerance,
                                 color="#cc79a7", alpha=0.25, lw=0,
                                 label=f"tolerance ±{tolerance:g} {unit} (from {since:g} s)")
            top.set_ylabel(f"{c['name']} [{unit}]")
            top.legend(loc="best", fontsize="small", framealpha=0.9)
            top.grid(alpha=0.3)
            a_scale, a_unit = _shown(c["actuator_unit"])
            bottom = axes[1][j]
            limit = c["actuator_limit"]
            if math.isfinite(limit):
                for sign in (1, -1):
                    bottom.axhline(sign * limit * a_scale, color="#d55e00", ls="--", lw=1,
                                   label="limit" if sign > 0 else None)
            actuator = words.get(c["actuator"], f"{c['name']} actuator ({c['actuator']})")
            bottom.step(t, self.trajectory[c["actuator"]] * a_scale, where="post",
                        color="#009e73", lw=1.1, label=actuator)
            bottom.set_ylabel(f"{actuator} [{a_unit}]")
            bottom.set_xlabel("time [s]")
            bottom.legend(loc="upper right", fontsize="small", framealpha=0.9)
            bottom.grid(alpha=0.3)
        verdict = "passed" if self.passed else "NOT passed"
        fig.suptitle(f"{self.scenario.name}: {self.status} at t = {self.t_end:.1f} s, "
                     f"acceptance {verdict}")
        return fig

    def _repr_html_(self) -> str:
        """The verdict and each channel's metrics, for a notebook."""
        verdict = "passed" if self.passed else "NOT passed"
        colour = "#1b7837" if self.passed else "#b2182b"
        head = (f"<p><b>{html.escape(self.scenario.name)}</b>: {html.escape(self.status)} at "
                f"t = {self.t_end:.2f} s, acceptance <b style='color:{colour}'>{verdict}</b>"
                f"{': ' + html.escape(self.reason) if self.reason else ''}</p>")
        acceptance = self.metrics.get("acceptance", {})
        rows = ["<tr><th>channel</th><th>held</th><th>max error once settled</th>"
                "<th>tolerance</th><th>IAE</th><th>actuator variation</th></tr>"]
        for name, a in acceptance.items():
            if not isinstance(a, dict):
                continue
            m = self.metrics.get(name, {})
            unit = html.escape(str(a.get("unit", "")))
            cells = [html.escape(name), "yes" if a.get("passed") else "<b>no</b>",
                     f"{a.get('max_settled_error', math.nan):.4g} {unit}",
                     f"{a.get('tolerance', math.nan):.4g} {unit}",
                     _metric_cell(m, "iae_"), _metric_cell(m, "actuator_variation_")]
            rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
        return head + f"<table>{''.join(rows)}</table>"

    def __repr__(self) -> str:
        return (f"afsmc.Result({self.scenario.name!r}: {self.status}, "
                f"{'passed' if self.passed else 'not passed'}, {self.trajectory.rows} rows)")


def run(scenario: Union[Scenario, str, PathLike], overrides: Overrides = None,
        controllers: Mapping[str, Any] | None = None) -> Result:
    """Flies a scenario (a :class:`Scenario`, or a file with optional overrides) through the
    same simulation as ``afsmc run`` and returns its :class:`Result`. The GIL is released while
    the C++ core flies.

    ``controllers`` flies a channel by a law written in Python: ``{"depth": f}`` with
    ``u = f(s, e, e_rate, desired_acceleration, Ts)`` called every control period — s the
    channel's sliding variable, e and its rate the error of the output the actuator drives
    (θ_d − θ for the depth channel), Ts the control period; u [the actuator's SI unit: rad for
    a fin] is saturated at the actuator's limit. An exception in f is raised again when the run
    ends (the run holds the last command from then on); a result that is not a number is a
    TypeError naming the law; a non-finite one (NaN, ±inf) ends the run as ``diverged``, its
    ``reason`` naming the law and the value. A law is registered for its run only: the run's
    ``scenario`` flies again only with ``controllers`` given again (else ParameterError).

    Ctrl-C (on the main thread) stops the run within about 1 % of it and raises
    KeyboardInterrupt whose ``result`` attribute holds the partial :class:`Result` (the rows
    flown so far, ``status`` "running")."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    registered: list[str] = []
    try:
        if controllers:
            laws = []
            for channel, f in controllers.items():
                function = getattr(f, "__name__", None) or type(f).__name__
                name = f"{channel}:{getattr(f, '__qualname__', function)}:{id(f)}"
                _afsmc.acquire_law(name, f, f"the {channel} law {function}")
                registered.append(name)
                laws += [f"{channel}.controller=python", f"{channel}.python.function={name}"]
            scenario = scenario.with_overrides(laws)
        try:
            handle = _afsmc.run(scenario._handle)
        except BaseException as e:
            partial = getattr(e, "_afsmc_run", None)
            if partial is None:
                raise
            del e._afsmc_run
            e.result = Result(scenario, partial)
            if isinstance(e, KeyboardInterrupt) and not e.args:
                e.args = (f"run interrupted at t = {e.result.t_end:g} s: "
                          f"{e.result.trajectory.rows} rows flown (in the exception's .result)",)
            raise
    finally:  # the laws live as long as their run, no longer
        for name in registered:
            _afsmc.release_law(name)
    return Result(scenario, handle)


class CampaignResult:
    """A campaign's completed runs, as ``afsmc campaign`` records them (docs/campaigns.md).

    ``columns`` are runs.csv's, one array per column in run order: ``index``, ``seed``, each
    varied key (named by the key, e.g. ``"vehicle.fin_coefficient_factor"``), ``status``,
    ``failure_reason``, ``acceptance_passed``, then the metrics (``depth_iae_m_s`` …).
    ``summary`` is summary.json as a dict; ``runs_csv()`` the CLI's runs.csv, byte for byte.
    """

    def __init__(self, handle: Any):
        self._handle = handle
        self.columns: dict = handle.columns()
        self._summary: dict | None = None

    @property
    def runs(self) -> int:
        """How many runs the campaign asked for."""
        return self._handle.runs

    @property
    def completed(self) -> int:
        """How many ran (all of them unless interrupted)."""
        return len(self.columns["index"])

    @property
    def interrupted(self) -> bool:
        return self._handle.interrupted

    @property
    def seed(self) -> int:
        """The campaign seed S (run i flies simulation.seed = run_seed(S, i))."""
        return self._handle.seed

    @property
    def passed(self):
        """Per completed run: finished within its acceptance (a bool array)."""
        return self.columns["acceptance_passed"]

    @property
    def pass_rate(self) -> float:
        return float(self.passed.mean()) if self.completed else math.nan

    @property
    def summary(self) -> dict:
        """summary.json: outcome counts, per-metric statistics, pass rate by drawn value."""
        if self._summary is None:
            self._summary = json.loads(self._handle.summary_json())
        return self._summary

    def runs_csv(self) -> str:
        """runs.csv as ``afsmc campaign`` writes it."""
        return self._handle.runs_csv()

    def to_pandas(self):
        """The columns as a pandas DataFrame (pandas is optional: ImportError without it)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame(self.columns)

    def _repr_html_(self) -> str:
        """The outcomes and each metric's statistics over the finished runs, for a notebook."""
        summary = self.summary
        o = summary.get("outcomes", {})
        head = (f"<p><b>{html.escape(str(summary.get('scenario', '')))}</b>: {self.completed} of "
                f"{self.runs} runs{' (interrupted)' if self.interrupted else ''}; "
                f"{o.get('finished', 0)} finished, {o.get('diverged', 0)} diverged, "
                f"{o.get('bad_input', 0)} bad input; acceptance passed by "
                f"<b>{o.get('acceptance_passed', 0)}</b> (pass rate {self.pass_rate:.3f})</p>")
        rows = ["<tr><th>metric</th><th>unit</th><th>mean [95 % interval]</th><th>p5</th>"
                "<th>median</th><th>p95</th><th>worst (run)</th></tr>"]
        for name, m in summary.get("metrics", {}).items():
            if not isinstance(m, dict) or not m.get("count"):
                continue
            lo, hi = m.get("mean_ci95", [math.nan, math.nan])
            cells = [html.escape(name), html.escape(str(m.get("unit", ""))),
                     f"{m['mean']:.4g} [{lo:.4g}, {hi:.4g}]", f"{m['p5']:.4g}",
                     f"{m['p50']:.4g}", f"{m['p95']:.4g}",
                     f"{m.get('worst', math.nan):.4g} ({m.get('worst_run', '')})"]
            rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
        return head + f"<p>Over the {html.escape(str(summary.get('metrics_over', '')))}:</p>" \
            f"<table>{''.join(rows)}</table>"

    def __repr__(self) -> str:
        return (f"afsmc.CampaignResult({self.completed} of {self.runs} runs"
                f"{', interrupted' if self.interrupted else ''}, pass rate {self.pass_rate:.3f})")


def _assignments(values: Any, what: str) -> list[str]:
    """{"k": "uniform(0, 1)"} or ["k=uniform(0, 1)"] as KEY=VALUE strings."""
    if values is None:
        return []
    if isinstance(values, Mapping):
        out = []
        for k, v in values.items():
            if isinstance(v, (list, tuple)) and what == "grid":  # (a, b, n)
                v = ":".join(str(x) for x in v)
            out.append(f"{k}={v}")
        return out
    return [str(v) for v in values]


def campaign(scenario: Union[Scenario, str, PathLike], runs: int = 0, vary: Any = None,
             threads: int | None = None, seed: int | None = None, grid: Any = None,
             realizations: int = 1, overrides: Overrides = None) -> CampaignResult:
    """N runs of a scenario in parallel, as ``afsmc campaign`` flies them (the same seeds,
    draws and records: ``runs_csv()`` is the CLI's runs.csv, byte for byte).

    ``vary``: ``{"vehicle.fin_coefficient_factor": "uniform(0.5, 2)"}`` (or ``--vary`` strings);
    ``grid``: ``{"depth.k1": (0.1, 0.3, 5)}`` (or ``"KEY=a:b:n"``), then ``runs`` must be 0 and
    the grid's cells × ``realizations`` are flown. ``threads``: ≥ 1 (ValueError otherwise),
    default (None) all cores. The GIL is released while it flies; Ctrl-C stops it cleanly — no
    new run starts, the runs in flight finish — and raises KeyboardInterrupt whose ``campaign``
    attribute holds the completed runs.
    Bad arguments raise :class:`CampaignError` or :class:`ScenarioError` before any run.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    if threads is None:
        threads = os.cpu_count() or 1
    else:
        if isinstance(threads, bool) or not hasattr(threads, "__index__"):
            raise TypeError(f"threads is an int or None, not a {type(threads).__name__}: "
                            f"{threads!r}")
        threads = operator.index(threads)
        if threads < 1:
            raise ValueError(f"threads must be ≥ 1, got {threads}")
    args = (runs, _assignments(vary, "vary"), scenario.overrides, seed, threads,
            _assignments(grid, "grid"), realizations)
    if os.path.isfile(scenario.source):
        handle = _afsmc.campaign(scenario.source, *args)
    else:  # a scenario from a text: the campaign reads it from a file of its own
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, (scenario.name or "scenario") + ".toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(scenario._text)
            handle = _afsmc.campaign(path, *args)
    result = CampaignResult(handle)
    if result.interrupted:
        error = KeyboardInterrupt(f"campaign interrupted: {result.completed} of {result.runs} "
                                  "runs completed (in the exception's .campaign)")
        error.campaign = result
        raise error
    return result


def margins(scenario: Union[Scenario, str, PathLike], overrides: Overrides = None,
            record_s: float = 100.0, frequencies: int = 40, amplitude: float = 0.01) -> dict:
    """Each channel's loop broken at its actuator command and measured with a multisine about
    where the scenario ends, as ``afsmc margins`` does (docs/margins.md): a dict with
    ``scenario``, ``control_period_s``, ``injection_start_s``, ``record_s`` and ``channels``, per
    channel ``omega_rad_s`` and ``loop`` (numpy arrays: ω and the complex L(jω)), ``distortion``,
    ``linear`` and the margins of margins.json (``phase_margin_deg``, ``delay_margin_s``, …;
    None where no crossover defines one). Bad options raise :class:`MarginsError`, a bad
    scenario :class:`ScenarioError`.
    """
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    args = (scenario.overrides, float(record_s), operator.index(frequencies), float(amplitude))
    if os.path.isfile(scenario.source):
        text, response = _afsmc.margins(scenario.source, *args)
    else:
        with tempfile.TemporaryDirectory() as d:  # a scenario from a text: a file of its own
            path = os.path.join(d, (scenario.name or "scenario") + ".toml")
            with open(path, "w", encoding="utf-8") as f:
                f.write(scenario._text)
            text, response = _afsmc.margins(path, *args)
    result = json.loads(text)
    for channel, (omega, loop) in response.items():
        result["channels"][channel].update(omega_rad_s=omega, loop=loop)
    return result


class Comparison:
    """Controllers flown on the same scenario, as ``afsmc compare`` flies them: ``results``
    maps each controller spec to its :class:`Result`; ``table()`` gives one row per
    controller (status, passed, and each channel's metrics as metrics.json names them,
    prefixed with the channel: ``depth_iae_m_s``)."""

    def __init__(self, channels: list[str], results: dict):
        self.channels = channels
        self.results = results

    def table(self) -> list[dict]:
        rows = []
        for spec, r in self.results.items():
            row = {"controller": spec, "status": r.status, "passed": r.passed}
            for c in self.channels:
                for k, v in r.metrics.get(c, {}).items():
                    if isinstance(v, (int, float)) and not isinstance(v, bool):
                        row[f"{c}_{k}"] = v
            rows.append(row)
        return rows

    def to_pandas(self):
        """table() as a pandas DataFrame (pandas is optional: ImportError without it)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame(self.table()).set_index("controller")

    def _repr_html_(self) -> str:
        """One row per controller: its verdict, and per channel whether it held, its largest
        error once settled, IAE and actuator variation (the units as metrics.json states them)."""
        head = ["<th>controller</th><th>status</th><th>passed</th>"]
        for c in self.channels:
            head.append(f"<th>{html.escape(c)}: held</th><th>max error once settled</th>"
                        f"<th>IAE</th><th>actuator variation</th>")
        rows = ["<tr>" + "".join(head) + "</tr>"]
        for spec, r in self.results.items():
            cells = [html.escape(spec), html.escape(r.status),
                     "yes" if r.passed else "<b>no</b>"]
            acceptance = r.metrics.get("acceptance", {})
            for c in self.channels:
                a = acceptance.get(c, {}) if isinstance(acceptance.get(c), dict) else {}
                unit = html.escape(str(a.get("unit", "")))
                m = r.metrics.get(c, {})
                cells += ["yes" if a.get("passed") else "<b>no</b>",
                          f"{a.get('max_settled_error', math.nan):.4g} {unit}",
                          _metric_cell(m, "iae_"), _metric_cell(m, "actuator_variation_")]
            rows.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
        return f"<table>{''.join(rows)}</table>"

    def __repr__(self) -> str:
        return f"afsmc.Comparison({', '.join(f'{k}: {r.status}' for k, r in self.results.items())})"


def _controller_specs(controllers: Any) -> list[str]:
    """The specs of ``"afsmc,smc,smc/pid"`` (or a list of them), checked by ``afsmc compare``'s
    own check of ``--controllers`` (ScenarioError, a ValueError): at least one, none empty, none
    twice."""
    if not isinstance(controllers, str):
        controllers = list(controllers)
        for s in controllers:
            if not isinstance(s, str):
                raise TypeError(f"a controller spec is a str such as 'smc' or 'smc/pid', got {s!r}")
    return _afsmc.controller_specs(controllers)


def compare(scenario: Union[Scenario, str, PathLike], controllers: Any = ("afsmc", "smc"),
            overrides: Overrides = None) -> Comparison:
    """Flies the scenario once per controller spec, as ``afsmc compare --controllers``: a spec
    names one law for every channel (``"smc"``) or one per channel (``"smc/pid"``: depth, then
    heading). It is the CLI's compare (io::plan_comparison and io::fly_comparison, with the GIL
    released): every controller's scenario is read and assembled before the first run flies;
    each run is the CLI's, bit for bit; a spec may not be empty or named twice; and every run
    must meet the same disturbance as those before it (RuntimeError otherwise)."""
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario, overrides)
    elif overrides:
        scenario = scenario.with_overrides(overrides)
    specs = _controller_specs(controllers)
    channels, flown = _afsmc.compare(scenario._text, scenario._source, scenario._overrides, specs)
    results = {spec: Result(Scenario(scenario._text, scenario._source, overrides, handle), run)
               for spec, overrides, handle, run in flown}
    return Comparison(channels, results)
