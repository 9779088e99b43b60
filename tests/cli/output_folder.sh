#!/usr/bin/env bash
# `kneewear run` against an output folder it cannot use: an error naming the
# folder before any work, and a full disk (here a file-size limit) as an
# error naming the file, with no broken checkpoint left behind.
# Usage: output_folder.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$src/rigs/amti/default_waveforms.csv\"|" \
    -e 's/^method = "variable"/method = "none"/' -e 's/^cycles_Mc = 5.0/cycles_Mc = 0.1/' \
    -e 's/^frames_per_cycle = 50/frames_per_cycle = 8/' "$src/rigs/amti/default.toml" > "$work/study.toml"
fail() { echo "FAIL: $*"; exit 1; }

# A folder under a regular file cannot be created.
touch "$work/a_file"
"$kneewear" run "$work/study.toml" --out "$work/a_file/out" > "$work/log1" 2>&1
[ $? -eq 2 ] || fail "unusable folder: expected exit code 2"
grep -q "a_file/out: output folder cannot be created or written" "$work/log1" || fail "unusable folder: $(cat "$work/log1")"
grep -q "simulation 1" "$work/log1" && fail "work started before the folder was checked"

# Files over 100 KiB cannot be written (the insert's .vtp is ~0.8 MB).
(trap '' XFSZ; ulimit -f 100; exec "$kneewear" run "$work/study.toml" --out "$work/full") > "$work/log2" 2>&1
[ $? -eq 2 ] || fail "full disk: expected exit code 2: $(cat "$work/log2")"
grep -q "simulation_001_insert.vtp: write failed (disk full?)" "$work/log2" || fail "full disk: $(cat "$work/log2")"
[ ! -e "$work/full/checkpoint.json" ] || /usr/bin/python3 -c "import json,sys; json.load(open(sys.argv[1]))" \
  "$work/full/checkpoint.json" || fail "a broken checkpoint was left"
echo "unusable and full output folders: clear errors"
