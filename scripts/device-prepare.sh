#!/usr/bin/env bash
# Prepares, on a machine with the Rust toolchain, what the GPU machine runs: that machine has
# no toolchain and no network, so the program and the GPU crate's test binaries are built here,
# stripped, into .device/bin, with the Vulkan loader's package in .device/gl (.device is
# ignored by git and carried to the device). Then, on the device:
#   bash scripts/device-check.sh        (carrying .device; it writes $OUT/device-check.txt)
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf .device
mkdir -p .device/bin .device/gl
cargo build --release -p spindrift
cargo test --release -p gpu --no-run --message-format=json 2>/dev/null \
  | python3 -c '
import json, sys
for line in sys.stdin:
    try:
        m = json.loads(line)
    except ValueError:
        continue
    if m.get("reason") == "compiler-artifact" and m.get("executable") and m["profile"]["test"]:
        print(m["target"]["name"], m["executable"])
' | while read -r name exe; do
  cp "$exe" ".device/bin/test-$name"
done
cp target/release/spindrift .device/bin/spindrift
strip .device/bin/*
# The Vulkan loader (the GPU machine has the NVIDIA driver's ICD but may lack libvulkan).
if command -v apt-get >/dev/null; then
  o='-oAPT::Architecture=amd64 -oAPT::Architectures=amd64 -oDir::State::Lists=/tmp/amd64-lists'
  mkdir -p /tmp/amd64-lists/partial
  apt-get $o update -qq >/dev/null 2>&1 || true
  (cd .device/gl && apt-get $o download libvulkan1 >/dev/null 2>&1) || echo "no libvulkan1 package: the device must have its own loader"
fi
du -sh .device
ls -la .device/bin .device/gl
