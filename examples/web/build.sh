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
cp "$here/wasm/target/wasm32-unknown-unknown/release/vzorek_web.wasm" "$dist/"
cp "$root/scenes/cornell-box.json" "$dist/"
# Transfer sizes: raw, and gzip -9 as a server would send them.
total=0; total_gz=0
for f in "$dist"/*; do
  size=$(stat -c %s "$f"); gz=$(gzip -9c "$f" | wc -c)
  total=$((total + size)); total_gz=$((total_gz + gz))
  printf '  %-20s %7d B  (gzip %6d B)\n' "$(basename "$f")" "$size" "$gz"
done
printf '  %-20s %7d B  (gzip %6d B)\n' "total" "$total" "$total_gz"
