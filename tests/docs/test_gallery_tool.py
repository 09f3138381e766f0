"""tools/gallery's parts: its PNG reader (against an independent encoder here
and against libpng's output), the pixel comparison, the document sections,
and --check on a one-picture gallery that is then broken in each way it
must notice."""
import contextlib
import importlib.machinery
import importlib.util
import io
import os
import shutil
import struct
import subprocess
import tempfile
import unittest
import zlib

SOURCE = os.environ.get("RAYLAB_SOURCE_DIR") or os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
RAYLAB = os.environ.get("RAYLAB") or os.path.join(SOURCE, "build", "src", "raylab")


def load_gallery():
    loader = importlib.machinery.SourceFileLoader("gallery", os.path.join(SOURCE, "tools", "gallery"))
    spec = importlib.util.spec_from_loader("gallery", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


gallery = load_gallery()


def test_pixels(width, height, seed=12345):
    """Deterministic RGB bytes: a gradient, noise, and small noise (0 to 7, so
    that Paeth's ties, which its tie-break decides, are frequent)."""
    out = bytearray()
    state = seed
    for y in range(height):
        for x in range(width):
            state = (state * 1103515245 + 12345) & 0x7fffffff
            out += bytes(((x * 37 + y * 11) & 255, (state >> 16) & 255, (state >> 8) & 7))
    return bytes(out)


def filter_row(kind, row, previous, bpp=3):
    """The forward PNG filters (PNG specification, 9.2), written independently of the reader."""
    out = bytearray()
    for i, value in enumerate(row):
        a = row[i - bpp] if i >= bpp else 0
        b = previous[i]
        c = previous[i - bpp] if i >= bpp else 0
        if kind == 0:
            predictor = 0
        elif kind == 1:
            predictor = a
        elif kind == 2:
            predictor = b
        elif kind == 3:
            predictor = (a + b) // 2
        else:
            p = a + b - c
            pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
            predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
        out.append((value - predictor) & 255)
    return bytes(out)


def chunk(kind, body):
    return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xffffffff)


def encode_png(width, height, pixels, filters=(0,), colour=2, split=1):
    stride = width * 3
    raw = bytearray()
    previous = bytes(stride)
    for y in range(height):
        row = pixels[y * stride:(y + 1) * stride]
        kind = filters[y % len(filters)]
        raw.append(kind)
        raw += filter_row(kind, row, previous)
        previous = row
    data = zlib.compress(bytes(raw), 9)
    parts = [data[i * len(data) // split:(i + 1) * len(data) // split] for i in range(split)]
    return (gallery.PNG_SIGNATURE + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour, 0, 0, 0)) +
            b"".join(chunk(b"IDAT", p) for p in parts) + chunk(b"IEND", b""))


class Temporary(unittest.TestCase):
    def setUp(self):
        self.work = tempfile.mkdtemp(prefix="raylab-gallery-test.")

    def tearDown(self):
        shutil.rmtree(self.work)

    def read(self, name):
        with open(os.path.join(self.work, name), encoding="utf-8") as f:
            return f.read()

    def write(self, name, data):
        path = os.path.join(self.work, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(data)
        return path


class PngReader(Temporary):
    def test_every_filter_type_round_trips(self):
        pixels = test_pixels(17, 12)
        for filters in ([0], [1], [2], [3], [4], [0, 1, 2, 3, 4]):
            path = self.write("f.png", encode_png(17, 12, pixels, filters, split=3))
            self.assertEqual(gallery.read_png(path), (17, 12, pixels), "filters %s" % filters)

    def test_errors_name_the_file_and_the_problem(self):
        good = encode_png(4, 3, test_pixels(4, 3))
        cases = [
            (b"GIF89a" + good[6:], "not a PNG file (no PNG signature)"),
            (good[:-5], "truncated chunk at byte %d" % (len(good) - 12)),
            (good[:41] + bytes([good[41] ^ 1]) + good[42:], "bad CRC in the IDAT chunk at byte 33"),
            (encode_png(4, 3, test_pixels(4, 3), colour=6), "bit depth 8, colour type 6, interlace 0"),
            (encode_png(4, 3, test_pixels(4, 3), filters=(5,)), "row 0 has unknown filter type 5"),
            (gallery.PNG_SIGNATURE + chunk(b"IEND", b""), "no IHDR chunk"),
        ]
        for number, (data, message) in enumerate(cases):
            path = self.write("bad%d.png" % number, data)
            with self.assertRaises(gallery.GalleryError, msg=message) as caught:
                gallery.read_png(path)
            self.assertIn(path + ": " + message, str(caught.exception))

    def test_reads_what_raylab_writes(self):
        scene = os.path.join(SOURCE, "scenes", "shading", "soft.rl")
        png, ppm = os.path.join(self.work, "s.png"), os.path.join(self.work, "s.ppm")
        done = subprocess.run([RAYLAB, "-i" + scene, "-o" + png, "-fpng", "-w40", "-h30", "--quiet"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        if done.returncode != 0:
            self.skipTest("raylab writes no PNG here: %s" % done.stderr.decode(errors="replace").strip())
        subprocess.run([RAYLAB, "-i" + scene, "-o" + ppm, "-fppm", "-w40", "-h30", "--quiet"], check=True)
        width, height, pixels = gallery.read_png(png)
        self.assertEqual((width, height), (40, 30))
        self.assertEqual((width, height, pixels), gallery.read_ppm(ppm))


class Comparison(unittest.TestCase):
    def test_identical_images_have_no_difference(self):
        image = (4, 3, test_pixels(4, 3))
        self.assertIsNone(gallery.pixel_differences(image, image))

    def test_a_difference_is_counted_and_located(self):
        pixels = bytearray(test_pixels(4, 3))
        pixels[(2 * 4 + 1) * 3 + 2] ^= 4      # x 1, y 2, blue
        pixels[(2 * 4 + 3) * 3] ^= 1          # x 3, y 2, red
        self.assertEqual(gallery.pixel_differences((4, 3, test_pixels(4, 3)), (4, 3, bytes(pixels))),
                         "2 of 12 pixels differ (the first at x 1, y 2; largest channel difference 4)")

    def test_sizes_differ(self):
        self.assertEqual(gallery.pixel_differences((4, 3, b""), (3, 4, b"")), "it is 4 x 3, the render 3 x 4")


class Documents(unittest.TestCase):
    def test_replace_section_keeps_what_is_around(self):
        text = "a\n<!-- gallery:x -->\nold\n<!-- /gallery:x -->\nb\n"
        self.assertEqual(gallery.replace_section(text, "x", "new", "d.md"),
                         "a\n<!-- gallery:x -->\nnew\n<!-- /gallery:x -->\nb\n")

    def test_a_missing_or_doubled_marker_is_an_error(self):
        for text in ("no markers", "<!-- gallery:x -->", "<!-- /gallery:x --><!-- gallery:x -->",
                     "<!-- gallery:x --><!-- gallery:x --><!-- /gallery:x -->"):
            with self.assertRaises(gallery.GalleryError) as caught:
                gallery.replace_section(text, "x", "new", "d.md")
            self.assertEqual(str(caught.exception),
                             "d.md: needs one <!-- gallery:x --> ... <!-- /gallery:x --> pair")

    def test_every_scene_of_the_folders_has_a_picture(self):
        listed = {p.scene for p in gallery.all_pictures()}
        for folder in ("patterns", "mapping", "geometry", "shading"):
            for name in os.listdir(os.path.join(SOURCE, "scenes", folder)):
                if name.endswith(".rl"):
                    self.assertIn("scenes/%s/%s" % (folder, name), listed)
        for scene in ("scenes/demo1.rl", "scenes/mandel.rl", "scenes/showcase.rl"):
            self.assertIn(scene, listed)
        names = [p.name for p in gallery.all_pictures()]
        self.assertEqual(len(names), len(set(names)), "two pictures share a name")

    def test_an_unlisted_scene_is_appended(self):
        with tempfile.TemporaryDirectory() as top:
            os.makedirs(os.path.join(top, "scenes", "geometry"))
            for name in ("sphere.rl", "zz-new.rl", "notes.txt"):
                open(os.path.join(top, "scenes", "geometry", name), "w").close()
            for folder in ("patterns", "mapping", "shading"):
                os.makedirs(os.path.join(top, "scenes", folder))
            geometry = [g for g in gallery.galleries(top) if g[0] == "docs/geometry.md"][0][3]
            self.assertEqual((geometry[-1].name, geometry[-1].scene, geometry[-1].label),
                             ("geom-zz-new", "scenes/geometry/zz-new.rl", "zz-new"))
            self.assertEqual([p.scene for p in geometry].count("scenes/geometry/sphere.rl"), 1)

    def test_scene_text_is_shown_whole_in_a_fence_it_cannot_close(self):
        with tempfile.TemporaryDirectory() as top:
            os.makedirs(os.path.join(top, "scenes"))
            with open(os.path.join(top, "scenes", "s.rl"), "w") as f:
                f.write("# a ``` b\nSphere: :end\n\n")
            picture = gallery.Picture("s", "scenes/s.rl", "s")
            self.assertEqual(gallery.scene_text(picture, top), "````\n# a ``` b\nSphere: :end\n````")

    def test_beside_and_grid_cells(self):
        p = gallery.Picture("pattern-x", "scenes/patterns/x.rl", "x <&> \"y\"", gallery.SMALL + ["-q"])
        self.assertEqual(gallery.image_tag(p, "docs/textures.md"),
                         '<img src="img/pattern-x.png" alt="x &lt;&amp;&gt; &quot;y&quot;">')
        self.assertEqual(gallery.image_tag(p, "README.md"),
                         '<img src="docs/img/pattern-x.png" alt="x &lt;&amp;&gt; &quot;y&quot;">')
        self.assertEqual(gallery.caption(p), "<code>scenes/patterns/x.rl</code> with <code>-q</code>")


class Check(Temporary):
    """--check on a one-picture gallery in a scratch tree."""

    SCENE = b"Globals: backgroundcolor 0.2 0.3 0.5 :end\nSphere: :end\nLight: :end\n"

    def setUp(self):
        super().setUp()
        if not os.access(RAYLAB, os.X_OK):
            self.skipTest("no raylab at %s" % RAYLAB)
        self.saved = gallery.GALLERIES, gallery.FOLDERS
        self.picture = gallery.Picture("t", "scenes/t.rl", "t", ["-w16", "-h12"])
        gallery.GALLERIES = [("docs/t.md", "t", "grid", [self.picture])]
        gallery.FOLDERS = {}
        self.write("scenes/t.rl", self.SCENE)
        self.write("docs/t.md", b"# T\n\n<!-- gallery:t -->\n<!-- /gallery:t -->\n")
        ppm = os.path.join(self.work, "t.ppm")
        gallery.render(RAYLAB, self.picture, ppm, "ppm", self.work)
        self.width, self.height, self.pixels = gallery.read_ppm(ppm)
        os.remove(ppm)
        self.write("docs/img/t.png", encode_png(self.width, self.height, self.pixels, (4, 1)))
        for doc, text in gallery.documents(self.work).items():
            self.write(doc, text.encode())

    def tearDown(self):
        gallery.GALLERIES, gallery.FOLDERS = self.saved
        super().tearDown()

    def check(self):
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            status = gallery.check(RAYLAB, self.work)
        return status, out.getvalue().splitlines()

    def test_the_untouched_gallery_passes(self):
        self.assertEqual(self.check(), (0, ["gallery: 1 pictures checked, 0 problem(s)"]))
        self.assertIn('<img src="img/t.png" alt="t">', self.read("docs/t.md"))

    def test_one_changed_pixel_fails(self):
        pixels = bytearray(self.pixels)
        pixels[(5 * self.width + 7) * 3 + 1] ^= 1
        self.write("docs/img/t.png", encode_png(self.width, self.height, bytes(pixels), (2,)))
        status, lines = self.check()
        self.assertEqual(status, 1)
        self.assertEqual(lines[0], "gallery: docs/img/t.png is not what raylab -iscenes/t.rl -w16 -h12 renders now: "
                                   "1 of 192 pixels differ (the first at x 7, y 5; largest channel difference 1)")

    def test_other_png_bytes_with_the_same_pixels_pass(self):
        self.write("docs/img/t.png", encode_png(self.width, self.height, self.pixels, (0, 3), split=2))
        self.assertEqual(self.check()[0], 0)

    def test_a_missing_picture_a_stray_picture_and_an_edited_document_fail(self):
        os.remove(os.path.join(self.work, "docs/img/t.png"))
        self.write("docs/img/old.png", b"")
        text = self.read("docs/t.md").replace('alt="t"', 'alt="u"')
        self.write("docs/t.md", text.encode())
        status, lines = self.check()
        self.assertEqual(status, 1)
        self.assertEqual(lines, [
            "gallery: docs/img/t.png is missing (run tools/gallery)",
            "gallery: docs/img/old.png is made by no gallery picture (tools/gallery removes it)",
            "gallery: docs/t.md: the gallery section is not what tools/gallery writes",
            "gallery: 1 pictures checked, 3 problem(s)"])

    def test_a_scene_that_fails_to_render_names_the_error(self):
        self.write("scenes/t.rl", b"Sphere: radius -1 :end\n")
        with self.assertRaises(gallery.GalleryError) as caught:
            self.check()
        self.assertIn("scenes/t.rl:1:16", str(caught.exception))


if __name__ == "__main__":
    unittest.main(verbosity=2)
