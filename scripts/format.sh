#!/usr/bin/env bash
# Formats the sources: Prettier (.prettierrc.json) for TypeScript and JavaScript,
# clang-format (.clang-format; Debian's clang-format 14) for C++.
# `bash scripts/format.sh --check` changes nothing and exits 1 when a file is not formatted.
set -euo pipefail
cd "$(dirname "$0")/.."
check=false
[[ "${1:-}" == "--check" ]] && check=true
js=("web/**/*.ts" "tests/**/*.{ts,mjs}" "bench/**/*.mjs" "scripts/**/*.mjs" "bin/**/*.mjs" "bindings/**/*.{mts,js}" vitest.config.ts)
mapfile -t cpp < <(git ls-files 'src/*.cpp' 'src/*.hpp' 'tests/cpp/*.cpp' 'tests/cpp/*.hpp' 'bindings/*.cpp' 'bench/native/*.cpp')
if $check; then
  npx prettier --check "${js[@]}"
  if command -v clang-format > /dev/null; then clang-format --dry-run --Werror "${cpp[@]}"; else echo "format: clang-format not installed, C++ not checked" >&2; fi
else
  npx prettier --write --log-level warn "${js[@]}"
  if command -v clang-format > /dev/null; then clang-format -i "${cpp[@]}"; else echo "format: clang-format not installed (apt-get install clang-format), C++ left as it is" >&2; fi
fi
