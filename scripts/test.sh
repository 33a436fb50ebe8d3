#!/usr/bin/env bash
# Set up and build (as scripts/setup.sh), then run the whole test suite, MPI tests
# included. Extra arguments go to ctest (e.g. -L unit, -R restart).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
scripts/setup.sh
source scripts/env.sh
ctest --test-dir build --output-on-failure -j "$(nproc)" "$@"
