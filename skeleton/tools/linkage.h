/*
 * linkage.h - giving the kit's functions external linkage in a student file.
 *
 * The 2015 headers declared the student functions of stages 4 to 6 and of
 * Part 2 static, so files written against them may say `static` in front of
 * those functions and of their forward declarations. Today's headers declare
 * every kit function extern (the grader calls each one, the engine calls
 * them from other files), and C rejects a static declaration after an extern
 * one. This rewrite removes that one word, so such files build as they are.
 *
 * It blanks the `static` (and an `inline` beside it) in front of every
 * file-scope declaration or definition of a name in kit_api.def, with spaces,
 * so that every line and column stays where it was. Nothing else changes:
 * the student's own static helpers and static variables stay static.
 */
#ifndef KIT_LINKAGE_H
#define KIT_LINKAGE_H

#include <stddef.h>

/* TRUE when the first length bytes of name are a function or global of kit_api.def. */
int isKitApiName(const char *name, size_t length);

/* Rewrites text (length bytes, in place) as above. Returns how many declarations it changed. */
int giveKitNamesExternalLinkage(char *text, size_t length);

#endif
