#!/usr/bin/env bash
# `shrt apply` end to end:
# - every glTF it writes from the test scenes passes the Khronos glTF-Validator with no
#   errors, tinygltf reads its accessors as shrt does, two runs give the same bytes, and
#   the document differs from the input only in its scenes and the nodes appended;
# - OBJ output appears atomically: nothing is left behind by a bad line or a failed write,
#   --in-place replaces the file, and standard input gives the same bytes as the file.
# usage: apply_outputs.sh SHRT TESTS_DATA_DIR VALIDATOR_DIR TINYGLTF_CHECK
set -euo pipefail
shrt=$1 data=$2 validator=$3 tinygltf_check=$4
# shellcheck source=output_checks.sh
. "$(dirname "$0")/output_checks.sh"
validate_variants apply "--preset z-up-to-y-up" "--preset y-up-to-z-up" "--scale -1,1,1 --translate 1,2,3" \
  "--preset y-up-to-z-up --bake" "--shear 0.5,0,0" "--rotate 10,20,30 --order zyx --scale 2,1,0.5" "--quaternion 0,0,1,1 --scale 0,1,1"

# Same format in and out: only `scenes` changed and nodes appended; every other member,
# and every old node, is the input's.
"$shrt" apply "$data/scene.gltf" -o "$out/same.gltf" --preset z-up-to-y-up -q
"$tinygltf_check" "$out/same.gltf" >/dev/null || failed=1
node -e '
  const fs = require("fs");
  const [a, b] = process.argv.slice(1).map((f) => JSON.parse(fs.readFileSync(f, "utf8")));
  const same = (x, y) => JSON.stringify(x) === JSON.stringify(y);
  let ok = same(a.nodes, b.nodes.slice(0, a.nodes.length)) && b.nodes.length === a.nodes.length + 1;
  for (const key of new Set([...Object.keys(a), ...Object.keys(b)]))
    if (key !== "nodes" && key !== "scenes" && !same(a[key], b[key])) { console.log("changed: " + key); ok = false; }
  if (!same(Object.keys(a), Object.keys(b))) { console.log("member order changed"); ok = false; }
  if (!ok) { console.log("apply changed more than the scenes and new nodes"); process.exit(1); }
' "$data/scene.gltf" "$out/same.gltf" || failed=1

# OBJ: a small file with every kind of line.
obj=$out/obj
mkdir -p "$obj"
printf '# test\r\nmtllib m.mtl\nv 1 2 3\nvt 0 1\nvn 0 0 1\nf 1/1/1 1/1/1 1/1/1\nv 4 5 6 # end' > "$obj/in.obj"
"$shrt" apply "$obj/in.obj" -o "$obj/file.obj" --preset z-up-to-y-up
"$shrt" apply - -o "$obj/stdin.obj" --preset z-up-to-y-up < "$obj/in.obj"
cat "$obj/in.obj" | "$shrt" apply - -o - --preset z-up-to-y-up > "$obj/pipe.obj"
printf '# test\r\nmtllib m.mtl\nv 1 3 -2\nvt 0 1\nvn 0 1 0\nf 1/1/1 1/1/1 1/1/1\nv 4 6 -5 # end' > "$obj/want.obj"
for f in file stdin pipe; do cmp -s "$obj/$f.obj" "$obj/want.obj" || { echo "OBJ by $f differs from the expected bytes"; failed=1; }; done
# A name without .obj is recognised by its bytes.
cp "$obj/in.obj" "$obj/model.txt"
"$shrt" apply "$obj/model.txt" -o "$obj/model.out" --preset z-up-to-y-up
cmp -s "$obj/model.out" "$obj/want.obj" || { echo "OBJ without .obj was not recognised"; failed=1; }

# A bad line: exit 3, the line named, no output file and no temporary file left.
printf 'v 1 2 3\nv 1 2 oops\n' > "$obj/bad.obj"
set +e
"$shrt" apply "$obj/bad.obj" -o "$obj/bad-out.obj" --scale 2 2>"$obj/err"
status=$?
set -e
[ $status -eq 3 ] || { echo "bad OBJ line: exit $status, expected 3"; failed=1; }
grep -q "bad.obj:2: v: 'oops' is not a number" "$obj/err" || { echo "bad OBJ line: message: $(cat "$obj/err")"; failed=1; }
[ ! -e "$obj/bad-out.obj" ] || { echo "bad OBJ line: output written"; failed=1; }
ls -a "$obj" | grep -q shrt- && { echo "a temporary file was left behind"; failed=1; }
# A failed write: exit 4, the target left as it was.
if [ -w /dev/full ]; then
  set +e
  "$shrt" apply "$obj/in.obj" -o /dev/full --scale 2 2>"$obj/err"
  status=$?
  set -e
  [ $status -eq 4 ] || { echo "write to /dev/full: exit $status, expected 4 ($(cat "$obj/err"))"; failed=1; }
fi
mkdir -p "$obj/ro"
chmod a-w "$obj/ro"
if ! touch "$obj/ro/probe" 2>/dev/null; then  # root may write anyway
  set +e
  "$shrt" apply "$obj/in.obj" -o "$obj/ro/out.obj" --scale 2 2>"$obj/err"
  status=$?
  set -e
  [ $status -eq 4 ] || { echo "read-only folder: exit $status, expected 4"; failed=1; }
fi
chmod u+w "$obj/ro"
# --in-place on several files replaces each and leaves nothing else.
cp "$obj/in.obj" "$obj/p1.obj"
cp "$obj/in.obj" "$obj/p2.obj"
"$shrt" apply --in-place "$obj/p1.obj" "$obj/p2.obj" --preset z-up-to-y-up
for f in p1 p2; do cmp -s "$obj/$f.obj" "$obj/want.obj" || { echo "--in-place $f.obj differs"; failed=1; }; done
ls -a "$obj" | grep -q shrt- && { echo "--in-place left a temporary file"; failed=1; }
# -o naming the input, through a link, is refused.
ln -s p1.obj "$obj/link.obj"
if "$shrt" apply "$obj/p1.obj" -o "$obj/link.obj" --scale 2 2>/dev/null; then
  echo "-o through a symlink to the input was not refused"; failed=1
fi

echo "$checked glTF outputs validated; OBJ checks done"
exit $failed
