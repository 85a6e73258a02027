# The checks of envs/test.sh's style stages before each commit (`pre-commit install`; Debian's
# package pre-commit). Local hooks only: they run the tools Debian installs, nothing is fetched.
repos:
  - repo: local
    hooks:
      - id: clang-format
        name: clang-format (.clang-format)
        entry: clang-format --dry-run -Werror
        language: system
        types_or: [c++]
      - id: black
        name: black --line-length 100
        entry: black --check --line-length 100
        language: system
        types: [python]
        files: ^(figures|rules|tests|sim/bench)/
      - id: flake8
        name: flake8 (.flake8)
        entry: flake8
        language: system
        types: [python]
        files: ^(figures|rules|tests|sim/bench)/
      - id: subject-length
        name: commit subject under 72 characters
        entry: bash -c 'head -n1 "$1" | awk "length > 72 { exit 1 }"' --
        language: system
        stages: [commit-msg]
