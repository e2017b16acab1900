#!/usr/bin/env bash
# Builds the headless linesail, statically linked, and packages it with Containerfile into
# the image named by $1 (default linesail-headless), with podman (or buildah). The binary is
# built here by cargo, not inside a container, so no base image with a Rust toolchain is
# needed: the image is `FROM scratch` plus the binary (ARCHITECTURE.md, "The headless build").
set -euo pipefail
cd "$(dirname "$0")/.."
image="${1:-linesail-headless}"
target="${CARGO_TARGET_DIR:-target}"
triple=x86_64-unknown-linux-gnu
# crt-static links glibc in: the binary then runs on an empty root file system. It applies
# to the target only (with --target, build scripts stay dynamic).
RUSTFLAGS="-C target-feature=+crt-static" \
  cargo build --release --locked --no-default-features --bin linesail --target "$triple"
context=$(mktemp -d)
trap 'rm -rf "$context"' EXIT
cp "$target/$triple/release/linesail" "$context/linesail"
if command -v podman >/dev/null; then
  podman build -q -t "$image" -f Containerfile "$context"
else
  buildah bud -q -t "$image" -f Containerfile "$context"
fi
echo "built image $image ($(stat -c %s "$context/linesail") bytes of binary)"
