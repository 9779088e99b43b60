#!/usr/bin/env bash
# `kneewear calibrate wear` end to end on rigs/pin_on_plate's example: the
# fit finds the constants the example's volumes were made from within 3 SE;
# its [wear] section, pasted into a study, predicts the fit's own volume for a
# test; and both cross-shear law families run on both knee stations.
# Usage: calibrate.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -euo pipefail
kneewear=$1 source=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
pin=$source/rigs/pin_on_plate

"$kneewear" calibrate wear "$pin/calibration_example.toml" --out archard.toml > archard.txt
sed -e 's/^law = "archard-cross-shear"/law = "area-cross-shear"/' "$pin/calibration_example.toml" > area_calibration.toml
sed -i "s|^base = \"default.toml\"|base = \"$pin/default.toml\"|" area_calibration.toml
"$kneewear" calibrate wear area_calibration.toml --out area.toml > area.txt

python3 - archard.toml archard.txt <<'PY'
import re, sys
fit = {k: (float(v), float(se)) for k, v, se in re.findall(r"^(\w+) = (\S+)\s+# \+- (\S+)", open(sys.argv[1]).read(), re.M)}
for key, truth in [("factor_at_zero_mm3_per_Nm", 0.8e-7), ("factor_slope_mm3_per_Nm", 8.0e-7)]:
    value, se = fit[key]
    assert abs(value - truth) < 3 * se, (key, value, se, truth)
rows = [l.split() for l in open(sys.argv[2]) if l.startswith("rectangle 25 x 10 mm")]
open("predicted_25x10.txt", "w").write(rows[0][-2])
PY

# The section in a study: BASE without its [wear] tables, plus the fit's
# [wear] (creep as given), with the base's relative paths made absolute.
study() {  # study BASE LAW_FILE CREEP OUT
    python3 - "$@" <<'PY'
import os, re, sys
base, law, creep, out = sys.argv[1:]
text = open(base).read()
text = re.sub(r"(?ms)^\[wear(\.[^\]]*)?\]\n.*?(?=^\[(?!wear)|\Z)", "", text)
folder = os.path.dirname(base)
text = re.sub(r'(?m)^(femoral|insert|backing|file) = "([^/"][^"]*)"',
              lambda m: f'{m.group(1)} = "{os.path.join(folder, m.group(2))}"', text)
section = open(law).read().replace("[wear]\n", f"[wear]\ncreep = {creep}\n", 1)
open(out, "w").write(text + "\n" + section)
PY
}
study "$pin/default.toml" archard.toml false pin_fitted.toml
"$kneewear" run pin_fitted.toml --out pin_run --no-figures --set run.cycles_Mc=0.7142857142857143 \
    --set 'evolution.method="none"' > /dev/null
python3 - pin_run/summary.json predicted_25x10.txt <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
predicted = float(open(sys.argv[2]).read())
assert s["wear_law"] == "archard-cross-shear", s["wear_law"]
assert abs(s["total"]["wear_volume_mm3"] / predicted - 1) < 1e-3, (s["total"]["wear_volume_mm3"], predicted)
assert abs(s["total"]["cross_shear"] - 10 / 35) < 1e-9, s["total"]["cross_shear"]
PY

# Both law families on both knee stations: complete, wearing, a CS per condyle.
for law in archard area; do
    for rig in amti iso14243; do
        study "$source/rigs/$rig/default.toml" $law.toml true knee_${law}_$rig.toml
        "$kneewear" run knee_${law}_$rig.toml --out knee_${law}_$rig --no-figures --set run.cycles_Mc=0.1 \
            --set 'evolution.method="none"' --set run.frames_per_cycle=25 > /dev/null
        python3 - knee_${law}_$rig/summary.json <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
assert s["complete"] and s["total"]["wear_volume_mm3"] > 0, s
for region in ("medial", "lateral"):
    assert 0 < s[region]["cross_shear"] < 0.5, (region, s[region])
PY
    done
done
echo "calibrate: constants within 3 SE, the fitted study reproduces the fit, both laws on both stations: ok"
