#!/usr/bin/env bash
# The browser playground (examples/web): builds the page (its wasm module and static files),
# computes the native reference values, and runs the headless test: Debian's chromium
# driven by puppeteer-core from npm (pinned in examples/web/package-lock.json; it downloads
# no browser), against the built page on a loopback server. 55 s on a warm cache, 137 s cold.
#
#   bash .ci/web.sh                          # screenshots to target/web-screenshots
#   WEB_SCREENSHOTS=docs bash .ci/web.sh     # refresh the README's docs/web-*.png
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)

missing=()
command -v chromium >/dev/null 2>&1 || missing+=(chromium)
command -v node >/dev/null 2>&1 || missing+=(nodejs)
command -v npm >/dev/null 2>&1 || missing+=(npm)
command -v wasm-opt >/dev/null 2>&1 || missing+=(binaryen)
if ((${#missing[@]})); then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" fonts-dejavu-core
fi
chromium --version 2>/dev/null | head -1 || true
node --version

bash examples/web/build.sh
# The module's host-side unit tests (FFT, integrals, warp densities; they share the
# module's statics, so one thread).
(cd examples/web/wasm && cargo test --release --locked -- --test-threads=1)
mkdir -p target
(cd examples/web/wasm && cargo run --release --locked --quiet --example reference) > target/web-reference.json
cat target/web-reference.json
(cd examples/web && npm ci --no-audit --no-fund)

shots="${WEB_SCREENSHOTS:-target/web-screenshots}"
node examples/web/test/test.mjs --halton target/web-reference.json --screenshots "$shots"
echo "web: $(($(date +%s) - start)) s in all"
