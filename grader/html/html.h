/*
 * html.h - writing the instructor's static pages (index.html,
 * similarity.html): one style, and escaping for everything that goes in.
 * Student code and folder names are hostile, so every text and attribute
 * passes through htmlEscape, and every link through htmlLink.
 */
#ifndef GRADER_HTML_H
#define GRADER_HTML_H

#include <stddef.h>
#include "core/text_buffer.h"

/*
 * Appends bytes as HTML text (also fit for a quoted attribute): & < > " '
 * as entities, bytes that are not UTF-8 and control characters other than
 * tab and newline as U+FFFD, so that no input can end an element or the page,
 * and bidirectional controls as the text [U+202E], so that none reorders it.
 */
void htmlEscape(Text *out, const char *bytes, size_t length);

/* htmlEscape of a NUL-terminated string. */
void htmlText(Text *out, const char *text);

/*
 * Appends a relative link to a file the page's own folder holds (path
 * components joined by '/'): each component percent-encoded except letters,
 * digits and "-._~", so that a folder named "a#b?" or "x/../y" stays a name.
 */
void htmlLink(Text *out, const char *const *components, int count);

/* Appends the page's head (title escaped, the shared inline style) and opens its body. */
void htmlPageStart(Text *out, const char *title);

/* Closes the body and the page. */
void htmlPageEnd(Text *out);

#endif
