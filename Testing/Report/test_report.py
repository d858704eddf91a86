# SPDX-License-Identifier: BSD-3-Clause
"""The main job end to end: phongshade's report on a tiny sweep, its figures, and its errors.

Run by CTest under Xvfb with PHONGSHADE (the executable) and REPORT_TMP (a scratch folder).
Each assertion is a property the measured numbers must have, not a stored result.
"""
import csv
import math
import os
import shutil
import subprocess
import unittest

EXE = os.environ["PHONGSHADE"]
TMP = os.environ["REPORT_TMP"]
HEADER = ("method,segments,triangles,width,height,preprocess_ms,render_ms,total_ms,rmse,max_abs,"
          "p99_abs,interior_rmse,highlight_peak_ratio,highlight_shift_px,edge_jump,edge_kink,"
          "coverage_mismatch")
METHODS = ["filter_flat", "filter_gouraud", "pass_flat", "pass_gouraud", "pass_phong", "pass_adaptive",
           "vtk_flat", "vtk_phong", "vtk_phong_msaa8"]
LEVELS = [8, 24]


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)


def rows_of(folder):
    with open(os.path.join(folder, "report.csv"), newline="") as f:
        header = f.readline().strip()
        rows = list(csv.DictReader(f, fieldnames=header.split(",")))
    return header, {(r["method"], int(r["segments"])): r for r in rows}


class DefaultScene(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(TMP, "sweep")
        shutil.rmtree(cls.out, ignore_errors=True)
        cls.proc = run("--segments", ",".join(map(str, LEVELS)), "--size", "400x250",
                       "--repetitions", "1", "-o", cls.out)
        print(cls.proc.stdout[-3000:], cls.proc.stderr[-3000:])

    def setUp(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        self.header, self.rows = rows_of(self.out)

    def value(self, method, level, column):
        return float(self.rows[(method, level)][column])

    def test_every_row_and_file(self):
        self.assertEqual(self.header, HEADER)
        self.assertEqual(set(self.rows), {(m, s) for m in METHODS for s in LEVELS})
        for m in METHODS:
            for s in LEVELS:
                for sub in ("images", "heatmaps"):
                    path = os.path.join(self.out, sub, f"{m}_{s}.png")
                    self.assertGreater(os.path.getsize(path), 1000, path)
        for name in ("report.md", "error_vs_time.png", "comparison.png", "comparison_zoom.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, name)), 1000, name)
        self.assertFalse(os.path.exists(os.path.join(self.out, ".phongshade-partial")))
        md = read(os.path.join(self.out, "report.md"))
        self.assertIn("![", md)
        self.assertIn("1/510", md)  # the 8-bit floor under VTK's rows is stated
        self.assertIn("(", self.proc.stdout)

    def test_progress_line(self):
        n = len(METHODS) * len(LEVELS)
        self.assertIn(f"[{n}/{n}]", self.proc.stdout)
        self.assertIn("s left", self.proc.stdout)

    def test_error_falls_with_segments(self):
        for m in ("filter_gouraud", "pass_gouraud", "pass_phong", "vtk_phong"):
            for column in ("rmse", "interior_rmse"):
                coarse, fine = (self.value(m, s, column) for s in LEVELS)
                self.assertLess(fine, coarse, f"{m} {column}")

    def test_phong_beats_gouraud_at_each_level(self):
        for s in LEVELS:
            self.assertLessEqual(self.value("pass_phong", s, "rmse"), self.value("pass_gouraud", s, "rmse"))
            self.assertLessEqual(self.value("pass_phong", s, "interior_rmse"),
                                 self.value("pass_gouraud", s, "interior_rmse"))

    def test_adaptive_no_worse_than_gouraud(self):
        for s in LEVELS:
            self.assertLessEqual(self.value("pass_adaptive", s, "rmse"), self.value("pass_gouraud", s, "rmse"))

    def test_gouraud_loses_the_highlight(self):
        s = LEVELS[0]
        gouraud = abs(1 - self.value("pass_gouraud", s, "highlight_peak_ratio"))
        phong = abs(1 - self.value("pass_phong", s, "highlight_peak_ratio"))
        self.assertGreater(gouraud, phong)
        self.assertLess(self.value("filter_gouraud", s, "highlight_peak_ratio"), 0.95)

    def test_mach_bands(self):
        s = LEVELS[0]
        flat = self.value("pass_flat", s, "edge_jump")
        for m in ("pass_gouraud", "pass_phong"):
            self.assertLess(self.value(m, s, "edge_jump"), 0.25 * flat, m)
        self.assertGreater(self.value("pass_gouraud", s, "edge_kink"), self.value("pass_phong", s, "edge_kink"))

    def test_pass_and_vtk_agree(self):
        # The same per-pixel equation drawn twice: their errors differ by VTK's 8-bit rounding.
        for s in LEVELS:
            self.assertLess(abs(self.value("pass_phong", s, "interior_rmse")
                                - self.value("vtk_phong", s, "interior_rmse")), 2 / 255)

    def test_numbers_are_sane(self):
        for (m, s), r in self.rows.items():
            self.assertGreater(float(r["render_ms"]), 0, m)
            self.assertAlmostEqual(float(r["total_ms"]), float(r["preprocess_ms"]) + float(r["render_ms"]),
                                   delta=1e-3 * float(r["total_ms"]) + 1e-6)
            for c in ("rmse", "max_abs", "p99_abs", "interior_rmse"):
                v = float(r[c])
                self.assertTrue(math.isfinite(v) and 0 <= v <= 1, (m, s, c, v))
            self.assertLessEqual(float(r["p99_abs"]), float(r["max_abs"]))
            self.assertEqual(int(r["width"]), 400)
            if m.startswith("vtk_"):
                self.assertEqual(float(r["preprocess_ms"]), 0.0)


class Options(unittest.TestCase):
    def test_textbook_leaves_out_vtk(self):
        out = os.path.join(TMP, "textbook")
        p = run("--textbook", "--segments", "8", "--size", "200x125", "--repetitions", "1", "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        _, rows = rows_of(out)
        self.assertEqual({m for m, _ in rows}, {m for m in METHODS if not m.startswith("vtk_")})
        self.assertIn("left out", read(os.path.join(out, "report.md")))

    def test_mesh_file_decimation_sweep(self):
        from vtkmodules.vtkFiltersSources import vtkSphereSource
        from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
        sphere = vtkSphereSource()
        sphere.SetThetaResolution(48)
        sphere.SetPhiResolution(24)
        mesh = os.path.join(TMP, "sphere.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputConnection(sphere.GetOutputPort())
        writer.SetFileName(mesh)
        writer.Write()
        out = os.path.join(TMP, "mesh")
        p = run(mesh, "--segments", "10,100", "--methods", "pass_gouraud,pass_phong", "--size", "200x125",
                "--repetitions", "1", "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        _, rows = rows_of(out)
        self.assertEqual(set(rows), {(m, s) for m in ("pass_gouraud", "pass_phong") for s in (10, 100)})
        self.assertLess(int(rows[("pass_phong", 10)]["triangles"]), int(rows[("pass_phong", 100)]["triangles"]))
        self.assertEqual(float(rows[("pass_phong", 100)]["rmse"]), 0.0)  # the reference itself
        self.assertGreater(float(rows[("pass_phong", 10)]["rmse"]), 0.0)
        self.assertIn("no analytic surface", read(os.path.join(out, "report.md")))

    def test_bad_input_exits_2_with_one_message(self):
        cases = [
            (["--methods", "pass_phong,warp_drive"], "unknown method"),
            (["--size", "12x9000"], "--size"),
            (["--size", "800by500"], "--size"),
            (["--segments", "8,zero"], "--segments"),
            ([os.path.join(TMP, "missing.ply")], "no such file"),
            ([os.path.join(TMP, "mesh.xyz")], "unsupported"),
            (["--textbook", "--methods", "vtk_phong"], "--textbook"),
            (["--frobnicate"], "unknown option"),
        ]
        for args, text in cases:
            out = os.path.join(TMP, "bad")
            shutil.rmtree(out, ignore_errors=True)
            p = run(*args, "--repetitions", "1", "-o", out)
            self.assertEqual(p.returncode, 2, args)
            self.assertIn(text, p.stderr, args)
            self.assertFalse(os.path.exists(os.path.join(out, "report.csv")), args)

    def test_unwritable_folder(self):
        blocker = os.path.join(TMP, "a_file")
        with open(blocker, "w") as f:
            f.write("not a folder")
        p = run("--segments", "8", "--repetitions", "1", "-o", os.path.join(blocker, "out"))
        self.assertEqual(p.returncode, 2)
        self.assertIn("cannot write", p.stderr)

    def test_help_names_every_option(self):
        p = run("--help")
        self.assertEqual(p.returncode, 0)
        for word in ("--segments", "--methods", "--size", "--textbook", "-o", "mesh", *METHODS):
            self.assertIn(word, p.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
