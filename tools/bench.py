#!/usr/bin/env python3
"""RayLab's speed/accuracy benchmark (docs/performance.md). Not a test.

    tools/bench.py [--build DIR] [--out DIR] [--only aa,soft,recdepth,pov] [--write-docs]
                   [--baseline DIR] [--profile-build DIR] [--profile-baseline DIR]
    tools/bench.py --jobs [--write-docs]       (the same as --only jobs)
    tools/bench.py --only jobs_memory          (its memory table alone)

(--only takes any of aa, soft, recdepth, pov, povcpu, ipr, profile, scaling, load, jobs, jobs_memory.)

Renders the scenes of scenes/bench/ (and the 80 000-triangle mesh that
tools/gen-mesh makes) and prints Markdown tables:

  aa        anti-aliasing levels 0-4 x thresholds 0, 0.1, 0.3, 0.6: rays per
            pixel, CPU seconds, and the error against an exhaustive level-4
            reference (threshold 0): PSNR and the largest channel error
  soft      soft-light softness 0-6 on scenes/bench/soft.rl, against softness 12
  recdepth  recursion depth on scenes/bench/spheres.rl, against depth 30
  pov       where POV-Ray 3.7 is installed: each scene translated by
            tools/rl2pov.py and rendered single-threaded (+WT1), our CPU time
            over POV-Ray's; and, at level 3 / threshold 0.3 against POV-Ray's
            method 2 (+AM2 +A0.3 +R4), rays per pixel and error of each
            against its own exhaustive reference; and every ray we trace
            (camera, shadow, reflected, refracted) per CPU second, and the
            instructions per ray (the whole process's instructions, counted by
            `perf stat -e instructions` or, where the CPU's counters are not
            available, valgrind's callgrind)
  povcpu    (not in the default list) the pov section's CPU-time table alone,
            with --baseline DIR's CPU time beside (its runs interleaved)
  profile   (not in the default list) where the instructions go: callgrind of
            the whole process of each bench scene, each source line's own
            instructions summed by what it does (traversal, primitive tests,
            shading, parsing...), per ray; needs valgrind and a build with -g
            (--profile-build, default --build: -g does not change the code)
  ipr       (not in the default list) instructions per ray of every bench
            scene, with --baseline DIR's raylab beside (before/after tables)
  scaling   (not in the default list) 9 against 10 000 spheres: the same
            picture size and the same covered fraction of it (a k x k grid of
            spheres of radius 0.4 / k of the grid's width), the cost ratio
            in CPU seconds and in instructions of the whole process
  load      (not in the default list) the 80 000-triangle mesh scene parsed and
            prepared (-w1 -h1 -fnone): MB of scene text per CPU second
  jobs      several tracer processes (-j): wall time and speed-up for 1, 2, 4
            ... processes (up to the processors online) on each scene and on
            the sphere grid at 800 x 600, level 2; POV-Ray beside it with
            as many threads (+WTn); and the peak proportional set size (PSS)
            of all the processes together on the mesh at 800 x 600, level 2

CPU time is the user + system time of the whole process (parsing included),
from getrusage of the child. Every section but jobs renders with one tracer
process (-j1, where raylab has -j). Instruction counts do not depend on the load
of the machine; CPU seconds do, a little. --write-docs replaces the tables
between the <!-- bench:NAME --> markers of docs/performance.md.
"""
import argparse
import json
import math
import os
import re
import resource
import shutil
import subprocess
import sys
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENES = ["spheres", "objects", "mesh", "soft", "aa"]
DESCRIPTIONS = {
    "spheres": "reflective sphere grid",
    "objects": "2 500 objects",
    "mesh": "80 000-triangle mesh",
    "soft": "soft shadows",
    "aa": "anti-aliased render",
}


def read_ppm(path):
    with open(path, "rb") as f:
        data = f.read()
    fields = []
    i = 0
    while len(fields) < 4:
        while data[i:i + 1].isspace():
            i += 1
        if data[i:i + 1] == b"#":
            while data[i:i + 1] != b"\n":
                i += 1
            continue
        j = i
        while not data[j:j + 1].isspace():
            j += 1
        fields.append(data[i:j])
        i = j
    width, height = int(fields[1]), int(fields[2])
    return width, height, data[i + 1:i + 1 + width * height * 3]


def compare(a, b):
    """PSNR in dB and the largest channel difference in levels."""
    wa, ha, pa = read_ppm(a)
    wb, hb, pb = read_ppm(b)
    if (wa, ha) != (wb, hb):
        raise SystemExit("bench: %s and %s differ in size" % (a, b))
    largest = 0
    total = 0
    for x, y in zip(pa, pb):
        d = x - y
        if d < 0:
            d = -d
        if d > largest:
            largest = d
        total += d * d
    mse = total / len(pa)
    psnr = float("inf") if mse == 0 else 10 * math.log10(255 * 255 / mse)
    return psnr, largest


def run_timed(command, cwd=None):
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    done = subprocess.run(command, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit("bench: %s failed:\n%s" % (" ".join(command), done.stderr.decode(errors="replace")))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return cpu, done


_PERF_WORKS = None
_ONE_PROCESS = {}


def one_process(raylab):
    """["-j1"] where raylab renders with several processes by default (one a
    processor): the figures here are of one tracer process."""
    if raylab not in _ONE_PROCESS:
        done = subprocess.run([raylab, "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        _ONE_PROCESS[raylab] = ["-j1"] if "-j<n>" in done.stdout.decode(errors="replace") else []
    return _ONE_PROCESS[raylab]


def count_instructions(command, cwd=None):
    """(instructions of the whole process, "perf" or "callgrind"), or (None, why)."""
    global _PERF_WORKS
    if _PERF_WORKS is not False and shutil.which("perf"):
        done = subprocess.run(["perf", "stat", "-x,", "-e", "instructions:u"] + command, cwd=cwd,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        for line in done.stderr.decode(errors="replace").splitlines():
            fields = line.split(",")
            if len(fields) > 2 and fields[2].startswith("instructions") and fields[0].isdigit():
                _PERF_WORKS = True
                return int(fields[0]), "perf"
        _PERF_WORKS = False  # "<not supported>": a virtual machine without counters
    if not shutil.which("valgrind"):
        return None, "neither perf's counters nor valgrind"
    done = subprocess.run(["valgrind", "--tool=callgrind", "--callgrind-out-file=/dev/null"] + command, cwd=cwd,
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    counts = re.findall(r"Collected : (\d+)", done.stderr.decode(errors="replace"))  # a line a process
    if done.returncode != 0 or not counts:
        raise SystemExit("bench: callgrind of %s failed" % " ".join(command))
    return sum(int(c) for c in counts), "callgrind"


# ---- where the instructions go (callgrind, a build with -g) ----

# (category, file pattern, function pattern or None); the first match wins.
PROFILE_RULES = [
    ("soft lights", r"src/shade/lighting\.c$", r"^(light_disc_|concentric_disc)"),
    ("fog", r"src/shade/lighting\.c$", r"^fog_"),
    ("CSG", r"src/geom/csg\.c$", None),
    ("image maps", r"src/shade/imagemap\.c$", None),
    ("patterns, colormaps, warps", r"src/shade/(pattern.*|noise|colormap|warp)\.c$", None),
    ("parsing", r"src/parse/", None),
    ("traversal", r"src/geom/bvh\.c$", r"^bvh_ray_"),
    ("hierarchy build and preparation", r"src/geom/bvh\.c$", None),
    ("traversal", r"src/geom/world\.c$", r"^(entry_intersect|entry_hits_plain|consider_entry|search_|enters_root|"
     r"scene_intersect|filter_through|blocks|transmi|scene_transmission|scene_light_transmission)"),
    ("traversal", r"src/geom/light_buffer\.c$", r"^(items_in_direction|light_buffer_items|cell_of|cell_index)"),
    ("hierarchy build and preparation", r"src/geom/light_buffer\.c$", None),
    ("hierarchy build and preparation", r"src/geom/world\.c$", None),
    ("traversal", r"src/geom/bvh\.h$", None),
    ("traversal", r"src/geom/trianglelist\.c$", r"^(mesh_search_init|search_|mesh_hit|trianglelist_intersect|"
     r"trianglelist_any_hit)"),
    ("primitive tests and surface points", r"src/geom/trianglelist\.c$", r"^trianglelist_(surface_point|normal)"),
    ("hierarchy build and preparation", r"src/geom/trianglelist\.c$", None),
    ("primitive tests and surface points", r"src/geom/", None),
    ("shading (lights, texture, secondary rays)", r"src/(shade|render/trace\.c)", None),
    ("camera, anti-aliasing, pixels, output", r"src/(render|image|app|display|platform)/", None),
    ("vector maths (inline headers)", r"include/raylab/|src/util/", None),
    ("C maths library (pow, sqrt, ...)", r"libm[.-]|/math/|sysdeps/ieee754", None),
    ("C library (malloc, strtod, stdio)", r".", None),
]

FUNCTION_START = re.compile(r"^(?:static\s+)?(?:inline\s+)?(?:const\s+)?[A-Za-z_][\w\s\*]*?\b(\w+)\s*\([^;]*$")


def function_lines(path):
    """Sorted (first line, name) of the function definitions of a C file."""
    starts = []
    try:
        with open(path, errors="replace") as f:
            for number, line in enumerate(f, 1):
                match = FUNCTION_START.match(line)
                if match and not line.startswith(("typedef", "return", "else", "struct", "enum")):
                    starts.append((number, match.group(1)))
    except OSError:
        pass
    return starts


def callgrind_line_costs(path):
    """{(source file, line): own instructions} from a callgrind file written with
    --compress-strings=no --compress-pos=no (inlined code counted in its own file)."""
    costs = {}
    file_name = function_file = ""
    skip_next = False
    with open(path, errors="replace") as f:
        for line in f:
            if line[:1].isdigit():
                if skip_next:  # the inclusive cost of a call, not the line's own
                    skip_next = False
                    continue
                fields = line.split()
                if len(fields) >= 2:
                    key = (file_name, int(fields[0]))
                    costs[key] = costs.get(key, 0) + int(fields[1])
            elif line.startswith("fl="):
                file_name = function_file = line[3:].strip()
            elif line.startswith(("fi=", "fe=")):
                file_name = line[3:].strip()
            elif line.startswith("fn="):
                file_name = function_file
            elif line.startswith("calls="):
                skip_next = True
    return costs


def categorise(costs):
    """{category: instructions}, each source line by the function that holds it."""
    functions = {}
    totals = {}
    for (source, number), cost in costs.items():
        relative = os.path.relpath(source, TOP) if os.path.isabs(source) else source
        if source not in functions and re.search(r"src/.*\.[ch]$", relative):
            functions[source] = function_lines(source if os.path.isabs(source) else os.path.join(TOP, source))
        name = ""
        for start, fn in functions.get(source, []):
            if start > number:
                break
            name = fn
        for category, file_pattern, function_pattern in PROFILE_RULES:
            if re.search(file_pattern, relative) and (function_pattern is None or re.search(function_pattern, name)):
                totals[category] = totals.get(category, 0) + cost
                break
    return totals


class Bench:
    def __init__(self, args):
        self.raylab = os.path.join(os.path.abspath(args.build), "src", "raylab")
        if not os.access(self.raylab, os.X_OK):
            raise SystemExit("bench: no %s: build first" % self.raylab)
        self.out = os.path.abspath(args.out)
        self.baseline = os.path.join(os.path.abspath(args.baseline), "src", "raylab") if args.baseline else None
        self.profile_raylab = os.path.join(os.path.abspath(args.profile_build or args.build), "src", "raylab")
        self.profile_baseline = (os.path.join(os.path.abspath(args.profile_baseline), "src", "raylab")
                                 if args.profile_baseline else None)
        os.makedirs(self.out, exist_ok=True)
        self.scene_paths = {}
        for name in SCENES:
            if name == "mesh":
                path = os.path.join(self.out, "mesh.rl")
                if not os.path.exists(path):
                    with open(path, "w") as f:
                        subprocess.run([sys.executable, os.path.join(TOP, "tools", "gen-mesh"), "200"], stdout=f,
                                       check=True)
                self.scene_paths[name] = path
            else:
                self.scene_paths[name] = os.path.join(TOP, "scenes", "bench", name + ".rl")

    def render(self, scene, tag, flags, raylab=None):
        """Renders with raylab (default --build's); returns (cpu seconds, stats dict, image path)."""
        image = os.path.join(self.out, "%s-%s.ppm" % (scene, tag))
        stats = os.path.join(self.out, "%s-%s.json" % (scene, tag))
        raylab = raylab or self.raylab
        command = [raylab, "-i" + self.scene_paths[scene], "-o" + image, "-fppm", "--quiet",
                   "--stats=" + stats] + one_process(raylab) + flags
        cpu, _ = run_timed(command)
        with open(stats) as f:
            return cpu, json.load(f), image

    # ---- anti-aliasing ----
    def aa(self):
        lines = ["| scene | level | threshold | rays/pixel | CPU s | PSNR dB | largest error |",
                 "| --- | --- | --- | --- | --- | --- | --- |"]
        for scene in SCENES:
            _, _, reference = self.render(scene, "aa-ref", ["-ar4", "-at0"])
            for level in range(5):
                for threshold in (0.0, 0.1, 0.3, 0.6):
                    if level <= 1 and threshold != 0.3:
                        continue  # the threshold has no effect at levels 0 and 1
                    cpu, stats, image = self.render(scene, "aa-%d-%g" % (level, threshold),
                                                    ["-ar%d" % level, "-at%g" % threshold])
                    psnr, largest = compare(reference, image)
                    lines.append("| %s | %d | %s | %.2f | %.2f | %s | %d |" % (
                        scene, level, "-" if level <= 1 else "%g" % threshold, stats["rays_per_pixel"], cpu,
                        "inf" if psnr == float("inf") else "%.1f" % psnr, largest))
        return "\n".join(lines)

    # ---- soft lights ----
    def soft(self):
        source = open(self.scene_paths["soft"]).read()
        lines = ["| softness | shadow rays/pixel | CPU s | PSNR dB | largest error |", "| --- | --- | --- | --- | --- |"]
        results = {}
        for softness in [12] + list(range(7)):
            path = os.path.join(self.out, "soft-%d.rl" % softness)
            with open(path, "w") as f:
                f.write(re.sub(r"softness \d+", "softness %d" % softness, source))
            self.scene_paths["soft-%d" % softness] = path
            results[softness] = self.render("soft-%d" % softness, "s", [])
        reference = results[12][2]
        for softness in range(7):
            cpu, stats, image = results[softness]
            psnr, largest = compare(reference, image)
            lines.append("| %d | %.2f | %.2f | %.1f | %d |" % (
                softness, stats["shadow_rays"] / stats["pixels"], cpu, psnr, largest))
        return "\n".join(lines)

    # ---- recursion depth ----
    def recdepth(self):
        lines = ["| recdepth | rays/pixel (all kinds) | CPU s | PSNR dB | largest error |",
                 "| --- | --- | --- | --- | --- |"]
        _, _, reference = self.render("spheres", "r30", ["-r30"])
        for depth in (1, 2, 3, 4, 5, 6, 8, 10, 15):
            cpu, stats, image = self.render("spheres", "r%d" % depth, ["-r%d" % depth])
            psnr, largest = compare(reference, image)
            lines.append("| %d | %.2f | %.2f | %s | %d |" % (
                depth, stats["total_rays"] / stats["pixels"], cpu,
                "inf" if psnr == float("inf") else "%.1f" % psnr, largest))
        return "\n".join(lines)

    # ---- instructions per ray ----
    def instructions_per_ray(self, raylab, scene, flags, rays=None):
        """("1 234", counter) for the whole process of raylab on scene, or ("-", why)."""
        image = os.path.join(self.out, "%s-count.ppm" % scene)
        stats = os.path.join(self.out, "%s-count.json" % scene)
        command = [raylab, "-i" + self.scene_paths[scene], "-o" + image, "-fppm", "--quiet",
                   "--stats=" + stats] + one_process(raylab) + flags
        count, counter = count_instructions(command)
        if count is None:
            return "-", counter
        if rays is None:
            with open(stats) as f:
                rays = json.load(f)["total_rays"]
        return "%.0f" % (count / rays), counter

    def ipr(self):
        builds = [("before", self.baseline)] if self.baseline else []
        builds.append(("after" if self.baseline else "instructions per ray", self.raylab))
        lines = ["| scene | rays | " + " | ".join(name for name, _ in builds) + " |",
                 "| --- | --- |" + " --- |" * len(builds)]
        for scene in SCENES:
            flags = ["-ar3", "-at0.3"] if scene == "aa" else []
            _, stats, _ = self.render(scene, "ipr", flags)
            cells = [self.instructions_per_ray(raylab, scene, flags)[0] for _, raylab in builds]
            lines.append("| %s | %d | %s |" % (scene, stats["total_rays"], " | ".join(cells)))
        return "\n".join(lines)

    # ---- where the instructions go ----
    def profile_of(self, raylab, scene, flags):
        out = os.path.join(self.out, "%s-callgrind.out" % scene)
        image = os.path.join(self.out, "%s-profile.ppm" % scene)
        stats = os.path.join(self.out, "%s-profile.json" % scene)
        done = subprocess.run(["valgrind", "--tool=callgrind", "--compress-strings=no", "--compress-pos=no",
                               "--callgrind-out-file=" + out, raylab, "-i" + self.scene_paths[scene], "-o" + image,
                               "-fppm", "--quiet", "--stats=" + stats] + one_process(raylab) + flags,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if done.returncode != 0:
            raise SystemExit("bench: callgrind of %s failed:\n%s" % (scene, done.stderr.decode(errors="replace")))
        with open(stats) as f:
            rays = json.load(f)["total_rays"]
        totals = categorise(callgrind_line_costs(out))
        os.remove(out)
        return totals, rays

    def profile(self):
        if not shutil.which("valgrind"):
            return "valgrind is not installed (apt-get install valgrind): no profile."
        builds = [("before", self.profile_baseline)] if self.profile_baseline else []
        builds.append(("after" if builds else "", self.profile_raylab))
        results = {}
        for scene in SCENES:
            flags = ["-ar3", "-at0.3"] if scene == "aa" else []
            for tag, raylab in builds:
                results[scene, tag] = self.profile_of(raylab, scene, flags)
        categories = [c for c, _, _ in PROFILE_RULES]
        categories = [c for i, c in enumerate(categories) if c not in categories[:i]]
        heads = [("%s %s" % (scene, tag)).strip() for scene in SCENES for tag, _ in builds]
        lines = ["Instructions per ray (every ray traced), by what the source line does:", "",
                 "| | " + " | ".join(heads) + " |", "| --- |" + " --- |" * len(heads)]
        for category in categories + ["total"]:
            cells = []
            for scene in SCENES:
                for tag, _ in builds:
                    totals, rays = results[scene, tag]
                    cost = sum(totals.values()) if category == "total" else totals.get(category, 0)
                    cells.append("%.0f" % (cost / rays) if cost else "0")
            lines.append("| %s | %s |" % (category, " | ".join(cells)))
        return "\n".join(lines)

    # ---- scaling with the number of objects ----
    def sphere_grid_scene(self, k):
        path = os.path.join(self.out, "grid%d.rl" % (k * k))
        lines = ["# %d x %d spheres covering the same part of the picture (tools/bench.py)." % (k, k),
                 "Globals: picwidth 320 picheight 240 :end",
                 "Plane: normal 0 -1 0 offset -1 texture: color 0.8 0.8 0.8 :end :end",
                 "Light: location -6 -12 8 :end",
                 "Camera: location 0 -16 0 viewpoint 0 0 0 :end"]
        step = 10.0 / k
        for i in range(k):
            for j in range(k):
                lines.append("Sphere: centre %.6f 0 %.6f radius %.6f texture: color %.2f %.2f 0.5 phong 0.5 :end :end" % (
                    -5.0 + step * (i + 0.5), -5.0 + step * (j + 0.5), 0.4 * step, 0.3 + 0.7 * i / k, 0.3 + 0.7 * j / k))
        with open(path, "w") as f:
            f.write("\n".join(lines) + "\n")
        self.scene_paths["grid%d" % (k * k)] = path
        return "grid%d" % (k * k)

    def scaling(self):
        lines = ["| spheres | CPU s | instructions | rays | instructions per ray |", "| --- | --- | --- | --- | --- |"]
        results = []
        for k in (3, 100):
            scene = self.sphere_grid_scene(k)
            runs = [self.render(scene, "scale", []) for _ in range(7)]
            cpu = min(run[0] for run in runs)
            rays = runs[0][1]["total_rays"]
            image = os.path.join(self.out, "%s-count.ppm" % scene)
            count, counter = count_instructions([self.raylab, "-i" + self.scene_paths[scene], "-o" + image, "-fppm",
                                                 "--quiet"] + one_process(self.raylab))
            results.append((cpu, count))
            lines.append("| %d | %.3f | %s | %d | %s |" % (k * k, cpu, "-" if count is None else "%d" % count, rays,
                                                          "-" if count is None else "%.0f" % (count / rays)))
        (cpu9, count9), (cpu10k, count10k) = results
        lines += ["", "10 000 spheres cost %.2fx the CPU time of 9%s." % (
            cpu10k / cpu9, "" if count9 is None else " and %.2fx the instructions (%s)" % (count10k / count9, counter))]
        return "\n".join(lines)

    # ---- loading ----
    def load(self):
        lines = ["| scene | MB | CPU s | MB per CPU s | instructions per byte |", "| --- | --- | --- | --- | --- |"]
        path = self.scene_paths["mesh"]
        size = os.path.getsize(path)
        command = [self.raylab, "-i" + path, "-w1", "-h1", "-fnone", "--quiet"] + one_process(self.raylab)
        cpu = min(run_timed(command)[0] for _ in range(7))
        count, _ = count_instructions(command)
        lines.append("| mesh (80 000 triangles, parsed and prepared) | %.2f | %.3f | %.0f | %s |" % (
            size / 1e6, cpu, size / 1e6 / cpu, "-" if count is None else "%.0f" % (count / size)))
        return "\n".join(lines)

    # ---- POV-Ray ----
    def pov_file(self, scene):
        pov = os.path.join(self.out, scene + ".pov")
        if not os.path.exists(pov):
            with open(pov, "w") as f:
                subprocess.run([sys.executable, os.path.join(TOP, "tools", "rl2pov.py"), self.scene_paths[scene]],
                               stdout=f, check=True)
        return pov

    def pov_render(self, scene, tag, flags):
        pov = self.pov_file(scene)
        image = os.path.join(self.out, "%s-pov-%s.ppm" % (scene, tag))
        command = ["povray", "+I" + pov, "+O" + image, "+W320", "+H240", "+FP", "-D", "+WT1",
                   "File_Gamma=1.0", "-V"] + flags
        cpu, done = run_timed(command, cwd=self.out)
        text = done.stderr.decode(errors="replace")
        # POV-Ray's camera rays are its pixels (a border included) plus its
        # anti-aliasing samples.
        match = re.search(r"Pixels:\s+(\d+)\s+Samples:\s+(\d+)", text)
        samples_per_pixel = (int(match.group(1)) + int(match.group(2))) / (320 * 240) if match else float("nan")
        return cpu, samples_per_pixel, image

    def pov_cpu_table(self):
        """Our CPU time over POV-Ray's per bench scene (best of seven runs, ours and
        POV-Ray's interleaved), with --baseline's beside when given."""
        before = ["before: CPU s", "before / POV-Ray"] if self.baseline else []
        heads = (["scene", "POV-Ray CPU s"] + before +
                 ["our CPU s", "ours / POV-Ray", "our rays", "rays per CPU s", "instructions per ray"])
        lines = ["| " + " | ".join(heads) + " |", "|" + " --- |" * len(heads)]
        ratios, before_ratios, counters = [], [], set()
        for scene in SCENES:
            flags = ["-ar3", "-at0.3"] if scene == "aa" else []
            pov_flags = ["+AM2", "+A0.3", "+R4"] if scene == "aa" else ["-A"]
            ours, theirs, old = [], [], []
            for _ in range(7):
                if self.baseline:
                    old.append(self.render(scene, "pov-before", flags, self.baseline)[0])
                run = self.render(scene, "pov-match", flags)
                ours.append(run[0])
                rays = run[1]["total_rays"]
                theirs.append(self.pov_render(scene, "plain", pov_flags)[0])
            ours, theirs = min(ours), min(theirs)
            per_ray, counter = self.instructions_per_ray(self.raylab, scene, flags, rays)
            counters.add(counter)
            ratios.append(ours / theirs)
            cells = ["%s (%s)" % (scene, DESCRIPTIONS[scene]), "%.3f" % theirs]
            if self.baseline:
                before_ratios.append(min(old) / theirs)
                cells += ["%.3f" % min(old), "%.2f" % (min(old) / theirs)]
            cells += ["%.3f" % ours, "%.2f" % (ours / theirs), "%d" % rays, "%.0f" % (rays / ours), per_ray]
            lines.append("| " + " | ".join(cells) + " |")
        mean = lambda rs: math.exp(sum(math.log(r) for r in rs) / len(rs))
        lines += ["", "Geometric mean of ours / POV-Ray: %.2f%s. Rays: every ray traced (camera, shadow, reflected, "
                      "refracted); instructions: the whole process's (parsing included), counted by %s." % (
                          mean(ratios), " (before: %.2f)" % mean(before_ratios) if self.baseline else "",
                          " and ".join(sorted(counters)))]
        return "\n".join(lines)

    def povcpu(self):
        if not shutil.which("povray"):
            return "POV-Ray is not installed (apt-get install povray): no comparison."
        return self.pov_cpu_table()

    # ---- several processes ----
    def jobs(self):
        return jobs_table(self)

    def jobs_memory(self):  # the PSS table of --jobs alone (load does not change it)
        online = os.cpu_count() or 1
        return jobs_memory_table(self, [n for n in (1, 2, 4, 8, 16, 32, 64) if n <= online] or [1])

    def pov(self):
        if not shutil.which("povray"):
            return "POV-Ray is not installed (apt-get install povray): no comparison."
        version = subprocess.run(["povray", "--version"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT)
        name = [l for l in version.stdout.decode(errors="replace").splitlines() if l.startswith("POV-Ray")]
        lines = ["POV-Ray: %s" % (name[0].strip() if name else "unknown version"), "", self.pov_cpu_table()]
        lines += ["", "Anti-aliasing at level 3 / threshold 0.3 against POV-Ray's method 2 (+AM2 +A0.3 +R4), each "
                      "compared with its own exhaustive reference (ours: -ar4 -at0; POV-Ray: +AM2 +A0.0 +R5):", "",
                  "| scene | our rays/pixel | our PSNR dB | POV-Ray rays/pixel | POV-Ray PSNR dB |",
                  "| --- | --- | --- | --- | --- |"]
        for scene in SCENES:
            _, stats, image = self.render(scene, "aa3", ["-ar3", "-at0.3"])
            _, _, reference = self.render(scene, "aa-ref", ["-ar4", "-at0"])
            our_psnr, _ = compare(reference, image)
            _, spp, pov_image = self.pov_render(scene, "am2", ["+AM2", "+A0.3", "+R4"])
            _, _, pov_reference = self.pov_render(scene, "am2-ref", ["+AM2", "+A0.0", "+R5"])
            pov_psnr, _ = compare(pov_reference, pov_image)
            lines.append("| %s | %.2f | %.1f | %.2f | %.1f |" % (scene, stats["rays_per_pixel"], our_psnr, spp,
                                                                  pov_psnr))
        return "\n".join(lines)


def wall_time(command, cwd=None, runs=3):
    """The best of `runs` wall times of command, in seconds."""
    best = float("inf")
    for _ in range(runs):
        start = time.monotonic()
        done = subprocess.run(command, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        elapsed = time.monotonic() - start
        if done.returncode != 0:
            raise SystemExit("bench: %s failed:\n%s" % (" ".join(command), done.stderr.decode(errors="replace")))
        best = min(best, elapsed)
    return best


def process_tree(pid):
    """pid and its descendants, from /proc."""
    found, todo = [], [pid]
    while todo:
        p = todo.pop()
        found.append(p)
        try:
            with open("/proc/%d/task/%d/children" % (p, p)) as f:
                todo += [int(c) for c in f.read().split()]
        except OSError:
            pass
    return found


def pss_kib(pid):
    try:
        with open("/proc/%d/smaps_rollup" % pid) as f:
            for line in f:
                if line.startswith("Pss:"):
                    return int(line.split()[1])
    except OSError:
        pass
    return 0


def peak_pss(command):
    """The largest sum of the proportional set sizes of command and its
    children, sampled every 5 ms, in MiB."""
    child = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    peak = 0
    while child.poll() is None:
        peak = max(peak, sum(pss_kib(p) for p in process_tree(child.pid)))
        time.sleep(0.005)
    if child.returncode != 0:
        raise SystemExit("bench: %s failed" % " ".join(command))
    return peak / 1024.0


def jobs_table(bench):
    online = os.cpu_count() or 1
    counts = [n for n in (1, 2, 4, 8, 16, 32, 64) if n <= online] or [1]
    have_pov = shutil.which("povray") is not None
    lines = ["Processors online: %d; wall seconds, the best of three runs." % online, "",
             "| scene | processes | wall s | speed-up | POV-Ray wall s (+WTn) | POV-Ray speed-up |",
             "| --- | --- | --- | --- | --- | --- |"]
    # (label, scene, our flags, POV-Ray's), as in the POV-Ray comparison
    cases = [(scene, scene, ["-ar3", "-at0.3"] if scene == "aa" else [],
              ["+W320", "+H240"] + (["+AM2", "+A0.3", "+R4"] if scene == "aa" else ["-A"])) for scene in SCENES]
    cases.append(("spheres 800 x 600 -ar2", "spheres", ["-w800", "-h600", "-ar2"],
                  ["+W800", "+H600", "+AM2", "+A0.3", "+R2"]))
    for label, scene, flags, pov_flags in cases:
        ours, theirs = {}, {}
        for n in counts:
            command = [bench.raylab, "-i" + bench.scene_paths[scene], "-fnone", "--quiet", "-j%d" % n] + flags
            ours[n] = wall_time(command)
            if have_pov:
                theirs[n] = wall_time(["povray", "+I" + bench.pov_file(scene), "-F", "-D", "+WT%d" % n,
                                       "File_Gamma=1.0", "-V"] + pov_flags, cwd=bench.out)
            lines.append("| %s | %d | %.3f | %.2f | %s | %s |" % (
                label, n, ours[n], ours[1] / ours[n], "%.3f" % theirs[n] if have_pov else "-",
                "%.2f" % (theirs[1] / theirs[n]) if have_pov else "-"))
        bench.jobs_rows = [(n, ours[n], ours[1] / ours[n]) for n in counts]  # the last case: the figure's
    lines += ["", "![Speed-up of the sphere grid at 800 x 600, level 2, against the number of processes]"
                  "(img/bench-jobs.svg)"]
    bench.jobs_subtitle = "scenes/bench/spheres.rl, 800 x 600, -ar2; %d processors online" % online
    return "\n".join(lines + [""] + [jobs_memory_table(bench, counts)])


def jobs_memory_table(bench, counts):
    memory = ["Peak proportional set size of all the processes together (parent and workers, from "
                 "/proc/PID/smaps_rollup every 5 ms), the 80 000-triangle mesh at 800 x 600, level 2:", "",
              "| processes | peak PSS MiB | against -j1 |", "| --- | --- | --- |"]
    one = None
    for n in sorted(set([1, 2, 4] + counts)):
        mib = peak_pss([bench.raylab, "-i" + bench.scene_paths["mesh"], "-fnone", "--quiet", "-j%d" % n,
                        "-w800", "-h600", "-ar2"])
        one = one or mib
        memory.append("| %d | %.1f | %.2f |" % (n, mib, mib / one))
    return "\n".join(memory)


def write_docs(sections, bench):
    path = os.path.join(TOP, "docs", "performance.md")
    text = open(path).read()
    for name, table in sections.items():
        begin, end = "<!-- bench:%s -->" % name, "<!-- /bench:%s -->" % name
        if begin in text and end in text:
            head, rest = text.split(begin, 1)
            _, tail = rest.split(end, 1)
            text = head + begin + "\n" + table + "\n" + end + tail
    with open(path, "w") as f:
        f.write(text)
    # The figures are drawn from the tables just written (tools/perfplots.py).
    import perfplots
    svgs = perfplots.write_plots(text, os.path.join(TOP, "docs", "img"))
    if "jobs" in sections:
        svgs.append(perfplots.write_jobs_plot(bench.jobs_rows, os.path.join(TOP, "docs", "img"), bench.jobs_subtitle))
    for svg in svgs:
        print("bench: wrote %s" % os.path.relpath(svg, TOP))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(TOP, "build"))
    parser.add_argument("--out", default=os.path.join(TOP, "build", "bench"))
    parser.add_argument("--only", default="aa,soft,recdepth,pov")
    parser.add_argument("--write-docs", action="store_true")
    parser.add_argument("--baseline", help="a build to count instructions per ray of beside --build's (ipr)")
    parser.add_argument("--profile-build", help="a build with -g for the profile (default: --build)")
    parser.add_argument("--profile-baseline", help="a build with -g to profile beside --profile-build")
    parser.add_argument("--jobs", action="store_true", help="the several-processes table only (--only jobs)")
    args = parser.parse_args()
    if args.jobs:
        args.only = "jobs"
    bench = Bench(args)
    sections = {}
    for name in args.only.split(","):
        table = getattr(bench, name)()
        sections[name] = table
        print("## %s\n\n%s\n" % (name, table), flush=True)
    if args.write_docs:
        write_docs(sections, bench)


if __name__ == "__main__":
    main()
