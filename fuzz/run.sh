#!/usr/bin/env bash
# Runs every cargo-fuzz target of vzorek (or the ones named) for a given time each, one after
# the other, and prints a table of executions, coverage and findings.
#
#   fuzz/run.sh --smoke              10 s per target (CI's smoke pass)
#   fuzz/run.sh 600                  600 s per target (the long run)
#   fuzz/run.sh 600 discrete_1d warp_disk
#   FUZZ_JOBS=2 fuzz/run.sh 3600     two targets at a time (each one process)
#
# Toolchain: `cargo +nightly fuzz` when a nightly toolchain is installed, otherwise the stable
# one with RUSTC_BOOTSTRAP=1 (cargo-fuzz needs unstable -Z flags). Sanitizer: none — the
# library is `#![forbid(unsafe_code)]`, so AddressSanitizer would only slow the search; the
# build keeps debug assertions and overflow checks on (cargo-fuzz's default), so an integer
# overflow is a finding. Corpora grow in fuzz/corpus/<target> (git-ignored) and are reused by
# the next run; a crash is saved in fuzz/artifacts/<target>/ and makes the script exit 1.
set -euo pipefail
cd "$(dirname "$0")"

usage() { sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
[[ $# -ge 1 ]] || usage
case "$1" in
  --smoke) seconds=10 ;;
  ''|*[!0-9]*) usage ;;
  *) seconds=$1 ;;
esac
shift

if rustup run nightly rustc --version >/dev/null 2>&1; then
  fuzz=(cargo +nightly fuzz)
else
  export RUSTC_BOOTSTRAP=1
  fuzz=(cargo fuzz)
fi
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "cargo-fuzz is missing: cargo install cargo-fuzz --locked" >&2
  exit 2
fi

build_flags=(-s none)

if [[ $# -gt 0 ]]; then
  targets=("$@")
else
  mapfile -t targets < <("${fuzz[@]}" list)
fi

mkdir -p logs
echo "building the fuzz targets (${fuzz[*]})"
"${fuzz[@]}" build "${build_flags[@]}"

run_target() {
  local target=$1 log="logs/$1.log"
  if nice -n 10 "${fuzz[@]}" run "${build_flags[@]}" "$target" -- -max_total_time="$seconds" \
      -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 >"$log" 2>&1; then
    echo ok >"$log.status"
  else
    echo FAILED >"$log.status"
  fi
}

summarize() {
  local target=$1 log="logs/$1.log" status runs cov ft crash
  status=$(cat "$log.status")
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
  cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  ft=$(grep -Eo 'ft: [0-9]+' "$log" | tail -n 1 | cut -d' ' -f2 || true)
  crash=$(grep -Eo 'artifacts/[^ ]+/crash-[0-9a-f]+|artifacts/[^ ]+/(oom|timeout)-[0-9a-f]+' \
    "$log" | tail -n 1 || true)
  printf '%-28s %-7s %14s %7s %8s  %s\n' "$target" "$status" "${runs:--}" "${cov:--}" \
    "${ft:--}" "$crash"
}

jobs=${FUZZ_JOBS:-1}
running=0
for target in "${targets[@]}"; do
  run_target "$target" &
  running=$((running + 1))
  if [[ $running -ge $jobs ]]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

printf '\n%-28s %-7s %14s %7s %8s  %s\n' target status executions edges features crash
failed=0
for target in "${targets[@]}"; do
  summarize "$target"
  [[ $(cat "logs/$target.log.status") == ok ]] || failed=1
done
if [[ $failed -ne 0 ]]; then
  echo "a target failed: see fuzz/logs/<target>.log and the input in fuzz/artifacts/" >&2
  for target in "${targets[@]}"; do
    [[ $(cat "logs/$target.log.status") == ok ]] || grep -E -A3 "panicked at" \
      "logs/$target.log" | head -n 8 >&2 || true
  done
fi
exit "$failed"
