#!/usr/bin/env bash
# deb_test.sh BUILD_DIR: `cpack -G DEB` of the build, then checks the package's files and that
# its Depends hold what dpkg-shlibdeps found (glibc at least) and the figures' font.
set -euo pipefail
build=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cpack -G DEB --config "$build/CPackConfig.cmake" -B "$scratch" >/dev/null
packages=("$scratch"/apfield_*.deb)
[ -f "${packages[0]}" ] || { echo "deb: cpack wrote no apfield_*.deb" >&2; exit 1; }
package=${packages[0]}

failures=0
contents=$(dpkg-deb -c "$package" | awk '{print $NF}')
for file in ./usr/bin/apfield ./usr/share/man/man1/apfield.1 ./usr/share/man/man1/apfield-render.1 \
  ./usr/share/bash-completion/completions/apfield ./usr/lib/cmake/apfield/apfieldConfig.cmake \
  ./usr/lib/pkgconfig/apfield-core.pc ./usr/include/apfield/core/scenario.h; do
  if ! grep -qxF "$file" <<<"$contents"; then
    echo "deb: $file is not in the package" >&2
    failures=$((failures + 1))
  fi
done
depends=$(dpkg-deb -f "$package" Depends)
for dependency in 'libc6 (>= ' fonts-dejavu-core; do
  if [[ $depends != *"$dependency"* ]]; then
    echo "deb: Depends '$depends' lacks $dependency" >&2
    failures=$((failures + 1))
  fi
done
[ "$failures" -eq 0 ]
