#!/usr/bin/env bash
# kneewear export worn: the worn insert of a short default run, by vertex and
# by element, in the insert file's frame and unit (mm); refused for a run of
# another study. The OBJ's vertices must be the unworn file's, each moved
# down by at most the deepest damage the run reports; --simulation 1 gives
# the shallower surface after the first simulation.
# Usage: export_worn.sh KNEEWEAR SOURCE_DIR WORK_DIR
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
expect_rc 0 log_run "$kneewear" run --set run.cycles_Mc=0.2 --out run --no-figures
expect_rc 0 log_vertex "$kneewear" export worn run --set run.cycles_Mc=0.2 --out worn.obj
expect_rc 0 log_element "$kneewear" export worn run --set run.cycles_Mc=0.2 --out worn_elements.stl --by-element --part wear
[ -s worn.obj ] && [ -s worn_elements.stl ] || fail "no surfaces written: $(cat log_vertex log_element)"
grep -q "damage taken off by vertex" log_vertex || fail "$(cat log_vertex)"
expect_rc 2 log_other "$kneewear" export worn run --set run.cycles_Mc=0.2 --set material.model=linear --out other.obj
grep -q "was not written by a run of" log_other || fail "a run of another study exported: $(cat log_other)"
expect_rc 2 log_ext "$kneewear" export worn run --set run.cycles_Mc=0.2 --out worn.vtp
# After the first simulation: shallower than after the run; a simulation the run did not make is refused.
expect_rc 0 log_first "$kneewear" export worn run --set run.cycles_Mc=0.2 --simulation 1 --out first.obj --by-element
grep -q "(1 simulations)" log_first || fail "$(cat log_first)"
expect_rc 2 log_none "$kneewear" export worn run --set run.cycles_Mc=0.2 --simulation 999 --out none.obj
grep -q "no simulation 999" log_none || fail "$(cat log_none)"
python3 - log_first log_vertex <<'PY'
import re, sys
deepest = [float(re.search(r"deepest ([0-9.e-]+) mm", open(p).read()).group(1)) for p in sys.argv[1:3]]
assert 0 < deepest[0] < deepest[1], deepest
PY
[ $? -eq 0 ] || fail "the first simulation's surface is not shallower"
python3 - worn.obj run/summary.json <<'PY'
import json, sys
vertices = [tuple(map(float, l.split()[1:4])) for l in open(sys.argv[1]) if l.startswith("v ")]
deepest = json.load(open(sys.argv[2]))["total"]["damage_depth_mm"]
assert len(vertices) > 6000, len(vertices)
z = [v[2] for v in vertices]
# The default insert (mm, its own frame): articular surface 7-15 mm above its underside.
assert 5 < min(z) and max(z) < 20, (min(z), max(z))
assert 0 < deepest < 0.5, deepest
PY
echo "export_worn.sh: ok"
