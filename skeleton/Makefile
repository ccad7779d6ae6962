# Builds ./raycaster from your four files and the provided engine.
#   make            build ./raycaster
#   ./raycaster     play in this terminal (./raycaster --help for everything else)
#   make clean      remove what make built
# Only a C99 compiler and the maths library are needed. V=1 shows every command.

CC ?= cc
CFLAGS ?= -std=gnu99 -O2 -g -Wall -Wextra
CPPFLAGS += -I. -Iengine -Iengine/sdl -Itools
LDLIBS += -lm

STUDENT_FILES := linalg.c player.c raycaster.c renderer.c
ENGINE_FILES := $(wildcard engine/*.c)
STUDENT_OBJECTS := $(STUDENT_FILES:%.c=build/%.o)
ENGINE_OBJECTS := $(ENGINE_FILES:engine/%.c=build/engine/%.o)
HEADERS := $(wildcard *.h engine/*.h)
UNSTATIC := build/tools/unstatic
Q := $(if $(V),,@)

raycaster: $(STUDENT_OBJECTS) $(ENGINE_OBJECTS)
	@echo "  LINK    $@"
	$(Q)$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# Your files go through tools/unstatic first: files written against the 2015
# kit may declare the kit's functions static, and it lets them build as they
# are (tools/linkage.h says how). The compiler's messages still name your file.
build/%.c: %.c $(UNSTATIC)
	@mkdir -p $(@D)
	$(Q)$(UNSTATIC) $< $@

build/%.o: build/%.c $(HEADERS)
	@echo "  CC      $*.c"
	$(Q)$(CC) $(CFLAGS) $(CPPFLAGS) -c $< -o $@

build/engine/%.o: engine/%.c $(HEADERS)
	@mkdir -p $(@D)
	@echo "  CC      engine/$*.c"
	$(Q)$(CC) $(CFLAGS) $(CPPFLAGS) -c $< -o $@

$(UNSTATIC): tools/unstatic.c tools/linkage.c tools/linkage.h tools/kit_api.def
	@mkdir -p $(@D)
	$(Q)$(CC) $(CFLAGS) -Itools -o $@ tools/unstatic.c tools/linkage.c

clean:
	rm -rf raycaster build

.PHONY: clean
.PRECIOUS: build/%.c

# The student kit adds the self-check (make check) here.
-include selfcheck/selfcheck.mk
