#!/usr/bin/env bash
# Every C++ source under SOURCE_ROOT is formatted as .clang-format says (OMPL's style; clang-format 14).
# Usage: check_format.sh CLANG_FORMAT SOURCE_ROOT   (exit 1 and list every unformatted file)
set -u
clang_format="$1"
root="$2"
[ -x "$(command -v "$clang_format")" ] || { echo "format: '$clang_format' is not an executable"; exit 2; }
[ -f "$root/.clang-format" ] || { echo "format: no .clang-format in '$root'"; exit 2; }
cd "$root" || exit 2
if git rev-parse --is-inside-work-tree >/dev/null 2>&1 && [ "$(git rev-parse --show-toplevel)" = "$(pwd -P)" ]; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h' '*.hpp' '*.cc' ':!:tests/format/fixture_*')
else
  mapfile -t files < <(find . -path ./build -prune -o -type f \( -name '*.cpp' -o -name '*.h' -o -name '*.hpp' -o -name '*.cc' \) -print)
fi
((${#files[@]} > 0)) || { echo "format: no C++ sources under '$root'"; exit 2; }
bad=()
for f in "${files[@]}"; do
  [ -f "$f" ] || continue
  "$clang_format" --style=file --dry-run -Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if ((${#bad[@]} > 0)); then
  echo "format: ${#bad[@]} of ${#files[@]} files are not formatted (run: $clang_format -i FILE):"
  printf '  %s\n' "${bad[@]}"
  exit 1
fi
echo "format: ${#files[@]} files formatted"
