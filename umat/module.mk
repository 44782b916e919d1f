# umat/: the material library (one public header: umat/cartumat.h).
#
#   $(LIBCART_PUB)  build/<variant>/libcartumat.a   what a host links: one relocatable object
#                   whose only global names are umat_, umatht_ and cart_* (the rest localised,
#                   so a host's own mat3_det or ini_read can never collide with ours)
#   $(LIBCART_SO)   build/<variant>/libcartumat.so  the same objects (-fPIC), same surface,
#                   for hosts that load the library at run time (umat/python through ctypes)
#   $(LIBCART)      build/<variant>/libcartumat_dev.a  every object unlocalised: the project's
#                   own programs and the white-box tests, which reach internal helpers
UMAT_SRC := $(wildcard umat/*.c)
UMAT_SRC := $(filter-out umat/gen_gauss.c,$(UMAT_SRC))
UMAT_OBJ := $(patsubst %.c,$(OBJ)/%.o,$(UMAT_SRC)) $(OBJ)/gen/gauss_table.o
LIBCART     := $(OBJ)/libcartumat_dev.a
LIBCART_PUB := $(OBJ)/libcartumat.a
LIBCART_SO  := $(OBJ)/libcartumat.so

$(GEN)/gauss_table.c: umat/gen_gauss.c
	@mkdir -p $(GEN) $(BUILD)/tools
	$(CC) -O2 -std=c11 -Wall -Wextra -Werror $< -o $(BUILD)/tools/gen_gauss -lm
	$(BUILD)/tools/gen_gauss > $@.tmp && mv $@.tmp $@

$(OBJ)/gen/gauss_table.o: CFLAGS += -Iumat
# position-independent, so that the shared library is made of the very same objects; umat's own
# headers are visible to umat's objects only
$(UMAT_OBJ): CFLAGS += -fPIC -Iumat

# the headers umat exports to the rest of the project (the list: UMAT_EXPORTS, top Makefile)
# (a static pattern rule: the copies are targets of their own, not intermediate files to delete)
$(UMAT_EXPORT_HDRS): $(GEN)/include/%.h: umat/%.h
	@mkdir -p $(dir $@)
	cp $< $@

$(UMAT_OBJ): | $(GEN)/gauss_table.c

$(LIBCART): $(UMAT_OBJ)
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

# The public surface: every global of umat/ that is not umat_, umatht_ or cart_* is made local
# in one relocatable object (ld -r; objcopy --keep-global-symbols).
$(OBJ)/umat/cartumat_pub.o: $(UMAT_OBJ)
	ld -r -o $@.all.o $^
	nm -g --defined-only $@.all.o | awk '{print $$3}' | grep -E '^(umat_|umatht_|cart_)' > $@.keep
	objcopy --keep-global-symbols=$@.keep $@.all.o $@
	rm -f $@.all.o

$(LIBCART_PUB): $(OBJ)/umat/cartumat_pub.o
	rm -f $@ && ar rcs $@ $^

$(LIBCART_SO): $(UMAT_OBJ) umat/exports.map
	$(CC) -shared $(LDFLAGS) -Wl,--version-script=umat/exports.map -Wl,-soname,libcartumat.so \
	    $(UMAT_OBJ) -o $@ -lm -lpthread

lib: $(LIBCART_PUB) $(LIBCART_SO)

# the symbol test: libcartumat.a and libcartumat.so export only the public surface
TEST_BINS += $(BIN)/test_symbols
$(BIN)/test_symbols: verification/test_symbols.sh $(LIBCART_PUB) $(LIBCART_SO)
	@mkdir -p $(dir $@)
	sed -e 's|@LIBA@|$(LIBCART_PUB)|' -e 's|@LIBSO@|$(LIBCART_SO)|' -e 's|@LDFLAGS@|$(LDFLAGS)|' $< > $@ && chmod +x $@

# The amalgamation (SQLite-style): the whole library as one C file for hosts that take a single
# user-subroutine source (Abaqus user=FILE).  Compiled alone it exports the names of cartumat.h
# only; with -DCART_PRIVATE= (empty) its internals are global, which the project uses to run the
# test suite against it too ($(LIBCART_AMALG)).
AMALG         := $(BUILD)/amalgamation/cartumat.c
LIBCART_AMALG := $(OBJ)/libcartumat_amalg.a
.PHONY: amalgamation
amalgamation: $(AMALG)
$(AMALG): umat/amalgamate.py $(filter-out umat/gen_gauss.c,$(wildcard umat/*.c)) $(wildcard umat/*.h) $(GEN)/gauss_table.c
	@mkdir -p $(dir $@)
	$(PYTHON) umat/amalgamate.py $@ $(GEN)/gauss_table.c
	cp umat/cartumat.h $(dir $@)cartumat.h
$(OBJ)/amalgamation/cartumat.o: $(AMALG)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -DCART_PRIVATE= -c $< -o $@
$(LIBCART_AMALG): $(OBJ)/amalgamation/cartumat.o
	rm -f $@ && ar rcs $@ $^
