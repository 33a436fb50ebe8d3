# Sourced by setup.sh and the benchmark scripts: install_missing PACKAGE... installs the
# Debian packages that are not installed yet (with sudo when not root) and nothing else.
# Never with the recommended packages: liggghts recommends paraview, whose Python module
# conflicts with python3-vtk9, so apt would remove libvtk9-dev and kerf would not build.
install_missing() {
  local missing=() p sudo=""
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "$(basename "$0"): installing ${missing[*]}"
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get update -q
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends "${missing[@]}"
}
