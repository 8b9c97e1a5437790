#!/usr/bin/env python3
"""Flights' summary.json side by side with the paper's numbers (flight.sh prints it after a
resolved flight, beside its bemt twin).

    deploy/compare_flights.py [--markdown] [--table FILE] SUMMARY.json [SUMMARY.json ...]

Rows, formats and the paper's numbers with their sources come from FILE (default
services/recorder/report/data/paper_table.json, the flight report's own table), so the
comparison and each flight's report/summary.md show the same rows. A column per summary,
named by its fidelity; "-" where a summary has no such number (or -1, its "never").
"""
import json
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_TABLE = os.path.join(HERE, "..", "services", "recorder", "report", "data", "paper_table.json")


def value_of(summary, dotted_key):
    node = summary
    for key in dotted_key.split("."):
        if not isinstance(node, dict) or key not in node:
            return None
        node = node[key]
    return node if isinstance(node, (int, float)) and not isinstance(node, bool) else None


def cell(summary, row):
    value = value_of(summary, row["key"])
    return "-" if value is None or value == -1 else row["format"] % value


def parse(argv):
    markdown, table, paths = False, DEFAULT_TABLE, []
    args = iter(argv[1:])
    for arg in args:
        if arg == "--markdown":
            markdown = True
        elif arg == "--table":
            table = next(args, None)
            if table is None:
                raise ValueError("--table needs a file")
        elif arg.startswith("-"):
            raise ValueError("unknown option " + arg)
        else:
            paths.append(arg)
    if not paths:
        raise ValueError("no summary.json given")
    return markdown, table, paths


def load(path, what):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        raise ValueError(f"{path}: cannot read the {what}: {e}")


def main(argv):
    try:
        markdown, table_path, paths = parse(argv)
        table = load(table_path, "table")
        rows = table["rows"]
        for i, row in enumerate(rows):
            for key in ("key", "label", "format", "paper_text", "source"):
                if key not in row:
                    raise ValueError(f"{table_path}: rows[{i}]: missing {key}")
        flights = [load(path, "summary") for path in paths]
    except ValueError as e:
        print(f"compare_flights: {e}", file=sys.stderr)
        print(__doc__.strip(), file=sys.stderr)
        return 2
    names = [f.get("fidelity", os.path.basename(os.path.dirname(os.path.abspath(p))) or "?")
             for f, p in zip(flights, paths)]
    if markdown:
        print("| quantity | paper | " + " | ".join(names) + " | paper's source |")
        print("| --- | --- | " + " | ".join("---" for _ in names) + " | --- |")
        for row in rows:
            cells = [cell(f, row) for f in flights]
            print(f"| {row['label'].strip()} | {row['paper_text']} | " + " | ".join(cells) + f" | {row['source']} |")
    else:
        print(f"{'':52s} {'paper':>12s} " + " ".join(f"{n:>12s}" for n in names))
        for row in rows:
            paper = row["format"] % row["paper_value"] if "paper_value" in row else "-"
            cells = [cell(f, row) for f in flights]
            print(f"{row['label']:52s} {paper:>12s} " + " ".join(f"{c:>12s}" for c in cells))
        print(f"\npaper: {table['reference']}; sources per row in {os.path.relpath(table_path)}"
              " (compare_flights.py --markdown shows them)")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
