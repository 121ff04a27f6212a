#!/usr/bin/env bash
# run_fuzz.sh FUZZER SEEDS REGRESSIONS SECONDS [-dict=FILE] [more libFuzzer flags]
# Fuzzes for SECONDS from the seed corpus and the kept regressions (libFuzzer seed 1, or
# FUZZ_SEED: a slower machine runs a prefix of the same inputs), into a scratch corpus
# (the seeds stay as written), with the limits every GhostLab target runs under:
# 2 s an input (a hang), 2 GB of memory and 512 MB a single allocation (an input that makes
# a reader allocate what it claims rather than what it holds). Any finding fails.
set -euo pipefail
fuzzer=$1 seeds=$2 regressions=$3 seconds=$4
shift 4
work=$(mktemp -d "${TMPDIR:-/tmp}/ghostlab-fuzz.XXXXXX")
trap 'rm -rf "$work"' EXIT
mkdir -p "$work/corpus" "$work/findings"
dirs=("$work/corpus" "$seeds")
[ -d "$regressions" ] && dirs+=("$regressions")
if ! "$fuzzer" -max_total_time="$seconds" -timeout=2 -rss_limit_mb=2048 -malloc_limit_mb=512 \
     -max_len=131072 -seed="${FUZZ_SEED:-1}" -print_final_stats=1 -artifact_prefix="$work/findings/" "$@" "${dirs[@]}" 2> "$work/log"; then
  tail -n 60 "$work/log" >&2
  for f in "$work"/findings/*; do
    [ -e "$f" ] || continue
    echo "finding kept: $f (base64: $(base64 -w0 "$f" | head -c 2000))" >&2
  done
  exit 1
fi
grep -E "^(#[0-9]+.*DONE|stat::)" "$work/log" || tail -n 5 "$work/log"
