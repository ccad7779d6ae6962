/*
 * xml.h - writing Moodle XML: text in CDATA sections, a question's
 * headers, categories, and C string literals for the code in questions.
 */
#ifndef GRADER_QUIZ_XML_H
#define GRADER_QUIZ_XML_H

#include "core/text_buffer.h"

/* Appends text as one or more CDATA sections (a "]]>" inside splits them), or nothing for "". */
void appendCdata(Text *out, const char *text);

/* Appends <tag><text>...</text></tag> with the text in CDATA. */
void appendTextElement(Text *out, const char *indent, const char *tag, const char *text);

/* Appends text with &, < and > escaped (for HTML inside question text). */
void appendEscapedHtml(Text *out, const char *text);

/* Appends a category "question": every question after it, up to the next, goes into $course$/top/PATH. */
void appendCategory(Text *out, const char *path);

/* Appends a question's opening tag and Moodle's headers: name, HTML text, empty general feedback, the default
   mark, penalty, hidden 0 and an empty idnumber. */
void appendQuestionStart(Text *out, const char *type, const char *name, const char *html, double defaultGrade,
                         double penalty);

/* Appends text as a C string literal: quotes, backslashes, question marks (trigraphs), line ends and bytes
   outside printable ASCII escaped. */
void appendCString(Text *out, const char *text);

#endif
