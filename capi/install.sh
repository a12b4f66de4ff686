#!/usr/bin/env bash
# Copies vzorek's C ABI into PREFIX the way `cmake --install` would lay it out:
#   PREFIX/include/vzorek.h, vzorek.hpp
#   PREFIX/lib/libvzorek_c.a, libvzorek_c.so
#   PREFIX/lib/pkgconfig/vzorek.pc
#   PREFIX/lib/cmake/vzorek/vzorekConfig.cmake, vzorekConfigVersion.cmake
# Builds the libraries first (cargo build -p vzorek-capi --profile capi: panic = "abort",
# LTO) unless VZOREK_LIB_DIR names a directory that already holds them.
#
#   bash capi/install.sh /usr/local
set -euo pipefail
prefix=${1:?usage: install.sh PREFIX}
root=$(cd "$(dirname "$0")/.." && pwd)
lib_dir=${VZOREK_LIB_DIR:-}
if [ -z "$lib_dir" ]; then
  (cd "$root" && cargo build -p vzorek-capi --profile capi)
  lib_dir=$root/target/capi
fi
install -d "$prefix/include" "$prefix/lib/pkgconfig" "$prefix/lib/cmake/vzorek"
install -m 644 "$root/capi/include/vzorek.h" "$root/capi/include/vzorek.hpp" "$prefix/include/"
install -m 644 "$lib_dir/libvzorek_c.a" "$prefix/lib/"
install -m 755 "$lib_dir/libvzorek_c.so" "$prefix/lib/"
install -m 644 "$root/capi/vzorek.pc" "$prefix/lib/pkgconfig/"
install -m 644 "$root/capi/cmake/vzorekConfig.cmake" "$root/capi/cmake/vzorekConfigVersion.cmake" \
  "$prefix/lib/cmake/vzorek/"
echo "installed vzorek's C ABI into $prefix"
