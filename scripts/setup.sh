#!/usr/bin/env bash
# Installs what a fresh machine lacks for building and testing crossquad, and does
# nothing slow when everything is there. Called by `npm start` and `npm test`.
#   Debian packages: emscripten, libeigen3-dev, libgtest-dev, cmake, g++, chromium, gmsh
#   npm packages:    npm ci (when node_modules is missing or older than package-lock.json)
set -euo pipefail
cd "$(dirname "$0")/.."

say() { printf 'setup: %s\n' "$*" >&2; }

missing=()
command -v emcc >/dev/null 2>&1 || missing+=(emscripten)
[ -f /usr/include/eigen3/Eigen/Core ] || missing+=(libeigen3-dev)
[ -f /usr/include/gtest/gtest.h ] || missing+=(libgtest-dev)
command -v cmake >/dev/null 2>&1 || missing+=(cmake)
command -v g++ >/dev/null 2>&1 || missing+=(g++)
command -v chromium >/dev/null 2>&1 || [ -x /usr/lib/chromium/chromium ] || missing+=(chromium)
# Gmsh reads our .msh files in a test, and is the reference of `npm run compare`.
command -v gmsh >/dev/null 2>&1 || missing+=(gmsh)

if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ] && ! command -v sudo >/dev/null 2>&1; then
    say "missing Debian packages: ${missing[*]}; install them as root (apt-get install ${missing[*]})"
    exit 1
  fi
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
  say "installing Debian packages: ${missing[*]} (apt-get, about a minute)"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq "${missing[@]}" >/dev/null
  say "installed ${missing[*]}"
else
  say "Debian packages present (emscripten, eigen, gtest, cmake, g++, chromium, gmsh)"
fi

if [ ! -d node_modules ] || [ package-lock.json -nt node_modules/.package-lock.json ]; then
  say "installing npm packages (npm ci)"
  npm ci --no-audit --no-fund --loglevel=error
else
  say "npm packages present"
fi
