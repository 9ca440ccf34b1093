#!/usr/bin/env bash
# Checks that every C++ file under include/, src/, test/, examples/, bench/, python/ and
# doc/Concepts/ follows .clang-format (Debian's clang-format 14). Exits non-zero, listing the
# files, if not.
# Usage: ./scripts/check_format.sh [--fix]
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install_packages.sh clang-format
mapfile -t files < <(git ls-files 'include/*.h' 'src/*.h' 'src/*.cpp' 'test/*.h' 'test/*.cpp' \
  'examples/*.cpp' 'bench/*.cpp' 'python/*.cpp' 'python/*.h' 'doc/Concepts/*.h')
if [ "${1:-}" = "--fix" ]; then
  clang-format -i "${files[@]}"
  exit 0
fi
clang-format --dry-run -Werror "${files[@]}"
echo "format: ${#files[@]} files follow .clang-format"
