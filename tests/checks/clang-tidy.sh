#!/usr/bin/env bash
# Runs clang-tidy with the root .clang-tidy over our translation units (proto/, server/,
# vehicle/; not tests/, not generated or third-party code) and fails, naming file:line and the
# check, on any finding in our own sources or headers.
#
# The checks (.clang-tidy) are the ones that find real bugs in this code base and stay cheap
# enough for CI on two cores:
#   bugprone-use-after-move, bugprone-dangling-handle, bugprone-move-forwarding-reference,
#   bugprone-forwarding-reference-overload: lifetime slips on the async (Beast) paths;
#   bugprone-integer-division, bugprone-incorrect-roundings, bugprone-misplaced-widening-cast,
#   bugprone-sizeof-expression, bugprone-string-constructor, bugprone-suspicious-string-compare,
#   bugprone-undefined-memory-manipulation, bugprone-unused-return-value: arithmetic and
#   memory slips in the control, allocation and media code;
#   performance-move-const-arg, performance-unnecessary-copy-initialization,
#   performance-for-range-copy, performance-inefficient-vector-operation: copies on hot paths;
#   modernize-use-override, modernize-use-nullptr, cppcoreguidelines-slicing: the interfaces.
# Left out: the whole bugprone-* and performance-* groups (their AST matchers over the Beast,
# GStreamer and Eigen headers more than double the run time, and the extra checks found no
# bug here), readability-* (clang-format and review own the style; one-line ifs are house style)
# and bugprone-easily-swappable-parameters (noise for the many double-typed physics functions).
#
# Cost: parsing the Beast/GStreamer/Eigen headers dominates; the checks run two files at a time
# (CLANG_TIDY_JOBS, default 2). Compiler warnings are GCC's business (-Werror in the build), so
# clang's own are silenced here (-w) and only the clang-tidy checks report.
#
# Needs build/release/compile_commands.json (cmake --preset release; the CMake option
# CMAKE_EXPORT_COMPILE_COMMANDS is on). Usage: tests/checks/clang-tidy.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
# Absolute, so that the cache keys (which hold the headers' paths) are the same however it is named.
build=$(cd "${1:-$root/build/release}" 2>/dev/null && pwd) ||
  { echo "${1:-$root/build/release}: no such build folder: configure with cmake --preset release first"; exit 1; }
jobs=${CLANG_TIDY_JOBS:-2}
command -v clang-tidy >/dev/null || { echo "clang-tidy is missing: apt-get install clang-tidy"; exit 1; }
db=$build/compile_commands.json
[ -f "$db" ] || { echo "$db is missing: configure with cmake --preset release first"; exit 1; }

# Our translation units, as the build compiles them. BeastCompilation.cpp is only the
# separately compiled Beast/Asio sources (third-party code). The files in `unparsed` are those
# clang 14 cannot parse although GCC 12 compiles them: lambdas that capture a structured
# binding (C++20, in clang from 16 on). An init-capture ([&key = k]) makes them parseable; then
# take them off this list. None is left today.
unparsed=()
mapfile -t files < <(python3 - "$db" "$root" "${unparsed[@]}" <<'EOF'
import json, sys
db, root, unparsed = sys.argv[1], sys.argv[2] + '/', set(sys.argv[3:])
seen = set()
for e in json.load(open(db)):
    f = e['file']
    rel = f[len(root):] if f.startswith(root) else None
    if rel and rel.split('/')[0] in ('proto', 'server', 'vehicle') \
            and not rel.endswith('BeastCompilation.cpp') and rel not in unparsed \
            and rel not in seen:
        seen.add(rel)
        print(f)
EOF
)
[ ${#files[@]} -gt 0 ] || { echo "no translation units of proto/, server/, vehicle/ in $db"; exit 1; }

# A result cache: a translation unit whose compile command, source and every header it
# includes (from ninja's dependency log, so the build must be up to date), clang-tidy version and
# .clang-tidy are unchanged since a clean run is not checked again. Paths are taken relative to
# the checkout, so a fresh clone elsewhere hits too. Only clean results are stored: a finding is
# reported on every run until it is fixed. SCORPION_TIDY_CACHE=off disables it.
cache=${SCORPION_TIDY_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/scorpion-clang-tidy}
salt=$( (clang-tidy --version; cat "$root/.clang-tidy") | sha256sum | cut -d' ' -f1)
declare -A key_of=()
if [ "$cache" != off ]; then
  mkdir -p "$cache"
  while read -r f k; do key_of[$f]=$k; done < <(
    (cd "$build" && ninja -t deps) | python3 -c '
import hashlib, json, os, sys
db, root, build, salt, files = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
deps, cur = {}, None
for line in sys.stdin:
    if not line.startswith(" "):
        cur = line.split(":")[0]
        deps[cur] = [] if "VALID" in line else None
    elif cur and deps[cur] is not None and line.strip():
        deps[cur].append(os.path.normpath(os.path.join(build, line.strip())))
digest = {}
def content(path):
    if path not in digest:
        try:
            digest[path] = hashlib.sha256(open(path, "rb").read()).hexdigest()
        except OSError:
            digest[path] = "missing"
    return digest[path]
wanted = set(files)
for e in json.load(open(db)):
    f = e["file"]
    if f not in wanted:
        continue
    wanted.discard(f)
    cmd = e["command"]
    obj = cmd.split(" -o ")[1].split(" ")[0]
    d = deps.get(obj)
    if d is None:
        continue  # never built, or stale dependencies: always checked
    h = hashlib.sha256((salt + cmd.replace(root, "@ROOT@")).encode())
    for path in sorted(set(d) | {f}):
        h.update((path.replace(root, "@ROOT@") + " " + content(path) + "\n").encode())
    print(f, h.hexdigest())
' "$db" "$root" "$build" "$salt" "${files[@]}"
  )
fi
export root build cache

# One translation unit (and its cache key, or none): prints its findings and exits non-zero on
# a parse error; stores the key when clean.
check_one() {
  local out status=0
  out=$(clang-tidy -p "$build" --quiet --extra-arg=-w \
    --header-filter="^$root/(proto|server|vehicle)/" "$1" 2>&1) || status=$?
  printf '%s\n' "$out"
  if [ -n "${2:-}" ] && [ "$status" -eq 0 ] && ! grep -qE "^$root/.*: (warning|error):" <<<"$out"; then
    : >"$cache/$2"
  fi
  return "$status"
}
export -f check_one
pending=()
for f in "${files[@]}"; do
  k=${key_of[$f]:-}
  if [ -n "$k" ] && [ -f "$cache/$k" ]; then continue; fi
  pending+=("$f" "$k")
done

out=$(mktemp)
trap 'rm -f "$out"' EXIT
start=$(date +%s)
# Diagnostics only from our own headers; clang-tidy exits non-zero on a parse error, which must
# fail the check too (xargs then exits 123).
status=0
if [ ${#pending[@]} -gt 0 ]; then
  printf '%s\n' "${pending[@]}" |
    xargs -d '\n' -P "$jobs" -n 2 bash -c 'check_one "$1" "$2"' _ >"$out" 2>&1 || status=$?
fi
elapsed=$(( $(date +%s) - start ))

findings=$(grep -E "^$root/.*: (warning|error):" "$out" | sort -u || true)
if [ -n "$findings" ] || [ "$status" -ne 0 ]; then
  cat "$out"
  echo
  echo "clang-tidy: findings in our code (fix them, or argue the check out in .clang-tidy):"
  printf '%s\n' "$findings"
  exit 1
fi
echo "clang-tidy: ${#files[@]} translation units clean ($(( ${#pending[@]} / 2 )) checked, the rest" \
  "unchanged since a clean run) in ${elapsed} s ($jobs jobs); cache: $cache;" \
  "not parsed by clang 14: ${unparsed[*]:-none}"
