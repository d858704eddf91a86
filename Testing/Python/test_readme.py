# SPDX-License-Identifier: BSD-3-Clause
"""Every fenced ```python block of README.md and docs/*.md runs as written.

A block that imports paraview.simple runs in pvpython, the others in Debian's /usr/bin/python3
with the build's Python package on PYTHONPATH; each in a scratch folder that holds a `build`
link to the build tree (the README's paths are relative to the checkout). A block preceded by
`<!-- readme-test: skip REASON -->` is a deliberate fragment and is skipped by name. Every block
must print something (a silent no-op cannot pass). Needs X (run under xvfb-run -a).

Environment: PHONGSHADING_SOURCE, PHONGSHADING_BUILD, PHONGSHADING_PYTHONPATH, PVPYTHON.
"""
import glob
import os
import re
import subprocess
import tempfile
import unittest

SOURCE = os.environ["PHONGSHADING_SOURCE"]
BUILD = os.environ["PHONGSHADING_BUILD"]
PYTHONPATH = os.environ["PHONGSHADING_PYTHONPATH"]
PVPYTHON = os.environ.get("PVPYTHON", "")

BLOCK = re.compile(r"(<!-- readme-test: skip (?P<skip>[^>]*)-->\s*\n)?```python\n(?P<code>.*?)```", re.S)


def blocks():
    pages = [os.path.join(SOURCE, "README.md")] + sorted(glob.glob(os.path.join(SOURCE, "docs", "*.md")))
    for page in pages:
        with open(page, encoding="utf-8") as f:
            text = f.read()
        for n, m in enumerate(BLOCK.finditer(text), 1):
            line = text.count("\n", 0, m.start("code")) + 1
            yield os.path.relpath(page, SOURCE), n, line, m.group("code"), m.group("skip")


class Readme(unittest.TestCase):
    def test_blocks_exist(self):
        self.assertGreaterEqual(len(list(blocks())), 3)

    def test_every_block_runs(self):
        for page, n, line, code, skip in blocks():
            with self.subTest(page=page, block=n, line=line):
                if skip:
                    print(f"{page} block {n} (line {line}): skipped: {skip.strip()}")
                    continue
                paraview = "paraview.simple" in code
                if paraview and not PVPYTHON:
                    self.skipTest("no pvpython")
                with tempfile.TemporaryDirectory() as scratch:
                    os.symlink(BUILD, os.path.join(scratch, "build"))
                    script = os.path.join(scratch, "block.py")
                    with open(script, "w") as f:
                        f.write(code)
                    env = dict(os.environ, PYTHONPATH=PYTHONPATH)
                    exe = PVPYTHON if paraview else "/usr/bin/python3"
                    p = subprocess.run([exe, script], cwd=scratch, env=env, capture_output=True,
                                       text=True, timeout=300)
                print(f"{page} block {n} (line {line}, {os.path.basename(exe)}): exit {p.returncode}: "
                      f"{p.stdout.strip()[-300:]}")
                self.assertEqual(p.returncode, 0, f"{page}:{line}\n{p.stdout}\n{p.stderr}")
                self.assertTrue(p.stdout.strip(), f"{page}:{line} printed nothing")


if __name__ == "__main__":
    unittest.main(verbosity=2)
