"""Issue 7's targets, each against the seed tables of docs/reproducing.md (for scripts/reproducing-tables
--targets): how many seeds meet it, which, and the range of ours.

The seed tables are themselves generated from runs' results.json, and are read back here rather
than the runs, so that a run whose folder is gone (runs/ is not in git) still counts by its row.
One run per seed counts: the first row of that seed, in table order, whose settings are the
graph's own defaults (the full trial counts: a `trials=10` row, or one with another behaviour
option, is not the study the targets are set for).
"""
import pathlib
import re

import yaml

GRAPHS = pathlib.Path(__file__).resolve().parent.parent / "graphs"
CHAPTER_GRAPHS = {"4": "ch4_push.yaml", "5": "ch5_multimodal.yaml", "6": "ch6_dependency.yaml"}
FULL_STUDY_SECONDS = 15 * 60  # issue 7: the full chapter-5 study on a 2-core machine


def parse_table(text):
    """[{column: cell}] of a markdown table's run rows (those whose first cell is a `run`)."""
    lines = [line for line in text.splitlines() if line.startswith("|")]
    if not lines:
        return []
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    rows = []
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if cells and cells[0].startswith("`") and len(cells) == len(header):
            rows.append(dict(zip(header, cells)))
    return rows


def graph_defaults(chapter):
    with open(GRAPHS / CHAPTER_GRAPHS[chapter]) as f:
        return yaml.safe_load(f).get("params", {})


def at_defaults(settings, defaults):
    """Whether a row's settings cell ("defaults" or "`k=v`, `k=v`") changes none of the graph's params."""
    if settings == "defaults":
        return True
    for item in re.findall(r"`([^`]*)`", settings):
        name, _, value = item.partition("=")
        try:
            given = yaml.safe_load(value)
        except yaml.YAMLError:  # not a value the graph could have had as its default
            return False
        if name not in defaults or given != defaults[name]:
            return False
    return True


def one_row_per_seed(rows, chapter):
    defaults = graph_defaults(chapter)
    chosen = {}
    for row in rows:
        if at_defaults(row["settings"], defaults) and row["seed"] not in chosen:
            chosen[row["seed"]] = row
    def seed_order(row):  # by seed, a row without one last
        return (0, int(row["seed"])) if row["seed"].isdigit() else (1, 0)
    return sorted(chosen.values(), key=seed_order)


def leading_int(cell):
    """7 of '7 of 12', 28 of '28/30', 1 of '1 (bed_riser)', 2567 of '2567 s'."""
    m = re.match(r"\s*(\d+)", cell)
    return int(m.group(1)) if m else None


def number(cell):
    try:
        return float(cell)
    except ValueError:
        return None


# (chapter, target as the issue sets it, the thesis's result, the column, its value, the test)
TARGETS = [
    ("4", "3 outcome classes", "3", "outcome classes", leading_int, lambda v: v == 3),
    ("4", "containers and non-containers, 0 wrong", "0 wrong", "wrong", leading_int, lambda v: v == 0),
    ("4", "novel objects >= 19 of 20", "19 of 20", "novel", leading_int, lambda v: v >= 19),
    ("5", ">= 7 of 12 combinations above their baseline", "7 of 12", "above baseline", leading_int,
     lambda v: v >= 7),
    ("5", "unified: <= 1 wrong", "1 wrong", "unified: wrong", leading_int, lambda v: v <= 1),
    ("5", "unified: IG >= 0.75", "about 0.75", "unified: IG", number, lambda v: v >= 0.75),
    ("5", "novel objects >= 29 of 30", "29 of 30", "novel", leading_int, lambda v: v >= 29),
    ("5", "the full study in under 15 minutes on 2 cores", "–", "wall", leading_int,
     lambda v: v < FULL_STUDY_SECONDS),
    ("6", "<= 1 wrong", "1 wrong", "wrong", leading_int, lambda v: v <= 1),
]


def value_range(values, column):
    low, high = min(values), max(values)
    if column == "wall":
        return f"{low:.0f}-{high:.0f} s" if low != high else f"{low:.0f} s"
    if column == "unified: IG":
        return f"{low:.2f}-{high:.2f}" if low != high else f"{low:.2f}"
    return f"{low:g}-{high:g}" if low != high else f"{low:g}"


def targets_table(chapter_rows):
    """The table, from {chapter: its seed table's rows}; chapters without rows are left out."""
    out = ["| chapter | target (issue 7) | thesis | seeds that meet it | ours, over those seeds |",
           "|---|---|---|---|---|"]
    for chapter, target, thesis, column, read, meets in TARGETS:
        rows = one_row_per_seed(chapter_rows.get(chapter, []), chapter)
        read_rows = [(r["seed"], read(r[column])) for r in rows if read(r[column]) is not None]
        if not read_rows:
            continue
        met = [seed for seed, v in read_rows if meets(v)]
        seeds = f" (seeds {', '.join(met)})" if met and len(met) < len(read_rows) else ""
        out.append(f"| {chapter} | {target} | {thesis} | {len(met)} of {len(read_rows)}{seeds} | "
                   f"{value_range([v for _, v in read_rows], column)} |")
    out += ["", "One run per seed: the first row of that seed in the chapter's seed table whose settings are",
            "the graph's defaults, so at the thesis's trial counts. Wall times as that table has them.", ""]
    return "\n".join(out)

