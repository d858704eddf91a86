# SPDX-License-Identifier: BSD-3-Clause
"""pvbatch (serial or --mpi): the plugin's "Render View (Software Phong)" against ParaView's own
Render View on the same scenes, and what the view's pass drew.

- surfaces: a scalar-coloured contour with its scalar bar, a Gouraud sphere with specular as
  Surface With Edges, a text source, the orientation axes;
- volume: a volume and an image slice (ParaView's Slice representation) beside and through
  surfaces, which VTK draws into the pass's frame.
Each: >= 99% of covered pixels within 2/255; the scalar bar, the text and the axes present in
the view's image. Then the view's properties (Shading, VTK Compatible, Adaptive Tolerance, Cull
Lights) reach the pass, and the pass's statistics are read through GetSoftwarePass().
Under MPI (pvbatch --mpi, N ranks): the images are ParaView's composited ones, rank 0's pass drew
only its piece (fewer triangles than the whole), and, given a folder of the serial run's images
(argv[2]), the composited view equals the serial view (>= 99.9% of covered pixels).

Run: pvbatch [--mpi] view_vs_renderview.py <PhongShading.so> [serial images folder]  (needs X)
"""
import os
import sys

from paraview.simple import *  # noqa: F403
from paraview import servermanager as sm
import phongshading  # noqa: F401 (the view's class, for GetClientSideObject().GetSoftwarePass())

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import view_scenes as vs  # noqa: E402

plugin = sys.argv[1]
serial_folder = sys.argv[2] if len(sys.argv) > 2 else None
LoadPlugin(plugin, ns=globals())
ranks = sm.vtkProcessModule.GetProcessModule().GetNumberOfLocalPartitions()
tag = "np%d" % ranks
failures = []


def check(condition, message):
    print(("ok: " if condition else "FAILED: ") + message)
    if not condition:
        failures.append(message)


def pass_of(view):
    return view.GetClientSideObject().GetSoftwarePass()


def render_pair(name, scene, camera):
    """The scene in a Render View and in the Software Phong view; their images."""
    images = {}
    for kind in ("RenderView", "SoftwarePhongView"):
        view = CreateView(kind)
        vs.configure(view)
        sources = scene(view)
        Render(view)  # paraview.simple resets some views' cameras on their first render
        vs.set_camera(view, *camera)
        Render(view)
        images[kind] = vs.screenshot(view, vs.temporary("%s-%s-%s.png" % (name, kind, tag)))
        images[kind + "Proxy"] = view
        if kind == "SoftwarePhongView":
            software = pass_of(view)
            total = sum(s.GetDataInformation().GetNumberOfCells() for s in sources)
            print("%s: %s" % (name, software.GetLastStatistics()))
            print("%s: pass CPU %.1f ms, upload %.1f ms, VTK's props %.1f ms; %d of %d cells"
                  % (name, software.GetLastCPUTime(), software.GetLastUploadTime(),
                     software.GetLastVTKDrawTime(), software.GetLastNumberOfTriangles(), total))
            if ranks > 1:
                check(0 < software.GetLastNumberOfTriangles() < total,
                      "%s: rank 0's pass drew only its piece (%d of %d triangles)"
                      % (name, software.GetLastNumberOfTriangles(), total))
            images["view"] = view
            images["sources"] = sources
    return images


surfaces = render_pair("surfaces", vs.surfaces_scene(), ([7, 4, 60], [7, 0, 0]))
n, within, far = vs.compare(surfaces["SoftwarePhongView"], surfaces["RenderView"])
print("surfaces: %d covered pixels, %.3f%% within 2/255, %d beyond" % (n, 100 * within, far))
check(n > 0.2 * vs.SIZE[0] * vs.SIZE[1] and within >= 0.99,
      "surfaces: the view matches Render View (%.3f%% of %d covered pixels)" % (100 * within, n))
view_image = surfaces["SoftwarePhongView"]
# Overlays (VTK draws them over the pass's image): the text (top left), the scalar bar (right)
# and the orientation axes (bottom left) each leave pixels that are not the background.
for what, region in (("text", (0, 0, 250, 45)), ("scalar bar", (540, 100, 640, 420)),
                     ("orientation axes", (0, 380, 100, 480))):
    k = vs.count_differing(view_image, region)
    check(k > 50, "surfaces: the %s is drawn in the view (%d pixels)" % (what, k))



def selected_cells(view, source, rectangle, points=False):
    """The ids of `source`'s cells (or points) a rubber band selects on the surface in `view`."""
    ClearSelection(source)
    (SelectSurfacePoints if points else SelectSurfaceCells)(Rectangle=rectangle, View=view)
    extract = ExtractSelection(Input=source)
    data = sm.Fetch(extract)
    if points:
        ids = data.GetPointData().GetArray("vtkOriginalPointIds") if data else None
    else:
        ids = data.GetCellData().GetArray("vtkOriginalCellIds") if data else None
    cells = sorted(int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())) if ids else []
    Delete(extract)
    ClearSelection(source)
    return cells


# Selection: ParaView's hardware selector renders cell ids through the view's pass (which
# hands it to VTK's own geometry render): the same rubber band selects the same cells.
contour_source = surfaces["sources"][0]
band = [200, 150, 420, 330]
in_render_view = selected_cells(surfaces["RenderViewProxy"], contour_source, band)
in_view = selected_cells(surfaces["view"], contour_source, band)
check(len(in_view) > 20 and in_view == in_render_view,
      "selection: the rubber band selects the same %d cells as in Render View (%d there)"
      % (len(in_view), len(in_render_view)))
points_rv = selected_cells(surfaces["RenderViewProxy"], contour_source, band, points=True)
points_view = selected_cells(surfaces["view"], contour_source, band, points=True)
# (Under MPI ParaView's own Render View returns no points for this band, nor does the view.)
check((len(points_view) > 20 or ranks > 1) and points_view == points_rv,
      "selection: the rubber band selects the same %d points as in Render View (%d there)"
      % (len(points_view), len(points_rv)))

representations = render_pair("representations", vs.representations_scene(), ([0, 3, 70], [0, 0, 0]))
n, within, far = vs.compare(representations["SoftwarePhongView"], representations["RenderView"])
print("representations: %d covered pixels, %.3f%% within 2/255, %d beyond" % (n, 100 * within, far))
check(n > 0.05 * vs.SIZE[0] * vs.SIZE[1] and within >= 0.99,
      "representations (wireframe, points, colour-map opacity, an added light): the view matches "
      "Render View (%.3f%% of %d covered pixels)" % (100 * within, n))

# LOD: while interacting ParaView swaps in decimated geometry (vtkPVLODActor), and the pass
# draws what the actor would.
view = representations["view"]
software = pass_of(view)
full = software.GetLastNumberOfTriangles()
view.LODThreshold = 0.0  # every interactive render uses the LOD geometry
view.GetRenderWindow().GetInteractor()  # (pvbatch: no interactor; the view renders in place)
view.InteractiveRender()
lod = software.GetLastNumberOfTriangles()
check(0 < lod < full, "LOD: an interactive render draws the decimated geometry (%d of %d "
      "triangles)" % (lod, full))
view.StillRender()
check(software.GetLastNumberOfTriangles() == full, "LOD: a still render draws all of it again")

# SaveAnimation through the view: every frame drawn by the pass, the frames differ.
scene = GetAnimationScene()
scene.NumberOfFrames = 3
camera_cue = GetCameraTrack(view=view)
keys = []
for t, position in ((0.0, [0, 3, 70]), (1.0, [40, 3, 50])):
    key = CameraKeyFrame()
    key.KeyTime = t
    key.Position = position
    key.FocalPoint = [0, 0, 0]
    key.ViewUp = [0, 1, 0]
    keys.append(key)
camera_cue.KeyFrames = keys
pattern = vs.temporary("animation-%s.png" % tag)
SaveAnimation(pattern, view, ImageResolution=vs.SIZE, FrameWindow=[0, 2])
frames = [vs.screenshot_file(pattern.replace(".png", ".%04d.png" % k)) for k in range(3)]
check(vs.compare(frames[0], frames[2])[2] > 1000,
      "SaveAnimation: 3 frames written by the view, the camera moved between them")

volume = render_pair("volume", vs.volume_scene(), ([11, 6, 75], [11, 0, 0]))
n, within, far = vs.compare(volume["SoftwarePhongView"], volume["RenderView"])
print("volume: %d covered pixels, %.3f%% within 2/255, %d beyond" % (n, 100 * within, far))
check(n > 0.2 * vs.SIZE[0] * vs.SIZE[1] and within >= 0.99,
      "volume: the view matches Render View (%.3f%% of %d covered pixels)" % (100 * within, n))
software = pass_of(volume["view"])
check(software.GetLastNumberOfPropsDrawnByVTK() == 2,
      "volume: VTK drew the volume and the slice for the pass (%d props)"
      % software.GetLastNumberOfPropsDrawnByVTK())

if serial_folder:
    # Surfaces: the composited image is the serial one but for depth ties where pieces meet.
    # The volume: ParaView's own parallel volume rendering (each rank ray casts its piece,
    # composited in order) differs from its serial one; the view must differ no more than
    # Render View does.
    for name, images in (("surfaces", surfaces), ("volume", volume)):
        serial = {k: vs.screenshot_file(os.path.join(serial_folder, "%s-%s-np1.png" % (name, k)))
                  for k in ("SoftwarePhongView", "RenderView")}
        n, within, far = vs.compare(images["SoftwarePhongView"], serial["SoftwarePhongView"])
        n2, within2, far2 = vs.compare(images["RenderView"], serial["RenderView"])
        print("%s: composited over %d ranks vs serial: the view %.4f%% of %d covered pixels "
              "(%d beyond 2/255), Render View %.4f%% (%d beyond)"
              % (name, ranks, 100 * within, n, far, 100 * within2, far2))
        floor = 0.999 if name == "surfaces" else within2 - 0.001
        check(within >= floor, "%s: composited (%d ranks) = serial (%.4f%%, at least %.4f%%)"
              % (name, ranks, 100 * within, 100 * floor))

# The view's own properties reach its pass.
view = surfaces["view"]
software = pass_of(view)
view.Shading = "Flat"
view.VTKCompatible = 0
view.AdaptiveTolerance = 0.01
view.CullLights = 0
view.CacheMemoryLimit = 7
Render(view)
check(software.GetShadingOverride() == 0 and not software.GetVTKCompatible() and
      abs(software.GetAdaptiveTolerance() - 0.01) < 1e-12 and not software.GetCullLights() and
      software.GetCacheMemoryLimit() == 7,
      "the view's Shading / VTK Compatible / Adaptive Tolerance / Cull Lights / Cache Memory "
      "Limit reach the pass")
flat = vs.screenshot(view, vs.temporary("surfaces-flat-%s.png" % tag))
n, within, far = vs.compare(flat, surfaces["SoftwarePhongView"])
check(far > 100, "Flat shading changes the image (%d pixels beyond 2/255)" % far)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all view checks passed (%d rank(s))" % ranks)
