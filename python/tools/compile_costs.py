#!/usr/bin/env python3
"""CPU seconds and peak memory of compiling translation units, one by one under /usr/bin/time,
from a build folder's compile_commands.json (the exact commands of the build, ccache left out).

    /usr/bin/python3 python/tools/compile_costs.py build [SUBSTRING ...] [--jobs 2]

Compiles every unit whose source path contains one of the substrings (default: python/), into
/dev/null, and prints one line per unit (user + sys seconds, max RSS in MB) and the totals.
CPU seconds barely depend on the machine's load; wall time does and is not printed.
"""
import argparse
import concurrent.futures
import json
import pathlib
import re
import subprocess


def measure(entry):
    command = re.sub(r"\s-o\s+\S+", " -o /dev/null", entry["command"])
    command = re.sub(r"^\S*ccache\s+", "", command)
    out = subprocess.run(["/usr/bin/time", "-f", "%U %S %M", "sh", "-c", command], cwd=entry["directory"],
                         capture_output=True, text=True)
    if out.returncode != 0:
        return entry["file"], None, out.stderr[-2000:]
    user, system, rss = out.stderr.strip().splitlines()[-1].split()
    return entry["file"], (float(user) + float(system), int(rss) / 1024), ""


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("build")
    parser.add_argument("match", nargs="*", default=["python/"])
    parser.add_argument("--jobs", type=int, default=2)
    args = parser.parse_args()
    entries = json.loads((pathlib.Path(args.build) / "compile_commands.json").read_text())
    chosen = [e for e in entries if any(m in e["file"] for m in args.match)]
    total_cpu, peak = 0.0, 0.0
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        for file, cost, error in pool.map(measure, chosen):
            name = file.split("/work/")[-1]
            if cost is None:
                print(f"FAILED {name}\n{error}")
                continue
            total_cpu += cost[0]
            peak = max(peak, cost[1])
            print(f"{cost[0]:7.1f} s {cost[1]:7.0f} MB  {name}", flush=True)
    print(f"{total_cpu:7.1f} s in all, {len(chosen)} units, largest {peak:.0f} MB")


if __name__ == "__main__":
    main()
