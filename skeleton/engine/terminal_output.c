/*
 * terminal_output.c - the terminal viewer's output side, described in
 * terminal_output.h: the layout, and drawing a frame.
 *
 * The view is drawn with 24-bit colour escapes and the upper half block
 * U+2580: a character cell is about twice as tall as it is wide, so it holds
 * two roughly square pixels, the top one in the foreground colour and the
 * bottom one in the background colour. Each frame is built in one buffer and
 * written at once over the previous one, with the cursor sent home rather than
 * the screen cleared, so nothing flickers.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <unistd.h>
#include "player.h"
#include "renderer.h"
#include "session.h"
#include "terminal_output.h"

#define MIN_COLUMNS 20
#define MIN_ROWS 6

#define UPPER_HALF_BLOCK "\xe2\x96\x80"
#define UNKNOWN_COLOUR 0xFFFFFFFFu /* never an RGB value, which has only 24 bits */

static const char KEY_HELP[] =
    "arrows/wasd move+turn  shift/r run  m view  t textures  f fisheye  q quit";

typedef struct {
    uint32_t foreground, background;
} Pen;

/* ---- Layout ---- */

static void readTerminalSize(int *columns, int *rows)
{
    struct winsize size;
    if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0 && size.ws_row > 0) {
        *columns = size.ws_col;
        *rows = size.ws_row;
        return;
    }
    /* The classic size, for a terminal that will not say. */
    *columns = 80;
    *rows = 24;
}

static int scaleRounded(int value, int numerator, int denominator)
{
    return (int)(((long)value * numerator + denominator / 2) / denominator);
}

/* The largest picture with the view's aspect ratio in the area above the status line, centred. */
static Layout layoutFor(int columns, int rows, ViewKind view)
{
    Layout layout;
    memset(&layout, 0, sizeof layout);
    layout.columns = columns;
    layout.rows = rows;
    layout.tooSmall = columns < MIN_COLUMNS || rows < MIN_ROWS;
    if (layout.tooSmall)
        return layout;
    int areaWidth = columns, areaHeight = 2 * (rows - 1);
    int sourceWidth = viewWidth(view), sourceHeight = viewHeight(view);
    layout.width = areaWidth;
    layout.height = scaleRounded(areaWidth, sourceHeight, sourceWidth);
    if (layout.height > areaHeight) {
        layout.height = areaHeight;
        layout.width = scaleRounded(areaHeight, sourceWidth, sourceHeight);
    }
    layout.width = layout.width < 1 ? 1 : layout.width > areaWidth ? areaWidth : layout.width;
    layout.height = layout.height < 1 ? 1 : layout.height;
    layout.left = (areaWidth - layout.width) / 2;
    layout.top = (areaHeight - layout.height) / 2;
    return layout;
}

int fitScreenToTerminal(Screen *screen, ViewKind view)
{
    int columns, rows;
    readTerminalSize(&columns, &rows);
    screen->layout = layoutFor(columns, rows, view);
    size_t needed = (size_t)screen->layout.width * (size_t)screen->layout.height;
    if (needed > screen->pictureCapacity) {
        uint32_t *grown = realloc(screen->picture, needed * sizeof *grown);
        if (!grown)
            return -1;
        screen->picture = grown;
        screen->pictureCapacity = needed;
    }
    return 0;
}

/* ---- Scaling the view ---- */

static int spanStart(int index, int sourceLength, int length)
{
    return (int)((long)index * sourceLength / length);
}

/* Where output pixel index stops covering the source; at least one pixel after its start. */
static int spanEnd(int index, int sourceLength, int length)
{
    int start = spanStart(index, sourceLength, length);
    int end = spanStart(index + 1, sourceLength, length);
    return end > start ? end : start + 1;
}

/* The mean colour of source pixels [x0, x1) x [y0, y1), as 0xRRGGBB. */
static uint32_t averageColour(const uint32_t *source, int sourceWidth, int x0, int y0, int x1,
                              int y1)
{
    uint32_t red = 0, green = 0, blue = 0;
    for (int y = y0; y < y1; y++) {
        const uint32_t *row = source + (size_t)y * sourceWidth;
        for (int x = x0; x < x1; x++) {
            red += row[x] & 0xFF;
            green += (row[x] >> 8) & 0xFF;
            blue += (row[x] >> 16) & 0xFF;
        }
    }
    uint32_t count = (uint32_t)((x1 - x0) * (y1 - y0));
    return ((red / count) << 16) | ((green / count) << 8) | (blue / count);
}

/*
 * Box-averages the view into the picture. The view is several times larger
 * than any terminal picture, and nearest sampling would drop most of the map's
 * one-pixel grid lines and rays and make them flicker as the player moves;
 * averaging keeps them as steady faint lines, for one read of each pixel.
 */
static void scaleView(Screen *screen, ViewKind view)
{
    int sourceWidth = viewWidth(view), sourceHeight = viewHeight(view);
    const Layout *layout = &screen->layout;
    for (int y = 0; y < layout->height; y++) {
        int y0 = spanStart(y, sourceHeight, layout->height);
        int y1 = spanEnd(y, sourceHeight, layout->height);
        uint32_t *row = screen->picture + (size_t)y * layout->width;
        for (int x = 0; x < layout->width; x++)
            row[x] = averageColour(screen->viewPixels, sourceWidth,
                                   spanStart(x, sourceWidth, layout->width), y0,
                                   spanEnd(x, sourceWidth, layout->width), y1);
    }
}

/* Pixel (x, y) of the screen's pixel grid: the picture where it lies, black around it. */
static uint32_t screenPixel(const Screen *screen, int x, int y)
{
    const Layout *layout = &screen->layout;
    x -= layout->left;
    y -= layout->top;
    if (x < 0 || y < 0 || x >= layout->width || y >= layout->height)
        return 0;
    return screen->picture[(size_t)y * layout->width + x];
}

/* ---- The output buffer ---- */

static int growOutput(Output *out, size_t needed)
{
    size_t capacity = out->capacity ? out->capacity : 1 << 16;
    while (capacity < needed)
        capacity *= 2;
    char *grown = realloc(out->bytes, capacity);
    if (!grown) {
        out->outOfMemory = 1;
        return FALSE;
    }
    out->bytes = grown;
    out->capacity = capacity;
    return TRUE;
}

static void appendBytes(Output *out, const char *bytes, size_t count)
{
    if (out->length + count > out->capacity && !growOutput(out, out->length + count))
        return;
    memcpy(out->bytes + out->length, bytes, count);
    out->length += count;
}

static void appendText(Output *out, const char *text)
{
    appendBytes(out, text, strlen(text));
}

static void appendNumber(Output *out, unsigned value)
{
    char digits[12];
    int count = 0;
    do {
        digits[count++] = (char)('0' + value % 10);
        value /= 10;
    } while (value > 0);
    while (count > 0)
        appendBytes(out, &digits[--count], 1);
}

/* Text cut or padded with spaces to exactly width columns (the text is ASCII). */
static void appendFitted(Output *out, const char *text, int width)
{
    size_t length = strlen(text);
    size_t fitted = length < (size_t)width ? length : (size_t)width;
    appendBytes(out, text, fitted);
    for (size_t i = fitted; i < (size_t)width; i++)
        appendBytes(out, " ", 1);
}

static void appendCursorMove(Output *out, int row, int column)
{
    appendText(out, "\x1b[");
    appendNumber(out, (unsigned)row);
    appendBytes(out, ";", 1);
    appendNumber(out, (unsigned)column);
    appendBytes(out, "H", 1);
}

static void appendColourParameters(Output *out, const char *kind, uint32_t rgb)
{
    appendText(out, kind);
    appendNumber(out, (rgb >> 16) & 0xFF);
    appendBytes(out, ";", 1);
    appendNumber(out, (rgb >> 8) & 0xFF);
    appendBytes(out, ";", 1);
    appendNumber(out, rgb & 0xFF);
}

/* Sends only the colours that differ from the pen's, in one escape sequence. */
static void setPen(Output *out, Pen *pen, uint32_t foreground, uint32_t background)
{
    int newForeground = foreground != pen->foreground;
    int newBackground = background != pen->background;
    if (!newForeground && !newBackground)
        return;
    appendText(out, "\x1b[");
    if (newForeground)
        appendColourParameters(out, "38;2;", foreground);
    if (newForeground && newBackground)
        appendBytes(out, ";", 1);
    if (newBackground)
        appendColourParameters(out, "48;2;", background);
    appendBytes(out, "m", 1);
    pen->foreground = foreground;
    pen->background = background;
}

/* A cell whose two pixels match is a space, which needs only the background colour. */
static void appendCell(Output *out, Pen *pen, uint32_t top, uint32_t bottom)
{
    if (top == bottom) {
        setPen(out, pen, pen->foreground, bottom);
        appendBytes(out, " ", 1);
    } else {
        setPen(out, pen, top, bottom);
        appendText(out, UPPER_HALF_BLOCK);
    }
}

/* ---- Composing a frame ---- */

static void appendPicture(Screen *screen)
{
    Output *out = &screen->out;
    Pen pen = {UNKNOWN_COLOUR, UNKNOWN_COLOUR};
    for (int row = 0; row < screen->layout.rows - 1; row++) {
        appendCursorMove(out, row + 1, 1);
        for (int column = 0; column < screen->layout.columns; column++)
            appendCell(out, &pen, screenPixel(screen, column, 2 * row),
                       screenPixel(screen, column, 2 * row + 1));
    }
}

static void formatFrameRate(double meanFrameInterval, char *text, size_t size)
{
    if (meanFrameInterval > 0)
        snprintf(text, size, "%.0f fps", 1.0 / meanFrameInterval);
    else
        snprintf(text, size, "-- fps");
}

static void appendStatusLine(Screen *screen, ViewKind view, int running, double meanFrameInterval)
{
    char frameRate[32], status[512];
    formatFrameRate(meanFrameInterval, frameRate, sizeof frameRate);
    snprintf(status, sizeof status,
             " %s | textures %s | fisheye correction %s | %s | x %.1f y %.1f | %s | %s",
             viewName(view), texturesOn ? "on" : "off", distortion ? "off" : "on",
             running ? "running" : "walking", playerPos.x, playerPos.y, frameRate,
             KEY_HELP);
    Output *out = &screen->out;
    appendCursorMove(out, screen->layout.rows, 1);
    appendText(out, "\x1b[0;7m");
    appendFitted(out, status, screen->layout.columns);
    appendText(out, "\x1b[0m");
}

/* A one-off message, so clearing the screen for it cannot flicker. */
static void appendTooSmallMessage(Screen *screen)
{
    char message[128];
    snprintf(message, sizeof message, "terminal too small: need %dx%d, have %dx%d", MIN_COLUMNS,
             MIN_ROWS, screen->layout.columns, screen->layout.rows);
    appendText(&screen->out, "\x1b[0m\x1b[2J\x1b[H");
    appendFitted(&screen->out, message, screen->layout.columns);
}

void composeFrame(Screen *screen, ViewKind view, float rayScale, int running, double meanFrameInterval)
{
    screen->out.length = 0;
    if (screen->layout.tooSmall) {
        appendTooSmallMessage(screen);
        return;
    }
    renderView(view, rayScale, screen->viewPixels);
    scaleView(screen, view);
    appendPicture(screen);
    appendStatusLine(screen, view, running, meanFrameInterval);
}

/* ---- Setting up and releasing ---- */

int prepareScreen(Screen *screen)
{
    memset(screen, 0, sizeof *screen);
    size_t largest = 0;
    for (ViewKind kind = VIEW_SCENE; kind <= VIEW_BOTH; kind++) {
        size_t size = (size_t)viewWidth(kind) * (size_t)viewHeight(kind);
        largest = size > largest ? size : largest;
    }
    screen->viewPixels = malloc(largest * sizeof *screen->viewPixels);
    return screen->viewPixels ? 0 : -1;
}

void releaseScreen(Screen *screen)
{
    free(screen->viewPixels);
    free(screen->picture);
    free(screen->out.bytes);
}
