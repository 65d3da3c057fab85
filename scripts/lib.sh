# Shared by scripts/run and scripts/test: install what is missing, then
# configure and build incrementally. Sourced, not run.

NOISEGEN_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

# Debian 12 packages the build, the tests and the default render need.
NOISEGEN_PACKAGES=(
  cmake ninja-build make g++ pkg-config
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers
  glslang-dev glslang-tools spirv-tools
  libglm-dev libopenexr-dev libcli11-dev nlohmann-json3-dev libpng-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev libnoise-dev time bsdutils clang-format
  libfftw3-dev dieharder python3-numpy python3-openimageio openimageio-tools
)

# ng_install_missing [PACKAGE...]: those (default: NOISEGEN_PACKAGES) not yet
# installed, with apt-get.
ng_install_missing() {
  local missing=()
  local package
  [ $# -gt 0 ] || set -- "${NOISEGEN_PACKAGES[@]}"
  for package in "$@"; do
    dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" ||
      missing+=("$package")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "noisegen: installing missing Debian packages: ${missing[*]}" >&2
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "noisegen: error: need root or sudo to install ${missing[*]}" >&2; return 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update -qq &&
    "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# ng_install_node_tools BUILD_DIR: npm's ktx-parse (pinned) in
# BUILD_DIR/node_modules, the KTX2 reader independent of noisegen that
# engine_outputs_test.py checks the KTX2 outputs with (the test finds it there
# through NODE_PATH set by tests/cli/cli.cmake). npm is Debian's when missing.
# A failed install is a warning: the test then says it skipped that check.
NOISEGEN_NODE_TOOLS=(ktx-parse@2.0.0)
ng_install_node_tools() {
  local dir=$1
  [ -f "$dir/node_modules/ktx-parse/package.json" ] && return 0
  command -v npm >/dev/null || ng_install_missing npm || return 0
  mkdir -p "$dir"
  npm install --prefix "$dir" --no-save --no-audit --no-fund --loglevel=error \
    "${NOISEGEN_NODE_TOOLS[@]}" >/dev/null ||
    echo "noisegen: warning: npm could not install ${NOISEGEN_NODE_TOOLS[*]}; engine_outputs skips the ktx-parse check" >&2
}

# ng_build BUILD_DIR [extra cmake arguments...]
ng_build() {
  local dir=$1
  shift
  if [ ! -f "$dir/build.ninja" ]; then
    cmake -S "$NOISEGEN_ROOT" -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null || return 1
  fi
  # --quiet: no progress lines, so a build with nothing to do prints nothing
  # but compiler messages still show.
  ninja -C "$dir" --quiet
}
