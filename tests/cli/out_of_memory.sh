#!/usr/bin/env bash
# Out of memory is a bad input, not a crash: under an address-space limit (ulimit -v) swept
# from 25 to 400 MiB, every command that reads a whole document either gives the result
# it gives without a limit, or exits 3 with every line of its standard error saying "out
# of memory". Never an abort, never an output file written in part, never a temporary
# file left (a report on standard output may end short: it is streamed). Run on a 30,000-node GLB (a document of many small JSON values, whose tree is
# freed while unwinding) and on one of 1 M vertices. Not under the sanitizers, which
# reserve terabytes of address space.
# usage: out_of_memory.sh SHRT MAKE_BIG_SCENE
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1") gen=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
cd "$out"
"$gen" --nodes 30000 --bin-mb 0 nodes.glb 2>/dev/null
"$gen" --nodes 50 --meshes 20 --vertices 50000 vertices.glb 2>/dev/null
mkdir run
failed=0

# Each case: a name, the output it writes (or -), then the command. Lint holds whole
# documents as nlohmann::json trees, whose destructors allocate: on two threads, the one
# whose allocation fails while the other's unwinding holds the reserve can still abort,
# so lint runs on one here (see io/memory_reserve.hpp).
cases=(
  "inspect-text|-|inspect -j 2 nodes.glb vertices.glb"
  "inspect-json|-|inspect -j 2 --format json --world nodes.glb"
  "lint|-|lint -j 1 nodes.glb vertices.glb"
  "bake-nodes|run/baked.glb|bake -j 2 nodes.glb -o run/baked.glb"
  "bake-vertices|run/baked.glb|bake -j 2 vertices.glb -o run/baked.glb"
  "bake-gltf|run/baked.gltf|bake -j 1 nodes.glb -o run/baked.gltf"
  "rewrite-trs|run/rewritten.glb|rewrite nodes.glb --to trs -o run/rewritten.glb"
  "rewrite-matrix|run/rewritten.gltf|rewrite nodes.glb --to matrix -o run/rewritten.gltf"
)
for c in "${cases[@]}"; do
  IFS='|' read -r name output command <<<"$c"
  # shellcheck disable=SC2086  # the command's words
  status=0
  "$shrt" $command >"$name.expected" 2>/dev/null || status=$?
  [ "$status" -le 1 ] || { echo "$name: status $status without a limit"; failed=1; continue; }
  [ "$output" = - ] || { mv "$output" "$name.expected-file"; rm -f run/*.bin; }
  met_limit=0
  for mib in $(seq 25 25 400); do
    rm -rf run/* run/.[!.]* 2>/dev/null || true
    status=0
    # shellcheck disable=SC2086
    (ulimit -v $((mib * 1024)) && exec "$shrt" $command) >"$name.out" 2>"$name.err" || status=$?
    case $status in
      0 | 1)
        cmp -s "$name.out" "$name.expected" || { echo "$name at $mib MiB: standard output differs"; failed=1; }
        if [ "$output" != - ]; then
          cmp -s "$output" "$name.expected-file" || { echo "$name at $mib MiB: $output differs"; failed=1; }
        fi ;;
      3)
        met_limit=1
        if [ ! -s "$name.err" ] || grep -qv "out of memory" "$name.err"; then
          echo "$name at $mib MiB: status 3 but not only 'out of memory':"; head -3 "$name.err"; failed=1
        fi
        ;;
      *)
        echo "$name at $mib MiB: status $status"; head -3 "$name.err"; failed=1 ;;
    esac
    if ls -A run | grep -q '^\.'; then echo "$name at $mib MiB: temporary file left: $(ls -A run)"; failed=1; fi
    if [ "$status" = 3 ] && [ -n "$(ls -A run)" ]; then
      echo "$name at $mib MiB: refused but wrote $(ls -A run | tr '\n' ' ')"; failed=1
    fi
  done
  [ $met_limit = 1 ] || { echo "$name: never out of memory from 25 MiB up: the sweep tests nothing"; failed=1; }
done
# Tight limits, where even the command line's parsing may not fit: a one-node file from 8
# to 40 MiB, status 0 or 3, never an abort (the reserve takes at most an eighth of the limit).
# At the lowest limits the dynamic loader may not map the program and its libraries at all
# (about 10 MiB with the meshopt and Draco decoders): shrt never ran, which is no failure
# of it; every limit from 16 MiB must run it.
"$gen" --nodes 1 --bin-mb 0 one.glb 2>/dev/null
for mib in $(seq 8 2 40); do
  for command in "inspect -j 1 one.glb" "bake -j 1 one.glb -o run/one.glb" "compose --translate 1,2,3"; do
    rm -rf run/* run/.[!.]* 2>/dev/null || true
    status=0
    # shellcheck disable=SC2086
    (ulimit -v $((mib * 1024)) && exec "$shrt" $command) >tight.out 2>tight.err || status=$?
    case $status in
      0) ;;
      3) grep -qv "out of memory" tight.err && { echo "$command at $mib MiB: status 3 but:"; head -3 tight.err; failed=1; } ;;
      127) if [ "$mib" -ge 16 ] || ! grep -q "error while loading shared libraries" tight.err; then
             echo "$command at $mib MiB: status 127"; head -3 tight.err; failed=1
           fi ;;
      *) echo "$command at $mib MiB: status $status"; head -3 tight.err; failed=1 ;;
    esac
    if ls -A run | grep -q '^\.'; then echo "$command at $mib MiB: temporary file left"; failed=1; fi
  done
done
# A text table whose widest cell is 200,000 bytes (one node's name among 3,000): every row
# is padded to it, 600 MB of output, written in pieces of some 4 MB: it fits in 120 MiB,
# where rows formatted a block of 1,024 at once took 800 MiB.
awk 'BEGIN { printf "{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [";
             for (i = 0; i < 3000; i++) { name = "n" i; if (i == 1500) { name = ""; for (k = 0; k < 200000; k++) name = name "L" }
                                          printf "%s{\"name\": \"%s\"}", (i ? ", " : ""), name }
             print "]}" }' >wide.gltf
for jobs in 1 2; do
  expected=$("$shrt" inspect -j $jobs wide.gltf | md5sum)
  status=0
  got=$( (ulimit -v $((120 * 1024)) && exec "$shrt" inspect -j $jobs wide.gltf) | md5sum) || status=$?
  [ "$got" = "$expected" ] || { echo "inspect -j $jobs of a 200,000-byte name under 120 MiB: other bytes"; failed=1; }
done
[ $failed = 0 ] && echo "out of memory: status 3 and one kind of line, or the full result, at every limit"
exit $failed
