#!/usr/bin/env bash
# `shrt lint -j N` writes the same bytes, diagnostics and exit status as -j 1, in every
# format, for many files at once (an unreadable one among them, its error on stderr and
# exit 3), for a folder searched recursively, and for one large file.
# usage: lint_jobs.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") data=$2
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$data"
files=()
for round in 1 2 3; do
  files+=(bake.gltf clean.gltf cycle.gltf embedded.gltf groups.obj info-only.gltf odd-values.gltf
          scene.glb scene.gltf singular.gltf two-parents.gltf)
  [ $round = 2 ] && files+=(missing.gltf)
done
failed=0
same_as_j1() {  # NAME JOBS... -- LINT_ARGS...
  local name=$1 jobs=() j part
  shift
  while [ "$1" != -- ]; do jobs+=("$1"); shift; done
  shift
  for j in 1 "${jobs[@]}"; do
    local status=0
    "$shrt" lint -j "$j" "$@" >"$out/$j.out" 2>"$out/$j.err" || status=$?
    echo $status >"$out/$j.status"
  done
  for j in "${jobs[@]}"; do
    for part in out err status; do
      cmp -s "$out/1.$part" "$out/$j.$part" || { echo "$name: -j $j std$part differs from -j 1"; failed=1; }
    done
  done
}
for format in text json sarif github; do
  same_as_j1 "$format" 2 5 -- --format $format --enable identity-matrix --fail-on info "${files[@]}"
  [ "$(cat "$out/1.status")" = 3 ] || { echo "$format: exit status $(cat "$out/1.status"), expected 3"; failed=1; }
  grep -q "missing.gltf" "$out/1.err" || { echo "$format: no error line for missing.gltf"; failed=1; }
  [ "$(grep -c "odd-values.gltf" "$out/1.out")" -ge 3 ] || { echo "$format: the other files are not all reported"; failed=1; }
  same_as_j1 "$format, a folder" 2 3 -- --format $format .
done
node_chain 3000 >"$out/big.gltf"
for format in text json sarif github; do
  same_as_j1 "big.gltf --format $format" 2 3 -- --format $format "$out/big.gltf" "$out/big.gltf"
done
[ "$(grep -c 'matrix-not-trs' "$out/1.out")" -ge 2000 ] || { echo "big.gltf: not every sheared node reported"; failed=1; }
[ $failed = 0 ] && echo "lint -j 2 and more give the bytes of -j 1 in every format"
exit $failed
