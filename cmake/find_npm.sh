# Sourced by cmake/setup.sh (and its test): finds the npm that goes with the node on PATH.
#
# find_npm prints the command that runs npm ("npm", or "NODE NPM-CLI.JS") and
# returns 0, or returns 1 when there is none. NodeSource's nodejs bundles npm
# under <prefix>/lib/node_modules/npm without always linking bin/npm; Debian's
# npm package conflicts with that nodejs, so it must be found, not installed.
find_npm() {
  if command -v npm >/dev/null 2>&1; then
    echo npm
    return 0
  fi
  local node
  node=$(command -v node 2>/dev/null || command -v nodejs 2>/dev/null) || return 1
  local prefix
  prefix=$(dirname "$(dirname "$(readlink -f "$node")")")
  local cli="$prefix/lib/node_modules/npm/bin/npm-cli.js"
  [[ -f "$cli" ]] || return 1
  echo "$node $cli"
}

# Whether Debian's npm may be installed: no nodejs package yet, or Debian's own.
# A nodejs from another archive (NodeSource) would be removed by apt to make room.
debian_npm_fits() {
  local maintainer
  maintainer=$(dpkg-query -W -f='${Status}|${Maintainer}' nodejs 2>/dev/null) || return 0
  [[ "$maintainer" == *"install ok installed"* ]] || return 0
  [[ "$maintainer" == *Debian* ]]
}
