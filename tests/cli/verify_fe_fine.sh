#!/usr/bin/env bash
# kneewear verify fe on the fine insert (61,600 elements, 6 layers: 561k
# free dofs), not in the default suite (cmake -DKNEEWEAR_HUGE_TESTS=ON;
# ctest -L huge): it completes within the machine's 24 GiB, and against the
# default insert at the same frame the foundation's area and peak agree
# within 3 % while the FE layer's nodal area falls (its contact edge is half
# an element ring wide) and its peak rises.
# Usage: verify_fe_fine.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_rc 0 log_mesh "$kneewear" mesh implant --variant fine --out fine
expect_rc 0 log_default "$kneewear" verify fe --out default --json --no-figures
expect_rc 0 log_fine "$kneewear" verify fe --set implant.femoral=fine/femoral_component.stl \
    --set implant.insert=fine/insert_articular.stl --set implant.backing=fine/insert_backing.stl \
    --out fine_verify --json --no-figures
python3 - default/verify_fe.json fine_verify/verify_fe.json <<'PY'
import json, sys
default, fine = (json.load(open(p)) for p in sys.argv[1:])
assert fine["peak_memory_MB"] < 24 * 1024, fine["peak_memory_MB"]
assert fine["fe"]["free_dofs"] > 4 * default["fe"]["free_dofs"], (fine["fe"]["free_dofs"], default["fe"]["free_dofs"])
for key in ("contact_area_mm2", "peak_pressure_MPa"):
    a, b = default["ef"]["total"][key], fine["ef"]["total"][key]
    assert abs(b - a) < 0.03 * a, (key, a, b)
assert fine["fe"]["total"]["contact_area_mm2"] < default["fe"]["total"]["contact_area_mm2"], (fine["fe"], default["fe"])
assert fine["fe"]["total"]["peak_pressure_MPa"] > default["fe"]["total"]["peak_pressure_MPa"], (fine["fe"], default["fe"])
print(f"fine insert: {fine['fe']['free_dofs']} free dofs, factor {fine['fe']['factor_seconds']:.1f} s, "
      f"contact {fine['fe']['solve_seconds']:.1f} s, peak memory {fine['peak_memory_MB']:.0f} MB")
PY
[ $? -eq 0 ] || fail "fine: $(head -c 800 fine_verify/verify_fe.json)"
echo "verify_fe_fine.sh: ok"
