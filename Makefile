# auv-smc: one non-recursive Makefile. Objects, generated code and binaries go to build/.
#   make            build everything       make check   build and run every test
#   make demo       the main job           make bench   benchmarks
#   make deps       install Debian packages that are missing
#   make install PREFIX=/usr/local DESTDIR=   make format / format-check   make clean

PREFIX  ?= /usr/local
DESTDIR ?=
B       := build
CC      ?= cc
OPT     ?= -O2 -g
VERSION := $(shell git describe --always --dirty 2>/dev/null || echo 0.1.0)

STD     := -std=c99 -D_POSIX_C_SOURCE=200809L
WARN    := -Wall -Wextra -Wpedantic -Wformat=2
INC     := -Icommon -Iplant -Itarget -Itools
DEFS    := -DAUV_VERSION='"$(VERSION)"' -DAUV_DATADIR='"$(PREFIX)/share/auv-smc"'
ifeq ($(SAN),1)
OPT     := -O1 -g -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all
LDSAN   := -fsanitize=address,undefined
endif
CFLAGS  += $(STD) $(WARN) $(OPT) $(INC) $(DEFS) -MMD -MP
LDFLAGS += $(LDSAN)

YAML_LIBS    := -lyaml
SUNDIALS_LIBS:= -lsundials_cvode -lsundials_nvecserial
LAPACK_LIBS  := -llapacke
CHECK_CFLAGS := $(shell pkg-config --cflags check 2>/dev/null)
CHECK_LIBS   := $(shell pkg-config --libs check 2>/dev/null || echo -lcheck -lsubunit -lrt -lpthread)

COMMON_SRC := common/log.c common/rng.c common/cfg.c common/paths.c
# the vehicle model and every config schema: no CVODE, so the target can link it
MODEL_SRC  := plant/model.c plant/vehicle_cfg.c plant/plant_cfg.c plant/actuator.c \
              plant/disturbance.c plant/noise.c
# the integrated plant: CVODE
PLANT_SRC  := plant/integrator.c plant/plant.c
# controllers, their design, the reference generator: no CVODE, no LCM, no clock
CTRL_SRC   := target/ctrl.c target/ctrl_cfg.c target/ctrl_pid.c target/ctrl_fpdc.c \
              target/ctrl_smc.c target/design.c target/reference.c
TOOLLIB_SRC:= tools/openloop.c tools/closedloop.c tools/metrics.c
TEST_SRC   := tests/run_tests.c tests/test_cfg.c tests/test_model.c tests/test_integrator.c \
              tests/test_disturbance.c tests/test_plant.c tests/test_rng.c tests/test_smc.c \
              tests/test_fpdc.c tests/test_pid.c tests/test_reference.c tests/test_closedloop.c

obj = $(patsubst %.c,$(B)/obj/%.o,$(1))

LIB_COMMON := $(B)/lib/libauvcommon.a
LIB_MODEL  := $(B)/lib/libauvmodel.a
LIB_PLANT  := $(B)/lib/libauvplant.a
LIB_CTRL   := $(B)/lib/libauvctrl.a
LIB_TOOLS  := $(B)/lib/libauvtools.a
LIBS       := $(LIB_TOOLS) $(LIB_CTRL) $(LIB_PLANT) $(LIB_MODEL) $(LIB_COMMON)
TOOL_BINS  := auv-sim auv-design auv-fis auv-table4
BINS       := $(addprefix $(B)/bin/,$(TOOL_BINS)) $(B)/bin/bench-plant
TEST_BIN   := $(B)/tests/run-tests

PLANT_LDLIBS := $(LIBS) $(SUNDIALS_LIBS) $(LAPACK_LIBS) $(YAML_LIBS) -lm

.PHONY: all check check-run demo demo-run bench bench-run deps install clean format format-check
all: $(BINS) $(TEST_BIN)

$(B)/obj/%.o: %.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@

$(B)/obj/tests/%.o: tests/%.c
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(CHECK_CFLAGS) -c $< -o $@

$(LIB_COMMON): $(call obj,$(COMMON_SRC))
$(LIB_MODEL): $(call obj,$(MODEL_SRC))
$(LIB_PLANT): $(call obj,$(PLANT_SRC))
$(LIB_CTRL): $(call obj,$(CTRL_SRC))
$(LIB_TOOLS): $(call obj,$(TOOLLIB_SRC))
$(LIBS):
	@mkdir -p $(dir $@)
	rm -f $@ && ar rcs $@ $^

# tools/auv_foo.c -> build/bin/auv-foo
$(B)/bin/auv-%: $(B)/obj/tools/auv_%.o $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) -o $@ $< $(PLANT_LDLIBS)

$(B)/bin/bench-plant: $(call obj,tools/bench_plant.c) $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) -o $@ $< $(PLANT_LDLIBS)

$(TEST_BIN): $(call obj,$(TEST_SRC)) $(LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(LDFLAGS) -o $@ $(call obj,$(TEST_SRC)) $(PLANT_LDLIBS) $(CHECK_LIBS)

# make check / make demo first install missing Debian packages, then build and run.
check:
	@tools/deps.sh --if-missing
	@$(MAKE) --no-print-directory check-run
check-run: $(BINS) $(TEST_BIN)
	cd tests && ../$(TEST_BIN)
	tests/cli_test.sh $(B)/bin

demo:
	@tools/deps.sh --if-missing
	@$(MAKE) --no-print-directory demo-run
demo-run: $(BINS)
	tools/demo.sh $(B)/bin out/demo

bench:
	@tools/deps.sh --if-missing
	@$(MAKE) --no-print-directory bench-run
bench-run: $(BINS)
	$(B)/bin/bench-plant

deps:
	tools/deps.sh

install: $(BINS)
	install -d $(DESTDIR)$(PREFIX)/bin $(DESTDIR)$(PREFIX)/share/auv-smc
	install -m 755 $(addprefix $(B)/bin/,$(TOOL_BINS)) $(DESTDIR)$(PREFIX)/bin/
	cp -r config $(DESTDIR)$(PREFIX)/share/auv-smc/

FORMAT_FILES := $(wildcard common/*.[ch] plant/*.[ch] target/*.[ch] tools/*.[ch] tests/*.[ch])
format:
	clang-format -i $(FORMAT_FILES)
format-check:
	clang-format --dry-run -Werror $(FORMAT_FILES)

clean:
	rm -rf $(B)

-include $(shell find $(B)/obj -name '*.d' 2>/dev/null)
