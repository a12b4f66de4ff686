#!/usr/bin/env bash
# Miri over the library's tests: undefined behaviour (none is possible in safe code, so this
# mostly checks the dependencies glam, heapless and libm), integer overflow and out-of-bounds
# panics on the interpreter's exact integer semantics, on a little-endian 64-bit host, a
# big-endian 64-bit target (s390x) and a 32-bit target (i686, where usize is 32 bits).
#
#   bash .ci/miri.sh           the CI subset (a few minutes per target)
#   MIRI_FULL=1 bash .ci/miri.sh   every test the subset leaves out too (hours)
#
# Installs what it needs: the nightly toolchain's miri and rust-src components.
# `--features libm/force-soft-floats` keeps libm off its inline assembly, which Miri cannot
# interpret. Tests that sweep 2^32 values or draw 10^6 samples are too slow under Miri (about
# 10^5 times slower than a release build); the subset skips them by name (see SKIP) and the
# property tests shrink their sample counts with `cfg!(miri)`.
set -euo pipefail
cd "$(dirname "$0")/.."
export CARGO_TERM_COLOR=never

step() { printf '\n==> %s\n' "$*"; }

step "miri: toolchain"
if ! rustup run nightly rustc --version >/dev/null 2>&1; then
  rustup toolchain install nightly --profile minimal
fi
rustup +nightly component add miri rust-src
cargo +nightly miri setup

# The C code of a dev-dependency (criterion's `alloca`) is never run under Miri, but its
# build script still compiles it for the target. No cross compiler is needed for that: a
# wrapper runs the host gcc without the target's -m32/-march flags, and Miri never links it.
tools=$(mktemp -d)
trap 'rm -rf "$tools"' EXIT
cat >"$tools/host-cc" <<'EOF'
#!/usr/bin/env bash
args=()
for a in "$@"; do case "$a" in -m32|-m64|-march=*|-mtune=*) ;; *) args+=("$a") ;; esac; done
exec gcc "${args[@]}"
EOF
chmod +x "$tools/host-cc"
export CC_s390x_unknown_linux_gnu="$tools/host-cc" CC_i686_unknown_linux_gnu="$tools/host-cc"

# Tests left out of the subset, by exact name: exhaustive 2^32 sweeps and statistical tests
# with ~10^6 samples. Everything else in the library, its unit and integration tests, runs.
SKIP=(
  to_f32_is_below_one_exact_and_monotone_for_every_u32
)
SKIP=("${SKIP[@]/#/--skip=}")
if [[ -n "${MIRI_FULL:-}" ]]; then SKIP=(); fi

features=(--all-features --features libm/force-soft-floats)
for target in x86_64-unknown-linux-gnu s390x-unknown-linux-gnu i686-unknown-linux-gnu; do
  step "miri: $target"
  start=$SECONDS
  MIRIFLAGS="${MIRIFLAGS:-} -Zmiri-strict-provenance" \
    cargo +nightly miri test "${features[@]}" --target "$target" --lib --tests -- --exact "${SKIP[@]}"
  echo "miri on $target took $((SECONDS - start)) s"
done
step "miri: done"
