#!/usr/bin/env bash
# Trunk's post-build hook: runs binaryen's wasm-opt -Oz, twice, over the release build's module.
# wasm-opt comes from the npm registry's `binaryen` package, pinned in tests/web/package.json
# (`npm ci` in tests/web installs it) and run under node, where it takes minutes on two
# cores; its output is cached by the input's SHA-256, so an unchanged module costs nothing.
#
# Debug builds (`trunk serve`) are left alone. A release build without binaryen installed
# stops with the command that installs it, unless LINESAIL_WASM_OPT=skip.
set -euo pipefail

[ "${TRUNK_PROFILE:-}" = "release" ] || exit 0
[ "${LINESAIL_WASM_OPT:-}" = "skip" ] && { echo "wasm-opt: skipped (LINESAIL_WASM_OPT=skip)"; exit 0; }

here="$(cd "$(dirname "$0")" && pwd)"
opt="$here/node_modules/binaryen/bin/wasm-opt"
if [ ! -f "$opt" ]; then
  echo "wasm-opt: binaryen is not installed; run: (cd tests/web && npm ci)" >&2
  echo "          or build without it: LINESAIL_WASM_OPT=skip trunk build --release" >&2
  exit 1
fi
version=$(node -e "console.log(require('$here/node_modules/binaryen/package.json').version)")
cache="${LINESAIL_WASM_OPT_CACHE:-$HOME/.cache/linesail-wasm-opt}"
mkdir -p "$cache"

# The subresource-integrity digest Trunk wrote into the page for a file.
sri() { python3 -c 'import base64, hashlib, sys; print("sha384-" + base64.b64encode(hashlib.sha384(open(sys.argv[1], "rb").read()).digest()).decode())' "$1"; }

for wasm in "$TRUNK_STAGING_DIR"/*.wasm; do
  key=$(sha256sum "$wasm" | cut -c1-64)
  old_sri=$(sri "$wasm")
  hit="$cache/$key-binaryen-$version-Oz-Oz.wasm"
  before=$(stat -c %s "$wasm")
  if [ -f "$hit" ]; then
    echo "wasm-opt: cached output for $(basename "$wasm") ($key)"
  else
    echo "wasm-opt: optimising $(basename "$wasm") ($before bytes) with binaryen $version -Oz -Oz (minutes under node)"
    start=$(date +%s)
    # Two rounds of -Oz: the second finds what the first's inlining and merging left (about
    # 6 kB more; docs/guide/web.md, "Size and first draw").
    node "$opt" "$wasm" -Oz -Oz --enable-bulk-memory --enable-nontrapping-float-to-int \
      --enable-sign-ext --enable-mutable-globals --enable-reference-types --enable-multivalue --enable-simd \
      -o "$hit.tmp"
    mv "$hit.tmp" "$hit"
    echo "wasm-opt: took $(( $(date +%s) - start )) s"
  fi
  cp "$hit" "$wasm"
  # The page preloads the module with its digest: give it the new module's.
  new_sri=$(sri "$wasm")
  for html in "$TRUNK_STAGING_DIR"/*.html; do
    sed -i "s|$old_sri|$new_sri|g" "$html"
  done
  echo "wasm-opt: $(basename "$wasm") $before -> $(stat -c %s "$wasm") bytes"
done
