#!/usr/bin/env bash
# Real robot files for the URDF tests and examples, offline after the first run:
#   PyPI example-robot-data 6.0.0 (TIAGo, Panda, UR5, PR2, ... URDF + meshes) and
#   hello-robot-stretch-urdf 0.1.2 (Stretch), installed with `pip install --no-deps --target`.
# Usage: tools/fetch_robots.sh [DIR]   (default target/robots). Afterwards
#   DIR/example-robot-data  -> the package's robots/ folder (tiago_description/, ...)
#   DIR/stretch             -> the stretch_urdf/ folder
# and the tests find them there, or wherever SAFE_MRA_ROBOTS points.
set -euo pipefail
dir="${1:-target/robots}"
mkdir -p "$dir"
dir="$(cd "$dir" && pwd)"
if [ -e "$dir/example-robot-data/tiago_description" ] && [ -e "$dir/stretch" ]; then
  exit 0
fi
if [ ! -x "$dir/venv/bin/pip" ]; then
  python3 -m venv "$dir/venv"
fi
"$dir/venv/bin/pip" install -q --disable-pip-version-check --no-deps --target "$dir/site" \
  example-robot-data==6.0.0 hello-robot-stretch-urdf==0.1.2
ln -sfn "$dir/site/cmeel.prefix/share/example-robot-data/robots" "$dir/example-robot-data"
ln -sfn "$dir/site/stretch_urdf" "$dir/stretch"
echo "robot files in $dir"
