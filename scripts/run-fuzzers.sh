#!/usr/bin/env bash
# Runs every libFuzzer binary in DIR for SECONDS each, with its seed corpus in fuzz/corpus/<name>.
set -euo pipefail
dir=${1:?usage: run-fuzzers.sh DIR SECONDS}
seconds=${2:-30}
root=$(cd "$(dirname "$0")/.." && pwd)
shopt -s nullglob
ran=0
for fuzzer in "$dir"/fuzz_*; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  work=$(mktemp -d)
  corpus=("$work")
  [ -d "$root/fuzz/corpus/$name" ] && corpus+=("$root/fuzz/corpus/$name")
  echo "fuzz: $name for ${seconds}s"
  "$fuzzer" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1 "${corpus[@]}"
  rm -rf "$work"
  ran=$((ran + 1))
done
echo "fuzz: ran $ran fuzz targets"
