#!/usr/bin/env bash
# Builds and runs every test: the C++ tests (plain in build/, ASan+UBSan in build-asan/), a
# find_package(hairline) consumer against an installed copy, then the Python package (pip install .)
# and all of tests/python. Every stage runs even after a failure; the exit status is non-zero if
# any failed. At most 2 parallel jobs (the machines have 2 cores).
set -uo pipefail
export PIP_ROOT_USER_ACTION=ignore  # root is expected here (CI); older pips ignore it
cd "$(dirname "$0")/.."

PY=${PYTHON:-python3}
JOBS=${HAIRLINE_JOBS:-2}
failed=()

bash scripts/install-deps.sh || { echo "test.sh: installing the dependencies failed" >&2; exit 1; }

stage() {  # stage NAME COMMAND...: runs the command, remembers a failure by name
  local name=$1
  shift
  echo "=== $name"
  if "$@"; then
    return 0
  fi
  echo "=== $name FAILED" >&2
  failed+=("$name")
  return 1
}

cpp_tests() {  # cpp_tests BUILD_DIR CMAKE_ARGS...
  local dir=$1
  shift
  cmake -S . -B "$dir" -G Ninja "$@" &&
    cmake --build "$dir" -j "$JOBS" &&
    ctest --test-dir "$dir" --output-on-failure -j "$JOBS"
}

consumer() {  # install the library into a scratch prefix and build a project that finds it
  local prefix=build/install-test
  rm -rf "$prefix" build/consumer
  cmake --install build --prefix "$prefix" >/dev/null &&
    cmake -S tests/cmake_consumer -B build/consumer -G Ninja -DCMAKE_PREFIX_PATH="$PWD/$prefix" >/dev/null &&
    cmake --build build/consumer -j "$JOBS" &&
    build/consumer/hairline_consumer
}

if stage "C++ tests" cpp_tests build -DCMAKE_BUILD_TYPE=Release; then
  stage "find_package(hairline) consumer" consumer
fi
# Sanitizers need frames and no recovery; -O1 keeps the build light and the reports readable.
stage "C++ tests (ASan+UBSan)" cpp_tests build-asan -DCMAKE_BUILD_TYPE=Debug -DHAIRLINE_SANITIZE=ON \
  -DCMAKE_CXX_FLAGS="-O1 -g"

# The build dependencies are installed already: no isolated environment, nothing downloaded.
if stage "pip install ." "$PY" -m pip install -q --no-build-isolation .; then
  # pytest puts tests/python, not python/, on sys.path: the installed package is the one tested.
  # The package uses its AVX2 core where the CPU runs it; the exactness tests run again on the
  # portable core (the two are compared bit for bit in test_scene.py as well).
  stage "Python tests" "$PY" -m pytest -q -p no:cacheprovider tests/python
  stage "Python exactness tests, portable core" env HAIRLINE_ISA=portable "$PY" -m pytest -q -p no:cacheprovider \
    tests/python/test_exact.py
fi

if [ ${#failed[@]} -gt 0 ]; then
  echo "test.sh: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "test.sh: all stages passed"
