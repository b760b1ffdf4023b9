#!/usr/bin/env bash
# Runs the scenario fuzz target for a bounded time on a scratch copy of fuzz/corpus (the repo's
# corpus is not modified). A crash fails, and its input is kept for fuzz/regressions/.
set -euo pipefail
fuzzer=$1
seconds=${2:-30}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" build-fuzz/artifacts
cp fuzz/corpus/* "$work/corpus/"
log=build-fuzz/fuzz.log
if ! "$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -artifact_prefix=build-fuzz/artifacts/ "$work/corpus" >"$log" 2>&1; then
  tail -n 40 "$log" >&2
  echo "fuzz: the scenario fuzzer found a crash; its input is in build-fuzz/artifacts/ —" \
       "copy it into fuzz/regressions/ and fix the parser" >&2
  exit 1
fi
echo "fuzz: $(grep -o 'Done [0-9]* runs in [0-9]* second(s)' "$log"), no crash ($log)"
