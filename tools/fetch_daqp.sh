#!/usr/bin/env bash
# Fetches DAQP's C sources (MIT, Daniel Arnstrom) from its PyPI source distribution into
# target/daqp-src (or the folder given as the first argument; then point DAQP_SRC at the
# printed csrc folder), for the bench-only `daqp` feature of the CLI:
#   tools/fetch_daqp.sh && cargo build --release --features daqp
#   target/release/safe-mra bench --vs-daqp
# The sources are not part of this repository and the library never links them.
set -euo pipefail
cd "$(dirname "$0")/.."
version=0.11.0
dest="${1:-target/daqp-src}"
if [ -f "$dest/daqp-$version/csrc/include/api.h" ]; then
  echo "$dest/daqp-$version/csrc"
  exit 0
fi
mkdir -p "$dest"
python3 -m pip download --quiet "daqp==$version" --no-binary :all: --no-deps --dest "$dest"
tar -xzf "$dest/daqp-$version.tar.gz" -C "$dest"
echo "$dest/daqp-$version/csrc"
