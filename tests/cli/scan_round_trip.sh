#!/usr/bin/env bash
# The validation of kneewear measure that a user can run (issue 39, item 4):
# rigs/amti/scan_round_trip.sh turns the default prediction's worn insert
# into a scan that is not aligned (turned 4 deg, moved 2.7 mm, resampled at
# random points, 5 um of scatter, a patch missing) and measures it. Per
# condyle it must recover the measure of the export as it is within 1 %
# (volume), 2 % (depth) and 3 % (area), and the run's own within 3 %, 8 %
# and 8 %. The unworn insert scanned the same way must measure no damage
# (no element over 0.01 mm).
# Usage: scan_round_trip.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
# The whole chain in one command: 10 s here, minutes under a sanitizer (expect_rc allows 120 s).
KNEEWEAR="$kneewear" timeout 800 bash "$src/rigs/amti/scan_round_trip.sh" example > log_example 2>&1 ||
  fail "the example chain failed: $(tail -c 800 log_example)"
for f in measured/measure.json compared/compare.json; do [ -s "example/$f" ] || fail "no $f: $(tail -5 log_example)"; done
if /usr/bin/python3 -c "import matplotlib" 2>/dev/null; then
  for f in measured/measured_map.png compared/compare_maps.png compared/wear_volume_vs_weighed.png; do
    [ -s "example/$f" ] || fail "no $f: $(tail -5 log_example)"
  done
fi
python3 "$src/scripts/make_synthetic_scan.py" "$src/meshes/default/insert_articular.stl" unworn.xyz --rotate-deg -3 \
  --translate-mm -1 2 0.5 --noise-um 5 --spacing-mm 0.15 || fail "no unworn scan"
expect_rc 0 log_unworn "$kneewear" measure --study "$src/rigs/amti/default.toml" --scan unworn.xyz --out unworn --no-figures
python3 - example/run/summary.json example/measured_as_exported/measure.json example/measured/measure.json unworn/measure.json <<'PY'
import json, sys
run, exported, scanned, unworn = (json.load(open(p)) for p in sys.argv[1:5])
for region in ("medial", "lateral", "total"):
    for measure, to_export, to_run in (("damage_volume_mm3", 0.01, 0.03), ("damage_depth_mm", 0.02, 0.08),
                                       ("damage_area_mm2", 0.03, 0.08)):
        s, e, r = scanned[region][measure], exported[region][measure], run[region][measure]
        assert abs(s - e) <= to_export * e, (region, measure, "export", s, e)
        assert abs(s - r) <= to_run * r, (region, measure, "run", s, r)
    assert unworn[region]["damage_area_mm2"] == 0 and unworn[region]["damage_depth_mm"] < 0.01, unworn[region]
assert scanned["registration"]["rms_unworn_mm"] < 0.01, scanned["registration"]
assert scanned["total"]["elements_with_data"] < scanned["total"]["elements"], "the missing patch has data"
PY
[ $? -eq 0 ] || fail "the round trip missed its tolerances"
echo "scan_round_trip.sh: ok"
