#!/usr/bin/env python3
"""The figures of docs/performance.md, drawn from its own tables (stdlib only).

    tools/perfplots.py [--doc docs/performance.md] [--out docs/img]

tools/bench.py --write-docs writes its tables between the <!-- bench:NAME -->
markers of docs/performance.md and then calls write_plots, so the figures
show exactly the figures of the tables; this command redraws them from the
tables without rendering anything. It writes

  docs/img/bench-aa.svg    PSNR against camera rays per pixel, one panel per
                           bench scene, a line per anti-aliasing threshold
                           through levels 2 to 4, levels 0 and 1, and
                           POV-Ray's method 2 where the pov section has it
  docs/img/bench-soft.svg  CPU time and PSNR against soft-light softness

and, for a caller that has the rows, jobs_figure draws speed-up against the
number of tracer processes from rows of (processes n, wall seconds,
speed-up): n a whole number >= 1, wall seconds > 0, speed-up the wall time
of one process over that of n (computed from the n = 1 row when None).
write_jobs_plot writes it as docs/img/bench-jobs.svg.

Every row a figure plots is one point (svgplot's class="point" markers);
the reference rows of the error tables (PSNR inf) are drawn in the "inf"
band above the axis.
"""
import argparse
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import svgplot  # noqa: E402

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
THRESHOLDS = ["0", "0.1", "0.3", "0.6"]
AA_FILE, SOFT_FILE, JOBS_FILE = "bench-aa.svg", "bench-soft.svg", "bench-jobs.svg"


class PlotError(Exception):
    pass


# ---- reading the tables ----

def bench_sections(text):
    """{name: text} of every <!-- bench:NAME --> ... <!-- /bench:NAME --> section."""
    return {m.group(1): m.group(2) for m in re.finditer(r"<!-- bench:(\w+) -->\n(.*?)<!-- /bench:\1 -->", text, re.S)}


def markdown_tables(text):
    """Every Markdown table in TEXT as a list of rows, each a {header: cell} dict."""
    tables, lines = [], text.splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("|") and i + 1 < len(lines) and re.match(r"^\|[\s:|-]+\|$", lines[i + 1]):
            headers = [c.strip() for c in lines[i].strip().strip("|").split("|")]
            rows = []
            i += 2
            while i < len(lines) and lines[i].startswith("|"):
                cells = [c.strip() for c in lines[i].strip().strip("|").split("|")]
                rows.append(dict(zip(headers, cells)))
                i += 1
            tables.append((headers, rows))
        else:
            i += 1
    return tables


def table_with(section_name, text, columns):
    """The rows of the first table of the section that has every one of COLUMNS."""
    tables = markdown_tables(text)
    for headers, rows in tables:
        if all(c in headers for c in columns):
            return rows
    found = "; ".join(", ".join(h) for h, _ in tables) or "no table"
    raise PlotError("docs/performance.md, section bench:%s: no table with the columns %s (found: %s)" % (
        section_name, ", ".join(columns), found))


def cell_number(row, column, where):
    text = row[column]
    if text == "inf":
        return math.inf
    try:
        return float(text)
    except ValueError:
        raise PlotError("%s: %s is %r, not a number" % (where, column, text))


# ---- anti-aliasing ----

AA_COLUMNS = ["scene", "level", "threshold", "rays/pixel", "PSNR dB"]
POV_COLUMNS = ["scene", "POV-Ray rays/pixel", "POV-Ray PSNR dB"]


def aa_point(row, where):
    rays, psnr = cell_number(row, "rays/pixel", where), cell_number(row, "PSNR dB", where)
    threshold = row["threshold"]
    title = "%s, level %s%s: %s rays/pixel, PSNR %s dB" % (
        row["scene"], row["level"], "" if threshold == "-" else ", threshold " + threshold, row["rays/pixel"],
        row["PSNR dB"])
    return svgplot.Point(rays, psnr, title, row["level"])


def aa_series_name(row, where):
    if row["threshold"] == "-":
        return "levels 0, 1"
    if row["threshold"] not in THRESHOLDS:
        raise PlotError("%s: threshold %s is none of %s" % (where, row["threshold"], ", ".join(THRESHOLDS)))
    return "threshold " + row["threshold"] + (" (default)" if row["threshold"] == "0.3" else "")


def aa_legend(with_pov):
    entries = [svgplot.Series("levels 0, 1", [], 6)]
    entries += [svgplot.Series("threshold %s%s" % (t, " (default)" if t == "0.3" else ""), [], i)
                for i, t in enumerate(THRESHOLDS)]
    if with_pov:
        entries.append(svgplot.Series("POV-Ray 3.7 method 2, +A0.3 +R4", [], 4, line=False))
    return entries


def aa_figure(rows, pov_rows=None):
    """One panel per scene: PSNR against rays per pixel for each row of the aa table."""
    legend = aa_legend(bool(pov_rows))
    styles = {s.name: s for s in legend}
    panels, by_scene = [], {}
    for number, row in enumerate(rows, 1):
        where = "bench:aa, row %d" % number
        if row["scene"] not in by_scene:
            by_scene[row["scene"]] = {}
        name = aa_series_name(row, where)
        by_scene[row["scene"]].setdefault(name, []).append(aa_point(row, where))
    pov = {}
    for number, row in enumerate(pov_rows or [], 1):
        where = "bench:pov, row %d" % number
        x, y = cell_number(row, "POV-Ray rays/pixel", where), cell_number(row, "POV-Ray PSNR dB", where)
        pov[row["scene"]] = svgplot.Point(x, y, "%s, POV-Ray +AM2 +A0.3 +R4: %s rays/pixel, PSNR %s dB" % (
            row["scene"], row["POV-Ray rays/pixel"], row["POV-Ray PSNR dB"]))
    for scene, groups in by_scene.items():
        series = [svgplot.Series(name, points, styles[name].style) for name, points in groups.items()]
        if scene in pov:
            series.append(svgplot.Series(legend[-1].name, [pov[scene]], 4, line=False))
        xs = [p.x for s in series for p in s.points]
        ys = [p.y for s in series for p in s.points]
        panels.append(svgplot.Panel(scene, svgplot.Axis("camera rays per pixel (log scale)", xs, log=True),
                                    svgplot.Axis("PSNR (dB)", ys), series))
    subtitle = ("Error against level 4 at threshold 0 (drawn at inf: it is the reference); labels are levels. "
                "320 x 240, jitter 0.05.")
    if pov:
        subtitle += " POV-Ray against its own +A0.0 +R5."
    return svgplot.figure("Anti-aliasing: error against cost, per bench scene", panels, legend, 3, subtitle)


# ---- soft lights ----

SOFT_COLUMNS = ["softness", "shadow rays/pixel", "CPU s", "PSNR dB"]


def soft_figure(rows):
    """CPU seconds and PSNR against softness, a point per row of the soft table."""
    cost, error = [], []
    for number, row in enumerate(rows, 1):
        where = "bench:soft, row %d" % number
        n = cell_number(row, "softness", where)
        title = "softness %s: %s shadow rays/pixel, %s CPU s, PSNR %s dB" % (
            row["softness"], row["shadow rays/pixel"], row["CPU s"], row["PSNR dB"])
        cost.append(svgplot.Point(n, cell_number(row, "CPU s", where), title))
        error.append(svgplot.Point(n, cell_number(row, "PSNR dB", where), title))
    softness = [p.x for p in cost]
    ticks = [float(t) for t in range(int(min(softness)), int(max(softness)) + 1)] if softness else None
    x_label = "softness n: (n + 1)\u00b2 shadow rays a point"
    panels = [
        svgplot.Panel("cost", svgplot.Axis(x_label, softness, ticks=ticks),
                      svgplot.Axis("CPU time (s)", [p.y for p in cost], include_zero=True),
                      [svgplot.Series("CPU s", cost, 0)]),
        svgplot.Panel("error", svgplot.Axis(x_label, softness, ticks=ticks),
                      svgplot.Axis("PSNR (dB)", [p.y for p in error]), [svgplot.Series("PSNR dB", error, 1)]),
    ]
    return svgplot.figure("Soft light-sources: cost and error against softness", panels, [], 2,
                          "scenes/bench/soft.rl at 320 x 240; error against softness 12 (169 shadow rays a point).")


# ---- processes ----

def jobs_rows(rows):
    """Checked (n, wall seconds, speed-up) rows, sorted by n; a speed-up of
    None is computed from the n = 1 row."""
    checked = []
    for number, row in enumerate(rows, 1):
        if len(row) != 3:
            raise PlotError("jobs row %d: %r is not (processes, wall seconds, speed-up)" % (number, row))
        n, wall, speedup = row
        if not isinstance(n, int) or isinstance(n, bool) or n < 1:
            raise PlotError("jobs row %d: the number of processes %r is not a whole number >= 1" % (number, n))
        if not (isinstance(wall, (int, float)) and math.isfinite(wall) and wall > 0):
            raise PlotError("jobs row %d: wall seconds %r is not a positive number" % (number, wall))
        checked.append((n, float(wall), speedup))
    if len({n for n, _, _ in checked}) != len(checked):
        raise PlotError("jobs rows: a number of processes appears twice")
    checked.sort()
    one = [wall for n, wall, _ in checked if n == 1]
    result = []
    for n, wall, speedup in checked:
        if speedup is None:
            if not one:
                raise PlotError("jobs rows: no row for 1 process to compute the speed-up from")
            speedup = one[0] / wall
        if not (isinstance(speedup, (int, float)) and math.isfinite(speedup) and speedup > 0):
            raise PlotError("jobs row for %d processes: speed-up %r is not a positive number" % (n, speedup))
        result.append((n, wall, float(speedup)))
    return result


def jobs_figure(rows, subtitle=None):
    """Speed-up against the number of processes, a point per row, and the ideal line (n times)."""
    rows = jobs_rows(rows)
    if not rows:
        raise PlotError("jobs rows: none to plot")
    points = [svgplot.Point(n, s, "%d process%s: %s s wall, speed-up %s" % (
        n, "" if n == 1 else "es", svgplot.number(wall), svgplot.number(s))) for n, wall, s in rows]
    ns = [float(n) for n, _, _ in rows]
    ideal = [svgplot.Point(n, n, "ideal") for n in ns]
    top = max(max(ns), max(p.y for p in points))
    step = max(1, int(math.ceil(top / 8)))
    y_ticks = [float(t) for t in range(0, int(math.ceil(top / step)) * step + 1, step)]
    x_ticks = [1.0] + [float(t) for t in range(step, int(max(ns)) + step, step) if t > 1]
    if len(x_ticks) == 1:
        x_ticks.append(2.0)
    measured = svgplot.Series("measured", points, 0)
    perfect = svgplot.Series("ideal: n times", ideal, 6, dashed=True, marker=False)
    panel = svgplot.Panel("", svgplot.Axis("tracer processes n (-j)", ns, ticks=x_ticks),
                          svgplot.Axis("speed-up (wall time of 1 / of n)", [p.y for p in points], ticks=y_ticks),
                          [perfect, measured])
    return svgplot.figure("Speed-up against the number of processes", [panel], [measured, perfect], 1, subtitle,
                          panel_width=480)


# ---- writing ----

def write_file(path, text):
    with open(path, "w", encoding="utf-8", newline="\n") as f:
        f.write(text)
    return path


def write_plots(doc_text, out_dir):
    """Draws the figures of the aa and soft sections of DOC_TEXT into OUT_DIR; returns the paths written."""
    sections = bench_sections(doc_text)
    written = []
    os.makedirs(out_dir, exist_ok=True)
    if "aa" in sections:
        rows = table_with("aa", sections["aa"], AA_COLUMNS)
        pov_rows = None
        if "pov" in sections and "POV-Ray PSNR dB" in sections["pov"]:
            pov_rows = table_with("pov", sections["pov"], POV_COLUMNS)
        written.append(write_file(os.path.join(out_dir, AA_FILE), aa_figure(rows, pov_rows)))
    if "soft" in sections:
        rows = table_with("soft", sections["soft"], SOFT_COLUMNS)
        written.append(write_file(os.path.join(out_dir, SOFT_FILE), soft_figure(rows)))
    return written


def write_jobs_plot(rows, out_dir, subtitle=None):
    """Writes jobs_figure(ROWS) as OUT_DIR/bench-jobs.svg; returns its path."""
    os.makedirs(out_dir, exist_ok=True)
    return write_file(os.path.join(out_dir, JOBS_FILE), jobs_figure(rows, subtitle))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--doc", default=os.path.join(TOP, "docs", "performance.md"))
    parser.add_argument("--out", default=os.path.join(TOP, "docs", "img"))
    args = parser.parse_args()
    try:
        with open(args.doc, encoding="utf-8") as f:
            text = f.read()
        for path in write_plots(text, args.out):
            print("perfplots: wrote %s" % os.path.relpath(path))
    except (PlotError, OSError) as e:
        raise SystemExit("perfplots: %s" % e)


if __name__ == "__main__":
    main()
