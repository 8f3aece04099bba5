#!/usr/bin/env bash
# A large input written to while inspect reads its nodes again for the report (its rows
# come from the mapped file) is told of: one error line after the report, exit status 3.
# inspect is held on a full pipe, its report far from written, while the file changes.
# An unchanged file gives status 0 and no diagnostic.
# usage: inspect_changed_file.sh SHRT
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir"
# 40,000 nodes, some 2 MB of JSON: mapped, and viewed rather than copied.
awk 'BEGIN { printf "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
             for (i = 0; i < 40000; i++) printf "%s{\"name\": \"n%d\", \"translation\": [1, 2, 3]}", (i ? ", " : ""), i;
             print "]}" }' >big.gltf
failed=0
status=0
"$shrt" inspect --format jsonl -j 1 big.gltf >/dev/null 2>same.err || status=$?
[ $status = 0 ] && [ ! -s same.err ] || { echo "unchanged: status $status, stderr: $(head -2 same.err)"; failed=1; }

set +e
"$shrt" inspect --format jsonl -j 1 big.gltf 2>changed.err | {
  head -c 100000 >/dev/null                                         # inspect is now blocked on the pipe
  printf '9' | dd of=big.gltf bs=1 seek=100 conv=notrunc status=none  # same size, a digit other
  cat >/dev/null
}
status=${PIPESTATUS[0]}
set -e
expected="shrt: error: big.gltf: the file changed while it was being read: its report may be wrong"
[ "$status" = 3 ] || { echo "changed: status $status, expected 3"; failed=1; }
[ "$(cat changed.err)" = "$expected" ] || { echo "changed: stderr '$(head -2 changed.err)'"; failed=1; }
[ $failed = 0 ] && echo "inspect: a file changed while its report was written is told of, status 3"
exit $failed
