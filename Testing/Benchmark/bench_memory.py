# SPDX-License-Identifier: BSD-3-Clause
"""Peak memory per triangle of the filters and the software pass, beside vtkPolyDataNormals'.

Every (stage, size) runs in its own child process, so one stage's allocations cannot inflate
another's peak. A child builds a closed torus of the requested triangle count (numpy, float32
points, VTK's default 64-bit cell arrays), resets the kernel's peak-RSS mark (writing 5 to
/proc/self/clear_refs, so the mesh build's temporaries do not count), records VmRSS as the
baseline, runs the stage and reads VmHWM: peak − baseline is what the stage needed on top of
its input. The pass renders 1920x1080 offscreen (needs X: run under xvfb-run).

Run (docs/memory.md):
  PYTHONPATH=build/lib/python3.11/site-packages xvfb-run -a -s "-screen 0 1920x1080x24" \\
    nice -n 10 /usr/bin/python3 Testing/Benchmark/bench_memory.py --markdown /tmp/memory.md
Options: --sizes 1e6,2.5e6 (triangle counts), --stages (names, comma-separated), --build (the
build tree), --free-per-triangle (a child waits for 1 GiB + this many bytes per triangle free).
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
SIZES = (1_000_000, 2_500_000, 5_000_000, 10_000_000)
WARM_UP = 2_000  # triangles of the warm-up run before the baseline
REFERENCE = "vtkPolyDataNormals"
PASS_STAGES = ("pass frame 1", "pass frame 2")  # one child renders both
STAGES = (REFERENCE, "vtkPolyDataNormals SplittingOff", "vtkOpenMeshNormals area",
          "vtkOpenMeshNormals area+split", "vtkPhongIntensityFilter flat",
          "vtkPhongIntensityFilter gouraud") + PASS_STAGES


# ---------------------------------------------------------------- memory (child side)
def proc_status():
    """VmRSS and VmHWM in bytes."""
    out = {}
    with open("/proc/self/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                out[key] = int(value.split()[0]) * 1024
    return out


def reset_peak():
    """Sets VmHWM back to VmRSS (Linux >= 4.0); False where the kernel refuses."""
    try:
        with open("/proc/self/clear_refs", "w") as f:
            f.write("5")
    except OSError:
        return False
    s = proc_status()
    return s["VmHWM"] - s["VmRSS"] < (1 << 20)


# ---------------------------------------------------------------- the mesh
def torus(triangles, normals=False):
    """A closed, outward torus of ~`triangles` triangles (nu x nu/2 quads, 2 triangles each)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    from vtkmodules.vtkCommonCore import vtkPoints

    nu = max(8, int(round(math.sqrt(triangles))))
    nv = max(4, nu // 2)
    u = np.linspace(0, 2 * np.pi, nu, endpoint=False, dtype=np.float32)[:, None]
    v = np.linspace(0, 2 * np.pi, nv, endpoint=False, dtype=np.float32)[None, :]
    ring = 1.0 + 0.4 * np.cos(v)
    xyz = np.stack(np.broadcast_arrays(ring * np.cos(u), ring * np.sin(u), 0.4 * np.sin(v)), -1)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(xyz.reshape(-1, 3), deep=True))
    i = np.arange(nu, dtype=np.int64)[:, None]
    j = np.arange(nv, dtype=np.int64)[None, :]
    a, b = i * nv + j, (i + 1) % nu * nv + j  # (u, v) and (u+1, v)
    c, d = (i + 1) % nu * nv + (j + 1) % nv, i * nv + (j + 1) % nv
    quads = np.stack(np.broadcast_arrays(a, b, c, a, c, d), -1).reshape(-1)  # CCW seen from outside
    del a, b, c, d
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, quads.size + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(quads, deep=True))
    mesh = vtkPolyData()
    mesh.SetPoints(points)
    mesh.SetPolys(cells)
    if normals:  # the pass's smooth Phong path reads point normals (analytic: exact, no filter)
        n = np.stack(np.broadcast_arrays(np.cos(v) * np.cos(u), np.cos(v) * np.sin(u), np.sin(v)), -1)
        array = numpy_to_vtk(n.reshape(-1, 3).astype(np.float32), deep=True)
        array.SetName("Normals")
        mesh.GetPointData().SetNormals(array)
    return mesh


# ---------------------------------------------------------------- the stages (child side)
def run_filter(stage, mesh):
    """Runs one filter on `mesh`; returns it (alive: its output is part of the peak)."""
    from vtkmodules.vtkFiltersCore import vtkPolyDataNormals
    from vtkmodules.vtkRenderingCore import vtkLight
    from phongshading import vtkOpenMeshNormals, vtkPhongIntensityFilter

    if stage.startswith("vtkPolyDataNormals"):
        f = vtkPolyDataNormals()  # defaults: splitting, consistency on
        if stage.endswith("SplittingOff"):
            f.SplittingOff()
    elif stage.startswith("vtkOpenMeshNormals"):
        f = vtkOpenMeshNormals()
        f.SetVertexNormalWeightingToArea()
        f.ComputeCellNormalsOff()  # point normals only, as vtkPolyDataNormals' defaults
        f.SetSplitting(stage.endswith("+split"))
    else:
        f = vtkPhongIntensityFilter()
        f.SetShadingMode(f.FLAT if stage.endswith("flat") else f.GOURAUD)
        light = vtkLight()
        light.SetPosition(3, 2, 5)
        f.AddLight(light)
    f.SetInputData(mesh)
    f.Update()
    if f.GetOutput().GetNumberOfCells() != mesh.GetNumberOfCells():
        raise RuntimeError(f"{stage}: {f.GetOutput().GetNumberOfCells()} cells out")
    return f


def measure(action, base):
    """Runs action() after resetting the peak; returns (result, record relative to `base`)."""
    if not reset_peak():
        raise RuntimeError("cannot reset VmHWM (/proc/self/clear_refs)")
    t0 = time.perf_counter()
    result = action()
    seconds = time.perf_counter() - t0
    s = proc_status()
    return result, {"peak": s["VmHWM"] - base, "retained": s["VmRSS"] - base, "seconds": seconds}


def actor_of(mesh):
    """A Phong-interpolated actor (the pass's per-pixel path, smooth with point normals)."""
    from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper

    mapper = vtkPolyDataMapper()
    mapper.SetInputData(mesh)
    actor = vtkActor()
    actor.SetMapper(mapper)
    actor.GetProperty().SetInterpolationToPhong()
    actor.GetProperty().SetSpecular(0.4)
    actor.GetProperty().SetSpecularPower(30)
    return actor


def pass_scene():
    """A 1920x1080 offscreen window with vtkSoftwarePhongPass, warmed up on a small torus."""
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401  (object factories)
    from vtkmodules.vtkRenderingCore import vtkRenderWindow, vtkRenderer
    from phongshading import vtkPhongOffscreenWindows, vtkSoftwarePhongPass

    renderer = vtkRenderer()
    software = vtkSoftwarePhongPass()
    renderer.SetPass(software)
    window = vtkRenderWindow()
    if not vtkPhongOffscreenWindows.UseSharedDisplay(window):
        raise RuntimeError("no X display (run under xvfb-run -a)")
    window.SetMultiSamples(0)
    window.SetSize(1920, 1080)
    window.AddRenderer(renderer)
    small = actor_of(torus(WARM_UP, normals=True))
    renderer.AddActor(small)  # context, framebuffers, textures: a fixed cost, reported apart
    renderer.ResetCamera()
    window.Render()
    window.WaitForCompletion()
    renderer.RemoveActor(small)
    return window, renderer, software


def run_pass(mesh, base):
    """Frames 1 and 2 of the mesh, each with its own peak; returns their records."""
    window, renderer, software = pass_scene()
    fixed = proc_status()["VmRSS"] - base
    base = proc_status()["VmRSS"]
    renderer.AddActor(actor_of(mesh))
    renderer.ResetCamera()

    def frame():
        window.Render()
        window.WaitForCompletion()  # llvmpipe draws asynchronously: time the finished frame
        return software.GetLastNumberOfTriangles()

    drawn1, first = measure(frame, base)
    drawn2, second = measure(frame, base)
    if not drawn1 or not drawn2:
        raise RuntimeError("the pass drew no triangles")
    first["window"] = second["window"] = fixed
    return [first, second]


def child(stage, size):
    """One measurement; prints its records as JSON on the last line."""
    import gc

    if stage not in PASS_STAGES:  # libraries, lazy code pages, TBB's threads: not per triangle
        run_filter(stage, torus(WARM_UP))
    mesh = torus(size, normals=stage in PASS_STAGES)
    gc.collect()
    triangles = mesh.GetNumberOfCells()
    base = proc_status()["VmRSS"]
    if stage in PASS_STAGES:
        records = run_pass(mesh, base)
    else:
        records = [measure(lambda: run_filter(stage, mesh), base)[1]]
    for r in records:
        r.update(triangles=triangles, baseline=base)
    print(json.dumps(records))


# ---------------------------------------------------------------- the parent
def mem_available():
    with open("/proc/meminfo") as f:
        for line in f:
            if line.startswith("MemAvailable:"):
                return int(line.split()[1]) * 1024
    return 0


def wait_for_memory(need, patience=600):
    """Waits (builds share the machine) until `need` bytes are available; False on timeout."""
    deadline = time.time() + patience
    while mem_available() < need:
        if time.time() > deadline:
            return False
        time.sleep(15)
    return True


def spawn(stage, size, env, free_per_triangle):
    """Runs one child; returns its records, or None (with the reason on stderr)."""
    need = 2**30 + free_per_triangle * size  # the mesh, the stage and a margin
    if not wait_for_memory(need):
        print(f"  skipped {stage} @ {size}: less than {need / 2**30:.1f} GiB available", file=sys.stderr)
        return None
    cmd = [sys.executable, os.path.abspath(__file__), "--child", stage, str(size)]
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    if p.returncode != 0:
        print(f"  {stage} @ {size} failed (exit {p.returncode}):\n{p.stderr[-2000:]}", file=sys.stderr)
        return None
    return json.loads(p.stdout.strip().splitlines()[-1])


def python_env(build):
    """The environment for children: the build tree's phongshading package on PYTHONPATH."""
    env = dict(os.environ)
    paths = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    if not any(os.path.isdir(os.path.join(p, "phongshading")) for p in paths):
        paths += glob.glob(os.path.join(build, "lib", "python3*", "site-packages"))
    env["PYTHONPATH"] = os.pathsep.join(paths)
    return env


def collect(stages, sizes, env, free_per_triangle):
    """rows[(stage, size)] = record, every child run in turn (never two at once)."""
    rows = {}
    for size in sizes:
        for stage in stages:
            if stage == PASS_STAGES[1]:
                continue  # measured by frame 1's child
            print(f"{stage} @ {size:,} ...", file=sys.stderr, flush=True)
            records = spawn(stage, size, env, free_per_triangle)
            for name, r in zip(PASS_STAGES if stage in PASS_STAGES else (stage,), records or []):
                rows[(name, size)] = r
    return rows


def table(rows, stages, sizes):
    """Markdown lines: one row per (stage, size), the ratio to vtkPolyDataNormals' bytes/triangle."""
    lines = ["| stage | triangles | peak − baseline (bytes) | B/triangle | retained B/tri "
             "| × vtkPolyDataNormals | seconds |", "|---|--:|--:|--:|--:|--:|--:|"]
    for stage in stages:
        for size in sizes:
            r = rows.get((stage, size))
            if r is None:
                lines.append(f"| {stage} | ~{size:,} | failed or skipped | | | | |")
                continue
            ref = rows.get((REFERENCE, size))
            per = r["peak"] / r["triangles"]
            ratio = f"{per / (ref['peak'] / ref['triangles']):.2f}" if ref else "–"
            lines.append(f"| {stage} | {r['triangles']:,} | {r['peak']:,} | {per:.1f} "
                         f"| {r['retained'] / r['triangles']:.1f} | {ratio} | {r['seconds']:.2f} |")
    return lines


def linearity(rows, stages, sizes, tolerance):
    """Per stage: bytes/triangle at the largest size against the second (2.5M); two-point slope."""
    lines = []
    lo, hi = sizes[1 if len(sizes) > 2 else 0], sizes[-1]  # 1M left out: allocator noise
    for stage in stages if lo != hi else ():
        a, b = rows.get((stage, lo)), rows.get((stage, hi))
        if not a or not b:
            continue
        pa, pb = a["peak"] / a["triangles"], b["peak"] / b["triangles"]
        change = pb / pa - 1
        slope = (b["peak"] - a["peak"]) / max(1, b["triangles"] - a["triangles"])
        verdict = "linear" if abs(change) <= tolerance else "NOT linear"
        lines.append(f"- {stage}: {pa:.1f} → {pb:.1f} B/triangle ({lo:,} → {hi:,}, {change:+.1%}): "
                     f"{verdict} (within {tolerance:.0%}); marginal {slope:.1f} B/triangle, "
                     f"fixed {(a['peak'] - slope * a['triangles']) / 2**20:.1f} MiB")
    window = [r["window"] for (s, _), r in sorted(rows.items()) if s == PASS_STAGES[0]]
    if window:
        lines.append(f"- the pass's window, GL context and a warm-up frame (not in the table): "
                     f"{min(window) / 2**20:.0f}–{max(window) / 2**20:.0f} MiB")
    return lines


def parse():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--markdown", help="also write the table as markdown to this path")
    p.add_argument("--sizes", default=",".join(map(str, SIZES)), help="triangle counts")
    p.add_argument("--stages", default=",".join(STAGES), help="comma-separated stage names")
    p.add_argument("--build", default=os.path.join(SOURCE, "build"))
    p.add_argument("--free-per-triangle", type=float, default=500.0,
                   help="wait for 1 GiB + this many bytes per triangle of MemAvailable")
    p.add_argument("--tolerance", type=float, default=0.15, help="linearity: B/tri change allowed")
    p.add_argument("--child", nargs=2, metavar=("STAGE", "SIZE"), help=argparse.SUPPRESS)
    return p.parse_args()


def main():
    args = parse()
    if args.child:
        return child(args.child[0], int(args.child[1]))
    sizes = [int(float(s)) for s in args.sizes.split(",")]
    stages = [s.strip() for s in args.stages.split(",")]
    unknown = set(stages) - set(STAGES)
    if unknown:
        sys.exit(f"unknown stages {sorted(unknown)}; known: {', '.join(STAGES)}")
    if PASS_STAGES[1] in stages and PASS_STAGES[0] not in stages:
        stages.insert(stages.index(PASS_STAGES[1]), PASS_STAGES[0])
    if not os.environ.get("DISPLAY") and any(s in PASS_STAGES for s in stages):
        print("no DISPLAY: the pass stages are skipped (run under xvfb-run -a)", file=sys.stderr)
        stages = [s for s in stages if s not in PASS_STAGES]
    t0 = time.time()
    rows = collect(stages, sizes, python_env(args.build), args.free_per_triangle)
    lines = table(rows, stages, sizes) + [""] + linearity(rows, stages, sizes, args.tolerance)
    print("\n".join(lines))
    print(f"({time.time() - t0:.0f} s in all)")
    if args.markdown:
        with open(args.markdown, "w", encoding="utf-8") as f:
            f.write("\n".join(lines) + "\n")
    return 0 if all((s, n) in rows for s in stages for n in sizes) else 1


if __name__ == "__main__":
    sys.exit(main())
