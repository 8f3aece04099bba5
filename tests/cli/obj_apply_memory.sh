#!/usr/bin/env bash
# apply streams OBJ in bounded memory: a 100 MB OBJ, read from a file and through a pipe,
# is transformed under an address-space limit (ulimit -v) of 64 MiB, less than the input,
# into the bytes expected (the input is one block repeated, and each line is transformed
# alone, so the output is the block's output repeated). Not under the sanitizers, which
# reserve terabytes of address space.
# usage: obj_apply_memory.sh SHRT
set -euo pipefail
shrt=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$out"
# A block of 1 MB: vertices, normals, texture coordinates, faces with relative indices
# (valid wherever the block lands), a group and a comment.
awk 'BEGIN {
  srand(7)
  print "# block"
  print "g part"
  for (i = 0; i < 12000; i++) {
    printf "v %.6f %.6f %.6f\nvn %.6f %.6f %.6f\nvt %.4f %.4f\n", rand(), rand(), rand(), rand(), rand(), rand(), rand(), rand()
    if (i % 3 == 2) print "f -3/-3/-3 -2/-2/-2 -1/-1/-1"
  }
}' >block.obj
"$shrt" apply block.obj -o block-out.obj --scale -2,1,1 --translate 0,0,5
blocks=100
for _ in $(seq $blocks); do cat block.obj; done >big.obj
for _ in $(seq $blocks); do cat block-out.obj; done >expected.obj
failed=0
limit=$((64 * 1024))  # KiB
[ "$(stat -c %s big.obj)" -gt $((limit * 1024)) ] || { echo "the input is not larger than the limit"; exit 1; }
(ulimit -v $limit && "$shrt" apply big.obj -o out.obj --scale -2,1,1 --translate 0,0,5) 2>err ||
  { echo "from a file under ulimit -v $limit: $(cat err)"; failed=1; }
cmp -s out.obj expected.obj || { echo "from a file: not the bytes expected"; failed=1; }
(ulimit -v $limit && "$shrt" apply - -o - --scale -2,1,1 --translate 0,0,5 <big.obj >piped.obj) 2>err ||
  { echo "through a pipe under ulimit -v $limit: $(cat err)"; failed=1; }
cmp -s piped.obj expected.obj || { echo "through a pipe: not the bytes expected"; failed=1; }
[ $failed = 0 ] && echo "a $(($(stat -c %s big.obj) / 1000000)) MB OBJ applied under a 64 MiB address-space limit, from a file and a pipe"
exit $failed
