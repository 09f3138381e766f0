#!/usr/bin/env python3
"""Compares RayLab's pictures with POV-Ray 3.7's on the same scenes
(docs/comparison.md). Not a test: POV-Ray is an independent renderer with
its own sampling and rounding, so the comparison is measured, not asserted.

    tools/povcompare.py [--build DIR] [--out DIR] [--only silhouettes,shading,patterns]

silhouettes  every scene of scenes/geometry/ with all textures replaced by a
             flat white (ambient 1, no lights) on black: the pixels whose
             object/background verdict differs between the two renderers
shading      scenes/shading/ and scenes/bench/ as written: per scene the share
             of pixels away from edges that agree within 3 levels, and the
             largest and mean difference there
patterns     a plane under checker, gradient, circles and rings, against
             POV-Ray's checker, gradient, onion and wood

Both render one ray through each pixel centre (no anti-aliasing), 320 x 240.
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
        self.raylab = os.path.join(os.path.abspath(args.build), "src", "raylab")
        self.out = os.path.abspath(args.out)
        os.makedirs(self.out, exist_ok=True)

    def render_both(self, name, text, scene_dir):
        rl = os.path.join(self.out, name + ".rl")
        with open(rl, "w") as f:
            f.write(text)
        ours = os.path.join(self.out, name + "-ours.ppm")
        theirs = os.path.join(self.out, name + "-pov.ppm")
        run([self.raylab, "-i" + rl, "-o" + ours, "-fppm", "-w%d" % WIDTH, "-h%d" % HEIGHT, "-ar0", "--quiet"],
            cwd=scene_dir)
        pov = os.path.join(self.out, name + ".pov")
        with open(pov, "w") as f:
            f.write(rl2pov.Translator(text).translate())
        run(["povray", "+I" + pov, "+O" + theirs, "+W%d" % WIDTH, "+H%d" % HEIGHT, "+FP", "-D", "+WT1", "-A",
             "File_Gamma=1.0", "-V"], cwd=scene_dir)
        return bench.read_ppm(ours)[2], bench.read_ppm(theirs)[2]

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
                continue
            differ = sum(1 for i in range(0, len(ours), 3) if (ours[i] > 127) != (theirs[i] > 127))
            lines.append("| %s | %d | %.3f %% |" % (name, differ, 100.0 * differ / (WIDTH * HEIGHT)))
        return "\n".join(lines)

    def agreement(self, ours, theirs):
        """Share of edge-free pixels within 3 levels, largest and mean difference there."""
        def edge(p, i):
            x, y = (i // 3) % WIDTH, (i // 3) // WIDTH
            for dy in (-1, 0, 1):
                for dx in (-1, 0, 1):
                    nx, ny = x + dx, y + dy
                    if 0 <= nx < WIDTH and 0 <= ny < HEIGHT:
                        j = (ny * WIDTH + nx) * 3
                        if max(abs(p[i + c] - p[j + c]) for c in range(3)) > 24:
                            return True
            return False
        kept = close = 0
        largest = total = 0
        for i in range(0, len(ours), 3):
            if edge(ours, i) or edge(theirs, i):
                continue
            d = max(abs(ours[i + c] - theirs[i + c]) for c in range(3))
            kept += 1
            close += d <= 3
            largest = max(largest, d)
            total += d
        return kept, close, largest, total / max(kept, 1)

    def shading(self):
        lines = ["| scene | pixels away from edges | within 3 levels | largest difference | mean difference |",
                 "| --- | --- | --- | --- | --- |"]
        for folder, names in (("shading", None), ("bench", ["spheres", "objects", "soft", "aa"])):
            path = os.path.join(TOP, "scenes", folder)
            for name in sorted(os.listdir(path)):
                if not name.endswith(".rl") or (names and name[:-3] not in names):
                    continue
                text = open(os.path.join(path, name)).read()
                try:
                    ours, theirs = self.render_both("%s-%s" % (folder, name[:-3]), text, path)
                except rl2pov.Unsupported as e:
                    lines.append("| %s/%s | not translatable: %s | | | |" % (folder, name, e))
                    continue
                kept, close, largest, mean = self.agreement(ours, theirs)
                lines.append("| %s/%s | %.1f %% | %.1f %% | %d | %.2f |" % (
                    folder, name, 100.0 * kept / (WIDTH * HEIGHT), 100.0 * close / max(kept, 1), largest, mean))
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
            lines.append("| %s (%s) | %.1f %% | %.1f %% | %d |" % (ours_name, pov_name, 100.0 * kept / (WIDTH * HEIGHT),
                                                                100.0 * close / max(kept, 1), largest))
        return "\n".join(lines)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--out", default=os.path.join(TOP, "build", "povcompare"))
    parser.add_argument("--only", default="silhouettes,shading,patterns")
    args = parser.parse_args()
    compare = Compare(args)
    for name in args.only.split(","):
        print("## %s\n\n%s\n" % (name, getattr(compare, name)()), flush=True)


if __name__ == "__main__":
    main()
