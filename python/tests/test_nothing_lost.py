"""Issue 22, "Nothing lost": a Python law lives as long as its run (no more), a non-finite or
non-numeric law result is reported, Ctrl-C stops a run with its partial result, and bad
arguments are refused with the right exception instead of being ignored or crashing.

Run by ctest (python.pytest) with PYTHONPATH=build/python and AFSMC_SOURCE_DIR set."""

import gc
import json
import os
import subprocess
import sys
import threading
import weakref
from pathlib import Path

import numpy as np
import pytest

import afsmc

SOURCE = Path(os.environ.get("AFSMC_SOURCE_DIR", Path(__file__).resolve().parents[2]))
NOMINAL = SOURCE / "scenarios" / "paper-nominal.toml"


def short(duration_s: float = 0.5) -> afsmc.Scenario:
    return afsmc.load_scenario(NOMINAL, overrides={"simulation.duration_s": duration_s})


def rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def run_python(code: str, timeout: float = 60) -> subprocess.CompletedProcess:
    """`code` in a fresh interpreter (with this one's environment: PYTHONPATH finds afsmc)."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          timeout=timeout, env=os.environ, cwd=SOURCE)


# --- 1. A law is released with its run --------------------------------------------------------


def law_holding(megabytes: float):
    big = np.full(int(megabytes * 1e6 / 8), 1.0)  # 800 KB for 0.8
    return lambda s, e, e_rate, desired_acceleration, ts: 0.0 * big[0]


def test_a_thousand_runs_of_fresh_laws_do_not_grow_the_process():
    s = short()
    r = afsmc.run(s, controllers={"depth": law_holding(0.8)})
    assert r.status == "finished"
    del r
    gc.collect()
    after_first = rss_bytes()
    for _ in range(999):
        afsmc.run(s, controllers={"depth": law_holding(0.8)})
    gc.collect()
    after_all = rss_bytes()
    # Kept alive, the 999 laws' arrays alone would be ≈ 800 MB.
    grown = after_all - after_first
    print(f"RSS after the first run {after_first / 1e6:.1f} MB, after 1000 runs "
          f"{after_all / 1e6:.1f} MB ({grown / 1e6:+.1f} MB)")
    assert grown < 10e6, (after_first, after_all)
    assert afsmc._afsmc.registered_laws() == {}


def test_a_law_is_released_after_its_run_even_when_it_raises():
    class Law:
        def __call__(self, *args):
            return 0.01

    class Broken:
        def __call__(self, *args):
            raise RuntimeError("the law broke")

    law, broken = Law(), Broken()
    refs = [weakref.ref(law), weakref.ref(broken)]
    r = afsmc.run(short(), controllers={"depth": law})
    with pytest.raises(RuntimeError, match="the law broke"):
        afsmc.run(short(), controllers={"heading": broken})
    del law, broken
    gc.collect()
    assert [ref() for ref in refs] == [None, None]  # nothing but the run held them
    assert afsmc._afsmc.registered_laws() == {}
    # The Result's scenario names the law; flown again without it, the error says so.
    assert r.scenario["depth.controller"] == "python"
    with pytest.raises(afsmc.ParameterError, match="depth.python.function: no Python law named "
                                                   "'depth:") as e:
        afsmc.run(r.scenario)
    assert r.scenario["depth.python.function"] in str(e.value)
    # Given again, it flies; and the scenario's channels can still be named (compare).
    again = afsmc.run(r.scenario, controllers={"depth": lambda *a: 0.01})
    assert again.trajectory["delta_s_cmd"].tolist() == r.trajectory["delta_s_cmd"].tolist()
    assert afsmc.compare(r.scenario, ["smc"]).results["smc"].status == "finished"


def test_two_concurrent_runs_of_one_law_share_its_registration():
    both_flying = threading.Barrier(2, timeout=30)
    counts, seen, lock = [], set(), threading.Lock()

    def law(s, *rest):
        me = threading.get_ident()
        if me not in seen:  # the first call of each run: wait until both runs fly
            with lock:
                seen.add(me)
            both_flying.wait()
            counts.append(list(afsmc._afsmc.registered_laws().values()))
            both_flying.wait()  # neither run ends before both have counted
        return -0.1 * s

    results = {}

    def fly(duration):
        results[duration] = afsmc.run(short(duration), controllers={"depth": law})

    workers = [threading.Thread(target=fly, args=(d,)) for d in (1.0, 20.0)]
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    assert counts == [[2], [2]]  # one name, registered by both runs
    assert {d: r.status for d, r in results.items()} == {1.0: "finished", 20.0: "finished"}
    assert afsmc._afsmc.registered_laws() == {}


# --- 2. A non-finite command ends the run as diverged ------------------------------------------


@pytest.mark.parametrize("value", ["nan", "inf", "-inf"])
def test_a_non_finite_law_command_ends_the_run_as_diverged(value):
    u = float(value)
    calls = []

    def runaway(s, e, e_rate, desired_acceleration, ts):
        calls.append(ts)
        return 0.01 if len(calls) < 20 else u

    r = afsmc.run(short(5.0), controllers={"depth": runaway})
    assert r.status == "diverged" and not r.passed
    assert r.reason == f"the depth command is {'+' if value == 'inf' else ''}{value}"
    assert r.metrics["status"] == "diverged" and r.metrics["status_reason"] == r.reason
    ts = calls[0]
    assert r.t_end == pytest.approx(19 * ts)  # the 20th call, at t = 19·Ts, ended it
    assert len(calls) == 20  # not called again
    assert np.isfinite(r.trajectory["delta_s_cmd"]).all()  # never saturated into the log
    assert r.trajectory["t"][-1] < r.t_end


# --- 3. Ctrl-C stops a run, keeping what it flew -----------------------------------------------


def test_ctrl_c_stops_a_run_and_keeps_its_partial_result():
    duration = 200000.0  # ≈ 17 s of flight on this machine
    done = run_python(f"""
import json, os, signal, threading, time, afsmc
s = afsmc.load_scenario("scenarios/paper-nominal.toml",
                        overrides={{"simulation.duration_s": {duration},
                                    "simulation.log_period_s": 10.0}})
sent = {{}}
def interrupt():
    sent["t"] = time.perf_counter()
    os.kill(os.getpid(), signal.SIGINT)
threading.Timer(0.3, interrupt).start()
try:
    afsmc.run(s)
    print(json.dumps({{"interrupted": False}}))
except KeyboardInterrupt as e:
    caught = time.perf_counter()
    r = e.result
    print(json.dumps({{"interrupted": True, "latency_s": caught - sent["t"], "status": r.status,
                      "t_end": r.t_end, "rows": r.trajectory.rows,
                      "last_t": float(r.trajectory["t"][-1]), "message": str(e),
                      "metrics_status": r.metrics["status"]}}))
""")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["interrupted"], out
    print(f"SIGINT to KeyboardInterrupt: {out['latency_s'] * 1e3:.1f} ms")
    assert out["latency_s"] < 2.0  # ≤ 1 % of the run (≈ 0.17 s) plus a check's delay
    assert 0 < out["t_end"] < duration / 4  # well before its end
    assert out["status"] == out["metrics_status"] == "running"
    assert 0 < out["rows"] and out["last_t"] <= out["t_end"]
    assert "run interrupted at t =" in out["message"]


def test_ctrl_c_inside_a_python_law_stops_the_run_too():
    done = run_python("""
import json, os, signal, threading, time, afsmc
s = afsmc.load_scenario("scenarios/paper-nominal.toml",
                        overrides={"simulation.duration_s": 50000.0,
                                   "simulation.log_period_s": 10.0})
calls = []
def law(s, *rest):
    calls.append(1)
    if len(calls) == 1000:
        os.kill(os.getpid(), signal.SIGINT)  # delivered in the law's own Python code
    return -0.1 * s
try:
    afsmc.run(s, controllers={"depth": law})
    print(json.dumps({"interrupted": False}))
except KeyboardInterrupt as e:
    print(json.dumps({"interrupted": True, "calls": len(calls), "rows": e.result.trajectory.rows,
                      "laws": afsmc._afsmc.registered_laws()}))
""")
    assert done.returncode == 0, done.stderr
    out = json.loads(done.stdout)
    assert out["interrupted"], out
    assert out["laws"] == {}  # released on the way out
    # Stopped at the next check (≤ 1 % of the run: 50 000 control periods), not at the end.
    assert 1000 <= out["calls"] <= 1000 + 50001
    assert out["rows"] > 0


# --- 4.-8. Bad arguments -----------------------------------------------------------------------


def test_a_handle_of_none_is_a_type_error_not_a_crash():
    done = run_python("""
import afsmc
from afsmc import _afsmc
s = afsmc.load_scenario("scenarios/paper-nominal.toml")
s._handle = None
for f in (lambda: afsmc.run(s), lambda: _afsmc.compare(None, "x", [], ["smc"]),
          lambda: _afsmc.run(None), lambda: _afsmc.read_scenario(None, "x", [])):
    try:
        f()
        print("accepted")
    except TypeError:
        print("TypeError")
""")
    assert done.returncode == 0, (done.returncode, done.stderr)
    assert done.stdout.split() == ["TypeError"] * 4


@pytest.mark.parametrize("threads", [0, -1])
def test_a_campaign_refuses_fewer_than_one_thread(threads):
    with pytest.raises(ValueError, match=f"threads must be ≥ 1, got {threads}"):
        afsmc.campaign(SOURCE / "scenarios" / "tora.toml", runs=2, threads=threads)
    with pytest.raises(ValueError, match="threads must be ≥ 1"):  # the module refuses it too
        afsmc._afsmc.campaign(str(SOURCE / "scenarios" / "tora.toml"), 2, [], [], None, threads,
                              [], 1)
    assert afsmc.campaign(SOURCE / "scenarios" / "tora.toml", runs=2, threads=None).completed == 2


@pytest.mark.parametrize("value, shown", [("abc", "'abc' (str)"), (None, "None (NoneType)"),
                                          ([0.1], "[0.1] (list)")])
def test_a_law_returning_no_number_is_a_type_error_naming_it(value, shown):
    def my_law(*args):
        return value

    with pytest.raises(TypeError) as e:
        afsmc.run(short(), controllers={"depth": my_law})
    assert str(e.value) == f"the depth law my_law returned {shown}, not a number"
    with pytest.raises(TypeError, match=r"^the heading law <lambda> returned"):
        afsmc.run(short(), controllers={"heading": lambda *a: value})


@pytest.mark.parametrize("path", [None, 5, 2.5, b"scenarios/paper-nominal.toml", ["a.toml"]])
def test_load_scenario_refuses_what_is_not_a_path(path):
    with pytest.raises(TypeError, match="str or an os.PathLike"):
        afsmc.load_scenario(path)
    with pytest.raises(TypeError, match="str or an os.PathLike"):
        afsmc.run(path)


def test_numpy_scalars_are_override_values():
    s = afsmc.load_scenario(NOMINAL, overrides={
        "depth.k1": np.float32(0.2), "simulation.seed": np.int64(3),
        "depth.afsmc.freeze_on_saturation": np.bool_(True), "simulation.duration_s": np.array(30),
        "depth.afsmc.alpha1": np.float16(9.5), "depth.afsmc.b0": [np.float32(0.5)] * 6})
    assert s["depth.k1"] == float(np.float32(0.2))
    assert s["simulation.seed"] == 3 and isinstance(s["simulation.seed"], int)
    assert s["depth.afsmc.freeze_on_saturation"] is True
    assert s["simulation.duration_s"] == 30.0
    assert s["depth.afsmc.alpha1"] == 9.5
    assert s["depth.afsmc.b0"] == [0.5] * 6
    s["heading.reference_deg"] = np.int32(45)
    assert s["heading.reference_deg"] == 45
    for bad in (np.datetime64("2020-01-01"), np.complex64(1j), np.array([0.1, 0.2]), object()):
        with pytest.raises(TypeError, match="cannot give a"):
            afsmc.load_scenario(NOMINAL, overrides={"depth.k1": bad})


# --- compare: the CLI's checks of --controllers and of the disturbance ------------------------


@pytest.mark.parametrize("controllers, message", [
    ("afsmc,afsmc", "'afsmc' is named twice"),
    (["smc", "pid", "smc"], "'smc' is named twice"),
    ("afsmc,,smc", "controller 2 of 3 is empty"),
    (",", "name at least one controller"),
    ([], "name at least one controller"),
    ("smc/", "--controllers smc/: --controllers: no controller for the heading channel"),
])
def test_compare_refuses_controllers_the_cli_refuses(controllers, message):
    with pytest.raises(ValueError, match=message):
        afsmc.compare(short(1.0), controllers)


def test_compare_holds_only_when_the_disturbance_is_the_same():
    disturbed = SOURCE / "scenarios" / "paper-disturbed.toml"
    c = afsmc.compare(disturbed, ["afsmc", "smc"], overrides={"simulation.duration_s": 2.0})
    assert set(c.results) == {"afsmc", "smc"}
    a = c.results["afsmc"]
    assert a._handle.disturbance_columns  # the current's columns
    other = afsmc.run(disturbed, overrides={"simulation.duration_s": 2.0, "simulation.seed": 99})
    # compare's check is the C++ one (io::check_same_disturbance, called by io::fly_comparison
    # after each run: tests/study/compare_test.cpp); its digests are those of the recorded rows.
    digests = {k: r._handle.disturbance_digest for k, r in c.results.items()}
    assert digests["afsmc"] == digests["smc"]
    check = afsmc._afsmc.check_same_disturbance
    with pytest.raises(RuntimeError, match="differs between 'afsmc' and 'other'"):
        check([("afsmc", *digests["afsmc"]), ("other", *other._handle.disturbance_digest)])
    check([("afsmc", *digests["afsmc"]), ("smc", *digests["smc"])])  # no error
