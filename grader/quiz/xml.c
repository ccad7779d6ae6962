/*
 * xml.c - the small pieces of Moodle XML every question is made of.
 */
#include <string.h>
#include "quiz/xml.h"

void appendCdata(Text *out, const char *text)
{
    if (!*text)
        return;
    textAppend(out, "<![CDATA[");
    for (const char *end; (end = strstr(text, "]]>")) != NULL; text = end + 2) {
        textAppendBytes(out, text, (size_t)(end - text) + 2);
        textAppend(out, "]]><![CDATA[");
    }
    textAppend(out, text);
    textAppend(out, "]]>");
}

void appendTextElement(Text *out, const char *indent, const char *tag, const char *text)
{
    textPrintf(out, "%s<%s><text>", indent, tag);
    appendCdata(out, text);
    textPrintf(out, "</text></%s>\n", tag);
}

void appendEscapedHtml(Text *out, const char *text)
{
    for (; *text; text++) {
        if (*text == '&')
            textAppend(out, "&amp;");
        else if (*text == '<')
            textAppend(out, "&lt;");
        else if (*text == '>')
            textAppend(out, "&gt;");
        else
            textAppendBytes(out, text, 1);
    }
}

void appendCategory(Text *out, const char *path)
{
    textAppend(out, "  <question type=\"category\">\n    <category><text>$course$/top/");
    appendEscapedHtml(out, path);
    textAppend(out, "</text></category>\n  </question>\n");
}

void appendQuestionStart(Text *out, const char *type, const char *name, const char *html, double defaultGrade,
                         double penalty)
{
    textPrintf(out, "  <question type=\"%s\">\n    <name><text>", type);
    appendEscapedHtml(out, name);
    textAppend(out, "</text></name>\n    <questiontext format=\"html\"><text>");
    appendCdata(out, html);
    textPrintf(out, "</text></questiontext>\n    <generalfeedback format=\"html\"><text></text></generalfeedback>\n"
                    "    <defaultgrade>%.7f</defaultgrade>\n    <penalty>%.7f</penalty>\n    <hidden>0</hidden>\n"
                    "    <idnumber></idnumber>\n",
               defaultGrade, penalty);
}

void appendCString(Text *out, const char *text)
{
    textAppend(out, "\"");
    for (const unsigned char *c = (const unsigned char *)text; *c; c++) {
        if (*c == '"' || *c == '\\' || *c == '?')
            textPrintf(out, "\\%c", *c);
        else if (*c == '\n')
            textAppend(out, "\\n");
        else if (*c < 0x20 || *c >= 0x7f)
            textPrintf(out, "\\%03o", *c);
        else
            textAppendBytes(out, (const char *)c, 1);
    }
    textAppend(out, "\"");
}
