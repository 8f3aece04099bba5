#!/usr/bin/env bash
# File names outside ASCII, in arguments, in URIs, in folders listed by lint, in outputs
# and depfiles: shrt reads and writes them as the bytes (UTF-8) they are, on Windows too,
# where the program gets its command line and opens its files through the wide API.
# usage: unicode_names.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$(realpath "$1") data=$(realpath "$2")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
failed=0
fail() { echo "FAIL: $*"; failed=1; }

dir="$out/Ordner Ä"
mkdir -p "$dir"
# The scene with its buffer and image renamed, and their URIs percent-encoded to match.
sed -e 's/"scene.bin"/"Daten%20%C3%A4.bin"/' -e 's/"checker%20tex.png"/"%E7%B4%8B%E7%90%86.png"/' \
  "$data/scene.gltf" >"$dir/Szene 日本.gltf"
grep -q 'Daten%20%C3%A4.bin' "$dir/Szene 日本.gltf" && grep -q '%E7%B4%8B%E7%90%86.png' "$dir/Szene 日本.gltf" ||
  { echo "scene.gltf no longer names scene.bin and 'checker tex.png' as this test expects"; exit 1; }
cp "$data/scene.bin" "$dir/Daten ä.bin"
cp "$data/checker tex.png" "$dir/紋理.png"

cd "$out"
got=$("$shrt" inspect "Ordner Ä/Szene 日本.gltf" --format csv 2>&1) || fail "inspect: $got"
name=$(printf '%s\n' "$got" | sed -n 2p | cut -d, -f1)
[ "$name" = "Ordner Ä/Szene 日本.gltf" ] || fail "inspect names the file as '$name'"

# An output in another folder: the buffer and image are copied beside it, named as before.
mkdir "Ausgabe ö"
"$shrt" rewrite "Ordner Ä/Szene 日本.gltf" --to matrix -q -o "Ausgabe ö/Ergebnis 出力.gltf" \
  --depfile "Ausgabe ö/Ergebnis 出力.d" || fail "rewrite to another folder"
for f in "Ergebnis 出力.gltf" "Daten ä.bin" "紋理.png"; do
  [ -f "Ausgabe ö/$f" ] || fail "rewrite did not write 'Ausgabe ö/$f'"
done
cmp -s "Ordner Ä/Daten ä.bin" "Ausgabe ö/Daten ä.bin" || fail "the copied buffer differs"
want='Ausgabe\ ö/Ergebnis\ 出力.gltf: Ordner\ Ä/Szene\ 日本.gltf Ordner\ Ä/Daten\ ä.bin Ordner\ Ä/紋理.png'
[ "$(cat "Ausgabe ö/Ergebnis 出力.d" 2>/dev/null)" = "$want" ] ||
  fail "depfile: '$(cat "Ausgabe ö/Ergebnis 出力.d" 2>/dev/null)', expected '$want'"

# A GLB output takes the buffer and image in; lint finds the files of a folder by name.
"$shrt" bake -q "Ordner Ä/Szene 日本.gltf" -o "Ausgabe ö/gebacken ß.glb" || fail "bake to .glb"
got=$("$shrt" lint "Ausgabe ö" --format json 2>&1) || true
for f in "Ausgabe ö/Ergebnis 出力.gltf" "Ausgabe ö/gebacken ß.glb"; do
  printf '%s' "$got" | grep -qF "\"$f\"" || fail "lint of the folder does not name '$f': $got"
done
[ -z "$(ls -A "Ausgabe ö" | grep '^\.' || true)" ] || fail "a temporary file was left: $(ls -A "Ausgabe ö")"

[ $failed -eq 0 ] && echo "names outside ASCII read, written, copied and listed as given"
exit $failed
