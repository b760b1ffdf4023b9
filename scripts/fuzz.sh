#!/usr/bin/env bash
# Runs a fuzz target on a scratch copy of its corpus (default fuzz/corpus; the repo's corpus is not
# modified): a fixed number of inputs from a fixed seed, so `make test` explores the same inputs
# every time, capped in time. FUZZ_SEED=0 picks a random seed, for exploring by hand. A crash
# fails, and its input is kept for fuzz/regressions/.
set -euo pipefail
fuzzer=$1
seconds=${2:-60}
runs=${3:-60000}
seed=${4:-1}
corpus=${5:-fuzz/corpus}
name=$(basename "$fuzzer")
out=$(dirname "$(dirname "$fuzzer")")  # the build folder: its log and any crash's input go there
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$out/artifacts"
cp "$corpus"/* "$work/corpus/"
log=$out/$name.log
if ! "$fuzzer" -seed="$seed" -runs="$runs" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix="$out/artifacts/" "$work/corpus" >"$log" 2>&1; then
  tail -n 40 "$log" >&2
  echo "fuzz: $name found a crash; its input is in $out/artifacts/ —" \
       "copy it into fuzz/regressions/ and fix the code it reached" >&2
  exit 1
fi
echo "fuzz: $name: $(grep -o 'Done [0-9]* runs in [0-9]* second(s)' "$log") from seed $seed, no crash ($log)"
