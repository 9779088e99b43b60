#!/usr/bin/env bash
# The whole chain against a simulator test, on the default prediction, with a
# synthetic test made from the prediction itself (nothing here is measured):
#   1. kneewear run: the default AMTI prediction (5 Mc);
#   2. kneewear export worn --by-element: the worn insert as it stands;
#   3. scripts/make_synthetic_scan.py: that surface "scanned": resampled at
#      random points every 0.15 mm, 5 um of scatter, a patch the scanner
#      missed, turned 4 deg and moved 2.7 mm (not aligned);
#   4. kneewear measure, of the export as it is and of the synthetic scan;
#   5. kneewear compare: the run against the synthetic scan, with synthetic
#      weighings (three inserts 5 % below, at and above the predicted wear
#      volume at 1, 2, 3, 4 and 5 Mc).
# What the perturbations cost shows in measured/ against measured_as_exported/.
# Usage: scan_round_trip.sh [OUT_DIR]   (KNEEWEAR=path/to/kneewear to pick one)
set -euo pipefail
kneewear=${KNEEWEAR:-kneewear}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
study="$here/default.toml"
out=${1:-scan-round-trip}
mkdir -p "$out" && cd "$out"
"$kneewear" run "$study" --out run --overwrite
"$kneewear" export worn run --study "$study" --by-element --out worn.obj
python3 "$here/../../scripts/make_synthetic_scan.py" worn.obj scan.xyz --rotate-deg 4 --translate-mm 2 -1.5 1 \
  --noise-um 5 --spacing-mm 0.15 --hole-mm 24 36 3
"$kneewear" measure --study "$study" --scan worn.obj --out measured_as_exported --no-figures
"$kneewear" measure --study "$study" --scan scan.xyz --out measured
python3 - run/evolution.csv <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open("weighed.csv", "w") as f:
    f.write("# synthetic: three inserts 5 % below, at and above the prediction\ncycles_Mc,insert,volume_loss_mm3\n")
    for target in (1, 2, 3, 4, 5):
        # The prediction at target Mc, linear between simulations.
        prev = (0.0, 0.0)
        for r in rows:
            c, v = float(r["end_cycles"]) / 1e6, float(r["total_wear_volume_mm3"])
            if c >= target - 1e-9:
                w = prev[1] + (v - prev[1]) * (target - prev[0]) / (c - prev[0])
                f.write(f"{target},1,{0.95 * w}\n{target},2,{w}\n{target},3,{1.05 * w}\n")
                break
            prev = (c, v)
PY
"$kneewear" compare run measured --study "$study" --gravimetric weighed.csv --out compared
