#!/usr/bin/env bash
# Fails, naming the files, when any of our C++ sources is not clang-formatted.
set -euo pipefail
command -v clang-format >/dev/null || { echo "clang-format is missing: apt-get install clang-format"; exit 1; }
mapfile -t files < <(find proto server vehicle tests -name node_modules -prune -o \
                       \( -name '*.cpp' -o -name '*.hpp' \) -print | sort)
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [ ${#bad[@]} -gt 0 ]; then
  echo "not clang-formatted (run clang-format -i on them):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "clang-format: ${#files[@]} files clean"
