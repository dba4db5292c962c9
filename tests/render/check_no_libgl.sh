#!/usr/bin/env bash
# Usage: check_no_libgl.sh BINARY...   Fails if any binary (or what it loads) links libGL, libOpenGL or libGLX.
# An OSMesa program must get every GL function from OSMesa; libGL's dispatch would send them elsewhere.
set -u
status=0
for binary in "$@"; do
  if [ ! -x "$binary" ]; then
    echo "no_libgl: $binary is missing (build it first)"
    status=1
    continue
  fi
  hits=$(ldd "$binary" | grep -E '\b(libGL|libOpenGL|libGLX)\.so' || true)
  if [ -n "$hits" ]; then
    echo "no_libgl: $binary links a GL dispatch library:"
    echo "$hits"
    status=1
  else
    echo "no_libgl: $(basename "$binary") ok ($(ldd "$binary" | grep -oE 'libOSMesa\.so[^ ]*' || echo 'no OSMesa'))"
  fi
done
exit $status
