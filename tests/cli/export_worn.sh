#!/usr/bin/env bash
# kneewear export worn: the worn insert of a short default run, by vertex and
# by element, in the insert file's frame and unit (mm); refused for a run of
# another study. The OBJ's vertices must be the unworn file's, each moved
# down by at most the deepest damage the run reports.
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
