# SPDX-License-Identifier: BSD-3-Clause
"""pvpython client of `mpirun -np N pvserver` (run_client_server.sh): the Software Phong view
renders on the server's ranks, each drawing its own piece (the first rank's triangle count,
read through the view's information property, is below the total), ParaView composites and
delivers the image; it equals the serial view's image (paraview.view.serial's, argv[3]) and
Render View's in the same session.

Run: run_client_server.sh mpirun N pvserver pvpython view_client_server.py <PhongShading.so> <serial images>
"""
import os
import subprocess
import sys
import time

from paraview.simple import *  # noqa: F403

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import view_scenes as vs  # noqa: E402

host, port = sys.argv[1].split(":")
plugin, serial_folder = sys.argv[2], sys.argv[3]
Connect(host, int(port))
LoadPlugin(plugin, remote=True, ns=globals())
LoadPlugin(plugin, remote=False, ns=globals())
ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)


show = vs.surfaces_scene()
images = {}
for kind in ("RenderView", "SoftwarePhongView"):
    view = CreateView(kind)
    vs.configure(view)
    view.RemoteRenderThreshold = 0  # render on the server (by default small data is sent here)
    sources = show(view)
    Render(view)
    vs.set_camera(view, [7, 4, 60], [7, 0, 0])
    Render(view)
    images[kind] = vs.screenshot(view, vs.temporary("surfaces-%s-cs-np%d.png" % (kind, ranks)))
    if kind == "SoftwarePhongView":
        total = sum(s.GetDataInformation().GetNumberOfCells() for s in sources)


def logged_renders():
    """Each server rank's last still render, from its ParaView log (pvserver --log: a file a
    rank, with the pass's line at ParaView's rendering verbosity)."""
    last = {}
    for rank in range(ranks):
        try:
            with open("%s.%d" % (os.environ["PHONGSHADING_SERVER_LOG"], rank)) as f:
                logged = [line for line in f if "Software Phong still render" in line]
        except OSError:
            continue
        if logged:
            last[rank] = int(logged[-1].split("render: ")[1].split(" triangles")[0])
    return last


n, within, far = vs.compare(images["SoftwarePhongView"], images["RenderView"])
check(within >= 0.99, "client-server (%d ranks): the view matches Render View (%.4f%% of %d)"
      % (ranks, 100 * within, n))
serial = vs.screenshot_file(os.path.join(serial_folder, "surfaces-SoftwarePhongView-np1.png"))
n, within, far = vs.compare(images["SoftwarePhongView"], serial)
check(within >= 0.999, "client-server (%d ranks): composited = serial (%.4f%% of %d, %d beyond)"
      % (ranks, 100 * within, n, far))
Disconnect()

# The ranks' log files are complete once the server has ended (it does when its client
# disconnects); until then a rank's line may still be unwritten.
for _ in range(300):
    last = logged_renders()
    if len(last) == ranks or subprocess.run(
            ["pgrep", "-f", "pvserver.*--server-port=%s" % port], capture_output=True).returncode:
        break
    time.sleep(0.1)
last = logged_renders()
print("server ranks' passes, last still render:", last)
if len(last) != ranks:  # what the ranks left, to tell a missing line from a missing log
    alive = subprocess.run(["pgrep", "-af", "pvserver.*--server-port=%s" % port],
                           capture_output=True, text=True).stdout.strip()
    print("server processes still running:", alive or "none")
    for rank in range(ranks):
        name = "%s.%d" % (os.environ["PHONGSHADING_SERVER_LOG"], rank)
        if not os.path.exists(name):
            print("rank %d: no log %s" % (rank, name))
            continue
        with open(name, errors="replace") as f:
            lines = f.readlines()
        print("rank %d: %d log lines, the last ones:" % (rank, len(lines)))
        print("".join(lines[-8:]))
check(len(last) == ranks and all(0 < n < total for n in last.values()),
      "each of the %d server ranks drew only its piece (%s of %d triangles)" % (ranks, last, total))
if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all client-server checks passed (%d server ranks)" % ranks)
