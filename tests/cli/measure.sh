#!/usr/bin/env bash
# kneewear measure closes the loop with the prediction: the default run's
# worn insert, exported element by element (each element at its own depth)
# and measured as a scan, gives back the run's damage depth and area per
# condyle within 0.5 % and its volume within 1 % (the registration fits the
# creep of a few um that lies under the exclusion depth everywhere); turned
# 5 deg and moved 2.3 mm in a file of its own, it measures the same; the
# by-vertex surface and its vertices as a point cloud measure within their
# rounding; a scan in the wrong unit is refused.
# Usage: measure.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
study="$src/rigs/amti/default.toml"
expect_rc 0 log_run "$kneewear" run "$study" --out run --no-figures
expect_rc 0 log_export "$kneewear" export worn run --study "$study" --out worn_elements.obj --by-element
expect_rc 0 log_vertex "$kneewear" export worn run --study "$study" --out worn.obj
python3 - <<'PY' || fail "could not write the turned scan"
import math
c, s = math.cos(math.radians(5)), math.sin(math.radians(5))
with open("worn_turned.obj", "w") as out, open("worn_points.xyz", "w") as points:
    for line in open("worn_elements.obj"):
        if line.startswith("v "):
            x, y, z = map(float, line.split()[1:4])
            out.write(f"v {c * x - s * y + 2.0} {s * x + c * y - 1.0} {z + 0.5}\n")
        else:
            out.write(line)
    for line in open("worn.obj"):
        if line.startswith("v "):
            points.write(" ".join(line.split()[1:4]) + "\n")
PY
expect_rc 0 log_m "$kneewear" measure --study "$study" --scan worn_elements.obj --out measured
expect_rc 0 log_t "$kneewear" measure --study "$study" --scan worn_turned.obj --out turned --no-figures --json
expect_rc 0 log_v "$kneewear" measure --study "$study" --scan worn.obj --out by_vertex --no-figures
expect_rc 0 log_p "$kneewear" measure --study "$study" --scan worn_points.xyz --out points --no-figures
expect_rc 2 log_unit "$kneewear" measure --study "$study" --scan worn_elements.obj --scan-unit m --out wrong --no-figures
grep -q "worn_elements.obj" log_unit || fail "a scan in the wrong unit: $(cat log_unit)"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  [ -s measured/measured_map.png ] || fail "no measured_map.png: $(tail -3 log_m)"
fi
python3 - run/summary.json measured/measure.json turned/measure.json by_vertex/measure.json points/measure.json <<'PY'
import json, sys
run, measured, turned, vertex, points = (json.load(open(p)) for p in sys.argv[1:6])
def close(a, b, tol, what):
    assert abs(a - b) <= tol * abs(b), (what, a, b)
for region in ("medial", "lateral", "total"):
    p = run[region]
    for m in (measured[region], turned[region]):
        assert m["elements_with_data"] == m["elements"], m
        close(m["damage_depth_mm"], p["damage_depth_mm"], 5e-3, region + " depth")
        close(m["damage_area_mm2"], p["damage_area_mm2"], 5e-3, region + " area")
        close(m["damage_volume_mm3"], p["damage_volume_mm3"], 1e-2, region + " volume")
    # Rounded by vertex: peaks lower (the export says by how much), the scar spread wider.
    close(vertex[region]["damage_depth_mm"], p["damage_depth_mm"], 0.03, region + " by-vertex depth")
    close(points[region]["damage_volume_mm3"], p["damage_volume_mm3"], 0.08, region + " point-cloud volume")
assert measured["registration"]["rms_unworn_mm"] < 1e-3, measured["registration"]
assert turned["registration"]["start"] != "as given", turned["registration"]
PY
[ $? -eq 0 ] || fail "measured and predicted disagree"
echo "measure.sh: ok"
