# Sourced by ./run. Provisions only what is missing; never changes global installs
# (the one exception: Debian's chromium/redis-server packages when running as root with apt-get).
NODE_MAJOR_MIN=22
PNPM_VERSION=10.34.9
TOOLS_DIR="$PWD/.tools"

provision_node() {
  local major
  major=$(node -p 'process.versions.node.split(".")[0]' 2>/dev/null || echo 0)
  if [ "$major" -lt "$NODE_MAJOR_MIN" ] || ! command -v pnpm >/dev/null 2>&1 || [ "$(pnpm -v 2>/dev/null)" != "$PNPM_VERSION" ]; then
    if [ ! -x "$TOOLS_DIR/node_modules/.bin/node" ] || [ ! -x "$TOOLS_DIR/node_modules/.bin/pnpm" ]; then
      command -v npm >/dev/null 2>&1 || { echo "error: npm is required (install Node.js >= 20 with npm)" >&2; exit 1; }
      echo "› provisioning Node $NODE_MAJOR_MIN and pnpm $PNPM_VERSION into .tools/"
      npm install --prefix "$TOOLS_DIR" --no-audit --no-fund --loglevel=error "node@$NODE_MAJOR_MIN" "pnpm@$PNPM_VERSION" >/dev/null
    fi
    export PATH="$TOOLS_DIR/node_modules/.bin:$PATH"
  fi
  node -e 'if (+process.versions.node.split(".")[0] < 22) { console.error("error: Node >= 22 is needed"); process.exit(1) }'
}

provision_deps() {
  if [ ! -f node_modules/.modules.yaml ] || [ pnpm-lock.yaml -nt node_modules/.modules.yaml ]; then
    echo "› installing dependencies from the lockfile"
    pnpm install --frozen-lockfile --reporter=append-only | tail -3
  fi
}

provision_browser() {
  export CHROMIUM_PATH="${CHROMIUM_PATH:-/usr/bin/chromium}"
  [ -x "$CHROMIUM_PATH" ] && return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "› installing Debian's chromium package"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >/dev/null
  else
    echo "error: Chromium is needed for the browser tests. Install it (Debian: sudo apt-get install chromium)" >&2
    echo "       or set CHROMIUM_PATH to a Chromium/Chrome binary." >&2
    exit 1
  fi
}

provision_redis() {
  # The Redis tests need it; `./run test` then sets CI_REQUIRE_REDIS=1 so they fail, not skip, without it.
  command -v redis-server >/dev/null 2>&1 && return 0
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "› installing Debian's redis-server package"
    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq redis-server) >/dev/null || true
  fi
}

provision_node
