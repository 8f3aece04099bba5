#!/usr/bin/env bash
# cmake --install into a temporary prefix: the installed binary runs, `man -l` reads the
# installed page, a project finds the package and its shrt_add_asset() steps rerun when
# an asset's external buffer changes. (The .deb: package.sh.)
# usage: install.sh BUILD_DIR SOURCE_DIR TESTS_DATA_DIR
set -euo pipefail
build=$(realpath "$1") source=$(realpath "$2") data=$(realpath "$3")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
failed=0
cmake --install "$build" --prefix "$out/prefix" >/dev/null
[[ $("$out/prefix/bin/shrt" --version) =~ ^shrt\ [0-9.]+$ ]] || { echo "installed shrt --version failed"; failed=1; }
page=$(find "$out/prefix" -name shrt.1)
[ -n "$page" ] || { echo "no man page installed"; exit 1; }
text=$(man -l "$page" 2>/dev/null | col -b)
grep -q 'shrt bake' <<<"$text" || { echo "man -l cannot read the installed page"; failed=1; }

mkdir -p "$out/scenes"
cp "$data/scene.gltf" "$data/scene.bin" "$data/checker tex.png" "$out/scenes/"
cmake -S "$source/tests/cmake_package" -B "$out/use" -G Ninja -DCMAKE_PREFIX_PATH="$out/prefix" \
  -DSCENE_DIR="$out/scenes" >/dev/null
cmake --build "$out/use" >/dev/null
for f in assets/scene.gltf assets/scene-baked.glb; do
  [ -s "$out/use/$f" ] || { echo "shrt_add_asset did not make $f"; failed=1; }
done
[ -z "$(cmake --build "$out/use" | grep 'shrt ')" ] || { echo "a second build reran shrt"; failed=1; }
sleep 1
touch "$out/scenes/scene.bin"
reran=$(cmake --build "$out/use" | grep -c 'shrt ' || true)
[ "$reran" = 2 ] || { echo "touching scene.bin reran $reran steps, expected 2"; failed=1; }

if [ $failed -eq 0 ]; then echo "installed, found by find_package, shrt_add_asset reruns on a changed buffer"; fi
exit $failed
