"""A campaign from Python: the robust AFSMC (scenarios/robust-disturbed.toml) with the fin
effectiveness drawn between 0.3× and 2× per run, and the pass rate binned by the drawn factor.

    .venv/bin/python examples/python/03_robustness.py --runs 400 --out out/python-03

Writes OUT/robustness.png and prints the table. Headless with MPLBACKEND=Agg.
"""

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import afsmc  # noqa: E402

root = Path(__file__).resolve().parents[2]
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--scenario", default=str(root / "scenarios" / "robust-disturbed.toml"))
parser.add_argument("--runs", type=int, default=200)
parser.add_argument("--out", default="out/python-03")
args = parser.parse_args()

key = "vehicle.fin_coefficient_factor"
c = afsmc.campaign(args.scenario, runs=args.runs, vary={key: "uniform(0.3, 2.0)"})
factor, passed = c.columns[key], c.passed
edges = np.linspace(0.3, 2.0, 11)
bins = np.clip(np.digitize(factor, edges) - 1, 0, len(edges) - 2)
runs = np.bincount(bins, minlength=len(edges) - 1)
passes = np.bincount(bins, weights=passed, minlength=len(edges) - 1)
rate = np.divide(passes, runs, out=np.full(len(runs), np.nan), where=runs > 0)
print(f"{c}: {c.summary['outcomes']}")
print("fin factor bin | runs | pass rate")
for lo, hi, n, r in zip(edges[:-1], edges[1:], runs, rate):
    print(f"[{lo:.2f}, {hi:.2f}) | {n} | {100 * r:.0f} %")

fig, ax = plt.subplots(2, 1, figsize=(8, 7), sharex=True, constrained_layout=True)
centers, width = 0.5 * (edges[:-1] + edges[1:]), np.diff(edges)
ax[0].bar(centers, 100 * rate, width=0.9 * width, color="tab:green", edgecolor="tab:green")
for x, n in zip(centers, runs):
    ax[0].text(x, 102, f"n={n}", ha="center", va="bottom", fontsize=8, color="0.3")
ax[0].set_ylim(0, 115)
ax[0].set_ylabel("pass rate [%]")
ax[0].set_title(f"{Path(args.scenario).stem}: {c.completed} runs, the fin factor drawn "
                "uniformly in [0.3, 2]", fontsize=11)
iae = c.columns["depth_iae_m_s"]
ok = c.columns["status"] == np.array("finished")
ax[1].scatter(factor[passed], iae[passed], s=8, color="tab:green", label="passed")
ax[1].scatter(factor[~passed & ok], iae[~passed & ok], s=8, color="tab:red",
              label="finished, acceptance failed")
ax[1].set_ylabel(r"depth IAE $\int |z_d - z|\,dt$ [m·s]")
ax[1].set_xlabel("fin effectiveness factor (vehicle.fin_coefficient_factor)")
ax[1].legend(loc="upper right")
for a in ax:
    a.grid(alpha=0.3)
out = Path(args.out)
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "robustness.png", dpi=110)
print(f"wrote {out / 'robustness.png'}")
