# SPDX-License-Identifier: BSD-3-Clause
"""Child process of run_vtk_scripts.py: runs one VTK test script in one mode and grabs its image.

python3 script_child.py --mode vtk|pass --script S --out DIR execs S as __main__ with the
interactive loop and the regression image comparisons neutralised (vtk.test.Testing patched,
vtkRenderWindow / vtkRenderWindowInteractor replaced by registering / non-blocking Python
subclasses, as VTK's own rtImageTest.py does), finds the window VTK's test driver would compare,
renders it (in pass mode with a fresh vtkSoftwarePhongPass on every renderer) and writes
DIR/result.json (timings, an inventory of the scene's features), DIR/image<k>.npy (RGB, top
row first) and, in vtk mode, DIR/background<k>.npy (the same window with every prop hidden).
"""
import argparse
import json
import os
import sys
import time
import traceback

MAX_CAPTURES = 8  # class-style tests may compare several images


class ChildState:
    def __init__(self, mode, out_dir):
        self.mode, self.out_dir = mode, out_dir
        self.windows = []      # every render window the script made from Python
        self.passes = []       # keep our passes alive as long as the windows
        self.captures = []
        self.test_failures = []
        self.exception = None
        self.exit = "ok"


def renderers_of(win):
    coll = win.GetRenderers()
    return [coll.GetItemAsObject(i) for i in range(coll.GetNumberOfItems())]


def neutralise_interactor(win):
    """A StartEvent observer makes vtkRenderWindowInteractor::Start() return at once; this
    catches interactors made in C++ (MakeRenderWindowInteractor, viewers)."""
    iren = win.GetInteractor()
    if iren is not None and not iren.HasObserver("StartEvent"):
        iren.AddObserver("StartEvent", lambda *a: None)


def patch_vtk_classes(state):
    """Replace vtkRenderWindow / vtkRenderWindowInteractor in every loaded vtk module by Python
    subclasses (as VTK's own rtImageTest.py does): windows register themselves and never use
    multisampling, Start() returns at once."""
    import vtkmodules.vtkRenderingCore as rc
    from vtkmodules.vtkRenderingOpenGL2 import vtkOpenGLRenderWindow
    base_win, base_iren = rc.vtkRenderWindow, rc.vtkRenderWindowInteractor
    vtkOpenGLRenderWindow.SetGlobalMaximumNumberOfMultiSamples(0)

    class Window(base_win):
        def __init__(self, *args):
            base_win.SetMultiSamples(self, 0)
            self.AddObserver("StartEvent", lambda w, e: neutralise_interactor(w))
            state.windows.append(self)

        def SetMultiSamples(self, n):
            base_win.SetMultiSamples(self, 0)

    class Interactor(base_iren):
        def Start(self):
            pass

    for mod in list(sys.modules.values()):
        for name, base, sub in (("vtkRenderWindow", base_win, Window),
                                ("vtkRenderWindowInteractor", base_iren, Interactor)):
            if getattr(mod, name, None) is base:
                setattr(mod, name, sub)
    return base_win


def patch_testing(state):
    """vtk.test.Testing: image comparisons grab instead; main() runs the cases, no exit."""
    import builtins
    builtins.input = lambda *a: ""
    mods = []
    for name in ("vtkmodules.test.Testing", "vtk.test.Testing"):
        try:
            __import__(name)
            mods.append(sys.modules[name])
        except Exception:
            pass

    def compare_image(renwin, *args, **kwargs):
        capture(state, renwin)

    def main(cases):
        result = mods[0].test(cases)
        for test, text in result.errors + result.failures:
            state.test_failures.append("%s: %s" % (test, text.strip().splitlines()[-1]))
        return result

    for mod in mods:
        mod.compareImage = compare_image
        mod.compareImageWithSavedImage = lambda *a, **k: None
        mod.interact = lambda: None
        mod.main = main


def install_passes(state):
    """A fresh pass on every renderer of every known window (the 2D props stay: the pass ends
    with vtkOverlayPass)."""
    from phongshading import vtkSoftwarePhongPass
    for win in state.windows:
        for ren in renderers_of(win):
            if not isinstance(ren.GetPass(), vtkSoftwarePhongPass):
                p = vtkSoftwarePhongPass()
                ren.SetPass(p)
                state.passes.append(p)


def grab(win):
    import numpy as np
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkRenderingCore import vtkWindowToImageFilter
    w2i = vtkWindowToImageFilter()
    w2i.SetInput(win)
    w2i.SetInputBufferTypeToRGB()
    w2i.ReadFrontBufferOff()  # as vtk.test.Testing.compareImage: re-render, read back buffer
    w2i.Update()
    img = w2i.GetOutput()
    w, h, _ = img.GetDimensions()
    return np.ascontiguousarray(vtk_to_numpy(img.GetPointData().GetScalars()).reshape(h, w, 3)[::-1])


def background_of(win):
    """The same window with every prop hidden: what 'not covered' means (gradient or textured
    backgrounds included)."""
    hidden = []
    for ren in renderers_of(win):
        props = ren.GetViewProps()
        for i in range(props.GetNumberOfItems()):
            p = props.GetItemAsObject(i)
            if p.GetVisibility():
                p.VisibilityOff()
                hidden.append(p)
    img = grab(win)
    for p in hidden:
        p.VisibilityOn()
    return img


def timed_render(win):
    start = time.perf_counter()
    win.Render()
    win.WaitForCompletion()
    return (time.perf_counter() - start) * 1000.0


def pass_stats(state, win):
    from phongshading import vtkSoftwarePhongPass
    cpu, tris = 0.0, 0
    for ren in renderers_of(win):
        p = ren.GetPass()
        if isinstance(p, vtkSoftwarePhongPass):
            cpu += p.GetLastCPUTime()
            tris += p.GetLastNumberOfTriangles()
    return {"pass_cpu_ms": cpu, "triangles": tris}


def capture(state, win):
    """Final render (timed, after one warm-up render) and grab of one window."""
    import numpy as np
    if len(state.captures) >= MAX_CAPTURES or win is None:
        return
    if win not in state.windows:
        state.windows.append(win)
    win.SetMultiSamples(0)
    neutralise_interactor(win)
    if state.mode == "pass":
        install_passes(state)
    entry = {"features": sorted(scene_features(win)), "size": list(win.GetSize())}
    entry["first_ms"] = timed_render(win)
    entry["render_ms"] = timed_render(win)
    if state.mode == "pass":
        entry.update(pass_stats(state, win))
    k = len(state.captures)
    np.save(os.path.join(state.out_dir, "image%d.npy" % k), grab(win))
    if state.mode == "vtk":  # the parent compares against VTK's background only
        np.save(os.path.join(state.out_dir, "background%d.npy" % k), background_of(win))
    state.captures.append(entry)
    write_child_result(state)


def find_window(g, state):
    """The window VTK's test driver would compare: renWin, then viewer/imgWin, an interactor's,
    any render window in the globals, a renderer's, else the first one the script made."""
    from vtkmodules.vtkRenderingCore import vtkRenderer, vtkRenderWindowInteractor
    base = state.base_window
    for name in ("renWin", "renwin", "renWindow", "ren_win", "rw", "window", "win"):
        if isinstance(g.get(name), base):
            return g[name]
    for name in ("iren", "viewer", "imgWin", "imageViewer"):
        obj = g.get(name)
        if isinstance(obj, base):
            return obj
        if obj is not None and hasattr(obj, "GetRenderWindow"):
            return obj.GetRenderWindow()
    values = list(g.values())
    for kinds in ((base,), (vtkRenderWindowInteractor, vtkRenderer)):
        for obj in values:
            if isinstance(obj, kinds):
                return obj if isinstance(obj, base) else obj.GetRenderWindow()
    return state.windows[0] if state.windows else None


def exec_script(path, state):
    """Exec the script as __main__ in its own folder's context."""
    g = {"__name__": "__main__", "__file__": path, "__builtins__": __builtins__}
    sys.argv = [path]
    sys.path.insert(0, os.path.dirname(path))
    try:
        with open(path) as f:
            code = compile(f.read(), path, "exec")
        exec(code, g)
    except SystemExit as e:
        if e.code == 125:
            state.exit = "skip"  # vtk.test.Testing.skip()
        elif e.code not in (None, 0):
            state.exception = "SystemExit(%r)" % (e.code,)
    except BaseException:
        state.exception = traceback.format_exc(limit=6)
    return g


def write_child_result(state):
    res = {"mode": state.mode, "captures": state.captures, "exception": state.exception,
           "test_failures": state.test_failures, "exit": state.exit}
    tmp = os.path.join(state.out_dir, "result.json.tmp")
    with open(tmp, "w") as f:
        json.dump(res, f, indent=1)
    os.replace(tmp, os.path.join(state.out_dir, "result.json"))


def main(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--mode", choices=["vtk", "pass"], required=True)
    p.add_argument("--script", required=True)
    p.add_argument("--out", required=True)
    args = p.parse_args(argv)
    state = ChildState(args.mode, args.out)
    import vtk  # noqa: F401  (every module and object factory, as rtImageTest.py does)
    import vtkmodules.vtkRenderingOpenGL2  # noqa: F401
    if args.mode == "pass":
        import phongshading  # noqa: F401  (fail early when the build cannot be loaded)
    state.base_window = patch_vtk_classes(state)
    patch_testing(state)
    os.chdir(args.out)  # scripts may write files
    g = exec_script(os.path.abspath(args.script), state)
    if not state.captures and state.exit == "ok":
        try:
            capture(state, find_window(g, state))
        except Exception:
            state.exception = (state.exception or "") + traceback.format_exc(limit=4)
    write_child_result(state)
    sys.stdout.flush()
    sys.stderr.flush()


# What the scene holds: tags that drive the diagnosis of differences.
def property_features(prop, tags):
    rep = prop.GetRepresentation()
    if rep == 0:
        tags.add("points-representation")
    elif rep == 1:
        tags.add("wireframe")
    if prop.GetOpacity() < 1.0:
        tags.add("translucent")
    if prop.GetEdgeVisibility():
        tags.add("edges")
    if not prop.GetLighting():
        tags.add("lighting-off")
    if prop.GetBackfaceCulling() or prop.GetFrontfaceCulling():
        tags.add("culling")
    if prop.GetInterpolation() == 0:
        tags.add("flat")
    if prop.GetRenderPointsAsSpheres() or prop.GetRenderLinesAsTubes():
        tags.add("points-as-spheres/lines-as-tubes")


def polydata_features(pd, mapper, tags):
    surface = pd.GetNumberOfPolys() + pd.GetNumberOfStrips() > 0
    kind = "polys+" if surface else "only-"  # per actor: mixed cells or no surface at all
    if pd.GetNumberOfVerts():
        tags.add(kind + "verts")
    if pd.GetNumberOfLines():
        tags.add(kind + "lines")
    if pd.GetNumberOfStrips():
        tags.add("strips")
    if not surface and not pd.GetNumberOfVerts() + pd.GetNumberOfLines():
        tags.add("empty-polydata")
    if mapper.GetScalarVisibility():
        mode = mapper.GetScalarMode()
        pt, cl = pd.GetPointData(), pd.GetCellData()
        if (mode in (0, 1) and pt.GetScalars()) or (mode in (0, 2) and cl.GetScalars()) or \
           mode in (3, 4):
            tags.add("scalars")
            if mode in (3, 4):
                tags.add("field-data-scalars")
            if mapper.GetInterpolateScalarsBeforeMapping():
                tags.add("interpolate-scalars-before-mapping")


def actor_features(actor, tags):
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    if actor.GetClassName() not in ("vtkActor", "vtkOpenGLActor"):
        tags.add("actor:" + actor.GetClassName())
    property_features(actor.GetProperty(), tags)
    if actor.GetBackfaceProperty() is not None:
        tags.add("backface-property")
    if actor.GetTexture() is not None or actor.GetProperty().GetNumberOfTextures():
        tags.add("texture")
    mapper = actor.GetMapper()
    if mapper is None:
        return
    if mapper.GetClassName() not in ("vtkOpenGLPolyDataMapper", "vtkPolyDataMapper"):
        tags.add("mapper:" + mapper.GetClassName())
    mapper.Update()
    data = mapper.GetInputDataObject(0, 0)
    if isinstance(data, vtkPolyData):
        polydata_features(data, mapper, tags)
    elif data is not None:
        tags.add("input:" + data.GetClassName())


def prop_features(prop, tags):
    if not prop.GetVisibility():
        return
    name = prop.GetClassName()
    if prop.IsA("vtkAssembly") or prop.IsA("vtkPropAssembly"):
        tags.add(name)
        parts = prop.GetParts()
        for i in range(parts.GetNumberOfItems()):
            prop_features(parts.GetItemAsObject(i), tags)
    elif prop.IsA("vtkActor"):
        actor_features(prop, tags)
    elif prop.IsA("vtkVolume"):
        tags.add("volume")
    elif prop.IsA("vtkImageSlice"):
        tags.add("image:" + name)
    elif not prop.IsA("vtkProp3D"):
        tags.add("2d:" + name)
    else:
        tags.add("prop:" + name)


def renderer_features(ren, tags):
    if ren.GetLayer() > 0:
        tags.add("layer>0")
    lights = ren.GetLights()
    on = [lights.GetItemAsObject(i) for i in range(lights.GetNumberOfItems())]
    on = [l for l in on if l.GetSwitch()]
    if not on and not ren.GetAutomaticLightCreation():
        tags.add("no-lights")
    if ren.GetGradientBackground() or ren.GetTexturedBackground():
        tags.add("gradient/textured-background")
    if ren.GetUseDepthPeeling():
        tags.add("depth-peeling")
    props = ren.GetViewProps()
    for i in range(props.GetNumberOfItems()):
        prop_features(props.GetItemAsObject(i), tags)


def scene_features(win):
    tags = set()
    try:
        rens = renderers_of(win)
        if len(rens) > 1:
            tags.add("renderers=%d" % len(rens))
        for ren in rens:
            renderer_features(ren, tags)
    except Exception as e:  # an inventory must never spoil the run
        tags.add("inventory-error:%s" % type(e).__name__)
    return tags


if __name__ == "__main__":
    main(sys.argv[1:])
