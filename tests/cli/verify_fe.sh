#!/usr/bin/env bash
# kneewear verify fe on the default study at its static pose (2 layers, to
# be quick): the load-matched FE layer carries EF's axial force, the
# symmetric default implant loads its condyles alike in both models, the
# matching foundation modulus scales E by the forces' ratio, --time picks
# the nearest frame, the pressure maps integrate to the forces, the stress
# peak lies inside the layer, and the JSON holds the fields a user scripts
# against. Then the worn insert
# the default run leaves: the contact grows and the models come closer. A
# frame past the cycle and --simulation without --run are refused (a frame
# without contact: FeVerification's unit test).
# Usage: verify_fe.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
study=$src/rigs/amti/default.toml
expect_rc 0 log "$kneewear" verify fe "$study" --static --layers 2 --tray both --out v --json --no-figures
expect_rc 2 log_frame "$kneewear" verify fe "$study" --frame 500 --layers 1 --out w
grep -q "past the cycle" log_frame || fail "$(cat log_frame)"
# --time picks the cycle's nearest frame: 0.141 s of a 1 s cycle in 50 frames is frame 7.
expect_rc 0 log_time "$kneewear" verify fe "$study" --time 0.141 --layers 1 --out t --json --no-figures
grep -q '"frame_index": 7' t/verify_fe.json || fail "--time 0.141: $(grep frame t/verify_fe.json)"
expect_rc 2 log_sim "$kneewear" verify fe "$study" --simulation 3 --out w
grep -q "without --run" log_sim || fail "$(cat log_sim)"
/usr/bin/python3 - v <<'PY'
import json, sys
import xml.etree.ElementTree as ET
import numpy as np
v = json.load(open(sys.argv[1] + "/verify_fe.json"))
for key in ("factor_seconds", "solve_seconds", "peak_memory_MB"):
    assert key in v, key
ef, fe, same, sliding = v["ef"], v["fe"], v["fe"]["same_pose"], v["fe_sliding"]
for key in ("free_dofs", "load_matched_approach_mm", "subsurface"):
    assert key in fe and key in sliding, key
assert fe["tray"] == "bonded" and sliding["tray"] == "sliding", (fe["tray"], sliding["tray"])
# A layer free to slide on its tray is softer: the same pose presses it less.
assert sliding["same_pose"]["total"]["force_N"] < same["total"]["force_N"], (sliding["same_pose"], same)
sub = fe["subsurface"]
for region in ("medial", "lateral"):
    assert 0 < sub[region]["depth_mm"] < 12 and 0 < sub[region]["max_shear_max_MPa"] <= sub[region]["von_mises_max_MPa"], sub
assert sub["von_mises_max_MPa"] == max(sub["medial"]["von_mises_max_MPa"], sub["lateral"]["von_mises_max_MPa"]), sub
# The own nonlinear law carries the same frame's load too.
assert abs(v["ef_study"]["total"]["force_N"] - ef["total"]["force_N"]) < 0.02 * ef["total"]["force_N"], v["ef_study"]
# The maps: each model's pressures times the element areas sum to its force
# (EF exactly; FE's element means of nodal pressures to a few per cent).
root = ET.parse(sys.argv[1] + "/pressure.vtp").getroot()
arrays = {a.get("Name"): np.array(a.text.split(), dtype=float) for a in root.iter("DataArray")}
p = arrays["position_mm"].reshape(-1, 3)
t = arrays["connectivity"].astype(int).reshape(-1, 3)
n = np.cross(p[t[:, 1]] - p[t[:, 0]], p[t[:, 2]] - p[t[:, 0]]) / 2
for name, model, tol in (("ef_pressure_MPa", ef, 0.05), ("fe_pressure_MPa", fe, 0.05)):
    force = np.sum(arrays[name] * n[:, 2])
    assert abs(force - model["total"]["force_N"]) < tol * model["total"]["force_N"], (name, force, model["total"])
assert np.allclose(arrays["fe_minus_ef_pressure_MPa"], arrays["fe_pressure_MPa"] - arrays["ef_pressure_MPa"]), "difference"
assert abs(fe["total"]["force_N"] - ef["total"]["force_N"]) < 1e-6 * ef["total"]["force_N"], (fe["total"], ef["total"])
for model in (ef, fe):
    m, l = model["medial"]["force_N"], model["lateral"]["force_N"]
    assert abs(m - l) < 0.02 * (m + l), model
    for region in ("medial", "lateral", "total"):
        assert model[region]["contact_area_mm2"] > 0 and model[region]["peak_pressure_MPa"] > 0, model[region]
assert 0 < same["total"]["force_N"], same
# The linear foundation's force at a pose is proportional to E.
E = v["matching_youngs_modulus_MPa"]["total"]
assert abs(E - v["youngs_modulus_MPa"] * same["total"]["force_N"] / ef["total"]["force_N"]) < 1e-9 * E, E
assert "VV moment" in v["note"] and "replaced by linear" in v["material"], v
PY
[ $? -eq 0 ] || fail "verify_fe.json: $(head -c 600 v/verify_fe.json)"

# The worn insert after the default 5 Mc, against the unworn one at the
# peak load: the contact grows, and the two models' areas and peaks come
# closer (docs/method.md section 8: the error shrinks as the surface
# conforms; measured at 2 layers: EF/FE area 1.13 -> 1.02, peak 1.23 -> 0.95).
expect_rc 0 log_run "$kneewear" run "$study" --out r --no-figures
expect_rc 0 log_peak "$kneewear" verify fe "$study" --layers 2 --out vp --json --no-figures
expect_rc 0 log_worn "$kneewear" verify fe "$study" --run r --layers 2 --out vw --json --no-figures
python3 - vp/verify_fe.json vw/verify_fe.json <<'PY'
import json, math, sys
unworn, worn = (json.load(open(p)) for p in sys.argv[1:])
assert worn["insert"].startswith("worn") and "5.0" in worn["insert"], worn["insert"]
for model in ("ef", "fe"):
    assert worn[model]["total"]["contact_area_mm2"] > unworn[model]["total"]["contact_area_mm2"], (model, worn[model], unworn[model])
for key in ("contact_area_mm2", "peak_pressure_MPa"):
    gap = lambda v: abs(math.log(v["ef"]["total"][key] / v["fe"]["total"][key]))
    assert gap(worn) < gap(unworn), (key, gap(unworn), gap(worn))
PY
[ $? -eq 0 ] || fail "worn: $(head -c 600 vw/verify_fe.json)"
echo "verify_fe.sh: ok"
