#!/usr/bin/env bash
# What every bake test scene draws, and what `shrt bake` makes of it, agree by bake_oracle
# (tests/tools/bake_oracle.cpp: tinygltf and its own math, nothing of shrt's), judged on the
# bytes the command line wrote: .gltf and .glb outputs, -j 1 and -j 2, the default scene
# and --scene all.
# usage: bake_oracle.sh SHRT TESTS_DATA_DIR BAKE_ORACLE
set -euo pipefail
shrt=$1 data=$2 oracle=$3
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
failed=0 checked=0
for input in bake.gltf scene.gltf embedded.gltf scene.glb; do
  for scene in "" "--scene all"; do
    for jobs in 1 2; do
      for ext in gltf glb; do
        name="${input%.*}-${input##*.}$(echo "$scene" | tr -dc 'a-z')-j$jobs.$ext"
        # shellcheck disable=SC2086
        "$shrt" bake "$data/$input" -o "$out/$name" $scene -j $jobs -q ||
          { echo "$name: shrt bake exit $?"; failed=1; continue; }
        "$oracle" "$data/$input" "$out/$name" >"$out/said" || { cat "$out/said"; failed=1; continue; }
        # The normals judged against their face: in bake.gltf the corners of Quad under Leaf,
        # MirrorX, UnderSpin and Elsewhere (4 × 6; Zero flattens its faces), Strip (9),
        # Quantized under two nodes (2 × 2: one normal lies in the face's plane) and Morph
        # (3); in scene.gltf those of Hand and Mirror (2 × 3).
        judged=6
        [ $input = bake.gltf ] && judged=40
        grep -q "; $judged normals judged against their face" "$out/said" ||
          { echo "$name: not $judged normals judged against their face: $(cat "$out/said")"; failed=1; }
        [ $jobs = 1 ] && [ "$ext" = gltf ] && cat "$out/said"
        checked=$((checked + 1))
      done
    done
  done
done

# What the bake promises of the nodes, by mode: a selection (--nodes) bakes its subtrees
# (those nodes left with no transform) and leaves every node above and beside them as it
# was, in the scenes baked or not. Nodes that keep a transform for a reason (Mirror's extension) are promised nothing.
# usage: promise NAME INPUT 'SHRT OPTIONS' ORACLE_OPTIONS...
promise() {
  local name=$1 input=$2 options=$3
  shift 3
  for ext in gltf glb; do
    # shellcheck disable=SC2086
    "$shrt" bake "$data/$input" -o "$out/$name.$ext" $options -q ||
      { echo "$name.$ext: shrt bake exit $?"; failed=1; continue; }
    "$oracle" "$data/$input" "$out/$name.$ext" "$@" >"$out/said" || { cat "$out/said"; failed=1; continue; }
    cat "$out/said"
    checked=$((checked + 1))
  done
}
promise nodes-mid bake.gltf "--nodes Mid,MirrorX" --identity 1,2,3 --unchanged 0,4,5,6,7,8,9,10,11,12,13,14
promise nodes-body scene.gltf "--nodes Body" --identity 1,2,3,5,6 --unchanged 0,7,8,9,10
# Without --scene, the selected nodes are baked in whichever scene they are (Elsewhere is in
# the second); with it, only in that scene.
promise nodes-two-scenes bake.gltf "--nodes 2,Elsewhere" --identity 2,14 --unchanged 0,1,3,4,5,6,7,8,9,10,11,12,13
promise nodes-scene-0 bake.gltf "--nodes 2,Elsewhere --scene 0" --identity 2 --unchanged 0,1,3,4,5,6,7,8,9,10,11,12,13,14
# --keep: every node baked keeps its translation (and rotation) only, whatever was above
# it; Spin (animated) keeps its own, and the nodes that were already what the mode keeps,
# and were handed nothing, keep their bytes (QuantTurn's rotation, Sparse's translation).
cleared=0,1,2,3,4,5,6,7,8,9,10,11,13
promise keep-translation bake.gltf "--keep translation" --translation $cleared --unchanged 11,12,14
promise keep-rigid bake.gltf "--keep translation,rotation" --rigid $cleared --unchanged 7,11,12,14
promise keep-rigid-scene scene.gltf "--keep translation,rotation" --rigid 1,2,3,5,6 --unchanged 0,7,8,9,10
promise keep-rigid-nodes bake.gltf "--keep translation,rotation --nodes Mid" --rigid 1,2 --unchanged 0,3,4,5,6,7,8,9,10,11,12,13,14

echo "$checked baked files draw what their input draws"
exit $failed
