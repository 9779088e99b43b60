#!/usr/bin/python3
"""Plots of the cylinder-on-plate validation written by `kneewear validate cylinder --out DIR`.

Reads DIR/cylinder_history.csv and DIR/cylinder_profiles.csv, writes
DIR/cylinder_depth_area.png (wear depth and area against cycles with the
closed form) and DIR/cylinder_profiles.png (worn plate cross-sections after
the run for several criteria). Runs with Debian's /usr/bin/python3
(python3-matplotlib).
"""
import csv
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(out):
    history = defaultdict(list)
    for row in read(f"{out}/cylinder_history.csv"):
        history[(row["method"], row["criterion"])].append(
            (float(row["cycles"]) / 1e6, float(row["wear_depth_mm"]), float(row["wear_area_mm2"])))

    fig, (ax_depth, ax_area) = plt.subplots(1, 2, figsize=(12, 4.5))
    for (method, criterion), rows in sorted(history.items()):
        mc, depth, area = zip(*rows)
        if method == "analytical":
            style = dict(color="black", linewidth=2.5, label="closed form (A1-A6)", zorder=5)
        else:
            style = dict(linestyle="-" if method == "fixed" else "--", marker=".", linewidth=1,
                         label=f"{method} {criterion}")
        ax_depth.plot(mc, depth, **style)
        ax_area.plot(mc, area, **style)
    ax_depth.set(xlabel="cycles (Mc)", ylabel="wear depth (mm)", title="Maximum wear depth")
    ax_area.set(xlabel="cycles (Mc)", ylabel="wear area (mm$^2$)", title="Wear area")
    ax_area.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(f"{out}/cylinder_depth_area.png", dpi=120)

    profiles = defaultdict(list)
    analytical = {}
    for row in read(f"{out}/cylinder_profiles.csv"):
        if row["method"] == "analytical":
            analytical = dict(kv.split("=") for kv in (row["x_mm"], row["wear_depth_mm"]))
            continue
        profiles[(row["method"], row["criterion"])].append((float(row["x_mm"]), float(row["wear_depth_mm"])))
    fig, ax = plt.subplots(figsize=(8, 4.5))
    shown = [("fixed", "5 Mc"), ("fixed", "1 Mc"), ("fixed", "0.25 Mc"), ("variable", "5 %"),
             ("variable", "0.5 %"), ("variable", "0.1 %")]
    for key in shown:
        if key in profiles:
            x, depth = zip(*sorted(profiles[key]))
            ax.plot(x, [-d for d in depth], label=f"{key[0]} {key[1]}", linewidth=1)
    if analytical:
        import math
        rw, a = float(analytical["worn_radius_mm"]), float(analytical["half_width_mm"])
        xs = [a * (i / 100 - 1) for i in range(201)]
        sag = lambda x: math.sqrt(rw * rw - x * x) - math.sqrt(rw * rw - a * a)
        ax.plot(xs, [-sag(x) for x in xs], color="black", linewidth=3, alpha=0.35, label="closed form", zorder=0)
    ax.set(xlabel="x along sliding (mm)", ylabel="worn surface (mm)",
           title="Worn plate cross-section after the run", xlim=(-6, 6))
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/cylinder_profiles.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_cylinder.py DIR")
    main(sys.argv[1])
