/*
 * mapfile.c - reading a map from a text file (the format is documented in map.h).
 *
 * A map that is refused leaves WORLD_GRID as it was, and the message names the
 * exact line and column, so that a student can fix the file in one go.
 */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "world.h"

#define MAP_FILE_LIMIT (1 << 20) /* no honest map is near this; it bounds a garbage file */

typedef struct {
    const char *name;
    char *error;
    size_t errorSize;
    short grid[WORLD_GRID_ROWS][WORLD_GRID_COLUMNS];
    int lineOfRow[WORLD_GRID_ROWS]; /* file line each grid row came from */
    int rows;
    int startLine, startColumn;     /* where P was seen, 0 if not yet */
} MapParse;

static int refuse(MapParse *parse, int line, int column, const char *message)
{
    if (line > 0 && column > 0)
        snprintf(parse->error, parse->errorSize, "%s:%d:%d: %s", parse->name, line, column, message);
    else if (line > 0)
        snprintf(parse->error, parse->errorSize, "%s:%d: %s", parse->name, line, message);
    else
        snprintf(parse->error, parse->errorSize, "%s: %s", parse->name, message);
    return -1;
}

/* Takes a map character; returns its cell value, or 99 for a character that is not one. */
static int cellForCharacter(unsigned char c)
{
    switch (c) {
    case '.': case '0': return EMPTY_CELL;
    case 'P': return PLAYER_START_CELL;
    case 'R': case '1': return R;
    case 'G': case '2': return G;
    case 'B': case '3': return B;
    case 'W': case '4': return W;
    default: return 99;
    }
}

static int readRow(MapParse *parse, const char *text, size_t length, int line)
{
    char message[160];
    if (parse->rows == WORLD_GRID_ROWS) {
        snprintf(message, sizeof message, "too many rows: a map has %d", WORLD_GRID_ROWS);
        return refuse(parse, line, 1, message);
    }
    for (size_t i = 0; i < length; i++) {
        unsigned char c = (unsigned char)text[i];
        int cell = cellForCharacter(c);
        int column = (int)i + 1;
        if (cell == 99) {
            if (c >= 0x21 && c < 0x7f)
                snprintf(message, sizeof message, "unknown character '%c' (a map uses . P R G B W)", c);
            else
                snprintf(message, sizeof message, "unknown byte 0x%02x (a map uses . P R G B W)", c);
            return refuse(parse, line, column, message);
        }
        if (i >= WORLD_GRID_COLUMNS) {
            snprintf(message, sizeof message, "row is %zu cells long; a map row has %d", length,
                     WORLD_GRID_COLUMNS);
            return refuse(parse, line, column, message);
        }
        if (cell == PLAYER_START_CELL) {
            if (parse->startLine) {
                snprintf(message, sizeof message, "a second P (the first is at line %d, column %d)",
                         parse->startLine, parse->startColumn);
                return refuse(parse, line, column, message);
            }
            parse->startLine = line;
            parse->startColumn = column;
        }
        parse->grid[parse->rows][i] = (short)cell;
    }
    if (length < WORLD_GRID_COLUMNS) {
        snprintf(message, sizeof message, "row is %zu cells long; a map row has %d", length,
                 WORLD_GRID_COLUMNS);
        return refuse(parse, line, (int)length + 1, message);
    }
    parse->lineOfRow[parse->rows++] = line;
    return 0;
}

static int checkBorderIsClosed(MapParse *parse)
{
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int border = row == 0 || col == 0 || row == WORLD_GRID_ROWS - 1 ||
                         col == WORLD_GRID_COLUMNS - 1;
            if (border && parse->grid[row][col] < 1)
                return refuse(parse, parse->lineOfRow[row], col + 1,
                              "the border is open here; every border cell must be a wall");
        }
    }
    return 0;
}

int parseWorldMap(const char *text, size_t length, const char *name, char *error, size_t errorSize)
{
    MapParse parse;
    memset(&parse, 0, sizeof parse);
    parse.name = name;
    parse.error = error;
    parse.errorSize = errorSize;

    int line = 0;
    size_t start = 0;
    while (start < length) {
        size_t end = start;
        while (end < length && text[end] != '\n')
            end++;
        line++;
        size_t trimmed = end;
        while (trimmed > start && (text[trimmed - 1] == '\r' || text[trimmed - 1] == ' ' ||
                                   text[trimmed - 1] == '\t'))
            trimmed--;
        int blank = trimmed == start;
        if (!blank && text[start] != ';' && readRow(&parse, text + start, trimmed - start, line) != 0)
            return -1;
        start = end + 1;
    }
    if (parse.rows < WORLD_GRID_ROWS) {
        char message[96];
        snprintf(message, sizeof message, "the map has %d rows; it needs %d", parse.rows,
                 WORLD_GRID_ROWS);
        return refuse(&parse, line, 0, message);
    }
    if (!parse.startLine)
        return refuse(&parse, 0, 0, "no P: the map needs one player start");
    if (checkBorderIsClosed(&parse) != 0)
        return -1;
    memcpy(WORLD_GRID, parse.grid, sizeof WORLD_GRID);
    return 0;
}

int loadWorldMap(const char *path, char *error, size_t errorSize)
{
    FILE *file = fopen(path, "rb");
    if (!file) {
        snprintf(error, errorSize, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    static char text[MAP_FILE_LIMIT + 1];
    size_t length = fread(text, 1, sizeof text, file);
    int failed = ferror(file);
    int savedErrno = errno;
    fclose(file);
    if (failed) {
        snprintf(error, errorSize, "%s: cannot read: %s", path, strerror(savedErrno));
        return -1;
    }
    if (length > MAP_FILE_LIMIT) {
        snprintf(error, errorSize, "%s: too large for a map (over %d bytes)", path, MAP_FILE_LIMIT);
        return -1;
    }
    return parseWorldMap(text, length, path, error, errorSize);
}
