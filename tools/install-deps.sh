#!/bin/sh
# Installs the Debian 12 packages the build needs, only those that are missing.
# Non-interactive and idempotent; run as root (or with sudo available).
set -eu
packages="cmake g++ make pkg-config zlib1g-dev libcli11-dev libeigen3-dev libgtest-dev \
libavcodec-dev libavformat-dev libavutil-dev libswscale-dev \
pybind11-dev python3-dev python3-numpy python3-pytest"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
SUDO=""
[ "$(id -u)" = 0 ] || SUDO="sudo"
echo "install-deps: installing$missing" >&2
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing >/dev/null
