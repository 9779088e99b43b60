#!/usr/bin/env bash
# Issue 36, items 4, 5, 7 and 9: one writer per folder (a second run, an
# --overwrite of a live run, a second sweep are refused naming the holder),
# Ctrl-C to a sweep stops its variants and a rerun resumes them, a study
# input under a result's name is never deleted, mesh export follows run's
# folder rules.
# Usage: one_writer.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
wait_for() {  # wait_for FILE: up to 60 s
  for _ in $(seq 600); do [ -s "$1" ] && return 0; sleep 0.1; done
  fail "$1 did not appear"
}
# About 5 s a run: 100 simulations of 50 frames.
sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$work/waves.csv\"|" \
    -e 's/^method = "variable"/method = "fixed"/' -e 's/^interval_Mc = 0.25/interval_Mc = 0.01/' \
    -e 's/^cycles_Mc = 5.0/cycles_Mc = 1.0/' "$src/rigs/amti/default.toml" > long.toml
cp "$src/rigs/amti/default_waveforms.csv" waves.csv

# 4. A second writer is refused while the first lives, naming its PID.
"$kneewear" run long.toml --out shared --no-figures > log_first 2>&1 &
first=$!
wait_for shared/.kneewear.lock
expect_rc 2 log_second "$kneewear" run long.toml --out shared --no-figures
grep -q "shared: is in use by another kneewear (PID $first," log_second || fail "second run: $(cat log_second)"
expect_rc 2 log_overwrite "$kneewear" run long.toml --out shared --overwrite --no-figures
grep -q "is in use by another kneewear" log_overwrite || fail "--overwrite of a live run: $(cat log_overwrite)"
wait $first || fail "the first run did not survive the others: $(tail -3 log_first)"
/usr/bin/python3 -c "import json,sys; s=json.load(open('shared/summary.json')); assert s['complete'] and s['simulations']==100, s" ||
  fail "the first run's results"
[ "$(ls shared/simulation_*.sto | wc -l)" -eq 100 ] || fail "the folder holds another run's simulations"
# ... and released when the holder dies, however it dies.
"$kneewear" run long.toml --out killed --no-figures > /dev/null 2>&1 &
victim=$!
wait_for killed/checkpoint.json
kill -9 $victim; wait $victim 2>/dev/null
expect_rc 0 log_after_kill "$kneewear" run long.toml --out killed --resume --no-figures
# Two sweeps into one folder: the second is refused.
printf 'study = "long.toml"\n[[variables]]\nfield = "wear.factor_mm3_per_Nm"\nvalues = [1.0e-7, 2.0e-7]\n' > two.toml
"$kneewear" sweep two.toml --out sweep --jobs 2 --no-figures > log_sweep1 2>&1 &
sweep1=$!
wait_for sweep/.kneewear.lock
expect_rc 2 log_sweep2 "$kneewear" sweep two.toml --out sweep --jobs 2 --no-figures
grep -q "sweep: is in use by another kneewear (PID $sweep1," log_sweep2 || fail "second sweep: $(cat log_sweep2)"
wait $sweep1 || fail "the first sweep: $(tail -3 log_sweep1)"

# 5. Ctrl-C (SIGINT to the sweep's process group) stops the variants too; a rerun resumes them.
setsid "$kneewear" sweep two.toml --out stopped --jobs 2 --no-figures > log_int 2>&1 &
leader=$!
wait_for stopped/variants/v0001/checkpoint.json
wait_for stopped/variants/v0002/checkpoint.json
kill -INT -- -$leader
wait $leader
rc=$?
[ $rc -eq 1 ] || fail "an interrupted sweep exited $rc, expected 1: $(cat log_int)"
grep -q "interrupted by Interrupt" log_int || fail "interrupted sweep: $(cat log_int)"
sleep 0.5
! pgrep -f "$work/stopped/variants" > /dev/null || fail "variants still run after the sweep ended: $(pgrep -af "$work/stopped/variants")"
[ ! -e stopped/status/v0001.json ] || fail "an interrupted variant got a marker: $(cat stopped/status/v0001.json)"
expect_rc 0 log_rerun "$kneewear" sweep two.toml --out stopped --jobs 2 --no-figures
for v in v0001 v0002; do
  /usr/bin/python3 -c "import json,sys; s=json.load(open('stopped/variants/$v/summary.json')); assert s['complete'] and s['resumed'] and s['simulations']==100, s" ||
    fail "$v was not resumed to completion"
done

# 7. A study input stored under a result's name in the folder is refused, never deleted.
mkdir -p inputs
cp waves.csv inputs/evolution.csv
sed -e "s|\"$work/waves.csv\"|\"$work/inputs/evolution.csv\"|" long.toml > inside.toml
for mode in "" --overwrite; do
  expect_rc 2 log_inside "$kneewear" run inside.toml --out inputs --no-figures $mode
  grep -q "field 'waveforms.file' names .*evolution.csv, a file the run writes in its output folder" log_inside ||
    fail "input among outputs ($mode): $(cat log_inside)"
  cmp -s waves.csv inputs/evolution.csv || fail "the input file was changed or deleted ($mode)"
done

# 9. mesh implant refuses to replace an earlier export unless told to.
expect_rc 0 log_mesh1 "$kneewear" mesh implant --out meshes
expect_rc 2 log_mesh2 "$kneewear" mesh implant --out meshes --variant coarse
grep -q "holds files the export would replace (femoral_component.stl" log_mesh2 || fail "mesh again: $(cat log_mesh2)"
expect_rc 0 log_mesh3 "$kneewear" mesh implant --out meshes --variant coarse --overwrite
echo "one writer: a second run, --overwrite and a second sweep refused; Ctrl-C stops and a rerun resumes; inputs kept: ok"
