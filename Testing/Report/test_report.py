# SPDX-License-Identifier: BSD-3-Clause
"""The main job end to end: phongshade's report on a tiny sweep, its figures, and its errors.

Run by CTest under Xvfb with PHONGSHADE (the executable) and REPORT_TMP (a scratch folder).
Each assertion is a property the measured numbers must have, not a stored result.
"""
import csv
import math
import os
import re
import shutil
import subprocess
import unittest

EXE = os.environ["PHONGSHADE"]
TMP = os.environ["REPORT_TMP"]
HEADER = ("method,segments,triangles,width,height,preprocess_ms,render_ms,total_ms,rmse,max_abs,"
          "p99_abs,interior_rmse,highlight_peak_ratio,highlight_shift_px,edge_jump,edge_kink,"
          "coverage_mismatch,max_abs_to_phong")
METHODS = ["filter_flat", "filter_gouraud", "pass_flat", "pass_gouraud", "pass_phong", "pass_adaptive",
           "pass_adaptive_4", "vtk_flat", "vtk_phong", "vtk_phong_msaa8"]
TOLERANCES = {"pass_adaptive": 0.5 / 255, "pass_adaptive_4": 4 / 255}
LEVELS = [8, 16, 32]  # three levels: the order of convergence is a least-squares fit over them


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def run(*args):
    return subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)


def orders_of(folder):
    with open(os.path.join(folder, "convergence.csv"), newline="") as f:
        return {r["method"]: r for r in csv.DictReader(f)}


def slope(xs, ys):
    """Least-squares slope of ys against xs."""
    mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
    return (sum((x - mx) * (y - my) for x, y in zip(xs, ys))
            / sum((x - mx) ** 2 for x in xs))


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
        self.assertTrue(os.path.exists(os.path.join(self.out, "convergence.csv")))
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
                coarse, fine = (self.value(m, s, column) for s in (LEVELS[0], LEVELS[-1]))
                self.assertLess(fine, coarse, f"{m} {column}")

    def test_phong_beats_gouraud_at_each_level(self):
        for s in LEVELS:
            self.assertLessEqual(self.value("pass_phong", s, "rmse"), self.value("pass_gouraud", s, "rmse"))
            self.assertLessEqual(self.value("pass_phong", s, "interior_rmse"),
                                 self.value("pass_gouraud", s, "interior_rmse"))

    def test_adaptive_no_worse_than_gouraud(self):
        for s in LEVELS:
            self.assertLessEqual(self.value("pass_adaptive", s, "rmse"), self.value("pass_gouraud", s, "rmse"))

    def test_adaptive_at_two_tolerances(self):
        md = read(os.path.join(self.out, "report.md"))
        for m, tol in TOLERANCES.items():
            # the markdown says which tolerance each row was drawn with
            self.assertEqual(md.count(f"`{m}` (Gouraud where a derived bound keeps it within "
                                      f"{tol * 255:g}/255 of Phong)"), 1, m)
            for s in LEVELS:
                # the guarantee, seen in the image: within the tolerance of pass_phong's image
                self.assertLessEqual(self.value(m, s, "max_abs_to_phong"), tol + 1e-6, (m, s))
                # so its error lands between Phong's and Gouraud's
                self.assertGreaterEqual(self.value(m, s, "rmse"), self.value("pass_phong", s, "rmse") - 0.1 / 255)
                self.assertLessEqual(self.value(m, s, "rmse"), self.value("pass_gouraud", s, "rmse") + 0.1 / 255)
        for s in LEVELS:
            self.assertEqual(self.value("pass_phong", s, "max_abs_to_phong"), 0.0)
            # Gouraud's own distance from Phong is what adaptive keeps within its tolerance
            self.assertGreater(self.value("pass_gouraud", s, "max_abs_to_phong"), 4 / 255)
        # (Whether adaptive interpolates at all here is the pass's cost prediction's choice: at
        # 400x250 deciding does not pay, so both rows may be Phong's image; the default report
        # size is where they differ. Each row's tolerance is stated once, checked above.)

    def test_orders_of_convergence(self):
        orders = orders_of(self.out)
        self.assertEqual(list(orders), METHODS)
        md = read(os.path.join(self.out, "report.md"))
        self.assertIn("## Order of convergence", md)
        self.assertIn("order of convergence", self.proc.stdout)
        for m, r in orders.items():
            self.assertEqual(r["levels"], " ".join(map(str, LEVELS)), m)
            self.assertEqual(r["h"], "1/segments")
            self.assertEqual(int(r["expected_order"]), 1 if m.endswith("_flat") else 2, m)
            # the least-squares slope of log(interior RMSE) against log(1/segments)
            fitted = slope([-math.log(s) for s in LEVELS],
                           [math.log(self.value(m, s, "interior_rmse")) for s in LEVELS])
            self.assertAlmostEqual(float(r["order"]), fitted, delta=1e-4, msg=m)
            expected = "O(h)" if m.endswith("_flat") else "O(h²)"
            self.assertIn(f"| {m} | {float(r['order']):.2f} | {r['expected_order']} ({expected}) | "
                          f"{', '.join(map(str, LEVELS))} |", md)
        # The lecture's orders; the pass's rows are bit-identical on every machine. Measured at
        # 8, 16, 32 segments, 400x250: pass_flat 0.94, filter_flat 0.93, pass_phong 2.00 (Gouraud
        # 1.11: its highlight is still lost at these levels). A Phong that lost its per-pixel
        # normals would fit ~1.1, a flat shaded per vertex ~2.
        for m in ("pass_flat", "filter_flat"):
            self.assertTrue(0.75 <= float(orders[m]["order"]) <= 1.25, (m, orders[m]["order"]))
        self.assertTrue(1.75 <= float(orders["pass_phong"]["order"]) <= 2.35, orders["pass_phong"]["order"])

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


class AreaScene(unittest.TestCase):
    """--scene area: one rectangle light, every method with the rectangle and as NAME_point with
    its point approximation, against a truth that integrates the rectangle in long double."""
    LEVELS = [8, 32]

    @classmethod
    def setUpClass(cls):
        cls.out = os.path.join(TMP, "area")
        shutil.rmtree(cls.out, ignore_errors=True)
        cls.proc = run("--scene", "area", "--segments", ",".join(map(str, cls.LEVELS)), "--size", "200x125",
                       "--repetitions", "1", "-o", cls.out)
        print(cls.proc.stdout[-3000:], cls.proc.stderr[-3000:])

    def setUp(self):
        self.assertEqual(self.proc.returncode, 0, self.proc.stderr)
        self.header, self.rows = rows_of(self.out)

    def value(self, method, level, column):
        return float(self.rows[(method, level)][column])

    def test_every_row_exact_and_point(self):
        self.assertEqual(self.header, HEADER)  # the same columns
        methods = [n for m in METHODS for n in (m, m + "_point")]
        self.assertEqual(set(self.rows), {(m, s) for m in methods for s in self.LEVELS})
        self.assertEqual(list(orders_of(self.out)), methods)
        for name in ("report.md", "error_vs_time.png", "comparison.png", "comparison_zoom.png"):
            self.assertGreater(os.path.getsize(os.path.join(self.out, name)), 1000, name)
        md = read(os.path.join(self.out, "report.md"))
        self.assertIn("| pass_phong_point | 32 |", md)
        self.assertIn("rectangle light", md)
        self.assertIn("VTK sees point lights only", md)  # VTK's rows ignore the shape: said so
        self.assertIn("shapePointFactors", md)           # which point approximation

    def test_the_shape_matters_where_the_mesh_does_not(self):
        # At the finest level per-pixel Phong with the rectangle is far closer to the truth than
        # with its point approximation, whose error is the shape's and does not fall with h.
        fine = self.LEVELS[-1]
        exact, point = self.value("pass_phong", fine, "rmse"), self.value("pass_phong_point", fine, "rmse")
        self.assertLess(exact, 0.5 * point)
        self.assertLess(self.value("pass_phong", fine, "interior_rmse"),
                        self.value("pass_phong_point", fine, "interior_rmse"))
        self.assertLess(self.value("pass_phong", fine, "rmse"), self.value("pass_phong", self.LEVELS[0], "rmse"))

    def test_truth_states_a_small_error(self):
        md = read(os.path.join(self.out, "report.md"))
        m = re.search(r"\*\*Its error\*\*, measured on (\d+) covered pixels.*?at most (\S+) \(display units", md)
        self.assertIsNotNone(m, md[:3000])
        self.assertGreater(int(m.group(1)), 8)
        self.assertLess(float(m.group(2)), 1e-9)
        self.assertIn("adaptive quadrature in long double", md)
        line = re.search(r"truth: [\d.]+ s .*?: (\S+) from ref::rectangle, (\S+) from", self.proc.stdout)
        self.assertIsNotNone(line, self.proc.stdout[:2000])
        self.assertLess(float(line.group(1)), 1e-9)
        self.assertLess(float(line.group(2)), 1e-9)


class Options(unittest.TestCase):
    def test_textbook_leaves_out_vtk(self):
        out = os.path.join(TMP, "textbook")
        p = run("--textbook", "--segments", "8", "--size", "200x125", "--repetitions", "1", "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        _, rows = rows_of(out)
        self.assertEqual({m for m, _ in rows}, {m for m in METHODS if not m.startswith("vtk_")})
        md = read(os.path.join(out, "report.md"))
        self.assertIn("left out", md)
        for m in TOLERANCES:  # one level: one sentence each, not the coarsest and finest twice
            self.assertEqual(md.count(f"`{m}` (Gouraud where"), 1, m)
        self.assertEqual(orders_of(out)["pass_phong"]["order"], "nan")  # one level: nothing to fit
        self.assertIn("fewer than two levels to fit", md)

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
        p = run(mesh, "--segments", "10,50,100", "--methods", "pass_gouraud,pass_phong", "--size", "200x125",
                "--repetitions", "1", "-o", out)
        self.assertEqual(p.returncode, 0, p.stderr)
        _, rows = rows_of(out)
        self.assertEqual(set(rows), {(m, s) for m in ("pass_gouraud", "pass_phong") for s in (10, 50, 100)})
        self.assertLess(int(rows[("pass_phong", 10)]["triangles"]), int(rows[("pass_phong", 100)]["triangles"]))
        self.assertEqual(float(rows[("pass_phong", 100)]["rmse"]), 0.0)  # the reference itself
        self.assertGreater(float(rows[("pass_phong", 10)]["rmse"]), 0.0)
        md = read(os.path.join(out, "report.md"))
        self.assertIn("no analytic surface", md)
        # levels named as what they are: decimations, not segments (the CSV column keeps its name)
        self.assertIn("10% of triangles", md)
        self.assertIn("| method | % of triangles |", md)
        self.assertIsNone(re.search(r"\b[Aa]t \d+ segments", md))
        self.assertIn("10% of triangles", p.stdout)
        # h from the triangle count; the 100% level (the reference mesh itself) is not fitted
        orders = orders_of(out)
        for m in ("pass_gouraud", "pass_phong"):
            self.assertEqual((orders[m]["levels"], orders[m]["h"]), ("10 50", "sqrt(1/triangles)"), m)
            h = [math.sqrt(1 / int(rows[(m, s)]["triangles"])) for s in (10, 50)]
            e = [float(rows[(m, s)]["interior_rmse"]) for s in (10, 50)]
            self.assertAlmostEqual(float(orders[m]["order"]), slope([math.log(x) for x in h],
                                                                    [math.log(x) for x in e]), delta=1e-4)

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
            (["--scene", "sideways"], "--scene"),
            (["--methods", "pass_phong_point"], "--scene area"),
            (["--scene", "area", os.path.join(TMP, "sphere.vtp")], "--scene area"),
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
        for word in ("--segments", "--methods", "--size", "--textbook", "--scene", "area", "-o", "mesh", *METHODS):
            self.assertIn(word, p.stdout)


if __name__ == "__main__":
    unittest.main(verbosity=2)
