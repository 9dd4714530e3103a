#!/usr/bin/env bash
# The web tests on a machine without the web set-up: each tests/web/*.mjs must exit 77 (CTest:
# skipped), not fail, when there is no web/node_modules (tools/setup --web), no built site
# (tools/build-web) and no csmp CLI. Run from a copy of tests/ and web/ without node_modules,
# so that it proves the skip even where the set-up is present (CTest: web_tests_skip_without_setup).
#
#   tests/web/skip_without_setup.sh [NODE] [SOURCE_DIR]     (default: node, this repository)
#
# Exit 0: every script skipped; 1: one did not (its exit code and output are shown).
set -euo pipefail
node=${1:-node}
src=${2:-$(cd "$(dirname "$0")/../.." && pwd)}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/csmp-web-skip.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
tar -C "$src" --exclude=node_modules -cf - tests web | tar -C "$tmp" -xf -
# The copy is what a fresh clone has; the site and the CLI are paths that do not exist.
if [[ -e $tmp/web/node_modules ]]; then
  echo "skip_without_setup: the copy in $tmp still has web/node_modules" >&2
  exit 1
fi

count=0
failed=0
for t in "$tmp"/tests/web/*.mjs; do
  count=$((count + 1))
  name=tests/web/$(basename "$t")
  # 20 s: a skip is a few file checks; a script that gets past them would start a browser or
  # load a module and be stopped here (exit 124) instead of hanging CTest.
  rc=0
  out=$(timeout 20 "$node" "$t" "$tmp/no-site" "$tmp/no-csmp" --no-screenshots 2>&1) || rc=$?
  if [[ $rc -eq 77 ]] && grep -q 'skipped' <<<"$out"; then
    echo "ok   $name: exit 77: ${out##*$'\n'}"
  else
    echo "FAIL $name: exit $rc (expected 77 and a line saying why it skipped); its output:"
    sed 's/^/     /' <<<"$out"
    failed=$((failed + 1))
  fi
done

# With puppeteer-core and a site but no browser: browser_test.mjs must skip before it imports
# puppeteer-core (the stand-in package throws when imported) or serves anything.
stub=$tmp/web/node_modules/puppeteer-core
mkdir -p "$stub" "$tmp/site"
echo '{"name": "puppeteer-core", "main": "index.js"}' >"$stub/package.json"
echo "throw new Error('puppeteer-core imported before the skip checks');" >"$stub/index.js"
touch "$tmp/site/index.html" "$tmp/site/csmp.js" "$tmp/site/csmp.wasm"
count=$((count + 1))
rc=0
out=$(CHROMIUM=$tmp/no-chromium timeout 20 "$node" "$tmp/tests/web/browser_test.mjs" "$tmp/site" \
  --no-screenshots 2>&1) || rc=$?
if [[ $rc -eq 77 ]] && grep -q "no browser at $tmp/no-chromium" <<<"$out"; then
  echo "ok   tests/web/browser_test.mjs without Chromium: exit 77: $out"
else
  echo "FAIL tests/web/browser_test.mjs without Chromium: exit $rc (expected 77); its output:"
  sed 's/^/     /' <<<"$out"
  failed=$((failed + 1))
fi

if [[ $count -le 1 ]]; then
  echo "skip_without_setup: no tests/web/*.mjs in $src" >&2
  exit 1
fi
echo "$((count - failed)) of $count runs of the web test scripts skipped without the web set-up"
[[ $failed -eq 0 ]]
