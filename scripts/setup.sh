#!/usr/bin/env bash
# Installs every Debian package corridor_push builds, tests or runs with.
# Idempotent: packages already present are skipped, so a second run is quick.
# Quiet: one line per step (what it installs, how long it took); apt's own
# output goes to a log in /tmp and is printed only when a step fails.
# Runs as root (apt-get) or as a user with sudo.
set -euo pipefail

PACKAGES=(
  build-essential cmake pkg-config git ccache
  libeigen3-dev libyaml-cpp-dev libspdlog-dev libfmt-dev
  nlohmann-json3-dev libcli11-dev libcpp-httplib-dev libssl-dev libmicrohttpd-dev
  libopencv-dev libopencv-contrib-dev
  libapriltag-dev
  libompl-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libboost-program-options-dev
  libbox2d-dev
  libplplot-dev plplot-driver-cairo fonts-dejavu-core
  libcairo2-dev poppler-utils
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  ffmpeg
  slurm-wlm munge
  chromium chromium-driver nodejs
  clang libclang-rt-14-dev libfuzzer-14-dev
)


missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

install_npm_packages() {
# ---- begin: ui browser test (the console page, tests/ui/browser) -------------
# tests/ui drives the console page in the system Chromium (above) with
# playwright-core from npm, pinned by tests/ui/browser/package-lock.json.
# Playwright's own browser download is never used. The image's Node.js comes
# with npm; without npm the browser test skips with a message.
UI_BROWSER_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/ui/browser"
if [ ! -d "$UI_BROWSER_DIR/node_modules/playwright-core" ]; then
  if command -v npm > /dev/null 2>&1; then
    echo "setup: npm ci in tests/ui/browser (playwright-core)"
    PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --prefix "$UI_BROWSER_DIR" --no-audit --no-fund --loglevel=error
  else
    echo "setup: no npm: the browser test (test_ui_browser) will be skipped"
  fi
fi
# ---- end: ui browser test ---------------------------------------------------
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages present"
  install_npm_packages
  exit 0
fi

SUDO=()
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null 2>&1; then
    echo "setup: missing ${missing[*]}; run as root or install sudo" >&2
    exit 1
  fi
  SUDO=(sudo)
fi

LOG=$(mktemp /tmp/corridor_push_setup.XXXXXX.log)

# step WHAT COMMAND...: runs COMMAND with its output in $LOG and prints one
# line; on failure prints the log and exits with the command's status.
step() {
  local what=$1 start=$SECONDS rc=0
  shift
  "$@" >>"$LOG" 2>&1 || rc=$?
  if [ $rc -ne 0 ]; then
    echo "setup: $what FAILED after $((SECONDS - start)) s (exit $rc); its output ($LOG):" >&2
    cat "$LOG" >&2
    exit $rc
  fi
  echo "setup: $what ($((SECONDS - start)) s)"
}

apt=("${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get -y -q)
step "update the package lists" "${apt[@]}" update
step "install ${#missing[@]} packages: ${missing[*]}" "${apt[@]}" install --no-install-recommends "${missing[@]}"
rm -f "$LOG"
install_npm_packages
