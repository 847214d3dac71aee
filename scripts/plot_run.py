#!/usr/bin/python3
"""Plots the outputs of `servowalk run SCENARIO --out DIR` into DIR/plots/*.png.

Usage: plot_run.py DIR [--only NAME ...]

Reads DIR/log.csv (one row per control tick, an empty field is no value) and
DIR/summary.json (docs/scenario.md, Outputs), and writes:
- com_zmp.png, task_errors.png: every run;
- footsteps.png, velocity.png: walking runs (the summary has a walk, or a foot
  reference moved more than 1 cm);
- image_plane.png, visual_errors.png: visual-servoing runs (log.csv has gaze_u);
- coupling.png: coupled walks (log.csv has coupling_t_x).
Prints the path of each file written. Exit status 2, with one line on stderr
naming the file, when DIR/log.csv or DIR/summary.json is missing or unreadable
or lacks a column a plot needs.

Needs matplotlib and numpy: Debian's /usr/bin/python3 has them.
"""

import argparse
import csv
import json
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import matplotlib

matplotlib.use("Agg")

import numpy as np  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.patches import Patch, Polygon  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

FIGURE_SIZE_IN = (12.0, 8.0)  # at DPI: 1200 x 800 px
DPI = 100
GAIT_CYCLE_S = 1.6  # two steps of the shipped walks: the velocity's averaging window
STANCE_MIN_FZ_N = 20.0  # a foot carrying more than this stands
STANCE_MAX_REF_STEP_M = 1e-4  # a foot reference moving less than this per tick is still
STANCE_MERGE_M = 0.005  # a foot's successive stances closer than this are one (landing)
ERROR_DECADES = 8  # the task errors' log axis spans at most this many decades
MIN_POSITION_SPAN_M = 0.002  # CoM and ZMP axes span at least this, not round-off's 1e-16
WALK_MIN_FOOT_TRAVEL_M = 0.01  # a run whose foot references move more than this walked
DEFAULT_SOLE_M = (0.224, 0.13)  # length, width (hrp4like)
DEFAULT_CAMERA_PX = (640, 480)  # width, height
FEET = ("left", "right")
FOOT_COLOURS = {"left": "tab:blue", "right": "tab:red"}

PALMS = ("left_hand_x", "left_hand_y", "right_hand_x", "right_hand_y")
FOOT_REFS = tuple(f"{foot}_foot_ref_{axis}" for foot in FEET for axis in "xy")
FOOT_FZ = ("left_fz", "right_fz")
ERROR_COLUMNS = ("err_posture", "err_com") + tuple(
    f"err_{task}_{kind}"
    for task in ("left_foot", "right_foot", "torso", "left_hand", "right_hand")
    for kind in ("pos", "rot")
)
TARGET_EST = ("target_est_x", "target_est_y", "target_est_z")
TARGET_TRUE = ("target_true_x", "target_true_y", "target_true_z")


class InputError(Exception):
    """A missing or unusable input file; the message names the file."""


Log = dict[str, np.ndarray]  # column name -> values (NaN where the field was empty)


# ---------------------------------------------------------------------------------------
# Inputs


def read_header(path: Path) -> list[str]:
    """Column names of the CSV file at path."""
    try:
        with path.open(newline="") as f:
            header = next(csv.reader(f), None)
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from e
    if not header:
        raise InputError(f"{path}: empty file, no header")
    return [name.strip() for name in header]


def read_columns(path: Path, header: list[str], names: set[str]) -> Log:
    """The named columns of the CSV file at path as float arrays, empty fields as NaN."""
    index = {name: header.index(name) for name in names}
    with path.open(newline="") as f:
        reader = csv.reader(f)
        next(reader)
        rows = []
        for row in reader:
            if len(row) != len(header):
                raise InputError(f"{path}: line {reader.line_num} has {len(row)} fields, "
                                 f"the header {len(header)}")
            rows.append([row[i] for i in index.values()])
    if len(rows) < 2:
        raise InputError(f"{path}: fewer than two data rows")
    cells = np.array(rows, dtype=object)
    cells[cells == ""] = "nan"
    try:
        values = cells.astype(float)
    except ValueError as e:
        raise InputError(f"{path}: {e}") from e
    return {name: values[:, k] for k, name in enumerate(index)}


def read_summary(path: Path) -> dict:
    """The run's summary.json."""
    try:
        with path.open() as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"{path}: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise InputError(f"{path}: invalid JSON ({e})") from e


def sole_size(summary: dict, foot: str) -> tuple[float, float]:
    """(length, width) of a foot's sole, m: summary "feet"[foot] if given, else hrp4like's."""
    sole = (summary.get("feet") or {}).get(foot) or {}
    return (sole.get("length", DEFAULT_SOLE_M[0]), sole.get("width", DEFAULT_SOLE_M[1]))


def camera_size(summary: dict) -> tuple[int, int]:
    """(width, height) of the head camera's image, px, from summary "visual"."""
    visual = summary.get("visual") or {}
    return (visual.get("camera_width", DEFAULT_CAMERA_PX[0]),
            visual.get("camera_height", DEFAULT_CAMERA_PX[1]))


# ---------------------------------------------------------------------------------------
# Signal helpers


def moving_average(x: np.ndarray, window: int) -> np.ndarray:
    """Centred moving average over an odd number of samples, shrinking at the ends."""
    window = max(1, window | 1)
    kernel = np.ones(window)
    return np.convolve(x, kernel, "same") / np.convolve(np.ones_like(x), kernel, "same")


def samples_per(log: Log, duration_s: float) -> int:
    """How many control ticks span duration_s."""
    return int(round(duration_s / np.median(np.diff(log["time"]))))


def heading(log: Log) -> np.ndarray:
    """The upper body's heading (rad, unwrapped), from the measured palms: the right-to-left
    palm vector is the torso's lateral axis while the arms hold their posture (a reaching
    hand skews it). The torso follows the walk's heading; the summary measures walking
    velocities in its frame. The pelvis would not do: it swings ±5 degrees with the steps."""
    lateral_x = log["left_hand_x"] - log["right_hand_x"]
    lateral_y = log["left_hand_y"] - log["right_hand_y"]
    return np.unwrap(np.arctan2(-lateral_x, lateral_y))


def intervals(time: np.ndarray, mask: np.ndarray) -> list[tuple[float, float]]:
    """(start, end) of each run of ticks where mask holds; a run ends at the next tick."""
    padded = np.concatenate(([False], mask, [False])).astype(int)
    starts = np.flatnonzero(np.diff(padded) == 1)
    ends = np.flatnonzero(np.diff(padded) == -1)
    end_time = np.append(time, time[-1] + np.median(np.diff(time)))
    return [(time[a], end_time[b]) for a, b in zip(starts, ends)]


# ---------------------------------------------------------------------------------------
# Figures


def new_figure(title: str, summary: dict) -> Figure:
    """An empty 1200 x 800 figure titled with the plot's subject and the run's scenario."""
    fig = Figure(figsize=FIGURE_SIZE_IN, dpi=DPI, layout="constrained")
    FigureCanvasAgg(fig)
    scenario = summary.get("scenario")
    fig.suptitle(f"{title} — {Path(scenario).stem}" if scenario else title, fontsize=14)
    return fig


def time_axes(fig: Figure, rows: int) -> list:
    """rows stacked axes sharing the time axis, labelled on the bottom one."""
    axes = fig.subplots(rows, 1, sharex=True, squeeze=False)[:, 0]
    for ax in axes:
        ax.grid(True, alpha=0.4)
    axes[-1].set_xlabel("time (s)")
    return list(axes)


def ensure_span(ax, span: float) -> None:
    """Widens the y axis about its centre to at least span."""
    low, high = ax.get_ylim()
    if high - low < span:
        centre = (low + high) / 2.0
        ax.set_ylim(centre - span / 2.0, centre + span / 2.0)


def plot_com_zmp(log: Log, summary: dict) -> Figure:
    """CoM (measured, reference) and ZMP along x and along y; the soles' vertical forces."""
    fig = new_figure("CoM, ZMP and vertical sole forces", summary)
    ax_x, ax_y, ax_f = time_axes(fig, 3)
    t = log["time"]
    for ax, axis in ((ax_x, "x"), (ax_y, "y")):
        ax.plot(t, log[f"zmp_{axis}"], color="tab:green", lw=0.8, label=f"ZMP {axis} (measured)")
        ax.plot(t, log[f"com_ref_{axis}"], color="k", lw=1.2, ls="--",
                label=f"CoM {axis} reference")
        ax.plot(t, log[f"com_{axis}"], color="tab:orange", lw=1.6, label=f"CoM {axis} (measured)")
        ax.set_ylabel(f"{axis} (m, world)")
        ax.legend(loc="best", fontsize=9)
        ensure_span(ax, MIN_POSITION_SPAN_M)
    ax_x.set_title("CoM and ZMP along x")
    ax_y.set_title("CoM and ZMP along y")
    for foot in FEET:
        colour = FOOT_COLOURS[foot]
        ax_f.plot(t, log[f"{foot}_fz"], color=colour, lw=1.2, label=f"{foot} fz (measured)")
        ax_f.plot(t, log[f"qp_{foot}_fz"], color=colour, lw=1.2, ls="--", alpha=0.7,
                  label=f"{foot} fz (QP, planned)")
    ax_f.set_title("Vertical sole forces")
    ax_f.set_ylabel("force (N)")
    ax_f.legend(loc="best", fontsize=9, ncol=2)
    return fig


def plot_task_errors(log: Log, summary: dict) -> Figure:
    """The err_* columns that are not all zero: positions in mm, angles in degrees (log scale)."""
    fig = new_figure("Task errors (as the QP saw them)", summary)
    ax_pos, ax_rot = time_axes(fig, 2)
    t = log["time"]
    for name in ERROR_COLUMNS:
        values = log[name]
        if not np.any(values):
            continue
        in_metres = name == "err_com" or name.endswith("_pos")
        ax = ax_pos if in_metres else ax_rot
        ax.plot(t, values * (1e3 if in_metres else np.degrees(1.0)), lw=1.0,
                label=name.removeprefix("err_"))
    ax_pos.set_title("Position errors")
    ax_pos.set_ylabel("error (mm, log scale)")
    ax_rot.set_title("Orientation and posture errors")
    ax_rot.set_ylabel("error (deg, log scale)")
    for ax in (ax_pos, ax_rot):
        if ax.lines:
            set_log_scale(ax)
            ax.legend(loc="center left", bbox_to_anchor=(1.0, 0.5), fontsize=9)
    return fig


def set_log_scale(ax) -> None:
    """Log y axis over the plotted values' top ERROR_DECADES decades: the round-off level
    errors (1e-30) would otherwise squash the rest."""
    values = np.concatenate([line.get_ydata() for line in ax.lines])
    positive = values[np.isfinite(values) & (values > 0)]
    ax.set_yscale("log")
    if positive.size:
        top = positive.max()
        ax.set_ylim(max(positive.min(), top * 10.0 ** -ERROR_DECADES) / 2.0, top * 2.0)


@dataclass(frozen=True)
class Stance:
    """A foot standing still on the floor: which, where (its reference, m) and when (s)."""

    foot: str
    x: float
    y: float
    start: float
    end: float


def stances(log: Log) -> list[Stance]:
    """The stances of both feet in time order: runs of ticks where a foot's reference x-y
    stays put and its measured vertical force exceeds STANCE_MIN_FZ_N."""
    found = [stance for foot in FEET for stance in foot_stances(log, foot)]
    return sorted(found, key=lambda stance: stance.start)


def foot_stances(log: Log, foot: str) -> list[Stance]:
    """One foot's stances. The reference slows to a stop as the foot lands, so a landing can
    make a short run just before the stance's: runs closer than STANCE_MERGE_M are merged,
    at the longer one's position."""
    t = log["time"]
    x, y = log[f"{foot}_foot_ref_x"], log[f"{foot}_foot_ref_y"]
    still = np.hypot(np.diff(x, prepend=x[0]), np.diff(y, prepend=y[0])) < STANCE_MAX_REF_STEP_M
    merged: list[Stance] = []
    for start, end in intervals(t, still & (log[f"{foot}_fz"] > STANCE_MIN_FZ_N)):
        ticks = (t >= start) & (t < end)
        stance = Stance(foot, float(np.median(x[ticks])), float(np.median(y[ticks])), start, end)
        last = merged[-1] if merged else None
        if last and np.hypot(stance.x - last.x, stance.y - last.y) < STANCE_MERGE_M:
            at = last if last.end - last.start > end - start else stance
            stance = Stance(foot, at.x, at.y, last.start, end)
            merged.pop()
        merged.append(stance)
    return merged


def is_walking(log: Log, summary: dict) -> bool:
    """The summary reports a walk, or a foot reference moved more than 1 cm."""
    if summary.get("walk"):
        return True
    return any(np.max(np.hypot(log[f"{foot}_foot_ref_x"] - log[f"{foot}_foot_ref_x"][0],
                               log[f"{foot}_foot_ref_y"] - log[f"{foot}_foot_ref_y"][0]))
               > WALK_MIN_FOOT_TRAVEL_M for foot in FEET)


def sole_outline(stance: Stance, yaw: float, size: tuple[float, float]) -> np.ndarray:
    """Corners (4 x 2) of the sole rectangle centred on the stance's position, turned by yaw."""
    half_length, half_width = size[0] / 2.0, size[1] / 2.0
    corners = np.array([[half_length, half_width], [-half_length, half_width],
                        [-half_length, -half_width], [half_length, -half_width]])
    rotation = np.array([[np.cos(yaw), -np.sin(yaw)], [np.sin(yaw), np.cos(yaw)]])
    return corners @ rotation.T + [stance.x, stance.y]


def convex_hull(points: np.ndarray) -> np.ndarray:
    """The convex hull (counter-clockwise) of 2D points, by Andrew's monotone chain."""
    ordered = sorted(map(tuple, points))

    def half(sequence):
        chain: list[tuple[float, float]] = []
        for p in sequence:
            while len(chain) >= 2 and np.cross(np.subtract(chain[-1], chain[-2]),
                                               np.subtract(p, chain[-2])) <= 0:
                chain.pop()
            chain.append(p)
        return chain[:-1]

    return np.array(half(ordered) + half(reversed(ordered)))


def double_supports(stances_in_order: list[Stance]) -> list[tuple[Stance, Stance]]:
    """Pairs of stances of the two feet that overlap in time: the double supports."""
    ordered = sorted(stances_in_order, key=lambda stance: stance.start)
    return [(a, b) for a, b in zip(ordered, ordered[1:])
            if a.foot != b.foot and b.start < a.end]


def plot_footsteps(log: Log, summary: dict) -> Figure:
    """Top view: CoM and ZMP paths and the sole rectangles at each stance, numbered in order.

    The soles are drawn at their references (the plan), which the measured robot can drift
    from. The log has no foot yaw: each rectangle is turned by the upper body's heading
    (heading()) at the stance's start, as the pattern generator gives each footstep the
    walking frame's heading at its touchdown (walking/step_yaw_planner.hpp)."""
    fig = new_figure("Footsteps (top view)", summary)
    ax = fig.subplots()
    t, yaw = log["time"], heading(log)
    all_stances = stances(log)

    def outline_of(stance: Stance) -> np.ndarray:
        return sole_outline(stance, yaw[np.searchsorted(t, stance.start)],
                            sole_size(summary, stance.foot))

    for a, b in double_supports(all_stances):
        hull = convex_hull(np.vstack([outline_of(a), outline_of(b)]))
        ax.add_patch(Polygon(hull, closed=True, fill=False, edgecolor="0.45", lw=0.8, ls="--"))
    for number, stance in enumerate(all_stances, start=1):
        outline = outline_of(stance)
        colour = FOOT_COLOURS[stance.foot]
        ax.add_patch(Polygon(outline, closed=True, facecolor=colour, edgecolor=colour,
                             alpha=0.12, lw=0))
        ax.add_patch(Polygon(outline, closed=True, fill=False, edgecolor=colour, lw=1.2))
        ax.annotate(str(number), (stance.x, stance.y), ha="center", va="center", fontsize=9,
                    color=colour)
    ax.plot(log["zmp_x"], log["zmp_y"], color="tab:green", lw=0.6, alpha=0.8,
            label="ZMP (measured)")
    ax.plot(log["com_x"], log["com_y"], color="tab:orange", lw=1.8, label="CoM (measured)")
    ax.plot(log["com_x"][0], log["com_y"][0], "o", color="tab:orange", ms=7, label="CoM start")
    ax.plot(log["com_x"][-1], log["com_y"][-1], "s", color="tab:orange", ms=7, label="CoM end")
    if TARGET_TRUE[0] in log:
        ax.plot(log[TARGET_TRUE[0]], log[TARGET_TRUE[1]], "*", color="black", ms=14,
                label="target (tag centre)")
    handles, _ = ax.get_legend_handles_labels()
    handles += [Patch(facecolor=FOOT_COLOURS[foot], alpha=0.3, edgecolor=FOOT_COLOURS[foot],
                      label=f"{foot} sole at its reference, stance n") for foot in FEET]
    handles.append(Line2D([], [], color="0.45", lw=0.8, ls="--",
                          label="support polygon, double support"))
    ax.legend(handles=handles, loc="best", fontsize=9)
    ax.set_aspect("equal", adjustable="datalim")
    ax.autoscale_view()
    ax.grid(True, alpha=0.4)
    ax.set_xlabel("x (m, world)")
    ax.set_ylabel("y (m, world)")
    return fig


def walking_velocity(log: Log) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """CoM velocity forward and sideways in the heading frame (m/s) and the heading rate
    (rad/s): finite differences averaged over a gait cycle. One step would leave the
    lateral sway, whose period is two steps (±0.04 m/s in walk_forward)."""
    t, yaw = log["time"], heading(log)
    window = samples_per(log, GAIT_CYCLE_S)
    vx, vy = (moving_average(np.gradient(log[f"com_{axis}"], t), window) for axis in "xy")
    forward = np.cos(yaw) * vx + np.sin(yaw) * vy
    sideways = -np.sin(yaw) * vx + np.cos(yaw) * vy
    return forward, sideways, moving_average(np.gradient(yaw, t), window)


def plot_reference_segments(axes: list, summary: dict) -> None:
    """The walk's velocity references, piecewise constant, and each segment's measured mean.

    Segment i runs from segment i-1's window end to its own window end; the summary does not
    say when segment 0 starts, so its reference is drawn from its window's start."""
    segments = (summary.get("walk") or {}).get("segments") or []
    start = None
    for i, segment in enumerate(segments):
        window, reference = segment.get("window_s"), segment.get("reference")
        if not window or not reference:
            continue
        start = window[0] if start is None else start
        for k, ax in enumerate(axes):
            ax.axvspan(window[0], window[1], color="tab:green", alpha=0.08,
                       label="measurement window" if i == 0 else None)
            ax.hlines(reference[k], start, window[1], colors="k", lw=2.0, ls="--",
                      label="reference" if i == 0 else None)
            if segment.get("mean_velocity"):
                ax.hlines(segment["mean_velocity"][k], window[0], window[1], colors="tab:purple",
                          lw=2.0, ls=":", label="summary mean over the window" if i == 0 else None)
        start = window[1]


def plot_velocity(log: Log, summary: dict) -> Figure:
    """Forward, sideways CoM velocity and heading rate against the walk's references."""
    fig = new_figure(f"Walking velocity (averaged over {GAIT_CYCLE_S:g} s, two steps)", summary)
    axes = time_axes(fig, 3)
    forward, sideways, yaw_rate = walking_velocity(log)
    t = log["time"]
    axes[0].plot(t, forward, color="tab:orange", lw=1.4, label="CoM, measured")
    axes[1].plot(t, sideways, color="tab:orange", lw=1.4, label="CoM, measured")
    axes[2].plot(t, yaw_rate, color="tab:orange", lw=1.4, label="upper body, measured")
    plot_reference_segments(axes, summary)
    for ax, title, label in zip(axes, ("Forward velocity (heading frame)",
                                       "Sideways velocity (heading frame, left positive)",
                                       "Heading rate"),
                                ("velocity (m/s)", "velocity (m/s)", "yaw rate (rad/s)")):
        ax.set_title(title)
        ax.set_ylabel(label)
        ax.legend(loc="best", fontsize=9)
    return fig


def plot_image_plane(log: Log, summary: dict) -> Figure:
    """The target centre's pixel in the head camera over time, in the image's frame."""
    fig = new_figure("Target in the head camera's image", summary)
    ax = fig.subplots()
    width, height = camera_size(summary)
    u, v, t = log["gaze_u"], log["gaze_v"], log["time"]
    seen = np.flatnonzero(np.isfinite(u) & np.isfinite(v))
    ax.add_patch(Polygon([[0, 0], [width, 0], [width, height], [0, height]], closed=True,
                         fill=False, edgecolor="k", lw=1.5))
    ax.plot(u, v, color="0.6", lw=0.8, zorder=1)
    points = ax.scatter(u[seen], v[seen], c=t[seen], s=8, cmap="viridis", zorder=2)
    fig.colorbar(points, ax=ax, label="time (s)")
    if seen.size:
        ax.plot(u[seen[0]], v[seen[0]], "o", ms=10, mfc="none", mec="tab:green", mew=2,
                label=f"start ({t[seen[0]]:.2f} s)")
        ax.plot(u[seen[-1]], v[seen[-1]], "s", ms=10, mfc="none", mec="tab:red", mew=2,
                label=f"end ({t[seen[-1]]:.2f} s)")
    desired = np.unique(np.column_stack((log["gaze_desired_u"], log["gaze_desired_v"])), axis=0)
    desired = desired[np.all(np.isfinite(desired), axis=1)]
    ax.plot(desired[:, 0], desired[:, 1], "x", color="k", ms=14, mew=2.5, ls="none",
            label="desired")
    ax.set_xlim(0, width)
    ax.set_ylim(height, 0)
    ax.set_aspect("equal")
    ax.grid(True, alpha=0.4)
    ax.set_xlabel("u (px, right)")
    ax.set_ylabel("v (px, down)")
    ax.set_title(f"{width} x {height} image; gaps: target not in view")
    ax.legend(loc="best", fontsize=9)
    return fig


def shade_target_state(ax, log: Log) -> None:
    """Shades the ticks where the tracker declared the target lost, and lightly those where
    the perception delivered no observation."""
    t = log["time"]
    for start, end in intervals(t, log["target_visible"] == 0):
        ax.axvspan(start, end, color="0.5", alpha=0.15, lw=0)
    for start, end in intervals(t, log["target_lost"] == 1):
        ax.axvspan(start, end, color="tab:red", alpha=0.25, lw=0)


def plot_visual_errors(log: Log, summary: dict) -> Figure:
    """Hand position and orientation errors, gaze error and the target estimate's error."""
    fig = new_figure("Visual servoing errors", summary)
    axes = time_axes(fig, 4)
    t = log["time"]
    estimate_error = np.linalg.norm(
        np.column_stack([log[e] - log[r] for e, r in zip(TARGET_EST, TARGET_TRUE)]), axis=1)
    curves = ((log["hand_error_pos"] * 1e3, "Hand position error", "error (mm)"),
              (np.degrees(log["hand_error_rot"]), "Hand orientation error", "error (deg)"),
              (log["gaze_error_px"], "Gaze error", "error (px)"),
              (estimate_error * 1e3, "Target estimate error |estimate - true|", "error (mm)"))
    for ax, (values, title, label) in zip(axes, curves):
        shade_target_state(ax, log)
        ax.plot(t, values, color="tab:blue", lw=1.2)
        ax.set_ylim(bottom=0.0)
        ax.set_title(title)
        ax.set_ylabel(label)
    axes[0].legend(handles=[Patch(color="0.5", alpha=0.15, label="no observation delivered"),
                            Patch(color="tab:red", alpha=0.25, label="target lost (tracker)")],
                   loc="best", fontsize=9)
    return fig


COUPLING_COLUMNS = ("coupling_t_x", "coupling_theta_gaze", "coupling_vx_unbounded",
                    "coupling_yaw_rate_unbounded", "coupling_vx", "coupling_yaw_rate",
                    "walk_vx_ref", "walk_yaw_rate_ref", "coupling_walking", "coupling_hand_on")


def plot_coupling(log: Log, summary: dict) -> Figure:
    """The mission's coupling: the visual errors it reads, and the walking reference it makes
    from them before the direction-preserving bound, after it, and as sent (rate-limited)."""
    fig = new_figure("Visual servoing to walking: the coupling", summary)
    axes = time_axes(fig, 3)
    t = log["time"]
    for ax in axes:
        for start, end in intervals(t, log["coupling_walking"] == 1):
            ax.axvspan(start, end, color="tab:green", alpha=0.08, lw=0)
        for start, end in intervals(t, log["coupling_hand_on"] == 1):
            ax.axvspan(start, end, color="tab:purple", alpha=0.08, lw=0)
    axes[0].plot(t, log["coupling_t_x"], label="t_x - reach distance (m)")
    axes[0].plot(t, log["coupling_theta_gaze"], label="gaze yaw (rad)")
    axes[0].set_title("Visual errors in the walking frame")
    for ax, unbounded, bounded, sent, title, unit in (
            (axes[1], "coupling_vx_unbounded", "coupling_vx", "walk_vx_ref",
             "Forward velocity reference", "m/s"),
            (axes[2], "coupling_yaw_rate_unbounded", "coupling_yaw_rate", "walk_yaw_rate_ref",
             "Yaw rate reference", "rad/s")):
        ax.plot(t, log[unbounded], ":", color="0.4", label="law, unbounded")
        ax.plot(t, log[bounded], color="tab:blue", label="bounded (direction kept), gated")
        ax.plot(t, log[sent], "--", color="tab:orange", label="sent to the walk (rate-limited)")
        ax.set_title(title)
        ax.set_ylabel(unit)
    handles, _ = axes[1].get_legend_handles_labels()
    handles += [Patch(color="tab:green", alpha=0.2, label="walking"),
                Patch(color="tab:purple", alpha=0.2, label="hand task on")]
    axes[1].legend(handles=handles, loc="best", fontsize=9)
    axes[0].legend(loc="best", fontsize=9)
    return fig


# ---------------------------------------------------------------------------------------
# Command line

ALWAYS, WALKING, VISUAL, COUPLED = "any", "walking", "visual-servoing", "coupled"


@dataclass(frozen=True)
class Plot:
    """One output file: its name, the kind of run it is for, the columns it needs."""

    name: str
    kind: str
    columns: tuple[str, ...]
    draw: Callable[[Log, dict], Figure]


PLOTS = (
    Plot("com_zmp", ALWAYS, ("time", "com_x", "com_y", "com_ref_x", "com_ref_y", "zmp_x",
                             "zmp_y", "qp_left_fz", "qp_right_fz") + FOOT_FZ, plot_com_zmp),
    Plot("task_errors", ALWAYS, ("time",) + ERROR_COLUMNS, plot_task_errors),
    Plot("footsteps", WALKING, ("time", "com_x", "com_y", "zmp_x", "zmp_y") + FOOT_REFS
         + FOOT_FZ + PALMS, plot_footsteps),
    Plot("velocity", WALKING, ("time", "com_x", "com_y") + FOOT_REFS + PALMS,
         plot_velocity),  # the foot references tell whether a run without a walk walked
    Plot("image_plane", VISUAL, ("time", "gaze_u", "gaze_v", "gaze_desired_u",
                                 "gaze_desired_v"), plot_image_plane),
    Plot("visual_errors", VISUAL, ("time", "hand_error_pos", "hand_error_rot", "gaze_error_px",
                                   "target_visible", "target_lost") + TARGET_EST + TARGET_TRUE,
         plot_visual_errors),
    Plot("coupling", COUPLED, ("time",) + COUPLING_COLUMNS, plot_coupling),
)


def parse_arguments(argv: list[str]) -> argparse.Namespace:
    """DIR and the --only selection."""
    parser = argparse.ArgumentParser(
        description="Plots DIR/log.csv and DIR/summary.json of `servowalk run --out DIR` "
                    "into DIR/plots/*.png.")
    parser.add_argument("dir", type=Path, help="the run's output folder")
    parser.add_argument("--only", nargs="+", action="extend", metavar="NAME",
                        choices=[plot.name for plot in PLOTS],
                        help="write only these plots (default: all that apply)")
    return parser.parse_args(argv)


def run(out_dir: Path, only: list[str] | None) -> None:
    """Writes the selected plots that apply to the run in out_dir, printing their paths."""
    log_path, summary_path = out_dir / "log.csv", out_dir / "summary.json"
    for path in (log_path, summary_path):
        if not path.is_file():
            raise InputError(f"{path}: no such file")
    header, summary = read_header(log_path), read_summary(summary_path)
    selected = [plot for plot in PLOTS if not only or plot.name in only]
    candidates = [plot for plot in selected
                  if (plot.kind != VISUAL or "gaze_u" in header)
                  and (plot.kind != COUPLED or "coupling_t_x" in header)]
    needed = {name for plot in candidates for name in plot.columns}
    needed |= set(TARGET_TRUE) & set(header)  # the footsteps plot draws the target if any
    missing = sorted(needed - set(header))
    if missing:
        raise InputError(f"{log_path}: missing column(s) {', '.join(missing)}")
    log = read_columns(log_path, header, needed)
    walking = any(plot.kind == WALKING for plot in candidates) and is_walking(log, summary)
    plots_dir = out_dir / "plots"
    plots_dir.mkdir(exist_ok=True)
    for plot in selected:
        if plot not in candidates or (plot.kind == WALKING and not walking):
            if only:
                print(f"plot_run.py: {plot.name}: skipped, not a {plot.kind} run",
                      file=sys.stderr)
            continue
        path = plots_dir / f"{plot.name}.png"
        plot.draw(log, summary).savefig(path)
        print(path)


def main(argv: list[str]) -> int:
    """Entry point: 0 on success, 2 on bad input."""
    args = parse_arguments(argv)
    try:
        run(args.dir, args.only)
    except InputError as e:
        print(f"plot_run.py: error: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
