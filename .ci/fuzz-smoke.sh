#!/usr/bin/env bash
# Fuzz smoke pass: builds every cargo-fuzz target in fuzz/ and runs each for 15 s (the long
# run is `fuzz/run.sh 600`, see the README's "Fuzzing" section). Installs cargo-fuzz when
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

printf '\n==> fuzz smoke: every target, 15 s each\n'
start=$SECONDS
bash fuzz/run.sh --smoke
echo "fuzz smoke took $((SECONDS - start)) s"
