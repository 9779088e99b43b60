#!/usr/bin/env bash
# kneewear verify fe on the default study at its static pose (2 layers, to
# be quick): the load-matched FE layer carries EF's axial force, the
# symmetric default implant loads its condyles alike in both models, the
# matching foundation modulus scales E by the forces' ratio, and the JSON
# holds the fields a user scripts against. A frame past the cycle is
# refused.
# Usage: verify_fe.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_rc 0 log "$kneewear" verify fe "$src/rigs/amti/default.toml" --static --layers 2 --out v --json
expect_rc 2 log_frame "$kneewear" verify fe "$src/rigs/amti/default.toml" --frame 500 --layers 1 --out w
grep -q "past the cycle" log_frame || fail "$(cat log_frame)"
python3 - v/verify_fe.json <<'PY'
import json, sys
v = json.load(open(sys.argv[1]))
for key in ("factor_seconds", "solve_seconds", "peak_memory_MB", "free_dofs", "load_matched_approach_mm"):
    assert key in v, key
ef, fe, same = v["ef"], v["fe"], v["fe_same_pose"]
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
echo "verify_fe.sh: ok"
