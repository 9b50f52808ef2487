#!/usr/bin/env bash
# Pen-up travel of our stroke order against vpype (installed from PyPI here, not vendored).
# Usage: benches/vs_vpype.sh   (prints a table of ratios)
set -euo pipefail
cd "$(dirname "$0")/.."
python3 -c "import vpype" 2>/dev/null || python3 -m pip install -q vpype
dir=$(mktemp -d)
TUCKPLOT_TRAVEL_DIR="$dir" cargo bench --quiet --bench pipeline
python3 benches/vs_vpype.py "$dir"
