#!/usr/bin/env bash
# tinygltf_check's command line: "FILE: N accessors agree" and exit 0 when tinygltf and
# shrt read the same values; one line on standard error naming the file and exit 1 when
# one of them cannot load it (a data URI longer than its buffer's byteLength, which
# tinygltf refuses and shrt reads); exit 2 without a file. The CLI output checks rely on
# that exit status.
# usage: tinygltf_check_exit.sh TINYGLTF_CHECK
set -euo pipefail
check=$(realpath "$1")
# shellcheck source=common.sh
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
cd "$out"
failed=0
uri='data:application/octet-stream;base64,AACAPwAAAEAAAEBAAACAQA=='  # floats 1 2 3 4
view='"bufferViews":[{"buffer":0,"byteLength":12}],"accessors":[{"bufferView":0,"componentType":5126,"count":1,"type":"VEC3"}]'
printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":16,"uri":"%s"}],%s}' "$uri" "$view" > agree.gltf
printf '{"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"%s"}],%s}' "$uri" "$view" > long-uri.gltf

# expect STATUS STDOUT STDERR_START ARGS...
expect() {
  local want_status=$1 want_out=$2 want_err=$3 status=0
  shift 3
  "$check" "$@" >stdout 2>stderr || status=$?
  if [ "$status" != "$want_status" ] || [ "$(cat stdout)" != "$want_out" ] ||
    [ "$(head -c ${#want_err} stderr)" != "$want_err" ] || [ "$(wc -l <stderr)" -gt 1 ]; then
    echo "FAIL: tinygltf_check $*: exit $status, stdout '$(cat stdout)', stderr '$(cat stderr)'"
    failed=1
  fi
}
expect 0 "agree.gltf: 1 accessors agree" "" agree.gltf
expect 1 "" "tinygltf_check: long-uri.gltf: tinygltf cannot load it: " long-uri.gltf
expect 1 "agree.gltf: 1 accessors agree" "tinygltf_check: long-uri.gltf: tinygltf cannot load it: " agree.gltf long-uri.gltf
expect 2 "" "usage: tinygltf_check FILE..."
exit $failed
