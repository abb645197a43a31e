#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# First-use set-up of what the project's flows need, one step a call, with the step's time.
#   scripts/setup.sh prereqs          a C++ compiler, make, Python >= 3.11 with venv
#   scripts/setup.sh apt PKG...       Debian packages: installed as root with apt-get, else the one command to run
# The pip steps live in the Makefile (they are stamped files of .venv); this script times them too:
#   scripts/setup.sh pip LABEL CMD... a timed command, printed as one line
set -u

step="${1:-}"; shift || true
started=$(date +%s)

done_line() { echo "setup: $1 ($(( $(date +%s) - started )) s)"; }

case "$step" in
  prereqs)
    python="${PYTHON:-python3}"
    command -v "$python" >/dev/null 2>&1 || { echo "error: $python not found; install Python 3.11 or newer (sudo apt-get install -y python3 python3-venv)"; exit 1; }
    "$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))' || { echo "error: Python 3.11 or newer is needed (found $("$python" --version 2>&1))"; exit 1; }
    "$python" -c 'import venv, ensurepip' 2>/dev/null || { echo "error: $python has no venv/ensurepip; install it with: sudo apt-get install -y python3-venv"; exit 1; }
    command -v make >/dev/null 2>&1 || { echo "error: make not found; install it with: sudo apt-get install -y make"; exit 1; }
    command -v c++ >/dev/null 2>&1 || command -v g++ >/dev/null 2>&1 || { echo "error: no C++ compiler (Verilator needs one); install it with: sudo apt-get install -y g++"; exit 1; }
    ;;
  apt)
    missing=()
    for pkg in "$@"; do
      dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
    done
    [ ${#missing[@]} -eq 0 ] && exit 0
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
      export DEBIAN_FRONTEND=noninteractive
      # An update only when the package lists are missing or older than a day.
      if [ -z "$(find /var/lib/apt/lists -maxdepth 1 -name '*Packages*' -mtime -1 2>/dev/null | head -n 1)" ]; then
        apt-get update -qq >/dev/null || { echo "error: apt-get update failed"; exit 1; }
      fi
      apt-get install -y -qq "${missing[@]}" >/dev/null || { echo "error: apt-get install ${missing[*]} failed"; exit 1; }
      done_line "apt-get install ${missing[*]}"
    else
      echo "error: missing Debian packages: ${missing[*]}; install them with: sudo apt-get install -y ${missing[*]}"
      exit 1
    fi
    ;;
  pip)
    label="$1"; shift
    "$@" || { echo "error: $label failed"; exit 1; }
    done_line "$label"
    ;;
  *)
    echo "usage: scripts/setup.sh prereqs | apt PKG... | pip LABEL CMD..."; exit 2 ;;
esac
