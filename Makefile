# Entry points: `make demo` (the thesis reproduced on simulated devices, report in
# out/report/) and `make test` (the whole suite through CTest). Each installs what it needs.
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: deps configure build test demo bench clean

deps:
	@scripts/install-deps

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

configure: $(BUILD)/build.ninja

build: deps configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 900

demo: build
	$(BUILD)/bin/bioaware reproduce --out out/report
	@echo "report: out/report/index.html"

bench: build
	@scripts/install-deps --bench
	$(BUILD)/bin/bioaware-bench --json
	PYTHONPATH=$(BUILD)/python /usr/bin/python3 bench/python_contact.py --json

clean:
	rm -rf $(BUILD) out

# The live dashboard on the simulated FYD-2: http://127.0.0.1:8080/ (docs/dashboard.md).
.PHONY: serve
serve: build
	$(BUILD)/bin/bioaware serve
