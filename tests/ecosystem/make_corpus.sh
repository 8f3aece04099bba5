#!/usr/bin/env bash
# Makes a corpus of the files users actually have: the project's test scenes put through
# the ecosystem's own tools, glTF-Transform's CLI and gltfpack, one file per (input, tool,
# flags), named INPUT.TOOL-FLAGS.EXT (e.g. bake-gltf-split.gltf-transform-draco.glb,
# scene-glb.gltfpack-kn-km-kv-c-ce-ext.glb) so that a failure on it tells where it came from.
# The tools are the versions tests/ecosystem/package-lock.json pins, installed by
# `npm ci --prefix tests/ecosystem` (.ci/test does it).
#
# usage: make_corpus.sh [--shrt SHRT] OUT_DIR DATA...
#   DATA: .gltf/.glb files or folders of them; those without a mesh primitive are left
#   out, and so is a file with the same bytes as one already taken (data/ repeats tests/data).
#   --shrt: also give the tools each input with its matrices rewritten as TRS and its
#   sheared ones split into two nodes (`shrt rewrite --to trs --shear split`), named
#   INPUT-split. glTF-Transform keeps a node as TRS only: a sheared matrix comes out of it
#   as a non-unit rotation that the validator rejects, and the shear is lost, so it gets
#   only the split inputs (and one `copy` of each original, to keep that on record).
#
# Writes OUT_DIR/corpus.tsv, a line a file: FILE, the original test scene it comes from,
# TOOL-FLAGS, and the quantization bits of its positions and of its normals and tangents
# (0: stored as the input stores them), which the checks turn into tolerances. A run the
# tool refuses is recorded in OUT_DIR/refused.tsv (with its first line of complaint) and
# skipped; the script fails if fewer files come out than the minimum set below.
#
# The pins, and why:
# - @gltf-transform/cli 4.3.0, not the current 4.5.1: 4.4 and later need Node.js 20
#   (they import util.styleText), and Debian 12's nodejs is 18.20; 4.3.0 runs on it.
# - Its EXT_meshopt_compression is written with meshoptimizer.js 1.0 whose encodeGltfBuffer
#   writes vertex codec version 0 (streams open with 0xa0), the only one EXT_meshopt_compression
#   allows and the only one Debian's libmeshoptimizer 0.18 decodes.
# - gltfpack 1.3.0 writes version 0 for `-ce ext` (its default, given explicitly here);
#   `-ce khr` would write KHR_meshopt_compression with vertex codec version 1 (0xa1).
#   check_meshopt_versions below fails the run if a file ever holds another version.
# - Draco comes from draco3dgltf 1.5.9 (glTF-Transform's dependency), whose bitstream
#   (2.2) Debian's libdraco 1.5.5 decodes.
set -euo pipefail

shrt=
if [ "${1:-}" = --shrt ]; then
  shrt=$2
  shift 2
fi
if [ $# -lt 2 ]; then
  echo "usage: make_corpus.sh [--shrt SHRT] OUT_DIR DATA..." >&2
  exit 2
fi
out=$1
shift
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
bin=$here/node_modules/.bin
for tool in gltf-transform gltfpack; do
  if [ ! -x "$bin/$tool" ]; then
    echo "make_corpus: $tool is not installed: run 'npm ci --prefix $here' (.ci/test does)" >&2
    exit 1
  fi
done

mkdir -p "$out/inputs" "$out/logs"
: >"$out/corpus.tsv"
: >"$out/refused.tsv"
: >"$out/same.tsv"

# The inputs: NAME (file name with its extension as -EXT) and path.
inputs=() names=() sums=" "
add_input() {
  local file=$1 sum base
  grep -qa '"primitives"' "$file" || return 0
  sum=$(sha256sum <"$file" | cut -c1-64)
  case $sums in *" $sum "*) return 0 ;; esac
  sums+="$sum "
  base=$(basename "$file")
  inputs+=("$file")
  names+=("${base%.*}-${base##*.}")
}
for arg in "$@"; do
  if [ -d "$arg" ]; then
    for file in "$arg"/*.gltf "$arg"/*.glb; do
      [ -f "$file" ] && add_input "$file"
    done
  else
    add_input "$arg"
  fi
done
if [ ${#inputs[@]} -eq 0 ]; then
  echo "make_corpus: no .gltf or .glb file with a mesh in: $*" >&2
  exit 1
fi

# What each tool is run with: TOOL-FLAGS as named, the flags, position bits, normal bits.
# gltfpack: -kn -km keep the named nodes and materials (else it merges the nodes and bakes
# their transforms into the vertices, which one run without them keeps on record); -kv
# keeps attributes no material uses (tangents without a normal map), so that what is
# drawn can be compared whole. Its defaults: -vp 14 bits for positions, -vn 8 for normals
# and tangents. glTF-Transform's quantize and draco: 14 bits for positions, 10 for normals
# and tangents; its meshopt quantizes first, and then writes normals and tangents as
# 8-bit octahedral codes (byte VEC3/VEC4 with the OCTAHEDRAL filter): 8 bits.
gltfpack_runs=(
  "gltfpack-kn-km-kv|-kn -km -kv|14|8"
  "gltfpack-kn-km-kv-c-ce-ext|-kn -km -kv -c -ce ext|14|8"
  "gltfpack-kn-km-kv-cc-ce-ext|-kn -km -kv -cc -ce ext|14|8"
  "gltfpack-kn-km-kv-vp-14-vpn|-kn -km -kv -vp 14 -vpn|14|8"
  "gltfpack-kn-km-kv-vpf|-kn -km -kv -vpf|0|8"
  "gltfpack-kn-km-kv-noq|-kn -km -kv -noq|0|0"
  "gltfpack-kv|-kv|14|8"
)
transform_runs=(
  "gltf-transform-draco|draco|14|10"
  "gltf-transform-meshopt|meshopt|14|8"
  "gltf-transform-quantize|quantize|14|10"
  "gltf-transform-reorder|reorder|0|0"
  "gltf-transform-weld|weld|0|0"
  "gltf-transform-copy|copy|0|0"
  "gltf-transform-copy-gltf|copy|0|0"
)

made=0 tried=0 outputs=" "
# run NAME ORIGINAL TOOL-FLAGS BITS BITS EXT COMMAND...: one corpus file. One with the same
# bytes as a file already made (gltfpack makes the same file of scene.gltf and
# embedded.gltf) is listed in OUT_DIR/same.tsv instead, and not checked twice.
run() {
  local name=$1 original=$2 label=$3 pbits=$4 nbits=$5 ext=$6
  shift 6
  local file=$name.$label.$ext log=$out/logs/$name.$label.log
  tried=$((tried + 1))
  if "$@" >"$log" 2>&1 && [ -s "$out/$file" ]; then
    local sum
    sum=$(sha256sum <"$out/$file" | cut -c1-64)
    made=$((made + 1))
    case $outputs in
      *" $sum="*)
        local first=${outputs#*" $sum="}
        printf '%s\t%s\n' "$file" "${first%% *}" >>"$out/same.tsv"
        rm -f "$out/$file"
        return 0
        ;;
    esac
    outputs+="$sum=$file "
    printf '%s\t%s\t%s\t%s\t%s\n' "$file" "$original" "$label" "$pbits" "$nbits" >>"$out/corpus.tsv"
  else
    local why
    why=$(grep -v '^\s*$' "$log" | grep -iv '^warn\|^info' | head -n 1 || true)
    printf '%s\t%s\t%s\n' "$name" "$label" "${why:-no output}" >>"$out/refused.tsv"
    echo "make_corpus: $label refused $name: ${why:-no output} (log: $log)" >&2
    rm -f "$out/$file"
  fi
}

for i in "${!inputs[@]}"; do
  input=${inputs[$i]} name=${names[$i]}
  for entry in "${gltfpack_runs[@]}"; do
    IFS='|' read -r label flags pbits nbits <<<"$entry"
    # shellcheck disable=SC2086 # the flags are words
    run "$name" "$input" "$label" "$pbits" "$nbits" glb \
      "$bin/gltfpack" -i "$input" -o "$out/$name.$label.glb" $flags
  done
  run "$name" "$input" gltf-transform-copy 0 0 glb "$bin/gltf-transform" copy "$input" "$out/$name.gltf-transform-copy.glb"
  [ -n "$shrt" ] || continue
  split=$out/inputs/$name-split.glb
  "$shrt" rewrite "$input" -o "$split" --to trs --shear split -q
  for entry in "${transform_runs[@]}"; do
    IFS='|' read -r label command pbits nbits <<<"$entry"
    ext=glb
    [ "$label" = gltf-transform-copy-gltf ] && ext=gltf
    run "$name-split" "$input" "$label" "$pbits" "$nbits" "$ext" \
      "$bin/gltf-transform" "$command" "$split" "$out/$name-split.$label.$ext"
  done
done

# Every file with EXT_meshopt_compression holds vertex codec version 0 (see the pins).
node - "$out" <<'EOF'
'use strict';
const fs = require('fs');
const path = require('path');
const dir = process.argv[2];
let bad = 0;
for (const line of fs.readFileSync(path.join(dir, 'corpus.tsv'), 'utf8').split('\n').filter(Boolean)) {
  const file = path.join(dir, line.split('\t')[0]);
  if (!file.endsWith('.glb')) continue;
  const b = fs.readFileSync(file);
  const jsonLength = b.readUInt32LE(12);
  const doc = JSON.parse(b.subarray(20, 20 + jsonLength).toString('utf8'));
  const bin = 20 + jsonLength + 8 <= b.length ? b.subarray(20 + jsonLength + 8) : Buffer.alloc(0);
  (doc.bufferViews || []).forEach((view, i) => {
    const ext = view.extensions && (view.extensions.EXT_meshopt_compression || view.extensions.KHR_meshopt_compression);
    if (!ext || ext.mode !== 'ATTRIBUTES') return;
    const buffer = doc.buffers[ext.buffer];
    if (buffer.uri !== undefined) return;
    const first = bin[ext.byteOffset || 0];
    if (first !== 0xa0) {
      console.error(`make_corpus: ${line.split('\t')[0]}: bufferViews[${i}]: meshopt vertex stream ` +
                    `opens with 0x${first.toString(16)}, not 0xa0 (version 0)`);
      bad = 1;
    }
  });
}
process.exit(bad);
EOF

# Each input must give at least its glTF-Transform runs (they accept any valid glTF) and
# half of its gltfpack runs: fewer means a tool or its install is broken, not that an
# input has something a tool rejects.
min=$((${#inputs[@]} * (1 + ${#gltfpack_runs[@]} / 2)))
[ -n "$shrt" ] && min=$((min + ${#inputs[@]} * ${#transform_runs[@]}))
refused=$((tried - made))
echo "make_corpus: $made files from ${#inputs[@]} inputs ($(wc -l <"$out/same.tsv") the same as another)," \
  "$refused runs refused (minimum $min files)"
if [ "$made" -lt "$min" ]; then
  echo "make_corpus: only $made files, expected at least $min" >&2
  exit 1
fi
