"""Fly the paper's case (scenarios/paper-nominal.toml: the REMUS 100 to 10 m depth and 30°
heading by the AFSMC) from Python and plot depth, heading and the fins with matplotlib.

    .venv/bin/python examples/python/01_paper.py --out out/python-01
    (the project's environment, made by scripts/setup.sh; or PYTHONPATH=build/python /usr/bin/python3)

Writes OUT/paper.png and prints the run's metrics. Headless with MPLBACKEND=Agg.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # a file, no window; plt.show() is not needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import afsmc  # noqa: E402

root = Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--scenario", default=str(root / "scenarios" / "paper-nominal.toml"))
parser.add_argument("--out", default="out/python-01")
args = parser.parse_args()

scenario = afsmc.load_scenario(args.scenario)
r = afsmc.run(scenario)
tr = r.trajectory
t = tr["t"]
limit = scenario["vehicle.fin_limit_deg"]
print(f"{scenario.name}: {r.status}, acceptance {'passed' if r.passed else 'FAILED'}; "
      f"depth IAE {r.metrics['depth']['iae_m_s']:.1f} m·s, "
      f"heading IAE {r.metrics['heading']['iae_deg_s']:.1f} °·s")

fig, ax = plt.subplots(5, 1, figsize=(9, 12), constrained_layout=True,
                       gridspec_kw={"height_ratios": [3, 3, 2, 2, 2.4]})
ax[0].plot(t, tr["z_ref"], "--", color="tab:red", label="reference $z_d$")
ax[0].plot(t, tr["z"], color="tab:blue", label="depth $z$")
ax[0].invert_yaxis()
ax[0].set_ylabel("depth [m]\n(positive down)")
ax[1].plot(t, np.degrees(tr["psi_ref"]), "--", color="tab:red", label=r"reference $\psi_d$")
ax[1].plot(t, np.degrees(tr["psi"]), color="tab:blue", label=r"heading $\psi$")
ax[1].set_ylabel("heading [°]")
fins = [("delta_s", r"stern planes $\delta_s$", "tab:green"),
        ("delta_r", r"rudder $\delta_r$", "tab:purple")]
for a, (column, label, color) in zip(ax[2:4], fins):
    a.plot(t, np.degrees(tr[column]), color=color, lw=0.6, label=label)
    a.set_ylabel(f"{label.split(' $')[0]} [°]")
# The law as printed chatters at the fins' limits: the last 5 s, sample by sample.
window = t >= t[-1] - 5.0
for column, label, color in fins:
    ax[4].step(t[window], np.degrees(tr[column][window]), where="post", color=color, lw=1.0,
               label=label)
ax[4].set_title(f"zoom: the last 5 s (t ≥ {t[-1] - 5:g} s), as logged", fontsize=10)
for a in ax[2:]:
    for sign in (1, -1):
        a.axhline(sign * limit, color="0.3", lw=0.8, ls=":",
                  label=f"±{limit:g}° limit" if sign > 0 else None)
    a.set_ylim(-1.3 * limit, 1.9 * limit)  # headroom for the legend above the limit
for a in ax[:4]:
    a.set_xlim(t[0], t[-1])
for a in ax:
    a.grid(alpha=0.3)
    a.legend(loc="lower right" if a is ax[1] else "upper right", fontsize=9, framealpha=0.95,
             ncols=1 if a in ax[:2] else 3)
ax[3].set_xlabel("time t [s]")
ax[4].set_xlabel("time t [s]")
fig.suptitle(f"{scenario.name}: the REMUS 100 by the AFSMC, from Python")
out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "paper.png", dpi=110)
print(f"wrote {out / 'paper.png'}")
