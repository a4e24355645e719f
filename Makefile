.DEFAULT_GOAL := help

.PHONY: help
help: ## show this help
	@grep -E '^[a-z-]+:.*## ' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  %-12s %s\n", $$1, $$2}'

.PHONY: dev
dev: ## build the extension in place (maturin develop, dev-opt profile; needs a virtualenv)
	maturin develop --profile dev-opt

.PHONY: test
test: ## the README's test command: install with test extras, run pytest
	python -m pip install ".[test]" && python -m pytest

.PHONY: test-rust
test-rust: ## unit, property and doc tests of the pure-Rust core crate
	cargo test -p softgrasp-core --profile dev-opt

.PHONY: lint
lint: ## what CI lints: cargo fmt/clippy (missing docs denied), ruff check/format, mypy
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets --profile dev-opt --locked -- -D warnings
	ruff check python tests benchmarks examples
	ruff format --check python tests benchmarks examples
	python -m mypy

.PHONY: format
format: ## apply cargo fmt and ruff format
	cargo fmt --all
	ruff format python tests benchmarks examples

.PHONY: bench
bench: ## release build, then the ratio-printing benchmarks (slow; not run in CI)
	maturin develop --release
	python benchmarks/bench_closure.py
	python benchmarks/bench_sweep.py

.PHONY: ci
ci: ## what CI runs
	bash .ci/run

.PHONY: docs
docs: ## the documentation site into docs/_build/html (needs the docs extra; warnings are errors)
	python -m sphinx -W --keep-going -b html -j 1 docs docs/_build/html
