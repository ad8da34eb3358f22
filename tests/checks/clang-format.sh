#!/usr/bin/env bash
# Fails, naming the files, when any of our C++ sources is not clang-formatted.
set -euo pipefail
command -v clang-format >/dev/null || { echo "clang-format is missing: apt-get install clang-format"; exit 1; }
mapfile -t files < <(find proto server vehicle tests -name node_modules -prune -o \
                       \( -name '*.cpp' -o -name '*.hpp' \) -print | sort)
# One clang-format for every file (a process per file took minutes on a loaded machine).
if ! out=$(clang-format --dry-run -Werror "${files[@]}" 2>&1); then
  echo "not clang-formatted (run clang-format -i on them):"
  grep -oE '^[^:[:space:]]+\.(cpp|hpp):[0-9]+:' <<<"$out" | cut -d: -f1 | sort -u | sed 's/^/  /'
  exit 1
fi
echo "clang-format: ${#files[@]} files clean"
