#!/usr/bin/env bash
# `kneewear run` killed with SIGKILL partway, then resumed, ends with the same
# result files as an uninterrupted run of the same study (summary.json
# compared without its wall time and peak memory). That also shows two runs
# of one study write identical results, on one thread or two per contact
# evaluation (the uninterrupted run uses one, the killed and resumed two).
# Usage: kill_resume.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -euo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
# The default implant and waveforms, 10 fixed 0.1 Mc simulations of 16 frames.
sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$src/rigs/amti/default_waveforms.csv\"|" \
    -e 's/^method = "variable"/method = "fixed"/' -e 's/^interval_Mc = 0.25/interval_Mc = 0.1/' \
    -e 's/^cycles_Mc = 5.0/cycles_Mc = 1.0/' -e 's/^frames_per_cycle = 50/frames_per_cycle = 16/' \
    "$src/rigs/amti/default.toml" > "$work/study.toml"
for edit in '^interval_Mc = 0.1 ' '^method = "fixed"' '^cycles_Mc = 1.0 ' '^frames_per_cycle = 16 '; do
  grep -q "$edit" "$work/study.toml" || { echo "study edit '$edit' did not take"; exit 1; }
done

"$kneewear" run "$work/study.toml" --out "$work/whole" --threads 1 > /dev/null 2>&1

"$kneewear" run "$work/study.toml" --out "$work/killed" --threads 2 > /dev/null 2>&1 &
pid=$!
simulations() {  # committed simulations in the killed run's checkpoint (0 before the first)
  /usr/bin/python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['state']['simulations'])" \
    "$work/killed/checkpoint.json" 2>/dev/null || echo 0
}
for _ in $(seq 600); do
  [ "$(simulations)" -ge 3 ] && break
  kill -0 $pid 2>/dev/null || { echo "the run ended before it could be killed"; exit 1; }
  sleep 0.05
done
kill -KILL $pid
wait $pid 2>/dev/null || true
killed_at=$(simulations)
echo "killed after simulation $killed_at of 10"
[ "$killed_at" -lt 10 ] || { echo "the run finished before the kill"; exit 1; }

"$kneewear" run "$work/study.toml" --out "$work/killed" --resume --threads 2 > /dev/null 2>&1

status=0
for f in "$work/whole"/*; do
  name=$(basename "$f")
  case $name in
    summary.json|checkpoint.json)
      # What differs between an uninterrupted and a resumed process: time,
      # memory, contact evaluations, the resumed flag, the run's identity
      # and the checkpoint's checksum over them.
      strip='import json,sys; d=json.load(open(sys.argv[1])); [d.pop(k, None) for k in ("wall_seconds","peak_memory_MB","contact_evaluations","resumed","checksum","run_id")]; print(json.dumps(d, sort_keys=True))'
      cmp -s <(/usr/bin/python3 -c "$strip" "$f") <(/usr/bin/python3 -c "$strip" "$work/killed/$name") ||
        { echo "differs: $name"; status=1; } ;;
    *.sto) cmp -s <(grep -v '^run_id=' "$f") <(grep -v '^run_id=' "$work/killed/$name") || { echo "differs: $name"; status=1; } ;;
    *) cmp -s "$f" "$work/killed/$name" || { echo "differs: $name"; status=1; } ;;
  esac
done
[ "$(ls "$work/whole" | wc -l)" -eq "$(ls "$work/killed" | wc -l)" ] || { echo "different file lists"; status=1; }
# The resumed run's wall time counts the killed process's part too.
/usr/bin/python3 -c "import json,sys; s=json.load(open(sys.argv[1])); c=json.load(open(sys.argv[2])); assert s['resumed'] and s['wall_seconds'] >= c['wall_seconds'] > 0" \
  "$work/killed/summary.json" "$work/killed/checkpoint.json" || { echo "resumed wall time"; status=1; }
[ $status -eq 0 ] && echo "resumed run identical to the uninterrupted one ($(ls "$work/whole" | wc -l) files)"
exit $status
