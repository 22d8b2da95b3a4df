#!/usr/bin/env python3
"""Renders docs/performance.md from Google Benchmark JSON results (one file per bench program).

Naming convention of a benchmark: "<table>/<case...>/<implementation>". Rows of one table share
<table>; a row is a <case...>; columns are implementations, veer's first. Each cell is the median
time; cells of other implementations also show how many times slower (>1) or faster (<1) than veer.
User counters of veer's run (e.g. points, iterations) are shown after the times; when the other
implementations report counters too, every side's counters go to a second table below (case, side).
Each implementation also gets a "p95 / worst" column of its per-repetition times.

A program's prose comes from bench/<layer>/README.md: the text before its first "## " heading opens
the program's section, and each "## <table>" section (purpose, scene, columns, competitor, targets)
is placed under that table's heading, before the table. A heading may name several tables
("## a, b"); its text goes before the first of them. Sections that name no table of the results
follow the program's tables.
"""
import json
import pathlib
import re
import sys

# Tables whose second column is a baseline written in this repository (the published method or a
# plain implementation), not another library.
IN_HOUSE = {
    "inner_deletion": "the paper's multimap deletion, implemented here",
    "figure3_quickhull": "the same Qhull run without inner-voxel deletion",
    "depth_frame": "a naive ray caster",
}

# Tables whose competitor does not do the same work as veer's side; the README section says how.
OTHER_WORK = {
    "replan": "samples motions at OMPL's resolution (as MoveIt does); is given the local goal",
    "points_to_hulls": "no clustering, one hull of the centres",
    "octree_build": "octomap_keys inserts the same keys; the other two insert the raw points",
    "octree_query": "other queries on purpose",
    "gjk_penetrating": "FCL's contact query, not to veer's tolerance",
    "local_replan": "ompl_same_work does the same work; veer_built_per_call also builds its planner; ompl_simple_setup rebuilds SimpleSetup and samples motions",
}


def fmt_time(ns):
    if ns < 1e3:
        return f"{ns:.0f} ns"
    if ns < 1e6:
        return f"{ns / 1e3:.2f} µs"
    if ns < 1e9:
        return f"{ns / 1e6:.2f} ms"
    return f"{ns / 1e9:.2f} s"


def to_ns(value, unit):
    return value * {"ns": 1, "us": 1e3, "ms": 1e6, "s": 1e9}[unit]


def fmt_counter(v):
    if abs(v) >= 100 or v == int(v):
        return f"{v:.0f}"
    return f"{v:.3g}"


def tail_of(times):
    """(p95, worst) of a run's per-repetition times, None without repetitions. The p95 interpolates
    linearly between the two ranks around it (as numpy's default does), so that with few repetitions it is
    not simply the worst."""
    if not times:
        return None
    ranked = sorted(times)
    at = 0.95 * (len(ranked) - 1)
    low = int(at)
    high = min(low + 1, len(ranked) - 1)
    return ranked[low] + (at - low) * (ranked[high] - ranked[low]), ranked[-1]


def reps_text(repetitions):
    counts = sorted({len(t) for t in repetitions.values()})
    if not counts:
        return "the repetitions (the stored results keep no per-repetition times: no p95 or worst)"
    n = str(counts[0]) if len(counts) == 1 else f"{counts[0]}-{counts[-1]}"
    return f"{n} repetitions; p95 and worst of the repetitions' times"


def counter_table(cases, impls):
    """Rows (case, side) of every side's counters, for tables whose competitors report counters too."""
    names = []
    for results in cases.values():
        for impl in impls:
            for k in results.get(impl, (0, {}, None))[1]:
                if k not in names:
                    names.append(k)
    lines = ["_Counters of each side (medians over the repetitions; empty: that side does not report it):_", "",
             "| case | side | " + " | ".join(names) + " |", "|" + "---|" * (len(names) + 2)]
    for case, results in cases.items():
        for impl in impls:
            if impl not in results:
                continue
            counters = results[impl][1]
            lines.append("| " + " | ".join([case, impl] + [fmt_counter(counters[k]) if k in counters else ""
                                                          for k in names]) + " |")
    return lines + [""]


def render_program(path):
    data = json.loads(path.read_text())
    tables = {}  # table -> case -> impl -> (median ns, counters)
    impl_order = {}
    # Registration order (runs may be interleaved at random): tables, cases and columns as declared.
    order = lambda b: (b.get("family_index", 0), b.get("per_family_instance_index", 0))
    # Per-repetition times of each run (stored when bench-report keeps the repetitions, not only aggregates).
    repetitions = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "iteration":
            repetitions.setdefault(b.get("run_name", b["name"]), []).append(to_ns(b["real_time"], b["time_unit"]))
    has_aggregates = any(b.get("run_type") == "aggregate" for b in data["benchmarks"])
    for b in sorted(data["benchmarks"], key=order):
        if b.get("aggregate_name", "median") != "median" or (has_aggregates and b.get("run_type") != "aggregate"):
            continue
        name = b.get("run_name", b["name"])
        # Fixed iteration counts ("/iterations:60") and manual timing ("/manual_time") are part of the run
        # name, not of the case.
        parts = [p for p in name.split("/") if not p.startswith(("iterations:", "repeats:")) and p != "manual_time"]
        if len(parts) < 3:
            parts = [parts[0], "-", parts[-1]] if len(parts) == 2 else [parts[0], "-", "veer"]
        table, case, impl = parts[0], "/".join(parts[1:-1]), parts[-1]
        skip = {"name", "run_name", "run_type", "aggregate_name", "aggregate_unit", "family_index",
                "per_family_instance_index", "repetitions", "repetition_index", "threads",
                "iterations", "real_time", "cpu_time", "time_unit"}
        counters = {k: v for k, v in b.items() if k not in skip and isinstance(v, (int, float))}
        tail = tail_of(repetitions.get(name, []))
        tables.setdefault(table, {}).setdefault(case, {})[impl] = (to_ns(b["real_time"], b["time_unit"]), counters,
                                                                   tail)
        impl_order.setdefault(table, [])
        if impl not in impl_order[table]:
            impl_order[table].append(impl)
    ctx = data.get("context", {})
    run = (f"_{ctx.get('num_cpus', '?')} CPUs at {ctx.get('mhz_per_cpu', '?')} MHz, "
           f"{ctx.get('library_build_type', '?')} Google Benchmark, run {ctx.get('date', '?')}; "
           f"medians of {reps_text(repetitions)}._")
    blocks = {}  # table -> its heading and rows
    for table, cases in tables.items():
        lines = []
        impls = impl_order[table]
        base = "veer" if "veer" in impls else impls[0]
        impls = [base] + [i for i in impls if i != base]
        counter_names = []
        for case in cases.values():
            for k in case.get(base, (0, {}, None))[1]:
                if k not in counter_names:
                    counter_names.append(k)
        # When other columns have counters of their own, every side's counters go to a second table.
        others_count = any(results[i][1] for results in cases.values() for i in impls[1:] if i in results)
        per_side = counter_table(cases, impls) if others_count else []
        if others_count:
            counter_names = []
        lines.append(f"### {table}")
        lines.append("")
        header = ["case"] + impls + [f"{i} p95 / worst" for i in impls] + counter_names
        lines.append("| " + " | ".join(header) + " |")
        lines.append("|" + "---|" * len(header))
        for case, results in cases.items():
            row = [case]
            base_ns = results.get(base, (None, {}, None))[0]
            for impl in impls:
                if impl not in results:
                    row.append("—")
                    continue
                ns = results[impl][0]
                cell = fmt_time(ns)
                if impl != base and base_ns:
                    cell += f" ({ns / base_ns:.1f}x)"
                row.append(cell)
            for impl in impls:
                tail = results[impl][2] if impl in results else None
                row.append(f"{fmt_time(tail[0])} / {fmt_time(tail[1])}" if tail else "—")
            counters = results.get(base, (0, {}, None))[1]
            row += [fmt_counter(counters[k]) if k in counters else "" for k in counter_names]
            lines.append("| " + " | ".join(row) + " |")
        lines.append("")
        lines += per_side
        blocks[table] = (lines, impls)
    return run, blocks


def readme_sections(path):
    """(opening text, [(table names, section text)]) of a bench/<layer>/README.md."""
    if not path.exists():
        return "", []
    parts = re.split(r"^## (.+)$", path.read_text().strip(), flags=re.M)
    opening, sections = parts[0].strip(), []
    for heading, body in zip(parts[1::2], parts[2::2]):
        names = [n.strip().strip("`") for n in heading.split(",")]
        sections.append((names, body.strip()))
    return opening, sections


def competitor_summary(programs):
    """The header's list of tables without a competitor, with an in-house baseline, or with other work."""
    alone, in_house, differs = [], [], []
    for blocks in programs:
        for table, (_, impls) in blocks.items():
            if len(impls) == 1:
                alone.append(f"`{table}`")
            elif table in IN_HOUSE:
                in_house.append(f"`{table}` ({IN_HOUSE[table]})")
            if table in OTHER_WORK:
                differs.append(f"`{table}` ({OTHER_WORK[table]})")
    return [
        "A second column runs in the same binary on the same scene. Each table's **Competitor** paragraph "
        "says what that side does and exactly where its work differs from veer's:",
        "",
        f"- no competitor (veer's own figures only): {', '.join(alone)};",
        f"- an in-house baseline rather than another library: {', '.join(in_house)};",
        f"- a competitor that does other work than veer's side: {', '.join(differs)}.",
        "",
    ]


def main():
    results_dir, out = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    rendered = [(path.stem, *render_program(path)) for path in sorted(results_dir.glob("*_bench.json"))]
    doc = ["# veer performance", "",
           "Generated by `scripts/bench-report` from the Google Benchmark programs in `bench/` and their "
           "`bench/<layer>/README.md`; do not edit by hand.", ""]
    doc += competitor_summary([blocks for _, _, blocks in rendered])
    doc += ["Times are medians of the repetitions; `(Nx)` is that implementation's median divided by veer's (above 1: "
            "veer is faster). The `p95 / worst` columns are the 95th percentile (interpolated) and the slowest of the "
            "same repetitions, each repetition's time being its mean over its iterations; where a benchmark records "
            "every call (`p95_ms`, `worst_ms` counters) those are per call. `—`: the stored results of that program "
            "keep no per-repetition times yet. The machine is shared, so tails include other programs' load.",
            ""]
    for program, run, blocks in rendered:
        layer = program.removesuffix("_bench")
        opening, sections = readme_sections(pathlib.Path("bench") / layer / "README.md")
        doc += [f"## {program}", ""]
        if opening:
            doc += [opening, ""]
        doc += [run, ""]
        placed = set()
        for table, (lines, _) in blocks.items():
            doc += lines[:2]
            for names, body in sections:
                if names[0] == table or (table in names and names[0] not in blocks):
                    if not placed.intersection(names):
                        if len(names) > 1:
                            doc += ["_For the tables " + ", ".join(f"`{n}`" for n in names) + "._", ""]
                        doc += [body, ""]
                    placed.update(names)
            doc += lines[2:]
        for names, body in sections:
            if not placed.intersection(names):
                doc += [f"### {', '.join(names)}", "", body, ""]
    out.write_text("\n".join(doc).rstrip() + "\n")


if __name__ == "__main__":
    main()
