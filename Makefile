# The ray caster course kit: the engine and skeleton students get, the
# reference solution, and the grader.
#
#   make            build everything (viewers, grader, probes)
#   make test       run every test
#   make demo       grade the bundled sample submissions into build/demo (index.html, similarity.html)
#   make samples    assemble the sample submissions into build/samples (python3)
#   make bench      time the renderer, the grader and a batch
#   make dist       write the student kit to dist/raycaster-student (and a .tar.gz)
#   make gradescope SEED=N [PART=1|2|all] [SCHEME=FILE]     the autograder zip, dist/gradescope-autograder.zip
#   make prairielearn SEED=N [PART=1|2|all] [SCHEME=FILE]   the external grader, dist/prairielearn/raycaster-grader/
#   make moodle SEED=N   the 2015 course's two CodeRunner quizzes as Moodle question banks, dist/moodle/
#   make handout    render the handout's figures from the reference, copy the viewer's --help into it
#   make clean      remove build/ and dist/

CC ?= cc
CFLAGS ?= -std=gnu99 -O2 -g -Wall -Wextra
BUILD := build
PYTHON ?= python3

ENGINE_DIR := skeleton/engine
KIT_INCLUDES := -Iskeleton -I$(ENGINE_DIR) -Iskeleton/tools
KIT_API := skeleton/tools/kit_api.def
ENGINE_SOURCES := $(wildcard $(ENGINE_DIR)/*.c)
ENGINE_OBJECTS := $(patsubst $(ENGINE_DIR)/%.c,$(BUILD)/engine/%.o,$(ENGINE_SOURCES))
STUDENT_FILES := linalg player raycaster renderer
GRADED_FILES := linalg player raycaster renderer

VIEWERS := $(BUILD)/reference/raycaster $(BUILD)/skeleton/raycaster

all: $(VIEWERS) grader
.PHONY: all grader test demo bench dist handout clean samples gradescope prairielearn moodle
# Object files made through pattern rules are kept: make would otherwise delete them after each build, ending
# make demo with a long rm line and rebuilding them next time.
.SECONDARY:

# --- The viewers: one engine, two sets of student files ----------------------

$(BUILD)/engine/%.o: $(ENGINE_DIR)/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) -MMD -MP -c $< -o $@

$(BUILD)/reference/%.o: reference/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) -MMD -MP -c $< -o $@

$(BUILD)/skeleton/%.o: skeleton/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) -MMD -MP -c $< -o $@

$(BUILD)/%/raycaster: $(ENGINE_OBJECTS) $(STUDENT_FILES:%=$(BUILD)/\%/%.o)
	$(CC) $(CFLAGS) -o $@ $(ENGINE_OBJECTS) $(STUDENT_FILES:%=$(BUILD)/$*/%.o) -lm

# --- The grader ---------------------------------------------------------------

# One folder of the grader's headers: every grader include names its folder ("grading/grading.h").
GRADER_INCLUDES := -Igrader \
                   $(KIT_INCLUDES)
# The grader's folders, the lowest layer first: a file includes headers of its own folder and of folders
# before it, never after (tests/suites/layers.sh checks it). core is the base; grade.c, on top, uses them all.
GRADER_LAYERS := core sandbox probe compile grading reports oracle checks compare kit publish html intake \
                 similarity quiz batch platforms tools
# The folders the student kit's self-check ships whole (make dist), built there by grader/kit/selfcheck.mk:
# nothing of the reference, the oracle or the generators.
KIT_FOLDERS := core sandbox probe compile grading reports compare kit
# Files with a main of their own, each built into its program below, not into build/grade.
GRADER_MAINS := grader/probe/probe.c grader/compare/render_probe.c grader/kit/check.c grader/kit/compare.c \
                grader/quiz/moodle.c
# build/grade: every layer but the probe's, the quiz writer's, the platforms' and the build tools', which are
# programs of their own.
GRADER_SOURCES := $(filter-out $(GRADER_MAINS),$(wildcard $(patsubst %,grader/%/*.c,\
                  $(filter-out probe quiz platforms tools,$(GRADER_LAYERS))))) \
                  skeleton/tools/linkage.c grader/grade.c grader/commands.c
GRADER_OBJECTS := $(patsubst skeleton/tools/%.c,$(BUILD)/tools/%.o,$(GRADER_SOURCES:grader/%.c=$(BUILD)/grader/%.o))

$(BUILD)/grader/%.o: grader/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(GRADER_INCLUDES) -MMD -MP -c $< -o $@

$(BUILD)/tools/%.o: skeleton/tools/%.c
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) -MMD -MP -c $< -o $@

# The grader writes PNGs (comparisons) with the engine's encoder.
$(BUILD)/grade: $(GRADER_OBJECTS) $(BUILD)/engine/png.o
	$(CC) $(CFLAGS) -o $@ $^ -ldl -lm

# Probes. The probe for function F holds the reference's code for every other
# student function, exported so that the student's library binds to it, and F
# itself undefined, so that every call to F reaches the student's.
UNDEFINE := $(BUILD)/grader/tools/undefine
$(UNDEFINE): $(BUILD)/grader/tools/undefine.o $(BUILD)/grader/compile/objectfile.o $(BUILD)/grader/core/memory.o
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^

# Compiled without optimisation, so that every call stays a call that can be redirected.
$(BUILD)/grader/reference/%.o: reference/%.c
	@mkdir -p $(@D)
	$(CC) -std=gnu99 -O0 -g -fPIC -ffunction-sections -Wall -Wextra $(KIT_INCLUDES) -MMD -MP -c $< -o $@

# The engine's shadeColor (gfx.o) and COLORS and TEXTURES (textures.o) are what Part 2's code uses of it.
PROBE_OBJECTS := $(BUILD)/grader/probe/probe.o $(BUILD)/grader/probe/channel.o $(BUILD)/grader/probe/canvas.o \
                 $(BUILD)/grader/sandbox/seccomp.o $(BUILD)/grader/core/functions.o \
                 $(BUILD)/engine/globals.o $(BUILD)/engine/grid.o $(BUILD)/engine/linalg_given.o \
                 $(BUILD)/engine/gfx.o $(BUILD)/engine/textures.o
PROBE_LDFLAGS := -rdynamic -Wl,--gc-sections -Wl,-z,lazy -Wl,--unresolved-symbols=ignore-in-object-files
# libdl only where the C library lacks dlopen (glibc before 2.34); libm always, for the student's code.
PROBE_LIBRARIES := -Wl,--as-needed -ldl -Wl,--no-as-needed -lm
REFERENCE_PROBE_OBJECTS := $(GRADED_FILES:%=$(BUILD)/grader/reference/%.o)

# The graded functions of each file, from the kit's one list of them.
graded_functions_in = $(shell sed -n 's/^PART[12]_FUNCTION.[A-Z_]*, *\([A-Za-z0-9_]*\), *$(1),.*/\1/p' $(KIT_API))
FUNCTIONS_linalg := $(call graded_functions_in,LINALG)
FUNCTIONS_player := $(call graded_functions_in,PLAYER)
FUNCTIONS_raycaster := $(call graded_functions_in,RAYCASTER)
FUNCTIONS_renderer := $(call graded_functions_in,RENDERER)

define PROBE_RULES
$(BUILD)/grader/without/$(1)/$(2).o: $(BUILD)/grader/reference/$(2).o $(UNDEFINE)
	@mkdir -p $$(@D)
	$(UNDEFINE) $$< $$@ $(1)

$(BUILD)/grader/probes/$(1): $(PROBE_OBJECTS) $(BUILD)/grader/without/$(1)/$(2).o \
                             $(filter-out $(BUILD)/grader/reference/$(2).o,$(REFERENCE_PROBE_OBJECTS))
	@mkdir -p $$(@D)
	$(CC) $(PROBE_LDFLAGS) -o $$@ $$^ $(PROBE_LIBRARIES)

PROBES += $(BUILD)/grader/probes/$(1)
endef
# And one that holds none of the reference, where the student's functions call only each other
# (grader/grading/together.h: functions that call each other in a cycle are run so once more).
$(BUILD)/grader/probes/together: $(PROBE_OBJECTS)
	@mkdir -p $(@D)
	$(CC) $(PROBE_LDFLAGS) -o $@ $^ $(PROBE_LIBRARIES)
PROBES += $(BUILD)/grader/probes/together

$(foreach f,$(FUNCTIONS_linalg),$(eval $(call PROBE_RULES,$(f),linalg)))
$(foreach f,$(FUNCTIONS_player),$(eval $(call PROBE_RULES,$(f),player)))
$(foreach f,$(FUNCTIONS_raycaster),$(eval $(call PROBE_RULES,$(f),raycaster)))
$(foreach f,$(FUNCTIONS_renderer),$(eval $(call PROBE_RULES,$(f),renderer)))

# The unedited student files as loadable libraries: what a missing file counts as.
$(BUILD)/grader/skeleton/%.o: skeleton/%.c
	@mkdir -p $(@D)
	$(CC) -std=gnu99 -O0 -fPIC -fsemantic-interposition -Wall -Wextra $(KIT_INCLUDES) -c $< -o $@

$(BUILD)/grader/skeleton/%.so: $(BUILD)/grader/skeleton/%.o
	$(CC) -shared -nostdlib -Wl,-z,noexecstack -o $@ $< -lgcc

SKELETON_LIBRARIES := $(STUDENT_FILES:%=$(BUILD)/grader/skeleton/%.so)

# The comparison: the engine as a probe, and the reference as loadable libraries.
RENDER_PROBE := $(BUILD)/grader/render-probe
RENDER_ENGINE := $(filter-out $(BUILD)/engine/main.o $(BUILD)/engine/terminal%.o $(BUILD)/engine/png.o,$(ENGINE_OBJECTS))
$(RENDER_PROBE): $(BUILD)/grader/compare/render_probe.o $(BUILD)/grader/probe/channel.o \
                 $(BUILD)/grader/sandbox/seccomp.o $(RENDER_ENGINE)
	$(CC) $(PROBE_LDFLAGS) -o $@ $^ $(PROBE_LIBRARIES)

$(BUILD)/grader/reference-libs/%.o: reference/%.c
	@mkdir -p $(@D)
	$(CC) -std=gnu99 -O2 -fPIC -Wall -Wextra $(KIT_INCLUDES) -c $< -o $@

$(BUILD)/grader/reference-libs/%.so: $(BUILD)/grader/reference-libs/%.o
	$(CC) -shared -nostdlib -Wl,-z,noexecstack -o $@ $< -lgcc

REFERENCE_LIBRARIES := $(STUDENT_FILES:%=$(BUILD)/grader/reference-libs/%.so)

grader: $(BUILD)/grade $(PROBES) $(SKELETON_LIBRARIES) $(RENDER_PROBE) $(REFERENCE_LIBRARIES)

# --- The student kit -------------------------------------------------------------

# The self-check's sources: the kit's folders of the grader (KIT_FOLDERS).
# make dist DIST_DIR=FOLDER writes the kit elsewhere (the tests write theirs into their run's folder).
DIST_DIR ?= dist
DIST := $(DIST_DIR)/raycaster-student
SELFCHECK_FILES := $(wildcard $(patsubst %,grader/%/*.[ch],$(KIT_FOLDERS)))

dist: grader
	rm -rf $(DIST) $(DIST).tar.gz
	mkdir -p $(DIST)/selfcheck/src
	cp -R skeleton/*.h skeleton/*.c skeleton/Makefile skeleton/engine skeleton/tools $(DIST)/
	rm -rf $(DIST)/build
	for file in $(SELFCHECK_FILES); do \
	    mkdir -p $(DIST)/selfcheck/src/$$(basename $$(dirname $$file)) && \
	    cp $$file $(DIST)/selfcheck/src/$$(basename $$(dirname $$file))/ || exit 1; \
	done
	cp grader/kit/selfcheck.mk $(DIST)/selfcheck/selfcheck.mk
	mkdir -p $(DIST)/selfcheck/skeleton
	cp skeleton/renderer.c $(DIST)/selfcheck/skeleton/renderer.c
	cp grader/kit/README-student.md $(DIST)/README.md
	mkdir -p $(DIST)/handout/figures
	cp handout/handout.md handout/contracts.md $(DIST)/handout/
	cp handout/figures/*.png $(DIST)/handout/figures/
	$(BUILD)/grade --write-public-vectors $(DIST)/selfcheck/public-vectors.txt
	$(BUILD)/grade --write-compare-fixtures $(DIST)/selfcheck/compare
	tar -czf $(DIST).tar.gz -C $(DIST_DIR) raycaster-student
	@echo "wrote $(DIST)/ and $(DIST).tar.gz"

# --- The platform packages (grader/platforms/package.sh says what is in each) -----

PACKAGE_DIR ?= dist
ZIPFOLDER := $(BUILD)/grader/tools/zipfolder
$(ZIPFOLDER): grader/platforms/zipfolder.c $(addprefix $(BUILD)/grader/,intake/crc32.o core/files.o core/text_buffer.o core/memory.o core/paths.o)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(GRADER_INCLUDES) -o $@ $^

gradescope: grader $(ZIPFOLDER)
	@sh grader/platforms/package.sh gradescope "$(PACKAGE_DIR)" "$(SEED)" "$(PART)" "$(SCHEME)"

prairielearn: grader
	@sh grader/platforms/package.sh prairielearn "$(PACKAGE_DIR)" "$(SEED)" "$(PART)" "$(SCHEME)"

# --- The Moodle quizzes (grader/quiz): instructors' files, never in the student kit ---------------

# The writer reuses the grader's generators and oracle, so its answers are the grader's.
QUIZ_WRITER := $(BUILD)/grader/tools/moodle-quizzes
QUIZ_OBJECTS := $(patsubst grader/%.c,$(BUILD)/grader/%.o,$(wildcard grader/quiz/*.c))
$(QUIZ_WRITER): $(QUIZ_OBJECTS) $(filter-out $(BUILD)/grader/grade.o $(BUILD)/grader/commands.o,$(GRADER_OBJECTS)) \
                $(BUILD)/engine/png.o
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ -ldl -lm

MOODLE_DIR ?= dist/moodle
moodle: $(QUIZ_WRITER)
	@[ -n "$(SEED)" ] || { echo "make moodle: give your secret seed, a whole number: make moodle SEED=48213" >&2; exit 1; }
	@$(QUIZ_WRITER) --seed "$(SEED)" --out "$(MOODLE_DIR)" && cp grader/quiz/README-moodle.md "$(MOODLE_DIR)/README.md" && \
	    echo "wrote $(MOODLE_DIR)/ray-caster-programming.xml, $(MOODLE_DIR)/ray-caster-theory.xml and $(MOODLE_DIR)/README.md (how to import them and build the two quizzes)"

# --- Tests, demo, benchmarks ---------------------------------------------------

# The sample submissions keep only what they change in the reference
# (tests/submissions/README.md); the tests and the demo grade them assembled.
SAMPLES := $(BUILD)/samples
samples: $(SAMPLES)/.assembled
$(SAMPLES)/.assembled: tests/assemble_samples.py tests/check_expectations.py $(wildcard reference/*.c) \
                       $(shell find tests/submissions 2>/dev/null)
	$(PYTHON) tests/assemble_samples.py tests/submissions $(SAMPLES)

test: all samples
	@tests/run-tests $(SUITES)

# The main job on the bundled samples: a class's batch, and the reference's frame.
demo: all samples
	$(BUILD)/grade --batch $(SAMPLES) --out $(BUILD)/demo -j 2 --similarity
	$(BUILD)/reference/raycaster --png $(BUILD)/demo/frame.png --view both
	@echo "demo: marks in $(BUILD)/demo/marks.csv, reports in $(BUILD)/demo/*/report.txt, the class page in $(BUILD)/demo/index.html, similar pairs in $(BUILD)/demo/similarity.html, the frame in $(BUILD)/demo/frame.png"

# Each benchmark script prints its own medians; see tests/bench/.
bench: all dist samples
	@for script in tests/bench/*.sh; do sh "$$script" || exit 1; done

# The handout's figures (handout/handout.mk).
-include handout/handout.mk

clean:
	rm -rf $(BUILD) dist

-include $(shell find $(BUILD) -name '*.d' 2>/dev/null)
