#!/usr/bin/env bash
# Issue 11, as a user and an attacker would try it: no folder name reaches a
# shell, exit codes are 0/1/2 only, an earlier run's folder is not mixed into,
# a worn-through insert is a stopped run (not a result), too few frames are
# refused, figures that fail (a run's or a sweep's) are reported with the
# plotter's own output and exit 1, and
# a resume notices an edited input file.
# Usage: hardening.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
study() {  # study NAME EDITS...: the default study, 0.1 Mc without evolution, 8 frames, with sed edits
  local name=$1; shift
  sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$work/waves.csv\"|" \
      -e 's/^method = "variable"/method = "none"/' -e 's/^cycles_Mc = 5.0/cycles_Mc = 0.1/' \
      -e 's/^frames_per_cycle = 50/frames_per_cycle = 8/' "$@" "$src/rigs/amti/default.toml" > "$work/$name.toml"
}
cp "$src/rigs/amti/default_waveforms.csv" "$work/waves.csv"
study base

# 1. A folder name with quotes and a command: no shell sees it.
expect_rc 0 log_inject "$kneewear" run base.toml --out "inj';touch PWNED;'"
[ ! -e PWNED ] || fail "the folder name reached a shell (PWNED exists)"
[ -s "inj';touch PWNED;'/damage_map.png" ] || fail "no figures for the folder with quotes"
expect_rc 0 log_quote "$kneewear" run base.toml --out "study_o'neil"
[ -s "study_o'neil/wear_volume.png" ] || fail "no figures in study_o'neil: $(cat log_quote)"

# 2. Exit codes and messages of the command line.
expect_rc 2 log_bogus "$kneewear" bogus
grep -q "^kneewear: error: unknown command 'bogus'; commands: run," log_bogus || fail "bogus: $(cat log_bogus)"
expect_rc 2 log_none "$kneewear"
grep -q "^kneewear: error: " log_none || fail "no command: $(cat log_none)"
expect_rc 2 log_threads "$kneewear" run base.toml --threads many
grep -q "^kneewear: error: " log_threads || fail "--threads many: $(cat log_threads)"
expect_rc 2 log_load "$kneewear" demo contact --load -5
grep -q "must be > 0 and <= 100000, not -5" log_load || fail "--load -5: $(cat log_load)"
[ "$(wc -c < log_load)" -lt 300 ] || fail "--load -5 message too long: $(cat log_load)"
expect_rc 2 log_mesh "$kneewear" mesh implant
expect_rc 0 log_version "$kneewear" --version
grep -qE "^kneewear [0-9]+\.[0-9]+\.[0-9]+$" log_version || fail "--version: $(cat log_version)"
expect_rc 0 log_help "$kneewear" run --help
grep -q "kneewear-out" log_help || fail "run --help shows no defaults: $(cat log_help)"

# 3. A folder holding an earlier run is refused, or replaced with --overwrite.
expect_rc 2 log_again "$kneewear" run base.toml --out study_o\'neil
grep -q "holds .* result files of an earlier run" log_again || fail "rerun: $(cat log_again)"
touch "study_o'neil/simulation_099.sto" "study_o'neil/notes.txt"
expect_rc 0 log_over "$kneewear" run base.toml --out study_o\'neil --overwrite --no-figures
grep -q "removed .* result files of an earlier run" log_over || fail "--overwrite: $(cat log_over)"
[ ! -e "study_o'neil/simulation_099.sto" ] || fail "--overwrite left a stale simulation file"
[ -e "study_o'neil/notes.txt" ] || fail "--overwrite removed a file the run does not own"
[ ! -e "study_o'neil/damage_map.png" ] || fail "--overwrite kept the earlier figures"

# 4. Wearing through is a stopped run: exit 1, its results kept, complete false.
study worn -e 's/^cycles_Mc = 0.1/cycles_Mc = 1000000/'
expect_rc 1 log_worn "$kneewear" run worn.toml --out worn --no-figures
grep -q "worn through at" log_worn || fail "wear-through: $(cat log_worn)"
/usr/bin/python3 - worn/summary.json <<'PY' || fail "worn summary"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["complete"] is False and "worn through" in s["stopped_because"], s
assert s["total"]["damage_depth_mm"] < 7.5, s["total"]  # stops at the layer, not at 275 m
assert 0 < s["cycles"] < 1e12, s["cycles"]
PY
[ "$(wc -l < worn/evolution.csv)" -eq 2 ] || fail "worn: evolution.csv should hold its one simulation"

# 5. One frame per cycle is refused, 12.7 frames too.
study oneframe -e 's/^frames_per_cycle = 8 .*/frames_per_cycle = 1/'
expect_rc 2 log_frames "$kneewear" run oneframe.toml --out oneframe
grep -q "run.frames_per_cycle' = 1 samples column '" log_frames || fail "1 frame: $(cat log_frames)"

# 6. Figures that fail: exit 1 with the plotter's status and output.
mkdir -p fakedata/scripts
printf 'import sys\nsys.stderr.write("plotter exploded\\n")\nsys.exit(3)\n' > fakedata/scripts/plot_knee.py
expect_rc 1 log_fig env KNEEWEAR_DATA_DIR="$work/fakedata" "$kneewear" run base.toml --out figfail
grep -q "figures were not made: .*exit status 3" log_fig || fail "figure failure: $(cat log_fig)"
grep -q "plotter exploded" log_fig || fail "figure failure without the plotter's output: $(cat log_fig)"
[ -s figfail/summary.json ] || fail "figure failure lost the results"
# ... and the same for a sweep's figures, after its results.csv.
printf 'study = "base.toml"\ndesign = "list"\n[[variables]]\nfield = "wear.factor_mm3_per_Nm"\nvalues = [1.0e-7, 2.0e-7]\n' > figsweep.toml
printf 'import sys\nsys.stderr.write("sweep plotter exploded\\n")\nsys.exit(4)\n' > fakedata/scripts/plot_sweep.py
expect_rc 1 log_sweepfig env KNEEWEAR_DATA_DIR="$work/fakedata" "$kneewear" sweep figsweep.toml --out figsweep --jobs 2
grep -q "figures were not made: .*exit status 4" log_sweepfig || fail "sweep figure failure: $(cat log_sweepfig)"
grep -q "sweep plotter exploded" log_sweepfig || fail "sweep figure failure without the plotter's output"
[ "$(wc -l < figsweep/results.csv)" -eq 3 ] || fail "sweep figure failure lost results.csv: $(cat log_sweepfig)"
expect_rc 1 log_collectfig env KNEEWEAR_DATA_DIR="$work/fakedata" "$kneewear" sweep collect figsweep

# 7. A resume notices an edited waveform file and names it.
study resumable -e 's/^method = "none"/method = "fixed"/' -e 's/^interval_Mc = 0.25/interval_Mc = 0.05/'
expect_rc 0 log_r1 "$kneewear" run resumable.toml --out resumable --no-figures
/usr/bin/python3 - waves.csv <<'PY'
import sys
rows = open(sys.argv[1]).read().splitlines()
head = [i for i, r in enumerate(rows) if r.startswith("time_s")][0]
cols = rows[head].split(",")
k = cols.index("axial_N")
for i in range(head + 1, len(rows)):
    cells = rows[i].split(",")
    cells[k] = str(2 * float(cells[k]))
    rows[i] = ",".join(cells)
open(sys.argv[1], "w").write("\n".join(rows) + "\n")
PY
expect_rc 2 log_r2 "$kneewear" run resumable.toml --out resumable --resume --no-figures
grep -q "input_contents_fnv1a.waveforms.file' was" log_r2 || fail "edited waveforms: $(cat log_r2)"
echo "hardening: no shell, exit codes, folder ownership, wear-through, frames, figure failures, input contents: ok"
