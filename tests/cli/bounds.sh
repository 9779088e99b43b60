#!/usr/bin/env bash
# Issue 36, items 10-14 and 19-21 through the command: every failure stays
# inside exit codes 0/1/2 (no abort, no hang, no bad_alloc), bounded
# messages, and impossible inputs refused before work starts.
# Usage: bounds.sh KNEEWEAR SOURCE_DIR WORK_DIR
set -uo pipefail
kneewear=$1 src=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"
sed -e "s|\"../../meshes/|\"$src/meshes/|" -e "s|\"default_waveforms.csv\"|\"$src/rigs/amti/default_waveforms.csv\"|" \
    -e 's/^method = "variable"/method = "none"/' -e 's/^cycles_Mc = 5.0/cycles_Mc = 0.1/' \
    -e 's/^frames_per_cycle = 50/frames_per_cycle = 8/' "$src/rigs/amti/default.toml" > base.toml

# 10. A grid of 2^20 variants: refused naming the count (was an abort, 134).
{ echo 'study = "base.toml"'; for k in $(seq 20); do printf '[[variables]]\nfield = "station.f%d"\nvalues = [1, 2]\n' "$k"; done; } > grid.toml
expect_rc 2 log_grid "$kneewear" sweep grid.toml --out grid
grep -q "make 1048576 variants" log_grid || fail "grid: $(cat log_grid)"
# 12. A creep constant far outside UHMWPE's: input error, not an empty folder.
expect_rc 2 log_c1 "$kneewear" run base.toml --set creep.c1_per_MPa=1.0 --out c1
grep -q "creep.c1_per_MPa' = 1 is outside \[-0.01, 0.01\]" log_c1 || fail "c1: $(cat log_c1)"
# 13. A 20 MB value: the message stays short.
/usr/bin/python3 -c "open('rig.toml','w').write('rig = \"' + 'r' * 2_000_000 + '\"\n' + open('base.toml').read().replace('rig = ', '# rig = ', 1))"
expect_rc 2 log_rig "$kneewear" check rig.toml --out rig
[ "$(wc -c < log_rig)" -lt 5000 ] || fail "a 2 MB rig value was echoed: $(wc -c < log_rig) bytes"
# 14. A FIFO as the waveform file: refused at once by run and check, not read forever.
mkfifo waves.fifo
sed -e "s|\"$src/rigs/amti/default_waveforms.csv\"|\"$work/waves.fifo\"|" base.toml > fifo.toml
for cmd in run check; do
  expect_rc 2 "log_fifo_$cmd" "$kneewear" "$cmd" fifo.toml --out "fifo_$cmd" --no-figures
  grep -q "waves.fifo, which is not a regular file" "log_fifo_$cmd" || fail "FIFO ($cmd): $(cat "log_fifo_$cmd")"
done
# ... and a loop of symbolic links is named as such.
ln -s loop_b loop_a && ln -s loop_a loop_b
sed -e "s|\"$src/rigs/amti/default_waveforms.csv\"|\"$work/loop_a\"|" base.toml > loop.toml
expect_rc 2 log_loop "$kneewear" check loop.toml --out loop --no-figures
grep -q "cannot be resolved: Too many levels of symbolic links" log_loop || fail "symlink loop: $(cat log_loop)"
# 19. Fixed steps of 1e-9 Mc: refused (5e7 simulations), not a 115-day ETA.
expect_rc 2 log_tiny "$kneewear" run base.toml --set evolution.method=fixed --set evolution.interval_Mc=1e-9 --out tiny
grep -q "makes 1e+08 simulations" log_tiny || fail "tiny steps: $(cat log_tiny)"
# 21. --slurm --dry-run prints its arguments quoted for a shell.
printf 'study = "base.toml"\n[[variables]]\nfield = "wear.factor_mm3_per_Nm"\nvalues = [1e-7]\n' > one.toml
expect_rc 0 log_dry "$kneewear" sweep one.toml --out 'x$(touch PWNED)' --slurm --dry-run
grep -q -- "'--chdir=.*x\$(touch PWNED)'" log_dry || fail "dry-run quoting: $(cat log_dry)"
line=$(grep "array tasks:" log_dry | sed 's/.*array tasks://')
eval "set -- $line"  # what pasting the line into a shell does
[ ! -e PWNED ] || fail "the printed sbatch line runs a command"
# 21. A femoral component wound inside out is named as such.
/usr/bin/python3 - "$src/meshes/default/femoral_component.stl" inside_out.stl <<'PY'
import struct, sys
data = open(sys.argv[1], "rb").read()
n = struct.unpack_from("<I", data, 80)[0]
out = bytearray(data[:84])
for i in range(n):
    f = struct.unpack_from("<12fH", data, 84 + 50 * i)
    normal, a, b, c = f[0:3], f[3:6], f[6:9], f[9:12]
    out += struct.pack("<12fH", *[-x for x in normal], *a, *c, *b, f[12])
open(sys.argv[2], "wb").write(bytes(out))
PY
sed -e "s|\"$src/meshes/default/femoral_component.stl\"|\"$work/inside_out.stl\"|" base.toml > inside_out.toml
expect_rc 2 log_inside_out "$kneewear" check inside_out.toml --out inside_out --no-figures
grep -q "inside_out.stl: normals point away from the insert" log_inside_out || fail "inside-out femur: $(cat log_inside_out)"
echo "bounds: designs, law constants, long values, FIFOs, link loops, tiny steps, quoting: ok"
