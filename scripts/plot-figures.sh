#!/usr/bin/env bash
# Regenerates docs/figures/ (SVG and PNG with the CSV beside each) from the tables in docs/.
#   scripts/plot-figures.sh [OUT_DIR]
set -euo pipefail
exec /usr/bin/python3 "$(dirname "$0")/plot_figures.py" "$@"
