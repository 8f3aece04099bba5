#!/usr/bin/env bash
# The package the build makes (cpack: a .deb on Linux, a zip on Windows), unpacked into a
# temporary folder as a user would install it: it holds what it should, and the program in
# it prints its version and passes a golden case (the Windows one under the emulator).
# usage: package.sh BUILD_DIR GOLDEN_DIR [EMULATOR...]
set -euo pipefail
build=$(realpath "$1") golden=$(realpath "$2")
shift 2
emulator=("$@")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
failed=0
fail() { echo "$*"; failed=1; }

(cd "$out" && cpack --config "$build/CPackConfig.cmake" -B "$out/package" >"$out/cpack.log" 2>&1) ||
  { cat "$out/cpack.log"; exit 1; }
mkdir "$out/root"
deb=$(find "$out/package" -maxdepth 1 -name 'shrt_*.deb')
zip=$(find "$out/package" -maxdepth 1 -name 'shrt-*-windows-x86_64.zip')
if [ -n "$deb" ]; then
  depends=$(dpkg-deb -f "$deb" Depends)
  for lib in libc6 libstdc++6; do
    grep -q "$lib" <<<"$depends" || fail "the .deb does not depend on $lib: $depends"
  done
  dpkg-deb -x "$deb" "$out/root"
  for f in usr/bin/shrt usr/share/man/man1/shrt.1 usr/share/doc/shrt/LICENSE; do
    [ -f "$out/root/$f" ] || fail "the .deb has no $f"
  done
  program=$out/root/usr/bin/shrt
elif [ -n "$zip" ]; then
  (cd "$out/root" && cmake -E tar xf "$zip")
  folder=$(basename "$zip" .zip)
  listing=$(cd "$out/root" && find . -type f | LC_ALL=C sort | tr '\n' ' ')
  want="./$folder/LICENSE.txt ./$folder/shrt.exe ./$folder/shrt.txt "
  [ "$listing" = "$want" ] || fail "the zip holds: $listing; expected: $want"
  grep -q '^ *shrt bake \[OPTIONS\] FILE -o OUT$' "$out/root/$folder/shrt.txt" ||
    fail "shrt.txt does not read as the manual"
  grep -q '^MIT License$' "$out/root/$folder/LICENSE.txt" || fail "LICENSE.txt is not the licence"
  # Linked statically: a Windows machine without MinGW has none of its DLLs.
  imports=$(x86_64-w64-mingw32-objdump -p "$out/root/$folder/shrt.exe" | sed -n 's/^\tDLL Name: //p')
  grep -qiE 'libstdc|libgcc|libwinpthread' <<<"$imports" &&
    fail "shrt.exe needs MinGW's DLLs: $(tr '\n' ' ' <<<"$imports")"
  program=$out/root/$folder/shrt.exe
else
  echo "cpack made neither a .deb nor a Windows zip: $(ls "$out/package")"
  exit 1
fi

version=$("${emulator[@]}" "$program" --version)
[ "$version" = "$(cat "$golden/version/stdout")" ] || fail "the packaged shrt --version printed '$version'"
emulator_list=$(IFS=';'; echo "${emulator[*]}")
cmake -DSHRT="$program" -DCASE="$golden/inspect-text" "-DSHRT_EMULATOR=$emulator_list" \
  -P "$golden/run_case.cmake" >"$out/case.log" 2>&1 ||
  { cat "$out/case.log"; fail "the packaged shrt fails the golden case inspect-text"; }
if [ $failed -eq 0 ]; then echo "packaged as $(basename "${deb:-$zip}"), unpacked, runs: $version"; fi
exit $failed
