# Short verbs over the CMake presets, in the manner of PX4's top-level Makefile.
#   make demo        install what is missing, build host, run the main job
#   make test        install what is missing, build and test every target
#   make host | host-asan | aarch64 | cortex-m4    configure and build one target
#   make bench       build host and run the benchmarks
#   make deps        install the Debian packages the project needs (idempotent)
#   make clean       remove build/
PRESETS := host host-asan aarch64 cortex-m4

.PHONY: all demo test deps bench clean $(PRESETS)

all: host

deps:
	@scripts/install-deps.sh

$(PRESETS): deps
	cmake --preset $@
	cmake --build --preset $@

demo: host
	@scripts/demo.sh

test: deps
	@scripts/test-all.sh $(PRESETS)

bench: host
	@scripts/bench.sh

clean:
	rm -rf build
