#!/usr/bin/env bash
# Every file `shrt bake` (and `shrt flatten`) writes from the test scenes passes the Khronos glTF-Validator with
# no errors (the inputs have none) and is read by tinygltf as by shrt, two runs give the
# same bytes, a bake leaves its input and the input's external files untouched, and a
# baked file bakes to itself.
# usage: bake_outputs.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR TINYGLTF_CHECK
set -euo pipefail
shrt=$1 data=$2 validator=$3 tinygltf_check=$4
# shellcheck source=output_checks.sh
source "$(dirname "${BASH_SOURCE[0]}")/output_checks.sh"
mkdir -p "$out/in"
cp "$data/bake.gltf" "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$data/embedded.gltf" \
  "$data/scene.glb" "$data/flatten-traps.gltf" "$out/in/"
sums=$(cd "$out/in" && sha256sum -- *)
data=$out/in variant_inputs=(bake.gltf scene.gltf embedded.gltf scene.glb)
validate_variants bake "" "--scene all" "--keep translation,rotation --nodes Root,Mid,Elsewhere"
# flatten as well: its matrices, split nodes, baked meshes and pruned indices.
data=$out/in variant_inputs=(flatten-traps.gltf scene.gltf)
validate_variants flatten "" "--prune" "--shear bake"
[ "$sums" = "$(cd "$out/in" && sha256sum -- *)" ] || { echo "a bake or flatten changed its input files"; failed=1; }

# Baking a baked file changes no vertex data: only the kept (animated) node has a
# transform left, and it draws nothing itself.
"$shrt" bake "$out/a/bake-gltf.gltf" -o "$out/again.gltf" -q
"$tinygltf_check" "$out/again.gltf" >/dev/null || failed=1
cmp -s "$out/a/bake-gltf.gltf" "$out/again.gltf" || { echo "a baked file changed when baked again"; failed=1; }

# --in-place on a copy with an external buffer: the document and its new buffer are
# replaced, no temporary file stays behind, and the result validates.
mkdir -p "$out/inplace"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/inplace/"
"$shrt" bake --in-place "$out/inplace/scene.gltf" -q
check_gltf "$out/inplace/scene.gltf" || failed=1
ls -a "$out/inplace" | grep -q shrt- && { echo "--in-place left a temporary file"; failed=1; }

echo "$checked outputs checked"
exit $failed
