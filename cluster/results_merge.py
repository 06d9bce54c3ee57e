# SPDX-License-Identifier: MIT
"""Rows of a campaign's result CSVs merged into committed ones, a (series, stiffness) at a time.

A result CSV (a family's <family>.csv, ed_matched.csv, or what a script of tests/regression/table2
made from a campaign root: matched.csv, profile_flatness.csv, released.csv, verdict_noise.csv)
has a `series` column and says its stiffness by `k_n` or, failing that, by its `stage`
(k<K>_...). For each (series, stiffness) the new file has, every committed row of it is replaced
by the new file's rows of it: what one run of a script gives for a stiffness is whole (a later
try's produce replaces the earlier try's row; a chain's relax segments come together), and rows
of other series or stiffnesses are kept as they are, byte for byte. Values are copied as text,
never reformatted; the committed header's order is kept and columns it lacks are appended; the
rows are kept sorted by (series, stiffness), stable within one; the line ends are the committed
file's."""
import csv
import fnmatch
import io
import os
import re

STAGE_K = re.compile(r"k([0-9.]+e[0-9]+)_")
K_TEXT = re.compile(r"([0-9.]+(?:e[+-]?[0-9]+)?)(.*)")


def stiffness(row):
    """(k as a float, suffix) from k_n ('2e5', '200000.0', '2e8.cap200': a chain moved aside)
    or, where there is none, from the stage name; None where neither says it."""
    text = row.get("k_n")
    if not text:
        m = STAGE_K.match(row.get("stage") or "")
        text = m[1] if m else None
    m = K_TEXT.fullmatch(text or "")
    return (float(m[1]), m[2]) if m else None


def key(row):
    return row["series"], stiffness(row)


def read(path, text=None):
    """(header, rows, line end) of a CSV: the file at path, or `text` as its contents where
    given; ([], [], "\\n") where there is no file."""
    text = read_text(path) if text is None else text
    if text is None:
        return [], [], "\n"
    reader = csv.DictReader(io.StringIO(text))
    rows = list(reader)
    return list(reader.fieldnames or []), rows, "\r\n" if text.split("\n", 1)[0].endswith("\r") else "\n"


def render(header, rows, line_end):
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=header, lineterminator=line_end, restval="")
    writer.writeheader()
    writer.writerows(rows)
    return text.getvalue()


def wanted(row, series=None, stiffnesses=None, only=None):
    """Is the row asked for: its series matching one of the fnmatch patterns `series`, its
    stiffness one of the floats `stiffnesses`, its (series, stiffness) one of the groups `only`
    (each where given)?"""
    return (not series or any(fnmatch.fnmatchcase(row["series"], p) for p in series)) and \
        (not stiffnesses or stiffness(row)[0] in stiffnesses) and (only is None or key(row) in only)


def merge_rows(header, rows, new_header, new_rows, series=None, stiffnesses=None, only=None):
    """(header, rows) of the committed rows with the new ones merged in, of those rows only that
    are wanted(series, stiffnesses, only). Also {(series, stiffness): "new", "replaced" or
    "unchanged"} of the groups taken."""
    taken = [r for r in new_rows if wanted(r, series, stiffnesses, only)]
    header = header + [c for c in new_header if c not in header]
    as_text = lambda group: [[r.get(c) or "" for c in header] for r in group]  # noqa: E731
    groups = {}
    for g in sorted({key(r) for r in taken}):
        old = [r for r in rows if key(r) == g]
        groups[g] = "new" if not old else \
            "unchanged" if as_text(old) == as_text([r for r in taken if key(r) == g]) else "replaced"
    kept = [r for r in rows if key(r) not in groups]
    merged = sorted(kept + taken, key=key)  # stable: the order within a group stays
    return header, merged, groups


def merge_file(new_path, into_path, series=None, stiffnesses=None, pending=None, only=None):
    """(the merged text of into_path, or of `pending` (its text as merged so far), with the CSV at
    new_path merged in, or None where nothing is taken; the groups taken). Nothing is written:
    the caller writes every file or none."""
    header, rows, line_end = read(into_path, pending)
    new_header, new_rows, _ = read(new_path)
    for path, rows_of in ((new_path, new_rows), (into_path, rows)):
        for line, row in enumerate(rows_of, start=2):
            if not row.get("series") or stiffness(row) is None:
                raise ValueError(f"{path}, line {line}: expected a series and a stiffness (k_n, or a stage "
                                 f"k<K>_...), found series {row.get('series')!r}, k_n {row.get('k_n')!r}, "
                                 f"stage {row.get('stage')!r}")
    header, merged, groups = merge_rows(header, rows, new_header, new_rows, series, stiffnesses, only)
    return (render(header, merged, line_end) if groups else None), groups


def plan(sources, into, series=None, stiffnesses=None, log=print, only=None):
    """{path: text} of what merging `sources` into the folder `into` changes. A source is a
    results folder (what `campaign.py run --results` writes: <series>/<stage>.json, copied, and
    CSVs, merged) or one CSV; CSVs merge into the file of the same name, a later source's onto
    an earlier's. `only`: the (series, stiffness) groups to take (groups()), or None for all."""
    writes = {}
    for source in sources:
        if os.path.isdir(source):
            for relative in stage_jsons(source, series, stiffnesses):
                target, text = os.path.join(into, relative), read_text(os.path.join(source, relative))
                old = read_text(target)
                if old != text:
                    writes[target] = text
                    log(f"merge: {relative} ({'replaced' if old is not None else 'new'})")
            csvs = [os.path.join(source, f) for f in sorted(os.listdir(source)) if f.endswith(".csv")]
        elif os.path.isfile(source):
            csvs = [source]
        else:
            raise ValueError(f"{source}: expected a results folder or a CSV file")
        for path in csvs:
            target = os.path.join(into, os.path.basename(path))
            text, groups = merge_file(path, target, series, stiffnesses, writes.get(target), only)
            if text is not None:  # a later source may take a file back to what it was
                if text != read_text(target):
                    writes[target] = text
                else:
                    writes.pop(target, None)
            for (name, (k, suffix)), status in groups.items():
                log(f"merge: {os.path.basename(target)} {name} {k:.0e}{suffix} ({status})".replace("e+0", "e"))
    return writes


def groups(results, series=None, stiffnesses=None):
    """The (series, stiffness) groups of the rows of a results folder's CSVs that are wanted: what
    merging that folder lands, so that tables made from the campaign's root, which also holds
    chains still running, are taken for those groups alone (land.sh)."""
    out = set()
    for name in sorted(os.listdir(results)):
        if name.endswith(".csv"):
            out |= {key(r) for r in read(os.path.join(results, name))[1]
                    if r.get("series") and stiffness(r) and wanted(r, series, stiffnesses)}
    return out


def stage_jsons(results, series=None, stiffnesses=None):
    """<series>/<stage>.json paths under a results folder, of the series and stiffnesses asked for."""
    for name in sorted(os.listdir(results)):
        folder = os.path.join(results, name)
        if os.path.isdir(folder) and (not series or any(fnmatch.fnmatchcase(name, p) for p in series)):
            for entry in sorted(os.listdir(folder)):
                k = stiffness({"stage": entry})
                if entry.endswith(".json") and (not stiffnesses or (k and k[0] in stiffnesses)):
                    yield os.path.join(name, entry)


def read_text(path):
    try:
        with open(path, newline="") as f:
            return f.read()
    except FileNotFoundError:
        return None
