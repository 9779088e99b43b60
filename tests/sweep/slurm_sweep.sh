#!/usr/bin/env bash
# A sweep on a real single-node Slurm cluster (scripts/slurm-cluster), in a
# folder whose name has spaces, quotes and ';': a good variant, a long one
# whose array task is cancelled while it runs (a lost node), a variant with
# bad input and one that hangs (killed at time_limit_s, 45 s: above the long
# variant's 5 Mc on one thread of a busy 2-core machine). The long variant's
# steps are 0.2 % (not 0.5 %) so that it still runs 3 s after it starts
# (about 7 s on an idle machine), when its task is cancelled. Then resubmission of
# only the missing variant, collect, and the same sweep with --jobs 2: the
# same results.csv, wall times aside. Exit 77 (skipped) without root or Slurm.
# usage: slurm_sweep.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -euo pipefail
kneewear=$1 source=$2 work=$3
if [[ $(id -u) != 0 ]] || ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  echo "slurm_sweep.sh: needs root and Debian's slurmctld, slurmd, slurm-client and munge; skipped"
  exit 77
fi
rm -rf "$work"
mkdir -p "$work"
"$source/scripts/slurm-cluster" start "$work/cluster"
trap '"$source/scripts/slurm-cluster" stop "$work/cluster"' EXIT
export SLURM_CONF=$work/cluster/slurm.conf
fail() { echo "slurm_sweep.sh: FAIL: $*" >&2; exit 1; }

cat > "$work/sweep.toml" <<EOF
study = "$source/rigs/amti/default.toml"
set = ["run.cycles_Mc=1"]
design = "list"
time_limit_s = 45
[[variables]]
name = "case"
cases = [
  { label = "good", set = ["wear.factor_mm3_per_Nm=2.59e-7"] },
  { label = "long, cancelled", set = ["run.cycles_Mc=5", "evolution.threshold_percent=0.2"] },
  { label = "bad input", set = ["material.poissons_ratio=0.7"] },
  { label = "hangs", set = ["evolution.method=fixed", "evolution.interval_Mc=0.00001"] },
]
[slurm]
throttle = 2
time_per_task_min = 10
EOF
out="$work/out dir; 'odd' \"name\""

# The array's tasks run and end, a cancelled one without its marker.
wait_for_queue() {
  for _ in $(seq 600); do
    [[ -z $(squeue --noheader --format=%i) ]] && return 0
    sleep 0.5
  done
  fail "the queue did not empty in 300 s: $(squeue)"
}
submit=$("$kneewear" sweep "$work/sweep.toml" --out "$out" --slurm)
echo "$submit"
job=$(sed -n 's/^kneewear sweep: job \([0-9]*\);.*/\1/p' <<< "$submit")
[[ -n $job ]] || fail "no job id in: $submit"
for _ in $(seq 300); do [[ -f $out/status/v0002.started ]] && break; sleep 0.2; done
sleep 3
scancel "${job}_1"
wait_for_queue
status=$("$kneewear" sweep status "$out")
echo "$status"
grep -q "4 variants: 1 complete, 2 failed, 1 unfinished" <<< "$status" || fail "status after the first array: $status"
grep -q "v0003 failed: kneewear: error: .*material.poissons_ratio' = 0.7" <<< "$status" || fail "bad input not named"
grep -q "v0004 failed: timed out after 45 s" <<< "$status" || fail "the hang was not stopped at its limit"
grep -q "JobId=${job}.*JobState=CANCELLED\|JobState=CANCELLED" "$work/cluster/jobcomp.txt" || fail "Slurm did not record the cancelled task"

# Resubmission: only the missing variant, continued from its checkpoint.
again=$("$kneewear" sweep "$work/sweep.toml" --out "$out" --slurm)
echo "$again"
grep -q "1 to run" <<< "$again" || fail "resubmission should take only v0002: $again"
grep -q "submission 2, 1 array tasks" <<< "$again" || fail "resubmission: $again"
wait_for_queue
"$kneewear" sweep collect "$out" --no-figures
status=$("$kneewear" sweep status "$out")
grep -q "4 variants: 2 complete, 2 failed, 0 unfinished" <<< "$status" || fail "status after resubmission: $status"

# The same sweep on the local pool: the same results.csv but the wall times (last column).
"$kneewear" sweep "$work/sweep.toml" --out "$work/local" --jobs 2 --no-figures && fail "failed variants should exit 1"
diff <(sed 's/,[^,]*$//' "$out/results.csv") <(sed 's/,[^,]*$//' "$work/local/results.csv") ||
  fail "results.csv differs between Slurm and --jobs 2"
grep -q "^v0002,\"long, cancelled\",complete,[0-9]" "$out/results.csv" || fail "v0002 row: $(grep v0002 "$out/results.csv")"
echo "slurm_sweep.sh: OK"
