"""The Python bindings: the same numbers as the CLI, bad input as exceptions with positions,
round trips, numpy without copies, the GIL released while the C++ core flies.

Run by ctest (python.pytest) with PYTHONPATH=build/python, AFSMC_CLI (the afsmc executable)
and AFSMC_SOURCE_DIR set."""

import csv
import json
import math
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import afsmc

SOURCE = Path(os.environ.get("AFSMC_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("AFSMC_CLI", str(SOURCE / "build" / "bin" / "afsmc"))
SCENARIOS = sorted((SOURCE / "scenarios").glob("*.toml"))


def cli_run(scenario: Path, out: Path, *sets: str) -> Path:
    args = [CLI, "run", str(scenario), "--no-figures", "--out", str(out)]
    for s in sets:
        args += ["--set", s]
    done = subprocess.run(args, capture_output=True, text=True)
    assert done.returncode in (0, 3, 4), done.stderr  # passed, diverged, failed acceptance
    return out


def read_csv(path: Path) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, values = rows[0], rows[1:]
    return {n: [float(r[i]) for r in values] for i, n in enumerate(names)}


def test_version_is_the_cli_s():
    out = subprocess.run([CLI, "--version"], capture_output=True, text=True).stdout.strip()
    assert out == f"afsmc {afsmc.__version__}"


@pytest.mark.parametrize("scenario", SCENARIOS, ids=[s.stem for s in SCENARIOS])
def test_every_shipped_scenario_flies_bit_identical_to_the_cli(scenario, tmp_path):
    out = cli_run(scenario, tmp_path / "cli")
    expected = read_csv(out / "trajectory.csv")
    r = afsmc.run(afsmc.load_scenario(scenario))
    assert list(r.trajectory) == list(expected)
    assert r.trajectory.rows == len(expected["t"])
    for name, values in expected.items():
        got = r.trajectory[name]
        # Every digit: the CSV holds shortest round-trip decimals, so float() gives the double.
        assert got.tolist() == values, name
    with open(out / "metrics.json") as f:
        assert r.metrics == json.load(f)
    assert r.passed == r.metrics["acceptance"]["passed"]
    assert r.status == r.metrics["status"]


def test_overrides_are_the_cli_s_set(tmp_path):
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    sets = {"simulation.duration_s": 30.0, "depth.k1": 0.25, "depth.controller": "smc"}
    out = cli_run(scenario, tmp_path / "cli", *(f"{k}={v}" for k, v in sets.items()))
    r = afsmc.run(scenario, overrides=sets)
    expected = read_csv(out / "trajectory.csv")
    assert r.trajectory["z"].tolist() == expected["z"]
    assert r.scenario["depth.controller"] == "smc"
    assert r.scenario["simulation.duration_s"] == 30.0


def test_a_bad_value_raises_with_file_line_column_and_key():
    bad = SOURCE / "tests" / "data" / "bad" / "b0_wrong_length.toml"
    with pytest.raises(afsmc.ScenarioError) as e:
        afsmc.load_scenario(bad)
    assert e.value.file == str(bad)
    assert e.value.line == 4
    assert e.value.column > 0
    assert e.value.key == "depth.afsmc.b0"
    assert str(e.value).startswith(f"{bad}:4:")
    assert isinstance(e.value, ValueError)


def test_a_bad_override_names_itself_as_the_cli_does():
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    with pytest.raises(afsmc.ScenarioError) as e:
        afsmc.load_scenario(scenario, overrides={"depth.k1": -2})
    assert str(e.value).startswith("--set depth.k1=-2: depth.k1: must be > 0")
    assert (e.value.key, e.value.line, e.value.file) == ("depth.k1", 0, "--set depth.k1=-2")
    s = afsmc.load_scenario(scenario)
    with pytest.raises(afsmc.ScenarioError, match="did you mean"):
        s["depth.kk1"] = 0.2
    assert s.overrides == []  # a rejected value changes nothing
    with pytest.raises(KeyError):
        _ = s["depth.no_such_key"]
    with pytest.raises(TypeError):
        afsmc.load_scenario(scenario, overrides={"depth.k1": {"a": 1}})


def test_a_directory_or_a_missing_file_is_a_scenario_error(tmp_path):
    with pytest.raises(afsmc.ScenarioError):
        afsmc.load_scenario(tmp_path)
    with pytest.raises(afsmc.ScenarioError, match="cannot open"):
        afsmc.load_scenario(tmp_path / "none.toml")


def test_toml_round_trip_and_item_access():
    s = afsmc.load_scenario(SOURCE / "scenarios" / "cart-pole.toml")
    text = s.to_toml()
    back = afsmc.Scenario.from_toml(text, source="resolved")
    assert back.to_toml() == text
    assert s["plant"] == "cart_pole"
    assert s["cart.reference_m"] == 1.0
    s["cart.reference_m"] = 0.5
    assert s["cart.reference_m"] == 0.5
    assert s.overrides == ["cart.reference_m=0.5"]
    assert afsmc.Scenario.from_toml("").name == ""  # every key at its default


def test_the_trajectory_is_numpy_over_the_run_s_memory():
    r = afsmc.run(SOURCE / "scenarios" / "tora.toml")
    xi = r.trajectory["xi"]
    assert xi.dtype == np.float64 and xi.shape == (r.trajectory.rows,)
    assert not xi.flags.writeable and not xi.flags.owndata
    assert r.trajectory["xi"] is xi
    assert np.shares_memory(xi, r.trajectory._handle.column("xi"))
    with pytest.raises(KeyError):
        _ = r.trajectory["no_such_column"]
    del r  # the array keeps the run alive
    assert math.isfinite(float(xi[-1]))


def test_to_pandas_when_pandas_is_installed():
    pandas = pytest.importorskip("pandas")
    r = afsmc.run(SOURCE / "scenarios" / "ball-beam.toml")
    df = r.trajectory.to_pandas()
    assert isinstance(df, pandas.DataFrame) and list(df.columns) == list(r.trajectory)


def test_the_gil_is_released_while_the_core_flies():
    scenario = afsmc.load_scenario(SOURCE / "scenarios" / "paper-disturbed.toml",
                                   overrides={"simulation.duration_s": 2000.0})
    done = {}

    def fly():
        t = time.perf_counter()
        done["result"] = afsmc.run(scenario)
        done["seconds"] = time.perf_counter() - t

    worker = threading.Thread(target=fly)
    ticks = [time.perf_counter()]  # from before the start: the worker may take the GIL at once
    worker.start()
    while worker.is_alive():
        ticks.append(time.perf_counter())
    ticks.append(time.perf_counter())  # a run holding the GIL ends the loop after its gap
    worker.join()
    gaps = np.diff(ticks)
    # Holding the GIL, the run would stop this loop for its whole duration.
    assert gaps.max() < 0.5 * done["seconds"], (gaps.max(), done["seconds"])
    assert done["result"].status == "finished"


def test_a_campaign_is_the_cli_s_byte_for_byte(tmp_path):
    scenario = SOURCE / "scenarios" / "cart-pole.toml"
    vary = {"cart_pole.theta0_deg": "uniform(-20, 20)", "cart_pole.true_mass_factor": "choice(1, 2)"}
    c = afsmc.campaign(scenario, runs=24, vary=vary, threads=2, seed=7)
    args = [CLI, "campaign", str(scenario), "--runs", "24", "--threads", "1", "--seed", "7",
            "--no-figures", "--out", str(tmp_path / "cli")]
    for k, v in vary.items():
        args += ["--vary", f"{k}={v}"]
    done = subprocess.run(args, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert c.runs_csv() == (tmp_path / "cli" / "runs.csv").read_text()
    expected = read_csv_columns(tmp_path / "cli" / "runs.csv")
    assert c.columns["cart_pole.theta0_deg"].tolist() == expected["cart_pole_theta0_deg"]
    assert c.columns["final_theta_deg"].tolist() == expected["final_theta_deg"]
    assert c.passed.tolist() == [v == "1" for v in expected["acceptance_passed_raw"]]
    assert c.completed == 24 and not c.interrupted
    assert c.summary["outcomes"]["finished"] == sum(s == "finished" for s in c.columns["status"])


def read_csv_columns(path: Path) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    names, values = rows[0], rows[1:]
    out = {}
    for i, n in enumerate(names):
        try:
            out[n] = [float(r[i]) for r in values]
        except ValueError:
            out[n] = [r[i] for r in values]
    out["acceptance_passed_raw"] = [r[names.index("acceptance_passed")] for r in values]
    return out


def test_bad_campaign_arguments_raise_before_any_run():
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    with pytest.raises(afsmc.CampaignError, match="--runs"):
        afsmc.campaign(scenario, runs=0)
    with pytest.raises(afsmc.CampaignError, match="--vary depth.kk1"):
        afsmc.campaign(scenario, runs=2, vary={"depth.kk1": "uniform(0.1, 0.3)"})


def test_a_scenario_from_text_flies_a_campaign():
    s = afsmc.Scenario.from_toml((SOURCE / "scenarios" / "tora.toml").read_text())
    c = afsmc.campaign(s, runs=4, vary={"tora.xi0_nd": "uniform(0.5, 1)"}, threads=2)
    assert c.completed == 4 and c.pass_rate == 1.0
    page = c._repr_html_()
    assert "4 of 4 runs" in page and "pass rate 1.000" in page
    assert "<td>platform_iae_nd_s</td><td>nd·s</td>" in page, page
    assert page.count("<tr>") == 1 + len(c.summary["metrics"])


def test_ctrl_c_stops_a_campaign_and_keeps_its_finished_runs(tmp_path):
    script = tmp_path / "interrupt.py"
    script.write_text(f"""
import os, signal, threading, afsmc
threading.Timer(0.6, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
try:
    afsmc.campaign({str(SOURCE / "scenarios" / "paper-disturbed.toml")!r}, runs=2000, threads=2)
except KeyboardInterrupt as e:
    print("interrupted", e.campaign.completed, e.campaign.runs, e.campaign.interrupted)
""")
    t = time.perf_counter()
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True,
                          timeout=60, env=os.environ)
    seconds = time.perf_counter() - t
    assert done.returncode == 0, done.stderr
    word, completed, runs, interrupted = done.stdout.split()
    assert word == "interrupted" and runs == "2000" and interrupted == "True"
    assert 0 < int(completed) < 2000
    assert seconds < 10  # stopped, not flown to the end (2000 runs take ≈ 15 s on 2 cores)


def test_a_python_law_flies_as_the_built_in_law_it_reproduces():
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    sets = {"simulation.duration_s": 20.0}
    fixed = afsmc.run(scenario, overrides={**sets, "depth.controller": "fixed",
                                           "depth.fixed.command": 3.0})
    calls = []
    u = float(fixed.trajectory["delta_s_cmd"][1])  # 3° in rad, as the fixed law converts it

    def three_degrees(s, e, e_rate, desired_acceleration, ts):
        calls.append(ts)
        return u

    mine = afsmc.run(scenario, overrides=sets, controllers={"depth": three_degrees})
    assert mine.trajectory["delta_s"].tolist() == fixed.trajectory["delta_s"].tolist()
    assert mine.trajectory["z"].tolist() == fixed.trajectory["z"].tolist()
    assert len(calls) == round(20.0 / calls[0]) + 1  # every control period, t = 0 … 20 s
    assert mine.scenario["depth.controller"] == "python"


def test_a_python_law_is_saturated_and_its_exception_raised_after_the_run():
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    r = afsmc.run(scenario, overrides={"simulation.duration_s": 5.0},
                  controllers={"heading": lambda *a: 10.0})  # 10 rad: at the 13.6° limit
    assert np.allclose(np.degrees(r.trajectory["delta_r_cmd"][1:]), 13.6)

    def broken(s, *rest):
        raise RuntimeError("the law broke")

    with pytest.raises(RuntimeError, match="the law broke"):
        afsmc.run(scenario, overrides={"simulation.duration_s": 5.0},
                  controllers={"depth": broken})
    with pytest.raises(TypeError):
        afsmc.run(scenario, controllers={"depth": 3.0})


def test_compare_flies_each_controller_as_the_cli_compare(tmp_path):
    scenario = SOURCE / "scenarios" / "cart-pole-model-error.toml"
    c = afsmc.compare(scenario, ["afsmc", "smc"])
    done = subprocess.run([CLI, "compare", str(scenario), "--controllers", "afsmc,smc",
                           "--no-figures", "--out", str(tmp_path / "cli")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    for spec in ("afsmc", "smc"):
        expected = read_csv(tmp_path / "cli" / spec / "trajectory.csv")
        assert c.results[spec].trajectory["x"].tolist() == expected["x"]
        assert c.results[spec].scenario["cart.controller"] == spec
    rows = {r["controller"]: r for r in c.table()}
    assert rows["smc"]["cart_iae_m_s"] == c.results["smc"].metrics["cart"]["iae_m_s"]
    page = c._repr_html_()
    assert page.count("<tr>") == 3 and "<td>afsmc</td>" in page and "<td>smc</td>" in page
    assert "cart: held" in page and "(m·s)" in page
    with pytest.raises(ValueError, match="names 2 controllers for 1 channels"):
        afsmc.compare(scenario, ["afsmc/smc"])
    with pytest.raises(afsmc.ScenarioError, match="--controllers: .bogus. for the cart channel"):
        afsmc.compare(scenario, ["afsmc", "bogus"])


def test_the_core_s_afsmc_channel_replays_the_run_s_depth_law():
    s = afsmc.load_scenario(SOURCE / "scenarios" / "paper-nominal.toml",
                            overrides={"simulation.log_period_s": 0.01,
                                       "simulation.duration_s": 20.0})
    tr = afsmc.run(s).trajectory
    partition = afsmc.core.GaussianPartition.evenly_spaced(s["depth.afsmc.rules"],
                                                           s["depth.afsmc.s_max"])
    law = afsmc.core.AfsmcChannel(partition, s["depth.afsmc.b0"],
                                  alpha1=s["depth.afsmc.alpha1"], alpha2=s["depth.afsmc.alpha2"],
                                  kappa0=s["depth.afsmc.kappa0"],
                                  direction=s["depth.afsmc.direction"],
                                  u_max=math.radians(s["vehicle.fin_limit_deg"]))
    ts = s["simulation.control_period_s"]
    commands, kappas, singletons = [], [], []
    for sk in tr["s_pitch"][:-1]:  # one logged row per control period
        kappas.append(law.kappa_hat)
        singletons.append(law.b_hat)
        commands.append(law.step(float(sk), ts)["u"])
    # Row k logs the command of step k and the κ̂ and B̂ it used (docs/outputs.md).
    assert commands == tr["delta_s_cmd"][:-1].tolist()
    assert kappas == tr["kappa_pitch"][:-1].tolist()
    for r in range(len(partition)):
        assert [b[r] for b in singletons] == tr[f"b_pitch_{r}"][:-1].tolist()


def test_the_core_s_partition_and_its_checks():
    p = afsmc.core.GaussianPartition.evenly_spaced(6, 1.0)
    assert len(p) == 6 and p.centres[0] == -1.0 and p.centres[-1] == 1.0
    for s in (-5.0, -0.3, 0.0, 0.7, 40.0, math.inf):
        w = p.firing_strengths(s)
        assert w.shape == (6,) and abs(w.sum() - 1.0) < 1e-15 and (w >= 0).all()
    assert p.membership(0, -1.0) == 1.0
    with pytest.raises(afsmc.ParameterError, match="b0"):
        afsmc.core.AfsmcChannel(p, [0.0] * 5)
    with pytest.raises(ValueError, match="alpha1"):
        afsmc.core.AfsmcChannel(p, [0.0] * 6, alpha1=-1.0)
    with pytest.raises(ValueError):
        afsmc.core.GaussianPartition([0.0, 1.0], [1.0, -1.0])


def test_the_core_s_remus_trims_as_the_cli_and_its_derivative_vanishes_there():
    vehicle = afsmc.core.Remus100()
    t = vehicle.trim()
    assert t["converged"] and t["residual"] < 1e-12
    x, fins = t["state"], t["fins"]
    assert x.shape == (12,) and fins.shape == (2,)
    assert np.abs(vehicle.derivative(x, fins)[:6]).max() < 1e-12
    printed = subprocess.run([CLI, "trim"], capture_output=True, text=True).stdout
    assert f"u     = {x[0]:8.4f} m/s" in printed
    assert f"delta_s = {math.degrees(fins[0]):8.3f} deg" in printed
    # The fins move the vehicle: a stern-plane step pitches the nose down (+δs → q < 0).
    kicked = vehicle.derivative(x, fins + np.array([0.05, 0.0]))
    assert kicked[4] < 0
    # A current changes the forces (through the relative velocity), not the kinematics of the
    # absolute velocity: the position rates stay, the accelerations change.
    still = vehicle.derivative(x, fins)
    assert np.array_equal(vehicle.derivative(x, fins, np.zeros(3)), still)
    flowing = vehicle.derivative(x, fins, current_ned=np.array([0.5, 0.0, 0.0]))
    assert np.array_equal(flowing[6:9], still[6:9])
    assert np.abs(flowing[:6] - still[:6]).max() > 1e-3
    with pytest.raises(afsmc.ParameterError, match="fin_coefficient_factor"):
        afsmc.core.Remus100(fin_coefficient_factor=-1.0)


def test_the_docs_and_type_stubs_name_what_the_module_has():
    import re

    from afsmc import _afsmc

    for f in (afsmc.run, afsmc.load_scenario, afsmc.campaign, afsmc.compare):
        assert f.__doc__ and len(f.__doc__) > 100, f
    stub = (Path(afsmc.__file__).parent / "_afsmc.pyi").read_text()
    names = re.findall(r"^(?:def|class) (\w+)", stub, flags=re.M)
    assert len(names) > 10
    for name in names:
        assert hasattr(_afsmc, name), name
    for name in re.findall(r"^    class (\w+)", stub, flags=re.M):
        assert hasattr(_afsmc.core, name), name


def test_the_core_s_surfaces_are_eqs_80_and_86():
    k1, k2, u0 = 0.1, 0.8, 1.5
    a = afsmc.core.pitch_surface(k1, k2, u0)
    # s_p = q~ + (k2 + k1·u0)·θ~ − k1·k2·z~ (Eq. (80)), over [z~, θ~, q~].
    assert np.allclose(a, [-k1 * k2, k2 + k1 * u0, 1.0], rtol=0, atol=1e-15)
    assert np.allclose(afsmc.core.yaw_surface(0.4), [0.4, 1.0], rtol=0, atol=1e-15)
    with pytest.raises(afsmc.ParameterError, match="u0"):
        afsmc.core.pitch_surface(k1, k2, 0.0)


def test_the_core_s_ocean_current():
    c = afsmc.core.OceanCurrent.constant(0.5, math.radians(30), math.radians(10))
    v = c.velocity_ned
    h = 0.5 * math.cos(math.radians(10))
    assert np.allclose(v, [h * math.cos(math.radians(30)), h * math.sin(math.radians(30)),
                           0.5 * math.sin(math.radians(10))], rtol=0, atol=1e-15)
    params = dict(mu0=0.1, noise_intensity=0.05, mean=0.3, initial=0.3, minimum=0.0,
                  maximum=0.5)
    a, b, other = (afsmc.core.OceanCurrent.gauss_markov(**params, seed=s) for s in (1, 1, 2))
    speeds = {0: [], 1: [], 2: []}
    for _ in range(2000):
        for k, current in enumerate((a, b, other)):
            current.advance(0.1)
            speeds[k].append(current.speed)
    assert speeds[0] == speeds[1] and speeds[0] != speeds[2]  # the seed decides, and only it
    assert 0.0 <= min(speeds[0]) and max(speeds[0]) <= 0.5
    with pytest.raises(afsmc.ParameterError):
        afsmc.core.OceanCurrent.constant(-1.0)


def test_margins_are_the_cli_s(tmp_path):
    scenario = SOURCE / "scenarios" / "cart-pole-flight-ready.toml"
    m = afsmc.margins(scenario, record_s=20, amplitude=0.002)
    done = subprocess.run([CLI, "margins", str(scenario), "--record-s", "20", "--amplitude",
                           "0.002", "--no-figures", "--out", str(tmp_path / "cli")],
                          capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    expected = json.loads((tmp_path / "cli" / "margins.json").read_text())
    cart = m["channels"]["cart"]
    assert cart["linear"] and cart["loop"].dtype == np.complex128
    assert len(cart["omega_rad_s"]) == len(cart["loop"]) == expected["channels"]["cart"]["frequencies"]
    for key in ("phase_margin_deg", "delay_margin_s", "gain_margin_db", "peak_sensitivity"):
        assert cart[key] == expected["channels"]["cart"][key], key  # bit for bit
    assert 0.01 < cart["delay_margin_s"] < 0.08
    with pytest.raises(afsmc.MarginsError, match="--amplitude 0.9"):
        afsmc.margins(scenario, amplitude=0.9)


def test_save_writes_the_cli_run_folder(tmp_path):
    # The same scenario through `afsmc run --out` and Result.save: the same data files, byte for
    # byte, and the figures; a foreign folder is refused without force.
    scenario = SOURCE / "scenarios" / "paper-nominal.toml"
    sets = ["simulation.duration_s=30"]
    cli_out = cli_run(scenario, tmp_path / "cli", *sets)
    r = afsmc.run(afsmc.load_scenario(scenario, overrides=sets))
    saved = r.save(tmp_path / "py")
    for name in ("trajectory.csv", "metrics.json", "scenario.resolved.toml", "spectrum.csv",
                 "actuator_window.csv"):
        assert (saved / name).read_bytes() == (cli_out / name).read_bytes(), name
    assert (saved / "figures" / "depth.png").stat().st_size > 1000
    foreign = tmp_path / "mine"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("not afsmc's")
    with pytest.raises(afsmc.OutputFolderRefused):
        r.save(foreign, figures=False)
    assert (foreign / "notes.txt").read_text() == "not afsmc's"
    r.save(saved, figures=False)  # its own earlier output: replaced
    assert not (saved / "figures").exists()


def test_a_result_shows_its_verdict_and_metrics_as_html():
    r = afsmc.run(afsmc.load_scenario(SOURCE / "scenarios" / "paper-nominal.toml",
                                      overrides={"simulation.duration_s": 30}))
    page = r._repr_html_()
    assert "paper-nominal" in page and ("passed" in page)
    assert "<td>depth</td>" in page and "<td>heading</td>" in page
    assert "(m·s)" in page and "(deg/s)" in page


@pytest.mark.parametrize("name", ["paper-nominal.toml", "cart-pole.toml"])
def test_plot_draws_each_channel_with_its_actuator_as_steps_and_limits(name, tmp_path):
    r = afsmc.run(afsmc.load_scenario(SOURCE / "scenarios" / name,
                                      overrides={"simulation.duration_s": 10}))
    channels = r._handle.channels
    fig = r.plot()
    axes = fig.axes
    assert len(axes) == 2 * len(channels)
    units = r.trajectory.units
    for j, c in enumerate(channels):
        top, bottom = axes[j], axes[len(channels) + j]
        shown = {"rad": "deg"}.get(c["unit"], c["unit"])
        assert top.get_ylabel() == f"{c['name']} [{shown}]"
        assert units[c["output"]] == c["unit"] and units[c["actuator"]] == c["actuator_unit"]
        assert any(line.get_drawstyle() == "steps-post" for line in bottom.get_lines())
        assert bottom.get_xlabel() == "time [s]"
        assert any(str(h.get_label()).startswith("tolerance ±") for h in top.collections)
        if math.isfinite(c["actuator_limit"]):
            labels = [line.get_label() for line in bottom.get_lines()]
            assert "limit" in labels
    fig.savefig(tmp_path / "plot.png", dpi=80)
    assert (tmp_path / "plot.png").stat().st_size > 5000
    assert units["t"] == "s"
    if name == "paper-nominal.toml":  # every state column has its unit (sim::ColumnInfo)
        state = ("x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r",
                 "delta_s", "delta_r", "delta_s_cmd", "delta_r_cmd",
                 "current_n", "current_e", "current_d")
        assert [units[n] for n in state] == ["m"] * 3 + ["rad"] * 3 + ["m/s"] * 3 + \
            ["rad/s"] * 3 + ["rad"] * 4 + ["m/s"] * 3
