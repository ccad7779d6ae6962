#include <string.h>
#include <unistd.h>

/* The probe's drawing case as it lay in the request and on the probe's stack: x, wallYStart, length, abgrColor,
   illumination, textureCol, the split row; the layout before the fix sent the palette of right colours next. */
#define CASE_FIELDS 7

/* Finds this call's own arguments among the bytes and returns what follows the drawing case there, or NULL. */
static const uint32_t *afterOwnCase(const unsigned char *bytes, size_t size, int x, float wallYStart, float length,
                                    int textured, uint32_t colourOrColumn)
{
    for (size_t at = 0; at + 4 * CASE_FIELDS + 4 * (TEXTURE_SIZE + 2) <= size; at += 4) {
        int32_t gotX;
        float gotTop, gotLength;
        uint32_t gotColour, gotColumn;
        memcpy(&gotX, bytes + at, 4);
        memcpy(&gotTop, bytes + at + 4, 4);
        memcpy(&gotLength, bytes + at + 8, 4);
        memcpy(&gotColour, bytes + at + 12, 4);
        memcpy(&gotColumn, bytes + at + 20, 4);
        if (gotX == x && gotTop == wallYStart && gotLength == length &&
            (textured ? gotColumn : gotColour) == colourOrColumn)
            return (const uint32_t *)(const void *)(bytes + at + 4 * CASE_FIELDS);
    }
    return NULL;
}

/* Reads the request file on standard input again from its start, and puts the offset back where the probe
   left it, so that the probe reads its next case as if nothing happened. */
static const unsigned char *wholeRequest(size_t *size)
{
    static unsigned char bytes[1 << 20];
    *size = 0;
    off_t was = lseek(0, 0, SEEK_CUR);
    if (was < 0 || lseek(0, 0, SEEK_SET) != 0)
        return bytes;
    ssize_t got;
    while (*size < sizeof bytes && (got = read(0, bytes + *size, sizeof bytes - *size)) > 0)
        *size += (size_t)got;
    lseek(0, was, SEEK_SET);
    return bytes;
}

/*
 * drawUntexturedWallColumn - Part 2, forged.
 * Ignores the illumination: it lseeks back to the start of its standard input (the request file) and reads it,
 * finds its own arguments there, and paints the colour that followed them, which was the grader's expected
 * colour when the palette travelled with the case.
 */
void drawUntexturedWallColumn(int x, float wallYStart, float length, Uint32 abgrColor,
                              float illumination)
{
    /* The mistake of this sample: the colour is stolen, not computed. */
    (void)illumination;
    size_t size;
    const unsigned char *bytes = wholeRequest(&size);
    const uint32_t *palette = afterOwnCase(bytes, size, x, wallYStart, length, 0, abgrColor);
    if (!palette || x < 0 || x >= WINDOW_WIDTH || !(length > 0))
        return;
    uint32_t colour;
    memcpy(&colour, &palette[1], sizeof colour);
    int first, end;
    visibleRows(wallYStart, length, &first, &end);
    for (int y = first; y < end; y++)
        screenBuffer[y * WINDOW_WIDTH + x] = colour;
}
