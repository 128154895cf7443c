# turnpath: `make serve` builds everything and serves the app; `make test` runs every test.
# Each target installs what it lacks on a fresh machine.

WASM_BINDGEN_VERSION := 0.2.130
WASM_TARGET := wasm32-unknown-unknown
WASM_OUT := target/$(WASM_TARGET)/release/turnpath.wasm
PORT ?= 8000
CARGO ?= cargo
export PATH := $(HOME)/.cargo/bin:$(PATH)

.PHONY: all tools wasm-target wasm-bindgen-cli node-deps pkg pkg-node dist serve test \
        test-native test-wasm test-browser typecheck lint lint-js bench fuzz fmt clean

all: dist

# --- tools --------------------------------------------------------------------
tools: wasm-target wasm-bindgen-cli node-deps

wasm-target:
	@rustup target list --installed | grep -qx $(WASM_TARGET) || rustup target add $(WASM_TARGET)

# The CLI must match the crate's exact wasm-bindgen pin. No --locked: the registry here
# lacks one version the CLI's lock file pins.
wasm-bindgen-cli:
	@if [ "$$(wasm-bindgen --version 2>/dev/null)" != "wasm-bindgen $(WASM_BINDGEN_VERSION)" ]; then \
	  echo "installing wasm-bindgen-cli $(WASM_BINDGEN_VERSION) (takes a few minutes, once)"; \
	  $(CARGO) install wasm-bindgen-cli --version $(WASM_BINDGEN_VERSION); \
	fi

node_modules/.package-lock.json: package.json package-lock.json
	npm ci --no-audit --no-fund
	@touch $@

node-deps: node_modules/.package-lock.json

# --- builds -------------------------------------------------------------------
pkg: wasm-target wasm-bindgen-cli
	$(CARGO) build --release --lib --target $(WASM_TARGET)
	@# No name section: 55 KB of function names a visitor does not need (panics still say why).
	wasm-bindgen --target web --remove-name-section --out-dir pkg $(WASM_OUT)

# The same wasm for Node (benchmarks).
pkg-node: wasm-target wasm-bindgen-cli
	$(CARGO) build --release --lib --target $(WASM_TARGET)
	wasm-bindgen --target nodejs --out-dir target/pkg-node $(WASM_OUT)
	@# wasm-bindgen's Node output is CommonJS, but this folder's package.json says "module".
	@echo '{"type":"commonjs"}' > target/pkg-node/package.json

# A self-contained static site; every URL in it is relative, so it works under a sub-path.
dist: pkg
	rm -rf dist && mkdir -p dist/pkg
	cp index.html manifest.webmanifest dist/
	cp -r www dist/www
	cp pkg/turnpath.js pkg/turnpath_bg.wasm dist/pkg/
	@# The service worker precaches every file of this build; its cache is named by their hash.
	@cd dist && files=$$(find index.html manifest.webmanifest www pkg -type f | LC_ALL=C sort) && \
	  version=$$(cat $$files | sha256sum | cut -c1-16) && \
	  list=$$(printf '"%s",' $$files) && \
	  sed -e "s|/\* SHELL \*/|$$list|" -e "s|^const VERSION = 'dev';|const VERSION = '$$version';|" ../sw.js > sw.js
	@printf 'dist/pkg/turnpath_bg.wasm: %s bytes, %s gzipped\n' \
	  "$$(wc -c < dist/pkg/turnpath_bg.wasm)" "$$(gzip -9c dist/pkg/turnpath_bg.wasm | wc -c)"

serve: dist
	@echo "turnpath on http://localhost:$(PORT)/  (Ctrl+C stops)"
	python3 -m http.server $(PORT) --bind 127.0.0.1 --directory dist

# --- tests --------------------------------------------------------------------
test: lint lint-js test-native test-wasm typecheck test-browser

# Habits the code keeps: formatted, clippy-clean natively and in wasm32, docs that build
# without warnings (the public API documented).
lint: wasm-target
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --all-targets -- -D warnings
	$(CARGO) clippy --lib --target $(WASM_TARGET) -- -D warnings
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --no-deps --lib

test-native:
	$(CARGO) test

test-wasm: wasm-target wasm-bindgen-cli
	$(CARGO) test --target $(WASM_TARGET) --lib --test '*'

typecheck: node-deps pkg
	npx tsc --noEmit -p tsconfig.json

# The JS formatter's check (prettier, .prettierrc): the app, its worker and the browser tests.
lint-js: node-deps
	npx prettier --check www tests/browser sw.js

test-browser: node-deps dist
	node --test --test-concurrency=1 tests/browser/

# --- benchmarks ---------------------------------------------------------------
bench: pkg-node node-deps dist
	bash benches/run.sh

fuzz:
	bash fuzz/run.sh

fmt:
	$(CARGO) fmt --all

clean:
	rm -rf target pkg dist node_modules
