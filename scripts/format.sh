#!/usr/bin/env bash
# Format the C++ sources with clang-format (style: .clang-format; clang-format 14 on Debian 12).
#   bash scripts/format.sh           rewrite files in place
#   bash scripts/format.sh --check   change nothing; list unformatted files and exit 1 if there are any (CI)
# Files: *.hpp *.h *.cpp under include/ src/ apps/ tests/ bench/.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

check=0
case "${1:-}" in
  --check) check=1 ;;
  "") ;;
  *) echo "usage: bash scripts/format.sh [--check]" >&2; exit 2 ;;
esac

clang_format=${CLANG_FORMAT:-clang-format}
if ! command -v "$clang_format" >/dev/null; then
  echo "format.sh: $clang_format not found (Debian: apt-get install -y --no-install-recommends clang-format)" >&2
  exit 2
fi

dirs=()
for d in include src apps tests bench fuzz python/src; do [[ -d $d ]] && dirs+=("$d"); done
files=()
if ((${#dirs[@]})); then
  mapfile -d '' files < <(find "${dirs[@]}" -type f \( -name '*.hpp' -o -name '*.h' -o -name '*.cpp' \) -print0 | sort -z)
fi
if ((${#files[@]} == 0)); then
  echo "format.sh: no C++ files"
  exit 0
fi

if ((check)); then
  bad=()
  for f in "${files[@]}"; do
    "$clang_format" --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
  done
  if ((${#bad[@]})); then
    echo "format.sh: ${#bad[@]} of ${#files[@]} files need formatting (run: bash scripts/format.sh):"
    printf '  %s\n' "${bad[@]}"
    exit 1
  fi
  echo "format.sh: ${#files[@]} files formatted correctly ($("$clang_format" --version | head -n1))"
else
  "$clang_format" -i "${files[@]}"
  echo "format.sh: formatted ${#files[@]} files"
fi
