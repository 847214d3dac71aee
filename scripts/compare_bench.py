#!/usr/bin/env python3
"""Paired comparison of two Google Benchmark binaries (an old and a new build of a bench/ target).

Each round runs both binaries once, in alternating order, and takes the ratio new/old of each
benchmark's CPU time in that round. A machine whose speed drifts for minutes at a time moves
both halves of a round together, so the per-round ratios are steadier than either binary's
own times. Prints, per benchmark, both binaries' median and minimum CPU time in µs and the
ratios' median and quartiles; writes the same as JSON with --json.

Example (the QP benchmarks of two build trees, pinned to CPU 1):
  scripts/compare_bench.py --rounds 30 --filter 'ControllerWarm$' --cpu 1 \\
      old/bench/qp/servowalk_qp_bench build/bench/qp/servowalk_qp_bench
"""

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys

# Google Benchmark's time units, in microseconds.
UNIT_US = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}


class BenchError(Exception):
    """A binary that could not be run, or whose output is not a benchmark report."""


class OneLineErrors(argparse.ArgumentParser):
    """argparse with its errors on one line (no usage block), and exit status 2."""

    def error(self, message):
        self.exit(2, f"compare_bench: {message}\n")


def parse_arguments(argv):
    parser = OneLineErrors(description=__doc__.splitlines()[0])
    parser.add_argument("old", help="the baseline benchmark binary")
    parser.add_argument("new", help="the benchmark binary compared with it")
    parser.add_argument("--rounds", type=int, default=20, help="rounds (default 20)")
    parser.add_argument("--filter", default=".", help="--benchmark_filter regex (default .)")
    parser.add_argument("--min-time", type=float, default=0.3,
                        help="seconds of each benchmark per run (default 0.3)")
    parser.add_argument("--cpu", type=int, help="pin both binaries to this CPU with taskset")
    parser.add_argument("--json", help="also write the summary to this file")
    arguments = parser.parse_args(argv)
    if arguments.rounds < 1:
        parser.error(f"--rounds: {arguments.rounds} is not a positive count")
    if not arguments.min_time > 0.0:
        parser.error(f"--min-time: {arguments.min_time} is not a positive duration")
    for name in ("old", "new"):
        path = getattr(arguments, name)
        if not (os.path.isfile(path) and os.access(path, os.X_OK)):
            parser.error(f"{name}: {path}: not an executable file")
    if arguments.cpu is not None and shutil.which("taskset") is None:
        parser.error("--cpu: taskset is not installed (Debian's util-linux)")
    return arguments


def run_once(binary, arguments):
    """CPU µs of each benchmark that `binary` runs once under the filter."""
    command = [binary, f"--benchmark_filter={arguments.filter}",
               f"--benchmark_min_time={arguments.min_time}", "--benchmark_format=json"]
    if arguments.cpu is not None:
        command = ["taskset", "-c", str(arguments.cpu)] + command
    completed = subprocess.run(command, capture_output=True, text=True, check=False)
    if completed.returncode != 0:
        raise BenchError(f"{binary}: exit code {completed.returncode}")
    if not completed.stdout.strip():  # what Google Benchmark prints when nothing matches
        raise BenchError(f"{binary}: no benchmark matches the filter {arguments.filter!r}")
    try:
        report = json.loads(completed.stdout)
    except json.JSONDecodeError as error:
        raise BenchError(f"{binary}: output is not JSON ({error.msg})") from error
    times = {}
    for bench in report.get("benchmarks", []):
        if bench.get("run_type", "iteration") != "iteration":
            continue
        if bench.get("error_occurred"):
            raise BenchError(f"{binary}: {bench['name']}: {bench.get('error_message', 'error')}")
        unit = bench.get("time_unit", "ns")
        if unit not in UNIT_US:
            raise BenchError(f"{binary}: {bench['name']}: unknown time unit {unit}")
        times[bench["name"]] = bench["cpu_time"] * UNIT_US[unit]
    if not times:
        raise BenchError(f"{binary}: no benchmark matches the filter {arguments.filter!r}")
    return times


def quartiles(values):
    """The 25th, 50th and 75th percentiles (inclusive method; the value itself for one)."""
    if len(values) == 1:
        return values[0], values[0], values[0]
    q1, median, q3 = statistics.quantiles(values, n=4, method="inclusive")
    return q1, median, q3


def summarise(rounds):
    """Per benchmark that both binaries ran in every round: times and paired ratios."""
    names = set.intersection(*(set(sample[side]) for sample in rounds for side in ("old", "new")))
    summary = {}
    for name in sorted(names):
        old = [sample["old"][name] for sample in rounds]
        new = [sample["new"][name] for sample in rounds]
        ratios = [n / o for o, n in zip(old, new)]
        q1, median, q3 = quartiles(ratios)
        summary[name] = {
            "rounds": len(rounds),
            "old_median_us": statistics.median(old), "old_min_us": min(old),
            "new_median_us": statistics.median(new), "new_min_us": min(new),
            "ratio_median": median, "ratio_q1": q1, "ratio_q3": q3,
        }
    return summary


def main(argv):
    arguments = parse_arguments(argv)
    rounds = []
    try:
        for r in range(arguments.rounds):
            order = ("old", "new") if r % 2 == 0 else ("new", "old")
            sample = {}
            for side in order:
                sample[side] = run_once(getattr(arguments, side), arguments)
            rounds.append(sample)
    except BenchError as error:
        print(f"compare_bench: {error}", file=sys.stderr)
        return 1
    summary = summarise(rounds)
    if not summary:
        print("compare_bench: the two binaries share no benchmark", file=sys.stderr)
        return 1
    print(f"{'benchmark':40s} {'old med':>9s} {'old min':>9s} {'new med':>9s} {'new min':>9s}"
          f"  ratio med [q1, q3]")
    for name, s in summary.items():
        print(f"{name:40s} {s['old_median_us']:9.2f} {s['old_min_us']:9.2f} "
              f"{s['new_median_us']:9.2f} {s['new_min_us']:9.2f}  {s['ratio_median']:.4f} "
              f"[{s['ratio_q1']:.4f}, {s['ratio_q3']:.4f}]")
    if arguments.json:
        with open(arguments.json, "w", encoding="utf-8") as out:
            json.dump({"old": arguments.old, "new": arguments.new, "filter": arguments.filter,
                       "min_time_s": arguments.min_time, "cpu": arguments.cpu,
                       "benchmarks": summary}, out, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
