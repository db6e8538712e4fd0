# Shared by the Quick start scripts: install what is missing, configure and build in build/.
# Sourced, not run. Idempotent: a second run installs nothing and rebuilds only what changed.
set -euo pipefail

MESHSKELETON_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
MESHSKELETON_BUILD="$MESHSKELETON_ROOT/build"

meshskeleton_packages() {
  # The package list of DEVELOPERS.md, between its packages:begin and packages:end markers.
  sed -n '/<!-- packages:begin -->/,/<!-- packages:end -->/p' "$MESHSKELETON_ROOT/DEVELOPERS.md" |
    grep -v -e '^<!--' -e '^```' | tr -s ' \n' '\n' | grep -v '^$'
}

meshskeleton_install_packages() {
  local missing=()
  local package
  for package in $(meshskeleton_packages); do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  if [ "$(id -u)" -ne 0 ]; then
    echo "These Debian packages are missing; run this script as root, or install them:" >&2
    echo "  apt-get install --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
  echo "Installing ${#missing[@]} missing Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
}

meshskeleton_build() {
  cmake -S "$MESHSKELETON_ROOT" -B "$MESHSKELETON_BUILD" \
    -DCMAKE_BUILD_TYPE=Release -DPython3_EXECUTABLE=/usr/bin/python3
  cmake --build "$MESHSKELETON_BUILD" --parallel "$(nproc)"
}
