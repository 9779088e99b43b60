#!/usr/bin/python3
"""Measures a local sweep's throughput against its variants run one by one.

    /usr/bin/python3 scripts/sweep_throughput.py --kneewear build/bin/kneewear \
        --sweep rigs/amti/sweeps/wear_factor_monte_carlo.toml --out /tmp/throughput [--jobs 2]

Runs every variant of the sweep alone, one after another (`kneewear run`
with its overrides), twice: with the threads the sweep gives each variant
(processors / N) and with all processors; then the whole sweep with
`--jobs N`, on an otherwise idle machine. Prints the walls and the ratios
sweep / (sum of single runs / N) for both (the first measures the sweep's
own overhead; the second what it saves against running the variants one by
one). Commands are argument lists, never shell strings.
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
    threads = max(1, os.cpu_count() // a.jobs)
    singles = {threads: [], 0: []}
    for t, times in singles.items():
        for v in design["variants"]:
            args = [a.kneewear, "run", design["study"], "--out", os.path.join(a.out, "single", v["name"]),
                    "--overwrite", "--no-figures", "--threads", str(t)]
            for o in v["overrides"]:
                args += ["--set", o]
            times.append(timed(args))
    swept = timed([a.kneewear, "sweep", a.sweep, "--out", sweep_dir, "--jobs", str(a.jobs), "--no-figures"])
    report = {"variants": len(design["variants"]), "jobs": a.jobs, "sweep_s": round(swept, 2)}
    for t, times in singles.items():
        name = f"{t}_threads" if t else "all_processors"
        report[f"single_runs_{name}_s"] = round(sum(times), 2)
        report[f"ratio_to_single_runs_{name}"] = round(swept / (sum(times) / a.jobs), 3)
    print(json.dumps(report))
    return 0


if __name__ == "__main__":
    sys.exit(main())
