#!/usr/bin/env bash
# Every option of `shrt COMMAND --help` is described in that command's section of the
# manual page, and every option the section describes exists.
# usage: man_options.sh SHRT MAN_PAGE
set -euo pipefail
shrt=$1 man=$2
failed=0
for command in inspect lint rewrite apply decompose compose; do
  help=$("$shrt" "$command" --help | grep -E '^ +-' | grep -oE -- '--[a-z][a-z-]*' | sort -u)
  # The tags of the section's .TP/.TQ items: the line after each.
  section=$(awk -v c="$command" '
    /^\.S[SH] / { inside = index($0, "\"shrt " c " ") > 0; next }
    inside && /^\.T[PQ]/ { tag = 1; next }
    inside && tag { print; tag = 0 }' "$man")
  described=$(printf '%s\n' "$section" | sed 's/\\-/-/g' | grep -oE -- '--[a-z][a-z-]*' | sort -u)
  missing=$(comm -23 <(printf '%s\n' "$help") <(printf '%s\n' "$described"))
  extra=$(comm -13 <(printf '%s\n' "$help") <(printf '%s\n' "$described"))
  [ -z "$missing" ] || { echo "$command: in --help, not in the manual: $(echo $missing)"; failed=1; }
  [ -z "$extra" ] || { echo "$command: in the manual, not in --help: $(echo $extra)"; failed=1; }
done
[ $failed -eq 0 ] && echo "the manual describes exactly the options of every command's --help"
exit $failed
