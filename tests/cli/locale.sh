#!/usr/bin/env bash
# Hermetic output: the same bytes with the environment's locale German (decimal comma,
# other collation) as with it C, for every command that prints numbers or writes files.
# shrt never calls setlocale, so this shows that nothing takes the locale from the
# environment; what shrt's functions write with the process's locales German is
# tests/unit/locale_test.cpp's to check.
# usage: locale.sh SHRT TESTS_DATA_DIR
set -euo pipefail
shrt=$1 data=$2
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
if ! locale -a 2>/dev/null | grep -qix 'de_DE.utf8'; then
  echo "the de_DE.UTF-8 locale is missing: .ci/deps generates it"
  exit 1
fi
run_all() {  # $1: folder for the outputs
  mkdir -p "$1"
  "$shrt" inspect "$data/scene.gltf" --world >"$1/inspect.txt"
  "$shrt" inspect "$data/scene.glb" --format json --order zyx,xyz --frame intrinsic >"$1/inspect.json"
  "$shrt" inspect "$data/scene.gltf" --format csv >"$1/inspect.csv"
  "$shrt" lint "$data" --format sarif --fail-on never >"$1/lint.sarif"
  "$shrt" decompose 1.5 0 0 0 0 2.25 0 0 0 0 -0.5 0 1e-7 2 3 1 --format json >"$1/decompose.json"
  "$shrt" compose --translate 0.1,0.2,0.3 --rotate 10.5,20,30 --scale 1.5 >"$1/compose.txt"
  "$shrt" rewrite "$data/scene.gltf" -o "$1/rewrite.glb" --shear split -q
  "$shrt" bake "$data/bake.gltf" -o "$1/bake.gltf" -q
}
LC_ALL=C run_all "$out/c"
LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 run_all "$out/de"
if diff -r "$out/c" "$out/de"; then echo "the same bytes under C and de_DE.UTF-8"; else exit 1; fi
