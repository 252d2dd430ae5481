# Sourced by the scripts: repository root, dependency install, preset build.
set -euo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo"
export PATH=/usr/local/cuda/bin:$PATH

# install_missing_packages LABEL PACKAGE...: apt-get installs those not yet installed (no
# recommends), as root or through sudo; quiet when all are there.
install_missing_packages() {
  local label=$1 p
  shift
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  ((${#missing[@]})) || return 0
  echo "$label: installing ${missing[*]}" >&2
  local sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null ||
    { echo "$label: apt-get install ${missing[*]} failed" >&2; return 1; }
}

build_preset() {  # build_preset NAME: configure (building Kokkos if needed) and build
  local preset=$1
  echo "== configure and build: $preset" >&2
  cmake --preset "$preset" >"build-$preset.configure.log" 2>&1 || { cat "build-$preset.configure.log" >&2; return 1; }
  cmake --build --preset "$preset" -j "$(nproc)"
}
