# selfcheck.mk - the self-check of the student kit, included by the kit's Makefile.
#   make check      build the self-check and run it on your files (./check --help for more)
#   make compare    draw your frames beside the reference's, with a table of the rays

SELFCHECK_SRC := selfcheck/src
SELFCHECK_INCLUDES := -I. -Iengine $(addprefix -I$(SELFCHECK_SRC)/,core sandbox build reports kit probe)
SELFCHECK_SOURCES := $(wildcard $(SELFCHECK_SRC)/core/*.c $(SELFCHECK_SRC)/sandbox/*.c $(SELFCHECK_SRC)/build/*.c \
                     $(SELFCHECK_SRC)/reports/*.c $(SELFCHECK_SRC)/kit/*.c)
SELFCHECK_OBJECTS := $(SELFCHECK_SOURCES:%.c=%.o)
SELFCHECK_HEADERS := $(wildcard $(SELFCHECK_SRC)/*/*.h) $(wildcard *.h engine/*.h)
SELFCHECK_PROGRAM := selfcheck/bin/check
# The probe runs your code in the sandbox; it holds no solution, so your stages use your own earlier ones.
PROBE_OBJECTS := $(SELFCHECK_SRC)/probe/probe.o $(SELFCHECK_SRC)/sandbox/seccomp.o $(SELFCHECK_SRC)/core/functions.o \
                 engine/globals.o engine/grid.o engine/linalg_given.o

$(SELFCHECK_SRC)/%.o: $(SELFCHECK_SRC)/%.c $(SELFCHECK_HEADERS)
	$(CC) $(CFLAGS) $(SELFCHECK_INCLUDES) -c $< -o $@

$(SELFCHECK_PROGRAM): $(SELFCHECK_OBJECTS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $(SELFCHECK_OBJECTS) -ldl -lm

selfcheck/probe: $(PROBE_OBJECTS)
	$(CC) -rdynamic -Wl,-z,lazy -o $@ $(PROBE_OBJECTS) -ldl -lm

# ./check is a copy of the program, so that it finds the kit from where it is.
check: $(SELFCHECK_PROGRAM) selfcheck/probe
	@cp -f $(SELFCHECK_PROGRAM) ./check
	@./check

clean: clean-selfcheck
clean-selfcheck:
	rm -f check selfcheck/probe $(SELFCHECK_PROGRAM) $(SELFCHECK_OBJECTS) $(SELFCHECK_SRC)/probe/probe.o

.PHONY: check clean-selfcheck
