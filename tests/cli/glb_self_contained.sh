#!/usr/bin/env bash
# A .glb that rewrite, bake and apply write is self-contained (CLI.md): an external PNG and
# a data-URI image go into its BIN chunk with their bytes unchanged, nothing is written
# beside it, the depfile still names the image read, and the result passes the Khronos
# glTF-Validator with no errors.
# usage: glb_self_contained.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR
set -euo pipefail
shrt=$1 data=$2 validator=$3
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_validator "$validator"
bytes="node $(dirname "${BASH_SOURCE[0]}")/gltf_bytes.js"
failed=0 checked=0
mkdir -p "$out/in"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$data/embedded.gltf" "$out/in/"

# check_glb NAME.glb IMAGE_FILE: NAME.glb's image 0 has IMAGE_FILE's bytes, the file
# validates, and its folder holds nothing else.
check_glb() {
  local glb=$1 image=$2
  $bytes image "$glb" 0 > "$out/image"
  cmp -s "$out/image" "$image" || { echo "$glb: image 0 is not the input's image"; failed=1; }
  node "$validator/validate.js" "$glb" || failed=1
  local beside
  beside=$(ls -A "$(dirname "$glb")")
  [ "$beside" = "$(basename "$glb")" ] || { echo "$glb: written beside it: $beside"; failed=1; }
  checked=$((checked + 1))
}

$bytes image "$out/in/embedded.gltf" 0 > "$out/embedded.png"
for input in scene embedded; do
  image="$data/checker tex.png"
  [ $input = embedded ] && image=$out/embedded.png
  for command in "rewrite --shear split" "bake" "apply --preset z-up-to-y-up" "apply --scale 2 --bake"; do
    name=$input-$(echo "$command" | tr -dc 'a-z0-9')
    mkdir -p "$out/$name"
    # shellcheck disable=SC2086
    "$shrt" $command "$out/in/$input.gltf" -o "$out/$name/out.glb" -q || { echo "$name: exit $?"; failed=1; continue; }
    check_glb "$out/$name/out.glb" "$image"
  done
done

# -o OUT.glb in the working directory: nothing copied there either.
mkdir -p "$out/cwd"
(cd "$out/cwd" && "$shrt" rewrite ../in/scene.gltf -o out.glb -q)
check_glb "$out/cwd/out.glb" "$data/checker tex.png"

# The depfile names the image read (make's escape of the space).
mkdir -p "$out/dep"
"$shrt" rewrite "$out/in/scene.gltf" -o "$out/dep/out.glb" --depfile "$out/depfile.d" -q
grep -qF 'checker\ tex.png' "$out/depfile.d" || { echo "the depfile lacks the image: $(cat "$out/depfile.d")"; failed=1; }

# A GLB whose image has a uri is made self-contained too.
mkdir -p "$out/glb-in" "$out/glb-out"
cp "$data/scene.glb" "$data/checker tex.png" "$out/glb-in/"
"$shrt" rewrite "$out/glb-in/scene.glb" -o "$out/glb-out/out.glb" -q
check_glb "$out/glb-out/out.glb" "$data/checker tex.png"

# .gltf output still copies its external files beside it.
mkdir -p "$out/gltf-out"
"$shrt" rewrite "$out/in/scene.gltf" -o "$out/gltf-out/out.gltf" -q
cmp -s "$out/gltf-out/checker tex.png" "$data/checker tex.png" || { echo ".gltf output: image not copied"; failed=1; }

# An image outside the asset's folder is refused by name, and nothing is written.
mkdir -p "$out/sub" "$out/refused"
sed 's/"checker%20tex.png"/"..\/in\/checker%20tex.png"/' "$out/in/scene.gltf" > "$out/sub/outside.gltf"
cp "$data/scene.bin" "$out/sub/"
set +e
"$shrt" rewrite "$out/sub/outside.gltf" -o "$out/refused/out.glb" -q 2> "$out/err"
status=$?
set -e
want="shrt: error: $out/sub/outside.gltf: images[0]: URI '../in/checker%20tex.png' leaves the asset's folder (use --allow-external-uris to follow it)"
[ $status -eq 3 ] || { echo "image outside the folder: exit $status, expected 3"; failed=1; }
[ "$(cat "$out/err")" = "$want" ] || { echo "image outside the folder: $(cat "$out/err")"; failed=1; }
[ -z "$(ls -A "$out/refused")" ] || { echo "image outside the folder: output written"; failed=1; }
"$shrt" rewrite "$out/sub/outside.gltf" -o "$out/refused/out.glb" --allow-external-uris -q
check_glb "$out/refused/out.glb" "$data/checker tex.png"

echo "$checked self-contained GLBs checked"
exit $failed
