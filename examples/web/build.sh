#!/usr/bin/env bash
# Builds the playground into examples/web/dist: the wasm module (examples/web/wasm, release,
# wasm32-unknown-unknown) and the static files of www/, plus the Cornell box scene.
# Serve it with: python3 -m http.server -d examples/web/dist
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$here/../.."
rustup target add wasm32-unknown-unknown >/dev/null 2>&1 || true
(cd "$here/wasm" && cargo build --release --target wasm32-unknown-unknown --locked)
dist="$here/dist"
rm -rf "$dist"
mkdir -p "$dist"
cp "$here"/www/*.html "$here"/www/*.js "$here"/www/*.css "$dist/"
module="$here/wasm/target/wasm32-unknown-unknown/release/vzorek_web.wasm"
# Binaryen's wasm-opt (Debian's `binaryen`) shrinks the module by about 14 %; without it the
# page works the same with the larger module. The feature flags are those rustc enables for
# wasm32-unknown-unknown by default.
if command -v wasm-opt >/dev/null 2>&1; then
  wasm-opt -Oz --enable-bulk-memory --enable-sign-ext --enable-nontrapping-float-to-int \
    --enable-mutable-globals --enable-multivalue --enable-reference-types \
    "$module" -o "$dist/vzorek_web.wasm"
else
  echo "note: wasm-opt not found (apt-get install binaryen): the module is not post-optimised" >&2
  cp "$module" "$dist/"
fi
cp "$root/scenes/cornell-box.json" "$dist/"
# Transfer sizes: raw, and gzip -9 as a server would send them.
total=0; total_gz=0
for f in "$dist"/*; do
  size=$(stat -c %s "$f"); gz=$(gzip -9c "$f" | wc -c)
  total=$((total + size)); total_gz=$((total_gz + gz))
  printf '  %-20s %7d B  (gzip %6d B)\n' "$(basename "$f")" "$size" "$gz"
done
printf '  %-20s %7d B  (gzip %6d B)\n' "total" "$total" "$total_gz"
# The goals of issue #21: the module at most 150 KB, the page at most 400 KB in all (raw
# bytes, before any compression).
wasm_size=$(stat -c %s "$dist/vzorek_web.wasm")
# The budget holds for the optimised module (CI installs binaryen); a build without wasm-opt
# only warns.
if ((wasm_size > 150000 || total > 400000)); then
  if command -v wasm-opt >/dev/null 2>&1; then
    echo "error: over the size budget (wasm $wasm_size B of 150000, page $total B of 400000)" >&2
    exit 1
  fi
  echo "warning: over the size budget without wasm-opt (wasm $wasm_size B of 150000, page $total B of 400000)" >&2
fi
