#!/usr/bin/env bash
# No file of src/ but io/platform_posix.cpp and io/platform_windows.cpp includes an
# operating-system header: what differs between systems stays behind io/platform.hpp.
# Usage: system_headers.sh SRC_DIR
set -euo pipefail
src=$1
[ -f "$src/io/platform.hpp" ] || { echo "no io/platform.hpp under $src" >&2; exit 1; }
pattern='^[[:space:]]*#[[:space:]]*include[[:space:]]*<(unistd|fcntl|signal|malloc|dirent|pthread|poll|io|windows|winbase|shellapi|direct|process|sys/[a-z_]+|mach/[a-z_]+)\.h>'
found=$(grep -rnE "$pattern" "$src" --include='*.cpp' --include='*.hpp' |
        grep -vE "^$src/io/platform_(posix|windows)\.cpp:" || true)
if [ -n "$found" ]; then
  echo "operating-system headers outside io/platform_*.cpp (put the call behind io/platform.hpp):" >&2
  echo "$found" >&2
  exit 1
fi
# The check itself: the two implementations do include such headers.
grep -qE "$pattern" "$src/io/platform_posix.cpp" && grep -qE "$pattern" "$src/io/platform_windows.cpp" ||
  { echo "the pattern no longer finds the platform files' own headers" >&2; exit 1; }
echo "ok: operating-system headers only in io/platform_posix.cpp and io/platform_windows.cpp"
