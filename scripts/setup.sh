#!/usr/bin/env bash
# Installs what `npm start` (setup.sh start) or `npm test` (setup.sh test) needs on a fresh
# Debian 12 machine. Idempotent: a second run finds everything present and does nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
purpose="${1:-test}"  # start | test | native (the Debian packages only, for the C++ twin by hand)

# Debian packages. Every purpose but native runs npm ci, whose headless-gl (the gl dev
# dependency, valo/node's engine) builds a small native module: python3, make and g++. The
# tests also need Chromium (WebGL2 on SwiftShader) and Xvfb (an X display for headless-gl);
# the C++ twin a compiler, CMake, libepoxy, EGL with Mesa's llvmpipe, GoogleTest, SDL2, GLM,
# libpng, Assimp, nlohmann-json and stb; and emscripten for its web build.
wanted=(python3 make g++)
if [ "$purpose" = test ] || [ "$purpose" = native ]; then
  wanted+=(chromium xvfb cmake pkg-config libepoxy-dev libegl-dev libegl1-mesa-dev libgl1-mesa-dri libgtest-dev
    libsdl2-dev libglm-dev libpng-dev libassimp-dev nlohmann-json3-dev libstb-dev emscripten)
fi
missing=()
for pkg in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: run as root, or install: apt-get install ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

# Node packages, from the lock file. Browsers come from Debian, never from a download.
stamp=node_modules/.valo-lock-sha256
want=$(sha256sum package-lock.json | cut -d' ' -f1)
if [ "$purpose" != native ] && { [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; }; then
  echo "setup: installing node packages (npm ci)"
  PUPPETEER_SKIP_DOWNLOAD=1 PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund
  echo "$want" > "$stamp"
fi
