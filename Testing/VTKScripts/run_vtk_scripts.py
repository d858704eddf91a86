#!/usr/bin/python3
# SPDX-License-Identifier: BSD-3-Clause
"""Runs VTK's own Python rendering test scripts twice — plain VTK OpenGL2, then with a fresh
vtkSoftwarePhongPass on every renderer — and compares the two final images pixel by pixel.

Extracts the listed scripts from a VTK git dir (or uses a source folder), runs each script in
two child processes (script_child.py: the script execs as __main__ with the interactive loop
and the regression image comparisons neutralised, its window is rendered and grabbed), compares
their images and writes results.csv, results.md and side-by-side PNGs of the scripts that differ.

Run under xvfb-run with Debian's /usr/bin/python3 (ParaView 5.11's vtkmodules); see README.md.
"""
import argparse
import csv
import glob
import json
import os
import re
import signal
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
TOLERANCE = 2          # per channel, out of 255
MATCH_SHARE = 0.99     # share of covered pixels within TOLERANCE for a "match"
# Patterns that mean a script reads files from VTK's test data (not on this machine).
DATA_PATTERNS = re.compile(r"VTK_DATA_ROOT\s*\+|DataRoot\(\)\s*\+|ExpandDataFileName|"
                           r"VTK_DATA_ROOT\s*,|os\.path\.join\(\s*VTK_DATA_ROOT|\"/Data/")
HELPER_DIRS = ["Utilities/vtkTclTest2Py"]  # modules old-style scripts import (backdrop, ...)


def read_list(path):
    out = []
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if line:
                out.append(line)
    return out


def extract_sources(args, scripts):
    """Scripts (and helper modules) from git (git show <rev>:<path>) into <work>/vtk-src."""
    if args.vtk_src:
        return os.path.abspath(args.vtk_src)
    root = os.path.join(args.work, "vtk-src")
    paths = list(scripts)
    for helper in HELPER_DIRS:
        ls = subprocess.run(["git", "--git-dir", args.vtk_git, "ls-tree", "--name-only",
                             args.vtk_rev, helper + "/"], capture_output=True, text=True)
        paths += [p for p in ls.stdout.split() if p.endswith(".py")]
    for rel in paths:
        dest = os.path.join(root, rel)
        os.makedirs(os.path.dirname(dest), exist_ok=True)
        blob = subprocess.run(["git", "--git-dir", args.vtk_git, "show",
                               "%s:%s" % (args.vtk_rev, rel)], capture_output=True)
        if blob.returncode == 0:
            with open(dest, "wb") as f:
                f.write(blob.stdout)
    return root


def child_env(args, src_root):
    pkg = glob.glob(os.path.join(args.build, "lib", "python3*", "*-packages", "phongshading"))
    pkg += glob.glob(os.path.join(args.build, "lib", "python3", "dist-packages", "phongshading"))
    env = dict(os.environ)
    paths = [os.path.dirname(pkg[0])] if pkg else []
    paths += [os.path.join(src_root, h) for h in HELPER_DIRS]
    env["PYTHONPATH"] = os.pathsep.join(paths + [env.get("PYTHONPATH", "")]).rstrip(os.pathsep)
    env["LD_LIBRARY_PATH"] = os.path.join(args.build, "lib") + os.pathsep + \
        env.get("LD_LIBRARY_PATH", "")
    env["VTK_DATA_ROOT"] = "/nonexistent/VTKData"  # a data read fails loudly, not silently
    return env


def run_child(args, env, script, mode, run_dir):
    """One script in one mode in its own process; returns a dict of what happened."""
    out = os.path.join(run_dir, mode)
    os.makedirs(out, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*")):  # no stale image from an earlier run
        os.remove(old)
    cmd = ["nice", "-n", "10", args.python, os.path.join(HERE, "script_child.py"),
           "--mode", mode, "--script", script, "--out", out]
    start = time.time()
    with open(os.path.join(out, "stdout.txt"), "w") as so, \
            open(os.path.join(out, "stderr.txt"), "w") as se:
        proc = subprocess.Popen(cmd, stdout=so, stderr=se, env=env, start_new_session=True)
        try:
            rc = proc.wait(timeout=args.timeout)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)  # our own child's process group only
            proc.wait()
            rc = "timeout"
    res = {"rc": rc, "wall_s": time.time() - start, "dir": out, "timeout": args.timeout}
    try:
        with open(os.path.join(out, "result.json")) as f:
            res.update(json.load(f))
    except (OSError, ValueError):
        res.update({"captures": [], "exception": None, "exit": "none"})
    with open(os.path.join(out, "stderr.txt"), errors="replace") as f:
        res["stderr"] = f.read()
    return res


def compare(vtk_img, pass_img, background):
    """Covered = differs from VTK's background image in either image."""
    import numpy as np
    if vtk_img.shape != pass_img.shape:
        return {"covered": 0, "share": 0.0, "max_diff": 255, "size_mismatch": True}
    covered = (vtk_img != background).any(-1) | (pass_img != background).any(-1)
    diff = np.abs(vtk_img.astype(np.int16) - pass_img.astype(np.int16)).max(-1)
    n = int(covered.sum())
    within = int((diff[covered] <= TOLERANCE).sum())
    return {"covered": n, "share": within / n if n else 1.0,
            "max_diff": int(diff[covered].max()) if n else int(diff.max()), "diff": diff}


MESSAGE = re.compile(r"(?:ERR|WARN)\|\s*(.*)$|^(?:Warning|Error|Generic Warning): In (.*)$")


def vtk_messages(text):
    """vtkWarning/vtkError texts (loguru or classic output window format), addresses and
    line prefixes removed so the two runs' messages can be compared."""
    msgs, lines = [], re.sub(r"\x1b\[[0-9;]*m", "", text).splitlines()
    for i, line in enumerate(lines):
        m = MESSAGE.search(line)
        if not m:
            continue
        msg = m.group(1) or ""
        if m.group(2) and i + 1 < len(lines):  # classic format: the text is on the next line
            msg = lines[i + 1].strip()
        msgs.append(re.sub(r"0x[0-9a-f]+", "0x", msg).strip())
    return msgs


def pass_warnings(vtk_res, pass_res):
    """Messages only the pass run printed (a warning VTK also prints is not the pass's)."""
    seen = set(vtk_messages(vtk_res["stderr"]))
    out = []
    for m in vtk_messages(pass_res["stderr"]):
        if m not in seen and m not in out:
            out.append(m)
    return out


def last_line(text):
    lines = [l for l in (text or "").strip().splitlines() if l.strip()]
    return lines[-1].strip()[:200] if lines else ""


def needs_data(src_text):
    return bool(DATA_PATTERNS.search(src_text))


def failure_status(res):
    """Status of a run that gave no usable image (None when it did)."""
    if res.get("exit") == "skip":
        return "skipped", "the script skipped itself (Testing.skip)"
    if not res["captures"]:
        if res["rc"] == "timeout":
            return "timeout", "no image within %s s" % res.get("timeout", "the time limit")
        if isinstance(res["rc"], int) and res["rc"] < 0:
            return "crashed", "signal %d" % -res["rc"]
        if res.get("exception"):
            return "exception", last_line(res["exception"])
        return "no-image", "the script made no render window to grab"
    return None


def evaluate(script, vtk_res, pass_res, png_dir):
    """One row of results.csv from the two runs."""
    import numpy as np
    row = {"script": script, "status": "ok", "matched": "", "share": "", "max_diff": "",
           "covered": "", "vtk_ms": "", "pass_ms": "", "pass_first_ms": "", "pass_cpu_ms": "",
           "triangles": "", "features": "", "pass_warnings": "", "note": ""}
    fail = failure_status(vtk_res)
    if not fail and vtk_res.get("exception"):  # a half-built scene is no test of the pass
        fail = "exception", last_line(vtk_res["exception"])
    if fail:
        row["status"], row["note"] = "skipped", "plain VTK run: %s: %s" % fail
        if "VTKData" in (vtk_res.get("exception") or "") + vtk_res["stderr"]:
            row["note"] = "needs VTK test data (" + row["note"] + ")"
        return row
    row["features"] = " ".join(vtk_res["captures"][0]["features"])
    row["vtk_ms"] = "%.2f" % vtk_res["captures"][-1]["render_ms"]
    row["pass_warnings"] = " | ".join(pass_warnings(vtk_res, pass_res))
    fail = failure_status(pass_res)
    if fail:
        row["status"], row["note"] = fail
        return row
    if isinstance(pass_res["rc"], int) and pass_res["rc"] < 0:  # images kept: compare them
        row["status"], row["note"] = "crashed", "after the grab, signal %d" % -pass_res["rc"]
    elif pass_res["rc"] == "timeout":
        row["status"], row["note"] = "timeout", "after the grab"
    elif pass_res.get("exception"):
        row["status"], row["note"] = "exception", last_line(pass_res["exception"])
    fill_comparison(row, vtk_res, pass_res, png_dir, np)
    return row


def fill_comparison(row, vtk_res, pass_res, png_dir, np):
    n = min(len(vtk_res["captures"]), len(pass_res["captures"]))
    worst = None
    for k in range(n):
        a = np.load(os.path.join(vtk_res["dir"], "image%d.npy" % k))
        b = np.load(os.path.join(pass_res["dir"], "image%d.npy" % k))
        bg = np.load(os.path.join(vtk_res["dir"], "background%d.npy" % k))
        c = compare(a, b, bg)
        if c["share"] < MATCH_SHARE and "diff" in c:
            write_side_by_side(os.path.join(png_dir, "%s_%d.png" % (slug(row["script"]), k)),
                               a, b, c["diff"])
        if worst is None or c["share"] < worst["share"]:
            worst = c
    last = pass_res["captures"][n - 1]
    row.update({"matched": "yes" if worst["share"] >= MATCH_SHARE else "no",
                "share": "%.4f" % worst["share"], "max_diff": worst["max_diff"],
                "covered": worst["covered"], "pass_ms": "%.2f" % last["render_ms"],
                "pass_first_ms": "%.2f" % last["first_ms"],
                "pass_cpu_ms": "%.2f" % last.get("pass_cpu_ms", 0),
                "triangles": last.get("triangles", "")})
    if not worst["covered"]:
        row["note"] += " nothing drawn in either image"
    if len(vtk_res["captures"]) != len(pass_res["captures"]):
        row["note"] += " captures: vtk %d, pass %d" % (len(vtk_res["captures"]),
                                                       len(pass_res["captures"]))


def slug(script):
    return os.path.splitext(script)[0].replace("/Testing/Python/", "__").replace("/", "_")


def write_side_by_side(path, a, b, diff):
    """VTK | pass | difference (grey: within tolerance; yellow→red: 3…≥64 /255)."""
    import numpy as np
    from vtkmodules.util.numpy_support import numpy_to_vtk
    from vtkmodules.vtkCommonDataModel import vtkImageData
    from vtkmodules.vtkIOImage import vtkPNGWriter
    grey = (a.mean(-1, keepdims=True) * 0.35).astype(np.uint8).repeat(3, -1)
    t = np.clip((diff.astype(np.float32) - TOLERANCE) / 62.0, 0, 1)[..., None]
    hot = np.concatenate([np.full_like(t, 255), 255 * (1 - t), np.zeros_like(t)], -1)
    heat = np.where((diff > TOLERANCE)[..., None], hot.astype(np.uint8), grey)
    gap = np.full((a.shape[0], 4, 3), 255, np.uint8)
    img = np.ascontiguousarray(np.concatenate([a, gap, b, gap, heat], 1)[::-1])
    data = vtkImageData()
    data.SetDimensions(img.shape[1], img.shape[0], 1)
    data.GetPointData().SetScalars(numpy_to_vtk(img.reshape(-1, 3), deep=1))
    writer = vtkPNGWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.Write()


CSV_FIELDS = ["script", "status", "matched", "share", "max_diff", "covered", "vtk_ms",
              "pass_ms", "pass_first_ms", "pass_cpu_ms", "triangles", "features",
              "pass_warnings", "note"]


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        w.writerows(rows)


def summary_counts(rows):
    ok = [r for r in rows if r["matched"]]
    return {"scripts": len(rows), "matched": sum(r["matched"] == "yes" for r in ok),
            "differ": sum(r["matched"] == "no" for r in ok),
            "skipped": sum(r["status"] == "skipped" for r in rows),
            "crashed": sum(r["status"] == "crashed" for r in rows),
            "exception": sum(r["status"] in ("exception", "no-image") for r in rows),
            "timeout": sum(r["status"] == "timeout" for r in rows)}


def md_table(rows):
    out = ["| script | status | match | within 2/255 | max | covered px | VTK ms | pass ms |"
           " pass warned | scene features |", "|---|---|---|---:|---:|---:|---:|---:|---|---|"]
    for r in rows:
        out.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            short(r["script"]), r["status"], r["matched"], r["share"], r["max_diff"],
            r["covered"], r["vtk_ms"], r["pass_ms"], "yes" if r["pass_warnings"] else "",
            r["features"]))
    return out


def short(script):
    return script.replace("/Testing/Python/", ": ")


# Scene features (script_child.py's tags) the pass is known not to draw as VTK does: a first
# guess at why a script differs, to be confirmed on its side-by-side image.
SUSPECTS = [("input:", "non-polydata mapper input (vtkDataSetMapper on a grid)"),
            ("only-lines", "lines-only actor"), ("polys+lines", "lines in mixed polydata"),
            ("only-verts", "vertices-only actor"), ("polys+verts", "vertices in mixed polydata"),
            ("wireframe", "wireframe representation"),
            ("points-representation", "points representation"), ("edges", "edge visibility"),
            ("translucent", "translucency"), ("depth-peeling", "depth peeling"),
            ("interpolate-scalars", "InterpolateScalarsBeforeMapping (texture colouring)"),
            ("texture", "texture"), ("Assembly", "assembly"), ("volume", "volume"),
            ("PointGaussian", "point Gaussian splats"), ("image:", "image actor"),
            ("as-spheres", "points as spheres / lines as tubes"),
            ("backface-property", "BackfaceProperty (VTK 9.2 ignores it when scalars colour)")]


def suspects(features):
    found = [why for tag, why in SUSPECTS if tag in features]
    return "; ".join(found) or "none of the known ones"


def md_differences(rows):
    out = ["", "## Scripts that differ", "",
           "Suspects: scene features the pass does not (yet) draw as VTK does.", ""]
    for r in rows:
        if r["matched"] == "no" or r["status"] in ("crashed", "exception", "timeout", "no-image"):
            out.append("- **%s** (%s%s): within %s, max %s; suspects: %s; features: %s" % (
                short(r["script"]), r["status"], ", " + r["note"] if r["note"] else "",
                r["share"] or "-", r["max_diff"] or "-", suspects(r["features"]),
                r["features"] or "-"))
            if r["pass_warnings"]:
                out.append("  - pass printed: `%s`" % r["pass_warnings"][:600])
            if r["matched"] == "no":
                out.append("  - ![](images/%s_0.png)" % slug(r["script"]))
    return out


def write_md(path, rows, args):
    c = summary_counts(rows)
    lines = ["# VTK's own test scripts: plain OpenGL2 vs vtkSoftwarePhongPass", "",
             "VTK sources: `%s` (%s); build: `%s`; a script matches when >= %.0f%% of covered "
             "pixels are within %d/255 per channel." % (args.vtk_src or args.vtk_git,
                                                        args.vtk_rev, args.build,
                                                        MATCH_SHARE * 100, TOLERANCE), "",
             "| scripts | matched | differ | skipped | crashed | exception / no image | "
             "timeout |",
             "|---:|---:|---:|---:|---:|---:|---:|",
             "| %(scripts)d | %(matched)d | %(differ)d | %(skipped)d | %(crashed)d | "
             "%(exception)d | %(timeout)d |" % c, ""]
    lines += md_table(rows) + md_differences(rows)
    lines += ["", "## Skipped", ""]
    lines += ["- %s: %s" % (short(r["script"]), r["note"]) for r in rows
              if r["status"] == "skipped"]
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def run_one(args, env, src_root, script, png_dir):
    path = os.path.join(src_root, script)
    if not os.path.isfile(path):
        return dict.fromkeys(CSV_FIELDS, "") | {"script": script, "status": "skipped",
                                                "note": "not in the VTK sources"}
    with open(path, errors="replace") as f:
        if needs_data(f.read()):
            return dict.fromkeys(CSV_FIELDS, "") | {
                "script": script, "status": "skipped", "note": "needs VTK test data"}
    for old in glob.glob(os.path.join(png_dir, slug(script) + "_*.png")):
        os.remove(old)
    run_dir = os.path.join(args.work, "runs", slug(script))
    vtk_res = run_child(args, env, path, "vtk", run_dir)
    pass_res = run_child(args, env, path, "pass", run_dir) if vtk_res["captures"] else \
        {"rc": 0, "captures": [], "stderr": "", "exit": "not run"}
    return evaluate(script, vtk_res, pass_res, png_dir)


def parent_main(args):
    scripts = read_list(args.scripts)
    if args.only:
        scripts = [s for s in scripts if any(o in s for o in args.only)]
    os.makedirs(os.path.join(args.out, "images"), exist_ok=True)
    src_root = extract_sources(args, scripts)
    env = child_env(args, src_root)
    rows = []
    for i, script in enumerate(scripts):
        row = run_one(args, env, src_root, script, os.path.join(args.out, "images"))
        rows.append(row)
        print("[%d/%d] %-70s %-9s %-3s %s" % (i + 1, len(scripts), script, row["status"],
                                             row["matched"], row["share"]), flush=True)
        write_csv(os.path.join(args.out, "results.csv"), rows)  # partial results survive
    write_md(os.path.join(args.out, "results.md"), rows, args)
    c = summary_counts(rows)
    print("matched %(matched)d, differ %(differ)d, skipped %(skipped)d, crashed %(crashed)d, "
          "exception %(exception)d, timeout %(timeout)d of %(scripts)d" % c)


def parse_args(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--vtk-git", default="/work/.mirror/Kitware+VTK/repo",
                   help="bare git dir of Kitware/VTK")
    p.add_argument("--vtk-rev", default="v9.2.5", help="revision of the scripts in --vtk-git")
    p.add_argument("--vtk-src", help="an extracted VTK source folder instead of --vtk-git")
    p.add_argument("--build", default=os.path.normpath(os.path.join(HERE, "../../build")),
                   help="PhongShading build tree")
    p.add_argument("--out", default=os.path.join(HERE, "results"),
                   help="output folder: results.csv, results.md, images/")
    p.add_argument("--work", default="/tmp/vtkscripts-work",
                   help="scratch: extracted scripts, per-run images and logs")
    p.add_argument("--scripts", default=os.path.join(HERE, "scripts.txt"))
    p.add_argument("--only", nargs="*", help="run only scripts whose path contains one of these")
    p.add_argument("--timeout", type=float, default=60.0, help="seconds per run")
    p.add_argument("--python", default="/usr/bin/python3", help="python with vtkmodules 9.2")
    args = p.parse_args(argv)
    args.out, args.build = os.path.abspath(args.out), os.path.abspath(args.build)
    args.work = os.path.abspath(args.work)
    return args


if __name__ == "__main__":
    parent_main(parse_args(sys.argv[1:]))
