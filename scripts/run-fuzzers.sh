#!/usr/bin/env bash
# Runs every libFuzzer binary in DIR for SECONDS each, with its seed corpus in fuzz/corpus/<name>.
set -euo pipefail
dir=${1:?usage: run-fuzzers.sh DIR SECONDS}
seconds=${2:-30}
root=$(cd "$(dirname "$0")/.." && pwd)
# UBSan's checks report and go on unless told otherwise: undefined behaviour is a finding too.
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
shopt -s nullglob
ran=0
for fuzzer in "$dir"/fuzz_*; do
  [ -x "$fuzzer" ] || continue
  name=$(basename "$fuzzer")
  work=$(mktemp -d)
  corpus=("$work")
  [ -d "$root/fuzz/corpus/$name" ] && corpus+=("$root/fuzz/corpus/$name")
  max_len=4096  # a target whose seeds are longer says so in fuzz/corpus/<name>.max_len
  [ -f "$root/fuzz/corpus/$name.max_len" ] && max_len=$(cat "$root/fuzz/corpus/$name.max_len")
  echo "fuzz: $name for ${seconds}s"
  "$fuzzer" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 -print_final_stats=1 \
    "${corpus[@]}"
  rm -rf "$work"
  ran=$((ran + 1))
done
echo "fuzz: ran $ran fuzz targets"
