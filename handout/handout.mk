# handout/handout.mk - the handout's figures, rendered from the reference.
#
# Included by the top Makefile (-include handout/handout.mk). Every variable
# defined here starts with HANDOUT_, so that nothing here clashes with the
# rest of the build.
#
#   make handout     render every figure the handout shows into handout/figures/,
#                    and copy the viewer's --help into the handout's Appendix D
#
# The figures are committed. The engine's renderer and PNG encoder are
# deterministic, so rendering again writes the same bytes: a figure changes
# only when the reference, the engine or the figure's command line below
# does. tests/suites/docs.sh renders them all into a scratch folder
# (HANDOUT_FIGURE_DIR=...) and compares them with the committed ones.

HANDOUT_FIGURE_DIR ?= handout/figures

# The reference viewer: stages 1 to 6 and Part 2 done. With --no-cast it stops
# each frame after initializeRayDirections, so that rays[] holds the unit
# directions of stage 4, as a student's kit does before raycast works.
HANDOUT_VIEWER := $(BUILD)/reference/raycaster

# --- The figures: for each, the viewer it comes from and its command line ------

# Stage 3: the player before and after ten steps forward and ten turns left
# (30 degrees). The rays are unit vectors here, too short to see.
HANDOUT_ARGS_map-start := --view map --no-cast
HANDOUT_ARGS_map-turned := --view map --no-cast --keys wwwwwwwwwwaaaaaaaaaa

# Stage 4: the unit rays drawn 50 times their length, at the start and after
# fifteen turns left (45 degrees).
HANDOUT_ARGS_rays-x50 := --view map --no-cast --ray-scale 50
HANDOUT_ARGS_rays-x50-turned := --view map --no-cast --ray-scale 50 --keys aaaaaaaaaaaaaaa

# Stage 6: every ray cast to the wall it meets.
HANDOUT_ARGS_rays-cast := --view map

# Part 2: the scene at the start, textured and flat.
HANDOUT_ARGS_scene := --view scene
HANDOUT_ARGS_scene-flat := --view scene --keys t

# Part 2: facing the long east wall from close by (30 turns left make 90
# degrees; then 50 steps east), with the fisheye correction on (the default)
# and off (the f key toggles it).
HANDOUT_NEAR_EAST_WALL := aaaaaaaaaaaaaaaaaaaaaaaaaaaaaawwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww
HANDOUT_ARGS_fisheye-corrected := --view both --keys $(HANDOUT_NEAR_EAST_WALL)
HANDOUT_ARGS_fisheye-raw := --view both --keys $(HANDOUT_NEAR_EAST_WALL)f

# Part 2, stage 4: one white block seen from the east and from the west, from the
# same distance (handout/maps): the texture column's flip keeps both the same way round.
HANDOUT_ARGS_texture-from-east := --view both --map handout/maps/block-east-side.txt --keys dddddddddddddddddddddddddddddd
HANDOUT_ARGS_texture-from-west := --view both --map handout/maps/block-west-side.txt --keys aaaaaaaaaaaaaaaaaaaaaaaaaaaaaa

# --- Appendix D: the viewer's --help, copied in --------------------------------

# The handout shows the viewer's --help between two marker lines; make handout
# rewrites what is between them, so the handout's list of options is the
# viewer's own. tests/suites/docs.sh runs this on a copy and compares.
HANDOUT_DOCUMENT ?= handout/handout.md
HANDOUT_HELP_BEGIN := <!-- begin ./raycaster --help: written by make handout, do not edit -->
HANDOUT_HELP_END := <!-- end ./raycaster --help -->

handout-help: $(HANDOUT_VIEWER)
	@$(HANDOUT_VIEWER) --help >$(HANDOUT_DOCUMENT).help
	@awk -v begin='$(HANDOUT_HELP_BEGIN)' -v end='$(HANDOUT_HELP_END)' -v help='$(HANDOUT_DOCUMENT).help' \
	    'BEGIN { state = 0 } \
	     $$0 == begin { print; print "```text"; while ((getline line < help) > 0) print line; print "```"; \
	                    state = 1; next } \
	     $$0 == end { if (state != 1) exit 3; state = 2 } \
	     state != 1 { print } \
	     END { if (state != 2) exit 3 }' $(HANDOUT_DOCUMENT) >$(HANDOUT_DOCUMENT).part || \
	    { rm -f $(HANDOUT_DOCUMENT).part $(HANDOUT_DOCUMENT).help; \
	      echo "$(HANDOUT_DOCUMENT): the lines '$(HANDOUT_HELP_BEGIN)' and '$(HANDOUT_HELP_END)' are missing"; exit 1; }
	@rm -f $(HANDOUT_DOCUMENT).help
	@mv -f $(HANDOUT_DOCUMENT).part $(HANDOUT_DOCUMENT)

.PHONY: handout-help

HANDOUT_FIGURES := map-start map-turned rays-x50 rays-x50-turned rays-cast scene scene-flat \
                   fisheye-corrected fisheye-raw texture-from-east texture-from-west
HANDOUT_FIGURE_FILES := $(HANDOUT_FIGURES:%=$(HANDOUT_FIGURE_DIR)/%.png)

handout: $(HANDOUT_FIGURE_FILES) handout-help

# Written beside the final name and renamed into place, so that an interrupted
# run never leaves half a PNG behind.
$(HANDOUT_FIGURE_FILES): $(HANDOUT_FIGURE_DIR)/%.png: $(HANDOUT_VIEWER) handout/handout.mk $(wildcard handout/maps/*.txt)
	$(if $(HANDOUT_ARGS_$*),,$(error handout/handout.mk: figure $* has no HANDOUT_ARGS_$*))
	@mkdir -p $(@D)
	$(HANDOUT_VIEWER) --png $@.part $(HANDOUT_ARGS_$*)
	@mv -f $@.part $@
