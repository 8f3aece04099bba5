#!/usr/bin/env bash
# shrt on the files users actually have: makes the corpus of make_corpus.sh (the test
# scenes put through glTF-Transform and gltfpack) in ./ecosystem-corpus (the build tree;
# left there to look at), and on every file of it that glTF-Validator passes with no error:
#   lint          `shrt lint --format json` finds no error the original test scene does not
#                 get (the difference of the sets of error check ids is printed)
#   inspect       `shrt inspect` exits 0
#   animations    `shrt inspect --animations --keys --format jsonl` exits 0 (gltfpack
#                 resamples and quantizes keys, so their values are not compared)
#   inspect-skins `shrt inspect --skins` exits 0, and every bind pose error in its JSON is
#                 below 1e-4 (the test scenes' skins are bound exactly; the tools round)
#   rewrite-glb   `shrt rewrite FILE -o X.glb` exits 0 and X.glb validates with no error
#   rewrite-gltf  the same with -o X.gltf
#   bake          `shrt bake FILE -o X.glb` exits 0 and X.glb validates with no error
#   draw          X.glb draws what the bake of the original draws (draw_list --compare),
#                 within the tolerance of the tool's quantization (see tolerances below)
#   bake-keep     `shrt bake FILE --keep translation,rotation -o X.glb` exits 0, X.glb
#                 validates with no error and draws what the same bake of the original
#                 draws (the tolerance of draw; not what the full bake draws: that one
#                 rounds rotated normals back onto a quantized grid, where --keep leaves the
#                 rotation on the node)
#   flatten       `shrt flatten FILE -o X.glb` exits 0, X.glb validates with no error and
#                 draws what FILE draws (1e-6: flatten moves no vertex, it only composes
#                 matrices; the extensions of compressed data pass through untouched)
#   flatten-prune the same with --prune (nodes left with nothing removed and renumbered)
#   CHECK-tinygltf  an output that validates and uses no compression is read by tinygltf
#                 too, and its accessors hold what shrt's reader gives (tests/tools/
#                 tinygltf_check). tinygltf 2.7 reads neither extension: it takes a meshopt
#                 fallback buffer in a GLB for the BIN chunk, and refuses the accessors of a
#                 Draco primitive, which have no bufferView.
# Every failure is reported, not only the first. tests/ecosystem/expected_failures.txt
# lists the ones known today, `FILE CHECK` a line: each must still fail (one that passes is
# reported too, so the list stays true); the test fails on any other.
#
# usage: check_corpus.sh SHRT DRAW_LIST TINYGLTF_CHECK VALIDATOR_DIR ECOSYSTEM_DIR DATA...
set -euo pipefail
shrt=$1 draw_list=$2 tinygltf_check=$3 validator=$4 ecosystem=$5
shift 5
if [ ! -d "$validator/node_modules/gltf-validator" ]; then
  echo "glTF-Validator is not installed: run 'npm ci --prefix $validator' (.ci/test does)"
  exit 1
fi
out=$PWD/ecosystem-corpus
rm -rf "$out"
bash "$ecosystem/make_corpus.sh" --shrt "$shrt" "$out" "$@"
work=$out/checked
mkdir -p "$work"

validate_each() { node "$validator/validate.js" --each "$@" || true; }
# The files of a validate_each listing with no error, one a line.
passed() { sed -n 's/: 0 errors,.*//p' "$1"; }

# Position tolerance, as a fraction of the diagonal of the scene's bounds (draw_list
# --tolerance): a quantizing tool puts each position of a mesh on a grid of 2^bits − 1
# steps across the mesh's bounds, which lie inside the scene's, so at most half a step of
# the scene's diagonal from where it was in each component; the node's transform, which
# the bake applies, can stretch the mesh's grid beyond that (bake.gltf scales by 3 against
# 1): one step, 1 / (2^bits − 1) of the diagonal. Normals and tangents, unit vectors in
# [−1, 1], are on a grid of step 2 / (2^bits − 1), half a step off; the bake turns them by
# the inverse transpose and normalises them, which can stretch that, and writes a
# quantized normal quantized again: two steps, 4 / (2^bits − 1). Lossless (bits 0): 1e-6
# of the diagonal, and 1e-6 for directions. The largest differences met (draw_list prints
# them): bake.gltf through gltfpack, 0.0087 against 0.0142 in position and
# 0.0036 against 0.0157 in direction.
tolerance() {  # BITS UNIT_STEPS
  if [ "$1" -eq 0 ]; then echo 1e-6; else awk -v b="$1" -v k="$2" 'BEGIN { printf "%.6g", k / (2 ^ b - 1) }'; fi
}

# The corpus files, their originals, and what the validator says of them.
mapfile -t corpus < <(cut -f1 "$out/corpus.tsv")
validate_each "${corpus[@]/#/$out/}" >"$work/validate-corpus.txt"
declare -A valid=()
while read -r f; do valid[$(basename "$f")]=1; done < <(passed "$work/validate-corpus.txt")

failures=()  # "FILE CHECK reason"
fail() { failures+=("$1 $2 $3"); }

# The originals: their lint findings and their bakes, once each.
declare -A original_bake=() original_keep=()
while IFS=$'\t' read -r file original rest; do
  [ -n "${original_bake[$original]:-}" ] && continue
  key=$(basename "$original")
  "$shrt" lint --format json "$original" >"$work/original.$key.lint.json" || true
  "$shrt" bake "$original" -o "$work/original.$key.bake.glb" -q
  "$shrt" bake "$original" --keep translation,rotation -o "$work/original.$key.bake-keep.glb" -q
  original_bake[$original]=$work/original.$key.bake.glb
  original_keep[$original]=$work/original.$key.bake-keep.glb
done <"$out/corpus.tsv"

checked=0 skipped=()
while IFS=$'\t' read -r file original label pbits nbits; do
  if [ -z "${valid[$file]:-}" ]; then
    skipped+=("$file: $(grep -F "$out/$file:" "$work/validate-corpus.txt" | sed 's/^[^:]*: //')")
    continue
  fi
  checked=$((checked + 1))
  f=$out/$file w=$work/$file
  "$shrt" lint --format json "$f" >"$w.lint.json" 2>"$w.lint.err" || true
  "$shrt" inspect "$f" >"$w.inspect.txt" 2>"$w.inspect.err" || fail "$file" inspect "$(head -n 1 "$w.inspect.err")"
  "$shrt" inspect --animations --keys --format jsonl "$f" >"$w.animations.jsonl" 2>"$w.animations.err" ||
    fail "$file" animations "$(head -n 1 "$w.animations.err")"
  if "$shrt" inspect --skins --format jsonl "$f" >"$w.skins.jsonl" 2>"$w.skins.err"; then
    worst=$(node -e 'let w = 0; for (const l of require("fs").readFileSync(process.argv[1], "utf8").split("\n"))
      if (l) w = Math.max(w, JSON.parse(l).bind_pose_error); console.log(w);' "$w.skins.jsonl")
    node -e 'process.exit(Number(process.argv[1]) < 1e-4 ? 0 : 1)' "$worst" ||
      fail "$file" inspect-skins "a bind pose error of $worst"
  else
    fail "$file" inspect-skins "$(head -n 1 "$w.skins.err")"
  fi
  "$shrt" rewrite "$f" -o "$w.rewrite.glb" -q 2>"$w.rewrite-glb.err" ||
    fail "$file" rewrite-glb "$(head -n 1 "$w.rewrite-glb.err")"
  mkdir -p "$w.rewrite"
  "$shrt" rewrite "$f" -o "$w.rewrite/out.gltf" -q 2>"$w.rewrite-gltf.err" ||
    fail "$file" rewrite-gltf "$(head -n 1 "$w.rewrite-gltf.err")"
  "$shrt" bake "$f" -o "$w.bake.glb" -q 2>"$w.bake.err" || fail "$file" bake "$(head -n 1 "$w.bake.err")"
  "$shrt" bake "$f" --keep translation,rotation -o "$w.bake-keep.glb" -q 2>"$w.bake-keep.err" ||
    fail "$file" bake-keep "$(head -n 1 "$w.bake-keep.err")"
  "$shrt" flatten "$f" -o "$w.flatten.glb" -q 2>"$w.flatten.err" || fail "$file" flatten "$(head -n 1 "$w.flatten.err")"
  "$shrt" flatten "$f" --prune -o "$w.flatten-prune.glb" -q 2>"$w.flatten-prune.err" ||
    fail "$file" flatten-prune "$(head -n 1 "$w.flatten-prune.err")"
done <"$out/corpus.tsv"

# The outputs, validated in one go.
outputs=()
for f in "$work"/*.rewrite.glb "$work"/*.rewrite/out.gltf "$work"/*.bake.glb "$work"/*.bake-keep.glb \
  "$work"/*.flatten.glb "$work"/*.flatten-prune.glb; do
  [ -f "$f" ] && [[ $f != */original.* ]] && outputs+=("$f")
done
validate_each "${outputs[@]}" >"$work/validate-outputs.txt"
declare -A output_valid=()
while read -r f; do output_valid[$f]=1; done < <(passed "$work/validate-outputs.txt")
output_check() {  # FILE CHECK OUTPUT: an output that exists must validate, and tinygltf agree
  [ -f "$3" ] || return 0
  if [ -z "${output_valid[$3]:-}" ]; then
    fail "$1" "$2" "output does not validate: $(grep -F "$3:" "$work/validate-outputs.txt" | sed 's/^[^:]*: //')"
  elif ! grep -aqE '"(KHR_draco_mesh_compression|EXT_meshopt_compression)"' "$3" &&
    ! "$tinygltf_check" "$3" >/dev/null 2>"$3.tinygltf.err"; then
    fail "$1" "$2-tinygltf" "$(head -n 1 "$3.tinygltf.err")"
  fi
}

draws_alike() {  # FILE CHECK A B TOLERANCE DIRECTION_TOLERANCE: B draws what A draws
  "$draw_list" --compare "$3" "$4" --tolerance "$5" --direction-tolerance "$6" >"$4.draw.txt" 2>&1 ||
    fail "$1" "$2" "draws otherwise: $(tr '\n' ' ' <"$4.draw.txt")"
}

# The lint findings with severity error, by file: the ids, sorted.
error_ids() {
  node -e '
    const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
    const ids = new Set();
    for (const f of r.files || []) for (const x of f.findings || []) if (x.severity === "error") ids.add(x.id);
    console.log([...ids].sort().join(" "));' "$1" 2>/dev/null || echo "(lint gave no JSON report)"
}

while IFS=$'\t' read -r file original label pbits nbits; do
  [ -n "${valid[$file]:-}" ] || continue
  w=$work/$file
  key=$(basename "$original")
  new=$(comm -23 <(error_ids "$w.lint.json" | tr ' ' '\n' | sort -u) \
    <(error_ids "$work/original.$key.lint.json" | tr ' ' '\n' | sort -u) | tr '\n' ' ')
  new=${new% }
  [ -z "$new" ] || fail "$file" lint "errors the original does not get: $new"
  output_check "$file" rewrite-glb "$w.rewrite.glb"
  output_check "$file" rewrite-gltf "$w.rewrite/out.gltf"
  output_check "$file" bake "$w.bake.glb"
  output_check "$file" bake-keep "$w.bake-keep.glb"
  output_check "$file" flatten "$w.flatten.glb"
  output_check "$file" flatten-prune "$w.flatten-prune.glb"
  if [ -f "$w.bake.glb" ]; then
    draws_alike "$file" draw "${original_bake[$original]}" "$w.bake.glb" "$(tolerance "$pbits" 1)" "$(tolerance "$nbits" 4)"
  else
    fail "$file" draw "no bake to draw"
  fi
  [ ! -f "$w.bake-keep.glb" ] || draws_alike "$file" bake-keep "${original_keep[$original]}" "$w.bake-keep.glb" \
    "$(tolerance "$pbits" 1)" "$(tolerance "$nbits" 4)"
  [ ! -f "$w.flatten.glb" ] || draws_alike "$file" flatten "$out/$file" "$w.flatten.glb" 1e-6 1e-6
  [ ! -f "$w.flatten-prune.glb" ] || draws_alike "$file" flatten-prune "$out/$file" "$w.flatten-prune.glb" 1e-6 1e-6
done <"$out/corpus.tsv"

# Against the list of known failures.
declare -A expected=() seen=()
while read -r file check rest; do
  [ -z "$file" ] || [[ $file == \#* ]] || expected["$file $check"]=1
done <"$ecosystem/expected_failures.txt"
status=0 known=0
for f in "${failures[@]}"; do
  read -r file check reason <<<"$f"
  seen["$file $check"]=1
  if [ -n "${expected["$file $check"]:-}" ]; then
    known=$((known + 1))
  else
    echo "FAIL $file $check: $reason"
    status=1
  fi
done
for e in "${!expected[@]}"; do
  if [ -z "${seen[$e]:-}" ]; then
    echo "PASSES but listed in expected_failures.txt (remove it): $e"
    status=1
  fi
done
for s in "${skipped[@]}"; do echo "skipped, the validator rejects it: $s"; done
echo "check_corpus: $checked files checked, ${#skipped[@]} skipped, ${#failures[@]} failures" \
  "($known expected), $((${#failures[@]} - known)) unexpected"
exit $status
