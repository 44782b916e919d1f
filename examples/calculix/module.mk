# examples/calculix/: libcartumat inside CalculiX 2.20 (issue 6): what a user needs to run our
# routines in CalculiX.  See examples/calculix/README.md.  The comparison tools and the
# verify-hosts checks live in verification/hosts/calculix/module.mk.
#
#   make calculix       build/bin/ccx_cart: CalculiX 2.20 relinked with our umat_ (first time:
#                       apt-get + a ~5 min kernel build into $(CCX_CACHE); later ~1 s), and
#                       build/bin/ccx_biphasic (the coupled decks' wrappers), build/bin/ccx_props
#
# The CalculiX source and objects live in a cache outside the repository, kept between runs on
# the same machine: /var/cache/cartumat/ccx-2.20 when writable, else ~/.cache/cartumat/ccx-2.20.
# Override with `make calculix CCX_CACHE=/some/dir`.
CCX_CACHE ?= $(shell d=/var/cache/cartumat; { mkdir -p $$d && test -w $$d; } 2>/dev/null || d=$${HOME:-/tmp}/.cache/cartumat; echo $$d/ccx-2.20)
CCX_STAMP := $(CCX_CACHE)/.stamp
CCX_DIR   := examples/calculix
# the one-file library (make amalgamation), compiled alone the way an Abaqus user compiles it
# for user=cartumat.o: CalculiX runs every verify-hosts check through it
CCX_LIB   := $(BUILD)/calculix/cartumat.o
# the wrappers of ccx_biphasic also use umat/'s tensor helpers, which the public archive hides
CCX_LIB_DEV := $(BUILD)/rel/libcartumat_dev.a
CCX_BIN   := $(BUILD)/bin/ccx_cart
CCX_BIPHASIC := $(BUILD)/bin/ccx_biphasic
CCX_PROPS := $(BUILD)/bin/ccx_props
CCX_LIBS  := -lspooles -lpthread -larpack -llapack -lblas -lm -lc -fopenmp

.PHONY: calculix
calculix: $(CCX_BIN) $(CCX_BIPHASIC) $(CCX_PROPS)

$(CCX_LIB): $(AMALG)
	@mkdir -p $(dir $@)
	cc -c -std=c11 -O2 $(AMALG) -o $@

$(CCX_STAMP):
	@$(SHELL) $(CCX_DIR)/build_ccx.sh $(CCX_CACHE)

# -u umat_ -u umatht_ make sure both entries are linked from our object; the quiet ABAQUSNL wrapper and our objects come before ccx_2.20.a, whose dummy
# umat.o and noisy umat_abaqusnl.o are then never pulled in.  -y traces prove it.
$(CCX_BIN): $(CCX_LIB) $(CCX_STAMP) $(CCX_DIR)/module.mk
	@test "$(SAN)" != 1 || { echo "calculix: run without SAN=1 (links release objects)" >&2; exit 1; }
	@mkdir -p $(dir $@) $(BUILD)/calculix
	gfortran -O2 -o $@.tmp $(CCX_CACHE)/ccx_2.20.o $(CCX_CACHE)/umat_abaqusnl_quiet.o \
	  -Wl,-u,umat_ -Wl,-u,umatht_ $(CCX_LIB) $(CCX_CACHE)/ccx_2.20.a $(CCX_LIBS) \
	  -Wl,-y,umat_ -Wl,-y,umatht_ -Wl,-y,umat_abaqusnl_ > $(BUILD)/calculix/link.log 2>&1 || \
	  { cat $(BUILD)/calculix/link.log >&2; exit 1; }
	@grep -q 'calculix/cartumat\.o: definition of umat_$$' $(BUILD)/calculix/link.log || \
	  { echo "calculix: umat_ does not come from libcartumat:" >&2; cat $(BUILD)/calculix/link.log >&2; exit 1; }
	@grep -q 'calculix/cartumat\.o: definition of umatht_$$' $(BUILD)/calculix/link.log || \
	  { echo "calculix: umatht_ does not come from libcartumat:" >&2; cat $(BUILD)/calculix/link.log >&2; exit 1; }
	@grep -q 'umat_abaqusnl_quiet.o: definition of umat_abaqusnl_' $(BUILD)/calculix/link.log || \
	  { echo "calculix: umat_abaqusnl_ is not the quiet one:" >&2; cat $(BUILD)/calculix/link.log >&2; exit 1; }
	@mv $@.tmp $@
	@echo "calculix: $@ (umat_ from $(CCX_LIB))"

# experimental: the transient biphasic problem through ccx's coupled temperature-displacement
# procedure (biphasic.c; README "The transient biphasic problem").  --wrap sends every call of
# umat_ / umatht_ to the wrappers, which call libcartumat's; our dflux_ replaces the dummy.
$(CCX_BIPHASIC): $(OBJ)/$(CCX_DIR)/biphasic.o $(CCX_LIB_DEV) $(CCX_STAMP) $(CCX_DIR)/module.mk
	@test "$(SAN)" != 1 || { echo "calculix: run without SAN=1 (links release objects)" >&2; exit 1; }
	@mkdir -p $(dir $@) $(BUILD)/calculix
	gfortran -O2 -o $@.tmp $(CCX_CACHE)/ccx_2.20.o $(CCX_CACHE)/umat_abaqusnl_quiet.o \
	  $(OBJ)/$(CCX_DIR)/biphasic.o -Wl,--wrap=umat_ -Wl,--wrap=umatht_ $(CCX_LIB_DEV) \
	  $(CCX_CACHE)/ccx_2.20.a $(CCX_LIBS) \
	  -Wl,-y,umat_ -Wl,-y,umatht_ -Wl,-y,dflux_ -Wl,-y,__wrap_umat_ > $(BUILD)/calculix/link_biphasic.log 2>&1 || \
	  { cat $(BUILD)/calculix/link_biphasic.log >&2; exit 1; }
	@mv $@.tmp $@
	@echo "calculix: $@ (biphasic wrappers)"
$(CCX_PROPS): $(OBJ)/$(CCX_DIR)/ccx_props.o $(LIBCART)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -o $@ $(LDLIBS)
