#!/usr/bin/env bash
# Every file `shrt rewrite` writes from the test scenes passes the Khronos glTF-Validator
# with no errors (the inputs have none), and two runs give the same bytes.
# usage: rewrite_outputs.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR
set -euo pipefail
shrt=$1 data=$2 validator=$3
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_validator "$validator"
mkdir -p "$out/a" "$out/b"
failed=0 checked=0
variants=("--to trs" "--to trs --shear split" "--to trs --shear drop" "--to matrix" "--extras --order zxz")
for input in scene.gltf embedded.gltf scene.glb; do
  for v in "${variants[@]}"; do
    for ext in gltf glb; do
      name="${input%.*}-$(echo "$v" | tr -dc 'a-z')-${input##*.}.$ext"
      # shellcheck disable=SC2086
      "$shrt" rewrite "$data/$input" -o "$out/a/$name" $v -q 2>"$out/err" || { echo "$name: exit $?: $(cat "$out/err")"; failed=1; continue; } &&
      "$shrt" rewrite "$data/$input" -o "$out/b/$name" $v -q
      cmp -s "$out/a/$name" "$out/b/$name" || { echo "$name: two runs differ"; failed=1; }
      node "$validator/validate.js" "$out/a/$name" || failed=1
      checked=$((checked + 1))
    done
  done
done

# A file with no matrices comes out with the same JSON document (keys, order, values).
"$shrt" rewrite "$data/scene.gltf" -o "$out/split.gltf" --shear split
"$shrt" rewrite "$out/split.gltf" -o "$out/again.gltf"
node -e '
  const fs = require("fs");
  const [a, b] = process.argv.slice(1).map((f) => JSON.stringify(JSON.parse(fs.readFileSync(f, "utf8"))));
  if (a !== b) { console.log("a document without matrices changed"); process.exit(1); }
' "$out/split.gltf" "$out/again.gltf" || failed=1

# --in-place replaces the file atomically and leaves its external files alone; -o naming
# the same file through a symlink is refused.
mkdir -p "$out/inplace"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/inplace/"
"$shrt" rewrite --in-place "$out/inplace/scene.gltf" --shear split -q
cmp -s "$out/inplace/scene.bin" "$data/scene.bin" || { echo "--in-place touched scene.bin"; failed=1; }
node "$validator/validate.js" "$out/inplace/scene.gltf" || failed=1
ls "$out/inplace" | grep -q shrt- && { echo "--in-place left a temporary file"; failed=1; }
ln -s scene.gltf "$out/inplace/link.gltf"
if "$shrt" rewrite "$out/inplace/scene.gltf" -o "$out/inplace/link.gltf" 2>/dev/null; then
  echo "-o through a symlink to the input was not refused"; failed=1
fi

echo "$checked outputs checked"
exit $failed
