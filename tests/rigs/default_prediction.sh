#!/usr/bin/env bash
# The default predictions as a regression test: each run of
# scripts/default_results.list (the AMTI default study, a 1 Mc ISO 14243-1
# study) against rigs/expected/NAME/, written only by
# scripts/regenerate_default_results. Tolerances: the simulation count
# exactly; every evolution.csv number and every summary measure within 1e-6
# relative (1e-12 absolute near zero), which round-off of another compiler
# or libm stays inside and any change to the method does not. The runs use
# two threads, the expected ones one: results do not depend on it.
# Usage: default_prediction.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
cd "$src" || exit 1
source scripts/default_results.list
status=0
for entry in "${default_results[@]}"; do
  read -r name study overrides <<< "$entry"
  args=()
  for o in $overrides; do args+=(--set "$o"); done
  "$kneewear" run "$study" "${args[@]}" --out "$work/$name" --no-figures --threads 2 > "$work/$name.log" 2>&1 ||
    { echo "FAIL: $name did not run: $(tail -3 "$work/$name.log")"; status=1; continue; }
  /usr/bin/python3 - "rigs/expected/$name" "$work/$name" "$name" <<'PY' || status=1
import csv, json, math, sys
expected, got, name = sys.argv[1:]
def close(a, b):
    return math.isclose(a, b, rel_tol=1e-6, abs_tol=1e-12)
bad = []
e_rows = list(csv.DictReader(open(f"{expected}/evolution.csv")))
g_rows = list(csv.DictReader(open(f"{got}/evolution.csv")))
if len(e_rows) != len(g_rows):
    bad.append(f"{len(g_rows)} simulations, expected {len(e_rows)}")
else:
    for i, (e, g) in enumerate(zip(e_rows, g_rows)):
        for k in e:
            if not close(float(e[k]), float(g[k])):
                bad.append(f"evolution.csv row {i + 1} {k}: {g[k]}, expected {e[k]}")
e_sum, g_sum = json.load(open(f"{expected}/summary.json")), json.load(open(f"{got}/summary.json"))
if not g_sum["complete"] or g_sum["cycles"] != e_sum["cycles"]:
    bad.append(f"complete {g_sum['complete']} at {g_sum['cycles']} cycles, expected {e_sum['cycles']}")
for region, measures in e_sum.items():
    if isinstance(measures, dict) and "wear_volume_mm3" in measures:
        for k, v in measures.items():
            if not close(v, g_sum[region][k]):
                bad.append(f"summary {region}.{k}: {g_sum[region][k]}, expected {v}")
if bad:
    print(f"FAIL: {name} differs from rigs/expected/{name} ({len(bad)}):\n  " + "\n  ".join(bad[:10]))
    print("If the change is intended, run scripts/regenerate_default_results and say what moved in the commit")
    sys.exit(1)
t = e_sum["total"]
print(f"{name}: {len(g_rows)} simulations, total wear {g_sum['total']['wear_volume_mm3']:.4f} mm^3 "
      f"(expected {t['wear_volume_mm3']:.4f}), damage depth {g_sum['total']['damage_depth_mm']:.5f} mm: as expected")
PY
done
exit $status
