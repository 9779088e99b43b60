#!/usr/bin/env bash
# Outside projects against the installed package alone: `cmake --install`
# into a fresh prefix, then, each copied out of the install's
# share/kneewear/examples (with its README) and configured in Release with
# only that prefix:
# - examples/sphere_on_layer: built and run (its force against the closed form);
# - examples/out_of_tree_rig: a pin-on-disc rig as a plug-in, listed by the
#   installed `kneewear rigs --plugin`, run by `kneewear run --plugin` (its
#   wear volume against Archard's closed form), and run through the library
#   by its own program.
# The installed package files must not name the source or build tree.
# Usage: consumer.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -uo pipefail
src=$1 build=$2 work=$3
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*"; exit 1; }
prefix="$work/prefix"
cmake --install "$build" --prefix "$prefix" > "$work/install.log" 2>&1 || fail "install: $(tail -5 "$work/install.log")"
if grep -rl -e "$(realpath "$src")" -e "$(realpath "$build")" "$prefix/lib/cmake" > "$work/leaks" 2>/dev/null; then
  fail "installed package files name the source or build tree: $(cat "$work/leaks")"
fi
examples="$prefix/share/kneewear/examples"
[ -s "$examples/README.md" ] || fail "the install ships no examples/README.md"
[ -s "$prefix/share/kneewear/rigs/README.md" ] || fail "the install ships no rigs/README.md"
cp -r "$examples/sphere_on_layer" "$work/project"  # out of the install, as a user's would be
cmake -S "$work/project" -B "$work/project-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  > "$work/configure.log" 2>&1 || fail "configure: $(tail -20 "$work/configure.log")"
cmake --build "$work/project-build" -j2 > "$work/build.log" 2>&1 || fail "build: $(tail -30 "$work/build.log")"
grep -q -- "-DNDEBUG" "$work/project-build/CMakeFiles/sphere_on_layer.dir/flags.make" ||
  fail "the Release build did not define NDEBUG, so it does not test the -UNDEBUG guard"
"$work/project-build/sphere_on_layer" || fail "the example's force is off the closed form"

rig="$work/rig"
cp -r "$examples/out_of_tree_rig" "$rig"
cmake -S "$rig" -B "$rig/build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release > "$work/rig-configure.log" 2>&1 ||
  fail "rig configure: $(tail -20 "$work/rig-configure.log")"
cmake --build "$rig/build" -j2 > "$work/rig-build.log" 2>&1 || fail "rig build: $(tail -30 "$work/rig-build.log")"
kneewear="$prefix/bin/kneewear"
"$kneewear" rigs --plugin "$rig/build/libpin_on_disc.so" > "$work/rigs.log" 2>&1 || fail "rigs --plugin: $(cat "$work/rigs.log")"
grep -q "^pin-on-disc " "$work/rigs.log" || fail "kneewear rigs does not list the plug-in's rig: $(cat "$work/rigs.log")"
(cd "$work" && KNEEWEAR_PLUGIN_PATH="$rig/build" "$kneewear" run "$rig/pin_on_disc.toml" --plugin libpin_on_disc.so --out pod) \
  > "$work/pod.log" 2>&1 || fail "kneewear run with the plug-in: $(tail -5 "$work/pod.log")"
for f in summary.json evolution.csv insert.pvd simulation_001.sto simulation_001_insert.vtp wear_volume.png; do
  [ -s "$work/pod/$f" ] || fail "the plug-in's run wrote no $f"
done
# Archard: V = k N F 2 pi rbar, rbar = r_c (1 + a^2 / (24 r_c^2)) (pin_on_disc.h), k in mm^3/(N m), r in m.
/usr/bin/python3 - "$work/pod/summary.json" <<'PY' || fail "the plug-in's wear volume is off Archard's law"
import json, math, sys
s = json.load(open(sys.argv[1]))
k, N, F, rc, a = 2.59e-7, 1e6, 100.0, 0.020, 0.006
expected = k * N * F * 2 * math.pi * rc * (1 + a * a / (24 * rc * rc))
got = s["total"]["wear_volume_mm3"]
print(f"pin on disc through kneewear run: {got:.6f} mm^3, Archard {expected:.6f} mm^3, ratio {got / expected:.6f}")
assert abs(got / expected - 1) < 1e-3 and s["complete"]
PY
"$rig/build/pin_on_disc_archard" "$rig/pin_on_disc.toml" "$work/pod_library" > "$work/pod_library.log" 2>&1 ||
  fail "the library program: $(tail -5 "$work/pod_library.log")"
for f in summary.json evolution.csv simulation_001_insert.vtp damage_map.png; do
  [ -s "$work/pod_library/$f" ] || fail "the library pipeline wrote no $f"
done
# The main job from the installed command alone, relocated: the prefix
# copied elsewhere, `kneewear run` with no study from another folder reads
# the default study, meshes and waveforms from the copy's share/kneewear
# (no data path compiled in), and the libraries beside it ($ORIGIN rpath).
cp -a "$prefix" "$work/relocated"
mkdir -p "$work/anywhere"
(cd "$work/anywhere" && "$work/relocated/bin/kneewear" run --out default --no-figures) > "$work/default.log" 2>&1 ||
  fail "the relocated command's default run: $(tail -5 "$work/default.log")"
/usr/bin/python3 - "$work/anywhere/default/summary.json" "$work/relocated/share/kneewear" <<'PY' || fail "the default run did not use the relocated data"
import json, sys
s, data = json.load(open(sys.argv[1])), sys.argv[2]
study = s["fingerprint"]["study"]
for path in (study["implant"]["femoral"], study["implant"]["insert"], study["waveforms"]["file"]):
    assert path.startswith(data + "/"), (path, data)
assert s["complete"] and s["cycles"] == 5e6, s["cycles"]
print(f"relocated default run: {s['total']['wear_volume_mm3']:.1f} mm^3 wear in {s['simulations']} simulations")
PY
# A library that is not a plug-in, and a missing one: clear errors, exit 2.
"$kneewear" rigs --plugin "$prefix/lib/libkneewear.so" > "$work/notplugin.log" 2>&1
[ $? -eq 2 ] && grep -q "not a kneewear rig plug-in" "$work/notplugin.log" || fail "non-plug-in library: $(cat "$work/notplugin.log")"
"$kneewear" rigs --plugin libnothing.so > "$work/missing.log" 2>&1
[ $? -eq 2 ] && grep -q "rig plug-in not found" "$work/missing.log" || fail "missing plug-in: $(cat "$work/missing.log")"
echo "outside projects: the snippet and a plug-in rig, configured, built in Release and run against the installed package"
