"""The figures of docs/performance.md (tools/perfplots.py, tools/svgplot.py):
the committed SVG files are well-formed XML with one data point per table
row they plot, carrying that row's values, and are what the tables draw now;
the speed-up figure draws its documented rows; ticks and errors are exact."""
import math
import os
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

SOURCE = os.environ.get("RAYLAB_SOURCE_DIR") or os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(SOURCE, "tools"))
import perfplots  # noqa: E402
import svgplot  # noqa: E402

SVG = "{http://www.w3.org/2000/svg}"
DOC = os.path.join(SOURCE, "docs", "performance.md")
IMAGES = os.path.join(SOURCE, "docs", "img")


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def points(svg_text):
    """(panel, series, x, y) of every data point, from well-formed SVG."""
    root = ET.fromstring(svg_text)
    if root.tag != SVG + "svg":
        raise AssertionError("the root element is %s, not svg" % root.tag)
    found = []
    for element in root.iter():
        if element.get("class") == "point":
            found.append((element.get("data-panel"), element.get("data-series"), element.get("data-x"),
                          element.get("data-y")))
            if element.find(SVG + "title") is None:
                raise AssertionError("a point without a <title>: %s" % (found[-1],))
    return found


def value(text):
    return "inf" if text == "inf" else svgplot.number(float(text))


class CommittedFigures(unittest.TestCase):
    def setUp(self):
        self.doc = read(DOC)
        self.sections = perfplots.bench_sections(self.doc)

    def test_the_aa_figure_has_a_point_per_row_of_the_aa_and_pov_tables(self):
        rows = perfplots.table_with("aa", self.sections["aa"], perfplots.AA_COLUMNS)
        self.assertGreaterEqual(len(rows), 5 * 14)
        expected = []
        for row in rows:
            series = ("levels 0, 1" if row["threshold"] == "-" else
                      "threshold " + row["threshold"] + (" (default)" if row["threshold"] == "0.3" else ""))
            expected.append((row["scene"], series, value(row["rays/pixel"]), value(row["PSNR dB"])))
        if "POV-Ray PSNR dB" in self.sections.get("pov", ""):
            for row in perfplots.table_with("pov", self.sections["pov"], perfplots.POV_COLUMNS):
                expected.append((row["scene"], "POV-Ray 3.7 method 2, +A0.3 +R4", value(row["POV-Ray rays/pixel"]),
                                 value(row["POV-Ray PSNR dB"])))
        got = points(read(os.path.join(IMAGES, "bench-aa.svg")))
        self.assertEqual(sorted(got), sorted(expected))
        self.assertIn(("spheres", "threshold 0", "64.06", "inf"), got)

    def test_the_soft_figure_has_a_cost_and_an_error_point_per_row(self):
        rows = perfplots.table_with("soft", self.sections["soft"], perfplots.SOFT_COLUMNS)
        self.assertEqual([r["softness"] for r in rows], ["0", "1", "2", "3", "4", "5", "6"])
        expected = [("cost", "CPU s", value(r["softness"]), value(r["CPU s"])) for r in rows]
        expected += [("error", "PSNR dB", value(r["softness"]), value(r["PSNR dB"])) for r in rows]
        self.assertEqual(sorted(points(read(os.path.join(IMAGES, "bench-soft.svg")))), sorted(expected))

    def test_the_committed_figures_are_what_the_tables_draw(self):
        with tempfile.TemporaryDirectory() as out:
            written = perfplots.write_plots(self.doc, out)
            self.assertEqual(sorted(os.path.basename(p) for p in written), ["bench-aa.svg", "bench-soft.svg"])
            for path in written:
                self.assertEqual(read(path), read(os.path.join(IMAGES, os.path.basename(path))),
                                 "%s is out of date: run tools/perfplots.py" % os.path.basename(path))

    def test_performance_md_links_the_figures_above_their_tables(self):
        for name, heading, section in (("bench-aa.svg", "### Anti-aliasing", "aa"),
                                       ("bench-soft.svg", "### Soft light-sources", "soft")):
            link = self.doc.index("](img/%s)" % name)
            self.assertLess(self.doc.index(heading), link)
            self.assertLess(link, self.doc.index("<!-- bench:%s -->" % section))


class SpeedUp(unittest.TestCase):
    def test_a_point_per_row_and_the_ideal_line(self):
        svg = perfplots.jobs_figure([(1, 10.0, 1.0), (2, 5.2, 1.92), (4, 2.8, 3.57)], "a test")
        self.assertEqual(points(svg), [("", "measured", "1", "1"), ("", "measured", "2", "1.92"),
                                       ("", "measured", "4", "3.57")])
        self.assertIn('stroke-dasharray="5 4"', svg)
        self.assertIn("1 process: 10 s wall, speed-up 1", svg)
        self.assertIn("4 processes: 2.8 s wall, speed-up 3.57", svg)

    def test_the_speed_up_is_computed_from_one_process_when_absent(self):
        self.assertEqual(perfplots.jobs_rows([(4, 2.5, None), (1, 10, None), (2, 4.0, None)]),
                         [(1, 10.0, 1.0), (2, 4.0, 2.5), (4, 2.5, 4.0)])
        svg = perfplots.jobs_figure([(1, 10, None), (2, 4.0, None)])
        self.assertEqual([p[3] for p in points(svg)], ["1", "2.5"])

    def test_bad_rows_are_refused_with_the_reason(self):
        cases = [
            ([(0, 1.0, 1.0)], "jobs row 1: the number of processes 0 is not a whole number >= 1"),
            ([(1, 1.0, 1.0), (2.5, 1.0, 1.0)], "jobs row 2: the number of processes 2.5 is not a whole number >= 1"),
            ([(1, 0.0, 1.0)], "jobs row 1: wall seconds 0.0 is not a positive number"),
            ([(1, math.nan, 1.0)], "jobs row 1: wall seconds nan is not a positive number"),
            ([(1, 1.0, 1.0), (1, 2.0, 0.5)], "jobs rows: a number of processes appears twice"),
            ([(2, 1.0, None)], "jobs rows: no row for 1 process to compute the speed-up from"),
            ([(1, 1.0, -1.0)], "jobs row for 1 processes: speed-up -1.0 is not a positive number"),
            ([(1, 1.0)], "jobs row 1: (1, 1.0) is not (processes, wall seconds, speed-up)"),
            ([], "jobs rows: none to plot"),
        ]
        for rows, message in cases:
            with self.assertRaises(perfplots.PlotError, msg=message) as caught:
                perfplots.jobs_figure(rows)
            self.assertEqual(str(caught.exception), message)

    def test_written_as_bench_jobs_svg(self):
        with tempfile.TemporaryDirectory() as out:
            path = perfplots.write_jobs_plot([(1, 3.0, None), (2, 1.6, None)], out)
            self.assertEqual(os.path.basename(path), "bench-jobs.svg")
            self.assertEqual(len(points(read(path))), 2)


class Tables(unittest.TestCase):
    TEXT = ("x\n<!-- bench:aa -->\n| scene | level | threshold | rays/pixel | new column | PSNR dB |\n"
            "| --- | --- | --- | --- | --- | --- |\n| s | 0 | - | 1.00 | 7 | 22.2 |\n"
            "| s | 4 | 0 | 64.06 | 7 | inf |\n<!-- /bench:aa -->\n"
            "<!-- bench:soft -->\nnot run\n<!-- /bench:soft -->\n")

    def test_sections_and_columns_are_found_by_name(self):
        sections = perfplots.bench_sections(self.TEXT)
        self.assertEqual(sorted(sections), ["aa", "soft"])
        rows = perfplots.table_with("aa", sections["aa"], perfplots.AA_COLUMNS)
        self.assertEqual([(r["level"], r["rays/pixel"], r["PSNR dB"]) for r in rows],
                         [("0", "1.00", "22.2"), ("4", "64.06", "inf")])
        self.assertEqual(points(perfplots.aa_figure(rows)), [("s", "levels 0, 1", "1", "22.2"),
                                                            ("s", "threshold 0", "64.06", "inf")])

    def test_a_table_without_its_columns_is_an_error(self):
        with self.assertRaises(perfplots.PlotError) as caught:
            perfplots.write_plots(self.TEXT.replace("PSNR dB", "PSNR"), tempfile.gettempdir())
        self.assertEqual(str(caught.exception),
                         "docs/performance.md, section bench:aa: no table with the columns scene, level, threshold, "
                         "rays/pixel, PSNR dB (found: scene, level, threshold, rays/pixel, new column, PSNR)")

    def test_a_cell_that_is_not_a_number_is_an_error(self):
        rows = [{"scene": "s", "level": "2", "threshold": "0.3", "rays/pixel": "n/a", "PSNR dB": "30"}]
        with self.assertRaises(perfplots.PlotError) as caught:
            perfplots.aa_figure(rows)
        self.assertEqual(str(caught.exception), "bench:aa, row 1: rays/pixel is 'n/a', not a number")


class Axes(unittest.TestCase):
    def test_linear_ticks(self):
        self.assertEqual(svgplot.linear_ticks(22.2, 59.0), [20, 30, 40, 50, 60])
        self.assertEqual(svgplot.linear_ticks(0.03, 0.29, include_zero=True), [0, 0.1, 0.2, 0.3])
        self.assertEqual(svgplot.linear_ticks(30.1, 53.4), [30, 35, 40, 45, 50, 55])
        self.assertEqual(svgplot.linear_ticks(5, 5), [5, 6, 7, 8, 9, 10])

    def test_log2_ticks(self):
        self.assertEqual(svgplot.log2_ticks(1.0, 64.06), [1, 2, 4, 8, 16, 32, 64])
        self.assertEqual(svgplot.log2_ticks(1.21, 9.65), [1, 2, 4, 8, 16])
        with self.assertRaises(ValueError):
            svgplot.log2_ticks(0, 4)

    def test_numbers(self):
        self.assertEqual([svgplot.number(v) for v in (1.0, 0.1 + 0.2, 64.06, -0.0, math.inf)],
                         ["1", "0.3", "64.06", "0", "inf"])

    def test_points_sit_inside_their_panel(self):
        axis_x = svgplot.Axis("x", [1.0, 64.06], log=True)
        axis_y = svgplot.Axis("y", [20.0, 40.0, math.inf])
        frame = svgplot.PanelFrame(svgplot.Panel("p", axis_x, axis_y, []), 0, 0, svgplot.PANEL_WIDTH)
        self.assertEqual(frame.px(1.0), svgplot.MARGIN_LEFT + svgplot.PADDING)
        self.assertAlmostEqual(frame.px(64.0), svgplot.PANEL_WIDTH - svgplot.MARGIN_RIGHT - svgplot.PADDING)
        self.assertEqual(frame.py(20.0), svgplot.PANEL_HEIGHT - svgplot.MARGIN_BOTTOM - svgplot.PADDING)
        self.assertLess(frame.py(math.inf), frame.py(40.0) - 10)


if __name__ == "__main__":
    unittest.main(verbosity=2)
