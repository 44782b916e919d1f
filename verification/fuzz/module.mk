# verification/fuzz/: libFuzzer harnesses and the ThreadSanitizer test (README.md there).
#   make fuzz        every target for FUZZ_TIME seconds each (default 600: the campaign)
#   make fuzz-smoke  the CI smoke: FUZZ_SMOKE_TIME seconds a target (default 45); fails on any
#                    finding (crash, sanitizer report, non-finite output, broken message)
#   make tsan        verification/test_race.c built with -fsanitize=thread, 8 threads
#   make fuzz-deps   clang + compiler-rt (libFuzzer, TSan) from Debian when missing
#   make soak        40 interrupted reference_fe runs: every series.csv stays valid (soak.sh)
# Everything is built with clang into $(BUILD)/fuzz, separate from the gcc builds.
FUZZ_CC      := clang
FUZZ_DIR     := $(BUILD)/fuzz
FUZZ_OBJ     := $(FUZZ_DIR)/obj
FUZZ_TIME       ?= 600
FUZZ_SMOKE_TIME ?= 45
FUZZ_TARGETS := umat umatht perm ini_material ini_scene
FUZZ_BINS    := $(addprefix $(FUZZ_DIR)/bin/fuzz_,$(FUZZ_TARGETS))
FUZZ_SAN     := -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all \
                -fno-omit-frame-pointer
FUZZ_CFLAGS  := -std=c11 -D_DEFAULT_SOURCE -O1 -g $(WARN) -Iumat -I$(GEN) -Ireference_fe -Iremodel \
                -Iverification -Iverification/fuzz $(SUNINC) -MMD -MP
FUZZ_RT      := /usr/lib/llvm-14/lib/clang/14.0.6/lib/linux
FUZZ_LIBSRC  := $(UMAT_SRC)
FUZZ_LIBOBJ  := $(patsubst %.c,$(FUZZ_OBJ)/fz/%.o,$(FUZZ_LIBSRC)) $(FUZZ_OBJ)/fz/gen/gauss_table.o
FUZZ_SCENEOBJ:= $(patsubst %.c,$(FUZZ_OBJ)/fz/%.o,reference_fe/scene.c remodel/scene.c \
                  remodel/model.c remodel/fibre_alpha.c remodel/fibre_beta.c)
TSAN_LIBOBJ  := $(patsubst %.c,$(FUZZ_OBJ)/tsan/%.o,$(FUZZ_LIBSRC)) $(FUZZ_OBJ)/tsan/gen/gauss_table.o
FUZZ_SUDO    := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: fuzz fuzz-smoke fuzz-build fuzz-deps fuzz-seeds tsan
fuzz-deps:
	@if ! command -v $(FUZZ_CC) >/dev/null 2>&1 || [ ! -f $(FUZZ_RT)/libclang_rt.fuzzer-x86_64.a ] || \
	    [ ! -f $(FUZZ_RT)/libclang_rt.tsan-x86_64.a ]; then \
	  echo "fuzz-deps: apt-get install clang libclang-rt-14-dev"; \
	  $(FUZZ_SUDO) apt-get update -qq && \
	  DEBIAN_FRONTEND=noninteractive $(FUZZ_SUDO) apt-get install -y -qq --no-install-recommends \
	    clang libclang-rt-14-dev; \
	fi

# libcartumat's sources, instrumented for coverage (fuzzer-no-link) and ASan + UBSan
$(FUZZ_OBJ)/fz/%.o: %.c | fuzz-deps $(DEPS_STAMP) $(GEN)/gauss_table.c
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link $(FUZZ_SAN) -DRM_SRCDIR='"$(CURDIR)"' \
	  -DRM_PYTHON='"$(PYTHON)"' -c $< -o $@
$(FUZZ_OBJ)/fz/gen/gauss_table.o: $(GEN)/gauss_table.c | fuzz-deps
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=fuzzer-no-link $(FUZZ_SAN) -c $< -o $@

$(FUZZ_DIR)/bin/fuzz_%: $(FUZZ_OBJ)/fz/verification/fuzz/fuzz_%.o $(FUZZ_LIBOBJ)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -fsanitize=fuzzer $(FUZZ_SAN) $^ -o $@ -lm -lpthread
$(FUZZ_DIR)/bin/fuzz_ini_scene: $(FUZZ_OBJ)/fz/verification/fuzz/fuzz_ini_scene.o $(FUZZ_SCENEOBJ) $(FUZZ_LIBOBJ)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -fsanitize=fuzzer $(FUZZ_SAN) $^ -o $@ -lm -lpthread

fuzz-build: fuzz-deps $(FUZZ_BINS)

# seeds: from the examples (seeds.py), plus the committed regression inputs in corpus/
fuzz-seeds:
	@rm -rf $(FUZZ_DIR)/seeds && $(PYTHON) verification/fuzz/seeds.py $(FUZZ_DIR)/seeds

fuzz: fuzz-build fuzz-seeds
	@$(SHELL) verification/fuzz/run.sh $(FUZZ_DIR) $(FUZZ_TIME) $(FUZZ_TARGETS)

fuzz-smoke: fuzz-build fuzz-seeds
	@$(SHELL) verification/fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SMOKE_TIME) $(FUZZ_TARGETS)

# ThreadSanitizer: the library and verification/test_race.c (also part of make test)
$(FUZZ_OBJ)/tsan/%.o: %.c | fuzz-deps $(DEPS_STAMP) $(GEN)/gauss_table.c
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=thread -c $< -o $@
$(FUZZ_OBJ)/tsan/gen/gauss_table.o: $(GEN)/gauss_table.c | fuzz-deps
	@mkdir -p $(dir $@)
	$(FUZZ_CC) $(FUZZ_CFLAGS) -fsanitize=thread -c $< -o $@
$(FUZZ_DIR)/bin/tsan_race: $(FUZZ_OBJ)/tsan/verification/test_race.o $(TSAN_LIBOBJ)
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -fsanitize=thread $^ -o $@ -lm -lpthread

tsan: fuzz-deps $(FUZZ_DIR)/bin/tsan_race
	@echo "== ThreadSanitizer: $(FUZZ_DIR)/bin/tsan_race"
	@TSAN_OPTIONS="halt_on_error=1 exitcode=66 $(TSAN_OPTIONS)" $(FUZZ_DIR)/bin/tsan_race

-include $(shell find $(FUZZ_OBJ) -name '*.d' 2>/dev/null)

# make soak: 40 reference_fe runs stopped by SIGINT/SIGTERM at random times; series.csv valid
.PHONY: soak
soak: deps $(BIN)/reference_fe
	@$(SHELL) verification/fuzz/soak.sh $(BIN) 40
