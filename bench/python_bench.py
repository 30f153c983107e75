#!/usr/bin/env python3
"""Python against C++ on the same scoring calls, in one run (issue 12, "Speed").

Runs build/release/bench/core_bench (Google Benchmark, bench/core_bench.cpp) for the C++
figures, then times the same calls through the Python module: Hall B's wrist poses
(Engine defaults: spacing 1.0 m, 4 yaws, 1 thread) x its 8 changes in one batch, and
one pose per call. CPU time on both sides (Google Benchmark's default, Python's
process_time: the engine runs on the calling thread), medians of the repetitions.

  PYTHONPATH=build/release/python python3 bench/python_bench.py [--core-bench PATH]
"""

import argparse
import json
import pathlib
import statistics
import subprocess
import sys
import time

import deltaseek

ROOT = pathlib.Path(__file__).resolve().parents[1]


def cpp_figures(binary, repetitions):
    out = subprocess.run([str(binary), "--benchmark_format=json",
                          f"--benchmark_repetitions={repetitions}",
                          "--benchmark_report_aggregates_only=true"],
                         check=True, capture_output=True, text=True).stdout
    figures = {}
    for run in json.loads(out)["benchmarks"]:
        if run.get("aggregate_name") == "median":
            name = run["run_name"].split("/")[-1]
            figures[name] = run["us_per_pose"]
            figures[name + ".ms"] = run["cpu_time"]  # kMillisecond
    return figures


def median_seconds(call, repetitions, inner):
    times = []
    for _ in range(repetitions):
        start = time.process_time()
        for _ in range(inner):
            call()
        times.append((time.process_time() - start) / inner)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--core-bench", default=ROOT / "build/release/bench/core_bench")
    parser.add_argument("--repetitions", type=int, default=5)
    args = parser.parse_args()

    cpp = cpp_figures(args.core_bench, args.repetitions)

    engine = deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())
    wrist = engine.candidate_poses().wrist
    n = len(wrist)
    engine.score_changes(wrist)  # warm-up
    batch = median_seconds(lambda: engine.score_changes(wrist), args.repetitions, 20)
    single_poses = [wrist[i] for i in range(n)]  # (4, 4) C-contiguous views: no copy

    def one_by_one():
        for pose in single_poses:
            engine.score_changes(pose)

    single = median_seconds(one_by_one, args.repetitions, 1)
    batch_ms, single_us, in_batch_us = batch * 1e3, single / n * 1e6, batch / n * 1e6

    print(f"Hall B: {n} wrist poses x {len(engine.change_ids)} changes, 1 thread, "
          f"median of {args.repetitions}")
    print(f"{'':34s}{'C++':>12s}{'Python':>12s}{'Python/C++':>12s}")
    cpp_batch = cpp["BM_ScoreWristBatch.ms"]
    print(f"{'batch of all poses, ms':34s}{cpp_batch:12.3f}{batch_ms:12.3f}"
          f"{batch_ms / cpp_batch:12.3f}")
    cpp_single = cpp["BM_ScoreSinglePose"]
    print(f"{'single-pose call, us per pose':34s}{cpp_single:12.2f}{single_us:12.2f}"
          f"{single_us / cpp_single:12.3f}")
    cpp_in = cpp["BM_ScoreSinglePoseInBatch"]
    print(f"{'pose inside the batch, us':34s}{cpp_in:12.2f}{in_batch_us:12.2f}")
    print(f"{'single-call overhead, us':34s}{cpp_single - cpp_in:12.2f}"
          f"{single_us - in_batch_us:12.2f}   (target: C++ <= 5)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
