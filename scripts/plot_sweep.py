#!/usr/bin/python3
"""Figures of a sweep written by `kneewear sweep ... --out DIR`.

Reads DIR/sweep.json, DIR/results.csv and each complete variant's
DIR/variants/NAME/evolution.csv; writes
  DIR/measures.png          total wear volume, damage volume, damage depth and
                            damage area against each variable;
  DIR/tornado.png           each variable's effect on the total wear and damage
                            volume: numeric variables by their least-squares
                            slope over +-1 SD of the sampled values, others by
                            the range of their groups' means;
  DIR/distribution.png      random designs: the histogram of the total wear
                            volume, with its mean and coefficient of variation;
  DIR/evolution_curves.png  up to 12 variants: total damage depth and area
                            against cycles, one line per variant.
Runs with Debian's /usr/bin/python3 (python3-matplotlib, numpy).
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

MEASURES = [("total.wear_volume_mm3", "wear volume (mm^3)"), ("total.damage_volume_mm3", "damage volume (mm^3)"),
            ("total.damage_depth_mm", "damage depth (mm)"), ("total.damage_area_mm2", "damage area (mm^2)")]


def as_number(text):
    try:
        return float(text)
    except ValueError:
        return None


def label(variant, variables):
    return ", ".join(variant["values"]) if len(variables) > 1 else variant["values"][0]


def main(out):
    sweep = json.load(open(os.path.join(out, "sweep.json")))
    with open(os.path.join(out, "results.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] == "complete"]
    if not rows:
        print("plot_sweep.py: no complete variant yet; no figures")
        return 0
    variables = [v["name"] for v in sweep["variables"]]
    numeric = {v: all(as_number(r[v]) is not None for r in rows) for v in variables}

    fig, axes = plt.subplots(len(MEASURES), len(variables), figsize=(4.2 * len(variables), 2.6 * len(MEASURES)),
                             squeeze=False)
    for j, v in enumerate(variables):
        for i, (m, name) in enumerate(MEASURES):
            ax = axes[i][j]
            y = np.array([float(r[m]) for r in rows])
            if numeric[v]:
                ax.plot([float(r[v]) for r in rows], y, "o", ms=4)
            else:
                groups = sorted({r[v] for r in rows}, key=[r[v] for r in rows].index)
                for k, g in enumerate(groups):
                    ax.plot([k] * sum(r[v] == g for r in rows), [float(r[m]) for r in rows if r[v] == g], "o", ms=4)
                ax.set_xticks(range(len(groups)), groups, fontsize=7)
            ax.set_ylabel(name if j == 0 else "")
            if i == len(MEASURES) - 1:
                ax.set_xlabel(v, fontsize=8)
            ax.grid(alpha=0.3)
    fig.suptitle(f"{len(rows)} complete variants of {os.path.basename(sweep['sweep'])}")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "measures.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(10, 1.2 + 0.5 * len(variables)))
    for ax, (m, name) in zip(axes, MEASURES[:2]):
        y = np.array([float(r[m]) for r in rows])
        effects = []
        for v in variables:
            if numeric[v]:
                x = np.array([float(r[v]) for r in rows])
                sd = x.std()
                slope = np.polyfit(x, y, 1)[0] if sd > 0 else 0.0
                effects.append((v + " (+-1 SD)", -slope * sd, slope * sd))
            else:
                means = [np.mean([float(r[m]) for r in rows if r[v] == g]) for g in {r[v] for r in rows}]
                effects.append((v + " (groups)", min(means) - y.mean(), max(means) - y.mean()))
        effects.sort(key=lambda e: abs(e[2] - e[1]))
        for k, (v, lo, hi) in enumerate(effects):
            ax.barh(k, hi - lo, left=y.mean() + lo, color="tab:blue")
        ax.axvline(y.mean(), color="k", lw=0.8)
        ax.set_yticks(range(len(effects)), [e[0] for e in effects], fontsize=8)
        ax.set_xlabel(name)
    fig.suptitle("sensitivities (about the mean over the complete variants)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "tornado.png"), dpi=110)
    plt.close(fig)

    if sweep["design"] in ("monte-carlo", "latin-hypercube"):
        fig, axes = plt.subplots(1, 2, figsize=(10, 3.6))
        for ax, (m, name) in zip(axes, MEASURES[:2]):
            y = np.array([float(r[m]) for r in rows])
            ax.hist(y, bins=max(5, len(y) // 4), color="tab:blue", alpha=0.8)
            ax.set_xlabel(name)
            ax.set_title(f"mean {y.mean():.4g}, CV {100 * y.std(ddof=1) / y.mean():.1f} % (n = {len(y)})", fontsize=9)
        for v in variables:
            x = np.array([float(r[v]) for r in rows])
            fig.text(0.01, 0.01, f"{v}: CV {100 * x.std(ddof=1) / x.mean():.1f} %", fontsize=8)
        fig.tight_layout(rect=(0, 0.05, 1, 1))
        fig.savefig(os.path.join(out, "distribution.png"), dpi=110)
        plt.close(fig)

    complete = {r["variant"] for r in rows}
    shown = [v for v in sweep["variants"] if v["name"] in complete]
    if len(shown) <= 12:
        fig, axes = plt.subplots(1, 2, figsize=(11, 4))
        for v in shown:
            with open(os.path.join(out, "variants", v["name"], "evolution.csv"), newline="") as f:
                evo = list(csv.DictReader(f))
            cycles = [0.0] + [float(e["end_cycles"]) / 1e6 for e in evo]
            for ax, column in zip(axes, ["total_damage_depth_mm", "total_damage_area_mm2"]):
                ax.plot(cycles, [0.0] + [float(e[column]) for e in evo], ".-", ms=3, label=label(v, variables))
        axes[0].set_ylabel("damage depth, wear + creep (mm)")
        axes[1].set_ylabel("damage area (mm^2)")
        for ax in axes:
            ax.set_xlabel("cycles (millions)")
            ax.grid(alpha=0.3)
        axes[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "evolution_curves.png"), dpi=110)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
