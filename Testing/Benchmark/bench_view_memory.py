# SPDX-License-Identifier: BSD-3-Clause
"""Rank 0's peak memory with a ~6M-triangle sphere drawn by the Software Phong view and by
Phong Software Image, serial against split over ranks: nothing is gathered, so rank 0 holds only
its piece. Each case runs in a process of its own (peak resident memory, VmHWM, is a process's
lifetime figure); the data-dependent part is the peak minus the same process's resident memory
once ParaView, the plugin and an empty view are loaded, before the data exists.

Run: bench_view_memory.py <pvbatch> <mpirun> <PhongShading.so> [--triangles N] [--ranks N]
(under X: run.sh bench runs it with xvfb-run). Prints a Markdown table.
Inside each child: pvbatch [--mpi] bench_view_memory.py --child view|filter <plugin> N
"""
import argparse
import os
import subprocess
import sys


def vm(field):
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith(field + ":"):
                return int(line.split()[1]) / 1024.0  # MiB
    return 0.0


def child(kind, plugin, triangles):
    from paraview import simple
    from paraview.simple import CreateView, Render, Show, Sphere
    from paraview import servermanager as sm
    import phongshading  # noqa: F401 (the view's class: GetSoftwarePass())
    simple.LoadPlugin(plugin)  # its filters join paraview.simple
    view = CreateView("SoftwarePhongView") if kind == "view" else None
    if view:
        view.ViewSize = [1920, 1080]
        Render(view)
    base = vm("VmRSS")
    theta = int(round((triangles) ** 0.5))
    sphere = Sphere(ThetaResolution=theta, PhiResolution=max(theta // 2, 3))
    if view:
        Show(sphere, view)
        Render(view)
        view.ResetCamera()
        Render(view)
        drawn = view.GetClientSideObject().GetSoftwarePass().GetLastNumberOfTriangles()
    else:
        image = simple.PhongSoftwareImage(Input=sphere, Width=1920, Height=1080,
                                   CameraPosition=[0, 0, 4])
        image.UpdatePipeline()
        drawn = image.GetClientSideObject().GetLastNumberOfTriangles()
    cells = sphere.GetDataInformation().GetNumberOfCells()
    ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
    print("RESULT %s %d %d %d %.1f %.1f" % (kind, ranks, cells, drawn, base, vm("VmHWM")))
    sys.stdout.flush()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("pvbatch")
    parser.add_argument("mpirun")
    parser.add_argument("plugin")
    parser.add_argument("--triangles", type=int, default=6000000)
    parser.add_argument("--ranks", type=int, default=3)
    args = parser.parse_args()
    me = os.path.abspath(__file__)
    results = {}
    for kind in ("view", "filter"):
        for ranks in (1, args.ranks):
            command = [args.pvbatch] + (["--mpi"] if ranks > 1 else []) + \
                [me, "--child", kind, args.plugin, str(args.triangles)]
            if ranks > 1:
                command = [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np",
                           str(ranks), "-x", "PYTHONPATH"] + command
            out = subprocess.run(command, capture_output=True, text=True).stdout
            line = [l for l in out.splitlines() if l.startswith("RESULT ")]
            if not line:
                print("no result from: %s\n%s" % (" ".join(command), out[-2000:]))
                sys.exit(1)
            f = line[-1].split()
            results[(kind, ranks)] = (int(f[3]), int(f[4]), float(f[5]), float(f[6]))
    print("\n## Rank 0's peak memory, %d triangles, serial vs %d ranks (MiB)\n"
          % (results[("view", 1)][1], args.ranks))
    print("| | ranks | triangles drawn by rank 0 | resident before the data | peak | "
          "data-dependent | vs serial |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for kind, label in (("view", "Software Phong view"), ("filter", "Phong Software Image")):
        serial = results[(kind, 1)][3] - results[(kind, 1)][2]
        for ranks in (1, args.ranks):
            _, drawn, base, peak = results[(kind, ranks)]
            part = peak - base
            print("| %s | %d | %d | %.0f | %.0f | %.0f | %.2fx |"
                  % (label, ranks, drawn, base, peak, part, part / serial))


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--child":
        child(sys.argv[2], sys.argv[3], int(sys.argv[4]))
    else:
        main()
