#!/usr/bin/env bash
# Installs hairline and runs its demonstration (extra arguments go to `hairline demo`).
set -euo pipefail
export PIP_ROOT_USER_ACTION=ignore  # root is expected here (CI); older pips ignore it
cd "$(dirname "$0")/.."
PY=${PYTHON:-python3}
bash scripts/install-deps.sh
"$PY" -m pip install -q --no-build-isolation .
exec "$PY" -m hairline.cli demo "$@"
