#!/usr/bin/env bash
# Install what building and testing libpowertrain needs, if it is missing.
# Debian 12 packages; run as root (or with sudo available). Extra package
# names may be given as arguments (e.g. clang for the fuzzers).
set -euo pipefail

need=()
have_cmd() { command -v "$1" >/dev/null 2>&1; }
have_cmd cc || need+=(gcc)
have_cmd c++ || need+=(g++)
have_cmd meson || need+=(meson)
have_cmd ninja || need+=(ninja-build)
have_cmd pkg-config || need+=(pkg-config)
have_cmd nm || need+=(binutils)
have_cmd python3 || need+=(python3)
[ -x /usr/bin/python3 ] || need+=(python3)
pkg-config --exists libcjson 2>/dev/null || need+=(libcjson-dev)
for p in "$@"; do
  dpkg -s "$p" >/dev/null 2>&1 || need+=("$p")
done

if [ ${#need[@]} -eq 0 ]; then
  exit 0
fi
echo "deps: installing ${need[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if have_cmd sudo; then SUDO=sudo; else
    echo "deps: missing ${need[*]}; run as root or install them" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
