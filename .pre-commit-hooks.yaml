# pre-commit (https://pre-commit.com) hooks of shrt. In a repository's
# .pre-commit-config.yaml:
#
#   repos:
#     - repo: https://example.org/shrt.git   # where you get shrt from
#       rev: v0.1.0
#       hooks:
#         - id: shrt-lint
#
# The hook runs the installed shrt (language: system) on the staged assets.
- id: shrt-lint
  name: shrt lint
  description: Check node transforms, the node graph and vertex data of glTF and OBJ assets.
  entry: shrt lint
  language: system
  files: '\.(gltf|glb|obj)$'
  require_serial: false
