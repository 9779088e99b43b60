#!/usr/bin/env bash
# Issue 36, items 1-3: no code a user received runs without the user's word
# on the command line. A test plug-in creates $KNEEWEAR_TEST_MARKER when its
# code runs (tests/rigs/plugins/bad_plugins.cc), so "no marker" proves that
# nothing of it ran.
# Usage: plugin_consent.sh KNEEWEAR SOURCE_DIR WORK_DIR PLUGIN_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3 plugins=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
export KNEEWEAR_TEST_MARKER="$work/marker"
lib="$plugins/libtest_plugin_registers_nothing.so"
[ -f "$lib" ] || fail "no test plug-in at $lib"
sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$src/rigs/amti/default_waveforms.csv\"|" \
  "$src/rigs/amti/default.toml" > base.toml
{ echo "plugins = [\"$lib\"]"; cat base.toml; } > named.toml

# 2. A study, --set or a sweep naming a plug-in loads nothing without consent.
for cmd in check run; do
  expect_rc 2 "log_$cmd" "$kneewear" "$cmd" named.toml --out "out_$cmd"
  grep -q "field 'plugins' names the rig plug-in .*--allow-plugins" "log_$cmd" || fail "$cmd without consent: $(cat "log_$cmd")"
  [ ! -e marker ] || fail "$cmd ran the study's plug-in without consent"
done
expect_rc 2 log_set "$kneewear" check base.toml --set "plugins=[\"$lib\"]" --out out_set
grep -q -- "--allow-plugins" log_set || fail "--set plugins: $(cat log_set)"
[ ! -e marker ] || fail "--set plugins ran the plug-in without consent"
printf 'study = "base.toml"\nset = ["plugins=[\\"%s\\"]"]\n[[variables]]\nfield = "run.cycles_Mc"\nvalues = [0.1]\n' "$lib" > sweep.toml
expect_rc 2 log_sweep "$kneewear" sweep sweep.toml --out sw
grep -q -- "--allow-plugins" log_sweep || fail "sweep set plugins: $(cat log_sweep)"
[ ! -e marker ] && [ ! -e sw/variants ] || fail "the sweep ran a variant or the plug-in without consent"
# Consent: --allow-plugins (the plug-in runs, then is refused for registering no rig).
expect_rc 2 log_allowed "$kneewear" check named.toml --allow-plugins --out out_allowed
grep -q "registered no rig" log_allowed && [ -e marker ] || fail "--allow-plugins did not load it: $(cat log_allowed)"
rm -f marker
# ... and a library in a folder of KNEEWEAR_PLUGIN_PATH, named bare.
{ echo 'plugins = ["libtest_plugin_registers_nothing.so"]'; cat base.toml; } > bare.toml
expect_rc 2 log_path env KNEEWEAR_PLUGIN_PATH="$plugins" "$kneewear" check bare.toml --out out_path
grep -q "registered no rig" log_path && [ -e marker ] || fail "KNEEWEAR_PLUGIN_PATH: $(cat log_path)"
rm -f marker
# A sweep passes consent on to its variants.
expect_rc 1 log_sweep_allowed "$kneewear" sweep sweep.toml --out sw2 --allow-plugins --no-figures
grep -q "registered no rig" sw2/logs/v0001.log && [ -e marker ] || fail "sweep --allow-plugins: $(cat log_sweep_allowed)"
rm -f marker
# sweep --plugin: every variant loads it (issue 41), by its absolute path.
printf 'study = "base.toml"\n[[variables]]\nfield = "run.cycles_Mc"\nvalues = [0.1]\n' > plain_sweep.toml
(cd "$plugins" && expect_rc 1 "$work/log_sweep_plugin" "$kneewear" sweep "$work/plain_sweep.toml" --out "$work/sw3" \
   --plugin libtest_plugin_registers_nothing.so --no-figures) || exit 1
grep -q "$lib: registered no rig" sw3/logs/v0001.log && [ -e marker ] || fail "sweep --plugin: $(cat sw3/logs/v0001.log)"
rm -f marker
# A group-writable copy is refused before it is opened, even with consent.
mkdir -p shared && cp "$lib" shared/ && chmod g+w shared/libtest_plugin_registers_nothing.so
expect_rc 2 log_writable "$kneewear" rigs --plugin shared/libtest_plugin_registers_nothing.so
grep -q "writable by its group" log_writable && [ ! -e marker ] || fail "group-writable plug-in: $(cat log_writable)"

# 3. Failures inside a plug-in's entry points stay inside exit code 2, naming the file.
for kind in exits throws_int null_version; do
  expect_rc 2 "log_$kind" "$kneewear" rigs --plugin "$plugins/libtest_plugin_$kind.so"
  grep -q "libtest_plugin_$kind.so" "log_$kind" || fail "$kind: the message does not name the file: $(cat "log_$kind")"
done
grep -q "ended the program (exit) while it was being loaded" log_exits || fail "exit(): $(cat log_exits)"

# A run's fingerprint hashes the plug-in library of its rig (issue 41): a
# rebuilt plug-in may compute other physics, so a resume with it is refused.
cp "$plugins/libtest_plugin_alias.so" alias.so
expect_rc 0 log_alias "$kneewear" run "$src/rigs/amti/default.toml" --set rig=amti-alias --set run.cycles_Mc=0.02 \
  --plugin ./alias.so --out alias_run --no-figures
grep -q '"rig_plugin"' alias_run/summary.json || fail "the plug-in is not in the fingerprint: $(cat log_alias)"
expect_rc 0 log_alias_resume "$kneewear" run "$src/rigs/amti/default.toml" --set rig=amti-alias --set run.cycles_Mc=0.03 \
  --plugin ./alias.so --out alias_run --no-figures --resume
printf 'rebuilt' >> alias.so
expect_rc 2 log_alias_rebuilt "$kneewear" run "$src/rigs/amti/default.toml" --set rig=amti-alias --set run.cycles_Mc=0.04 \
  --plugin ./alias.so --out alias_run --no-figures --resume
grep -q "input_contents_fnv1a.rig_plugin" log_alias_rebuilt || fail "a rebuilt plug-in resumed: $(cat log_alias_rebuilt)"
# The plug-in's example study, given relative to the library, is listed beside it.
expect_rc 0 log_alias_rigs "$kneewear" rigs --plugin ./alias.so
grep -q "example: $work/alias_example.toml" log_alias_rigs || fail "the example study: $(cat log_alias_rigs)"
# bench cycle times a plug-in's knee station from its example study (issue 41).
sed -e 's|^rig = "amti"|rig = "amti-alias"|' base.toml > alias_example.toml
expect_rc 0 log_alias_bench "$kneewear" bench cycle --plugin ./alias.so --rig amti-alias --variant coarse --json --seconds 0.01
grep -q '"rig":"amti-alias"' log_alias_bench || fail "bench cycle of a plug-in's rig: $(cat log_alias_bench)"
expect_rc 2 log_bench_unknown "$kneewear" bench cycle --rig amti-alias --variant coarse --seconds 0.01
grep -q "is not a rig with an example study" log_bench_unknown || fail "$(cat log_bench_unknown)"

# 1. A model name with a line break cannot write study lines: refused, nothing written.
mkdir -p model/Geometry
cp "$src/meshes/default/femoral_component.stl" model/Geometry/fem.stl
cp "$src/meshes/default/insert_articular.stl" model/Geometry/ins.stl
cat > model/knee.osim <<XML
<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="m">
<BodySet><objects><Body name="femur_r"/><Body name="tibia_r"/></objects></BodySet>
<JointSet><objects><PinJoint name="knee_r"><socket_parent_frame>/bodyset/femur_r</socket_parent_frame>
<socket_child_frame>/bodyset/tibia_r</socket_child_frame></PinJoint></objects></JointSet>
<ForceSet><objects><Smith2018ArticularContactForce name="tf&#10;plugins = [&quot;$lib&quot;]&#10;#">
<socket_target_mesh>/contactgeometryset/insert</socket_target_mesh>
<socket_casting_mesh>/contactgeometryset/fem</socket_casting_mesh></Smith2018ArticularContactForce></objects></ForceSet>
<ContactGeometrySet><objects>
<Smith2018ContactMesh name="fem"><socket_frame>/bodyset/femur_r</socket_frame><mesh_file>fem.stl</mesh_file></Smith2018ContactMesh>
<Smith2018ContactMesh name="insert"><socket_frame>/bodyset/tibia_r</socket_frame><mesh_file>ins.stl</mesh_file>
<elastic_modulus>463000000</elastic_modulus><poissons_ratio>0.46</poissons_ratio></Smith2018ContactMesh>
</objects></ContactGeometrySet></Model></OpenSimDocument>
XML
expect_rc 2 log_import "$kneewear" import osim model/knee.osim --out model/study.toml
grep -q "has a name with a control character" log_import || fail "injection model: $(cat log_import)"
[ ! -e model/study.toml ] || fail "the injection model wrote a study"
echo "plug-in consent: studies, --set and sweeps load nothing unasked; plug-in failures exit 2 naming the file: ok"
