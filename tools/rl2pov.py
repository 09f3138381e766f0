#!/usr/bin/env python3
"""Translates a RayLab scene into an equivalent POV-Ray 3.7 scene, for the
benchmarks and comparisons of docs/performance.md.

    tools/rl2pov.py scene.rl > scene.pov

RayLab is right-handed with z up; POV-Ray is left-handed with y up, so a
point (x, y, z) becomes <x, z, y> (swapping two axes turns one handedness
into the other). Only what the bench and comparison scenes use is supported:
Globals, Sphere, Ellipsoid, Plane, Box, Cylinder, Cone, Disc, Triangle,
Trianglelist, Csg, textures with color/colormap, the patterns checker,
gradient, circles and rings, the finish keywords, and transforms
(scale/move/rotate, passed as POV matrices). Anything else stops the
translation with a message.
"""
import math
import sys


class Unsupported(Exception):
    pass


def tokens(text):
    for line in text.splitlines():
        for word in line.split():
            if word[0] in "#;*":
                break
            yield word


class Reader:
    def __init__(self, text):
        self.words = list(tokens(text))
        self.i = 0

    def peek(self):
        return self.words[self.i].lower() if self.i < len(self.words) else None

    def next(self):
        w = self.words[self.i]
        self.i += 1
        return w

    def number(self):
        return float(self.next())

    def vec(self):
        return [self.number(), self.number(), self.number()]


def num(x):
    """The shortest text that reads back as the same double."""
    return repr(float(x))


def pv(v):
    """A RayLab point as a POV vector."""
    return "<%s, %s, %s>" % (num(v[0]), num(v[2]), num(v[1]))


def pc(c):
    return "rgb <%s, %s, %s>" % tuple(num(x) for x in c)


# --- affine maps, as RayLab composes them ---

def mat_identity():
    return [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]


def mat_mul(a, b):
    """a after b."""
    r = [[0.0] * 4 for _ in range(3)]
    for i in range(3):
        for j in range(4):
            s = sum(a[i][k] * b[k][j] for k in range(3))
            if j == 3:
                s += a[i][3]
            r[i][j] = s
    return r


def rotation(axis, degrees):
    m = mat_identity()
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    if degrees % 90 == 0:
        c, s = round(c), round(s)
    i, j = (axis + 1) % 3, (axis + 2) % 3
    m[i][i], m[i][j], m[j][i], m[j][j] = c, -s, s, c
    return m


def swap_yz(m):
    """The same map in POV's axes (x, z, y)."""
    p = [0, 2, 1]
    r = [[0.0] * 4 for _ in range(3)]
    for i in range(3):
        for j in range(3):
            r[p[i]][p[j]] = m[i][j]
        r[p[i]][3] = m[i][3]
    return r


def pov_matrix(m):
    m = swap_yz(m)
    # POV's matrix is row-vector style: 4 rows of 3, the last the translation.
    cols = [[m[r][c] for r in range(3)] for c in range(4)]
    return "matrix <%s>" % ", ".join(num(v) for col in cols for v in col)


class Texture:
    def __init__(self):
        self.map = [(0.0, [1, 0.3, 0]), (1.0, [0, 0, 0])]
        self.pattern = "none"
        self.reflect = [0, 0, 0]
        self.filter = [0, 0, 0]
        self.diffuse, self.ambient, self.phong, self.phongsize, self.ior = 0.8, 0.2, 0.3, 10.0, 1.0
        self.matrix = mat_identity()

    def copy(self):
        t = Texture()
        t.__dict__.update({k: ([list(r) if isinstance(r, list) else r for r in v] if isinstance(v, list) else v)
                           for k, v in self.__dict__.items()})
        return t

    def pov(self):
        f = sum(self.filter) / 3.0
        c0 = self.map[0][1]
        if self.pattern == "none":
            pigment = "pigment { color %s transmit %s }" % (pc(c0), num(f))
        elif self.pattern == "checker":
            pigment = "pigment { checker color %s color %s }" % (pc(c0), pc(self.map[-1][1]))
        elif self.pattern in ("gradient", "circles", "rings"):
            # rings are about RayLab's z axis, POV-Ray's y: its wood, turned
            # POV-Ray's wood is a triangle wave unless told: ramp_wave is RayLab's frac
            name = {"gradient": "gradient y", "circles": "onion",
                    "rings": "wood ramp_wave rotate <90, 0, 0>"}[self.pattern]
            entries = " ".join("[%s color %s]" % (num(p), pc(c)) for p, c in self.map)
            pigment = "pigment { %s color_map { %s } }" % (name, entries)
        else:
            raise Unsupported("pattern " + self.pattern)
        finish = "finish { ambient %s diffuse %s phong %s phong_size %s reflection { %s } }" % (
            num(self.ambient), num(self.diffuse), num(self.phong), num(self.phongsize), pc(self.reflect))
        interior = " interior { ior %s }" % num(self.ior) if self.ior != 1.0 else ""
        matrix = " " + pov_matrix(self.matrix) if self.matrix != mat_identity() else ""
        return "texture { %s %s%s }%s" % (pigment, finish, matrix, interior)


class Translator:
    def __init__(self, text):
        self.r = Reader(text)
        self.out = []
        self.deftexture = Texture()
        self.deftransform = mat_identity()
        self.globals = {"picwidth": 200, "picheight": 150, "recdepth": 10, "background": [0, 0, 0]}
        self.camera = {"location": [0, -10, 1], "viewpoint": [0, 0, 0], "aspect": [4, 3, 5]}
        self.lights = []

    def end(self):
        w = self.r.next()
        if w.lower() != ":end":
            raise Unsupported("expected :end, found " + w)

    def texture(self, base):
        t = base.copy()
        while self.r.peek() != ":end":
            k = self.r.next().lower()
            if k in ("color", "colour"):
                t.map = [(0.0, self.r.vec()), (1.0, [0, 0, 0])]
            elif k == "colormap":
                n = int(self.r.next())
                t.map = [(self.r.number(), self.r.vec()) for _ in range(n)]
            elif k == "pattern":
                t.pattern = self.r.next().lower()
            elif k in ("reflect", "filter"):
                setattr(t, k, self.r.vec())
            elif k in ("diffuse", "ambient", "phong", "phongsize", "ior"):
                setattr(t, k, self.r.number())
            elif k == "default":
                t = Texture()
            elif k == "transform:":
                t.matrix = self.transform(t.matrix)
            else:
                raise Unsupported("texture keyword " + k)
        self.end()
        return t

    def transform(self, m):
        while self.r.peek() != ":end":
            k = self.r.next().lower()
            if k == "scale":
                s = self.r.vec()
                step = [[s[0], 0, 0, 0], [0, s[1], 0, 0], [0, 0, s[2], 0]]
            elif k == "move":
                v = self.r.vec()
                step = [[1, 0, 0, v[0]], [0, 1, 0, v[1]], [0, 0, 1, v[2]]]
            elif k == "rotate":
                a = self.r.vec()
                step = mat_mul(rotation(2, a[2]), mat_mul(rotation(1, a[1]), rotation(0, a[0])))
            elif k == "none":
                m = mat_identity()
                continue
            else:
                raise Unsupported("transform " + k)
            m = mat_mul(step, m)
        self.end()
        return m

    def shape(self, kind, top_level=True):
        """Returns the POV text of one object section (its opener is read)."""
        d = {}
        tex = None
        m = mat_identity()
        mods = []
        children = []
        while self.r.peek() != ":end":
            k = self.r.next().lower()
            if k in ("centre", "center", "normal", "start", "end") and not (kind == "cone" and k == "radius"):
                d[k] = self.r.vec()
            elif k == "radius" and kind == "cone":
                while self.r.peek() in ("start", "end"):
                    which = self.r.next().lower()
                    d["r" + which] = self.r.number()
            elif k == "radius":
                d[k] = self.r.vec() if kind == "ellipsoid" else self.r.number()
            elif k in ("offset", "height"):
                d[k] = self.r.number()
            elif k == "bounding":
                # 4.8 bounding volumes only speed RayLab up; POV-Ray bounds by itself.
                self.r.next()
                while self.r.peek() != ":end":
                    self.r.next()
                self.end()
            elif k == "corners":
                d.setdefault("corners", []).append([self.r.vec() for _ in range(3 if "triangle" in kind else 2)])
            elif k == "texture:":
                tex = self.texture(tex or self.deftexture)
            elif k == "transform:":
                m = self.transform(m)
            elif k == "noshadow":
                mods.append("no_shadow")
            elif k in ("shadow",):
                pass
            elif k == "invert":
                mods.append("inverse")
            elif k in ("and", "or", "minus", "plus"):
                children.append(k)
            elif k.endswith(":") and kind == "csg":
                shape = self.shape(k[:-1], top_level=False)
                if children and children[-1] == "minus":
                    shape = shape[:-1] + " inverse }"  # minus is and with the shape inverted (4.3)
                children.append(shape)
            else:
                raise Unsupported("%s keyword %s" % (kind, k))
        self.end()
        if top_level:
            m = mat_mul(self.deftransform, m)  # 4.7: after the object's own transforms
        body = self.primitive(kind, d, children)
        parts = [body]
        if kind != "csg":
            parts.append((tex or self.deftexture).pov())
        if m != mat_identity():
            parts.append(pov_matrix(m))
        parts += mods
        head, inner = parts[0].split("{", 1)
        return "%s{ %s %s }" % (head, inner.rsplit("}", 1)[0], " ".join(parts[1:]))

    def primitive(self, kind, d, children):
        if kind == "sphere":
            return "sphere { %s, %s }" % (pv(d.get("centre", d.get("center", [0, 0, 0]))), num(d.get("radius", 1.0)))
        if kind == "plane":
            n = d.get("normal", [0, 0, 1])
            length = math.sqrt(sum(x * x for x in n))
            return "plane { %s, %s }" % (pv([x / length for x in n]), num(d.get("offset", 0.0)))
        if kind == "box":
            a, b = d.get("corners", [[[0, 0, 0], [1, 1, 1]]])[-1]
            return "box { %s, %s }" % (pv(a), pv(b))
        if kind == "cylinder":
            start = d.get("start", [0, 0, 0])
            if "height" in d:
                d["end"] = [start[0], start[1], start[2] + d["height"]]
            return "cylinder { %s, %s, %s }" % (pv(d.get("start", [0, 0, 0])), pv(d.get("end", [0, 0, 1])),
                                                num(d.get("radius", 1.0)))
        if kind == "cone":
            return "cone { %s, %s, %s, %s }" % (pv(d.get("start", [0, 0, 0])), num(d.get("rstart", 1.0)),
                                                pv(d.get("end", [0, 0, 1])), num(d.get("rend", 0.0)))
        if kind == "disc":
            return "disc { %s, %s, %s }" % (pv(d.get("centre", [0, 0, 0])), pv(d.get("normal", [0, 0, 1])),
                                            num(d.get("radius", 1.0)))
        if kind == "ellipsoid":
            r = d.get("radius", [1, 1, 1])
            c = d.get("centre", [0, 0, 0])
            return "sphere { <0, 0, 0>, 1 scale %s translate %s }" % (pv(r), pv(c))
        if kind in ("triangle", "trianglelist"):
            tris = d.get("corners", [[[0, 0, 0], [1, 1, 1], [-1, 1, 1]]])
            body = " ".join("triangle { %s, %s, %s }" % tuple(pv(p) for p in t) for t in tris)
            return "mesh { %s }" % body
        if kind == "csg":
            ops = [c for c in children if isinstance(c, str) and c in ("and", "or", "minus", "plus")]
            shapes = [c for c in children if not (isinstance(c, str) and c in ("and", "or", "minus", "plus"))]
            op = ops[0] if ops else "plus"
            # minus children carry "inverse" already: and and minus are both an intersection
            pov = {"and": "intersection", "minus": "intersection", "or": "merge", "plus": "union"}[op]
            return "%s { %s }" % (pov, " ".join(shapes))
        raise Unsupported("shape " + kind)

    def section(self):
        w = self.r.next().lower()
        if w == "globals:":
            while self.r.peek() != ":end":
                k = self.r.next().lower()
                if k in ("picwidth", "picheight", "recdepth", "antialiasrec", "display"):
                    self.globals[k] = int(self.r.next())
                elif k in ("antialiasthreshold", "antialiasjitter", "fogdistance"):
                    self.globals[k] = self.r.number()
                elif k in ("backgroundcolor", "fogcolor"):
                    self.globals["background" if k == "backgroundcolor" else k] = self.r.vec()
                elif k in ("quickscan", "trace"):
                    pass
                elif k == "format":
                    self.r.next()
                else:
                    raise Unsupported("Globals keyword " + k)
            self.end()
        elif w == "light:":
            light = {"location": [10, -10, 10], "color": [1, 1, 1], "size": 0.5, "softness": 0, "jitter": 0.1}
            while self.r.peek() != ":end":
                k = self.r.next().lower()
                light[k if k != "colour" else "color"] = (
                    self.r.vec() if k in ("location", "color", "colour") else self.r.number())
            self.end()
            self.lights.append(light)
        elif w == "camera:":
            while self.r.peek() != ":end":
                k = self.r.next().lower()
                self.camera[k] = self.r.vec()
            self.end()
        elif w == "deftexture:":
            self.deftexture = self.texture(self.deftexture)
        elif w == "deftransform:":
            self.deftransform = self.transform(self.deftransform)
        else:
            self.out.append(self.shape(w[:-1]))

    def translate(self):
        while self.r.peek() is not None:
            self.section()
        g, c = self.globals, self.camera
        head = [
            "// Translated from RayLab by tools/rl2pov.py: (x, y, z) -> <x, z, y>.",
            "// Render with: povray +I<file> +W%d +H%d +FN -D File_Gamma=1.0 +WT1" % (g["picwidth"], g["picheight"]),
            "#version 3.7;",
            "global_settings { assumed_gamma 1.0 ambient_light 1 max_trace_level %d adc_bailout 1/1024 }" %
            g["recdepth"],
            "background { color %s }" % pc(g["background"]),
            "camera { perspective location %s direction <0, 0, %s> right <%s, 0, 0> up <0, %s, 0>"
            " sky <0, 1, 0> look_at %s }" % (pv(c["location"]), num(c["aspect"][2]), num(c["aspect"][0]),
                                          num(c["aspect"][1]), pv(c["viewpoint"])),
        ]
        if g.get("fogdistance", 0) > 0:
            head.append("fog { distance %s color %s }" % (num(g["fogdistance"]), pc(g.get("fogcolor", [0.8] * 3))))
        for l in self.lights:
            s = "light_source { %s color %s" % (pv(l["location"]), pc(l["color"]))
            n = int(l["softness"])
            if n > 0 and l["size"] > 0:
                s += " area_light <%s, 0, 0>, <0, 0, %s>, %d, %d circular orient%s" % (
                    num(l["size"]), num(l["size"]), n + 1, n + 1, " jitter" if l["jitter"] > 0 else "")
            head.append(s + " }")
        return "\n".join(head + self.out) + "\n"


def main():
    if len(sys.argv) != 2:
        sys.stderr.write("usage: rl2pov.py scene.rl > scene.pov\n")
        sys.exit(2)
    try:
        sys.stdout.write(Translator(open(sys.argv[1]).read()).translate())
    except (Unsupported, IndexError, ValueError) as e:
        sys.stderr.write("rl2pov: %s: cannot translate: %s\n" % (sys.argv[1], e))
        sys.exit(1)


if __name__ == "__main__":
    main()
