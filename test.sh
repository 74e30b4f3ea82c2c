#!/usr/bin/env bash
# The test suite in one command, as CI runs it (`.ci/run` calls exactly this script):
#   ./test.sh
# 1. Installs what the tests need and the machine lacks: rustfmt and clippy (rustup),
#    valgrind, pkg-config, ffmpeg and chromium (apt-get, when run as root), and
#    onnxruntime from PyPI into .venv (its wheel carries libonnxruntime.so) so that the
#    ort backend is tested too.
# 2. cargo fmt --check.
# 3. One build of the workspace, every target, in which clippy-driver compiles the
#    workspace's own crates (its lints are errors, as `cargo clippy -- -D warnings`) and
#    rustc the dependencies; then every test on that build. The C tests link the
#    libpvhpose.{so,a} this build makes.
# PVHPOSE_REQUIRE_ORT=1, PVHPOSE_REQUIRE_VALGRIND=1, PVHPOSE_REQUIRE_FFMPEG=1 and
# PVHPOSE_REQUIRE_CHROMIUM=1 make the ort backend's, the memcheck run's, the video test's
# and the browser tests' absence a failure, not a skip.
set -euo pipefail
cd "$(dirname "$0")"
export CARGO_TERM_COLOR=${CARGO_TERM_COLOR:-never}
start=$SECONDS
step() { printf '\n== %s (%ds)\n' "$1" $((SECONDS - start)); }

step "tools"
rustup component list --installed 2>/dev/null | grep -q '^rustfmt' || rustup component add rustfmt clippy
missing=()
command -v valgrind >/dev/null || missing+=(valgrind)
command -v pkg-config >/dev/null || missing+=(pkg-config)
command -v c++ >/dev/null || missing+=(g++)
command -v ffmpeg >/dev/null || missing+=(ffmpeg)
# The viewer's browser tests (cli/tests/view.rs): Debian's Chromium, headless.
[ -x /usr/bin/chromium ] || missing+=(chromium)
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    else
        echo "missing: ${missing[*]} (install them, or run as root with apt-get)" >&2
    fi
fi
if ! ls .venv/lib/python3*/site-packages/onnxruntime/capi/libonnxruntime.so.1* >/dev/null 2>&1; then
    python3 -m venv .venv && .venv/bin/pip install --quiet onnxruntime==1.31.1
fi
ORT_DYLIB_PATH=$(echo "$PWD"/.venv/lib/python3*/site-packages/onnxruntime/capi/libonnxruntime.so.1*)
export ORT_DYLIB_PATH PVHPOSE_REQUIRE_ORT=1 PVHPOSE_REQUIRE_VALGRIND=1 PVHPOSE_REQUIRE_FFMPEG=1
export PVHPOSE_REQUIRE_CHROMIUM=1

step "cargo fmt --check"
cargo fmt --all -- --check

step "build with clippy's lints on the workspace's crates"
# cargo clippy is cargo check with clippy-driver as the workspace's compiler; building with
# clippy-driver instead lints the same code and leaves the artifacts the tests run, so
# nothing is compiled twice. CLIPPY_ARGS is how cargo-clippy passes `-- -D warnings`.
RUSTC_WORKSPACE_WRAPPER=$(rustup which clippy-driver 2>/dev/null || command -v clippy-driver)
export RUSTC_WORKSPACE_WRAPPER CLIPPY_ARGS="-Dwarnings__CLIPPY_HACKERY__"
features=(--workspace --features pvhpose-tests/ort)
cargo build "${features[@]}" --all-targets

step "tests"
cargo test "${features[@]}"
step "done"
