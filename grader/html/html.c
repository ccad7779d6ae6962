/*
 * html.c - escaping and the frame of the instructor's pages.
 */
#include <stdio.h>
#include <string.h>
#include "html/html.h"

/* The length of the valid UTF-8 sequence at bytes (at most length), or 0 if it is not one. */
static size_t utf8Length(const unsigned char *bytes, size_t length)
{
    unsigned char c = bytes[0];
    size_t need;
    unsigned char low = 0x80, high = 0xBF;
    if (c >= 0xC2 && c <= 0xDF)
        need = 1;
    else if (c >= 0xE0 && c <= 0xEF)
        need = 2, low = c == 0xE0 ? 0xA0 : 0x80, high = c == 0xED ? 0x9F : 0xBF;
    else if (c >= 0xF0 && c <= 0xF4)
        need = 3, low = c == 0xF0 ? 0x90 : 0x80, high = c == 0xF4 ? 0x8F : 0xBF;
    else
        return 0;
    if (need >= length)
        return 0;
    if (bytes[1] < low || bytes[1] > high)
        return 0;
    for (size_t i = 2; i <= need; i++)
        if (bytes[i] < 0x80 || bytes[i] > 0xBF)
            return 0;
    return need + 1;
}

void htmlEscape(Text *out, const char *bytes, size_t length)
{
    const unsigned char *b = (const unsigned char *)bytes;
    size_t plain = 0; /* the start of the run of bytes that need nothing */
    for (size_t i = 0; i < length;) {
        unsigned char c = b[i];
        const char *entity = NULL;
        size_t step = 1;
        char shown[16];
        unsigned code;
        size_t bidi = c == 0xD8 || c == 0xE2 ? bidiControlLength(bytes + i, length - i, &code) : 0;
        if (bidi) {
            /* Shown, not obeyed: it would reorder the text after it ("U+202E gnp.exe" reading "exe.png"). */
            snprintf(shown, sizeof shown, "[U+%04X]", code);
            entity = shown;
            step = bidi;
        } else if (c == '&')
            entity = "&amp;";
        else if (c == '<')
            entity = "&lt;";
        else if (c == '>')
            entity = "&gt;";
        else if (c == '"')
            entity = "&quot;";
        else if (c == '\'')
            entity = "&#39;";
        else if ((c < 0x20 && c != '\t' && c != '\n') || c == 0x7F)
            entity = "&#xFFFD;";
        else if (c >= 0x80 && (step = utf8Length(b + i, length - i)) == 0)
            entity = "&#xFFFD;", step = 1;
        if (entity) {
            textAppendBytes(out, bytes + plain, i - plain);
            textAppend(out, entity);
            plain = i + step;
        }
        i += step;
    }
    textAppendBytes(out, bytes + plain, length - plain);
}

void htmlText(Text *out, const char *text)
{
    htmlEscape(out, text, strlen(text));
}

void htmlLink(Text *out, const char *const *components, int count)
{
    static const char digits[] = "0123456789ABCDEF";
    for (int i = 0; i < count; i++) {
        if (i)
            textAppend(out, "/");
        /* A name of dots alone would climb out of the folder: its dots are encoded too. */
        int allDots = components[i][0] != '\0' && strspn(components[i], ".") == strlen(components[i]);
        for (const unsigned char *c = (const unsigned char *)components[i]; *c; c++) {
            int plain = (*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') ||
                        (*c && strchr("-_~", *c)) || (*c == '.' && !allDots);
            if (plain) {
                textAppendBytes(out, (const char *)c, 1);
            } else {
                char encoded[3] = {'%', digits[*c >> 4], digits[*c & 15]};
                textAppendBytes(out, encoded, 3);
            }
        }
    }
}

void htmlPageStart(Text *out, const char *title)
{
    textAppend(out, "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>");
    htmlText(out, title);
    textAppend(out,
               "</title>\n<style>\n"
               "body { font-family: sans-serif; margin: 2em; color: #222; }\n"
               "table { border-collapse: collapse; margin: 0.5em 0 1.5em; }\n"
               "th, td { border: 1px solid #ccc; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }\n"
               "td.number, th.number { text-align: right; }\n"
               ".bar { display: inline-block; background: #4a7fb5; height: 0.9em; }\n"
               ".low { color: #a00; }\n"
               "table.side { width: 100%; table-layout: fixed; }\n"
               "table.side td { overflow-x: auto; }\n"
               "pre { margin: 0; font-size: 0.85em; }\n"
               "pre span.match { background: #ffe08a; }\n"
               "img { max-width: 320px; border: 1px solid #ccc; }\n"
               ".note { color: #666; }\n"
               "</style>\n</head>\n<body>\n");
}

void htmlPageEnd(Text *out)
{
    textAppend(out, "</body>\n</html>\n");
}
