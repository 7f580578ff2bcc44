"""The committed per-run rows of a summary (outcomes.csv, runs.csv) for runs
whose files are not on this machine. A run file lives where it was made and
is lost with that machine's /tmp; its row in the committed table is what the
summary knows of it. A summary measures every run it finds afresh and keeps
the committed row of each run it does not find, so a queue that resumes on a
new machine adds to the table instead of starting it again.
"""
import csv
import os


def parse(text):
    """A CSV cell as the summaries use it: '' is None, numbers are numbers."""
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def committed_rows(path, key):
    """{key(row): row} of the table at path (parsed cells), {} if there is none."""
    if not os.path.exists(path):
        return {}
    with open(path, newline="") as f:
        rows = [{k: parse(v) for k, v in r.items()} for r in csv.DictReader(f)]
    return {key(r): r for r in rows}


def write_rows(path, rows):
    """rows to path with every column any row has, in first-seen order."""
    names = list(dict.fromkeys(k for r in rows for k in r))
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=names)
        w.writeheader()
        w.writerows(rows)
