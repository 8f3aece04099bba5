# Sourced by rewrite_outputs.sh, bake_outputs.sh and apply_outputs.sh, which set shrt, data,
# validator and tinygltf_check: the checks every written glTF file goes through.
# shellcheck shell=bash

# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_validator "$validator"
mkdir -p "$out/a" "$out/b"
failed=0 checked=0
variant_inputs=(scene.gltf embedded.gltf scene.glb)

# check_gltf FILE: the Khronos glTF-Validator finds no error in it, and tinygltf, a loader
# independent of shrt's, reads every accessor's values as shrt does (tests/tools/
# tinygltf_check.cpp); each says what is wrong.
check_gltf() {
  local status=0
  node "$validator/validate.js" "$1" || status=1
  "$tinygltf_check" "$1" >/dev/null || status=1
  return $status
}

# validate_variants COMMAND VARIANT...: `shrt COMMAND` on each of $variant_inputs (in
# $data) with each VARIANT (a string of options), to .gltf and .glb; each output must pass
# check_gltf, and two runs must give the same bytes.
validate_variants() {
  local command=$1 input v ext name
  shift
  for input in "${variant_inputs[@]}"; do
    for v in "$@"; do
      for ext in gltf glb; do
        name="${input%.*}-${input##*.}$(echo "$v" | tr -dc 'a-z0-9').$ext"
        # shellcheck disable=SC2086
        "$shrt" "$command" "$data/$input" -o "$out/a/$name" $v -q 2>"$out/err" ||
          { echo "$name: exit $?: $(cat "$out/err")"; failed=1; continue; }
        # shellcheck disable=SC2086
        "$shrt" "$command" "$data/$input" -o "$out/b/$name" $v -q
        cmp -s "$out/a/$name" "$out/b/$name" || { echo "$name: two runs differ"; failed=1; }
        check_gltf "$out/a/$name" || failed=1
        checked=$((checked + 1))
      done
    done
  done
}
