#!/usr/bin/env bash
# The layering of ARCHITECTURE.md's code map, checked on the #include lines of src/: each
# folder includes only the folders listed for it here (the layers before it, less what the
# code map says it must never include). A file that includes upward fails the test, with
# the line named. The check is also run on a copy with one deliberate upward include,
# which it must find, so that it cannot pass by finding nothing.
# Usage: layers.sh SRC_DIR
set -euo pipefail
src=$1
declare -A allowed=(
  [math]=""
  [parallel]=""
  [io]=""
  [text]="math parallel"
  [obj]="io math text"
  [codec]=""
  [gltf]="codec io math text"
  [ops]="math parallel io text obj codec gltf"
  [report]="math parallel io text obj codec gltf ops"
  [cli]="math parallel io text obj codec gltf ops report"
  [commands]="math parallel io text obj codec gltf ops report cli"
)

# Prints each include of a folder not allowed to the including one: FILE:LINE: #include.
upward() {  # SRC_DIR
  local dir=$1 layer file
  for layer in "${!allowed[@]}"; do
    [ -d "$dir/$layer" ] || continue
    grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"[a-z_]+/' "$dir/$layer" --include='*.hpp' --include='*.cpp' |
      while IFS= read -r line; do
        file=${line%%:*}
        to=$(sed -E 's/.*#[[:space:]]*include[[:space:]]*"([a-z_]+)\/.*/\1/' <<<"$line")
        [ "$to" = "$layer" ] && continue
        [ -n "${allowed[$to]+known}" ] || continue  # not a folder of src/
        [[ " ${allowed[$layer]} " == *" $to "* ]] || echo "${line#"$dir/"}  ($layer/ may not include $to/)"
      done
  done
}

for layer in "${!allowed[@]}"; do
  [ -d "$src/$layer" ] || { echo "layers.sh: no folder $layer/ under $src: update the table" >&2; exit 1; }
done
for dir in "$src"/*/; do
  name=$(basename "$dir")
  [ -n "${allowed[$name]+known}" ] || { echo "layers.sh: $name/ is not in the table: give it its place" >&2; exit 1; }
done

found=$(upward "$src")
if [ -n "$found" ]; then
  echo "includes against the layering (ARCHITECTURE.md, code map):" >&2
  echo "$found" >&2
  exit 1
fi

# The check itself: an include of gltf/ from math/ is found.
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir -p "$scratch/math" "$scratch/gltf"
printf '#include "math/types.hpp"\n#include "gltf/document.hpp"\n' >"$scratch/math/upward.hpp"
[ -n "$(upward "$scratch")" ] || { echo "layers.sh: a deliberate upward include went unnoticed" >&2; exit 1; }
echo "ok: every include of src/ goes down the layers"
