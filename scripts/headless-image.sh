#!/usr/bin/env bash
# Builds the headless linesail, statically linked, and packages it with Containerfile into
# the image named by $1 (default linesail-headless), with podman (or buildah). The binary is
# built here by cargo, not inside a container, so no base image with a Rust toolchain is
# needed: the image is `FROM scratch` plus the binary (ARCHITECTURE.md, "The headless build").
# PODMAN_AS=USER builds the image as that user (rootless) when this runs as root.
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
cp "$target/$triple/release/linesail" Containerfile "$context/"
chmod 755 "$context" "$context/linesail"
as=()
if [ -n "${PODMAN_AS:-}" ]; then
  as=(runuser -u "$PODMAN_AS" --)
fi
# Run from the context, which the builder (maybe another user) can read.
if command -v podman >/dev/null; then
  (cd "$context" && "${as[@]}" podman build -q -t "$image" -f Containerfile .)
else
  (cd "$context" && "${as[@]}" buildah bud -q -t "$image" -f Containerfile .)
fi
echo "built image $image ($(stat -c %s "$context/linesail") bytes of binary)"
