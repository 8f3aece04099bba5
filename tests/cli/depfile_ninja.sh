#!/usr/bin/env bash
# --depfile under Ninja: a rewrite, bake or apply step reruns when the asset's external
# buffer or image changes, and only the steps that read it.
# usage: depfile_ninja.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$(realpath "$1") data=$2
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
mkdir -p "$out/a" "$out/b"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/a/"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/b/"
cat >"$out/build.ninja" <<NINJA
rule rewrite
  command = "$shrt" rewrite \$in -o \$out --depfile \$out.d -q
  depfile = \$out.d
  deps = gcc
  description = rewrite \$out
rule bake
  command = "$shrt" bake \$in -o \$out --depfile \$out.d -q
  depfile = \$out.d
  deps = gcc
  description = bake \$out
rule apply
  command = "$shrt" apply \$in -o \$out --preset z-up-to-y-up --depfile \$out.d -q
  depfile = \$out.d
  deps = gcc
  description = apply \$out
build out/a.gltf: rewrite a/scene.gltf
build out/b.gltf: rewrite b/scene.gltf
build out/a-baked.glb: bake a/scene.gltf
build out/b-applied.glb: apply b/scene.gltf
NINJA
steps() {
  (cd "$out" && ninja >ninja.log) || { cat "$out/ninja.log"; return 1; }
  { grep -oE '(rewrite|bake|apply) out/[^ ]+' "$out/ninja.log" || true; } | sort | tr '\n' ' '
}
failed=0
check() {
  local got
  got=$(steps)
  [ "$got" = "$2" ] || { echo "$1: ran '$got', expected '$2'"; failed=1; }
}
mkdir -p "$out/out"
check "first build" "apply out/b-applied.glb bake out/a-baked.glb rewrite out/a.gltf rewrite out/b.gltf "
check "nothing changed" ""
sleep 1  # a newer modification time on file systems with one-second resolution
touch "$out/a/scene.bin"
check "a's buffer touched" "bake out/a-baked.glb rewrite out/a.gltf "
touch "$out/b/checker tex.png"
check "b's image touched" "apply out/b-applied.glb rewrite out/b.gltf "
if [ $failed -eq 0 ]; then echo "ninja reran exactly the steps whose inputs changed"; fi
exit $failed
