#!/usr/bin/env bash
# Every file `shrt rewrite` writes from the test scenes passes the Khronos glTF-Validator
# with no errors (the inputs have none) and is read by tinygltf as by shrt, and two runs
# give the same bytes.
# usage: rewrite_outputs.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR TINYGLTF_CHECK
set -euo pipefail
shrt=$1 data=$2 validator=$3 tinygltf_check=$4
# shellcheck source=output_checks.sh
. "$(dirname "$0")/output_checks.sh"
validate_variants rewrite "--to trs" "--to trs --shear split" "--to trs --shear drop" "--to matrix" "--extras --order zxz"

# A file with no matrices comes out with the same bytes, and one with matrices with every
# line the same but those of the nodes rewritten.
"$shrt" rewrite "$data/scene.gltf" -o "$out/split.gltf" --shear split
"$shrt" rewrite "$out/split.gltf" -o "$out/again.gltf"
cmp -s "$out/split.gltf" "$out/again.gltf" || { echo "a document without matrices changed"; failed=1; }
"$shrt" rewrite "$data/scene.gltf" -o "$out/trs.gltf" -q
"$tinygltf_check" "$out/split.gltf" "$out/trs.gltf" >/dev/null || failed=1
changed=$(diff "$data/scene.gltf" "$out/trs.gltf" | grep -c '^>' || true)
matrices=$(grep -c '"matrix"' "$data/scene.gltf" || true)
kept=$(grep -c '"matrix"' "$out/trs.gltf" || true)
if [ "$changed" -gt $((3 * (matrices - kept))) ]; then
  echo "rewrite changed $changed lines for $((matrices - kept)) matrices"; failed=1
fi

# --in-place replaces the file atomically and leaves its external files alone; -o naming
# the same file through a symlink is refused.
mkdir -p "$out/inplace"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/inplace/"
"$shrt" rewrite --in-place "$out/inplace/scene.gltf" --shear split -q
cmp -s "$out/inplace/scene.bin" "$data/scene.bin" || { echo "--in-place touched scene.bin"; failed=1; }
check_gltf "$out/inplace/scene.gltf" || failed=1
ls -a "$out/inplace" | grep -q shrt- && { echo "--in-place left a temporary file"; failed=1; }
ln -s scene.gltf "$out/inplace/link.gltf"
if "$shrt" rewrite "$out/inplace/scene.gltf" -o "$out/inplace/link.gltf" 2>/dev/null; then
  echo "-o through a symlink to the input was not refused"; failed=1
fi

echo "$checked outputs checked"
exit $failed
