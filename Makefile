# physmorph: `make run` serves the page, `make test` checks everything. Both install what is
# missing first (Rust wasm target, wasm-bindgen-cli, wasm-pack, npm packages, Chromium) and
# skip what is already there.

SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := help
MAKEFLAGS += --no-builtin-rules

PORT ?= 4173
CHROMIUM ?= /usr/bin/chromium

# Tools installed by cargo, and wasm-opt (npm's binaryen) for wasm-pack, which looks on PATH.
CARGO_BIN := $(or $(CARGO_HOME),$(HOME)/.cargo)/bin
export PATH := $(CURDIR)/web/node_modules/.bin:$(CARGO_BIN):$(PATH)
export CHROMIUM

# wasm-bindgen-cli must be the very version the wasm crate pins with `=`.
WASM_BINDGEN_VERSION := $(shell sed -n 's/^wasm-bindgen = "=\([0-9.]*\)"/\1/p' wasm/Cargo.toml)
$(if $(WASM_BINDGEN_VERSION),,$(error wasm/Cargo.toml must pin wasm-bindgen as "=X.Y.Z"))
WASM_PACK_VERSION := 0.15.1
NODE_MIN := 20.19.0

SUDO := $(if $(filter 0,$(shell id -u)),,sudo)
RUST_SOURCES := Cargo.toml Cargo.lock $(wildcard */Cargo.toml) $(shell find core/src wasm/src -name '*.rs') $(wildcard core/assets/*)
WEB_SOURCES := $(shell find web/src web/public web/scripts -type f) \
	$(wildcard web/*.html) web/vite.config.ts web/tsconfig.json
WASM := web/pkg/physmorph_wasm_bg.wasm
PAGE := web/dist/index.html
WEB_DEPS := web/node_modules/.package-lock.json
E2E_DEPS := tests/e2e/node_modules/.package-lock.json

# The steps of `make test`, in order; tests/steps.sh runs each as `make STEP` and sums up.
TEST_STEPS := fmt clippy test-rust test-lapack wasm typecheck test-unit page test-e2e

.PHONY: help run test $(TEST_STEPS) format tools rust-tools wasm-tools node chromium openblas clean

help:
	@echo 'make run    build the page and serve it on http://127.0.0.1:$(PORT)/ (PORT= to change)'
	@echo 'make test   formatting, lints, Rust tests, wasm build, type check, unit and browser tests'
	@echo 'make format rewrite Rust and TypeScript sources in the checked formatting'
	@echo 'make clean  remove the built wasm, page and test artifacts'
	@echo 'make bench-web  wasm timings in Chromium (NODES=60,200,1000) and the shipped size'

run: $(PAGE)
	@cd web && PORT=$(PORT) exec node scripts/serve.js

test: tools
	@MAKE='$(MAKE)' bash tests/steps.sh $(TEST_STEPS)

# ---- steps of `make test` ------------------------------------------------------------------

PRETTIER_FILES := 'web/{src,scripts}/**/*.{ts,js,css}' 'web/*.{ts,html}' 'tests/e2e/*.js'

fmt: rust-tools $(WEB_DEPS)
	cargo fmt --all --check
	prettier --check $(PRETTIER_FILES)

# Again without default features: the core as the wasm layer builds it (no image codec, no CLI).
clippy: rust-tools
	cargo clippy --workspace --all-targets -- -D warnings
	cargo clippy -p physmorph --no-default-features --all-targets -- -D warnings
	RUSTDOCFLAGS='-D warnings' cargo doc --workspace --no-deps --quiet

test-rust:
	cargo test --workspace

# The core's own tests again on the LAPACK backend (feature `lapack`, the system's OpenBLAS).
test-lapack: rust-tools openblas
	cargo clippy -p physmorph --all-targets --features lapack -- -D warnings
	cargo test -p physmorph --features lapack --lib

wasm: $(WASM)

typecheck: $(WASM) $(WEB_DEPS) $(E2E_DEPS)
	cd web && tsc --noEmit
	tsc -p tests/e2e

test-unit: $(WEB_DEPS)
	cd web && vitest run

page: $(PAGE)

test-e2e: $(PAGE) $(E2E_DEPS) chromium
	rm -rf tests/e2e/artifacts
	cd tests/e2e && node --test --test-reporter=spec

# The web benchmark, not a step of `make test`: wasm timings in Chromium and the shipped size.
.PHONY: bench-web wasm-package

# The native CLI is timed beside the page on the same shapes (issue #23's ratio).
bench-web: $(PAGE) $(E2E_DEPS) chromium
	cargo build --release -p physmorph
	node tests/e2e/bench.js

# The npm package of the wasm layer as it would be published (wasm/pkg: package.json with the
# crate's name, version and licence, the TypeScript types, wasm/README.md).
wasm-package: wasm-tools $(WEB_DEPS)
	wasm-pack build wasm --target web --profile wasm-release --out-dir pkg --mode no-install

# ---- builds ----------------------------------------------------------------------------------

# Release profile with LTO, then wasm-opt (found on PATH); wasm-pack must not download anything.
$(WASM): $(RUST_SOURCES) | wasm-tools $(WEB_DEPS)
	wasm-pack build wasm --target web --profile wasm-release --out-dir ../web/pkg \
		--mode no-install --no-pack
	@touch $@

$(PAGE): $(WASM) $(WEB_SOURCES) $(WEB_DEPS)
	cd web && vite build --logLevel warn && vite build --mode singlefile --logLevel warn
	@touch $@

# ---- installs, each skipped when already done ------------------------------------------------

tools: rust-tools wasm-tools node $(WEB_DEPS) $(E2E_DEPS) chromium openblas

rust-tools:
	@command -v cargo >/dev/null || { echo 'error: cargo is missing (install Rust with rustup)'; exit 1; }
	@cargo fmt --version >/dev/null 2>&1 || rustup component add rustfmt
	@cargo clippy --version >/dev/null 2>&1 || rustup component add clippy

# wasm-bindgen-cli without its default TLS feature: nothing here fetches over HTTPS, and it
# spares compiling aws-lc (C) on a fresh machine.
wasm-tools: rust-tools
	@rustup target list --installed | grep -qx wasm32-unknown-unknown \
		|| rustup target add wasm32-unknown-unknown
	@[[ "$$(wasm-bindgen --version 2>/dev/null)" == "wasm-bindgen $(WASM_BINDGEN_VERSION)" ]] \
		|| cargo install wasm-bindgen-cli --version '=$(WASM_BINDGEN_VERSION)' --no-default-features --force
	@[[ "$$(wasm-pack --version 2>/dev/null)" == "wasm-pack $(WASM_PACK_VERSION)" ]] \
		|| cargo install wasm-pack --version '=$(WASM_PACK_VERSION)' --force

node:
	@command -v node >/dev/null || { echo 'error: node is missing (install Node.js $(NODE_MIN) or later)'; exit 1; }
	@node -e 'const [a,b]=process.versions.node.split(".").map(Number); process.exit(a>20||(a===20&&b>=19)?0:1)' \
		|| { echo "error: node $$(node --version) is too old (install Node.js $(NODE_MIN) or later)"; exit 1; }

$(WEB_DEPS): web/package.json web/package-lock.json | node
	cd web && npm ci --no-audit --no-fund
	@touch $@

$(E2E_DEPS): tests/e2e/package.json tests/e2e/package-lock.json | node
	cd tests/e2e && npm ci --no-audit --no-fund
	@touch $@

chromium:
	@[[ -x '$(CHROMIUM)' ]] || { $(SUDO) apt-get update \
		&& DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends chromium; }

# OpenBLAS with its LAPACK, for the `lapack` feature of core (test-lapack, bench_eigen).
openblas:
	@[[ "$$(/sbin/ldconfig -p)" == *'libopenblas.so '* ]] || { $(SUDO) apt-get update \
		&& DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y --no-install-recommends libopenblas-dev; }

# Rewrites the sources in the formatting that `make fmt` checks.
format: rust-tools $(WEB_DEPS)
	cargo fmt --all
	prettier --write --log-level warn $(PRETTIER_FILES)

clean:
	rm -rf web/pkg web/dist web/dist-single tests/e2e/artifacts

# ---- fuzzing (issue #9; see docs/limits.md) ------------------------------------------------

# Seconds per fuzz target; the targets run one after another (the machine has 2 cores).
FUZZ_SECONDS ?= 600
FUZZ_TARGETS := image_contour json_parse pipeline

.PHONY: fuzz

fuzz: rust-tools
	@rustup toolchain list | grep -q '^nightly' || rustup toolchain install nightly --profile minimal
	@command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz
	cd fuzz && for t in $(FUZZ_TARGETS); do \
		mkdir -p corpus/$$t && \
		seeds=$$([[ $$t == image_contour ]] && echo ../tests/fixtures || true) && \
		cargo +nightly fuzz run -O $$t corpus/$$t $$seeds -- \
			-max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -timeout=20 || exit 1; \
	done
