#!/usr/bin/env bash
# install_test.sh BUILD_DIR SOURCE_DIR CXX CXXFLAGS LDFLAGS [SITE_PACKAGES PYTHON]: `cmake
# --install` of the build into a fresh prefix, then
# checks what a user of the prefix relies on: the files' places, a man page for every subcommand,
# the pkg-config file (a core program compiled and linked through it), examples/embed built
# against the CMake package, whose PNG must equal the installed apfield's byte for byte, and, when
# the build has the Python module, `import apfield` by PYTHON from PREFIX/SITE_PACKAGES. The
# consumers are compiled as the build was (the sanitize preset's libraries need its flags).
set -euo pipefail
build=$1
source=$2
cxx=$3
cxxflags=$4
ldflags=$5
site_packages=${6:-}
python=${7:-}
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix

cmake --install "$build" --prefix "$prefix" >/dev/null

failures=0
fail() {
  echo "install: $*" >&2
  failures=$((failures + 1))
}
for file in bin/apfield lib/libapfield_core.a lib/libapfield_report.a \
  include/apfield/core/scenario.h include/apfield/render2d/render2d.h \
  include/apfield/report/render_scenario.h \
  lib/cmake/apfield/apfieldConfig.cmake lib/cmake/apfield/apfieldConfigVersion.cmake \
  lib/pkgconfig/apfield-core.pc share/man/man1/apfield.1 \
  share/bash-completion/completions/apfield; do
  [ -f "$prefix/$file" ] || fail "$file is missing"
done
for subcommand in $("$prefix/bin/apfield" --help | sed -n '/^Subcommands:/,/^$/s/^  \([a-z-]*\) .*/\1/p'); do
  page=$prefix/share/man/man1/apfield-$subcommand.1
  if [ ! -f "$page" ]; then
    fail "no man page for apfield $subcommand"
  elif ! grep -q "^apfield-$subcommand \\\\- [a-z]" "$page"; then
    fail "apfield-$subcommand.1 has no NAME line"
  fi
done

# A program built with nothing but pkg-config's flags (and the build's own).
cat >"$scratch/core.cpp" <<'CPP'
#include <iostream>
#include "apfield/core/outcome.h"
int main() { std::cout << apfield::to_string(apfield::Outcome::reached) << '\n'; }
CPP
export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
# shellcheck disable=SC2046 # pkg-config's flags are meant to be split
# shellcheck disable=SC2086 # so are the build's
"$cxx" $cxxflags $ldflags -o "$scratch/core" "$scratch/core.cpp" $(pkg-config --cflags --libs apfield-core)
[ "$("$scratch/core")" = reached ] || fail "the pkg-config program printed $("$scratch/core")"

# examples/embed against the CMake package.
cmake -S "$source/examples/embed" -B "$scratch/embed" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_CXX_FLAGS="$cxxflags" \
  -DCMAKE_EXE_LINKER_FLAGS="$ldflags" >/dev/null
cmake --build "$scratch/embed" >/dev/null
scenario=$source/figures/fig03_integrator_trajectory.yaml
mkdir "$scratch/embedded" "$scratch/cli"
"$scratch/embed/embed" "$scenario" "$scratch/embedded"
"$prefix/bin/apfield" render "$scenario" --format png --out "$scratch/cli" >/dev/null
png=fig03_integrator_trajectory.png
[ "$(head -c 8 "$scratch/embedded/$png" | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] ||
  fail "embed wrote no PNG"
cmp "$scratch/embedded/$png" "$scratch/cli/$png" || fail "embed's PNG differs from apfield render's"

# The Python module, from the prefix alone, runs what the installed apfield runs.
if [ -n "$site_packages" ]; then
  module_dir=$prefix/$site_packages
  imported=$(cd "$scratch" && PYTHONPATH=$module_dir "$python" -c \
    'import sys, apfield; print(apfield.__file__, apfield.simulate(apfield.load(sys.argv[1])).outcome)' \
    "$scenario") || fail "import apfield from $module_dir failed"
  cli_outcome=$("$prefix/bin/apfield" simulate "$scenario" | sed -n '1s/.*: \([a-z_]*\) after.*/\1/p')
  [[ $imported == "$module_dir/apfield."*".so $cli_outcome" ]] ||
    fail "python imported '$imported', not the prefix's module ending $cli_outcome"
fi
[ "$failures" -eq 0 ]
