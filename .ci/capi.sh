#!/usr/bin/env bash
# The C ABI (capi/): header, libraries, C11 and C++17 tests, valgrind, install layout
# (pkg-config, CMake) and a Cortex-M4F firmware under QEMU. Installs what it needs as on a
# fresh machine. About two minutes warm.
#
#   bash .ci/capi.sh               # the checks
#   bash .ci/capi.sh --regenerate  # rewrite capi/include/vzorek.h with cbindgen, then check
#   bash .ci/capi.sh --bench       # also: callgrind instructions per next_2d, C vs Rust
#
# The shipped libraries are built with the `capi` profile (panic = "abort", fat LTO):
# target/capi/libvzorek_c.{a,so}; the plain release build (target/release/, panic = unwind,
# as the workspace's tests need) is tested too. A panic cannot unwind into C either way:
# Rust aborts at an `extern "C"` boundary.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
export CARGO_TERM_COLOR=never
regenerate=false
bench=false
for arg in "$@"; do
  case "$arg" in
    --regenerate) regenerate=true ;;
    --bench) bench=true ;;
    *) echo "usage: $0 [--regenerate] [--bench]" >&2; exit 2 ;;
  esac
done

step() { printf '\n==> %s\n' "$*"; }
as_root() { if [ "$(id -u)" = 0 ]; then "$@"; else sudo "$@"; fi; }

step "system packages: cbindgen, cmake, valgrind, pkg-config, gcc-arm-none-eabi"
packages=(cbindgen cmake valgrind pkg-config gcc-arm-none-eabi gcc g++)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y --no-install-recommends "${missing[@]}"
fi
rustup target add thumbv7em-none-eabihf
cbindgen --version

header=capi/include/vzorek.h
step "header: $header from cbindgen (CI fails if the committed one differs)"
generated=target/capi-header/vzorek.h
mkdir -p target/capi-header
cbindgen --quiet --config capi/cbindgen.toml --crate vzorek-capi --output "$generated"
if $regenerate; then
  cp "$generated" "$header"
  echo "rewrote $header"
fi
if ! diff -u "$header" "$generated"; then
  echo "$header is stale: run bash .ci/capi.sh --regenerate and commit it" >&2
  exit 1
fi

step "libraries: capi profile (shipped), release profile, thumbv7em-none-eabihf staticlib"
cargo build -p vzorek-capi --profile capi
cargo build -p vzorek-capi --release
cargo rustc -p vzorek-capi --profile capi --target thumbv7em-none-eabihf --crate-type staticlib
ls -l target/capi/libvzorek_c.a target/capi/libvzorek_c.so target/release/libvzorek_c.so \
  target/thumbv7em-none-eabihf/capi/libvzorek_c.a

step "exports: the shared library exports vzorek_* and nothing else"
others=$(nm -D --defined-only target/capi/libvzorek_c.so | awk '{print $3}' | grep -v '^vzorek_' || true)
[ -z "$others" ] || { echo "unexpected exports: $others" >&2; exit 1; }
nm -D --defined-only target/capi/libvzorek_c.so | grep -c ' vzorek_' | sed 's/$/ functions exported/'

T=capi/tests
O=target/capi-tests
mkdir -p "$O"
CFLAGS=(-std=c11 -Wall -Wextra -Werror -pedantic -O2 -ffp-contract=off -Icapi/include -I"$T")
CXXFLAGS=(-std=c++17 -Wall -Wextra -Werror -pedantic -O2 -ffp-contract=off -Icapi/include -I"$T")

step "the headers alone: vzorek.h as C11 and C++17, vzorek.hpp as C++17, no warnings"
printf '#include "vzorek.h"\nint main(void) { return vzorek_to_f32(0) != 0.0f; }\n' >"$O/header.c"
cc "${CFLAGS[@]}" -c "$O/header.c" -o "$O/header_c.o"
c++ "${CXXFLAGS[@]}" -x c++ -c "$O/header.c" -o "$O/header_cpp.o"
printf '#include "vzorek.hpp"\nint main() { return vzorek::to_f32(0) != 0.0f; }\n' >"$O/header.cpp"
c++ "${CXXFLAGS[@]}" -c "$O/header.cpp" -o "$O/header_hpp.o"

vectors=tests/golden/vectors.txt
cc -std=c11 -Wall -Wextra -Werror -pedantic -O2 -c "$T/no_malloc.c" -o "$O/no_malloc.o"
c_sources=("$T/test_c.c" "$T/golden.c" "$T/errors.c" "$T/tables.c")
cpp_sources=(-x c++ "$T/golden.c" "$T/errors.c" "$T/tables.c" "$T/test_cpp.cpp" -x none)
for profile in capi release; do
  lib=$root/target/$profile
  step "C11 and C++17 tests against target/$profile: static and shared, allocation forbidden"
  cc "${CFLAGS[@]}" "${c_sources[@]}" "$O/no_malloc.o" "$lib/libvzorek_c.a" -lm -o "$O/test_c_static_$profile"
  cc "${CFLAGS[@]}" "${c_sources[@]}" "$O/no_malloc.o" -L"$lib" -lvzorek_c -Wl,-rpath,"$lib" -lm \
    -o "$O/test_c_shared_$profile"
  c++ "${CXXFLAGS[@]}" "${cpp_sources[@]}" "$O/no_malloc.o" "$lib/libvzorek_c.a" -lm -o "$O/test_cpp_static_$profile"
  c++ "${CXXFLAGS[@]}" "${cpp_sources[@]}" "$O/no_malloc.o" -L"$lib" -lvzorek_c -Wl,-rpath,"$lib" -lm \
    -o "$O/test_cpp_shared_$profile"
  for test in test_c_static test_c_shared test_cpp_static test_cpp_shared; do
    echo "-- $test ($profile)"
    "$O/${test}_$profile" "$vectors"
  done
done
# Through a file: `grep -q` stops reading at the match, and ldd writing on into the closed
# pipe would fail the pipeline (SIGPIPE under pipefail).
ldd "$O/test_c_shared_capi" >"$O/ldd.txt"
grep -q "$root/target/capi/libvzorek_c.so" "$O/ldd.txt"

step "negative controls: the golden check fails on one changed bit, the interposer on an allocation"
# The second sampler.sobol value with its lowest bit flipped.
line=$(grep -n '^sampler\.sobol 0x' "$vectors" | sed -n 2p | cut -d: -f1)
value=$(sed -n "${line}p" "$vectors" | cut -d' ' -f2)
flipped=$(printf '0x%08x' $((value ^ 1)))
sed "${line}s/ $value\$/ $flipped/" "$vectors" >"$O/vectors-one-bit-off.txt"
if cmp -s "$vectors" "$O/vectors-one-bit-off.txt"; then echo "no bit was flipped" >&2; exit 1; fi
if "$O/test_c_static_capi" "$O/vectors-one-bit-off.txt" >"$O/negative.log" 2>&1; then
  echo "a changed golden bit went unnoticed" >&2
  exit 1
fi
grep -m1 'values differ' "$O/negative.log"
for test in test_c_static_capi test_c_shared_capi; do
  status=0
  "$O/$test" "$vectors" --negative-control >"$O/negative.log" 2>&1 || status=$?
  [ "$status" = 70 ] || { echo "$test: an allocation inside the guard went unnoticed" >&2; exit 1; }
  grep -m1 'no_malloc' "$O/negative.log"
done

step "valgrind memcheck: the C test (static and shared) and the C++ test, with glibc's malloc"
cc "${CFLAGS[@]}" -g "${c_sources[@]}" "$T/alloc_guard_none.c" target/capi/libvzorek_c.a -lm -o "$O/memcheck_c_static"
cc "${CFLAGS[@]}" -g "${c_sources[@]}" "$T/alloc_guard_none.c" -Ltarget/capi -lvzorek_c \
  -Wl,-rpath,"$root/target/capi" -lm -o "$O/memcheck_c_shared"
cc -std=c11 -c "$T/alloc_guard_none.c" -o "$O/alloc_guard_none.o"
c++ "${CXXFLAGS[@]}" -g "${cpp_sources[@]}" "$O/alloc_guard_none.o" target/capi/libvzorek_c.a -lm \
  -o "$O/memcheck_cpp_static"
for test in memcheck_c_static memcheck_c_shared memcheck_cpp_static; do
  echo "-- $test"
  valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
    "$O/$test" "$vectors"
done

step "install layout: pkg-config (shared, --static) and CMake find_package(vzorek)"
prefix=$root/target/capi-install
rm -rf "$prefix"
VZOREK_LIB_DIR=target/capi bash capi/install.sh "$prefix"
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
pkg-config --modversion vzorek
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror -pedantic capi/examples/quickstart.c $(pkg-config --cflags --libs vzorek) \
  -Wl,-rpath,"$prefix/lib" -o "$O/quickstart_pc_shared"
# shellcheck disable=SC2046
cc -std=c11 -Wall -Wextra -Werror -pedantic -static-libgcc capi/examples/quickstart.c \
  $(pkg-config --cflags vzorek) "$prefix/lib/libvzorek_c.a" $(pkg-config --libs-only-l --static vzorek | sed 's/-lvzorek_c//') \
  -o "$O/quickstart_pc_static"
"$O/quickstart_pc_shared" >"$O/quickstart_shared.txt"
"$O/quickstart_pc_static" >"$O/quickstart_static.txt"
cmp "$O/quickstart_shared.txt" "$O/quickstart_static.txt"
cat "$O/quickstart_shared.txt"
rm -rf "$O/cmake-build"
cmake -S capi/examples/cmake -B "$O/cmake-build" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$O/cmake-build" >/dev/null
"$O/cmake-build/quickstart_cpp_shared" >"$O/cmake_shared.txt"
"$O/cmake-build/quickstart_cpp_static" >"$O/cmake_static.txt"
cmp "$O/cmake_shared.txt" "$O/cmake_static.txt"
cmp "$O/cmake_shared.txt" "$O/quickstart_shared.txt"
echo "CMake find_package(vzorek): both targets built and agree with the C quick start"

step "Cortex-M4F: C firmware linked with arm-none-eabi-gcc, run under QEMU mps2-an386"
qemu_has_board() { "$1" -machine help 2>/dev/null | grep -q '^mps2-an386'; }
qemu=""
if command -v qemu-system-arm >/dev/null && qemu_has_board qemu-system-arm; then
  qemu=$(command -v qemu-system-arm)
elif qemu_has_board "$root/target/qemu/usr/bin/qemu-system-arm"; then
  qemu=$root/target/qemu/usr/bin/qemu-system-arm
else
  # As .ci/targets.sh does: unpack Debian's qemu-system-arm into target/ (installing it
  # would conflict with an installed qemu-utils).
  as_root apt-get update -qq
  as_root apt-get install -y --no-install-recommends \
    libfdt1 libcapstone4 libpmem1 librdmacm1 libibverbs1 libslirp0 libvdeplug2
  mkdir -p "$root/target/qemu-deb"
  (cd "$root/target/qemu-deb" && rm -f qemu-system-arm_*.deb && apt-get download qemu-system-arm)
  dpkg -x "$root"/target/qemu-deb/qemu-system-arm_*.deb "$root/target/qemu"
  qemu=$root/target/qemu/usr/bin/qemu-system-arm
  qemu_has_board "$qemu" || { echo "unpacked QEMU lacks mps2-an386" >&2; exit 1; }
fi
F=capi/firmware
arm-none-eabi-gcc -std=c11 -Wall -Wextra -Werror -pedantic -O2 -ffp-contract=off \
  -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -ffreestanding -nostdlib -Icapi/include \
  -T "$F/link.ld" "$F/startup.c" "$F/firmware.c" target/thumbv7em-none-eabihf/capi/libvzorek_c.a -lgcc \
  -Wl,--gc-sections -Wl,-z,noexecstack -o "$O/firmware.elf"
arm-none-eabi-size "$O/firmware.elf"
rm -f "$O/firmware_m4.txt"
# Semihosting output into a file (QEMU would write it to its stderr); exit status 0 only
# when firmware_main returned 0.
timeout 120 "$qemu" -machine mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none \
  -chardev file,id=semihosting,path="$O/firmware_m4.txt" \
  -semihosting-config enable=on,target=native,chardev=semihosting -kernel "$O/firmware.elf"
cc "${CFLAGS[@]}" "$F/firmware.c" "$F/host.c" target/capi/libvzorek_c.a -lm -o "$O/firmware_host"
"$O/firmware_host" >"$O/firmware_host.txt"
diff "$O/firmware_host.txt" "$O/firmware_m4.txt"
echo "Cortex-M4F firmware: $(wc -l <"$O/firmware_m4.txt") values, identical to the host's"

if $bench; then
  step "speed: callgrind instructions per next_2d call, through C against the Rust call"
  bash capi/bench/run.sh
fi

step "C ABI: all checks passed"
