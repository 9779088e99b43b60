#!/usr/bin/env bash
# kneewear measure closes the loop with the prediction: the default run's
# worn insert, exported element by element (each element at its own depth)
# and measured as a scan, gives back the run's damage depth and area per
# condyle within 0.5 % and its volume within 1 % (the registration fits the
# creep of a few um that lies under the exclusion depth everywhere); turned
# 5 deg and moved 2.3 mm in a file of its own, it measures the same; the
# by-vertex surface and its vertices as a point cloud measure within their
# rounding; a scan in the wrong unit is refused. kneewear compare puts the
# run against the measured insert (errors under 0.5 %, maxima together, the
# deviation under 0.002 mm RMS) and against weighings made from the run's
# own wear volume (the predicted volume at each weighing read back), and
# refuses a measurement of another insert.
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
python3 - run/evolution.csv <<'PY' || fail "could not write the weighings"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open("weighed.csv", "w") as f:
    f.write("cycles_Mc,insert,volume_loss_mm3\n")
    for r in rows[::8]:  # three inserts 5 % above and below the predicted volume, at every eighth simulation
        v, c = float(r["total_wear_volume_mm3"]), float(r["end_cycles"]) / 1e6
        f.write(f"{c},1,{0.95 * v}\n{c},2,{v}\n{c},3,{1.05 * v}\n")
PY
expect_rc 0 log_c "$kneewear" compare run measured --study "$study" --gravimetric weighed.csv --out compared
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  [ -s compared/compare_maps.png ] && [ -s compared/wear_volume_vs_weighed.png ] || fail "no comparison figures: $(tail -3 log_c)"
fi
grep -q "no creep recovers between unloading and scanning" log_c || fail "the assumption is not stated: $(cat log_c)"
python3 - compared/compare.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
for region in ("medial", "lateral", "total"):
    r = c[region]
    assert abs(r["depth_error_percent"]) < 0.5 and abs(r["area_error_percent"]) < 0.5, r
    assert r["maxima_distance_mm"] < 1e-9 and r["deviation_rms_mm"] < 2e-3, r
assert len(c["gravimetric"]) >= 4, c["gravimetric"]
for w in c["gravimetric"]:
    assert abs(w["error_percent"]) < 1e-3 and abs(w["weighed_sd_mm3"] - 0.05 * w["weighed_volume_mm3"]) < 1e-3, w
    lo, hi = w["predicted_band_mm3"]
    assert lo < w["predicted_wear_volume_mm3"] < hi, w
PY
[ $? -eq 0 ] || fail "the comparison is off"
expect_rc 0 log_other "$kneewear" mesh implant --variant flat-on-flat --out flat
expect_rc 0 log_om "$kneewear" measure --study "$study" --reference flat/insert_articular.stl --scan flat/insert_articular.stl \
  --out measured_flat --no-figures
expect_rc 2 log_oc "$kneewear" compare run measured_flat --study "$study" --out refused --no-figures
grep -q "not the run's insert" log_oc || fail "a measurement of another insert compared: $(cat log_oc)"
echo "measure.sh: ok"
