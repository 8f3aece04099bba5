# Sourced by the scripts in tests/cli: a scratch folder removed on exit, the
# glTF-Validator check every script that writes glTF needs, and a large node chain.
# shellcheck shell=bash
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

require_validator() {
  if [ ! -d "$1/node_modules/gltf-validator" ]; then
    echo "glTF-Validator is not installed: run 'npm ci --prefix $1' (.ci/test does)"
    exit 1
  fi
}

# A glTF of $1 nodes in a chain, large enough for several threads' blocks: every third a
# sheared matrix (translated by its index), every fifth of the others a rotation that is not
# unit length, the rest translated.
node_chain() {
  awk -v n="$1" 'BEGIN {
    printf "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [{\"nodes\": [0]}], \"nodes\": ["
    for (i = 0; i < n; i++) {
      printf "%s{\"name\": \"n%d\"", (i ? ", " : ""), i
      if (i < n - 1) printf ", \"children\": [%d]", i + 1
      if (i % 3 == 0) printf ", \"matrix\": [1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, %d, 0, 0, 1]", i
      else if (i % 5 == 0) printf ", \"rotation\": [0, 0, 0.5, 0.5]"
      else printf ", \"translation\": [0, %d.5, 0]", i
      printf "}"
    }
    print "]}"
  }'
}
