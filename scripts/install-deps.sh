#!/usr/bin/env bash
# Installs what building and testing hairline needs: the C++ toolchain and GoogleTest from apt,
# the Python build and test packages from pip. Idempotent: whatever is already there is skipped,
# and apt is not touched at all when nothing from it is missing.
set -euo pipefail
export PIP_ROOT_USER_ACTION=ignore  # root is expected here (CI); older pips ignore it

PY=${PYTHON:-python3}

apt_missing=()
command -v cmake >/dev/null 2>&1 || apt_missing+=(cmake)
command -v ninja >/dev/null 2>&1 || apt_missing+=(ninja-build)
command -v g++ >/dev/null 2>&1 || apt_missing+=(g++)
[ -f /usr/include/gtest/gtest.h ] || apt_missing+=(libgtest-dev)
[ -f /usr/include/oneapi/tbb.h ] || [ -f /usr/include/tbb/tbb.h ] || apt_missing+=(libtbb-dev)
if ! command -v "$PY" >/dev/null 2>&1; then
  apt_missing+=(python3 python3-dev python3-pip)
else
  # The module needs Python.h of the interpreter that will import it.
  if ! "$PY" -c 'import os, sysconfig, sys; sys.exit(not os.path.exists(os.path.join(sysconfig.get_paths()["include"], "Python.h")))'; then
    apt_missing+=(python3-dev)
  fi
  "$PY" -m pip --version >/dev/null 2>&1 || apt_missing+=(python3-pip)
fi

if [ ${#apt_missing[@]} -gt 0 ]; then
  echo "install-deps: apt-get install ${apt_missing[*]}"
  SUDO=""
  if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${apt_missing[@]}"
fi

# Python packages: "import name|pip requirement|minimum version".
pip_missing=$("$PY" - <<'PYEOF'
import importlib, importlib.metadata as md

wanted = [
    ("numpy", "numpy", None),
    ("nanobind", "nanobind", "2.2"),
    ("scikit_build_core", "scikit-build-core", "0.10"),
    ("pytest", "pytest", None),
    ("hypothesis", "hypothesis", None),
    ("mpmath", "mpmath", None),
    ("sympy", "sympy", None),
    ("PIL", "Pillow", None),
    ("pxr", "usd-core", None),  # the optional USD loader's tests
]

def version_tuple(v):
    out = []
    for part in v.split("."):
        digits = "".join(c for c in part if c.isdigit())
        if not digits:
            break
        out.append(int(digits))
    return tuple(out)

missing = []
for module, dist, minimum in wanted:
    try:
        importlib.import_module(module)
        if minimum and version_tuple(md.version(dist)) < version_tuple(minimum):
            raise ImportError
    except Exception:
        missing.append(f"{dist}>={minimum}" if minimum else dist)
print(" ".join(missing))
PYEOF
)

if [ -n "$pip_missing" ]; then
  echo "install-deps: pip install $pip_missing"
  # shellcheck disable=SC2086  # the list is meant to split into arguments
  if ! "$PY" -m pip install -q $pip_missing; then
    # A distribution Python marked externally managed (PEP 668) refuses plain installs.
    "$PY" -m pip install -q --break-system-packages $pip_missing
  fi
fi
echo "install-deps: all dependencies present"
