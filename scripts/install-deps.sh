#!/usr/bin/env bash
# Installs the Debian 12 packages AgeWalk needs to build, test and run. Idempotent: packages that are
# already installed are skipped, and apt is not touched at all when nothing is missing.
# Works as root, or through sudo otherwise.
set -euo pipefail

packages=(
  # toolchain (a bare Debian 12 has none of it)
  build-essential cmake ninja-build pkg-config
  # engine and analysis
  libglm-dev nlohmann-json3-dev
  # command line, tests, benchmarks
  libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  # visualisation and video (VTK's Debian build brings Qt 5 with it), and rendering without a display
  libvtk9-dev libx11-dev libvtk9-qt-dev qtbase5-dev libqt5opengl5-dev libopencv-dev
  xvfb xauth ffmpeg
  # labels in any script: one face with Latin, Greek, Cyrillic and CJK, one with symbols and emoji (in
  # outline, as VTK and OpenCV draw text), for the 3D view, charts, strips and the app; FreeType to ask
  # which of them has a label's characters
  fonts-wqy-zenhei fonts-symbola libfreetype-dev
  # H.264 at x264's fast presets through OpenCV's GStreamer backend (appsrc, videoconvert, x264enc, mp4mux)
  gstreamer1.0-plugins-base gstreamer1.0-plugins-good gstreamer1.0-plugins-ugly
)
# `install-deps.sh fuzz`: clang with libFuzzer and the sanitizer runtimes as well.
if [ "${1:-}" = "fuzz" ]; then
  packages+=(clang libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

if [ "$(id -u)" -eq 0 ]; then
  sudo=()
elif command -v sudo >/dev/null 2>&1; then
  sudo=(sudo)
else
  echo "install-deps: missing packages (${missing[*]}) and not root, and sudo is not available" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
