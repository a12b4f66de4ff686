#!/usr/bin/env bash
# Fuzz smoke pass: builds every cargo-fuzz target in fuzz/ and runs each for 10 s (the long
# run is `fuzz/run.sh 600`, see the README's "Fuzzing" section), and with FUZZ_SCENE=1 the
# path tracer's scene target (examples/pathtracer/fuzz) for 15 s from its seed scenes (its
# instrumented build of the path tracer's dependencies costs 5 minutes cold, too much for
# CI's 30; .ci/run leaves it to the long run). Installs cargo-fuzz when
# missing (about 1.5 min from crates.io). A crash fails the script and leaves its input in
# fuzz/artifacts/<target>/.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

printf '\n==> fuzz smoke: cargo-fuzz\n'
if ! cargo fuzz --version >/dev/null 2>&1; then
  cargo install cargo-fuzz --locked
fi
cargo fuzz --version

printf '\n==> fuzz smoke: every target, 10 s each\n'
start=$SECONDS
bash fuzz/run.sh --smoke
echo "fuzz smoke took $((SECONDS - start)) s"

if [[ -z "${FUZZ_SCENE:-}" ]]; then
  echo "the path tracer's scene target: skipped (FUZZ_SCENE=1 bash .ci/fuzz-smoke.sh runs it)"
  exit 0
fi
printf '\n==> fuzz smoke: the path tracer scene input (examples/pathtracer/fuzz), 15 s\n'
start=$SECONDS
(
  cd examples/pathtracer/fuzz
  if rustup run nightly rustc --version >/dev/null 2>&1; then
    fuzz=(cargo +nightly fuzz)
  else
    export RUSTC_BOOTSTRAP=1
    fuzz=(cargo fuzz)
  fi
  mkdir -p corpus/scene
  nice -n 10 "${fuzz[@]}" run -s none scene "$PWD/corpus/scene" "$PWD/seeds/scene" -- -max_total_time=15 \
    -timeout=10 -rss_limit_mb=2048 -max_len=8192 -print_final_stats=1 2>&1 | tail -n 25
  exit "${PIPESTATUS[0]}"
)
echo "path tracer fuzz smoke took $((SECONDS - start)) s (build included)"
