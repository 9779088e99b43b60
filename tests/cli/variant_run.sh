#!/usr/bin/env bash
# One row of the solver's test family (scripts/variant_table.py) as a whole
# `kneewear run`: a named implant variant on a knee station with the given
# waveforms and --set overrides must complete 5 Mc (summary.json
# "complete": true, exit 0).
# Usage: variant_run.sh KNEEWEAR SOURCE_DIR WORK_DIR VARIANT RIG WAVEFORMS [--set KEY=VALUE ...]
set -euo pipefail
kneewear=$1 src=$2 work=$3 variant=$4 rig=$5 waveforms=$6
shift 6
rm -rf "$work" && mkdir -p "$work"
"$kneewear" mesh implant --variant "$variant" --out "$work/meshes" > /dev/null
status=0
"$kneewear" run "$src/rigs/$rig/default.toml" --out "$work/run" --no-figures --threads 1 \
  --set "implant.femoral=$work/meshes/femoral_component.stl" \
  --set "implant.insert=$work/meshes/insert_articular.stl" \
  --set "implant.backing=$work/meshes/insert_backing.stl" \
  --set "waveforms.file=$src/rigs/$rig/$waveforms" "$@" > "$work/run.log" 2>&1 || status=$?
tail -n 3 "$work/run.log"
/usr/bin/python3 - "$work/run/summary.json" "$status" <<'PY'
import json, sys
summary = json.load(open(sys.argv[1]))
print(f"complete={summary['complete']} simulations={summary['simulations']} cycles={summary['cycles']:.0f}")
sys.exit(0 if summary["complete"] and sys.argv[2] == "0" and summary["cycles"] >= 5e6 - 1 else 1)
PY
