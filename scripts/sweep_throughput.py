#!/usr/bin/python3
"""Measures a local sweep's throughput against its variants run one by one.

    /usr/bin/python3 scripts/sweep_throughput.py --kneewear build/bin/kneewear \
        --sweep rigs/amti/sweeps/wear_factor_monte_carlo.toml --out /tmp/throughput [--jobs 2]

Runs every variant of the sweep alone (`kneewear run` with its overrides, all
processors, one after another), then the whole sweep with `--jobs N`, on an
otherwise idle machine, and prints both walls and the ratio
sweep / (sum of single runs / N). Commands are argument lists, never shell
strings.
"""
import argparse
import json
import os
import subprocess
import sys
import time


def timed(args):
    start = time.monotonic()
    subprocess.run(args, check=True, capture_output=True)
    return time.monotonic() - start


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kneewear", required=True)
    parser.add_argument("--sweep", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--jobs", type=int, default=2)
    a = parser.parse_args()
    sweep_dir = os.path.join(a.out, "sweep")
    # --slurm --dry-run expands the design into sweep.json without running anything.
    subprocess.run([a.kneewear, "sweep", a.sweep, "--out", sweep_dir, "--slurm", "--dry-run"], check=True,
                   capture_output=True)
    design = json.load(open(os.path.join(sweep_dir, "sweep.json")))
    singles = []
    for v in design["variants"]:
        args = [a.kneewear, "run", design["study"], "--out", os.path.join(a.out, "single", v["name"]), "--overwrite",
                "--no-figures"]
        for o in v["overrides"]:
            args += ["--set", o]
        singles.append(timed(args))
    swept = timed([a.kneewear, "sweep", a.sweep, "--out", sweep_dir, "--jobs", str(a.jobs), "--no-figures"])
    ideal = sum(singles) / a.jobs
    print(json.dumps({"variants": len(singles), "single_runs_s": round(sum(singles), 2),
                      "sweep_s": round(swept, 2), "jobs": a.jobs, "ratio_to_ideal": round(swept / ideal, 3)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
