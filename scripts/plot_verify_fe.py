#!/usr/bin/python3
"""The figures of `kneewear verify fe --out DIR`.

Reads DIR/verify_fe.json, DIR/pressure.vtp and DIR/section.csv; writes
DIR/pressure_maps.png (the elastic foundation's pressure, the FE layer's at
the load-matched pose and their difference, seen from above with anterior
up, as the run's damage maps) and DIR/section.png (the FE layer's von Mises
stress in the plane y = const through its peak). Runs with Debian's
/usr/bin/python3 (python3-matplotlib, numpy).
"""
import csv
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.tri as mtri  # noqa: E402

from plot_knee import read_vtp  # noqa: E402


def draw_maps(out, verify):
    points, triangles, arrays = read_vtp(f"{out}/pressure.vtp")
    ef, fe, diff = arrays["ef_pressure_MPa"], arrays["fe_pressure_MPa"], arrays["fe_minus_ef_pressure_MPa"]
    loaded = (ef > 0) | (fe > 0)
    centroids = points[triangles].mean(axis=1)
    keep = np.flatnonzero(loaded)
    # Crop to the loaded elements with a margin, so the maps are readable.
    lo, hi = centroids[keep].min(axis=0) - 3, centroids[keep].max(axis=0) + 3
    near = np.all((centroids >= lo) & (centroids <= hi), axis=1)
    tri = mtri.Triangulation(-points[:, 1], points[:, 0], triangles[near])
    top = max(ef.max(), fe.max())
    span = np.abs(diff).max()
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.0))
    tray = verify["fe"]["tray"]
    for ax, values, title, cmap, limits in (
            (axes[0], ef, "elastic foundation", "viridis", (0, top)),
            (axes[1], fe, f"FE layer ({tray} tray), load-matched", "viridis", (0, top)),
            (axes[2], diff, "FE minus EF", "RdBu_r", (-span, span))):
        shade = ax.tripcolor(tri, facecolors=values[near], cmap=cmap, vmin=limits[0], vmax=limits[1], shading="flat")
        fig.colorbar(shade, ax=ax, label="pressure (MPa)")
        ax.set(title=title, xlabel="medial-lateral -y (mm)", ylabel="anterior-posterior x (mm)", aspect="equal")
    total_ef, total_fe = verify["ef"]["total"], verify["fe"]["total"]
    fig.suptitle(f"{verify['frame']}, {verify['insert'].split(':')[0]} insert: EF {total_ef['contact_area_mm2']:.1f} mm^2, "
                 f"peak {total_ef['peak_pressure_MPa']:.1f} MPa; FE {total_fe['contact_area_mm2']:.1f} mm^2, "
                 f"peak {total_fe['peak_pressure_MPa']:.1f} MPa ({total_fe['force_N']:.0f} N)")
    fig.tight_layout()
    fig.savefig(f"{out}/pressure_maps.png", dpi=110)


def draw_section(out, verify):
    with open(f"{out}/section.csv") as f:
        rows = [[float(v) for v in r] for r in list(csv.reader(f))[1:]]
    x, z, _, vm, _ = np.array(rows).T
    sub = verify["fe"]["subsurface"]
    at = sub["von_mises_at_mm"]
    near = np.abs(x - at[0]) < 15
    tri = mtri.Triangulation(x[near], z[near])
    # Delaunay fills the hull: drop the long triangles that bridge a dished
    # surface's concavity, so the section stops at the articular surface.
    corners = np.stack([tri.x[tri.triangles], tri.y[tri.triangles]], axis=-1)
    edges = np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=-1).max(axis=1)
    tri.set_mask(edges > 3 * np.median(edges))
    fig, ax = plt.subplots(figsize=(9, 4))
    shade = ax.tricontourf(tri, vm[near], levels=20, cmap="magma")
    fig.colorbar(shade, ax=ax, label="von Mises stress (MPa)")
    ax.plot(at[0], at[2], "c+", markersize=14, mew=2)
    ax.set(title=f"FE layer, section y = {at[1]:.1f} mm: von Mises max {sub['von_mises_max_MPa']:.1f} MPa "
                 f"at {sub['depth_mm']:.2f} mm deep", xlabel="anterior-posterior x (mm)", ylabel="z (mm)", aspect="equal")
    fig.tight_layout()
    fig.savefig(f"{out}/section.png", dpi=110)


def main(out):
    verify = json.load(open(f"{out}/verify_fe.json"))
    draw_maps(out, verify)
    draw_section(out, verify)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_verify_fe.py DIR")
    main(sys.argv[1])
