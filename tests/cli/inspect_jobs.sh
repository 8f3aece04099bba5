#!/usr/bin/env bash
# `shrt inspect -j N` writes the same bytes, diagnostics and exit status as -j 1, in every
# format, with an unreadable file among many (its error on stderr, exit 3, the others
# still reported), for one file large enough that its rows are made on several threads,
# and with --animations --keys, whose channels are made on several.
# usage: inspect_jobs.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") data=$2
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$data"
files=()
for round in 1 2 3 4; do
  files+=(scene.gltf embedded.gltf scene.glb cycle.gltf odd-values.gltf two-parents.gltf)
  [ $round = 2 ] && files+=(missing.gltf)
done
failed=0
for format in text json jsonl csv; do
  for jobs in 1 2 5; do
    status=0
    "$shrt" inspect -j $jobs --world --format $format "${files[@]}" >"$out/$jobs.out" 2>"$out/$jobs.err" || status=$?
    echo $status >"$out/$jobs.status"
  done
  for jobs in 2 5; do
    for part in out err status; do
      cmp -s "$out/1.$part" "$out/$jobs.$part" || { echo "$format: -j $jobs std$part differs from -j 1"; failed=1; }
    done
  done
  [ "$(cat "$out/1.status")" = 3 ] || { echo "$format: exit status $(cat "$out/1.status"), expected 3"; failed=1; }
  grep -qx "shrt: error: missing.gltf: cannot open: No such file or directory" "$out/1.err" ||
    { echo "$format: no error line for missing.gltf"; failed=1; }
  [ "$(grep -c "odd-values.gltf" "$out/1.out")" -ge 4 ] || { echo "$format: the other files are not all reported"; failed=1; }
done
# 5000 nodes in a chain: rows made in blocks of 1024.
node_chain 5000 >"$out/big.gltf"
# text: the table's columns as wide as the widest cell of any block (n4999, in the last).
for format in text json jsonl csv; do
  for jobs in 1 2 3; do
    "$shrt" inspect -j $jobs --world --format $format "$out/big.gltf" >"$out/big.$jobs" 2>&1 ||
      { echo "big.gltf --format $format -j $jobs failed"; failed=1; }
  done
  for jobs in 2 3; do
    cmp -s "$out/big.1" "$out/big.$jobs" || { echo "big.gltf --format $format: -j $jobs differs from -j 1"; failed=1; }
  done
done
[ "$(wc -l <"$out/big.1")" = 5001 ] || { echo "big.gltf --format csv: not a header and 5000 rows"; failed=1; }
# --animations: each channel's text made on the workers, handed on in channel order.
for format in text json jsonl csv; do
  for jobs in 1 2 3; do
    status=0
    "$shrt" inspect -j $jobs --animations --keys --format $format animations.gltf scene.gltf missing.gltf bake.gltf \
      >"$out/anim.$jobs" 2>"$out/anim.$jobs.err" || status=$?
    [ $status = 3 ] || { echo "--animations --format $format -j $jobs: exit status $status, expected 3"; failed=1; }
  done
  for jobs in 2 3; do
    cmp -s "$out/anim.1" "$out/anim.$jobs" && cmp -s "$out/anim.1.err" "$out/anim.$jobs.err" ||
      { echo "--animations --keys --format $format: -j $jobs differs from -j 1"; failed=1; }
  done
  # the last of Spinner's keys (its Euler angle at 360) and the last file
  grep -q "360" "$out/anim.1" && grep -q "bake.gltf" "$out/anim.1" ||
    { echo "--animations --format $format: a channel or file missing"; failed=1; }
done
[ $failed = 0 ] && echo "inspect -j 2 and more give the bytes of -j 1 in every format, also for a large file"
exit $failed
