#!/usr/bin/env bash
# Every test: lint, type checks, build, unit (Vitest), browser (Playwright). Stops at the first failure.
set -euo pipefail
step() { echo; echo "━━ $1"; }
step "lint (biome)";        pnpm run lint
step "type checks (tsc)";   pnpm run typecheck
step "build";               pnpm run build
step "unit tests (vitest)"; pnpm run test:unit
step "browser tests (playwright)"; pnpm run test:browser
echo; echo "all tests passed"
