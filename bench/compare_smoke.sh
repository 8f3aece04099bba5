#!/usr/bin/env bash
# CTest bench.compare-smoke: bench/compare at SCALE=smoke without peers (a few seconds) must
# print a table row for shrt in every scenario, a verdict line for each, and no failure.
#   bench/compare_smoke.sh BUILD_DIR
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
out=$(mktemp)
trap 'rm -f "$out"' EXIT
SCALE=smoke NO_PEERS=1 RUNS=${RUNS:-3} SCENARIOS="1 2 3a 3b 4 5 6 7a 7b 8 9a 9b" SHRT_BUILD_DIR=$1 "$here/compare" >"$out"
cat "$out"
status=0
for id in 1 2 3a 3b 4 5 6 7a 7b 8 9a 9b; do
  grep -Eq "^\| $id\. [^|]+ \| \`shrt [^|]+ \| [0-9.]+ \| [0-9.]+ \| 1\.00 \|$" "$out" ||
    { echo "compare_smoke: no shrt row for scenario $id" >&2; status=1; }
  grep -Eq "^- $id\. [^:]+: .*target" "$out" ||
    { echo "compare_smoke: no verdict line for scenario $id" >&2; status=1; }
done
# shellcheck disable=SC2016  # the backticks are Markdown
grep -Eq '^\| 3a\. [^|]+ \| `cp` \(baseline\) \| [0-9.]+ \|' "$out" || { echo "compare_smoke: no cp baseline in 3a" >&2; status=1; }
if grep -q '| failed' "$out"; then echo "compare_smoke: a row says failed" >&2; status=1; fi
exit $status
