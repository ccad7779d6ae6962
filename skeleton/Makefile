# Builds ./raycaster from your four files and the provided engine.
#   make            build ./raycaster
#   ./raycaster     play in this terminal (./raycaster --help for everything else)
#   make clean      remove what make built
# Only a C99 compiler and the maths library are needed.

CC ?= cc
CFLAGS ?= -std=gnu99 -O2 -g -Wall -Wextra
CPPFLAGS += -I. -Iengine
LDLIBS += -lm

STUDENT_FILES := linalg.c player.c raycaster.c renderer.c
ENGINE_FILES := $(wildcard engine/*.c)
OBJECTS := $(STUDENT_FILES:.c=.o) $(ENGINE_FILES:.c=.o)

raycaster: $(OBJECTS)
	$(CC) $(CFLAGS) -o $@ $(OBJECTS) $(LDLIBS)

$(OBJECTS): $(wildcard *.h engine/*.h)

clean:
	rm -f raycaster $(OBJECTS)

.PHONY: clean

# The student kit adds the self-check (make check) here.
-include selfcheck/selfcheck.mk
