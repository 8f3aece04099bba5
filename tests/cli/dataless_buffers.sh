#!/usr/bin/env bash
# Buffers without data (no uri, not a GLB's BIN chunk): a placeholder, and the fallback
# buffer of EXT_meshopt_compression that every `gltfpack -cc` output has. rewrite, bake and
# apply write such files to .glb and .gltf without reading them: the outputs pass the
# glTF-Validator where the input does, and the compressed data comes out byte for byte
# (rewrite and apply; bake refuses compressed geometry).
# usage: dataless_buffers.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR
set -euo pipefail
shrt=$1 data=$2 validator=$3
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
require_validator "$validator"
bytes="node $(dirname "${BASH_SOURCE[0]}")/gltf_bytes.js"
failed=0 checked=0

# placeholder.gltf: embedded.gltf with a 16-byte buffer without uri and a view of it that
# no accessor uses. meshopt.gltf: embedded.gltf with a fallback buffer, a compressed view
# of it, and the compressed data (10 bytes at 2 of a buffer of their own).
node -e '
  const fs = require("fs");
  const [from, to] = process.argv.slice(1);
  const placeholder = JSON.parse(fs.readFileSync(from, "utf8"));
  placeholder.buffers.push({byteLength: 16});
  placeholder.bufferViews.push({buffer: 1, byteLength: 16});
  fs.writeFileSync(to + "/placeholder.gltf", JSON.stringify(placeholder, null, 2));
  const meshopt = JSON.parse(fs.readFileSync(from, "utf8"));
  meshopt.extensionsUsed = ["EXT_meshopt_compression"];
  meshopt.buffers.push({byteLength: 48, extensions: {EXT_meshopt_compression: {fallback: true}}});
  meshopt.buffers.push({uri: "data:application/octet-stream;base64," +
                             Buffer.from("..compressed..").toString("base64"), byteLength: 14});
  meshopt.bufferViews.push({buffer: 1, byteLength: 48, byteStride: 12, extensions: {EXT_meshopt_compression:
      {buffer: 2, byteOffset: 2, byteLength: 10, byteStride: 12, count: 4, mode: "ATTRIBUTES"}}});
  fs.writeFileSync(to + "/meshopt.gltf", JSON.stringify(meshopt, null, 2));
' "$data/embedded.gltf" "$out"
view=$(node -p 'JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).bufferViews.length - 1' "$out/meshopt.gltf")
$bytes meshopt "$out/meshopt.gltf" "$view" > "$out/compressed"
[ "$(cat "$out/compressed")" = "compressed" ] || { echo "the test's own input is wrong"; exit 1; }

input_valid=0
node "$validator/validate.js" "$out/placeholder.gltf" > "$out/input-report" && input_valid=1
mkdir -p "$out/o"
for command in "rewrite --shear split" "bake" "apply --preset z-up-to-y-up" "apply --scale 2 --bake"; do
  for ext in glb gltf; do
    name=$(echo "$command" | tr -dc 'a-z0-9').$ext
    # shellcheck disable=SC2086
    "$shrt" $command "$out/placeholder.gltf" -o "$out/o/placeholder-$name" -q 2> "$out/err" ||
      { echo "placeholder-$name: exit $?: $(cat "$out/err")"; failed=1; }
    if [ $input_valid = 1 ]; then node "$validator/validate.js" "$out/o/placeholder-$name" || failed=1; fi
    checked=$((checked + 1))
    # bake refuses compressed geometry (its repacking of such a file: dataless_buffers_test).
    case $command in *bake*) continue ;; esac
    # shellcheck disable=SC2086
    "$shrt" $command "$out/meshopt.gltf" -o "$out/o/meshopt-$name" -q 2> "$out/err" ||
      { echo "meshopt-$name: exit $?: $(cat "$out/err")"; failed=1; continue; }
    $bytes meshopt "$out/o/meshopt-$name" "$view" > "$out/got" 2> "$out/err" || { cat "$out/err"; failed=1; }
    cmp -s "$out/got" "$out/compressed" || { echo "meshopt-$name: the compressed bytes changed"; failed=1; }
    # The compressed view stays a view of the fallback buffer, which stays without a uri.
    node -e '
      const doc = JSON.parse(process.argv[1]);
      const view = doc.bufferViews[Number(process.argv[2])], fallback = doc.buffers[view.buffer];
      if (fallback.uri !== undefined || !fallback.extensions.EXT_meshopt_compression.fallback ||
          fallback.byteLength !== 48 || view.byteLength !== 48)
        { console.log(process.argv[3] + ": the fallback buffer changed: " + JSON.stringify(fallback)); process.exit(1); }
    ' "$($bytes json "$out/o/meshopt-$name")" "$view" "meshopt-$name" || failed=1
    checked=$((checked + 1))
  done
done
# The GLB written keeps its JSON when written to GLB again (the fast path).
"$shrt" rewrite "$out/o/meshopt-rewriteshearsplit.glb" -o "$out/again.glb"
cmp -s "$out/again.glb" "$out/o/meshopt-rewriteshearsplit.glb" || { echo "a GLB with a fallback buffer changed"; failed=1; }

echo "$checked outputs checked (validated: $([ $input_valid = 1 ] && echo yes || echo "no, the input has errors: $(cat "$out/input-report")"))"
exit $failed
