#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Where a run directory stands, for the job scripts: reads the resolved scene that
`bagnold check SCENE [--set ...]` prints (stdin) and DIR/summary.json, and prints one line
"STATE STEPS TARGET":
  new        nothing to continue from: start the run
  resumable  DIR/checkpoint.h5 is there and the run has not reached TARGET: --restart from it
  done       summary.json shows TARGET steps (or statistics converged, or an event-driven run ended:
             the shear box writes its summary only at the end; stopped, it leaves a checkpoint alone)
  failed     summary.json records a numerical failure (exit 3): do not continue
TARGET = run.equilibrate_steps + run.steps of the scene on stdin (the chute's summary "steps"
counts both); STEPS = summary.json "steps" (0 when there is none).
Usage: bagnold check SCENE [--set ...] | run_state.py DIR"""
import json
import os
import re
import sys


def scene_keys(text):
    """{table: {key: text}} from the flat TOML that `bagnold check` prints: enough for
    [scene] kind and [run] steps (no tomllib: clusters often have an older Python 3)."""
    tables, current = {}, {}
    for line in text.splitlines():
        header = re.match(r"^\[([A-Za-z_]+)\]\s*$", line)
        if header:
            current = tables.setdefault(header.group(1), {})
            continue
        pair = re.match(r"^([A-Za-z_]+)\s*=\s*(.*?)\s*$", line)
        if pair:
            current[pair.group(1)] = pair.group(2).strip('"')
    return tables


def run_state(out_dir, resolved):
    run = resolved.get("run", {})
    kind = resolved.get("scene", {}).get("kind", "chute")
    target = 0 if kind == "shear_box" else int(run.get("equilibrate_steps", 0)) + int(run.get("steps", 0))
    summary = None
    try:
        with open(os.path.join(out_dir, "summary.json")) as f:
            summary = json.load(f)
    except (OSError, ValueError):
        pass
    steps = int(summary.get("steps", 0)) if summary else 0
    has_checkpoint = os.path.isfile(os.path.join(out_dir, "checkpoint.h5"))
    if summary and "failure" in summary:
        return "failed", steps, target
    if summary and (kind == "shear_box" or summary.get("engine") == "event_driven"):
        return "done", steps, target  # the event-driven engine writes its summary only at the end
    if summary and (steps >= target or summary.get("stopped_converged")):
        return "done", steps, target
    return ("resumable" if has_checkpoint else "new"), steps, target


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    state, steps, target = run_state(sys.argv[1], scene_keys(sys.stdin.read()))
    print(state, steps, target)


if __name__ == "__main__":
    main()
