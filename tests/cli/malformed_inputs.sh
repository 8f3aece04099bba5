#!/usr/bin/env bash
# Malformed inputs and what shrt says about them: each case is made here (no binary files
# are committed), run, and its exit status and standard error compared with the table
# below, byte for byte. Usage: malformed_inputs.sh SHRT
set -uo pipefail
shrt=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1

# --- making files ---------------------------------------------------------------------
# Little-endian 32-bit integer as bytes.
le32() {
  local v=$1
  printf "$(printf '\\x%02x\\x%02x\\x%02x\\x%02x' $((v & 255)) $(((v >> 8) & 255)) $(((v >> 16) & 255)) $(((v >> 24) & 255)))"
}
# glb FILE JSON [BIN]: a well-formed GLB (JSON padded with spaces, BIN with zeros).
glb() {
  local file=$1 json=$2 bin=${3-}
  while [ $(( ${#json} % 4 )) -ne 0 ]; do json+=" "; done
  local total=$((12 + 8 + ${#json}))
  [ -n "$bin" ] && total=$((total + 8 + ${#bin}))
  { printf 'glTF'; le32 2; le32 $total; le32 ${#json}; printf 'JSON'; printf '%s' "$json"
    if [ -n "$bin" ]; then le32 ${#bin}; printf 'BIN\0'; printf '%s' "$bin"; fi; } > "$file"
}
# with_length FILE: the header's total length set to the file's real size.
with_length() {
  local size
  size=$(stat -c %s "$1")
  { head -c 8 "$1"; le32 "$size"; tail -c +13 "$1"; } > "$1.tmp" && mv "$1.tmp" "$1"
}
# gltf FILE 'members': a glTF document {"asset":{"version":"2.0"}, members}.
gltf() { printf '{"asset":{"version":"2.0"}%s}\n' "${2:+,$2}" > "$1"; }

# A 36-byte buffer: three VEC3 float positions, as a data URI.
positions='data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA'
mesh='"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"translation":[1,0,0]}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}]'
view36='"bufferViews":[{"buffer":0,"byteLength":36}]'

# The base GLB: header 0..12, JSON chunk header 12..20 and its 56 bytes 20..76, BIN chunk
# header 76..84 and its 4 bytes 84..88. Cut at and between the boundaries, with the
# header's length as it was (a file cut short) and set to the cut size (chunks cut short).
glb base.glb '{"asset":{"version":"2.0"},"buffers":[{"byteLength":4}]}' 'abcd'
for n in 0 11 12 16 20 48 76 80 84 86; do head -c $n base.glb > cut-$n.glb; done
for n in 16 20 48 80 84 86; do cp cut-$n.glb cut-$n-fixed.glb; with_length cut-$n-fixed.glb; done
{ printf 'glTf'; tail -c +5 base.glb; } > bad-magic.glb
{ head -c 4 base.glb; le32 1; tail -c +9 base.glb; } > version-1.glb
{ head -c 12 base.glb; le32 4096; tail -c +17 base.glb; } > json-past-end.glb
{ head -c 76 base.glb; le32 400; tail -c +81 base.glb; } > bin-past-end.glb
{ head -c 76 base.glb; le32 4; printf 'JSON'; printf 'abcd'; } > two-json.glb
{ head -c 16 base.glb; printf 'BIN\0'; tail -c +21 base.glb; } > bin-first.glb
glb no-bin.glb '{"asset":{"version":"2.0"},"buffers":[{"byteLength":4}],"bufferViews":[{"buffer":0,"byteLength":4}],"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"SCALAR"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}]}'
glb bin-short.glb '{"asset":{"version":"2.0"},"buffers":[{"byteLength":8}],"bufferViews":[{"buffer":0,"byteLength":8}],"accessors":[{"bufferView":0,"componentType":5126,"count":2,"type":"SCALAR"}],"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],"nodes":[{"mesh":0}]}' 'abcd'

printf '{"asset":{"version":"2.0"},"nodes":[{"name":"a"}' > truncated-json.gltf
printf '{"asset":{"version":"2.0"},"nodes":[{"name":"a",}]}' > trailing-comma.gltf
printf '[1,2,3]' > array.gltf
printf '{"asset":{"version":"1.0"}}' > version-1.gltf
printf '{"nodes":[]}' > no-asset.gltf
printf '\xff\xfe{\0"\0a\0"\0:\0{\0}\0}\0' > utf16.gltf
gltf matrix-string.gltf '"nodes":[{"matrix":"identity"}]'
gltf matrix-short.gltf '"nodes":[{"matrix":[1,0,0,0,0,1,0,0,0,0,1,0,0,0,0]}]'
gltf translation-string.gltf '"nodes":[{"translation":[0,"1",0]}]'
gltf child-negative.gltf '"nodes":[{"children":[-1]}]'
gltf child-past-end.gltf '"nodes":[{"children":[5]},{}]'
gltf scene-node-past-end.gltf '"scenes":[{"nodes":[3]}],"nodes":[{}]'
gltf cycle.gltf '"nodes":[{"children":[1]},{"children":[0]}]'
gltf self-child.gltf '"nodes":[{"children":[0]}]'
gltf shared-child.gltf '"nodes":[{"children":[2]},{"children":[2]},{}]'
gltf huge-number.gltf '"nodes":[{"translation":[1e999,0,0]}]'
gltf deep.gltf "\"extras\":$(printf '[%.0s' $(seq 600))$(printf ']%.0s' $(seq 600))"
gltf count-string.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":\"3\",\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf count-past-view.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf offset-past-view.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"byteOffset\":40,\"componentType\":5126,\"count\":1,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf view-past-buffer.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":4,\"byteLength\":36}],\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf accessor-past-end.gltf "$mesh,\"accessors\":[]"
gltf mesh-negative.gltf '"nodes":[{"mesh":-1,"translation":[1,0,0]}],"meshes":[]'
gltf nan-position.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,AADAfwAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA\"}]"
gltf view-missing.gltf "$mesh,\"accessors\":[{\"bufferView\":7,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf buffer-missing.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36"
gltf sparse-index-past-count.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"sparse\":{\"count\":1,\"indices\":{\"bufferView\":1,\"componentType\":5121},\"values\":{\"bufferView\":0}}}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":14,\"byteLength\":1}],\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf sparse-count-past-count.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"sparse\":{\"count\":4,\"indices\":{\"bufferView\":0,\"componentType\":5121},\"values\":{\"bufferView\":0}}}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf normalized-number.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"normalized\":3}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf mode-string.gltf "\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0,\"scale\":[-1,1,1]}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"mode\":\"triangles\"}]}],\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf offset-string.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],\"bufferViews\":[{\"buffer\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":\"4\",\"byteLength\":4}],\"buffers\":[{\"byteLength\":36,\"uri\":\"$positions\"}]"
gltf path-number.gltf '"nodes":[{"translation":[1,0,0]}],"animations":[{"channels":[{"sampler":0,"target":{"node":0,"path":5}}],"samplers":[{"input":0,"output":0}]}]'
gltf uri-escapes.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"../outside.bin\"}]"
gltf uri-absolute.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"/etc/passwd\"}]"
gltf uri-missing-file.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"missing.bin\"}]"
gltf data-uri-bad-base64.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,AAA*\"}]"
gltf data-uri-short.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64,AAAA\"}]"
gltf data-uri-no-comma.gltf "$mesh,\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}],$view36,\"buffers\":[{\"byteLength\":36,\"uri\":\"data:application/octet-stream;base64\"}]"

printf 'v 0 0 0\nv 1 0\0 0\nf 1 2 3\n' > nul-byte.obj  # not nul.obj: Windows takes NUL.* for its null device
printf '\xff\xfev\0 \0001\0 \0002\0 \0003\0\n\0' > utf16.obj
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\nf 0 1 2\nf -4 1 2\n' > indices.obj
{ printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\n# '; head -c 10000000 /dev/zero | tr '\0' 'x'; printf '\nf 1 2 3\n'; } > long-comment.obj
{ printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv'; head -c 10000000 /dev/zero | tr '\0' ' '; printf '1 1 1\nf 1 2 3\n'; } > long-vertex.obj
{ printf 'v 0 0 0\nv'; head -c 17000000 /dev/zero | tr '\0' ' '; printf '\n'; } > overlong.obj

# --- running them ---------------------------------------------------------------------
passed=0 failed=0
# expect STATUS STDERR ARGS...: shrt ARGS exits STATUS and prints exactly STDERR (lines
# joined by newlines) on standard error.
expect() {
  local want_status=$1 want_err=$2
  shift 2
  local status=0 err
  err=$("$shrt" "$@" 2>&1 >/dev/null) || status=$?
  # Under Wine on a loaded machine, Wine itself may add a line of its own as the program
  # exits ("wine client error:528: sendmsg: Bad file descriptor"); it is not shrt's.
  err=$(printf '%s\n' "$err" | sed '/^wine client error:/d')
  if [ "$status" = "$want_status" ] && [ "$err" = "$want_err" ]; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    printf 'FAIL: shrt %s\n  status %s, expected %s\n  stderr: %s\n  wanted: %s\n' "$*" "$status" "$want_status" "$err" "$want_err"
  fi
}
e="shrt: error:"

# The GLB container, cut at and between its boundaries.
expect 3 "$e cut-0.glb: GLB: file of 0 bytes is shorter than the 12-byte header" inspect cut-0.glb
expect 3 "$e cut-11.glb: GLB: file of 11 bytes is shorter than the 12-byte header" inspect cut-11.glb
for n in 12 16 20 48 76 80 84 86; do
  expect 3 "$e cut-$n.glb: GLB: header declares 88 bytes, file has $n" inspect cut-$n.glb
done
expect 3 "$e cut-16-fixed.glb: GLB: chunk 0 at byte 12: truncated chunk header" inspect cut-16-fixed.glb
for n in 20 48; do
  expect 3 "$e cut-$n-fixed.glb: GLB: chunk 0 at byte 12: length 56 runs past the end of the file" inspect cut-$n-fixed.glb
done
expect 3 "$e cut-80-fixed.glb: GLB: chunk 1 at byte 76: truncated chunk header" inspect cut-80-fixed.glb
for n in 84 86; do
  expect 3 "$e cut-$n-fixed.glb: GLB: chunk 1 at byte 76: length 4 runs past the end of the file" inspect cut-$n-fixed.glb
done
expect 0 "" inspect base.glb
expect 3 "$e bad-magic.glb: GLB: bad magic 0x66546C67" inspect bad-magic.glb
expect 3 "$e version-1.glb: GLB: version 1, only 2 is supported" inspect version-1.glb
expect 3 "$e json-past-end.glb: GLB: chunk 0 at byte 12: length 4096 runs past the end of the file" inspect json-past-end.glb
expect 3 "$e bin-past-end.glb: GLB: chunk 1 at byte 76: length 400 runs past the end of the file" inspect bin-past-end.glb
expect 3 "$e two-json.glb: GLB: chunk 1 at byte 76: a second JSON chunk" inspect two-json.glb
expect 3 "$e bin-first.glb: GLB: chunk 0 at byte 12: first chunk is 0x004E4942, not JSON" inspect bin-first.glb
expect 3 "$e bin-short.glb: buffers[0]: byteLength 8 exceeds the BIN chunk (4 bytes)" bake bin-short.glb -o out.glb
expect 3 "$e no-bin.glb: buffers[0]: no uri, and not a GLB's BIN chunk" bake no-bin.glb -o out.glb

# JSON that is not a glTF document.
expect 3 "$e truncated-json.gltf: JSON: parse error at line 1, column 49: syntax error while parsing array - unexpected end of input; expected ']'" inspect truncated-json.gltf
expect 3 "$e trailing-comma.gltf: JSON: parse error at line 1, column 49: syntax error while parsing object key - unexpected '}'; expected string literal" inspect trailing-comma.gltf
expect 3 "$e array.gltf: not glTF: neither JSON ('{') nor GLB ('glTF' magic)" inspect array.gltf
expect 3 "$e array.gltf: JSON: the document is not an object" inspect --input-format gltf array.gltf
expect 3 "$e no-asset.gltf: asset: missing (not a glTF 2.0 document)" inspect no-asset.gltf
expect 3 "$e version-1.gltf: asset.version: '1.0', only glTF 2.x is supported" inspect version-1.gltf
expect 3 "$e utf16.gltf: JSON: UTF-16 text (byte-order mark FF FE); glTF JSON must be UTF-8" inspect utf16.gltf
expect 3 "$e utf16.gltf: JSON: UTF-16 text (byte-order mark FF FE); glTF JSON must be UTF-8" inspect --input-format gltf utf16.gltf
expect 3 "$e deep.gltf: JSON: byte 548: arrays and objects nested deeper than 512 levels" rewrite deep.gltf -o out.gltf
expect 3 "$e huge-number.gltf: JSON: number overflow parsing '1e999'" inspect huge-number.gltf

# Wrong types and indices.
expect 3 "$e matrix-string.gltf: nodes[0].matrix: expected an array of 16 numbers" inspect matrix-string.gltf
expect 3 "$e matrix-short.gltf: nodes[0].matrix: expected an array of 16 numbers" inspect matrix-short.gltf
expect 3 "$e translation-string.gltf: nodes[0].translation[1]: not a number" inspect translation-string.gltf
expect 3 "$e translation-string.gltf: nodes[0].translation[1]: not a number" rewrite translation-string.gltf -o out.gltf
expect 3 "$e child-negative.gltf: node-graph: nodes[0].children[0]: -1 is not a node index" inspect child-negative.gltf
expect 3 "$e child-past-end.gltf: node-graph: nodes[0].children[0]: 5 is not a node index" inspect child-past-end.gltf
expect 3 "$e scene-node-past-end.gltf: node-graph: scenes[0].nodes[0]: 3 is not a node index" inspect scene-node-past-end.gltf
expect 3 "$e count-string.gltf: accessors[0].count: not a non-negative integer" bake count-string.gltf -o out.glb
expect 3 "$e accessor-past-end.gltf: nodes[0]: meshes[0].primitives[0].attributes.POSITION: not an accessor index" bake accessor-past-end.gltf -o out.glb
expect 3 "$e mesh-negative.gltf: nodes[0].mesh: not a mesh index" bake mesh-negative.gltf -o out.glb

# Node cycles and shared children: never followed round.
expect 3 "$e cycle.gltf: node-graph: nodes[0]: in a cycle, or below one
$e cycle.gltf: node-graph: nodes[1]: in a cycle, or below one" inspect --world cycle.gltf
expect 3 "$e self-child.gltf: node-graph: nodes[0]: is its own child" inspect self-child.gltf
expect 3 "$e shared-child.gltf: node-graph: nodes[1]: child 2 already has parent 0" inspect shared-child.gltf
expect 3 "$e shared-child.gltf: nodes[1]: child 2 already has parent 0" bake shared-child.gltf -o out.glb

# Accessors, buffer views and buffers that do not fit.
expect 3 "$e count-past-view.gltf: accessors[0]: count 4 × stride 12 exceeds bufferView 0 (36 bytes)" bake count-past-view.gltf -o out.glb
expect 3 "$e offset-past-view.gltf: accessors[0]: byteOffset 40 + count 1 × stride 12 exceeds bufferView 0 (36 bytes)" bake offset-past-view.gltf -o out.glb
expect 3 "$e view-past-buffer.gltf: bufferViews[0]: bytes 4 + 36 exceed buffer 0 (36 bytes)" bake view-past-buffer.gltf -o out.glb
expect 3 "$e view-missing.gltf: accessors[0]: bufferView 7 does not exist" bake view-missing.gltf -o out.glb
expect 3 "$e buffer-missing.gltf: bufferViews[0].buffer: 0 is not a buffer index (the document has 0)" bake buffer-missing.gltf -o out.glb
expect 3 "$e sparse-index-past-count.gltf: accessors[0].sparse.indices[0]: 128 is past the accessor's count 3" bake sparse-index-past-count.gltf -o out.glb
expect 3 "$e sparse-count-past-count.gltf: accessors[0].sparse.count: 4 exceeds the accessor's count 3" bake sparse-count-past-count.gltf -o out.glb
expect 3 "$e nan-position.gltf: nodes[0]: meshes[0].primitives[0].attributes.POSITION: accessors[0] element 0 holds NaN or infinity, which cannot be baked" bake nan-position.gltf -o out.glb

# Members of the wrong type where the code used to take a default (an uncaught exception).
expect 3 "$e normalized-number.gltf: accessors[0].normalized: not a boolean" bake normalized-number.gltf -o out.glb
expect 3 "$e mode-string.gltf: nodes[0]: meshes[0].primitives[0].mode: not an integer" bake mode-string.gltf -o out.glb
expect 3 "$e offset-string.gltf: bufferViews[1].byteOffset: not a non-negative integer" rewrite offset-string.gltf -o out.glb
expect 3 "$e offset-string.gltf: bufferViews[0].byteOffset: not a non-negative integer" bake offset-string.gltf -o out.glb
expect 0 "" rewrite path-number.gltf -o out.gltf

# URIs.
expect 3 "$e uri-escapes.gltf: buffers[0]: URI '../outside.bin' leaves the asset's folder (use --allow-external-uris to follow it)" bake uri-escapes.gltf -o out.glb
expect 3 "$e uri-absolute.gltf: buffers[0]: URI '/etc/passwd' is an absolute path (use --allow-external-uris to follow it)" bake uri-absolute.gltf -o out.glb
expect 3 "$e uri-missing-file.gltf: buffers[0]: 'missing.bin': cannot open: No such file or directory" bake uri-missing-file.gltf -o out.glb
expect 3 "$e data-uri-bad-base64.gltf: buffers[0].uri: data URI: invalid base64" bake data-uri-bad-base64.gltf -o out.glb
expect 3 "$e data-uri-no-comma.gltf: buffers[0].uri: malformed data URI (no ',')" bake data-uri-no-comma.gltf -o out.glb
expect 3 "$e data-uri-short.gltf: buffers[0]: byteLength 36 exceeds the 3 bytes of its data URI" bake data-uri-short.gltf -o out.glb

# OBJ: bytes that are not text are unreadable (3); bad indices are lint findings (1).
expect 3 "$e nul-byte.obj: line 2: NUL byte: binary data, not OBJ text" lint nul-byte.obj
expect 3 "$e utf16.obj: UTF-16 text (byte-order mark FF FE); OBJ must be ASCII or UTF-8" lint utf16.obj
# Every command that reads OBJ gives the same verdict; apply writes nothing (copied, the
# vertices would come out untransformed).
expect 3 "$e utf16.obj: UTF-16 text (byte-order mark FF FE); OBJ must be ASCII or UTF-8" inspect utf16.obj
expect 3 "$e nul-byte.obj: line 2: NUL byte: binary data, not OBJ text" inspect nul-byte.obj
expect 3 "$e utf16.obj: UTF-16 text (byte-order mark FF FE); OBJ must be ASCII or UTF-8" apply utf16.obj -o out.obj --scale 2
expect 3 "$e nul-byte.obj:2: NUL byte: binary data, not OBJ text" apply nul-byte.obj -o out.obj --scale 2
[ ! -e out.obj ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL: apply left out.obj"; }
expect 1 "" lint indices.obj
[ "$("$shrt" lint indices.obj)" = "indices.obj: line 5: error index-out-of-range: vertex index 0 (OBJ counts from 1)
indices.obj: line 6: error index-out-of-range: vertex index -4 reaches before the first of 3
indices.obj: line 4: error index-out-of-range: vertex index 4 past the 3 in the file
1 file: 3 errors, 0 warnings, 0 info" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL: lint indices.obj findings"; }
# Lines of 10 MB: read, not refused; 16 MiB and more: reported.
expect 0 "" lint long-comment.obj
expect 0 "" lint long-vertex.obj
expect 1 "" lint overlong.obj
[ "$("$shrt" lint overlong.obj)" = "overlong.obj: line 2: error malformed-line: line: longer than 16 MiB
1 file: 1 error, 0 warnings, 0 info" ] && passed=$((passed + 1)) || { failed=$((failed + 1)); echo "FAIL: lint overlong.obj findings"; }

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
