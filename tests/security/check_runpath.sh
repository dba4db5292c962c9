#!/usr/bin/env bash
# Every ELF file under the given folders has only $ORIGIN-relative or absolute RUNPATH/RPATH entries: no empty
# entry and no relative one, which the dynamic loader resolves against the current folder (a planted library
# there would run). Usage: check_runpath.sh FOLDER...   (exit 1 and list every offending file and entry)
set -u
(($# > 0)) || { echo "runpath: no folder given"; exit 2; }
command -v readelf >/dev/null || { echo "runpath: readelf not found (binutils)"; exit 2; }
status=0 count=0
for folder in "$@"; do
  [ -d "$folder" ] || { echo "runpath: '$folder' is not a folder"; exit 2; }
  while IFS= read -r -d '' f; do
    [ "$(head -c 4 "$f" | od -An -c | tr -d ' ')" = '177ELF' ] || continue
    count=$((count + 1))
    while IFS= read -r line; do
      # "0x...1d (RUNPATH)  Library runpath: [a:b]"
      value=${line#*[}; value=${value%]}
      IFS=':' read -r -a entries <<<"$value:"
      # `read` drops one trailing empty field; the ':' appended above keeps a real trailing empty entry. Each
      # distinct bad entry is reported once per file.
      declare -A seen=()
      for entry in "${entries[@]}"; do
        [ -z "${seen["x$entry"]+set}" ] || continue
        seen["x$entry"]=1
        case "$entry" in
          '$ORIGIN' | '$ORIGIN/'* | /*) ;;
          *)
            echo "runpath: $f: entry '${entry}' in [$value] is empty or relative (searched from the current folder)"
            status=1
            ;;
        esac
      done
      unset seen
    done < <(readelf -d "$f" 2>/dev/null | grep -E '\((RUNPATH|RPATH)\)')
  done < <(find "$folder" -type f -print0)
done
((count > 0)) || { echo "runpath: no ELF files under $*"; exit 2; }
[ "$status" -eq 0 ] && echo "runpath: $count ELF files, every RUNPATH entry absolute or \$ORIGIN-relative"
exit "$status"
