"""Prints a sweep table (CSV or JSON lines) without its wall_time column, for comparisons."""
import csv
import json
import sys

path = sys.argv[1]
with open(path, newline="") as f:
    if path.endswith(".jsonl"):
        for line in f:
            row = json.loads(line)
            row.pop("wall_time", None)
            print(json.dumps(row))
    else:
        rows = list(csv.reader(f))
        drop = rows[0].index("wall_time") if "wall_time" in rows[0] else None
        out = csv.writer(sys.stdout, lineterminator="\n")
        for row in rows:
            out.writerow([c for k, c in enumerate(row) if k != drop])
