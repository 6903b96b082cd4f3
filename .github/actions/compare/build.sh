#!/usr/bin/env bash
# The build step of action.yml when no apfield executable is given: installs the build
# dependencies with scripts/setup (apt-get, so a Debian 12 or Ubuntu runner, as root or with
# sudo), configures the release preset of this action's own checkout and builds the executable
# alone. Writes its path to $GITHUB_OUTPUT as apfield.
set -euo pipefail

source_dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)"
cd "$source_dir"
bash scripts/setup
cmake --preset release
cmake --build --preset release --target apfield
echo "apfield=$source_dir/build/release/src/apfield" >> "${GITHUB_OUTPUT:-/dev/null}"
