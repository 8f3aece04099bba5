#!/usr/bin/env bash
# Names as Windows users type them, with a drive letter and `\` between folders: shrt reads
# and writes through them, and its depfile names every file with `/` (one spelling for a
# file named on the command line and by a URI; Make compares names as text, Ninja takes
# either). Run by the Windows build only, under Wine, whose drive Z: is the Unix root.
# usage: windows_paths.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$(realpath "$1") data=$(realpath "$2")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
failed=0
fail() { echo "FAIL: $*"; failed=1; }
windows() { local p=${1//\//\\}; echo "Z:$p"; }  # /tmp/x/y as Z:\tmp\x\y

root=$(cd "$out" && pwd -P)
mkdir "$root/in dir" "$root/o"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$root/in dir/"

"$shrt" rewrite "$(windows "$root/in dir/scene.gltf")" --to matrix -q -o "$(windows "$root/o/a.gltf")" \
  --depfile "$(windows "$root/o/a.d")" || fail "rewrite with drive letters"
want="Z:$root/o/a.gltf: Z:$root/in\\ dir/scene.gltf Z:$root/in\\ dir/scene.bin Z:$root/in\\ dir/checker\\ tex.png"
[ "$(cat "$root/o/a.d" 2>/dev/null)" = "$want" ] || fail "depfile: '$(cat "$root/o/a.d" 2>/dev/null)', expected '$want'"
for f in a.gltf scene.bin "checker tex.png"; do
  [ -f "$root/o/$f" ] || fail "rewrite did not write o/$f"
done

cd "$root"
"$shrt" bake 'in dir\scene.gltf' -q -o 'o\b.gltf' --depfile 'o\b.d' || fail "bake with relative names and \\"
want='o/b.gltf: in\ dir/scene.gltf in\ dir/scene.bin in\ dir/checker\ tex.png'
[ "$(cat o/b.d 2>/dev/null)" = "$want" ] || fail "depfile: '$(cat o/b.d 2>/dev/null)', expected '$want'"

got=$("$shrt" inspect "$(windows "$root/in dir/scene.gltf")" --format csv) || fail "inspect with a drive letter"
[ "$(grep -c . <<<"$got")" -gt 1 ] || fail "inspect printed no rows: $got"
status=0
got=$("$shrt" lint "$(windows "$root/in dir")" --format json) || status=$?
[ $status -le 1 ] || fail "lint of a folder with a drive letter exited $status"
grep -q 'scene.gltf' <<<"$got" || fail "lint of the folder does not name scene.gltf: $got"

[ $failed -eq 0 ] && echo "drive letters and \\ read and written; depfiles name files with /"
exit $failed
