#!/usr/bin/env bash
# `kneewear check`: the default study's static pose in numbers (the load
# shared by the two condyles of the symmetric default implant), the PNG, and
# a warning for a condyle that does not touch.
# Usage: check.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -euo pipefail
kneewear=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"

"$kneewear" check --json --out default > default.json
python3 - default.json "$source/rigs/amti/default_waveforms.csv" <<'PY'
import csv, json, sys
c = json.load(open(sys.argv[1]))
axial0 = float(next(csv.DictReader(l for l in open(sys.argv[2]) if not l.startswith("#")))["axial_N"])
m, l = c["static_pose"]["medial"], c["static_pose"]["lateral"]
# Conservation: the condyles carry the axial load at t = 0 (VV and ML free).
assert abs(m["force_N"] + l["force_N"] - axial0) < 1e-3 * axial0, (m, l, axial0)
# Symmetry of the default implant: equal shares and areas.
assert abs(m["force_N"] - l["force_N"]) < 1e-3 * axial0, (m, l)
# Areas count elements in contact: the triangulation is not mirror-symmetric,
# so they agree to two of the insert's largest triangles (0.37 mm^2 each).
assert abs(m["contact_area_mm2"] - l["contact_area_mm2"]) < 2 * 0.37, (m, l)
t = c["thickness_mm"]
assert abs(t["min"] - 7.0) < 0.05 and t["min"] < t["median"] < t["max"], t  # dwell thickness 7 mm
assert c["warnings"] == [], c["warnings"]
PY
test -s default/check.png && test -s default/check_insert.csv

# The axial force line 24 mm medial (a --set override of the default
# study): nearly all load on the medial condyle.
"$kneewear" check --set station.axial_force_medial_offset_mm=24.0 --json --no-figures --out offset > offset.json
python3 - offset.json <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
assert any("lateral region carries" in w and "does it touch?" in w for w in c["warnings"]), c["warnings"]
assert c["static_pose"]["medial"]["force_N"] > 9 * c["static_pose"]["lateral"]["force_N"], c["static_pose"]
PY
# Issue 38: the zero-pose gap per condyle and the seat's translation: the
# default's explicit 45 mm leaves a 2.4 um overlap, so the seat is 45.0024
# mm; a study 15 mm too high reports the gap and seats to the same height.
"$kneewear" check --json --no-figures --out high --set 'implant.femoral_pose={ translation_mm = [0.0, 0.0, 60.0] }' > high.json || true
"$kneewear" check --json --no-figures --out seated --set 'implant.femoral_pose={ seat = true, translation_mm = [0.0, 0.0, 60.0] }' > seated.json
python3 - default.json high.json seated.json <<'PY'
import json, sys
d, h, s = (json.load(open(f)) for f in sys.argv[1:])
for region in ("medial", "lateral"):
    assert -0.01 < d["zero_pose_gap_mm"][region] < 0, d["zero_pose_gap_mm"]
    assert abs(h["zero_pose_gap_mm"][region] - 15 - d["zero_pose_gap_mm"][region]) < 1e-6, h["zero_pose_gap_mm"]
for c in (d, h, s):
    assert abs(c["seat_translation_mm"][2] - 45.0024) < 1e-3, c["seat_translation_mm"]
assert "error" in h["static_pose"]  # 15 mm above: no static pose in the search window
assert abs(s["static_pose"]["total_force_N"] - d["static_pose"]["total_force_N"]) < 1e-6 * d["static_pose"]["total_force_N"]
PY
# check --json answers an input error in JSON too (exit 2), and echoes a given axis.
rc=0; "$kneewear" check nowhere.toml --json --out none > none.json 2> none.err || rc=$?
[ $rc -eq 2 ] || { echo "check of a missing study exited $rc"; exit 1; }
"$kneewear" check --json --no-figures --out given --set 'implant.flexion_axis={ point_mm = [0.0, 0.0, 0.0], direction = [0.0, 1.0, 0.0] }' > given.json
python3 - none.json given.json <<'PY'
import json, sys
none, given = (json.load(open(f)) for f in sys.argv[1:])
assert "nowhere.toml" in none["error"], none
assert given["flexion_axis"]["given"] and given["flexion_axis"]["direction"] == [0.0, 1.0, 0.0], given["flexion_axis"]
PY
# How the insert sits on the machine: the default square, its axes 8-9 mm
# below the articular surface; tilted 3 deg on its fixture (insert_pose)
# and lowered 40 mm in its frame (insert_frame.origin_mm), both are warned of.
"$kneewear" check --json --no-figures --out tilted --set 'implant.insert_pose={ rotation_deg = [0.0, 3.0, 0.0] }' \
  --set 'implant.insert_frame={ origin_mm = [0.0, 0.0, 40.0] }' > tilted.json || true
python3 - default.json tilted.json <<'PY'
import json, sys
d, t = (json.load(open(f)) for f in sys.argv[1:])
m = d["insert_mounting"]
assert abs(m["sagittal_tilt_deg"]) < 1e-9 and abs(m["frontal_tilt_deg"]) < 1e-9, m
assert -10 < m["tibial_axes_above_surface_mm"] < -6, m
assert not [w for w in d["warnings"] if "insert" in w], d["warnings"]
m = t["insert_mounting"]
assert abs(m["sagittal_tilt_deg"] - 3) < 1e-6 or abs(m["sagittal_tilt_deg"] + 3) < 1e-6, m
assert 25 < m["tibial_axes_above_surface_mm"] < 40, m
assert any("tilted" in w and "sagittal" in w for w in t["warnings"]), t["warnings"]
assert any("tibial axes" in w for w in t["warnings"]), t["warnings"]
PY
echo "check.sh: ok"
