#!/usr/bin/env bash
# With more than one thread, `shrt bake` makes large normals, tangents and index lists while
# it writes the output. Whatever the outcome, -j 2 gives the files, report, diagnostics and
# exit status of -j 1, which makes everything first: for a scene it bakes (GLB, and .gltf
# with its .bin) and one it must refuse (a NaN normal), which leaves no output, no
# temporary file, and nothing written into a FIFO standing where the .bin would go.
# usage: bake_later.sh SHRT MAKE_BIG_SCENE
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") gen=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$out"
failed=0
"$gen" --nodes 20 --meshes 4 --vertices 20000 --morph good.glb 2>/dev/null
"$gen" --nodes 20 --meshes 4 --vertices 20000 --nan-normal bad.glb 2>/dev/null
for input in good bad; do
  for ext in glb gltf; do
    for jobs in 1 2; do
      run=j$jobs-$input-$ext
      mkdir "$run"
      status=0
      (cd "$run" && "$shrt" bake "../$input.glb" -o "out.$ext" -j $jobs --report json) \
        >"$run.report" 2>"$run.err" || status=$?
      echo $status >"$run.status"
    done
    for part in report err status; do
      cmp -s "j1-$input-$ext.$part" "j2-$input-$ext.$part" ||
        { echo "$input to .$ext: -j 2 $part differs from -j 1"; failed=1; }
    done
    diff -r "j1-$input-$ext" "j2-$input-$ext" >/dev/null ||
      { echo "$input to .$ext: -j 2 wrote other files than -j 1"; failed=1; }
  done
done
for ext in glb gltf; do
  [ "$(cat "j2-good-$ext.status")" = 0 ] || { echo "good to .$ext: exit status $(cat "j2-good-$ext.status")"; failed=1; }
  [ "$(cat "j2-bad-$ext.status")" = 3 ] || { echo "bad to .$ext: exit status $(cat "j2-bad-$ext.status")"; failed=1; }
  [ -z "$(ls -A "j2-bad-$ext")" ] || { echo "bad to .$ext: left $(ls -A "j2-bad-$ext")"; failed=1; }
  grep -q 'accessors\[16\] element 10000 holds NaN or infinity, which cannot be baked$' "j2-bad-$ext.err" ||
    { echo "bad to .$ext: $(cat "j2-bad-$ext.err")"; failed=1; }
done
[ -s j2-good-gltf/out.bin ] || { echo "good to .gltf: no .bin"; failed=1; }

# A FIFO where the .bin goes is written to directly, so nothing may be made later: the
# refusal comes before anything is written into it, as with -j 1.
mkdir fifo
mkfifo fifo/out.bin
cat fifo/out.bin >captured &
reader=$!
status=0
"$shrt" bake bad.glb -o fifo/out.gltf -j 2 2>/dev/null || status=$?
exec 3<>fifo/out.bin  # lets the reader's open return if shrt never opened the FIFO (never blocks)
exec 3>&-
wait $reader
[ $status = 3 ] || { echo "bad to a FIFO .bin: exit status $status"; failed=1; }
[ ! -s captured ] || { echo "bad to a FIFO .bin: $(wc -c <captured) bytes written into it"; failed=1; }
exit $failed
