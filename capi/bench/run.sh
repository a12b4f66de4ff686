#!/usr/bin/env bash
# Per-call overhead of the C ABI: callgrind instructions of the sampler loop of
# benches/sampler.rs (start a pixel sample, four next_2d calls; 4096 iterations from
# iteration 0) through C (capi/bench/next_2d.c against target/capi/libvzorek_c.a) and in
# Rust (the bench's own instruction mode, VZOREK_SAMPLER_INSTRUCTIONS=0). Instruction counts
# are repeatable on a loaded machine, unlike times.
#
#   bash capi/bench/run.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
out=target/capi-bench
mkdir -p "$out"
cargo build -p vzorek-capi --profile capi
cc -std=c11 -O2 -Icapi/include capi/bench/next_2d.c target/capi/libvzorek_c.a -lm -o "$out/next_2d"
valgrind --tool=callgrind --callgrind-out-file="$out/c.callgrind" "$out/next_2d" 4096 >/dev/null 2>&1
bench=$(cargo bench --bench sampler --no-run 2>&1 | sed -n 's/.*Executable benches\/sampler.rs (\(.*\))/\1/p')
[ -x "$bench" ] || { echo "could not find the sampler bench binary" >&2; exit 1; }
VZOREK_SAMPLER_INSTRUCTIONS=0 valgrind --tool=callgrind --callgrind-out-file="$out/rust.callgrind" \
  "$bench" >/dev/null 2>&1
inclusive() { # <callgrind file> <function name regex>: the inclusive Ir of the function
  callgrind_annotate --inclusive=yes "$1" 2>/dev/null | grep -E "[ :]$2( |$|\\[)" | head -1 |
    awk '{ gsub(",", "", $1); print $1 }'
}
values=$((4 * 4096))
printf '%-12s %14s %14s %9s %16s %9s\n' sampler "Rust instr/2D" "C next_2d" "C / Rust" "C fill_2d (x4)" "C / Rust"
for pair in independent:draw_independent halton_owen:draw_halton_owen sobol:draw_sobol; do
  name=${pair%%:*}
  rust=$(inclusive "$out/rust.callgrind" "sampler::${pair#*:}")
  c=$(inclusive "$out/c.callgrind" "c_draw_$name")
  f=$(inclusive "$out/c.callgrind" "c_fill_$name")
  [ -n "$rust" ] && [ -n "$c" ] && [ -n "$f" ] || { echo "no count for $name" >&2; exit 1; }
  awk -v n="$name" -v r="$rust" -v c="$c" -v f="$f" -v v="$values" \
    'BEGIN { printf "%-12s %14.1f %14.1f %9.3f %16.1f %9.3f\n", n, r / v, c / v, c / r, f / v, f / r }'
done
