# Sourced by the scripts in tests/cli: a scratch folder removed on exit, and the
# glTF-Validator check every script that writes glTF needs.
# shellcheck shell=bash
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

require_validator() {
  if [ ! -d "$1/node_modules/gltf-validator" ]; then
    echo "glTF-Validator is not installed: run 'npm ci --prefix $1' (.ci/test does)"
    exit 1
  fi
}
