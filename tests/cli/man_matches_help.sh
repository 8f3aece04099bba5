#!/usr/bin/env bash
# The man page and `shrt COMMAND --help` list the same options for every command: each
# option --help shows has a tagged paragraph in the command's section of the page, and
# each option the section describes is one --help shows; and every lint check that
# `shrt lint --help` lists is named in the page.
# usage: man_matches_help.sh SHRT MAN_PAGE
set -euo pipefail
shrt=$1 page=$2
text=$(MANWIDTH=200 man -l "$page" 2>/dev/null | col -b)
options() { grep -oE -- '(^|[ ,])--?[a-zA-Z][a-zA-Z-]*' | sed 's/^[ ,]*//' | sort -u; }
commands=$("$shrt" --help | awk '/^Subcommands:/{on=1; next} on && /^  [a-z]/{print $1}')
[ -n "$commands" ] || { echo "no commands in 'shrt --help'"; exit 1; }
failed=0
for cmd in $commands; do
  help=$("$shrt" "$cmd" --help | grep -E '^  -' | sed -E 's/^  //; s/ {2,}.*//; s/[ :=].*//' | tr ',' '\n' | options)
  section=$(awk -v c="   shrt $cmd " 'index($0, c) == 1 {on=1; next} on && /^   shrt [a-z]+ / {on=0} on && /^[A-Z]/ {on=0} on' <<<"$text")
  [ -n "$section" ] || { echo "$cmd: no section 'shrt $cmd ...' in the man page"; failed=1; continue; }
  described=$(grep -E '^       -' <<<"$section" | sed -E 's/^ +//; s/ [^-].*//' | tr ',' '\n' | options)
  only_help=$(comm -23 <(echo "$help") <(echo "$described"))
  only_man=$(comm -13 <(echo "$help") <(echo "$described"))
  [ -z "$only_help" ] || { echo "$cmd: in --help, not in the man page: $(echo $only_help)"; failed=1; }
  [ -z "$only_man" ] || { echo "$cmd: in the man page, not in --help: $(echo $only_man)"; failed=1; }
done
checks=$("$shrt" lint --help | awk '/^Checks/{on=1; next} on && /^  [a-z]/{print $1}')
[ -n "$checks" ] || { echo "no checks in 'shrt lint --help'"; failed=1; }
for id in $checks; do
  grep -qwF -- "$id" <<<"$text" || { echo "lint: check $id is in --help, not in the man page"; failed=1; }
done
if [ $failed -eq 0 ]; then echo "man page and --help agree for: $(echo $commands), and the $(echo "$checks" | wc -l) lint checks"; fi
exit $failed
