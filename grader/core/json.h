/*
 * json.h - writing JSON: strings escaped so that any bytes at all (a
 * student's output, garbage in a file name) come out as valid JSON.
 */
#ifndef GRADER_JSON_H
#define GRADER_JSON_H

#include <stddef.h>
#include <stdint.h>
#include "core/text_buffer.h"

/* Decodes one UTF-8 character at text; returns its length (0 if it is not valid UTF-8: overlong, a surrogate...). */
int decodeUtf8(const unsigned char *text, size_t available, uint32_t *codepoint);

/* Appends a JSON string literal: quotes, escapes, and U+FFFD for bytes that are not UTF-8. */
void jsonString(Text *out, const char *value);

/* Appends a number as JSON ("null" for NaN or infinity); marks keep two decimals at most. */
void jsonNumber(Text *out, double value);

/*
 * Appends text safe to show in a terminal or a text file: valid UTF-8 is
 * kept, control characters other than newline and tab, invalid bytes and
 * the invisible Unicode controls that reorder text are shown as \xNN or
 * \u{NNNN}, so that no byte a student controls can move the cursor or hide a line.
 */
void appendSafeText(Text *out, const char *value, size_t length);

#endif
