#!/usr/bin/python3
"""Figures of `kneewear compare RUN MEASURED --out DIR`.

Reads DIR/compare.json and DIR/compare.vtp (and, with weighings, the run's
evolution.csv); writes DIR/compare_maps.png: predicted and measured damage
depth seen from above on one colour scale, each condyle's two maxima marked
(+ the map's own, x the other's) with the distance between them, and the
deviation (measured minus predicted) with its RMS per condyle; and, when the
comparison has weighings, DIR/wear_volume_vs_weighed.png: the predicted wear
volume over cycles with the +-1 SD band of the wear factor and the weighed
volumes with their SD. Runs with Debian's /usr/bin/python3.
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402

from plot_knee import draw_damage_map, read_vtp  # noqa: E402


def main(out):
    c = json.load(open(f"{out}/compare.json"))
    points, triangles, arrays = read_vtp(f"{out}/compare.vtp")
    has = arrays["has_data"] > 0
    predicted = np.where(has, arrays["predicted_depth_mm"], np.nan)
    measured = np.where(has, arrays["measured_depth_mm"], np.nan)
    knee = "medial" in c and "lateral" in c
    top = max(np.nanmax(predicted), np.nanmax(measured))
    fig, axes = plt.subplots(1, 3, figsize=(19, 5.8))
    regions = ["medial", "lateral"] if knee else ["total"]
    for ax, depth, name, own, other in ((axes[0], predicted, "Predicted", "predicted", "measured"),
                                        (axes[1], measured, "Measured", "measured", "predicted")):
        draw_damage_map(fig, ax, points, triangles, depth, knee, c.get("side") == "left", "damage depth (mm)", 0, top)
        for r in regions:
            x, y, _ = c[r][f"{other}_maximum_mm"]
            ax.plot(-y, x, "wx", markersize=10, mew=2)
            ax.annotate(f"{c[r]['maxima_distance_mm']:.1f} mm apart", (-y, x), color="white", fontsize=8,
                        xytext=(0, -22), textcoords="offset points", ha="center")
        ax.set(title=f"{name} damage depth (x: the {other} maximum)")
    deviation = np.where(has, arrays["deviation_mm"], np.nan)
    tri = mtri.Triangulation(-points[:, 1], points[:, 0], triangles)
    span = max(np.nanmax(np.abs(deviation)), 1e-3)
    shade = axes[2].tripcolor(tri, facecolors=np.ma.masked_invalid(deviation), cmap="RdBu_r", shading="flat",
                              vmin=-span, vmax=span)
    fig.colorbar(shade, ax=axes[2], label="measured minus predicted depth (mm)")
    rms = ", ".join(f"{r} {c[r]['deviation_rms_mm']:.4f} mm" for r in regions)
    axes[2].set(title=f"Deviation (RMS {rms})", aspect="equal", xlabel="medial-lateral -y (mm)",
                ylabel="anterior-posterior x (mm)")
    for ax in axes:
        ax.margins(0.05)
    fig.tight_layout()
    fig.savefig(f"{out}/compare_maps.png", dpi=110)
    plot_weighings(out, c)


def plot_weighings(out, c):
    weighings = c.get("gravimetric")
    if not weighings:
        return
    with open(f"{c['run']}/evolution.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    mc = np.array([0.0] + [float(r["end_cycles"]) / 1e6 for r in rows])
    volume = np.array([0.0] + [float(r["total_wear_volume_mm3"]) for r in rows])
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.plot(mc, volume, "-", color="C0", label="predicted")
    band = [w["predicted_band_mm3"] for w in weighings if "predicted_band_mm3" in w]
    if band and weighings[-1]["predicted_wear_volume_mm3"] > 0:
        lo, hi = (w / weighings[-1]["predicted_wear_volume_mm3"] for w in weighings[-1]["predicted_band_mm3"])
        ax.fill_between(mc, volume * lo, volume * hi, color="C0", alpha=0.2, label="predicted, +-1 SD of k")
    ax.errorbar([w["cycles_Mc"] for w in weighings], [w["weighed_volume_mm3"] for w in weighings],
                yerr=[w["weighed_sd_mm3"] for w in weighings], fmt="ks", capsize=4,
                label=f"weighed (mean +- SD of {max(w['inserts'] for w in weighings)} inserts)")
    ax.set(xlabel="cycles (Mc)", ylabel="wear volume (mm$^3$)", title="Predicted against weighed wear")
    ax.legend()
    fig.tight_layout()
    fig.savefig(f"{out}/wear_volume_vs_weighed.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_compare.py DIR")
    main(sys.argv[1])
