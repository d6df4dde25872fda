"""A law written in Python, flown through the C++ loop: a boundary-layer sliding mode law on the
depth channel's sliding variable s (Eq. (80)), u = −k·sat(s/Φ), against the built-in robust
AFSMC on the same scenario (scenarios/robust-nominal.toml), with the cost of the Python call.

    .venv/bin/python examples/python/02_custom_controller.py --out out/python-02

Writes OUT/custom_controller.png. Headless with MPLBACKEND=Agg.
"""

import argparse
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import afsmc  # noqa: E402

root = Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--scenario", default=str(root / "scenarios" / "robust-nominal.toml"))
parser.add_argument("--out", default="out/python-02")
args = parser.parse_args()

scenario = afsmc.load_scenario(args.scenario)
K, PHI = np.radians(scenario["vehicle.fin_limit_deg"]), 0.05  # the whole fin at |s| ≥ Φ


def boundary_layer_smc(s, e, e_rate, desired_acceleration, ts):
    """u = −k·sat(s/Φ) [rad]: the depth channel's d = sgn(∂ṡ/∂δ_s) is positive."""
    return -K * max(-1.0, min(1.0, s / PHI))


t0 = time.perf_counter()
builtin = afsmc.run(scenario)
t1 = time.perf_counter()
mine = afsmc.run(scenario, controllers={"depth": boundary_layer_smc})
t2 = time.perf_counter()
steps = round(scenario["simulation.duration_s"] / scenario["simulation.control_period_s"])
per_step = (t2 - t1 - (t1 - t0)) / steps
for name, r in (("built-in robust AFSMC", builtin), ("Python boundary-layer SMC", mine)):
    print(f"{name}: {r.status}, acceptance {'passed' if r.passed else 'FAILED'}, depth IAE "
          f"{r.metrics['depth']['iae_m_s']:.1f} m·s, stern-plane variation "
          f"{r.metrics['depth']['actuator_variation_deg_per_s']:.2f} °/s")
print(f"cost: {1e3 * (t1 - t0):.1f} ms built-in, {1e3 * (t2 - t1):.1f} ms with the Python law "
      f"({steps} control periods: {1e6 * per_step:.2f} µs per Python call)")

fig, ax = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True, constrained_layout=True)
for r, label, color in ((builtin, "built-in robust AFSMC", "tab:blue"),
                        (mine, "Python: $u = -k\\,\\mathrm{sat}(s/\\Phi)$", "tab:orange")):
    tr = r.trajectory
    ax[0].plot(tr["t"], tr["z"], color=color, label=label)
    ax[1].plot(tr["t"], np.degrees(tr["delta_s"]), color=color, lw=0.9, label=label)
ax[0].plot(builtin.trajectory["t"], builtin.trajectory["z_ref"], "--", color="tab:red",
           label="reference $z_d$")
ax[0].invert_yaxis()
ax[0].set_ylabel("depth z [m] (positive down)")
limit = scenario["vehicle.fin_limit_deg"]
for sign in (1, -1):
    ax[1].axhline(sign * limit, color="0.3", lw=0.8, ls=":",
                  label=f"±{limit:g}° limit" if sign > 0 else None)
ax[1].set_ylim(-1.3 * limit, 1.9 * limit)
ax[1].set_ylabel(r"stern planes $\delta_s$ [°]")
ax[1].set_xlabel("time t [s]")
for a in ax:
    a.grid(alpha=0.3)
    a.legend(loc="upper right", fontsize=9, ncols=2 if a is ax[1] else 1)
    a.set_xlim(0, builtin.trajectory["t"][-1])
fig.suptitle(f"{scenario.name}: a depth law written in Python, through the C++ loop")
out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "custom_controller.png", dpi=110)
print(f"wrote {out / 'custom_controller.png'}")
