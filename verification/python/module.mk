# verification/python/: the Python layer umat/python/cartumat (ctypes over libcartumat.so)
# against matpoint, finite differences, its error paths and the thread option.
# $(BIN)/test_python is a small wrapper script so that run_tests.sh runs it like the others.
TEST_BINS += $(BIN)/test_python
ifeq ($(SAN),1)
# A sanitized libcartumat.so cannot be dlopen'ed into an unsanitized python3 without
# preloading libasan: skipped (and no sanitized .so is built for it).
$(BIN)/test_python: verification/python/module.mk
	@mkdir -p $(dir $@)
	printf '#!/bin/sh\necho "test_python: skipped under sanitizers: 0 passed, 0 failed"\n' > $@
	chmod +x $@
else
$(BIN)/test_python: verification/python/module.mk verification/python/test_cartumat.py \
                    $(OBJ)/libcartumat.so $(BIN)/matpoint
	@mkdir -p $(dir $@)
	printf '#!/bin/sh\nexec $(PYTHON) "$(CURDIR)/verification/python/test_cartumat.py" --lib "$(abspath $(OBJ)/libcartumat.so)" --matpoint "$(abspath $(BIN)/matpoint)" "$$@"\n' > $@
	chmod +x $@
endif
