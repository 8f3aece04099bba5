#!/usr/bin/env bash
# shrt on the animated and skinned glTF files of assimp's test models (Debian's
# assimp-testmodels, which .ci/deps installs): each command's output is compared with the
# expected one in tests/cli/assimp_models/, the files named relative to the models' folder.
# usage: assimp_models.sh SHRT EXPECTED_DIR
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") expected=$(cd "$2" && pwd)
models=/usr/share/assimp/models/glTF2
if [ ! -d "$models/simple_skin" ]; then
  echo "assimp's test models are not installed: run .ci/deps (Debian package assimp-testmodels)"
  exit 1
fi
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$models"
skin=simple_skin/simple_skin.gltf morph=glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf
failed=0
check() {  # NAME ARGS...: the output and exit status of `shrt ARGS...` against NAME
  local name=$1 status=0
  shift
  "$shrt" "$@" >"$out/$name" 2>&1 || status=$?
  echo "exit $status" >>"$out/$name"
  diff -u "$expected/$name" "$out/$name" || { echo "$name: differs (shrt $*)"; failed=1; }
}
check skin-keys.txt inspect --animations --keys "$skin"
check skin-joints.txt inspect --skins "$skin"
check channels.json inspect --animations --format json "$skin" "$morph"
check morph-keys.csv inspect --animations --keys --format csv "$morph"
check lint.txt lint --fail-on info "$skin" "$morph"
[ $failed = 0 ] && echo "inspect --animations, --skins and lint give the expected outputs on assimp's test models"
exit $failed
