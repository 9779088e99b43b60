#!/usr/bin/python3
"""The picture of `kneewear check --out DIR`.

Reads DIR/check_insert.csv (insert element centroids in ground at the static
pose, thickness, pressure, region), DIR/check_femoral.csv (femoral centroids
in ground) and DIR/check.json; writes DIR/check.png: the placement seen from
the side (sagittal, x anterior right, z up) and from the front (y to the
patient's left right, z up), the insert's thickness map and its static
contact pressure from above, with each region's force and contact area.
Runs with Debian's /usr/bin/python3 (python3-matplotlib, numpy).
"""
import csv
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([r[k] if k == "region" else float(r[k]) for r in rows]) for k in rows[0]}


def main(out):
    insert = read(f"{out}/check_insert.csv")
    femoral = read(f"{out}/check_femoral.csv")
    with open(f"{out}/check.json") as f:
        check = json.load(f)
    fig, ax = plt.subplots(2, 2, figsize=(11, 9))
    step = max(1, len(femoral["x_mm"]) // 6000)
    for a, (u, v, name) in zip(ax[0], [("x_mm", "z_mm", "side (sagittal)"), ("y_mm", "z_mm", "front (frontal)")]):
        a.scatter(femoral[u][::step], femoral[v][::step], s=0.3, c="tab:gray", label="femoral")
        a.scatter(insert[u], insert[v], s=0.3, c="tab:blue", label="insert")
        a.set(xlabel=u.replace("_mm", " (mm)"), ylabel="z (mm)", title=f"placement, {name}", aspect="equal")
        a.legend(loc="upper right", markerscale=10)
    sc = ax[1, 0].scatter(insert["y_mm"], insert["x_mm"], c=insert["thickness_mm"], s=1, cmap="viridis")
    fig.colorbar(sc, ax=ax[1, 0], label="thickness (mm)")
    t = check["thickness_mm"]
    ax[1, 0].set(xlabel="y, to the left (mm)", ylabel="x, anterior (mm)", aspect="equal")
    ax[1, 0].set_title(f"thickness: min {t['min']:.2f}, median {t['median']:.2f}, max {t['max']:.2f} mm", fontsize=9)
    sc = ax[1, 1].scatter(insert["y_mm"], insert["x_mm"], c=insert["pressure_MPa"], s=1, cmap="magma_r")
    fig.colorbar(sc, ax=ax[1, 1], label="static pressure (MPa)")
    pose = check["static_pose"]
    lines = [f"{k}: {v['force_N']:.0f} N, {v['contact_area_mm2']:.0f} mm^2" for k, v in pose.items()
             if isinstance(v, dict)]
    title = "static pose: " + ("; ".join(lines) if "error" not in pose else "not found")
    ax[1, 1].set(xlabel="y, to the left (mm)", ylabel="x, anterior (mm)", aspect="equal")
    ax[1, 1].set_title(title, fontsize=9)
    if check["warnings"]:
        fig.text(0.01, 0.005, "\n".join("warning: " + w[:150] for w in check["warnings"][:4]), fontsize=7,
                 va="bottom", color="tab:red")
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(f"{out}/check.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
