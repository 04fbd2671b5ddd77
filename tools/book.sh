#!/usr/bin/env bash
# Build the executed book into _build/html (sets up the environment first).
set -euo pipefail
cd "$(dirname "$0")/.."
# headless builds create no live ipywidgets (vcwing.interactive.STATIC_BUILD_ENV)
export VCWING_STATIC_BUILD=1
bash tools/setup.sh
start=$(date +%s)
.venv/bin/jupyter-book build . -W --keep-going
echo "book built in $(( $(date +%s) - start )) s: $(pwd)/_build/html/index.html"
