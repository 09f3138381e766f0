#!/usr/bin/env python3
"""Compares RayLab's pictures with POV-Ray 3.7's on the same scenes
(docs/comparison.md). POV-Ray is an independent renderer with its own
sampling and rounding, so the comparison is measured; with --check it is
also asserted against fixed bounds (the test oracle.povray, docs/testing.md).

    tools/povcompare.py [--build DIR] [--raylab PROGRAM] [--out DIR] [--size WxH]
                        [--only silhouettes,shading,patterns] [--check]

silhouettes  every scene of scenes/geometry/ with all textures replaced by a
             flat white (ambient 1, no lights) on black: the pixels whose
             object/background verdict differs between the two renderers
shading      scenes/shading/ and scenes/bench/ as written: per scene the share
             of pixels away from edges that agree within 3 levels, and the
             largest and mean difference there
patterns     a plane under checker, gradient, circles and rings, against
             POV-Ray's checker, gradient, onion and wood

Both render one ray through each pixel centre (no anti-aliasing), 320 x 240
unless --size says otherwise.

--check prints one line a scene and exits 1 when any is beyond its bound:
silhouettes may differ only next to an edge (a pixel with a neighbour of
the other verdict in either picture); shading away from edges may differ by
at most the level written for the scene in SHADING_BOUNDS, and no fewer
pixels than written there may be within 3 levels. Patterns are not checked.
"""
import argparse
import os
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(TOP, "tools"))
import bench  # noqa: E402  (read_ppm)
import rl2pov  # noqa: E402

WIDTH, HEIGHT = 320, 240

# --check's bounds for the shading scenes, measured at 160 x 120 (the test's
# size) and written here: (the largest difference away from edges, the least
# share of those pixels within 3 levels, in %). Where the two models agree
# (docs/comparison.md) the bound is one level of rounding; where they differ
# by design (coloured filters, area-light sampling) it is what they differ by
# today, so that any change shows.
SILHOUETTE_SCENES = ("bounding.rl", "box.rl", "csg-and.rl", "csg-minus.rl", "csg-nested.rl", "csg-or.rl",
                     "csg-plus.rl", "cylinder-cone.rl", "invert.rl", "plane-disc.rl", "rotations.rl", "sphere.rl",
                     "transforms.rl", "triangles.rl")
SHADING_BOUNDS = {
    "shading/bubble.rl": (127, 29.7),      # coloured filters: measured 127 and 29.8 %
    "shading/fog.rl": (1, 100.0),
    "shading/reflection.rl": (1, 100.0),
    "shading/refraction.rl": (66, 98.5),   # the coloured ball: measured 66 and 98.6 %
    "shading/shadows.rl": (1, 100.0),
    "shading/soft.rl": (30, 98.2),         # penumbrae, other samples: measured 30 and 98.3 %
}


def words_without_textures(text):
    """The scene's words with every texture: section (nested sections and
    all) left out, comments dropped."""
    out = []
    depth = 0
    for word in rl2pov.tokens(text):
        low = word.lower()
        if depth:
            if low.endswith(":") and len(low) > 1:
                depth += 1
            elif low == ":end":
                depth -= 1
            continue
        if low == "texture:":
            depth = 1
            continue
        if low == "deftexture:":
            depth = 1
            continue
        out.append(word)
    return out


def flat_scene(text):
    """The same shapes, flat white on black, lit by nothing but ambient."""
    words = words_without_textures(text)
    return ("Globals: backgroundcolor 0 0 0 :end\n"
            "Deftexture: color 1 1 1 ambient 1 diffuse 0 phong 0 :end\n" + " ".join(words) + "\n")


def run(command, cwd=None):
    done = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    if done.returncode != 0:
        raise SystemExit("povcompare: %s failed:\n%s" % (" ".join(command), done.stderr.decode(errors="replace")[-2000:]))


class Compare:
    def __init__(self, args):
        self.raylab = args.raylab or os.path.join(os.path.abspath(args.build), "src", "raylab")
        self.out = os.path.abspath(args.out)
        self.width, self.height = args.size
        self.failures = []
        os.makedirs(self.out, exist_ok=True)

    def pixels(self):
        return self.width * self.height

    def render_both(self, name, text, scene_dir):
        rl = os.path.join(self.out, name + ".rl")
        with open(rl, "w") as f:
            f.write(text)
        ours = os.path.join(self.out, name + "-ours.ppm")
        theirs = os.path.join(self.out, name + "-pov.ppm")
        run([self.raylab, "-i" + rl, "-o" + ours, "-fppm", "-w%d" % self.width, "-h%d" % self.height, "-ar0",
             "--quiet"], cwd=scene_dir)
        pov = os.path.join(self.out, name + ".pov")
        translated = rl2pov.Translator(text).translate()
        # POV-Ray's picture is kept beside its scene: the same scene at the
        # same size in the same folder is not rendered again.
        stamp = "// %dx%d\n" % (self.width, self.height) + translated
        if os.path.exists(theirs) and os.path.exists(pov) and open(pov).read() == stamp:
            return bench.read_ppm(ours)[2], bench.read_ppm(theirs)[2]
        with open(pov, "w") as f:
            f.write(stamp)
        run(["povray", "+I" + pov, "+O" + theirs, "+W%d" % self.width, "+H%d" % self.height, "+FP", "-D", "+WT1", "-A",
             "File_Gamma=1.0", "-V"], cwd=scene_dir)
        return bench.read_ppm(ours)[2], bench.read_ppm(theirs)[2]

    def edge_mask(self, p, differ):
        """1 for each pixel with a neighbour (of 8) that differs from it by
        differ(p, i, j); every pair of neighbours is looked at once."""
        w, h = self.width, self.height
        mask = bytearray(w * h)
        for y in range(h):
            for x in range(w):
                k = y * w + x
                for dx, dy in ((1, 0), (-1, 1), (0, 1), (1, 1)):
                    nx, ny = x + dx, y + dy
                    if 0 <= nx < w and ny < h and differ(p, 3 * k, 3 * (ny * w + nx)):
                        mask[k] = mask[ny * w + nx] = 1
        return mask

    def verdicts(self, ours, theirs):
        """Pixels whose object/background verdict differs: all, and those not next to an edge."""
        def other_verdict(p, i, j):
            return (p[i] > 127) != (p[j] > 127)
        differ = [i // 3 for i in range(0, len(ours), 3) if (ours[i] > 127) != (theirs[i] > 127)]
        if not differ:
            return 0, 0
        edges_ours, edges_theirs = self.edge_mask(ours, other_verdict), self.edge_mask(theirs, other_verdict)
        return len(differ), sum(1 for k in differ if not edges_ours[k] and not edges_theirs[k])

    def silhouettes(self):
        lines = ["| scene | pixels whose verdict differs | of all pixels |", "| --- | --- | --- |"]
        folder = os.path.join(TOP, "scenes", "geometry")
        for name in sorted(os.listdir(folder)):
            if not name.endswith(".rl"):
                continue
            text = flat_scene(open(os.path.join(folder, name)).read())
            try:
                ours, theirs = self.render_both("flat-" + name[:-3], text, folder)
            except rl2pov.Unsupported as e:
                lines.append("| %s | not translatable: %s | |" % (name, e))
                if name in SILHOUETTE_SCENES:
                    self.failures.append("geometry/%s: not translatable: %s" % (name, e))
                continue
            differ, off_edges = self.verdicts(ours, theirs)
            lines.append("| %s | %d | %.3f %% |" % (name, differ, 100.0 * differ / self.pixels()))
            if off_edges:
                self.failures.append("geometry/%s: %d pixels away from edges differ in silhouette (bound 0)"
                                     % (name, off_edges))
        return "\n".join(lines)

    def agreement(self, ours, theirs):
        """Share of edge-free pixels within 3 levels, largest and mean difference there."""
        def far_apart(p, i, j):
            return abs(p[i] - p[j]) > 24 or abs(p[i + 1] - p[j + 1]) > 24 or abs(p[i + 2] - p[j + 2]) > 24
        edges_ours, edges_theirs = self.edge_mask(ours, far_apart), self.edge_mask(theirs, far_apart)
        kept = close = 0
        largest = total = 0
        for k in range(self.width * self.height):
            if edges_ours[k] or edges_theirs[k]:
                continue
            i = 3 * k
            d = max(abs(ours[i] - theirs[i]), abs(ours[i + 1] - theirs[i + 1]), abs(ours[i + 2] - theirs[i + 2]))
            kept += 1
            close += d <= 3
            largest = max(largest, d)
            total += d
        return kept, close, largest, total / max(kept, 1)

    def check_shading(self, scene, close_share, largest):
        bound = SHADING_BOUNDS.get(scene)
        if bound is None:
            print("povcompare: %s has no bound in SHADING_BOUNDS: not checked" % scene)
            return
        if largest > bound[0]:
            self.failures.append("%s: a pixel away from edges differs by %d levels (bound %d)" % (scene, largest,
                                                                                                    bound[0]))
        if close_share < bound[1]:
            self.failures.append("%s: %.1f %% of the pixels away from edges are within 3 levels (bound %.1f %%)"
                                 % (scene, close_share, bound[1]))

    def shading(self, with_bench=True):
        lines = ["| scene | pixels away from edges | within 3 levels | largest difference | mean difference |",
                 "| --- | --- | --- | --- | --- |"]
        folders = (("shading", None), ("bench", ["spheres", "objects", "soft", "aa"]))
        for folder, names in folders if with_bench else folders[:1]:
            path = os.path.join(TOP, "scenes", folder)
            for name in sorted(os.listdir(path)):
                if not name.endswith(".rl") or (names and name[:-3] not in names):
                    continue
                text = open(os.path.join(path, name)).read()
                try:
                    ours, theirs = self.render_both("%s-%s" % (folder, name[:-3]), text, path)
                except rl2pov.Unsupported as e:
                    lines.append("| %s/%s | not translatable: %s | | | |" % (folder, name, e))
                    if "%s/%s" % (folder, name) in SHADING_BOUNDS:
                        self.failures.append("%s/%s: not translatable: %s" % (folder, name, e))
                    continue
                kept, close, largest, mean = self.agreement(ours, theirs)
                close_share = 100.0 * close / max(kept, 1)
                lines.append("| %s/%s | %.1f %% | %.1f %% | %d | %.2f |" % (
                    folder, name, 100.0 * kept / self.pixels(), close_share, largest, mean))
                if folder == "shading":
                    self.check_shading("%s/%s" % (folder, name), close_share, largest)
        return "\n".join(lines)

    def patterns(self):
        lines = ["| pattern (POV-Ray) | pixels away from edges | within 3 levels | largest difference |",
                 "| --- | --- | --- | --- |"]
        for ours_name, pov_name in (("checker", "checker"), ("gradient", "gradient"), ("circles", "onion"),
                                    ("rings", "wood")):
            text = ("Globals: backgroundcolor 0 0 0 :end\n"
                    "Plane: offset 0 texture: pattern %s colormap 2 0 1 0.9 0.2 1 0.1 0.2 0.9 "
                    "ambient 1 diffuse 0 phong 0 :end :end\n"
                    "Sphere: centre 0.3 0.2 0.6 radius 1.2 texture: pattern %s colormap 3 0 1 1 1 0.5 0.9 0.1 0.1 "
                    "1 0.1 0.1 0.1 ambient 1 diffuse 0 phong 0 :end :end\n"
                    "Light: location 0 0 50 :end\n"
                    "Camera: location 2.5 -6 5 viewpoint 0 0.5 0 :end\n") % (ours_name, ours_name)
            ours, theirs = self.render_both("pattern-" + ours_name, text, self.out)
            kept, close, largest, _ = self.agreement(ours, theirs)
            lines.append("| %s (%s) | %.1f %% | %.1f %% | %d |" % (ours_name, pov_name, 100.0 * kept / self.pixels(),
                                                                100.0 * close / max(kept, 1), largest))
        return "\n".join(lines)


def size(text):
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise argparse.ArgumentTypeError("--size takes WxH, not %r" % text)
    if not (1 <= w <= 4000 and 1 <= h <= 4000):
        raise argparse.ArgumentTypeError("--size: each side 1 to 4000, not %r" % text)
    return w, h


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--raylab", help="the raylab program (default: BUILD/src/raylab)")
    parser.add_argument("--out", default=os.path.join(TOP, "build", "povcompare"))
    parser.add_argument("--size", type=size, default=(WIDTH, HEIGHT))
    parser.add_argument("--only", default=None)
    parser.add_argument("--check", action="store_true", help="assert the bounds; exit 1 beyond them")
    args = parser.parse_args()
    compare = Compare(args)
    parts = (args.only or ("silhouettes,shading" if args.check else "silhouettes,shading,patterns")).split(",")
    for name in parts:
        if name not in ("silhouettes", "shading", "patterns"):
            parser.error("--only: unknown part %r" % name)
        table = compare.shading(with_bench=not args.check) if name == "shading" else getattr(compare, name)()
        print("## %s\n\n%s\n" % (name, table), flush=True)
    if args.check:
        for failure in compare.failures:
            print("FAIL: %s" % failure)
        print("povcompare: %d beyond their bounds" % len(compare.failures))
        return 1 if compare.failures else 0
    return 0


if __name__ == "__main__":
    sys.exit(main())
