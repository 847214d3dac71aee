#!/usr/bin/env bash
# Every robots/*/generate.py, run on a copy of robots/, rewrites exactly the committed files: the
# descriptions are the generators' output, not hand edits. Usage: robot_generators_test.sh
# SOURCE_DIR
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp -r "$1/robots" "$tmp/robots"
for generator in "$tmp"/robots/*/generate.py; do
  /usr/bin/python3 "$generator" >/dev/null
done
if ! diff -r "$1/robots" "$tmp/robots" >"$tmp/diff.txt"; then
  echo "robot_generators_test: FAIL: a generator's output differs from the committed files:" >&2
  head -20 "$tmp/diff.txt" >&2
  exit 1
fi
echo "robot_generators_test: every generator reproduces its committed files"
