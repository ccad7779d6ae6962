/*
 * text_buffer.h - strings for messages and reports: a growable buffer, and a
 * bounded format that truncates quietly (a long path in a message is cut,
 * never overflowed).
 */
#ifndef GRADER_TEXT_H
#define GRADER_TEXT_H

#include <stdarg.h>
#include <stddef.h>

typedef struct {
    char *data;      /* always NUL-terminated once anything is appended */
    size_t length;
    size_t capacity;
} Text;

void textAppend(Text *text, const char *string);
void textAppendBytes(Text *text, const char *bytes, size_t count);
void textPrintf(Text *text, const char *format, ...) __attribute__((format(printf, 2, 3)));
void textFree(Text *text);

/*
 * Appends a CSV text field: quoted when it holds a comma, a quote or a line
 * break (RFC 4180), and, when it begins with = + - @ a tab or a carriage
 * return (what a spreadsheet would take for a formula), with a ' before it.
 */
void textAppendCsvField(Text *text, const char *value);

/*
 * The length of the bidirectional control character at bytes (U+061C,
 * U+200E, U+200F, U+202A-U+202E, U+2066-U+2069: they reorder what follows
 * them on screen, so "U+202E gnp.exe" reads "exe.png"), with *code set to
 * it; 0 when there is none.
 */
size_t bidiControlLength(const char *bytes, size_t length, unsigned *code);

/*
 * Appends text for a terminal: control characters (ESC and the others, but
 * tab) as \xHH, and bidirectional controls as [U+XXXX], so that a name shows
 * what it is rather than acting on the screen.
 */
void textAppendVisible(Text *text, const char *value);

/* Like snprintf; returns the length written, or -1 when the output was cut to fit. */
int formatText(char *out, size_t size, const char *format, ...) __attribute__((format(printf, 3, 4)));
int formatTextV(char *out, size_t size, const char *format, va_list arguments);

#endif
