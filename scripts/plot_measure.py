#!/usr/bin/python3
"""The damage map of a scanned insert written by `kneewear measure --out DIR`.

Reads DIR/measure.json and DIR/measured.vtp; writes DIR/measured_map.png: the
measured damage depth per element seen from above (as the run's
damage_map.png), elements the scan does not cover left blank, each
condyle's maximum marked. Runs with Debian's /usr/bin/python3
(python3-matplotlib, numpy).
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import numpy as np  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from plot_knee import draw_damage_map, read_vtp  # noqa: E402


def main(out):
    measured = json.load(open(f"{out}/measure.json"))
    points, triangles, arrays = read_vtp(f"{out}/measured.vtp")
    depth = np.where(arrays["has_data"] > 0, arrays["measured_depth_mm"], np.nan)
    knee = "medial" in measured and "lateral" in measured
    fig, ax = plt.subplots(figsize=(8, 5.8))
    draw_damage_map(fig, ax, points, triangles, depth, knee, measured.get("side") == "left",
                    "measured damage depth (mm)")
    reg = measured["registration"]
    ax.set(title=f"Measured damage depth, seen from above (registered to {reg['rms_unworn_mm']:.4f} mm RMS)")
    ax.margins(0.08)
    fig.tight_layout()
    fig.savefig(f"{out}/measured_map.png", dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_measure.py DIR")
    main(sys.argv[1])
