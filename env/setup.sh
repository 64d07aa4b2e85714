#!/usr/bin/env bash
# Install the Debian packages listed in env/packages.txt (or in the list given as the argument,
# e.g. env/packages-clients.txt for make test-clients / test-cluster) that are missing.
# Works as root on a fresh Debian machine; as another user it prints the command to run.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
list=${1:-$here/packages.txt}
mapfile -t pkgs < <(sed -e 's/#.*//' -e '/^[[:space:]]*$/d' "$list")
missing=()
for p in "${pkgs[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "env/setup.sh: installing ${#missing[@]} missing package(s): ${missing[*]}" >&2
cmd=(apt-get install -y --no-install-recommends "${missing[@]}")
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    sudo apt-get update -q && sudo env DEBIAN_FRONTEND=noninteractive "${cmd[@]}"
    exit 0
  fi
  echo "env/setup.sh: not root. Run this, then try again:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y --no-install-recommends ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
apt-get update -q >&2
"${cmd[@]}" >&2
