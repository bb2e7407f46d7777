#!/usr/bin/env bash
# cmake/find_npm.sh on fake machines: npm on PATH, npm bundled beside a
# NodeSource-style node, node without npm, and which nodejs lets Debian's npm in.
set -u
source "$(dirname "$0")/../../cmake/find_npm.sh"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
passed=0 failed=0
check() {  # check NAME EXPECTED ACTUAL
  if [[ "$2" == "$3" ]]; then passed=$((passed + 1)); else
    failed=$((failed + 1)); echo "FAIL $1: expected '$2', got '$3'"; fi
}
# Only these tools on PATH, so the machine's own node and npm stay out of sight.
mkdir -p "$scratch/tools"
for t in dirname readlink; do ln -s "$(command -v $t)" "$scratch/tools/$t"; done

# 1. npm on PATH.
mkdir -p "$scratch/a/bin"
printf '#!/bin/sh\n' >"$scratch/a/bin/npm"; chmod +x "$scratch/a/bin/npm"
check "npm on PATH" "npm" "$(PATH="$scratch/tools:$scratch/a/bin" find_npm)"

# 2. NodeSource layout: <prefix>/bin/node, npm only under <prefix>/lib/node_modules, node reached via a link.
mkdir -p "$scratch/ns/bin" "$scratch/ns/lib/node_modules/npm/bin" "$scratch/path2"
printf '#!/bin/sh\n' >"$scratch/ns/bin/node"; chmod +x "$scratch/ns/bin/node"
touch "$scratch/ns/lib/node_modules/npm/bin/npm-cli.js"
ln -s "$scratch/ns/bin/node" "$scratch/path2/node"
check "bundled npm" "$scratch/path2/node $scratch/ns/lib/node_modules/npm/bin/npm-cli.js" \
  "$(PATH="$scratch/tools:$scratch/path2" find_npm)"

# 3. node without npm: nothing found.
rm "$scratch/ns/lib/node_modules/npm/bin/npm-cli.js"
PATH="$scratch/tools:$scratch/path2" find_npm >/dev/null
check "node without npm" "1" "$?"

# 4. No node at all.
PATH="$scratch/tools" find_npm >/dev/null
check "no node" "1" "$?"

# 5-7. debian_npm_fits with a fake dpkg-query.
fake_dpkg() {  # fake_dpkg OUTPUT EXIT
  mkdir -p "$scratch/dpkg"
  printf '#!/bin/sh\nprintf "%%s" "%s"\nexit %s\n' "$1" "$2" >"$scratch/dpkg/dpkg-query"
  chmod +x "$scratch/dpkg/dpkg-query"
}
fake_dpkg "" 1
PATH="$scratch/tools:$scratch/dpkg" debian_npm_fits; check "nodejs not installed" "0" "$?"
fake_dpkg "install ok installed|Debian Javascript Maintainers <x@debian.org>" 0
PATH="$scratch/tools:$scratch/dpkg" debian_npm_fits; check "Debian's nodejs" "0" "$?"
fake_dpkg "install ok installed|NodeSource Support <support@nodesource.com>" 0
PATH="$scratch/tools:$scratch/dpkg" debian_npm_fits; check "NodeSource's nodejs" "1" "$?"

echo "find_npm: $passed passed, $failed failed"
[[ $failed -eq 0 ]]
