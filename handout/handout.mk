# handout/handout.mk - the handout's figures, rendered from the reference.
#
# Included by the top Makefile (-include handout/handout.mk). Every variable
# defined here starts with HANDOUT_, so that nothing here clashes with the
# rest of the build.
#
#   make handout     render every figure the handout shows into handout/figures/
#
# The figures are committed. The engine's renderer and PNG encoder are
# deterministic, so rendering again writes the same bytes: a figure changes
# only when the reference, the engine or the figure's command line below
# does. tests/suites/docs.sh renders them all into a scratch folder
# (HANDOUT_FIGURE_DIR=...) and compares them with the committed ones.

HANDOUT_FIGURE_DIR ?= handout/figures

# The reference viewer: stages 1 to 6 and Part 2 done.
HANDOUT_VIEWER_reference := $(BUILD)/reference/raycaster

# The reference with raycast replaced by the skeleton's stub: what a student's
# kit shows once stage 4 works and stage 6 does not yet, rays[] holding the
# unit ray directions. (build/reference/raycaster casts every ray, so its
# rays always end at walls, whatever --ray-scale says.) It is the reference's
# own raycaster.c with raycast renamed out of the way, plus the skeleton's
# raycaster.c with everything but raycast renamed out of the way.
HANDOUT_VIEWER_stage4 := $(BUILD)/handout/stage4-viewer

HANDOUT_OTHER_RAYCASTER_FUNCTIONS := setupRaycaster initializeRayDirections findInitialVerticalRayStepVector \
                                     findInitialHorizontalRayStepVector findVerticalRayStepVector \
                                     findHorizontalRayStepVector
HANDOUT_KIT_HEADERS := $(wildcard skeleton/*.h $(ENGINE_DIR)/*.h)

$(BUILD)/handout/reference-raycaster-uncast.o: reference/raycaster.c $(HANDOUT_KIT_HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) -Draycast=handoutUnusedReferenceRaycast -c $< -o $@

$(BUILD)/handout/skeleton-raycast-stub.o: skeleton/raycaster.c $(HANDOUT_KIT_HEADERS)
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) $(KIT_INCLUDES) $(foreach f,$(HANDOUT_OTHER_RAYCASTER_FUNCTIONS),-D$(f)=handoutUnused_$(f)) \
	    -c $< -o $@

$(HANDOUT_VIEWER_stage4): $(ENGINE_OBJECTS) $(BUILD)/reference/linalg.o $(BUILD)/reference/player.o \
                          $(BUILD)/reference/renderer.o $(BUILD)/handout/reference-raycaster-uncast.o \
                          $(BUILD)/handout/skeleton-raycast-stub.o
	@mkdir -p $(@D)
	$(CC) $(CFLAGS) -o $@ $^ -lm

# --- The figures: for each, the viewer it comes from and its command line ------

# Stage 3: the player before and after ten steps forward and ten turns left
# (30 degrees). The rays are unit vectors here, too short to see.
HANDOUT_FROM_map-start := stage4
HANDOUT_ARGS_map-start := --view map
HANDOUT_FROM_map-turned := stage4
HANDOUT_ARGS_map-turned := --view map --keys wwwwwwwwwwaaaaaaaaaa

# Stage 4: the unit rays drawn 50 times their length, at the start and after
# fifteen turns left (45 degrees).
HANDOUT_FROM_rays-x50 := stage4
HANDOUT_ARGS_rays-x50 := --view map --ray-scale 50
HANDOUT_FROM_rays-x50-turned := stage4
HANDOUT_ARGS_rays-x50-turned := --view map --ray-scale 50 --keys aaaaaaaaaaaaaaa

# Stage 6: every ray cast to the wall it meets.
HANDOUT_FROM_rays-cast := reference
HANDOUT_ARGS_rays-cast := --view map

# Part 2: the scene at the start, textured and flat.
HANDOUT_FROM_scene := reference
HANDOUT_ARGS_scene := --view scene
HANDOUT_FROM_scene-flat := reference
HANDOUT_ARGS_scene-flat := --view scene --keys t

# Part 2: facing the long east wall from close by (30 turns left make 90
# degrees; then 50 steps east), with the fisheye correction on (the default)
# and off (the f key toggles it).
HANDOUT_NEAR_EAST_WALL := aaaaaaaaaaaaaaaaaaaaaaaaaaaaaawwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwwww
HANDOUT_FROM_fisheye-corrected := reference
HANDOUT_ARGS_fisheye-corrected := --view both --keys $(HANDOUT_NEAR_EAST_WALL)
HANDOUT_FROM_fisheye-raw := reference
HANDOUT_ARGS_fisheye-raw := --view both --keys $(HANDOUT_NEAR_EAST_WALL)f

HANDOUT_FIGURES := map-start map-turned rays-x50 rays-x50-turned rays-cast scene scene-flat \
                   fisheye-corrected fisheye-raw
HANDOUT_FIGURE_FILES := $(HANDOUT_FIGURES:%=$(HANDOUT_FIGURE_DIR)/%.png)

handout: $(HANDOUT_FIGURE_FILES)

# Written beside the final name and renamed into place, so that an interrupted
# run never leaves half a PNG behind.
$(HANDOUT_FIGURE_FILES): $(HANDOUT_FIGURE_DIR)/%.png: $(HANDOUT_VIEWER_reference) $(HANDOUT_VIEWER_stage4) \
                                                      handout/handout.mk
	$(if $(HANDOUT_ARGS_$*),,$(error handout/handout.mk: figure $* has no HANDOUT_ARGS_$*))
	@mkdir -p $(@D)
	$(HANDOUT_VIEWER_$(HANDOUT_FROM_$*)) --png $@.part $(HANDOUT_ARGS_$*)
	@mv -f $@.part $@
