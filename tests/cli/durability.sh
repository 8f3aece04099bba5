#!/usr/bin/env bash
# Which files shrt syncs (CLI.md, Output): none for a new output or one that replaces an
# earlier output; with --in-place every file written (each may replace an input) before its
# rename and its folder after; with --fsync every file written, the depfile too, and the
# parent of every folder made for them. Each case runs shrt under strace, which names the
# file of each descriptor synced (-y): the list of files and folders synced, in order, is
# compared with the one expected, and a case without sync must make no sync_file_range call
# either (it only ever served a sync to come). Exits 77 (skipped) where strace cannot trace,
# as in a container that does not permit ptrace.
# usage: durability.sh SHRT TESTS_DATA_DIR MAKE_BIG_SCENE
set -euo pipefail
abs() { echo "$(cd "$(dirname "$1")" && pwd)/$(basename "$1")"; }
shrt=$(abs "$1") data=$(cd "$2" && pwd) gen=$(abs "$3")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
if ! command -v strace >/dev/null 2>&1; then
  echo "strace is not installed: run .ci/deps"
  exit 1
fi
if ! strace -f -qq -o /dev/null true 2>"$out/strace-err"; then
  echo "skipped: strace cannot trace here ($(head -1 "$out/strace-err"))"
  exit 77
fi
root=$(cd "$out" && pwd -P)
cd "$root"
failed=0 checked=0

# A fresh copy of the inputs for each case: in/ holds scene.gltf (scene.bin, "checker
# tex.png" beside it) and groups.obj, nested/ the same scene with its image in tex/,
# big.glb an output larger than the 8 MiB step of sync_file_range; o/ and d/ are empty.
"$gen" --nodes 20 --meshes 2 --vertices 200000 "$root/big.glb" 2>/dev/null
[ "$(stat -c %s big.glb)" -gt $((8 << 20)) ] || { echo "big.glb is smaller than 8 MiB"; exit 1; }
fresh() {
  rm -rf in nested o d
  mkdir -p in nested/tex o d
  cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$data/groups.obj" in/
  sed 's|"checker%20tex.png"|"tex/checker%20tex.png"|' "$data/scene.gltf" >nested/scene.gltf
  grep -q 'tex/checker%20tex.png' nested/scene.gltf || { echo "nested/scene.gltf names no tex/ image"; exit 1; }
  cp "$data/scene.bin" nested/
  cp "$data/checker tex.png" nested/tex/
}

# check NAME WANT COMMAND...: runs shrt COMMAND... in a fresh folder under strace; WANT is
# the files and folders synced, in order, each relative to that folder (a folder ends in
# /, a temporary file is named by its target), joined by ';'. With `previous` set, that
# file is there before, as an earlier output.
previous=
check() {
  local name=$1 want=$2
  shift 2
  fresh
  [ -n "$previous" ] && printf 'previous output\n' >"$previous"
  previous=
  checked=$((checked + 1))
  local status=0
  # LeakSanitizer cannot work under ptrace (the asan preset turns it on): off for this run.
  ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" \
    strace -f -qq -y -e trace=fsync,fdatasync,sync_file_range -o "$out/log" "$shrt" "$@" -q \
    >/dev/null 2>"$out/err" || status=$?
  local problems=()
  [ "$status" = 0 ] || problems+=("exit $status: $(head -3 "$out/err")")
  local synced=() ranges=0 line call path
  while IFS= read -r line; do
    call=$(sed -E 's/^[0-9]+ +([a-z_]+)\(.*$/\1/' <<<"$line")
    [ "$call" = sync_file_range ] && { ranges=$((ranges + 1)); continue; }
    [[ $line =~ \)\ +=\ 0$ ]] || problems+=("failed: $line")
    path=$(sed -E 's/^[0-9]+ +[a-z]+\([0-9]+<(.*)>\) += .*$/\1/' <<<"$line")
    path=${path#"$root"/}
    [ "$path" = "$root" ] && path=.
    if [ -d "$root/$path" ]; then
      path=${path%/}/
    elif [[ $(basename "$path") =~ ^\.(.*)\.shrt-[A-Za-z0-9]{6}$ ]]; then
      local dir
      dir=$(dirname "$path")
      path=${BASH_REMATCH[1]}
      [ "$dir" != . ] && path=$dir/$path
    fi
    synced+=("$path")
  done < <(grep -E '^[0-9]+ +(fsync|fdatasync|sync_file_range)\(' "$out/log")
  local got
  got=$(IFS=';' && echo "${synced[*]}")
  [ "$got" = "$want" ] || problems+=("synced '$got', expected '$want'")
  [ -z "$want" ] && [ "$ranges" -gt 0 ] && problems+=("$ranges sync_file_range calls without a sync")
  if [ ${#problems[@]} -gt 0 ]; then
    echo "FAIL $name: ${problems[*]}"
    failed=$((failed + 1))
  fi
}

# -o: a new output, or one replacing an earlier output, is not synced.
check rewrite-o "" rewrite in/scene.gltf -o in/out.gltf
previous=o/out.glb check rewrite-o-previous "" rewrite in/scene.gltf -o o/out.glb
check rewrite-big "" rewrite big.glb -o o/big.glb
check bake-o-external "" bake in/scene.gltf -o o/out.gltf
check bake-big "" bake big.glb -o o/big.glb
check apply-obj "" apply in/groups.obj -o o/out.obj --translate 1,0,0
check depfile "" rewrite in/scene.gltf -o in/out.gltf --depfile d/out.d
check stdout-fsync "" rewrite in/scene.gltf -o - --fsync

# --fsync: every file written, then its folder once it is renamed into place.
check rewrite-fsync "in/out.gltf;in/" rewrite --fsync in/scene.gltf -o in/out.gltf
check rewrite-big-fsync "o/big.glb;o/" rewrite --fsync big.glb -o o/big.glb
check bake-big-fsync "o/big.glb;o/" bake --fsync big.glb -o o/big.glb
# A .gltf in another folder: the document, its new .bin and the image copied beside it are
# written first, then renamed, the document last.
check bake-fsync-external "o/out.gltf;o/out.bin;o/checker tex.png;o/;o/;o/" \
  bake --fsync in/scene.gltf -o o/out.gltf
# The image's folder is made for it, and the folder holding that one synced.
check bake-fsync-new-folder "o/out.gltf;o/out.bin;o/;o/tex/checker tex.png;o/;o/tex/;o/" \
  bake --fsync nested/scene.gltf -o o/out.gltf
check apply-obj-fsync "o/out.obj;o/" apply --fsync in/groups.obj -o o/out.obj --translate 1,0,0
check depfile-fsync "in/out.gltf;in/;d/out.d;d/" rewrite --fsync in/scene.gltf -o in/out.gltf --depfile d/out.d

# --in-place: every file that may replace an input; the depfile replaces none.
check rewrite-in-place "in/scene.gltf;in/" rewrite --in-place in/scene.gltf
check bake-in-place "in/scene.gltf;in/scene.bin;in/;in/" bake --in-place in/scene.gltf
check apply-obj-in-place "in/groups.obj;in/" apply --in-place in/groups.obj --translate 1,0,0
check depfile-in-place "in/scene.gltf;in/" rewrite --in-place in/scene.gltf --depfile d/out.d
check depfile-in-place-fsync "in/scene.gltf;in/;d/out.d;d/" \
  rewrite --in-place --fsync in/scene.gltf --depfile d/out.d

echo "$((checked - failed)) passed, $failed failed"
[ $failed -eq 0 ]
