#!/usr/bin/env bash
# The committed scenes are exactly what make_test_scenes writes now.
# usage: check_generated.sh MAKE_TEST_SCENES TESTS_DATA_DIR DEMO_DATA_DIR
set -euo pipefail
gen=$1 tests_data=$2 demo_data=$3
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
"$gen" "$out"
status=0
for f in "$out"/*; do
  name=$(basename "$f")
  cmp -s "$f" "$tests_data/$name" || { echo "tests/data/$name differs from make_test_scenes' output"; status=1; }
done
for name in scene.gltf scene.glb scene.bin "checker tex.png" bake.gltf animations.gltf; do
  cmp -s "$out/$name" "$demo_data/$name" || { echo "data/$name differs from make_test_scenes' output"; status=1; }
done
[ $status -eq 0 ] && echo "generated scenes match the committed ones"
exit $status
