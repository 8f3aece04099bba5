#!/usr/bin/env bash
# What every bake test scene draws, and what `shrt bake` and `shrt flatten` make of it,
# agree by bake_oracle (tests/tools/bake_oracle.cpp: tinygltf and its own math, nothing of
# shrt's), judged on the bytes the command line wrote: .gltf and .glb outputs, -j 1 and
# -j 2, the default scene and --scene all; then what each mode promises of the nodes.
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
# usage: promise NAME INPUT 'COMMAND OPTIONS' ORACLE_OPTIONS...
promise() {
  local name=$1 input=$2 command=$3
  shift 3
  for ext in gltf glb; do
    # shellcheck disable=SC2086
    "$shrt" $command "$data/$input" -o "$out/$name.$ext" -q ||
      { echo "$name.$ext: shrt $command exit $?"; failed=1; continue; }
    "$oracle" "$data/$input" "$out/$name.$ext" "$@" >"$out/said" || { cat "$out/said"; failed=1; continue; }
    cat "$out/said"
    checked=$((checked + 1))
  done
}
promise nodes-mid bake.gltf "bake --nodes Mid,MirrorX" --identity 1,2,3 --unchanged 0,4,5,6,7,8,9,10,11,12,13,14
promise nodes-body scene.gltf "bake --nodes Body" --identity 1,2,3,5,6 --unchanged 0,7,8,9,10
# Without --scene, the selected nodes are baked in whichever scene they are (Elsewhere is in
# the second); with it, only in that scene.
promise nodes-two-scenes bake.gltf "bake --nodes 2,Elsewhere" --identity 2,14 --unchanged 0,1,3,4,5,6,7,8,9,10,11,12,13
promise nodes-scene-0 bake.gltf "bake --nodes 2,Elsewhere --scene 0" --identity 2 --unchanged 0,1,3,4,5,6,7,8,9,10,11,12,13,14
# --keep: every node baked keeps its translation (and rotation) only, whatever was above
# it; Spin (animated) keeps its own, and the nodes that were already what the mode keeps,
# and were handed nothing, keep their bytes (QuantTurn's rotation, Sparse's translation).
cleared=0,1,2,3,4,5,6,7,8,9,10,11,13
promise keep-translation bake.gltf "bake --keep translation" --translation $cleared --unchanged 11,12,14
promise keep-rigid bake.gltf "bake --keep translation,rotation" --rigid $cleared --unchanged 7,11,12,14
promise keep-rigid-scene scene.gltf "bake --keep translation,rotation" --rigid 1,2,3,5,6 --unchanged 0,7,8,9,10
promise keep-rigid-nodes bake.gltf "bake --keep translation,rotation --nodes Mid" --rigid 1,2 --unchanged 0,3,4,5,6,7,8,9,10,11,12,13,14

# flatten: the nodes that draw, a camera too, become scene roots (Turned, Tip, Mirror, Cam);
# Rider (below the animated Spinner) and Body (skinned) stay, and so does every transform
# of a node that did not move. --shear split (the default) gives Turned and Tip a child each
# (13, 14), which takes the mesh; --prune removes Empty and Hollow, and renumbers the nodes
# after them.
moved=1,2,5,6 stayed=0,3,4,7,8,9,10,11,12
promise flatten-keep flatten-traps.gltf "flatten --shear keep" --root $moved --unchanged $stayed
promise flatten-split flatten-traps.gltf "flatten" --root $moved --unchanged $stayed --map 1:13,2:14
promise flatten-bake flatten-traps.gltf "flatten --shear bake" --root $moved --rigid 1,2 --unchanged $stayed
promise flatten-prune flatten-traps.gltf "flatten --prune" --root 1,2,4,5 --map 1:11,2:12,5:4,8:7,11:10
promise flatten-group flatten-traps.gltf "flatten --nodes Group" --root 5,6 --unchanged 0,1,2,3,4,7,8,9,10,11,12

echo "$checked baked and flattened files draw what their input draws"
exit $failed
