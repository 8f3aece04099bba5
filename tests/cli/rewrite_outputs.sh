#!/usr/bin/env bash
# Every file `shrt rewrite` writes from the test scenes passes the Khronos glTF-Validator
# with no errors (the inputs have none), and two runs give the same bytes.
# usage: rewrite_outputs.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR
set -euo pipefail
shrt=$1 data=$2 validator=$3
if [ ! -d "$validator/node_modules/gltf-validator" ]; then
  echo "glTF-Validator is not installed: run 'npm ci --prefix $validator' (.ci/test does)"
  exit 1
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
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
echo "$checked outputs checked"
exit $failed
