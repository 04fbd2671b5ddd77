#!/usr/bin/env bash
# Run every test: lint, unit tests, notebooks (nbval), book build, browser tests.
set -euo pipefail
cd "$(dirname "$0")/.."
# headless builds create no live ipywidgets (vcwing.interactive.STATIC_BUILD_ENV)
export VCWING_STATIC_BUILD=1
bash tools/setup.sh --browser
export PATH="$(pwd)/.venv/bin:$PATH"
t() { local s=$(date +%s); "$@"; echo "[timing] $* : $(( $(date +%s) - s )) s"; }
t ruff check vcwing tests benchmarks tools
t python -m pytest tests --ignore=tests/browser -q
t python -m pytest --nbval-lax notebooks -q -p no:cacheprovider
t bash tools/book.sh
t python -m pytest tests/browser -q
