# Sourced by the benchmark scripts after their option loop: the shared folder (benchmark
# scenes, the settled bed, the peers' decks), the run environment and a built kerf.
# Needs $root (the repository); sets $shared and $kerf.
shared=${KERF_SHARED:-$(cd "$root/.." && pwd)/shared}
[ -d "$shared/bench" ] || { echo "$(basename "$0"): $shared/bench not found (set KERF_SHARED)" >&2; exit 2; }
source "$root/scripts/env.sh"
[ -x "$root/build/bin/kerf" ] || "$root/scripts/setup.sh"
kerf="$root/build/bin/kerf"

# peer_ready PACKAGE COMMAND: whether the peer code can run here; installs its Debian
# package first when it is missing, unless the script was given --no-peer (no_peer=1),
# and says so when the peer will not run.
source "$root/scripts/packages.sh"
peer_ready() {
  if ! ((${no_peer:-0})); then
    command -v "$2" > /dev/null || install_missing "$1" || true
    command -v "$2" > /dev/null && return 0
  fi
  echo "$(basename "$0"): $2 not run (--no-peer, or the Debian package $1 could not be installed): kerf figures only"
  return 1
}
