# selfcheck.mk - the self-check of the student kit, included by the kit's Makefile.
#   make check      build the self-check and run it on your files (./check --help for more)
#   make compare    draw your frames beside the reference's, with a table of the rays

SELFCHECK_SRC := selfcheck/src
SELFCHECK_INCLUDES := -I. -Iengine -Itools -I$(SELFCHECK_SRC)
# What both programs share, then each one's own main.
SELFCHECK_COMMON := $(wildcard $(patsubst %,$(SELFCHECK_SRC)/%/*.c,core sandbox compile grading reports)) \
                    $(SELFCHECK_SRC)/kit/vectors.c
SELFCHECK_OBJECTS := $(SELFCHECK_COMMON:%.c=%.o) build/tools/linkage.o $(SELFCHECK_SRC)/kit/check.o
COMPARE_OBJECTS := $(SELFCHECK_COMMON:%.c=%.o) build/tools/linkage.o $(SELFCHECK_SRC)/kit/compare.o \
                   $(addprefix $(SELFCHECK_SRC)/compare/,render.o diff.o stored.o png_decode.o) build/engine/png.o
SELFCHECK_HEADERS := $(wildcard $(SELFCHECK_SRC)/*/*.h) $(wildcard *.h engine/*.h tools/*.h tools/*.def)
SELFCHECK_PROGRAM := selfcheck/bin/check
# The probe runs your code in the sandbox; it holds no solution, so your stages use your own earlier ones.
PROBE_OBJECTS := $(SELFCHECK_SRC)/probe/probe.o $(SELFCHECK_SRC)/probe/channel.o $(SELFCHECK_SRC)/probe/canvas.o \
                 $(SELFCHECK_SRC)/sandbox/seccomp.o $(SELFCHECK_SRC)/core/functions.o \
                 build/engine/globals.o build/engine/grid.o build/engine/linalg_given.o \
                 build/engine/gfx.o build/engine/textures.o

$(SELFCHECK_SRC)/%.o: $(SELFCHECK_SRC)/%.c $(SELFCHECK_HEADERS)
	$(CC) $(CFLAGS) $(SELFCHECK_INCLUDES) -c $< -o $@

build/tools/linkage.o: tools/linkage.c $(SELFCHECK_HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(SELFCHECK_INCLUDES) -c $< -o $@

$(SELFCHECK_PROGRAM): $(SELFCHECK_OBJECTS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $(SELFCHECK_OBJECTS) -ldl -lm

selfcheck/probe: $(PROBE_OBJECTS)
	$(CC) -rdynamic -Wl,-z,lazy -o $@ $(PROBE_OBJECTS) -ldl -lm

# The engine as a probe, its student functions bound to your compiled files at run time.
RENDER_PROBE_OBJECTS := $(SELFCHECK_SRC)/compare/render_probe.o $(SELFCHECK_SRC)/probe/channel.o \
                        $(SELFCHECK_SRC)/sandbox/seccomp.o \
                        $(filter-out build/engine/main.o build/engine/terminal%.o build/engine/png.o,$(ENGINE_OBJECTS))
selfcheck/render-probe: $(RENDER_PROBE_OBJECTS)
	$(CC) -rdynamic -Wl,-z,lazy -Wl,--unresolved-symbols=ignore-in-object-files -o $@ $(RENDER_PROBE_OBJECTS) -ldl -lm

selfcheck/bin/compare: $(COMPARE_OBJECTS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $(COMPARE_OBJECTS) -ldl -lm

# Built by a quiet make of their own: one line says so (only when something is out of date), then
# only the compiler's warnings and errors show. V=1 shows every command.
SELFCHECK_MAKE := $(MAKE) --no-print-directory $(if $(filter 1,$(V)),,-s)
COMPARE_PROGRAMS := selfcheck/bin/compare selfcheck/render-probe
CHECK_PROGRAMS := $(SELFCHECK_PROGRAM) selfcheck/probe

compare:
	+@$(MAKE) --no-print-directory -q $(COMPARE_PROGRAMS) 2>/dev/null || echo "building the comparison..."
	+@$(SELFCHECK_MAKE) $(COMPARE_PROGRAMS)
	@selfcheck/bin/compare

# ./check is a copy of the program, so that it finds the kit from where it is.
check:
	+@$(MAKE) --no-print-directory -q $(CHECK_PROGRAMS) 2>/dev/null || echo "building the self-check..."
	+@$(SELFCHECK_MAKE) $(CHECK_PROGRAMS)
	@cp -f $(SELFCHECK_PROGRAM) ./check
	@./check

clean: clean-selfcheck
clean-selfcheck:
	rm -f check selfcheck/probe selfcheck/render-probe selfcheck/bin/compare $(SELFCHECK_PROGRAM) \
	      $(SELFCHECK_OBJECTS) $(COMPARE_OBJECTS) $(RENDER_PROBE_OBJECTS) $(PROBE_OBJECTS)
	rm -rf compare

.PHONY: check compare clean-selfcheck
