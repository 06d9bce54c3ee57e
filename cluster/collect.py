#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Gathers every summary.json below the given folders into one table, one row per run, as CSV
and HDF5.

  cluster/collect.py [--csv FILE] [--h5 FILE] DIR_OR_SUMMARY ...
      default FILEs: FIRST_DIR/runs.csv and FIRST_DIR/runs.h5; "-" as --csv writes to stdout

Columns (what postproc/ reads by name):
  run          the run's folder (the folder of its summary.json, as found below the arguments)
  a.b.c        every scalar of summary.json: nested keys joined with '.', list elements by their
               index: scene.contact.k_n, scene.chute.angle_deg, bulk.coordination.mean,
               bulk.coordination.err, bulk.Z.0.mean, bulk.anisotropy.u_x.mean, flow_state,
               wall_s, particle_steps_per_s, ...
The columns are the union over all runs (first seen first, `run` first), empty where a run lacks
one. Empty lists and tables and JSON nulls give no column. A column whose values are all numbers
is numeric; any other column is text (true/false for booleans). Rows are sorted by run.

CSV: one header line of column names, numbers written to round-trip exactly, empty fields for
missing values.
HDF5: group /table with one 1-D dataset per column, named by the column, `rows` long, in row
order: float64 for numeric columns (NaN where missing), variable-length UTF-8 strings otherwise
("" where missing). /table attributes: `columns` (the column names in table order) and `rows`.
Read back with:  h5py.File(f)["table"]["bulk.phi.mean"][:]
Exit 1 when no summary.json is found; unreadable ones are named on stderr and skipped."""
import argparse
import csv
import json
import math
import os
import sys


def flatten(value, prefix, row):
    """Scalars of a JSON value into row[dotted.name]."""
    if isinstance(value, dict):
        for key, item in value.items():
            flatten(item, f"{prefix}.{key}" if prefix else str(key), row)
    elif isinstance(value, list):
        for index, item in enumerate(value):
            flatten(item, f"{prefix}.{index}" if prefix else str(index), row)
    elif value is not None and prefix:
        row[prefix] = value


def find_summaries(paths):
    """(run folder, summary.json path) for every summary.json at or below each path."""
    found = []
    for path in paths:
        if os.path.isfile(path):
            found.append((os.path.dirname(path) or ".", path))
            continue
        for folder, subfolders, files in os.walk(path):
            subfolders.sort()
            if "summary.json" in files:
                found.append((os.path.normpath(folder), os.path.join(folder, "summary.json")))
    return found


def collect(paths):
    """Rows (dicts, `run` first) sorted by run, and the ordered union of their columns."""
    rows = []
    for run, path in find_summaries(paths):
        try:
            with open(path) as f:
                summary = json.load(f)
        except (OSError, ValueError) as e:
            print(f"collect: skipping {path}: {e}", file=sys.stderr)
            continue
        row = {"run": run}
        flatten(summary, "", row)
        row["run"] = run  # a summary key named "run" must not replace the folder
        rows.append(row)
    rows.sort(key=lambda r: r["run"])
    columns = {}
    for row in rows:
        for key in row:
            columns.setdefault(key, None)
    return rows, list(columns)


def is_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def numeric_columns(rows, columns):
    return {c for c in columns if all(is_number(r[c]) for r in rows if c in r)}


def text(value):
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)  # shortest text that reads back to the same double
    return str(value)


def write_csv(rows, columns, out):
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(columns)
    for row in rows:
        writer.writerow([text(row[c]) if c in row else "" for c in columns])


def write_h5(rows, columns, path):
    import h5py
    import numpy as np

    numeric = numeric_columns(rows, columns)
    with h5py.File(path, "w") as f:
        table = f.create_group("table", track_order=True)
        table.attrs["columns"] = np.array(columns, dtype=h5py.string_dtype("utf-8"))
        table.attrs["rows"] = len(rows)
        for c in columns:
            name = c.replace("/", "_")  # '/' would make a subgroup; summary keys have none
            if c in numeric:
                data = np.array([float(r[c]) if c in r else math.nan for r in rows], dtype=np.float64)
                table.create_dataset(name, data=data)
            else:
                data = [text(r[c]) if c in r else "" for r in rows]
                table.create_dataset(name, data=data, dtype=h5py.string_dtype("utf-8"))


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+", help="folders to search (or summary.json files)")
    parser.add_argument("--csv", help="CSV file (default FIRST_DIR/runs.csv; - for stdout)")
    parser.add_argument("--h5", help="HDF5 file (default FIRST_DIR/runs.h5)")
    args = parser.parse_args(argv)
    rows, columns = collect(args.paths)
    if not rows:
        print(f"collect: no summary.json below {' '.join(args.paths)}", file=sys.stderr)
        return 1
    base = args.paths[0] if os.path.isdir(args.paths[0]) else (os.path.dirname(args.paths[0]) or ".")
    csv_path = args.csv or os.path.join(base, "runs.csv")
    h5_path = args.h5 or os.path.join(base, "runs.h5")
    if csv_path == "-":
        write_csv(rows, columns, sys.stdout)
    else:
        with open(csv_path, "w", newline="") as out:
            write_csv(rows, columns, out)
    write_h5(rows, columns, h5_path)
    print(f"collect: {len(rows)} runs, {len(columns)} columns -> "
          f"{'stdout' if csv_path == '-' else csv_path}, {h5_path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
