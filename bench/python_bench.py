#!/usr/bin/env python3
"""The workloads of the reference library timed from Python (call overhead included), each beside
the matching C++ Google Benchmark run in the same invocation (build/bench/riemlab_bench, one
subprocess per workload, just before the Python timing, so both see the same load).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_bench.py [--bench build/bench/riemlab_bench]
        [--repetitions 5] [--min-time 0.2] [--markdown]

Prints a table: the C++ median, the Python median per call, their ratio and difference, the
reference library's time (issue 14, measured on one machine) and the Python speed-up over it, and
whether the goal is met (batch workloads: Python within 2x of C++; small ones: within 20 us per
call), with the CPU model and the load average before and after. The data are the C++ benchmarks'
(the same distributions; the same points where the C++ side draws them from a seed the Python API
reproduces: Gaussian.sample, the toy example).
"""
import argparse
import json
import os
import pathlib
import platform
import statistics
import subprocess
import sys
import time

import numpy as np

import riemlab

HERE = pathlib.Path(__file__).resolve().parent
SEED = 20170101  # bench/bench_engine.cpp's kSeed
S2 = riemlab.S2
R1xS2 = riemlab.manifold("R1xS2")
R1xR3xS3 = riemlab.manifold("R1xR3xS3")  # time -> position and orientation (issue 23)


def uniform_points(n, rng):
    x = rng.standard_normal((n, 3))
    return x / np.linalg.norm(x, axis=1, keepdims=True)


def test_gaussian():  # bench_engine.cpp: test_gaussian()
    return riemlab.Gaussian(S2, S2.project([0.3, -0.5, 0.8]), [[0.09, 0.024], [0.024, 0.04]])


def r1xr3xs3_workloads():
    """The run-time manifold on a product no compile-time type names: MLE, conditioning on the
    time, EM and GMR. No C++ benchmark matches them yet (None): Python only."""
    rng = np.random.default_rng(SEED)
    a = rng.standard_normal((7, 7))
    q = riemlab.S3.project([0.9, 0.1, -0.3, 0.2])
    joint = riemlab.Gaussian(R1xR3xS3, np.r_[0.5, 0.1, -0.2, 0.3, q], 0.05 * (a @ a.T / 7 + 0.2 * np.eye(7)))
    x = joint.sample(1000, seed=SEED)
    t100 = np.linspace(-0.5, 1.5, 100)
    data = x[:400].copy()
    data[:, 0] = np.linspace(0, 2, 400)
    gmm = riemlab.GMM.fit(R1xR3xS3, data, 3, init="time")
    return [
        ("MLE, 1,000 points of R1xR3xS3", None, None, "small", lambda: riemlab.Gaussian.mle(R1xR3xS3, x)),
        ("conditioning on R1xR3xS3 (input: t), 100 inputs", None, None, "batch",
         lambda: joint.condition(0, t100)),
        ("EM, K = 3, R1xR3xS3, 400 points, time-based initialisation", None, None, "batch",
         lambda: riemlab.GMM.fit(R1xR3xS3, data, 3, init="time")),
        ("GMR, K = 3, R1xR3xS3 (input: t), 100 time steps", None, None, "batch",
         lambda: riemlab.Gmr(gmm, 0).predict(t100)),
    ]


def workloads():
    """(label, C++ benchmark or None, reference ms or None, kind, Python callable)."""
    rng = np.random.default_rng(SEED)
    g = test_gaussian()
    x = uniform_points(100_000, rng)
    base = S2.project([-0.6, 0.2, 0.5])
    v = rng.standard_normal((100_000, 2))
    samples = g.sample(1000, seed=SEED)  # the C++ benchmark's points exactly
    weights = rng.uniform(0.05, 1.0, 1000)
    a = riemlab.Gaussian(S2, S2.project([0.2, 0.3, 0.9]), [[0.05, 0.01], [0.01, 0.02]])
    b = riemlab.Gaussian(S2, S2.project([0.7, -0.2, 0.6]), [[0.03, -0.012], [-0.012, 0.06]])
    joint = riemlab.Gaussian(R1xS2, np.r_[0.5, S2.project([0.1, 0.6, 0.7])],
                             [[0.25, 0.06, -0.04], [0.06, 0.05, 0.004], [-0.04, 0.004, 0.03]])
    t100 = -0.5 + 2.0 * np.arange(100) / 99
    toy = riemlab.toy_example()
    data = toy["local_data"][0]
    gmm = toy["local_models"][0]
    steps = 2.0 * np.arange(100) / 99
    model = riemlab.TpGmm(toy["local_models"], 0)
    frames, times = toy["new_frames"], toy["times"]
    min_eig = riemlab.Regularization.min_eigenvalue(1e-6)
    shrinkage = riemlab.Regularization.shrinkage(1e-3)
    return [
        ("log-likelihood, S2 Gaussian, 100,000 points", "BM_Engine_S2_LogLikelihood100k_Batch/threads:1", 62,
         "batch", lambda: g.logpdf(x)),
        ("  the same, 2 threads", "BM_Engine_S2_LogLikelihood100k_Batch/threads:2", 62, "batch",
         lambda: g.logpdf(x, threads=2)),
        ("Log_g, 100,000 points of S2", "BM_Engine_S2_Log100k_Batch/threads:1", 48, "batch",
         lambda: S2.log(base, x)),
        ("  the same, 2 threads", "BM_Engine_S2_Log100k_Batch/threads:2", 48, "batch",
         lambda: S2.log(base, x, threads=2)),
        ("Exp_g, 100,000 tangent vectors of S2", "BM_Engine_S2_Exp100k_Batch/threads:1", 42, "batch",
         lambda: S2.exp(base, v)),
        ("  the same, 2 threads", "BM_Engine_S2_Exp100k_Batch/threads:2", 42, "batch",
         lambda: S2.exp(base, v, threads=2)),
        ("weighted MLE, 1,000 points of S2", "BM_Engine_S2_WeightedMle1000", 15, "small",
         lambda: riemlab.Gaussian.mle(S2, samples, weights)),
        ("product of 2 Gaussians on S2", "BM_Engine_S2_Product2", 2.6, "small",
         lambda: riemlab.product([a, b])),
        ("conditioning on R1xS2, 100 inputs", "BM_Engine_R1xS2_Condition100", 146, "batch",
         lambda: joint.condition(0, t100)),
        ("EM, K = 3, R1xS2, 4 x 100 points, the reference's settings",
         "BM_EmTimeBasedToConvergence_R1xS2_K3_400pts_ReferenceSettings", 279, "batch",
         lambda: riemlab.GMM.fit(R1xS2, data, 3, init="time", regularization=shrinkage, mle_tolerance=1e-4)),
        ("  the same, the toy example's settings", "BM_EmTimeBasedToConvergence_R1xS2_K3_400pts", None, "batch",
         lambda: riemlab.GMM.fit(R1xS2, data, 3, init="time", regularization=min_eig)),
        ("GMR, K = 3, 100 time steps", "BM_Gmr_R1xS2_K3_100steps", 701, "batch",
         lambda: riemlab.Gmr(gmm, 0).predict(steps)),
        ("TP-GMM reproduction, toy example, 2 frames x 100 steps", "BM_TpGmmReproduction_Toy_2frames_100steps",
         None, "batch", lambda: model.reproduce(frames, times)),
    ] + r1xr3xs3_workloads()


UNIT = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}


def cpp_time(bench, name, repetitions, min_time):
    """The median real time (s) of one C++ benchmark."""
    # Benchmarks timed with UseRealTime() carry the suffix /real_time.
    pattern = "^" + name + "(/real_time)?$"
    run = subprocess.run([str(bench), f"--benchmark_filter={pattern}", f"--benchmark_repetitions={repetitions}",
                          "--benchmark_report_aggregates_only=true", "--benchmark_format=json",
                          f"--benchmark_min_time={min_time}"], capture_output=True, text=True)
    if run.returncode != 0 or not run.stdout.strip():
        raise RuntimeError(f"{bench}: benchmark {name}: {run.stderr.strip() or 'no output'}")
    for b in json.loads(run.stdout)["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b["real_time"] * UNIT[b["time_unit"]]
    raise RuntimeError(f"{bench}: no median for {name} (is the benchmark there?)")


def python_time(call, repetitions, min_time):
    """The median wall time (s) per call over `repetitions` runs of at least `min_time` each."""
    call()  # warm up
    calls, start = 1, time.perf_counter()
    call()
    once = max(time.perf_counter() - start, 1e-7)
    calls = max(1, int(min_time / once))
    per_call = []
    for _ in range(repetitions):
        start = time.perf_counter()
        for _ in range(calls):
            call()
        per_call.append((time.perf_counter() - start) / calls)
    return statistics.median(per_call)


def cpu_model():
    try:
        for line in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
            if line.startswith("Model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def duration(s):
    if s >= 1e-3:
        return f"{s * 1e3:.3g} ms"
    return f"{s * 1e6:.3g} us"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bench", default=str(HERE.parent / "build/bench/riemlab_bench"))
    parser.add_argument("--repetitions", type=int, default=5)
    parser.add_argument("--min-time", type=float, default=0.2, help="seconds per repetition")
    parser.add_argument("--only", help="run the workloads whose label contains this text")
    args = parser.parse_args()

    load_before = os.getloadavg()
    rows = []
    for label, cpp_name, reference_ms, kind, call in workloads():
        if args.only and args.only not in label:
            continue
        cpp = cpp_time(args.bench, cpp_name, args.repetitions, args.min_time) if cpp_name else None
        py = python_time(call, args.repetitions, args.min_time)
        speedup = f"{reference_ms * 1e-3 / py:.0f}x" if reference_ms else ""
        reference = f"{reference_ms:g} ms" if reference_ms else ""
        if cpp is None:
            rows.append([label, "", duration(py), "", "", reference, speedup, "(no C++ benchmark)"])
        else:
            ratio, extra = py / cpp, py - cpp
            goal = ratio <= 2.0 if kind == "batch" else extra <= 20e-6
            rows.append([label, duration(cpp), duration(py), f"{ratio:.2f}", duration(extra) if extra >= 0
                         else "-" + duration(-extra), reference, speedup,
                         ("yes" if goal else "NO") + (" (<= 2x)" if kind == "batch" else " (<= 20 us)")])
        print(f"  {label}: C++ {duration(cpp) if cpp else '-'}, Python {duration(py)}", file=sys.stderr,
              flush=True)
    load_after = os.getloadavg()

    print(f"CPU: {cpu_model()}, {os.cpu_count()} logical CPUs; Python {platform.python_version()}, "
          f"numpy {np.__version__}")
    print(f"load average (1, 5, 15 min): before {', '.join(f'{x:.2f}' for x in load_before)}; "
          f"after {', '.join(f'{x:.2f}' for x in load_after)}")
    print(f"medians of {args.repetitions} repetitions of >= {args.min_time} s; C++: {args.bench} (real time)\n")
    header = ["workload", "C++", "Python", "ratio", "Python - C++", "reference (issue 14)",
              "Python vs reference", "goal"]
    print("| " + " | ".join(header) + " |")
    print("|" + "|".join(" --- " for _ in header) + "|")
    for row in rows:
        print("| " + " | ".join(row) + " |")


if __name__ == "__main__":
    main()
