# Sourced by the benchmark scripts after their option loop: the shared folder (benchmark
# scenes, the settled bed, the peers' decks), the run environment and a built kerf.
# Needs $root (the repository); sets $shared and $kerf.
shared=${KERF_SHARED:-$(cd "$root/.." && pwd)/shared}
[ -d "$shared/bench" ] || { echo "$(basename "$0"): $shared/bench not found (set KERF_SHARED)" >&2; exit 2; }
source "$root/scripts/env.sh"
[ -x "$root/build/bin/kerf" ] || "$root/scripts/setup.sh"
kerf="$root/build/bin/kerf"
