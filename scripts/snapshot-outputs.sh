#!/usr/bin/env bash
# Runs every shipped scenario (and paper, a sweep, a comparison) with the given build and
# writes their outputs under OUT with the wall-clock fields removed, so that two builds can
# be compared byte for byte:
#   scripts/snapshot-outputs.sh build /tmp/before     # on the old commit
#   scripts/snapshot-outputs.sh build /tmp/after      # on the new one
#   diff -r /tmp/before /tmp/after                    # empty: the same results
set -euo pipefail
build=${1:?usage: snapshot-outputs.sh BUILD_DIR OUT_DIR}
out=${2:?usage: snapshot-outputs.sh BUILD_DIR OUT_DIR}
ppcbed="$build/ppcbed"
root="$(cd "$(dirname "$0")/.." && pwd)"
rm -rf "$out"
mkdir -p "$out"

# Wall times and absolute paths of this checkout are the only fields that may differ.
strip() {
  sed -E -e 's/"(wall_time_s|render_seconds|runs_per_second)": [-0-9.e+]+/"\1": 0/' \
         -e 's/"programs": ".*"/"programs": ""/' -e "s#$root#ROOT#g" -e "s#$scratch#SCRATCH#g" \
         -e 's/^Wall time of the whole command: .*/Wall time: -/' "$1"
}
keep() {  # keep RUN_DIR NAME: the run's deterministic files
  mkdir -p "$out/$2"
  for f in trace.csv summary.json scenario.resolved.yaml; do
    [ -f "$1/$f" ] && strip "$1/$f" > "$out/$2/$f"
  done
  return 0
}

scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
for scenario in "$root"/scenarios/*.yaml "$root"/scenarios/*/*.yaml; do
  name=$(basename "$scenario" .yaml)
  folder=$(basename "$(dirname "$scenario")")
  # The paper's and the top-level names stay as they were (old snapshots compare); other
  # folders prefix theirs (msd_lag/e3_sappc and paper/e3_sappc would collide).
  case "$folder" in scenarios|paper) ;; *) name="${folder}_$name" ;; esac
  "$ppcbed" run "$scenario" --out "$scratch/$name" > /dev/null || true
  keep "$scratch/$name" "$name"
  for engine in ode ode-continuous; do
    case "$engine" in
      ode) sets=(--set engine=ode) ;;
      ode-continuous) sets=(--set engine=ode --set ode.continuous=true --set ode.integrator=cvode) ;;
    esac
    grep -q '^ode:' "$scenario" || continue
    "$ppcbed" run "$scenario" --out "$scratch/$name-$engine" "${sets[@]}" > /dev/null || true
    keep "$scratch/$name-$engine" "$name-$engine"
  done
done

"$ppcbed" paper --out "$scratch/paper" > /dev/null
strip "$scratch/paper/paper.md" > "$out/paper.md"
strip "$scratch/paper/paper.json" > "$out/paper.json"

"$ppcbed" sweep "$root/scenarios/paper/e3_gppc.yaml" --grid initial.x1=-1:1:5 --grid controller.psi_inf=0.01,0.02 \
  --controllers sappc,gppc --threads 2 --out "$scratch/sweep" > /dev/null
strip "$scratch/sweep/sweep.csv" > "$out/sweep.csv"
strip "$scratch/sweep/sweep.json" > "$out/sweep.json"

"$ppcbed" compare "$root/scenarios/paper/e3_sappc.yaml" "$root/scenarios/paper/e3_gppc.yaml" \
  --out "$scratch/compare" > "$scratch/compare.stdout"
strip "$scratch/compare.stdout" > "$out/compare.stdout"
strip "$scratch/compare/compare.md" > "$out/compare.md"
"$ppcbed" table "$scratch/compare/e3_sappc" "$scratch/compare/e3_gppc" "$scratch/msd_pd" > "$out/table.md"
echo "snapshot of $(ls "$out" | wc -l) entries in $out"
