#!/usr/bin/python3
"""Counts the rows of docs/results/thesis-claims.md per verdict and section.

Every table row of the file (outside fenced blocks and the count itself) is one claim of the
thesis; its verdict is the cell of the column headed "agrees", which must begin with one of the five verdicts: "yes", "partly", "no",
"not measured" or "not measurable" (followed by a reason). A row whose verdict begins with
anything else is an error (exit status 1, naming the line).

Prints one markdown table: per section (the file's "## " headings) the number of rows and of
each verdict, and the total. With --check, also compares that table with the one in the file
between the markers

    <!-- claims-count: begin -->
    <!-- claims-count: end -->

and exits 1 if they differ; with --write, replaces it.

Usage:
  claims_count.py [FILE] [--check | --write]      # FILE: docs/results/thesis-claims.md
"""

import argparse
import pathlib
import re
import sys

VERDICTS = ["yes", "partly", "no", "not measured", "not measurable"]
BEGIN = "<!-- claims-count: begin -->"
END = "<!-- claims-count: end -->"
DEFAULT = pathlib.Path(__file__).resolve().parent / "thesis-claims.md"


def Cells(line):
    """The cells of a markdown table row (no escaped pipes are used in the file)."""
    return [c.strip() for c in line.strip().strip("|").split("|")]


def Verdict(cell):
    """The verdict a cell begins with, or None."""
    text = cell.lower().lstrip("*_ ")
    # longest first: "not measurable" before "not measured" before "no"
    for verdict in sorted(VERDICTS, key=len, reverse=True):
        if re.match(re.escape(verdict) + r"(?![a-z])", text):
            return verdict
    return None


def Count(text, path):
    """[(section, {verdict: rows})] in file order; raises ValueError on a bad verdict."""
    sections = []
    column = None  # index of the "agrees" column of the current table
    skipping = None  # the end of a fenced block or of the count's own table being skipped
    for number, line in enumerate(text.split("\n"), 1):
        if skipping is not None:
            if line.strip().startswith(skipping):
                skipping = None
            continue
        if line.strip().startswith("```"):
            skipping = "```"
            continue
        if line.strip() == BEGIN:
            skipping = END
            continue
        if line.startswith("## "):
            sections.append((line[3:].strip(), {v: 0 for v in VERDICTS}))
            column = None
            continue
        if not line.startswith("|"):
            column = None
            continue
        cells = Cells(line)
        if column is None:  # the header row of a table
            if "agrees" not in cells:
                raise ValueError(f"{path}:{number}: a table without an 'agrees' column")
            column = cells.index("agrees")
            continue
        if all(re.fullmatch(r":?-+:?", c) for c in cells):
            continue  # the separator row
        if not sections:
            raise ValueError(f"{path}:{number}: a table row before the first section")
        if len(cells) <= column:
            raise ValueError(f"{path}:{number}: the row has no 'agrees' cell")
        verdict = Verdict(cells[column])
        if verdict is None:
            raise ValueError(f"{path}:{number}: the verdict '{cells[column][:40]}' begins with "
                             f"none of {', '.join(VERDICTS)}")
        sections[-1][1][verdict] += 1
    return [(name, counts) for name, counts in sections if sum(counts.values())]


def Table(sections):
    """The count as a markdown table."""
    lines = ["| section | rows | " + " | ".join(VERDICTS) + " |",
             "|---|" + "---|" * (len(VERDICTS) + 1)]
    total = {v: 0 for v in VERDICTS}
    for name, counts in sections:
        lines.append(f"| {name} | {sum(counts.values())} | " +
                     " | ".join(str(counts[v]) for v in VERDICTS) + " |")
        for v in VERDICTS:
            total[v] += counts[v]
    lines.append(f"| **all** | **{sum(total.values())}** | " +
                 " | ".join(f"**{total[v]}**" for v in VERDICTS) + " |")
    return "\n".join(lines)


def Main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("file", nargs="?", default=str(DEFAULT))
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--check", action="store_true",
                      help="fail if the table in the file differs from the count")
    mode.add_argument("--write", action="store_true", help="write the count into the file")
    args = parser.parse_args()
    path = pathlib.Path(args.file)
    text = path.read_text()
    try:
        table = Table(Count(text, path))
    except ValueError as e:
        print(f"claims_count.py: {e}", file=sys.stderr)
        return 1
    print(table)
    if not (args.check or args.write):
        return 0
    if text.count(BEGIN) != 1 or text.count(END) != 1:
        print(f"claims_count.py: {path}: needs one '{BEGIN}' and one '{END}'", file=sys.stderr)
        return 1
    head, rest = text.split(BEGIN)
    old, tail = rest.split(END)
    if args.write:
        path.write_text(f"{head}{BEGIN}\n{table}\n{END}{tail}")
        return 0
    if old.strip() != table:
        print(f"claims_count.py: {path}: the count between the markers is stale; run "
              f"docs/results/claims_count.py --write", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(Main())
