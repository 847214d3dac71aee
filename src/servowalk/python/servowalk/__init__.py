"""servowalk: humanoid whole-body control with visual servoing and walking, from Python.

The C++ layers' types and algorithms (``_servowalk``) and, here, the scenario runner's results
as Python data: a run's summary as a dict (the keys of ``summary.json``), its log as a dict of
numpy arrays (the columns of ``log.csv``), a campaign's table as a dict of columns.
See docs/python.md.
"""

import csv
import json
import math
import os
import sys
from dataclasses import dataclass

import numpy as np

from ._servowalk import (  # noqa: F401  (the package's API)
    Command,
    Controller,
    Data,
    LoadError,
    Model,
    PinholeCamera,
    RobotModule,
    TargetObservation,
    center_of_mass,
    crba,
    difference,
    forward_kinematics,
    frame_jacobian,
    frame_placement,
    frame_velocity,
    half_sitting_on_floor,
    integrate,
    nonlinear_effects,
    rnea,
)
from . import _servowalk

__all__ = [
    "Command", "Controller", "Data", "LoadError", "Model", "PinholeCamera", "RobotModule",
    "TargetObservation", "center_of_mass", "crba", "difference", "forward_kinematics",
    "frame_jacobian", "frame_placement", "frame_velocity", "half_sitting_on_floor", "integrate",
    "nonlinear_effects", "rnea", "RunResult", "CampaignResult", "run_scenario", "read_summary",
    "read_log", "run_campaign", "run_campaign_file", "read_campaign_table", "main",
]


@dataclass
class RunResult:
    """One scenario run: whether its criteria held, its summary and log, where its files are."""

    success: bool
    summary: dict
    log: dict
    out_dir: str


@dataclass
class CampaignResult:
    """A campaign: its table by column (one entry per run, by index) and its totals."""

    table: dict
    runs: int
    successes: int
    out_dir: str


def _override_text(key, value):
    """'key=value' as --set takes it: strings as they are, anything else as JSON (YAML flow)."""
    if isinstance(value, str):
        return f"{key}={value}"
    if isinstance(value, np.ndarray):
        value = value.tolist()
    return f"{key}={json.dumps(value)}"


def _overrides(overrides):
    """A dict {dotted.key: value} or a list of 'dotted.key=value' strings, as --set strings."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        return [_override_text(key, value) for key, value in overrides.items()]
    return [str(item) for item in overrides]


def read_summary(out_dir):
    """A run's summary.json as a dict (null figures as None)."""
    with open(os.path.join(out_dir, "summary.json"), encoding="utf-8") as file:
        return json.load(file)


def read_log(path):
    """A log.csv as {column: numpy array}, empty cells (no figure that tick) as NaN."""
    with open(path, encoding="utf-8") as file:
        header = file.readline().strip().split(",")
    rows = np.genfromtxt(path, delimiter=",", skip_header=1, filling_values=np.nan, ndmin=2)
    if rows.size == 0:
        return {name: np.empty(0) for name in header}
    return {name: rows[:, i] for i, name in enumerate(header)}


def run_scenario(scenario, overrides=None, out_dir=None, progress=False):
    """Runs a scenario in this process, as ``servowalk run`` does.

    ``overrides``: {dotted.key: value} (strings as they are, other values as JSON) or a list of
    'dotted.key=value'. ``out_dir``: where summary.json, log.csv and scene.xml go (default
    out/<scenario name>, as the command line's). Raises LoadError on bad input.
    """
    if out_dir is None:
        out_dir = os.path.join("out", os.path.splitext(os.path.basename(scenario))[0])
    success, wrote_log = _servowalk._run_scenario(str(scenario), _overrides(overrides),
                                                  str(out_dir), bool(progress))
    # Not an earlier run's log left in out_dir by a run of its own (outputs.log off).
    log = read_log(os.path.join(out_dir, "log.csv")) if wrote_log else {}
    return RunResult(success=success, summary=read_summary(out_dir), log=log,
                     out_dir=str(out_dir))


def _self_invocation():
    return [sys.executable, "-m", "servowalk"]


def main(argv=None):
    """The servowalk command line (``python3 -m servowalk run|campaign ...``); its exit code."""
    arguments = sys.argv[1:] if argv is None else list(argv)
    return _servowalk._command_line(["servowalk"] + arguments, _self_invocation())


def _number(text):
    return float(text) if text != "" else math.nan


def read_campaign_table(path):
    """A campaign table (CSV) as {column: numpy array}: index and exit_code as integers,
    success and fell as booleans, overrides as strings, the figures as floats (NaN where
    empty)."""
    with open(path, encoding="utf-8", newline="") as file:
        records = list(csv.reader(file))
    header, rows = records[0], records[1:]
    table = {}
    for i, name in enumerate(header):
        cells = [row[i] for row in rows]
        if name in ("index", "exit_code"):
            table[name] = np.array([int(cell) for cell in cells], dtype=int)
        elif name in ("success", "fell"):
            table[name] = np.array([cell == "true" for cell in cells], dtype=bool)
        elif name == "overrides":
            table[name] = np.array(cells, dtype=object)
        else:
            table[name] = np.array([_number(cell) for cell in cells], dtype=float)
    return table


def _campaign(argv, out_dir, shard):
    code = main(argv)
    if code == 2:
        raise LoadError(f"{argv[1]}: bad input (the line above names the file and key)")
    index, count = shard.split("/")
    table = read_campaign_table(os.path.join(out_dir, f"table-{index}-of-{count}.csv"))
    return CampaignResult(table=table, runs=len(table["index"]),
                          successes=int(np.count_nonzero(table["exit_code"] == 0)),
                          out_dir=str(out_dir))


def run_campaign_file(campaign, out_dir=None, jobs=None, shard="0/1"):
    """Runs a campaign file's shard (``servowalk campaign``), each run a child process."""
    if out_dir is None:
        name = os.path.splitext(os.path.basename(campaign))[0]
        out_dir = os.path.join("out", f"campaign_{name}")
    argv = ["campaign", str(campaign), "--out", str(out_dir), "--shard", shard]
    if jobs is not None:
        argv += ["--jobs", str(jobs)]
    return _campaign(argv, out_dir, shard)


def run_campaign(scenario, runs, common=None, out_dir=None, jobs=None):
    """Runs ``scenario`` once per entry of ``runs`` (each an overrides dict or list, as
    run_scenario takes) with ``common`` overrides given to every run first, as child processes.

    Writes out_dir/campaign.yaml (a campaign file the command line runs again, its runs listed)
    and the campaign's outputs (docs/scenario.md, Campaigns); returns its table.
    """
    if out_dir is None:
        name = os.path.splitext(os.path.basename(scenario))[0]
        out_dir = os.path.join("out", f"campaign_{name}_python")
    os.makedirs(out_dir, exist_ok=True)
    campaign = {
        "scenario": os.path.abspath(scenario),
        "set": _overrides(common),
        "runs": [_overrides(run) for run in runs],
    }
    path = os.path.join(out_dir, "campaign.yaml")
    with open(path, "w", encoding="utf-8") as file:
        json.dump(campaign, file, indent=2)  # JSON is YAML
        file.write("\n")
    return run_campaign_file(path, out_dir=out_dir, jobs=jobs)
