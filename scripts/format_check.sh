#!/usr/bin/env bash
# clang-format check of the project's C++ (style in .clang-format).
#   format_check.sh            report files that differ, exit 1 if any
#   format_check.sh --fix      rewrite them in place
#   format_check.sh --junit F  also write the result as a JUnit file F (one case per package)
set -uo pipefail
cd "$(dirname "$0")/.."
mode=check; junit=""
while [ $# -gt 0 ]; do
  case "$1" in
    --fix) mode=fix ;;
    --junit) junit="$2"; shift ;;
    *) echo "format_check.sh: unknown option $1" >&2; exit 2 ;;
  esac
  shift
done
mapfile -t files < <(git ls-files -co --exclude-standard 'catkin_ws/src/*.cpp' 'catkin_ws/src/*.h' 'catkin_ws/src/*.hpp' 'fuzz/*.cpp' 'fuzz/*.h' | sort -u | while read -r f; do [ -f "$f" ] && echo "$f"; done)
bad=()
for f in "${files[@]}"; do
  if [ "$mode" = fix ]; then clang-format -i "$f"; continue; fi
  if ! clang-format --dry-run --Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
done
[ "$mode" = fix ] && { echo "formatted ${#files[@]} files"; exit 0; }
# JUnit: one case per package (catkin_ws/src/<pkg>, fuzz), failing with the files to format.
pkg_of() { case "$1" in catkin_ws/src/*) echo "$1" | cut -d/ -f3 ;; *) echo "$1" | cut -d/ -f1 ;; esac; }
if [ -n "$junit" ]; then
  mkdir -p "$(dirname "$junit")"
  mapfile -t pkgs < <(for f in "${files[@]}"; do pkg_of "$f"; done | sort -u)
  nbad_pkgs=0
  cases=""
  for p in "${pkgs[@]}"; do
    n=0; list=""
    for f in "${files[@]}"; do [ "$(pkg_of "$f")" = "$p" ] && n=$((n + 1)); done
    for b in "${bad[@]}"; do [ "$(pkg_of "$b")" = "$p" ] && list="$list $b"; done
    cases+="  <testcase classname=\"clang_format\" name=\"$p ($n files)\">"
    if [ -n "$list" ]; then
      nbad_pkgs=$((nbad_pkgs + 1))
      cases+="<failure message=\"not clang-formatted (run make format):$list\"/>"
    fi
    cases+="</testcase>"$'\n'
  done
  {
    echo '<?xml version="1.0" encoding="UTF-8"?>'
    echo "<testsuite name=\"clang_format\" tests=\"${#pkgs[@]}\" failures=\"$nbad_pkgs\">"
    printf '%s' "$cases"
    echo "</testsuite>"
  } > "$junit"
fi
for b in "${bad[@]}"; do echo "[format] not clang-formatted: $b (run 'make format')"; done
echo "[format] ${#files[@]} files checked, ${#bad[@]} not formatted"
[ ${#bad[@]} -eq 0 ]
