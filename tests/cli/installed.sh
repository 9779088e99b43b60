#!/usr/bin/env bash
# The installed command works without the source tree: `cmake --install`
# into a fresh prefix, then that prefix's kneewear finds its default study,
# meshes and plotting scripts under PREFIX/share/kneewear and makes figures.
# Usage: installed.sh BUILD_DIR WORK_DIR
set -uo pipefail
build=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || fail "install: $(tail -5 "$work/install.log")"
kneewear="$prefix/bin/kneewear"
"$kneewear" --version > "$work/version" 2>&1 || fail "--version"
grep -q "^data directory $prefix/share/kneewear$" "$work/version" || fail "data directory: $(cat "$work/version")"
"$kneewear" rigs > "$work/rigs" 2>&1 || fail "rigs"
grep -q "example: $prefix/share/kneewear/rigs/amti/default.toml" "$work/rigs" || fail "rigs: $(cat "$work/rigs")"
# The installed default study, shortened; its relative mesh and waveform paths resolve in the prefix.
sed -e 's/^method = "variable"/method = "none"/' -e 's/^cycles_Mc = 5.0/cycles_Mc = 0.1/' \
    -e 's/^frames_per_cycle = 50/frames_per_cycle = 12/' \
    "$prefix/share/kneewear/rigs/amti/default.toml" > "$prefix/share/kneewear/rigs/amti/short.toml"
(cd "$work" && "$kneewear" run "$prefix/share/kneewear/rigs/amti/short.toml" --out out) > "$work/run.log" 2>&1 ||
  fail "installed run: $(tail -5 "$work/run.log")"
for f in summary.json evolution.csv wear_volume.png depth_area.png damage_map.png; do
  [ -s "$work/out/$f" ] || fail "installed run wrote no $f"
done
# The installed check draws its picture from the installed plotting script.
(cd "$work" && "$kneewear" check --out check) > "$work/check.log" 2>&1 || fail "installed check: $(tail -5 "$work/check.log")"
[ -s "$work/check/check.png" ] || fail "installed check drew no check.png"
echo "installed command: data under $prefix/share/kneewear, a run with figures, a check with its picture"
