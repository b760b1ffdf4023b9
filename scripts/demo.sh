#!/usr/bin/env bash
# `make demo`: the paper's E3 experiment (MSD from x1(0) = 0.6 m, saturated motor) on MuJoCo
# with the proposed controller and the fixed-decay baseline, then a side-by-side summary and
# the plots of both runs (error in its funnel, delta, inputs).
set -euo pipefail
build=${1:-build}
out=runs/demo
for controller in sappc gppc; do
  "$build/ppcbed" run "scenarios/paper/e3_$controller.yaml" --out "$out/e3_$controller" --force
done
"$build/ppcbed" table "$out/e3_sappc" "$out/e3_gppc"
"$build/ppcbed" plot "$out/e3_sappc"
"$build/ppcbed" plot "$out/e3_gppc"
