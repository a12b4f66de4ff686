#!/usr/bin/env bash
# Cross-target check: the golden vectors (tests/golden/vectors.txt) must come out bit for bit
# the same on x86_64 (host test), wasm32 (Node) and Cortex-M4F / Cortex-M0 (QEMU). Installs
# what it needs as on a fresh machine (rust targets, QEMU without touching installed
# packages), builds everything, fails on the first mismatch, and prints the sizes.
#
#   bash .ci/targets.sh          # the check (about a minute on a warm cache)
#   bash .ci/targets.sh --long   # plus the same vectors under other code generation:
#                                # host with +fma / target-cpu=native (and a negative control
#                                # that forces FMA contraction and must fail), wasm with
#                                # simd128, Cortex-M at opt-level s and in the dev profile
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
export CARGO_TERM_COLOR=never
long=false
case "${1:-}" in
  --long) long=true ;;
  "") ;;
  *) echo "usage: $0 [--long]" >&2; exit 2 ;;
esac

step() { printf '\n==> %s\n' "$*"; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

step "rust targets"
rustup target add thumbv7em-none-eabihf thumbv6m-none-eabi wasm32-unknown-unknown

step "QEMU (qemu-system-arm with mps2-an386 and microbit)"
# Debian's qemu-system-arm package conflicts with an installed qemu-utils, so rather than
# installing it (and removing anything), unpack it into target/ and run it from there.
qemu_has_boards() {
  "$1" -machine help 2>/dev/null | grep -q '^mps2-an386' &&
    "$1" -machine help 2>/dev/null | grep -q '^microbit'
}
qemu=""
if command -v qemu-system-arm >/dev/null && qemu_has_boards qemu-system-arm; then
  qemu=$(command -v qemu-system-arm)
elif qemu_has_boards "$root/target/qemu/usr/bin/qemu-system-arm"; then
  qemu=$root/target/qemu/usr/bin/qemu-system-arm
else
  as_root apt-get update -qq
  as_root apt-get install -y --no-install-recommends \
    libfdt1 libcapstone4 libpmem1 librdmacm1 libibverbs1 libslirp0 libvdeplug2
  mkdir -p "$root/target/qemu-deb"
  (cd "$root/target/qemu-deb" && rm -f qemu-system-arm_*.deb && apt-get download qemu-system-arm)
  dpkg -x "$root"/target/qemu-deb/qemu-system-arm_*.deb "$root/target/qemu"
  qemu=$root/target/qemu/usr/bin/qemu-system-arm
  qemu_has_boards "$qemu" || { echo "unpacked QEMU lacks mps2-an386/microbit" >&2; exit 1; }
fi
"$qemu" --version | head -1
export PATH="$(dirname "$qemu"):$PATH"

step "tools: node, llvm-size, llvm-objdump"
node --version
node -e 'process.exit(Number(process.versions.node.split(".")[0]) >= 18 ? 0 : 1)' ||
  { echo "Node >= 18 is needed" >&2; exit 1; }
llvm_tool() { # <name>: from PATH, else from rustup's llvm-tools component
  if command -v "$1" >/dev/null; then
    command -v "$1"
  else
    rustup component add llvm-tools >&2
    echo "$(rustc --print sysroot)/lib/rustlib/$(rustc -vV | sed -n 's/^host: //p')/bin/$1"
  fi
}
size_tool=$(llvm_tool llvm-size)
objdump_tool=$(llvm_tool llvm-objdump)
# Fails if the binary contains a fused multiply-add (one rounding instead of two, so
# different bits from a target without it). <binary> <regex of fused mnemonics>
no_fused_multiply_add() {
  local count
  count=$("$objdump_tool" -d --no-show-raw-insn "$1" | grep -cE "$2" || true)
  echo "$(basename "$1"): $count fused multiply-add instructions"
  [ "$count" = 0 ]
}

step "formatting and lints of the crates outside the root workspace"
(cd examples/wasm && cargo fmt --check &&
  cargo clippy --release --target wasm32-unknown-unknown --all-features -- -D warnings)
(cd examples/cortex-m && cargo fmt --check &&
  for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
    cargo clippy --release --target "$target" --bins -- -D warnings
  done)

step "x86_64 (host): golden vectors"
cargo test --release -p vzorek-golden
if $long; then
  for flags in "fma:-C target-feature=+fma" "native:-C target-cpu=native"; do
    step "host with RUSTFLAGS='${flags#*:}'"
    dir=$root/target/golden-${flags%%:*}
    RUSTFLAGS="${flags#*:}" CARGO_TARGET_DIR="$dir" \
      cargo test --release -p vzorek-golden --test golden
    # The test binary just run (the newest golden-<hash> executable).
    test_binary=$(ls -t "$dir"/release/deps/golden-* | grep -v '\.d$' | head -1)
    no_fused_multiply_add "$test_binary" '\svfn?m(add|sub)'
  done
  step "negative control: with FMA contraction forced on, the host check must FAIL"
  # LLVM fuses a*b+c only when told to; Rust never does by default. Forcing it shows the
  # golden vectors would catch an FMA anywhere (the first difference is in chi2).
  if RUSTFLAGS="-C target-feature=+fma -C llvm-args=--fp-contract=fast" \
    CARGO_TARGET_DIR="$root/target/golden-contract" \
    cargo test --release -p vzorek-golden --test golden -- --exact \
    every_golden_value_matches_the_stored_bits >"$root/target/golden-contract.log" 2>&1; then
    echo "forced FMA contraction went unnoticed: the golden vectors lack teeth" >&2
    exit 1
  fi
  grep -m1 -o 'value #[0-9]* ([^)]*) is 0x[0-9a-f]*, but line [0-9]* stores [^ ]* 0x[0-9a-f]*' \
    "$root/target/golden-contract.log" || { echo "it failed for another reason" >&2; exit 1; }
fi

wasm_dir=$root/examples/wasm
mkdir -p "$root/target/targets"
build_wasm() { # <output name> <cargo target dir> <cargo args...>
  local name=$1 target_dir=$2
  shift 2
  (cd "$wasm_dir" && cargo build --release --target wasm32-unknown-unknown --target-dir "$target_dir" "$@")
  cp "$target_dir/wasm32-unknown-unknown/release/vzorek_wasm.wasm" "$root/target/targets/$name"
}

step "wasm32 (Node): golden vectors, and the C-ABI exports replayed from JS"
build_wasm vzorek_golden.wasm "$wasm_dir/target" --features golden
node "$wasm_dir/check-golden.mjs" "$root/target/targets/vzorek_golden.wasm"

# 12 KB: the streaming table build of issue #23 (exact integer prefix sums, a fast path and
# a clamp path, the guide written in the same pass) is 2.9 KB larger than the sequential f64
# build it replaced (8.2 KB → 11.2 KB for this module).
step "wasm32: the small module (Halton, Discrete1D, cosine hemisphere) within 12 KB"
build_wasm vzorek.wasm "$wasm_dir/target"
wasm_size=$(wc -c <"$root/target/targets/vzorek.wasm")
echo "vzorek.wasm: $wasm_size bytes"
[ "$wasm_size" -le 12288 ] || { echo "vzorek.wasm exceeds its 12 KB budget" >&2; exit 1; }
node -e '
  const m = new WebAssembly.Module(require("fs").readFileSync(process.argv[1]));
  const imports = WebAssembly.Module.imports(m);
  if (imports.length) { console.error("unexpected imports", imports); process.exit(1); }
' "$root/target/targets/vzorek.wasm"

step "wasm32: the JS env-map example"
build_wasm vzorek_envmap.wasm "$wasm_dir/target" --features envmap
node "$wasm_dir/envmap-example.mjs" "$root/target/targets/vzorek_envmap.wasm"
if $long; then
  step "wasm32 with simd128"
  RUSTFLAGS="-C target-feature=+simd128" \
    build_wasm vzorek_golden_simd128.wasm "$wasm_dir/target/simd128" --features golden
  node "$wasm_dir/check-golden.mjs" "$root/target/targets/vzorek_golden_simd128.wasm"
fi

step "Cortex-M4F (QEMU mps2-an386) and Cortex-M0 (QEMU microbit): golden vectors"
for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
  # The runner in examples/cortex-m/.cargo/config.toml starts QEMU; its exit status is the
  # check's. The timeout turns a hang (e.g. a HardFault loop) into a failure.
  (cd "$root/examples/cortex-m" &&
    timeout 600 cargo run --release --target "$target" --bin vzorek-cortex-m)
  # The microfacet part (GGX, rough conductor, spherical warps) in an image of its own: the
  # micro:bit's flash holds one part's code and table at a time.
  (cd "$root/examples/cortex-m" &&
    timeout 600 cargo run --release --target "$target" --bin vzorek-cortex-m --features microfacet-part)
done
if $long; then
  step "Cortex-M with other code generation: opt-level s (both), dev profile (M4F only)"
  for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
    (cd "$root/examples/cortex-m" && CARGO_PROFILE_RELEASE_OPT_LEVEL=s timeout 600 \
      cargo run --release --target "$target" --bin vzorek-cortex-m --target-dir target/opt-s)
  done
  # Without LTO and with debug assertions the image outgrows the micro:bit's 256 KiB.
  (cd "$root/examples/cortex-m" &&
    timeout 600 cargo run --target thumbv7em-none-eabihf --bin vzorek-cortex-m)
fi

step "Cortex-M: the minimal firmware (static Discrete1D + Halton + cosine hemisphere)"
for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
  (cd "$root/examples/cortex-m" && timeout 600 cargo run --release --target "$target" --bin minimal)
done

step "Cortex-M: a Discrete1D table in .rodata (Discrete1D::from_table over &'static [u32])"
for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
  (cd "$root/examples/cortex-m" && timeout 600 cargo run --release --target "$target" --bin table)
done

step "Cortex-M4F image: hardware single-precision FPU used, but no fused multiply-add"
m4_elf=$root/examples/cortex-m/target/thumbv7em-none-eabihf/release/vzorek-cortex-m
fpu_ops=$("$objdump_tool" -d --no-show-raw-insn "$m4_elf" | grep -cE '\sv(mul|add|sub|div|sqrt)\.f32' || true)
echo "single-precision FPU instructions: $fpu_ops"
[ "$fpu_ops" -gt 0 ]
no_fused_multiply_add "$m4_elf" '\svfn?m[as]'

step "sizes"
for module in vzorek vzorek_envmap vzorek_golden; do
  printf '%-44s %8s B\n' "wasm32 $module.wasm" "$(wc -c <"$root/target/targets/$module.wasm")"
done
section_size() { "$size_tool" -A "$1" | awk -v s="$2" '$1 == s { print $2 }'; }
for target in thumbv7em-none-eabihf thumbv6m-none-eabi; do
  for bin in vzorek-cortex-m minimal table; do
    elf=$root/examples/cortex-m/target/$target/release/$bin
    printf '%-44s %8s B (.rodata %s B)\n' "$target $bin .text" \
      "$(section_size "$elf" .text)" "$(section_size "$elf" .rodata)"
  done
done

step "all targets agree bit for bit"
