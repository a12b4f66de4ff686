#!/usr/bin/env bash
# The GPU parity test (gpu/, issue #20): vzorek.wgsl on a real Vulkan driver against the Rust
# crate. On a machine without a GPU the driver is Mesa's lavapipe (llvmpipe), a Vulkan 1.3
# implementation on the CPU, from Debian's mesa-vulkan-drivers. No adapter is a failure, not a
# skip. Building wgpu, naga and naga_oil takes about 156 CPU-seconds on a fresh machine
# (5 min 49 s wall clock measured on a loaded 2-core machine); 40 s once built.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(mesa-vulkan-drivers libvulkan1 vulkan-tools)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
fi

# The Vulkan loader's WSI layers want a runtime directory even for compute.
if [[ -z "${XDG_RUNTIME_DIR:-}" || ! -d "${XDG_RUNTIME_DIR}" ]]; then
  XDG_RUNTIME_DIR="$(mktemp -d)"
  export XDG_RUNTIME_DIR
fi

if ! vulkaninfo --summary 2>/dev/null | grep -E "deviceName" ; then
  echo "gpu.sh: no Vulkan device (vulkaninfo --summary lists none)" >&2
  exit 1
fi

cd gpu
cargo test --locked
cargo run --locked -q --bin gpu-parity
