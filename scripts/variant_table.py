#!/usr/bin/python3
"""Runs the solver's test family (issue 13) and prints its table.

Every named implant variant (`kneewear mesh implant --variant`), on both
knee stations, with the default and the in-vivo-like waveforms, at the
default numerical settings and at each of the settings below, a full
`kneewear run` each. Prints one Markdown row per run: simulations, wall time,
total wear, and the error of a run that stopped. Where the default variant
ran at the same station, waveforms and settings (in this invocation), a row
also gives its cost against the default's, per simulation and per run (the
issue's goal: within 2x per simulation at equal element count; the coarse
and fine inserts have other element counts).

    /usr/bin/python3 scripts/variant_table.py --kneewear build/bin/kneewear \
        --out /tmp/variants [--quick] [--variants flat-on-flat,coarse] [--threads 1] \
        [--settings 12fr 0.25Mcfixed] [--repeat 3]

--quick runs only the default settings (50 frames, 0.5 % variable).
--repeat N runs each study N times and reports the least wall time (the
results are the same each time; the VM's steal is not); a variant's runs
then alternate with the default implant's at the same station, waveforms
and settings, and its ratio columns are against those, so that a slow
minute of the machine does not land on one side only. Each run's folder
stays in --out. Commands are argument lists, never shell
strings.
"""
import argparse
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(HERE)
VARIANTS = ["default", "flat-on-flat", "low-conformity", "j-curve", "asymmetric", "coarse", "fine"]
RIGS = ["amti", "iso14243"]
WAVEFORMS = ["default_waveforms.csv", "invivo_like_waveforms.csv"]
# (label, --set overrides): the default first, then one change each.
SETTINGS = [
    ("50 fr, 0.5 %", []),
    ("12 fr", ["run.frames_per_cycle=12"]),
    ("25 fr", ["run.frames_per_cycle=25"]),
    ("100 fr", ["run.frames_per_cycle=100"]),
    ("0.25 %", ["evolution.threshold_percent=0.25"]),
    ("1 %", ["evolution.threshold_percent=1"]),
    ("0.25 Mc fixed", ["evolution.method=fixed", "evolution.interval_Mc=0.25"]),
]


def tag(label):
    """A setting's label as it appears in folder names ("50 fr, 0.5 %" -> "50fr,0.5pc")."""
    return label.replace(" ", "").replace("%", "pc")


def run(kneewear, study, out, overrides, threads):
    args = [kneewear, "run", study, "--out", out, "--overwrite", "--no-figures", "--threads", str(threads)]
    for o in overrides:
        args += ["--set", o]
    start = time.monotonic()
    p = subprocess.run(args, capture_output=True, text=True)
    seconds = time.monotonic() - start
    summary_path = os.path.join(out, "summary.json")
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
    error = ""
    if p.returncode != 0:
        lines = [l for l in p.stderr.splitlines() if "error" in l]
        error = (lines[-1] if lines else p.stderr.strip()[-300:])[:300]
    return summary, seconds, error


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kneewear", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--rigs", default=",".join(RIGS))
    parser.add_argument("--waveforms", default=",".join(WAVEFORMS))
    parser.add_argument("--threads", type=int, default=0, help="per run (0: one per processor)")
    parser.add_argument("--repeat", type=int, default=1, help="runs per study; the least wall time is reported")
    parser.add_argument("--settings", nargs="+", help="only these settings, by folder tag: " + " ".join(tag(l) for l, _ in SETTINGS))
    a = parser.parse_args()
    if a.repeat < 1:
        parser.error(f"--repeat: {a.repeat}; expected a whole number of runs, 1 or more")
    os.makedirs(a.out, exist_ok=True)
    settings = SETTINGS[:1] if a.quick else SETTINGS
    if a.settings:
        wanted = a.settings
        unknown = [w for w in wanted if w not in [tag(l) for l, _ in SETTINGS]]
        if unknown:
            parser.error(f"--settings: unknown {unknown}; expected some of {[tag(l) for l, _ in SETTINGS]}")
        settings = [(l, o) for l, o in SETTINGS if tag(l) in wanted]
    print("| variant | station | waveforms | settings | complete | simulations | wall (s) | s/simulation "
          "| x default a simulation | x default a run | wear (mm^3) | stopped because |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    failures = 0
    defaults = {}  # (rig, waveforms, label) -> the default variant's (s/simulation, wall s)

    def make_implant(variant):
        meshes = os.path.join(a.out, "meshes", variant)
        subprocess.run([a.kneewear, "mesh", "implant", "--variant", variant, "--out", meshes, "--overwrite"], check=True,
                       capture_output=True)
        return [f"implant.femoral={meshes}/femoral_component.stl", f"implant.insert={meshes}/insert_articular.stl",
                f"implant.backing={meshes}/insert_backing.stl"]

    paired = a.repeat > 1
    default_implant = make_implant("default") if paired else None
    for variant in a.variants.split(","):
        implant = make_implant(variant)
        for rig in a.rigs.split(","):
            study = os.path.join(SOURCE, "rigs", rig, "default.toml")
            for waveforms in a.waveforms.split(","):
                wave = [f"waveforms.file={os.path.join(SOURCE, 'rigs', rig, waveforms)}"]
                for label, overrides in settings:
                    name = "_".join([variant, rig, waveforms.split("_")[0], tag(label)])
                    attempts, paired_defaults = [], []
                    for _ in range(a.repeat):
                        if paired and variant != "default":
                            paired_defaults.append(run(a.kneewear, study, os.path.join(a.out, name + "_paired_default"),
                                                       default_implant + wave + overrides, a.threads))
                        attempts.append(run(a.kneewear, study, os.path.join(a.out, name), implant + wave + overrides,
                                            a.threads))
                    summary, _, error = attempts[-1]
                    seconds = min(seconds for _, seconds, _ in attempts)
                    if paired_defaults and paired_defaults[-1][0].get("complete"):
                        default_seconds = min(seconds for _, seconds, _ in paired_defaults)
                        defaults[(rig, waveforms, label)] = (
                            default_seconds / paired_defaults[-1][0]["simulations"], default_seconds)
                    complete = bool(summary.get("complete")) and not error
                    failures += not complete
                    sims = summary.get("simulations", 0)
                    wear = summary.get("total", {}).get("wear_volume_mm3", float("nan"))
                    per = seconds / sims if sims else float("nan")
                    if variant == "default" and complete:
                        defaults[(rig, waveforms, label)] = (per, seconds)
                    base = defaults.get((rig, waveforms, label))
                    ratios = f"{per / base[0]:.2f} | {seconds / base[1]:.2f}" if base and complete else " | "
                    print(f"| {variant} | {rig} | {waveforms.split('_')[0]} | {label} | {'yes' if complete else 'NO'} "
                          f"| {sims} | {seconds:.1f} | {per:.2f} | {ratios} | {wear:.2f} | {error} |", flush=True)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
