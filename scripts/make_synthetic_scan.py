#!/usr/bin/env python3
"""A synthetic scan of an insert surface, for kneewear measure's validation.

Usage: make_synthetic_scan.py IN.obj|IN.stl OUT.xyz [--rotate-deg A] [--translate-mm X Y Z]
       [--noise-um S] [--spacing-mm D] [--hole-mm X Y R] [--seed N]

Reads the triangles of IN.obj or IN.stl (binary or ASCII; as `kneewear
export worn` or `kneewear mesh implant` write them, in mm),
samples each at random points, about one per D^2 of surface (resampled: not
the mesh's own vertices), leaves out a patch of radius R around (X, Y) (a
region the scanner missed), adds normal noise of SD S um along z, then turns
the points A deg about z (through the origin) and moves them by (X, Y, Z) mm:
a scan that is not aligned. Writes x y z rows in mm. Plain Python.
"""
import argparse
import math
import random
import struct


def read_triangles(path):
    """Triangles as three (x, y, z) tuples each, from OBJ or STL."""
    if path.lower().endswith(".obj"):
        vertices, triangles = [], []
        for line in open(path):
            f = line.split()
            if f and f[0] == "v":
                vertices.append(tuple(map(float, f[1:4])))
            elif f and f[0] == "f":
                triangles.append(tuple(vertices[int(x.split("/")[0]) - 1] for x in f[1:4]))
        return triangles
    data = open(path, "rb").read()
    if data[:5] == b"solid" and b"facet" in data[:300]:
        v = [tuple(map(float, l.split()[1:4])) for l in data.decode().splitlines() if l.strip().startswith("vertex")]
        return [tuple(v[i:i + 3]) for i in range(0, len(v), 3)]
    n = struct.unpack_from("<I", data, 80)[0]
    return [tuple(struct.unpack_from("<3f", data, 84 + 50 * t + 12 * (k + 1)) for k in range(3)) for t in range(n)]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("surface")
    p.add_argument("out")
    p.add_argument("--rotate-deg", type=float, default=0.0)
    p.add_argument("--translate-mm", type=float, nargs=3, default=[0.0, 0.0, 0.0])
    p.add_argument("--noise-um", type=float, default=0.0)
    p.add_argument("--spacing-mm", type=float, default=0.2)
    p.add_argument("--hole-mm", type=float, nargs=3, default=None)
    p.add_argument("--seed", type=int, default=1)
    a = p.parse_args()
    rng = random.Random(a.seed)
    c, s = math.cos(math.radians(a.rotate_deg)), math.sin(math.radians(a.rotate_deg))
    tx, ty, tz = a.translate_mm
    with open(a.out, "w") as out:
        for A, B, C in read_triangles(a.surface):
            u = [B[n] - A[n] for n in range(3)]
            v = [C[n] - A[n] for n in range(3)]
            cross = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            area = 0.5 * math.sqrt(sum(x * x for x in cross))
            expected = area / a.spacing_mm ** 2
            count = int(expected) + (1 if rng.random() < expected - int(expected) else 0)
            for _ in range(count):
                r1, r2 = rng.random(), rng.random()
                if r1 + r2 > 1:
                    r1, r2 = 1 - r1, 1 - r2
                x, y, z = (A[n] + r1 * u[n] + r2 * v[n] for n in range(3))
                if a.hole_mm and math.hypot(x - a.hole_mm[0], y - a.hole_mm[1]) < a.hole_mm[2]:
                    continue
                z += rng.gauss(0, a.noise_um * 1e-3) if a.noise_um > 0 else 0.0
                out.write(f"{c * x - s * y + tx:.6f} {s * x + c * y + ty:.6f} {z + tz:.6f}\n")


if __name__ == "__main__":
    main()
