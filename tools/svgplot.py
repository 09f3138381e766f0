"""Small SVG charts of points and lines, in the standard library only.

A figure is a grid of panels under one title and one legend. Each panel has
an x and a y axis (linear, or logarithmic in base 2) and series of points;
a series may join its points with a line. Every data point is one marker
element with class "point" and the attributes data-panel (its panel's
title), data-series, data-x and data-y (the values as given), and a
<title> that browsers show on hover;
tests find the points by those. A y value of infinity (an error of zero
measured as PSNR) is drawn in a band above the axis marked with a gap and
the tick label "inf".

The style is plain on purpose: a white background (readable in dark
themes), light grid lines at the ticks, axis labels with units, markers that
differ in shape as well as colour (the Okabe-Ito palette, safe for colour
blindness), no shading or 3-D. tools/perfplots.py draws RayLab's benchmark
figures with it.
"""
import math
from xml.sax.saxutils import escape, quoteattr

# Okabe and Ito (2008), "Color Universal Design": distinguishable by most
# colour-blind readers; the shapes tell the series apart in grey too.
COLOURS = ["#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"]
MARKERS = ["circle", "square", "triangle", "diamond", "down", "cross"]

PANEL_WIDTH = 300
PANEL_HEIGHT = 230
MARGIN_LEFT = 56
MARGIN_RIGHT = 14
MARGIN_TOP = 26
MARGIN_BOTTOM = 42
INFINITY_BAND = 22
PADDING = 6  # between the axes and the first and last ticks, so markers clear the axis lines
FONT = 'font-family="Helvetica, Arial, sans-serif"'


def number(value):
    """A tick or data value as text: no trailing zeros, no exponent for everyday sizes."""
    if value == math.inf:
        return "inf"
    text = "%.6g" % value
    return "0" if text == "-0" else text


def nice_step(span, count):
    """The 1, 2 or 5 times a power of ten closest above span / count."""
    raw = span / count
    power = 10 ** math.floor(math.log10(raw))
    for factor in (1, 2, 5, 10):
        if raw <= factor * power * (1 + 1e-9):
            return factor * power
    return 10 * power


def linear_ticks(low, high, count=5, include_zero=False):
    """Evenly spaced round ticks covering [low, high] (and 0 when asked)."""
    if include_zero:
        low, high = min(low, 0.0), max(high, 0.0)
    if high <= low:
        high = low + (abs(low) or 1.0)
    step = nice_step(high - low, count)
    first = math.floor(low / step + 1e-9)
    last = math.ceil(high / step - 1e-9)
    return [round(i * step, 10) for i in range(first, last + 1)]


def log2_ticks(low, high):
    """Powers of two covering [low, high]; a value within 1 % of a power counts as on it."""
    if low <= 0:
        raise ValueError("a logarithmic axis needs positive values, not %s" % number(low))
    first = math.floor(math.log2(low) + 0.015)
    last = max(math.ceil(math.log2(high) - 0.015), first + 1)
    return [2.0 ** e for e in range(first, last + 1)]


class Axis:
    """An axis fitted to VALUES: its label (with the unit), its ticks, whether
    it is logarithmic (base 2), and whether infinite values get a band."""

    def __init__(self, label, values, log=False, include_zero=False, ticks=None):
        self.label = label
        self.log = log
        finite = [v for v in values if math.isfinite(v)]
        self.infinity = any(v == math.inf for v in values)
        if ticks is None:
            if not finite:
                finite = [1.0] if log else [0.0, 1.0]
            low, high = min(finite), max(finite)
            ticks = log2_ticks(low, high) if log else linear_ticks(low, high, include_zero=include_zero)
        self.ticks = ticks
        self.low, self.high = ticks[0], ticks[-1]

    def fraction(self, value):
        """Where VALUE lies between the first and the last tick, 0 to 1."""
        if self.log:
            return (math.log2(value) - math.log2(self.low)) / (math.log2(self.high) - math.log2(self.low))
        return (value - self.low) / (self.high - self.low)


class Point:
    def __init__(self, x, y, title, label=None):
        self.x, self.y, self.title, self.label = x, y, title, label


class Series:
    """Points drawn with one style (an index into COLOURS and MARKERS);
    LINE joins consecutive finite points, DASHED makes the line dashed."""

    def __init__(self, name, points, style, line=True, dashed=False, marker=True):
        self.name, self.points, self.style = name, points, style
        self.line, self.dashed, self.marker = line, dashed, marker


class Panel:
    def __init__(self, title, x_axis, y_axis, series, note=None):
        self.title, self.x_axis, self.y_axis, self.series, self.note = title, x_axis, y_axis, series, note


def marker_shape(kind, x, y, size, colour):
    """The opening of one marker's SVG element (without its end) and its tag name."""
    fill = 'fill=%s stroke=%s stroke-width="1"' % (quoteattr(colour), quoteattr(colour))
    if kind == "circle":
        head = '<circle cx="%.1f" cy="%.1f" r="%.1f" %s' % (x, y, size, fill)
        return head, "circle"
    if kind == "square":
        s = size * 0.9
        return '<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" %s' % (x - s, y - s, 2 * s, 2 * s, fill), "rect"
    if kind == "cross":
        s = size
        d = "M%.1f %.1fL%.1f %.1fM%.1f %.1fL%.1f %.1f" % (x - s, y - s, x + s, y + s, x - s, y + s, x + s, y - s)
        return '<path d="%s" fill="none" stroke=%s stroke-width="2"' % (d, quoteattr(colour)), "path"
    s = size * 1.25
    if kind == "triangle":
        corners = [(x, y - s), (x + s, y + s * 0.8), (x - s, y + s * 0.8)]
    elif kind == "down":
        corners = [(x, y + s), (x + s, y - s * 0.8), (x - s, y - s * 0.8)]
    else:
        corners = [(x, y - s), (x + s, y), (x, y + s), (x - s, y)]
    d = "M" + "L".join("%.1f %.1f" % c for c in corners) + "Z"
    return '<path d="%s" %s' % (d, fill), "path"


def marker(style, x, y, attributes="", title=None, size=3.6):
    colour = COLOURS[style % len(COLOURS)]
    head, tag = marker_shape(MARKERS[style % len(MARKERS)], x, y, size, colour)
    if title is None:
        return head + attributes + "/>"
    return head + attributes + "><title>%s</title></%s>" % (escape(title), tag)


class PanelFrame:
    """The pixel geometry of one panel placed at (left, top) of the figure."""

    def __init__(self, panel, left, top, width):
        self.panel = panel
        self.x0 = left + MARGIN_LEFT
        self.x1 = left + width - MARGIN_RIGHT
        self.y_top = top + MARGIN_TOP
        self.y1 = top + PANEL_HEIGHT - MARGIN_BOTTOM
        self.y0 = self.y_top + (INFINITY_BAND if panel.y_axis.infinity else PADDING)

    def px(self, value):
        return self.x0 + PADDING + self.panel.x_axis.fraction(value) * (self.x1 - self.x0 - 2 * PADDING)

    def py(self, value):
        if value == math.inf:
            return self.y_top + INFINITY_BAND * 0.4
        return self.y1 - PADDING - self.panel.y_axis.fraction(value) * (self.y1 - self.y0 - PADDING)


def draw_axes(frame):
    panel, out = frame.panel, []
    for tick in panel.x_axis.ticks:
        x = frame.px(tick)
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#e4e4e4"/>' % (x, frame.y_top, x, frame.y1))
        out.append('<text x="%.1f" y="%.1f" text-anchor="middle">%s</text>' % (x, frame.y1 + 14, number(tick)))
    for tick in panel.y_axis.ticks:
        y = frame.py(tick)
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#e4e4e4"/>' % (frame.x0, y, frame.x1, y))
        out.append('<text x="%.1f" y="%.1f" text-anchor="end">%s</text>' % (frame.x0 - 5, y + 4, number(tick)))
    if panel.y_axis.infinity:
        y = frame.py(math.inf)
        out.append('<text x="%.1f" y="%.1f" text-anchor="end">inf</text>' % (frame.x0 - 5, y + 4))
        gap = (frame.y_top + INFINITY_BAND * 0.75, frame.y0)
        out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#888" stroke-dasharray="2 2"/>' % (
            frame.x0, gap[0], frame.x1, gap[0]))
    out.append('<path d="M%.1f %.1fV%.1fH%.1f" fill="none" stroke="#444"/>' % (
        frame.x0, frame.y_top, frame.y1, frame.x1))
    middle_x = (frame.x0 + frame.x1) / 2
    out.append('<text x="%.1f" y="%.1f" text-anchor="middle">%s</text>' % (
        middle_x, frame.y1 + 32, escape(panel.x_axis.label)))
    middle_y = (frame.y0 + frame.y1) / 2
    out.append('<text transform="translate(%.1f %.1f) rotate(-90)" text-anchor="middle">%s</text>' % (
        frame.x0 - 40, middle_y, escape(panel.y_axis.label)))
    out.append('<text x="%.1f" y="%.1f" text-anchor="middle" font-weight="bold">%s</text>' % (
        middle_x, frame.y_top - 10, escape(panel.title)))
    if panel.note:
        out.append('<text x="%.1f" y="%.1f" text-anchor="end" font-size="10" fill="#555">%s</text>' % (
            frame.x1 - 2, frame.y1 - 5, escape(panel.note)))
    return out


def draw_series(frame, series):
    out = []
    colour = COLOURS[series.style % len(COLOURS)]
    if series.line:
        run = []
        for p in series.points + [None]:
            if p is not None and math.isfinite(p.y):
                run.append("%.1f %.1f" % (frame.px(p.x), frame.py(p.y)))
                continue
            if len(run) > 1:
                out.append('<path d="M%s" fill="none" stroke=%s stroke-width="1.6"%s/>' % (
                    "L".join(run), quoteattr(colour), ' stroke-dasharray="5 4"' if series.dashed else ""))
            run = []
    if not series.marker:
        return out
    for p in series.points:
        x, y = frame.px(p.x), frame.py(p.y)
        attributes = ' class="point" data-panel=%s data-series=%s data-x=%s data-y=%s' % (
            quoteattr(frame.panel.title), quoteattr(series.name), quoteattr(number(p.x)), quoteattr(number(p.y)))
        out.append(marker(series.style, x, y, attributes, p.title))
        if p.label:
            out.append('<text x="%.1f" y="%.1f" font-size="9" fill="#555">%s</text>' % (x + 5, y - 5, escape(p.label)))
    return out


def draw_legend(entries, width, top):
    """Legend entries in rows across the figure; returns (elements, height)."""
    if not entries:
        return [], 0
    out, x, y = [], 16.0, top + 12
    for entry in entries:
        name, style, line, dashed, has_marker = entry.name, entry.style, entry.line, entry.dashed, entry.marker
        needed = 34 + 6.6 * len(name) + 18
        if x + needed > width - 10 and x > 16:
            x, y = 16.0, y + 18
        colour = COLOURS[style % len(COLOURS)]
        if line:
            out.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke=%s stroke-width="1.6"%s/>' % (
                x, y, x + 26, y, quoteattr(colour), ' stroke-dasharray="5 4"' if dashed else ""))
        if has_marker:
            out.append(marker(style, x + 13, y))
        out.append('<text x="%.1f" y="%.1f">%s</text>' % (x + 32, y + 4, escape(name)))
        x += needed
    return out, y - top + 12


def figure(title, panels, legend, columns=3, subtitle=None, panel_width=PANEL_WIDTH):
    """The SVG text of a figure: TITLE, LEGEND (Series whose styles the legend
    shows; their points are not used), PANELS in a grid of COLUMNS."""
    columns = min(columns, len(panels))
    rows = (len(panels) + columns - 1) // columns
    width = columns * panel_width + 10
    head_height = 28 + (16 if subtitle else 0)
    legend_elements, legend_height = draw_legend(legend, width, head_height)
    top = head_height + legend_height + 6
    height = top + rows * PANEL_HEIGHT + 6
    body = ['<rect width="100%" height="100%" fill="white"/>',
            '<text x="16" y="20" font-size="15" font-weight="bold">%s</text>' % escape(title)]
    if subtitle:
        body.append('<text x="16" y="38" font-size="11" fill="#444">%s</text>' % escape(subtitle))
    body += legend_elements
    for index, panel in enumerate(panels):
        frame = PanelFrame(panel, 5 + (index % columns) * panel_width, top + (index // columns) * PANEL_HEIGHT,
                           panel_width)
        body += draw_axes(frame)
        for series in panel.series:
            body += draw_series(frame, series)
    return ('<?xml version="1.0" encoding="UTF-8"?>\n'
            '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" '
            'font-size="11" %s role="img">\n<title>%s</title>\n%s\n</svg>\n' % (
                width, height, width, height, FONT, escape(title), "\n".join(body)))
