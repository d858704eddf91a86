#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Every source file names its licence in an SPDX line near its top (after a shebang or an XML
# declaration): `spdx.sh` lists the files without one and fails; `spdx.sh --add` writes the
# line, in each file's own comment syntax, where it is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
tag="SPDX-License-Identifier: BSD-3-Clause"
add=0
[ "${1:-}" = --add ] && add=1

# The comment that carries the tag in a file of this name (empty: not a source file).
comment_for() {
  case "$1" in
    *.cxx | *.h | *.cpp | *.hpp | *.txx) echo "// $tag" ;;
    *.py | *.sh | *.cmake | *.cmake.in | CMakeLists.txt | */CMakeLists.txt | *vtk.module | \
      *paraview.plugin | .ci/run | run.sh | cmake/deb/postinst | cmake/deb/prerm) echo "# $tag" ;;
    *.xml | *.xml.in) echo "<!-- $tag -->" ;;
    *.1) echo ".\\\" $tag" ;;
    *) ;;
  esac
}

missing=0
while IFS= read -r -d '' f; do
  line=$(comment_for "$f")
  [ -n "$line" ] || continue
  [ -f "$f" ] || continue
  if head -n 3 "$f" | grep -qF "$tag"; then
    continue
  fi
  if [ $add -eq 0 ]; then
    echo "no SPDX line: $f"
    missing=$((missing + 1))
    continue
  fi
  # After a shebang or an XML declaration, else first.
  if head -n 1 "$f" | grep -qE '^(#!|<\?xml)'; then
    awk -v l="$line" 'NR == 1 { print; print l; next } { print }' "$f" >"$f.spdx"
  else
    { echo "$line"; cat "$f"; } >"$f.spdx"
  fi
  chmod --reference="$f" "$f.spdx"
  mv "$f.spdx" "$f"
  echo "added: $f"
done < <(git ls-files -z)
if [ $missing -gt 0 ]; then
  echo "spdx.sh: $missing source file(s) without '$tag' (cmake/spdx.sh --add writes it)"
  exit 1
fi
