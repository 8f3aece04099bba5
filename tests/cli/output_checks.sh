# Sourced by rewrite_outputs.sh, bake_outputs.sh and apply_outputs.sh, which set shrt, data
# and validator: the glTF-Validator check every written file goes through.
# shellcheck shell=bash

# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_validator "$validator"
mkdir -p "$out/a" "$out/b"
failed=0 checked=0
variant_inputs=(scene.gltf embedded.gltf scene.glb)

# validate_variants COMMAND VARIANT...: `shrt COMMAND` on each of $variant_inputs (in
# $data) with each VARIANT (a string of options), to .gltf and .glb; each output must pass
# the validator with no errors, and two runs must give the same bytes.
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
        node "$validator/validate.js" "$out/a/$name" || failed=1
        checked=$((checked + 1))
      done
    done
  done
}
