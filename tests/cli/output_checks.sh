# Sourced by rewrite_outputs.sh and apply_outputs.sh, which set shrt, data and validator:
# the glTF-Validator check every written file goes through.

if [ ! -d "$validator/node_modules/gltf-validator" ]; then
  echo "glTF-Validator is not installed: run 'npm ci --prefix $validator' (.ci/test does)"
  exit 1
fi
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mkdir -p "$out/a" "$out/b"
failed=0 checked=0

# validate_variants COMMAND VARIANT...: `shrt COMMAND` on each test scene with each
# VARIANT (a string of options), to .gltf and .glb; each output must pass the validator
# with no errors, and two runs must give the same bytes.
validate_variants() {
  local command=$1 input v ext name
  shift
  for input in scene.gltf embedded.gltf scene.glb; do
    for v in "$@"; do
      for ext in gltf glb; do
        name="${input%.*}-$(echo "$v" | tr -dc 'a-z0-9')-${input##*.}.$ext"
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
