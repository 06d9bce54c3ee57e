# SPDX-License-Identifier: MIT
"""The pieces of a made-up campaign root that the table tests write (test_table2_tables.py,
test_table2_tabulate.py): a JSON file in a folder made on the way, and a bulk value as the
engine's summary.json holds it."""
import json
import os


def write_json(path, value):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        json.dump(value, f)


def value(mean, err):
    return {"mean": mean, "err": err}
