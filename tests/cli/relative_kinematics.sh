#!/usr/bin/env bash
# In-vivo kinematics as measured (waveforms.femur_in_insert): a
# fluoroscopy-like table, written here by an independent implementation of
# the conversion (plain Python, the default implant's frames: the femoral
# frame 45 mm above the insert's, no rotations), holds the default AMTI
# waveforms' flexion, AP and IE and an ML, VV and SI motion of its own as the
# femoral component's Grood-Suntay pose in the insert, with a negated
# flexion column and a translation in metres (the column mapping). Run from
# it, the station replays the default motion: the same prediction as the
# default study within 0.5 % (the splines differ between the table's rows),
# and summary.json and the figure compare the predicted kinematics with the
# measured ones (the free VV differs by about its measured 0.6 deg swing).
# Usage: relative_kinematics.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
python3 - "$src/rigs/amti/default_waveforms.csv" fluoro.csv <<'PY' || fail "could not write the table"
# A fluoroscopy-like table: the default AMTI waveforms' flexion, AP and IE,
# with an ML, VV and SI motion of its own, written as the femoral
# component's pose in the insert (Grood-Suntay) for the default implant
# (femoral frame 45 mm above the insert's at the zero pose, no rotations).
import csv, math, sys
src, out = sys.argv[1], sys.argv[2]
rows = [r for r in csv.DictReader(l for l in open(src) if not l.startswith("#"))]
def mat(a, axis):
    c, s = math.cos(a), math.sin(a)
    return {"x": [[1, 0, 0], [0, c, -s], [0, s, c]], "y": [[c, 0, s], [0, 1, 0], [-s, 0, c]],
            "z": [[c, -s, 0], [s, c, 0], [0, 0, 1]]}[axis]
mul = lambda A, B: [[sum(A[i][k] * B[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
tr = lambda A: [[A[j][i] for j in range(3)] for i in range(3)]
app = lambda A, v: [sum(A[i][k] * v[k] for k in range(3)) for i in range(3)]
det = lambda A: (A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0])
                 + A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]))
deg, side = math.pi / 180, -1.0  # a left knee: machine +z rotation is external
with open(out, "w") as f:
    f.write("time_s,flexion_fluoro_deg,adduction_deg,tibial_rotation_deg,ap_m,ml_mm,si_mm,axial_N\n")
    for r in rows:
        t = float(r["time_s"]); w = 2 * math.pi * t
        flex, ap = float(r["flexion_deg"]) * deg, float(r["ap_mm"]) * 1e-3
        ie = side * float(r["ie_deg"]) * deg
        ml, vv, si = 0.4e-3 * math.sin(w), 0.6 * deg * math.cos(w), -0.1e-3
        R_GF, p_GF = mat(-flex, "y"), [0, 0, 0.045]
        R_GI, p_GI = mul(mat(ie, "z"), mat(vv, "x")), [ap, ml, si]
        R = mul(tr(R_GI), R_GF)
        p = app(tr(R_GI), [p_GF[i] - p_GI[i] for i in range(3)])
        rx = math.asin(R[2][1]); rz = math.atan2(-R[0][1], R[1][1]); ry = math.atan2(-R[2][0], R[2][2])
        E = [[math.cos(rz), R[0][1], 0], [math.sin(rz), R[1][1], 0], [0, R[2][1], 1]]  # columns e2, e1, e3
        d = det(E)
        solve = [det([[p[i] if j == c else E[i][j] for j in range(3)] for i in range(3)]) / d for c in range(3)]
        f.write(",".join(f"{v:.12g}" for v in [t, -ry / deg, rx / deg, rz / deg, solve[0], solve[1] * 1e3,
                                                solve[2] * 1e3, float(r["axial_N"])]) + "\n")
PY
columns='columns={ry={column="flexion_fluoro_deg", scale=-1.0}, rx="adduction_deg", rz="tibial_rotation_deg", tx={column="ap_m", unit="m"}, ty="ml_mm", tz="si_mm"}'
expect_rc 0 log_machine "$kneewear" run "$src/rigs/amti/default.toml" --out machine --no-figures
expect_rc 0 log_relative "$kneewear" run "$src/rigs/amti/default.toml" --out relative \
  --set waveforms.file="$work/fluoro.csv" --set 'waveforms.columns={time="time_s", axial="axial_N"}' \
  --set "waveforms.femur_in_insert={sequence=\"grood_suntay\", $columns}"
grep -q "predicted minus measured kinematics" log_relative || fail "no comparison printed: $(tail -5 log_relative)"
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  [ -s relative/kinematics_vs_measured.png ] || fail "no kinematics_vs_measured.png: $(tail -5 log_relative)"
fi
python3 - machine/summary.json relative/summary.json <<'PY'
import json, sys
machine, relative = (json.load(open(p)) for p in sys.argv[1:3])
for region in ("medial", "lateral", "total"):
    for measure in ("wear_volume_mm3", "damage_volume_mm3", "damage_depth_mm"):
        a, b = machine[region][measure], relative[region][measure]
        assert abs(a - b) <= 5e-3 * a, (region, measure, a, b)
assert "measured_kinematics" not in machine
c = relative["measured_kinematics"]["first_simulation"]["predicted_minus_measured"]
assert set(c) == {"flexion_deg", "ap_mm", "ie_deg", "vv_deg", "ml_mm", "si_mm"}, c
# The measured VV swings +-0.6 deg about zero; the default run's VV does not follow it.
assert 0.3 < c["vv_deg"]["rms"] < 3, c["vv_deg"]
# IE is prescribed and barely coupled to the others.
assert c["ie_deg"]["rms"] < 0.01, c["ie_deg"]
PY
[ $? -eq 0 ] || fail "summaries disagree"
# The table's flexion given as knee flexion without the sign flip: the
# converted flexion runs negative, which check warns of.
expect_rc 0 log_check "$kneewear" check "$src/rigs/amti/default.toml" --no-figures --out check \
  --set waveforms.file="$work/fluoro.csv" --set 'waveforms.columns={time="time_s", axial="axial_N"}' \
  --set "waveforms.femur_in_insert={sequence=\"grood_suntay\", ${columns/scale=-1.0/scale=1.0}}"
grep -q "flexion from waveforms.femur_in_insert" log_check || fail "no warning of a flexion of the wrong sign: $(cat log_check)"
echo "relative_kinematics.sh: ok"
