#!/usr/bin/env bash
# Regenerates the pictures shown in the README (docs/img/) with the `tyre` CLI.
# Usage: tools/make-readme-images.sh   (from anywhere inside the repository)
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p docs/img
run() { cargo run --quiet --release -p tyre-cli -- "$@"; }
run plot lateral-force --out docs/img/lateral-force.svg
run plot tread-shape --load 300 --slip-angle-deg 1 --out docs/img/tread-shape.svg
run plot history --scenario slip-step --out docs/img/slip-step-history.svg  # ~20 ms in release
echo "wrote docs/img/lateral-force.svg docs/img/tread-shape.svg docs/img/slip-step-history.svg"
