#!/usr/bin/env bash
# Miri over the library's tests: undefined behaviour (none is possible in safe code, so this
# mostly checks the dependencies glam, heapless and libm), integer overflow and out-of-bounds
# panics on the interpreter's exact integer semantics, on a little-endian 64-bit host, a
# big-endian 64-bit target (s390x) and a 32-bit target (i686, where usize is 32 bits).
#
#   bash .ci/miri.sh               the subset below on all three targets (a few minutes each)
#   MIRI_QUICK=1 bash .ci/miri.sh  what .ci/run uses: a smaller subset on s390x only
#   MIRI_FULL=1 bash .ci/miri.sh   every test the subset leaves out too (hours)
#
# Installs what it needs: the nightly toolchain's miri and rust-src components.
# `--features libm/force-soft-floats` keeps libm off its inline assembly, which Miri cannot
# interpret. Tests that sweep 2^32 values or draw 10^6 samples are too slow under Miri (about
# 10^5 times slower than a release build): the subset is chosen below, and the property
# tests shrink their sample counts with `cfg!(miri)`.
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

# The C and C++ code of dev-dependencies (criterion's `alloca`, the plots' freetype) is never
# run under Miri, but their build scripts still compile it for the target. No cross compiler is needed for that: a
# wrapper runs the host gcc without the target's -m32/-march flags, and Miri never links it.
tools=$(mktemp -d)
trap 'rm -rf "$tools"' EXIT
cat >"$tools/host-cc" <<'EOF'
#!/usr/bin/env bash
args=()
for a in "$@"; do case "$a" in -m32|-m64|-march=*|-mtune=*) ;; *) args+=("$a") ;; esac; done
exec gcc "${args[@]}"
EOF
sed 's/^exec gcc/exec g++/' "$tools/host-cc" >"$tools/host-cxx"
chmod +x "$tools/host-cc" "$tools/host-cxx"
export CC_s390x_unknown_linux_gnu="$tools/host-cc" CC_i686_unknown_linux_gnu="$tools/host-cc"
export CXX_s390x_unknown_linux_gnu="$tools/host-cxx" CXX_i686_unknown_linux_gnu="$tools/host-cxx"
# The plotting dev-dependency's fontconfig binding asks pkg-config for the target's library,
# which does not exist here; in dlopen mode it links nothing (and Miri never loads it).
export RUST_FONTCONFIG_DLOPEN=1

# The CI subset: the library's unit tests (less the two that sweep millions of values), the
# property tests (tests/properties_*.rs, which shrink their counts under Miri) and the
# regression tests. The other integration tests are statistical (χ² with 10⁶ samples, 2³²
# sweeps) and take hours under Miri; MIRI_FULL=1 runs everything.
# On the host: all of it. On s390x (big-endian) and i686 (32-bit usize), where what can
# differ is integer code (fixed point, radical inverses, scrambles, CDF tables), only the
# unit tests, the fixed-point, QMC and distribution properties and the regressions.
host_targets=(--lib --test regressions)
for file in tests/properties_*.rs; do
  name=$(basename "$file" .rs)
  host_targets+=(--test "$name")
done
cross_targets=(--lib --test regressions --test properties_fixed --test properties_qmc
  --test properties_distribution)
SKIP=(
  distribution::table::tests::reused_bits_equals_the_integer_quotient
  warp::disk::tests::polar_map_at_u_one_stays_inside_the_disk
)
SKIP=("${SKIP[@]/#/--skip=}")
FILTERS=()
# MIRI_QUICK=1 (what .ci/run uses, a few minutes per target, most of it building the
# dev-dependencies for the interpreter): the fixed-point, PCG32 and error unit tests and the
# regression tests, on s390x only: big-endian integer semantics are what only Miri checks
# here, while 32-bit targets run the golden vectors natively (wasm32 under Node, Cortex-M0
# and M4F under QEMU: .ci/targets.sh), and the library is `#![forbid(unsafe_code)]`.
miri_targets=(x86_64-unknown-linux-gnu s390x-unknown-linux-gnu i686-unknown-linux-gnu)
if [[ -n "${MIRI_QUICK:-}" ]]; then
  miri_targets=(s390x-unknown-linux-gnu)
  host_targets=(--lib --test regressions)
  cross_targets=(--lib --test regressions)
  SKIP=()
  FILTERS=(fixed:: rng:: error:: envmap cdf_inversion phong_sample_weight)
fi
if [[ -n "${MIRI_FULL:-}" ]]; then
  host_targets=(--lib --tests)
  cross_targets=(--lib --tests)
  SKIP=()
fi

features=(--all-features --features libm/force-soft-floats)
failed=()
for target in "${miri_targets[@]}"; do
  step "miri: $target"
  start=$SECONDS
  if [[ $target == x86_64-* ]]; then targets=("${host_targets[@]}"); else targets=("${cross_targets[@]}"); fi
  # --no-fail-fast: every test binary runs, so one failure does not hide the others.
  MIRIFLAGS="${MIRIFLAGS:-} -Zmiri-strict-provenance" \
    cargo +nightly miri test --no-fail-fast "${features[@]}" --target "$target" \
    "${targets[@]}" -- "${FILTERS[@]}" "${SKIP[@]}" || failed+=("$target")
  echo "miri on $target took $((SECONDS - start)) s"
done
if [[ ${#failed[@]} -gt 0 ]]; then
  echo "miri: tests failed on ${failed[*]}" >&2
  exit 1
fi
step "miri: done"
