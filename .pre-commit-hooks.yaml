# pre-commit hooks of gisynth (https://pre-commit.com). In a project's .pre-commit-config.yaml:
#
#   - repo: <this repository's URL>
#     rev: <a tag or commit>
#     hooks:
#       - id: gisynth-check
#         files: ^my_specs/.*\.ya?ml$   # optional: where your specs live (default below)
#
# The hook runs `gisynth check` on the staged spec files; it fails on an error finding (exit 1)
# or an unreadable file (exit 2) and passes with warnings (docs/check.md).
- id: gisynth-check
  name: gisynth check
  description: Check gisynth game specs (schema, references, determinism, reachability, adversary class, winning start).
  entry: gisynth check --level warning
  language: python
  types: [yaml]
  files: (^|/)specs/.*\.ya?ml$
  require_serial: false
