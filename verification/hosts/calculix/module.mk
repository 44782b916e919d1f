# verification/hosts/calculix/: our routines inside CalculiX 2.20 compared with the C API and
# the reference FE (issue 6).  Uses the relinked kernel of examples/calculix/module.mk (included
# before this file by the top Makefile); results and method: examples/calculix/README.md.
#
#   make verify-hosts     run every CalculiX deck of examples/calculix/decks and compare with the
#                         C API at full precision (ccx_compare: mechanics; ccx_darcy: the UMATHT
#                         permeability) and with reference_fe; prints PASS/FAIL lines; nonzero
#                         exit on a miss
#   make verify-biphasic  (part of make verify) the transient biphasic study
CCX_VDIR  := verification/hosts/calculix
CCX_CMP   := $(BUILD)/bin/ccx_compare
CCX_DARCY := $(BUILD)/bin/ccx_darcy
CCX_TERZ  := $(BUILD)/bin/ccx_terzaghi
CCX_HIST  := $(BUILD)/bin/ccx_history
CCX_DUMMY := $(BUILD)/calculix/ccx_dummy

.PHONY: verify-hosts
# the comparison tools are built by `make calculix` too
calculix: $(CCX_CMP) $(CCX_DARCY) $(CCX_TERZ) $(CCX_HIST)

CCX_CMP_OBJ := $(OBJ)/$(CCX_VDIR)/ccx_compare.o $(OBJ)/$(CCX_VDIR)/frd.o $(OBJ)/$(CCX_VDIR)/deck.o
$(CCX_CMP): $(CCX_CMP_OBJ) $(LIBCART)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -o $@ $(LDLIBS)

# negative control for verify-hosts: the same kernel without libcartumat, i.e. with CalculiX's
# dummy umat.f, which the checks must catch
$(CCX_DUMMY): $(CCX_STAMP)
	@mkdir -p $(dir $@)
	gfortran -O2 -o $@ $(CCX_CACHE)/ccx_2.20.o $(CCX_CACHE)/umat_abaqusnl_quiet.o \
	  $(CCX_CACHE)/ccx_2.20.a $(CCX_LIBS)

verify-hosts: $(CCX_BIN) $(CCX_CMP) $(CCX_DUMMY) $(BUILD)/bin/matpoint $(CCX_DARCY) \
	  $(CCX_BIPHASIC) $(CCX_TERZ) $(CCX_HIST) $(CCX_PROPS) $(BIN)/reference_fe
	@$(SHELL) $(CCX_VDIR)/verify_hosts.sh $(CCX_BIN) $(CCX_DUMMY) $(CCX_CMP) $(BUILD)/bin/matpoint \
	  $(BUILD)/calculix/run $(CCX_DARCY) $(CCX_BIPHASIC) $(CCX_TERZ) $(CCX_HIST) $(CCX_PROPS) \
	  $(BIN)/reference_fe

$(CCX_DARCY): $(OBJ)/$(CCX_VDIR)/ccx_darcy.o $(OBJ)/$(CCX_VDIR)/frd.o $(OBJ)/$(CCX_VDIR)/deck.o $(LIBCART)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -o $@ $(LDLIBS)

$(CCX_TERZ): $(OBJ)/$(CCX_VDIR)/ccx_terzaghi.o $(OBJ)/$(CCX_VDIR)/frd.o $(OBJ)/$(CCX_VDIR)/deck.o $(LIBCART)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -o $@ $(LDLIBS)
$(CCX_HIST): $(OBJ)/$(CCX_VDIR)/ccx_history.o $(OBJ)/$(CCX_VDIR)/frd.o
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) $^ -o $@ $(LDLIBS)

# make verify: the transient biphasic study (Armstrong unconfined compression, ~1 min)
.PHONY: verify-biphasic
VERIFY_TARGETS += verify-biphasic
verify-biphasic: $(CCX_BIPHASIC) $(CCX_HIST) $(BIN)/analytic_biphasic
	@$(SHELL) $(CCX_VDIR)/biphasic_study.sh $(CCX_BIPHASIC) $(CCX_HIST) $(BIN)/analytic_biphasic \
	  $(BUILD)/calculix/study
