# SPDX-License-Identifier: MIT
"""The Python module against a built or installed liblucerna.so.0 (LUCERNA_LIBRARY or the
system's), compared with the `lucerna` program ($LC_CLI) and with closed forms."""
import os
import subprocess
import sys
import tempfile
import threading
import unittest

import numpy

import lucerna

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.environ.get("LC_SOURCE_DIR", os.path.join(HERE, "..", ".."))
EXAMPLE = os.path.join(SOURCE, "examples", "receding-spheres.yaml")
SMALL = ["render.resolution_percentage=25"]
CLI = os.environ.get("LC_CLI")

TEXT = """format: lucerna/1
render: {resolution_x: 40, resolution_y: 30, use_antialiasing: false}
camera: {location: [0, -6, 3], look_at: [0, 0, 0]}
materials:
  - {name: Red, diffuse_color: [0.8, 0.1, 0.1]}
objects:
  - {name: Floor, type: MESH, material: Red, mesh: {primitive: PLANE, radius: 5}}
  - {name: Lamp, type: LAMP, location: [1, -1, 3], lamp: {distance: 20}}
"""


def read_pfm(path):
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        w, h = (int(v) for v in f.readline().split())
        scale = float(f.readline())
        data = numpy.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(h, w, 3)[::-1]  # PFM rows are stored bottom first


class TestLucerna(unittest.TestCase):
    def test_version(self):
        self.assertEqual(lucerna.version(), "0.1.0")

    def test_lookups_and_changes(self):
        s = lucerna.Scene.from_string(TEXT, "t.yaml")
        self.assertEqual(s.objects, ["Floor", "Lamp"])
        self.assertEqual(s.lamps, ["Lamp"])
        self.assertEqual(s.materials, ["Red"])
        self.assertEqual(s.size, (40, 30))
        self.assertEqual(s.object("Floor")["material"], "Red")
        self.assertEqual(s.object("Lamp")["location"], [1.0, -1.0, 3.0])
        self.assertEqual(s.lamp("Lamp").distance, 20.0)
        self.assertAlmostEqual(s.material("Red").diffuse_color[0], 0.8, places=6)
        # BI's Inverse Square, D / (D + r^2): D = 10, r = 10 -> 1/11
        s.set("objects.Lamp.lamp.falloff_type", "INVERSE_SQUARE")
        s.set("objects.Lamp.lamp.distance", 10.0)
        self.assertAlmostEqual(s.visibility("Lamp", 10), 10 / 110, places=7)
        s.set("objects.Lamp.lamp.use_sphere", True)
        self.assertEqual(s.visibility("Lamp", 10.5), 0.0)
        s.set("materials.Red.diffuse_color", [0.1, 0.2, 0.9])
        self.assertAlmostEqual(s.material("Red").diffuse_color[2], 0.9, places=6)
        s.set("render.resolution_percentage", 50)
        self.assertEqual(s.size, (20, 15))
        self.assertEqual(s.render_settings["width"], 20)
        with self.assertRaises(lucerna.Error) as e:
            s.set("objects.Lamp.lamp.distance", -1.0)
        self.assertEqual(e.exception.file, "--set")
        self.assertIn("distance", e.exception.path)
        self.assertEqual(s.lamp("Lamp").distance, 10.0)  # unchanged

    def test_errors(self):
        with self.assertRaises(lucerna.Error) as e:
            lucerna.Scene.from_string("format: lucerna/1\nrender: {resolution_x: -3}\n", "bad.yaml")
        self.assertEqual((e.exception.file, e.exception.line), ("bad.yaml", 2))
        self.assertTrue(str(e.exception).startswith("bad.yaml:2:"))
        with self.assertRaises(lucerna.Error):
            lucerna.Scene.open(os.path.join(HERE, "no-such-scene.yaml"))
        with self.assertRaises(lucerna.Error) as e:
            lucerna.Scene.from_string(b"BLENDER-v279REND", "x.blend")
        # the .blend reader's error: the file and what is wrong at which block and offset
        self.assertEqual(e.exception.file, "x.blend")
        self.assertIn("truncated", e.exception.message)
        self.assertIn("file offset 12", e.exception.message)

    def test_falloff(self):
        lamp = lucerna.default_lamp(lucerna.COMPAT_249, ["falloff_type=INVERSE_SQUARE"])
        # D = 20 (a new 2.49 lamp): 20 / (20 + 400)
        self.assertAlmostEqual(lucerna.visibility(lamp, 20), 20 / 420, places=7)
        self.assertEqual(lucerna.visibility(lamp, [0, 20])[0], 1.0)

    def test_render_matches_cli(self):
        s = lucerna.Scene.open(EXAMPLE, SMALL)
        stats = {}
        calls = []
        px = s.render(progress=lambda d, t: calls.append((d, t)), stats=stats)
        self.assertEqual(px.shape, (90, 160, 4))
        self.assertEqual(px.dtype, numpy.float32)
        self.assertTrue(calls and calls[-1][0] == calls[-1][1])
        self.assertEqual(stats["camera_rays"] >= 160 * 90, True)
        with tempfile.TemporaryDirectory() as tmp:
            mine = os.path.join(tmp, "py.pfm")
            s.render_image().write(mine)
            numpy.testing.assert_array_equal(read_pfm(mine), px[:, :, :3])
            if CLI:
                cli = os.path.join(tmp, "cli.pfm")
                subprocess.run([CLI, "render", EXAMPLE, "-o", cli, "--set", SMALL[0]], check=True)
                numpy.testing.assert_array_equal(read_pfm(cli), px[:, :, :3])
                # python3 -m lucerna render writes the same file as the program
                pym = os.path.join(tmp, "m.png")
                clp = os.path.join(tmp, "c.png")
                subprocess.run([sys.executable, "-m", "lucerna", "render", EXAMPLE, "-o", pym,
                                "--set", SMALL[0]], check=True)
                subprocess.run([CLI, "render", EXAMPLE, "-o", clp, "--set", SMALL[0]], check=True)
                with open(pym, "rb") as a, open(clp, "rb") as b:
                    self.assertEqual(a.read(), b.read())
        region = s.render(region=(10, 20, 30, 25))
        numpy.testing.assert_array_equal(region, px[20:25, 10:30])

    def test_blend(self):
        # A .blend opens like a scene file (the 2.48 default cube, tests/blend/data) and renders
        # the same pixels as the program does from the same file.
        path = os.path.join(SOURCE, "tests", "blend", "data", "BlenderDefault_248.blend")
        s = lucerna.Scene.open(path, ["render.resolution_percentage=10"])
        px = s.render()
        self.assertEqual(px.ndim, 3)
        self.assertGreater(float(px[:, :, :3].max()), 0.0)
        if CLI:
            with tempfile.TemporaryDirectory() as tmp:
                cli = os.path.join(tmp, "cli.pfm")
                subprocess.run([CLI, "render", path, "-o", cli, "--set",
                                "render.resolution_percentage=10"], check=True)
                numpy.testing.assert_array_equal(read_pfm(cli), px[:, :, :3])

    def test_cancel(self):
        s = lucerna.Scene.open(EXAMPLE, SMALL)
        c = lucerna.Cancel()
        c.cancel()
        with self.assertRaises(lucerna.Error) as e:
            s.render(cancel=c)
        self.assertEqual(e.exception.status, 4)  # LC_ERROR_INTERRUPTED

    def test_cli_errors(self):
        r = subprocess.run([sys.executable, "-m", "lucerna", "render", EXAMPLE, "-o", "x.tif"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        r = subprocess.run([sys.executable, "-m", "lucerna", "falloff", "--set",
                            "falloff_type=INVERSE_SQUARE", "--at", "20"], capture_output=True,
                           text=True)
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stdout.split("\n")[1], "20\t0.0476190485\t0.0476190485")

    def test_threads(self):
        s = lucerna.Scene.open(EXAMPLE, SMALL)
        out = [None, None]

        def work(i):
            out[i] = s.render(threads=1)
        ts = [threading.Thread(target=work, args=(i,)) for i in range(2)]
        for t in ts:
            t.start()
        for t in ts:
            t.join()
        numpy.testing.assert_array_equal(out[0], out[1])


if __name__ == "__main__":
    unittest.main()
