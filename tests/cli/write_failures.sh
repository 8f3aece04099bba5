#!/usr/bin/env bash
# A write that fails midway (the file system fills up during it) leaves the target and the
# input as they were and no temporary file, for rewrite and bake, with -o and --in-place,
# and exits 4. The small file system is a tmpfs mounted in a private mount namespace
# (unshare), so nothing outside this test sees it. Exits 77 (skipped) where no such
# namespace may be made, as in a container that does not permit user namespaces.
# usage: write_failures.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$1 data=$2
if [ "${SHRT_IN_NAMESPACE:-}" != 1 ]; then
  if ! refused=$(unshare --mount --map-root-user true 2>&1); then
    echo "skipped: no private mount namespace here (${refused:-unshare failed})"
    exit 77
  fi
  exec unshare --mount --map-root-user env SHRT_IN_NAMESPACE=1 bash "$0" "$@"
fi
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
small=$out/small
mkdir -p "$small"
mount -t tmpfs -o size=128k tmpfs "$small"
trap 'umount "$small"; rm -rf "$out"' EXIT
failed=0 checked=0

# check NAME WANT_STDERR COMMAND...: run in the small file system, with INPUT and, when
# given, an older TARGET in it, and the rest of it filled but for 4 KiB (one page), so that the
# output's first bytes are written and the rest fail.
check() {
  local name=$1 want=$2 input=$3 target=$4
  shift 4
  rm -rf "${small:?}"/* "$small"/.[!.]* 2>/dev/null || true
  cp "$data/$input" "$small/$input"
  [ -n "$target" ] && printf 'previous output\n' > "$small/$target"
  local avail
  avail=$(df --output=avail -B1 "$small" | tail -1)
  head -c $((avail - 4096)) /dev/zero > "$small/filler"
  local before
  before=$(cd "$small" && ls -A | sort | tr '\n' ' ')
  local status=0
  (cd "$small" && "$shrt" "$@") 2>"$out/err" >/dev/null || status=$?
  checked=$((checked + 1))
  local problems=()
  [ "$status" = 4 ] || problems+=("exit $status, expected 4")
  [ "$(cat "$out/err")" = "$want" ] || problems+=("stderr: $(cat "$out/err")")
  cmp -s "$data/$input" "$small/$input" || problems+=("the input changed")
  if [ -n "$target" ] && [ "$(head -c 100 "$small/$target" | tr -d '\0')" != "previous output" ]; then
    problems+=("the target changed")
  fi
  local after
  after=$(cd "$small" && ls -A | sort | tr '\n' ' ')
  [ "$before" = "$after" ] || problems+=("files before: $before; after: $after")
  if [ ${#problems[@]} -gt 0 ]; then
    echo "FAIL $name: ${problems[*]}"
    failed=$((failed + 1))
  fi
}

nospace="write failed: No space left on device"
check rewrite-o "shrt: error: out.gltf: $nospace" bake.gltf out.gltf rewrite bake.gltf -o out.gltf -q
check rewrite-new "shrt: error: new.gltf: $nospace" bake.gltf "" rewrite bake.gltf -o new.gltf -q
check rewrite-in-place "shrt: error: bake.gltf: $nospace" bake.gltf "" rewrite bake.gltf --in-place --to matrix -q
check rewrite-glb "shrt: error: out.glb: $nospace" bake.gltf out.glb rewrite bake.gltf -o out.glb -q
# A GLB as .gltf is two files, out.bin then out.gltf: neither may appear.
check bake-gltf-from-glb "shrt: error: out.gltf: $nospace" scene.glb out.gltf bake scene.glb -o out.gltf -q
check bake-o "shrt: error: out.gltf: $nospace" bake.gltf out.gltf bake bake.gltf -o out.gltf -q
check bake-glb "shrt: error: out.glb: $nospace" bake.gltf out.glb bake bake.gltf -o out.glb -q
check bake-in-place "shrt: error: bake.gltf: $nospace" bake.gltf "" bake bake.gltf --in-place -q

echo "$((checked - failed)) passed, $failed failed"
[ $failed -eq 0 ]
