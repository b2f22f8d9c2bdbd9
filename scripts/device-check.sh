#!/usr/bin/env bash
# On a GPU machine (after scripts/device-prepare.sh here, carrying .device): the GPU tests and
# the benches, GPU against CPU in the same run, into one result file, in about 5 minutes.
set -uo pipefail
cd "$(dirname "$0")/.."
out=${OUT:-/tmp}/device-check.txt
: >"$out"
say() { echo "== $*" | tee -a "$out"; }
for f in .device/gl/*.deb; do [ -f "$f" ] && dpkg -x "$f" /; done
ldconfig 2>/dev/null || true
icd=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
[ -f "$icd" ] && export VK_DRIVER_FILES=$icd
export SPINDRIFT_REQUIRE_GPU=1
say "machine"
{ date -u; nproc; nvidia-smi -L 2>&1; ldconfig -p | grep -i libvulkan; } >>"$out" 2>&1
say "GPU tests"
for t in .device/bin/test-*; do
  say "$t"
  timeout 240 "$t" --show-output >>"$out" 2>&1
  echo "exit $?" >>"$out"
done
bench() {
  say "bench $*"
  timeout 150 .device/bin/spindrift bench "$@" >>"$out" 2>&1
  echo "exit $?" >>"$out"
}
# The standard cases on both backends (the CPU on all the machine's cores), then the 3-D case
# re-resolved to 0.77 M and 2.2 M particles on the GPU (dp 0.01 → 0.005, 0.0035).
bench --2d --backend gpu
bench --2d --backend cpu
bench --backend gpu
bench --backend cpu
bench --backend gpu --dp 0.005 --steps 30 --warmup 3
bench --backend gpu --dp 0.0035 --steps 20 --warmup 3
say "done"
