#!/usr/bin/env bash
# Shared set-up for tools/demo.sh and tools/test.sh: a .venv at the repo root with
# torch 2.13.0 (installed first, so that the package's own dependencies never pick the build),
# the package with its dev extra, and the system GL libraries for offscreen rendering.
# TORCH_INDEX_URL, when set, is the only index torch is installed from (e.g. the CPU build:
# TORCH_INDEX_URL=https://download.pytorch.org/whl/cpu); unset, pip's configured index is used.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

GL_PACKAGES="libegl1 libegl-mesa0 libgl1 libgl1-mesa-dri libosmesa6"
BROWSER_PACKAGE="chromium-headless-shell"

have_lib() { ldconfig -p 2>/dev/null | grep -q "$1"; }

# tools/test.sh calls this: the report's rendering test opens report.html in headless Chromium.
ensure_browser() {
  if command -v chromium-headless-shell >/dev/null || command -v chromium >/dev/null; then return 0; fi
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "setup: installing $BROWSER_PACKAGE for the report's browser test"
    { DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$BROWSER_PACKAGE" >/dev/null 2>&1 ||
      { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "$BROWSER_PACKAGE" >/dev/null; }; } ||
      echo "setup: could not install $BROWSER_PACKAGE: the browser test will be skipped" >&2
  else
    echo "setup: no headless Chromium (e.g. sudo apt-get install $BROWSER_PACKAGE): the browser test will be skipped" >&2
  fi
}
# tools/test.sh calls this: the ray backends' tests need the distributed extra (Ray).
ensure_distributed() {
  local stamp=.venv/.mjmultion-distributed
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then return 0; fi
  echo "setup: installing mjmultion[distributed] (Ray) into .venv for the ray backends' tests (log: .venv/pip.log)"
  .venv/bin/python -m pip install -e ".[dev,distributed]" >> .venv/pip.log 2>&1 \
    || { tail -n 30 .venv/pip.log >&2; echo "setup: pip failed (see .venv/pip.log)" >&2; exit 1; }
  .venv/bin/python -c 'import ray' || { echo "setup: ray did not install (see .venv/pip.log)" >&2; exit 1; }
  echo "$want" > "$stamp"
}
if ! { have_lib 'libEGL.so.1' && have_lib 'libEGL_mesa.so.0'; } && ! have_lib 'libOSMesa.so'; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
    echo "setup: installing the GL libraries for offscreen rendering: $GL_PACKAGES"
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $GL_PACKAGES >/dev/null
  else
    echo "setup: no EGL or OSMesa library found. Install them, e.g.: sudo apt-get install $GL_PACKAGES" >&2
    exit 1
  fi
fi

PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  "$PYTHON" -c 'import sys; sys.exit(sys.version_info < (3, 10))' \
    || { echo "setup: Python >= 3.10 is needed ($PYTHON is $("$PYTHON" --version 2>&1))" >&2; exit 1; }
  echo "setup: creating .venv"
  "$PYTHON" -m venv .venv
fi
stamp=.venv/.mjmultion-installed
want="$(sha256sum pyproject.toml | cut -d' ' -f1)"
if [ ! -f "$stamp" ] || [ "$(cat "$stamp")" != "$want" ]; then
  torch_index=()
  if [ -n "${TORCH_INDEX_URL:-}" ]; then torch_index=(--index-url "$TORCH_INDEX_URL"); fi
  echo "setup: installing torch 2.13.0${TORCH_INDEX_URL:+ from $TORCH_INDEX_URL} and mjmultion[dev] into .venv" \
       "(log: .venv/pip.log)"
  {
    .venv/bin/python -m pip install --upgrade pip &&
    .venv/bin/python -m pip install ${torch_index[@]+"${torch_index[@]}"} torch==2.13.0 &&
    .venv/bin/python -m pip install -e ".[dev]"
  } > .venv/pip.log 2>&1 || { tail -n 30 .venv/pip.log >&2; echo "setup: pip failed (see .venv/pip.log)" >&2; exit 1; }
  .venv/bin/python -c 'import torch, mujoco, dm_control, skfmm, trimesh, cv2, av, tqdm' \
    || { echo "setup: the install did not complete (see .venv/pip.log)" >&2; exit 1; }
  echo "$want" > "$stamp"
fi
export MUJOCO_GL=${MUJOCO_GL:-egl}
