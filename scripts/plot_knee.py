#!/usr/bin/python3
"""Figures of a knee prediction written by `kneewear run --out DIR`.

Reads DIR/evolution.csv, DIR/summary.json and the last DIR/simulation_*_insert.vtp;
writes DIR/wear_volume.png (wear volume against cycles with the +-1 SD band of
the wear factor), DIR/depth_area.png (damage depth and area per condyle) and
DIR/damage_map.png (the insert's damage depth seen from above, i.e. from +z of
the insert frame (x anterior), condyles labelled medial and lateral from the
study's side (a left knee is medial at -y), each condyle's maximum marked) and
DIR/cross_shear_map.png (the last simulated cycle's cross-shear per element,
damage/cross_shear.h, with each condyle's work-weighted mean) and, when the
study gave measured kinematics (waveforms.femur_in_insert),
DIR/kinematics_vs_measured.png (each kinematic channel over the cycle:
measured, and predicted at the first and the last simulation, with the RMS
differences summary.json holds). Runs with Debian's
/usr/bin/python3 (python3-matplotlib, numpy).
"""
import csv
import glob
import json
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402
import numpy as np  # noqa: E402


def read_evolution(out):
    with open(f"{out}/evolution.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    col = lambda name: np.array([0.0] + [float(r[name]) for r in rows])
    # The rig's regions (medial and lateral on the knee rigs), then "total".
    regions = [c[: -len("_wear_volume_mm3")] for c in rows[0] if c.endswith("_wear_volume_mm3")] if rows else []
    return col, np.array([0.0] + [float(r["end_cycles"]) / 1e6 for r in rows]), [r for r in regions if r != "total"]


def read_vtp(path):
    root = ET.parse(path).getroot()
    arrays = {a.get("Name"): np.array(a.text.split(), dtype=float) for a in root.iter("DataArray")}
    points = arrays["position_mm"].reshape(-1, 3)
    triangles = arrays["connectivity"].astype(int).reshape(-1, 3)
    return points, triangles, arrays


def draw_damage_map(fig, ax, points, triangles, depth, knee, medial_negative, label, vmin=None, vmax=None):
    """The insert seen from above (+z towards the viewer) with anterior (+x)
    up: -y across, so the picture is not mirrored. Each condyle's maximum is
    marked. NaN depths (no data) are left blank. Returns the triangulation,
    the element centroids and the (is-negative-y, mask) halves."""
    tri = mtri.Triangulation(-points[:, 1], points[:, 0], triangles)
    shade = ax.tripcolor(tri, facecolors=np.ma.masked_invalid(depth), cmap="viridis", shading="flat", vmin=vmin,
                         vmax=vmax)
    fig.colorbar(shade, ax=ax, label=label)
    centroids = points[triangles].mean(axis=1)
    x_mid = 0.5 * (centroids[:, 0].min() + centroids[:, 0].max())
    halves = ((True, centroids[:, 1] < 0), (False, centroids[:, 1] >= 0)) if knee else ((True, centroids[:, 1] == centroids[:, 1]),)
    for negative, side in halves:
        name = ("medial" if negative == medial_negative else "lateral") if knee else "whole surface"
        i = np.flatnonzero(side)[np.nanargmax(depth[side])]
        u, v = -centroids[i, 1], centroids[i, 0]
        ax.plot(u, v, "r+", markersize=14, mew=2)
        # Label towards the insert's centre so it is never clipped at the rim.
        ax.annotate(f"{name} max {depth[i]:.3f} mm", (u, v), color="white", fontsize=9,
                    xytext=(-8 if u > 0 else 8, -14 if v > x_mid else 10), textcoords="offset points",
                    ha="right" if u > 0 else "left")
        ax.text(np.mean(-centroids[side, 1]), centroids[:, 0].min(), name, ha="center", va="top", fontsize=11)
    if knee:
        ax.annotate("anterior", xy=(0, centroids[:, 0].max()), xytext=(0, centroids[:, 0].max() * 0.75),
                    ha="center", arrowprops={"arrowstyle": "->"})
    ax.set(xlabel="medial-lateral -y (mm)" if knee else "-y (mm)",
           ylabel="anterior-posterior x (mm)" if knee else "x (mm)", aspect="equal")
    return tri, centroids, halves


def main(out):
    col, mc, regions = read_evolution(out)
    summary = json.load(open(f"{out}/summary.json"))
    # A constant-k law has its factor and SD; other wear laws have no band.
    k, sd = summary.get("wear_factor_mm3_per_Nm"), summary.get("wear_factor_sd_mm3_per_Nm", 0)
    law = summary.get("wear_law", "archard")
    implant = summary["fingerprint"]["study"].get("implant", {})
    knee = set(regions) == {"medial", "lateral"} and "side" in implant

    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    volume = col("total_wear_volume_mm3")
    ax.plot(mc, volume, "o-", color="C0",
            label=f"predicted, k = {k:.3g} mm$^3$/(N m)" if k else f"predicted, wear law {law}")
    # Archard wear volume is proportional to k, so +-1 SD of k scales it.
    if k and sd:
        ax.fill_between(mc, volume * (k - sd) / k, volume * (k + sd) / k, color="C0", alpha=0.2,
                        label=f"k +- 1 SD ({sd:.2g} mm$^3$/(N m))")
    ax.plot(mc, col("total_damage_volume_mm3"), "s--", color="C3", label="damage (wear + creep)")
    ax.set(xlabel="cycles (Mc)", ylabel="volume (mm$^3$)", title="Insert wear volume")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/wear_volume.png", dpi=120)

    fig, (ax_d, ax_a) = plt.subplots(1, 2, figsize=(11, 4.2))
    for region, color in zip(regions, [f"C{i}" for i in range(10)]):
        damage, wear = col(f"{region}_damage_depth_mm"), col(f"{region}_wear_depth_mm")
        ax_d.plot(mc, damage, "o-", color=color, label=f"{region} damage")
        ax_d.plot(mc, wear, ":", color=color, label=f"{region} wear")
        # Wear depth scales with k; creep does not: the band moves the wear
        # share of the deepest element's damage by +-1 SD (approximate where
        # the deepest element changes with k).
        if k and sd:
            ax_d.fill_between(mc, damage - wear * sd / k, damage + wear * sd / k, color=color, alpha=0.15,
                              label=f"{region} k +- 1 SD")
        ax_a.plot(mc, col(f"{region}_damage_area_mm2"), "o-", color=color, label=region)
    per = "per condyle" if knee else "per region"
    ax_d.set(xlabel="cycles (Mc)", ylabel="depth (mm)", title=f"Maximum depth {per}")
    ax_a.set(xlabel="cycles (Mc)", ylabel="area (mm$^2$)", title=f"Damage area {per}")
    ax_d.legend()
    ax_a.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/depth_area.png", dpi=120)

    last = sorted(glob.glob(f"{out}/simulation_*_insert.vtp"))[-1]
    points, triangles, arrays = read_vtp(last)
    damage = arrays["damage_depth_mm"]
    fig, ax = plt.subplots(figsize=(8, 5.8))
    medial_negative = knee and implant["side"] == "left"
    tri, centroids, halves = draw_damage_map(fig, ax, points, triangles, damage, knee, medial_negative,
                                             "damage depth (mm)")
    ax.set(title=f"Damage depth after {summary['cycles'] / 1e6:.2f} Mc, seen from above")
    ax.margins(0.08)
    fig.tight_layout()
    fig.savefig(f"{out}/damage_map.png", dpi=120)

    if "cross_shear" in arrays:
        cs = arrays["cross_shear"]
        fig, ax = plt.subplots(figsize=(8, 5.8))
        shade = ax.tripcolor(tri, facecolors=cs, cmap="magma", shading="flat", vmin=0, vmax=max(cs.max(), 1e-3))
        fig.colorbar(shade, ax=ax, label="cross-shear CS (0: one direction, 0.5: all directions)")
        # Each condyle's mean CS weighted by the damage it carries (where it wears).
        for negative, side in halves:
            name = ("medial" if negative == medial_negative else "lateral") if knee else "whole surface"
            weight = damage[side]
            mean = np.sum(cs[side] * weight) / weight.sum() if weight.sum() > 0 else 0.0
            ax.text(np.mean(-centroids[side, 1]), centroids[:, 0].min(), f"{name}: mean {mean:.4f}", ha="center",
                    va="top", fontsize=10)
        ax.set(xlabel="medial-lateral -y (mm)" if knee else "-y (mm)",
               ylabel="anterior-posterior x (mm)" if knee else "x (mm)", aspect="equal",
               title="Cross-shear of the last simulated cycle, seen from above")
        ax.margins(0.08)
        fig.tight_layout()
        fig.savefig(f"{out}/cross_shear_map.png", dpi=120)
    plot_kinematics(out, summary)


def read_frames(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {name: np.array([float(r[name]) for r in rows]) for name in rows[0]}


def plot_kinematics(out, summary):
    compared = summary.get("measured_kinematics")
    if not compared:
        return
    runs = [(key, compared[key]) for key in ("first_simulation", "last_simulation") if key in compared]
    frames = {key: read_frames(f"{out}/simulation_{c['simulation']:03d}.csv") for key, c in runs}
    compared_names = runs[-1][1]["predicted_minus_measured"]
    names = [n for n in frames[runs[0][0]] if n in compared_names]  # the frame file's order
    fig, axes = plt.subplots(2, 3, figsize=(11, 6), sharex=True)
    for ax, name in zip(axes.flat, names):
        first = frames[runs[0][0]]
        ax.plot(first["time"], first[f"measured_{name}"], "k--", label="measured")
        for (key, c), colour in zip(runs, ("C0", "C1")):
            f = frames[key]
            rms = c["predicted_minus_measured"][name]["rms"]
            ax.plot(f["time"], f[name], color=colour,
                    label=f"simulation {c['simulation']} ({c['start_cycles'] / 1e6:.2f} Mc), RMS {rms:.3g}")
        ax.set(title=name, xlabel="time (s)")
        ax.legend(fontsize=7)
    fig.suptitle("Predicted against measured kinematics (femur in insert)")
    fig.tight_layout()
    fig.savefig(f"{out}/kinematics_vs_measured.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_knee.py DIR")
    main(sys.argv[1])
