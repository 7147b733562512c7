#!/bin/sh
# Checks that the committed bundle (crates/cli/assets/viewer.bundle.js) is what the documented
# build step makes from viewer/src and the pinned packages: installs them exactly as the lock file
# says (npm ci), builds into a temporary file and compares. Fails loudly on any difference.
set -eu
cd "$(dirname "$0")"
committed=../crates/cli/assets/viewer.bundle.js
npm ci --no-audit --no-fund --loglevel=error
tmp=$(mktemp "${TMPDIR:-/tmp}/viewer.bundle.XXXXXX.js")
trap 'rm -f "$tmp"' EXIT
node build.mjs "$tmp"
if ! cmp -s "$tmp" "$committed"; then
  echo "viewer/check.sh: $committed is not what 'cd viewer && npm ci && npm run build' makes from viewer/src." >&2
  echo "Rebuild it with that command and commit the result (viewer/README.md)." >&2
  cmp "$tmp" "$committed" >&2 || true
  exit 1
fi
echo "viewer bundle matches its sources ($(wc -c < "$committed") bytes)"
