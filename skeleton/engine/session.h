/*
 * session.h - the engine's own interface: a game session that the viewer's
 * front ends (PNG, terminal, benchmark) and the grader's tools all drive the
 * same way: start, play frames, render a view.
 */
#ifndef SESSION_H
#define SESSION_H

#include <stddef.h>
#include <stdint.h>

typedef enum { VIEW_SCENE, VIEW_MAP, VIEW_BOTH } ViewKind;

/* The controls of one frame, as read from a key script or the keyboard. */
typedef struct {
    char forward, back, turnLeft, turnRight, running;
    char toggleTextures, toggleFisheye;
} FrameControls;

/* Changes TEXTURES[]: fills the four wall textures. */
void prepareTextures(void);

/* Starts a game on the current WORLD_GRID: textures, setupRaycaster, setupPlayer, first cast. */
void startSession(void);

/* Plays one frame: applies the toggles and controls, then updatePlayer and updateRaycaster. */
void playFrame(FrameControls controls);

/*
 * FALSE makes every frame stop after initializeRayDirections, so rays[] holds
 * the unit directions of stage 4 rather than the hits of stage 6: the view
 * the handout's stage 4 check needs once raycast works. TRUE by default.
 */
void setRayCasting(int on);

/*
 * Key scripts: one character a frame.
 *   w s a d   forward, back, turn left, turn right
 *   W S A D   the same while running (twice as far or twice the turn)
 *   .         a frame with no key
 *   t f       toggle textures, toggle fisheye correction (each takes its frame)
 *   [...]     the keys inside the brackets held together for one frame, e.g. [wa]
 * Reads the next frame at *cursor into *frame and advances *cursor. Returns 1
 * for a frame, 0 at the end of the script, -1 with a one-line message in error.
 */
int readKeyFrame(const char *script, size_t *cursor, FrameControls *frame, char *error,
                 size_t errorSize);

/* Checks a whole script; returns its frame count, or -1 with a message. */
long validateKeyScript(const char *script, char *error, size_t errorSize);

/* Parses "scene", "map" or "both"; returns 0, or -1 for another name. */
int parseViewName(const char *name, ViewKind *view);
const char *viewName(ViewKind view);

/* The pixel size of a view: scene and map are WINDOW_WIDTH x WINDOW_HEIGHT, both is twice as wide. */
int viewWidth(ViewKind view);
int viewHeight(ViewKind view);

/*
 * Renders a view into pixels (viewWidth x viewHeight, ABGR, row-major). The scene
 * is whatever renderProjectedScene draws into a screenBuffer cleared to black;
 * the map is renderOverheadMap with rays drawn rayScale times their length.
 */
void renderView(ViewKind view, float rayScale, uint32_t *pixels);

#endif
