#!/usr/bin/python3
"""Plots a mission campaign's outcome over its targets' placements.

Usage: plot_campaign.py DIR

Reads DIR/table.csv (after --merge) or else the single shard's DIR/table-0-of-1.csv
(`servowalk campaign`, docs/scenario.md, Campaigns): each run's overrides give its
target's start (`target.polar=[range, bearing, height]` or `target.position=[x, y, z]`)
and its velocity (`target.motion.velocity=[vx, vy, vz]`). Writes DIR/placements.png: a top
view of the robot's start and every target's start, successes coloured by their time to
reach, failures as red crosses with their run index, moving targets with their 10 s path;
and a histogram of the successes' times to reach. Prints the file written and one line of
figures. Exit status 2, with one line on stderr naming the file, when the table is missing
or lacks a column.

Needs matplotlib and numpy: Debian's /usr/bin/python3 has them.
"""

import csv
import math
import re
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MOTION_DURATION_S = 10.0  # campaign_robustness.yaml's target.motion.duration


def fail(path, what):
    print(f"plot_campaign: {path}: {what}", file=sys.stderr)
    sys.exit(2)


def vector(overrides, key):
    """The numbers of `key=[a, b, c]` in a run's overrides, or None."""
    match = re.search(re.escape(key) + r"=\[([^\]]*)\]", overrides)
    return [float(v) for v in match.group(1).split(",")] if match else None


def placement(overrides):
    polar = vector(overrides, "target.polar")
    if polar:
        return polar[0] * math.cos(polar[1]), polar[0] * math.sin(polar[1])
    position = vector(overrides, "target.position")
    return (position[0], position[1]) if position else None


def read_table(directory):
    for name in ("table.csv", "table-0-of-1.csv"):
        path = directory / name
        if path.exists():
            break
    else:
        fail(directory / "table.csv", "missing (run the campaign, or --merge its shards)")
    with open(path, newline="") as file:
        rows = list(csv.DictReader(file))
    for column in ("index", "overrides", "success", "time_to_reach_s"):
        if rows and column not in rows[0]:
            fail(path, f"no column {column}")
    return rows


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        sys.exit(2)
    directory = Path(sys.argv[1])
    rows = read_table(directory)
    figure, (top, histogram) = plt.subplots(1, 2, figsize=(13, 6), width_ratios=[3, 2])
    reached, times = [], []
    failures = []
    for row in rows:
        xy = placement(row["overrides"])
        if xy is None:
            continue
        velocity = vector(row["overrides"], "target.motion.velocity")
        if velocity and (velocity[0] or velocity[1]):
            top.plot([xy[0], xy[0] + MOTION_DURATION_S * velocity[0]],
                     [xy[1], xy[1] + MOTION_DURATION_S * velocity[1]], color="0.7", lw=0.8)
        if row["success"] == "true" and row["time_to_reach_s"]:
            reached.append(xy)
            times.append(float(row["time_to_reach_s"]))
        else:
            failures.append((xy, row["index"]))
    if reached:
        scatter = top.scatter([p[0] for p in reached], [p[1] for p in reached], c=times,
                              cmap="viridis", s=28, label="reached")
        figure.colorbar(scatter, ax=top, label="time to reach (s)")
    for (x, y), index in failures:
        top.plot(x, y, "rx", ms=9, mew=2)
        top.annotate(index, (x, y), textcoords="offset points", xytext=(5, 5), color="r")
    top.plot([0.0], [0.0], marker=(3, 0, -90), ms=14, color="k", label="robot's start (facing +x)")
    top.set_aspect("equal")
    top.set_xlabel("x (m)")
    top.set_ylabel("y (m)")
    top.grid(alpha=0.3)
    top.set_title(f"{len(reached)} of {len(rows)} reached; failures: red crosses, "
                  "moving targets: their path")
    top.legend(loc="lower left", fontsize=8)
    if times:
        histogram.hist(times, bins=20, color="tab:blue")
    histogram.set_xlabel("time to reach (s)")
    histogram.set_ylabel("runs")
    histogram.set_title("successes' time to reach")
    figure.tight_layout()
    out = directory / "placements.png"
    figure.savefig(out, dpi=110)
    print(out)
    times.sort()
    if times:
        print(f"reached {len(times)}/{len(rows)}; time to reach median {times[len(times) // 2]:.1f} s,"
              f" 90th percentile {times[int(0.9 * (len(times) - 1))]:.1f} s, max {times[-1]:.1f} s")


if __name__ == "__main__":
    main()
