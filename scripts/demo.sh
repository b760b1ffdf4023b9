#!/usr/bin/env bash
# `make demo`: runs the default scenario and prints where its outputs are.
set -euo pipefail
build=${1:-build}
out=runs/demo
"$build/ppcbed" run scenarios/msd_pd.yaml --out "$out/pd" --force
