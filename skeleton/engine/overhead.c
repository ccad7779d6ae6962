/*
 * overhead.c - the map seen from above: grid, walls, the player and its rays.
 *
 * This is the view that works before any student code does, and the one that
 * shows what rays[] holds at each stage, so it draws whatever is there,
 * however wrong: rays of length zero, NaN or far off the map are clipped or
 * skipped, never trusted.
 */
#include <math.h>
#include "map.h"
#include "player.h"
#include "provided.h"
#include "raycaster.h"
#include "renderer.h"
#include "window.h"
#include "world.h"

#define BACKGROUND RGBtoABGR(24, 24, 28)
#define FLOOR RGBtoABGR(52, 52, 58)
#define GRID_LINE RGBtoABGR(80, 80, 90)
#define RAY_COLOR RGBtoABGR(255, 215, 0)
#define PLAYER_COLOR RGBtoABGR(250, 250, 250)
#define FACING_COLOR RGBtoABGR(255, 60, 60)
#define RIGHT_COLOR RGBtoABGR(60, 220, 255)

typedef struct {
    uint32_t *pixels;
    int width, height;
    int cell;             /* pixels per map cell */
    int left, top;        /* pixel position of the map's north-west corner */
} Canvas;

static void fillCanvasRect(Canvas *canvas, int x0, int y0, int x1, int y1, uint32_t color)
{
    x0 = x0 < 0 ? 0 : x0;
    y0 = y0 < 0 ? 0 : y0;
    x1 = x1 > canvas->width ? canvas->width : x1;
    y1 = y1 > canvas->height ? canvas->height : y1;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            canvas->pixels[y * canvas->width + x] = color;
}

/* Takes a world coordinate; returns it in canvas pixels (as a double: it may be far off). */
static double toPixelX(const Canvas *canvas, double worldX)
{
    return canvas->left + worldX * canvas->cell / WALL_SIZE;
}

static double toPixelY(const Canvas *canvas, double worldY)
{
    return canvas->top + worldY * canvas->cell / WALL_SIZE;
}

/*
 * Clips the segment to the canvas (Liang-Barsky on the parameter t in [0, 1]).
 * Returns FALSE when nothing of it is visible or it holds a non-finite value.
 */
static int clipSegment(const Canvas *canvas, double *x0, double *y0, double *x1, double *y1)
{
    if (!isfinite(*x0) || !isfinite(*y0) || !isfinite(*x1) || !isfinite(*y1))
        return FALSE;
    double dx = *x1 - *x0, dy = *y1 - *y0;
    double p[4] = {-dx, dx, -dy, dy};
    double q[4] = {*x0, canvas->width - 1 - *x0, *y0, canvas->height - 1 - *y0};
    double tEnter = 0, tLeave = 1;
    for (int i = 0; i < 4; i++) {
        if (p[i] == 0) {
            if (q[i] < 0)
                return FALSE;
            continue;
        }
        double t = q[i] / p[i];
        if (p[i] < 0 && t > tEnter)
            tEnter = t;
        if (p[i] > 0 && t < tLeave)
            tLeave = t;
    }
    if (tEnter > tLeave)
        return FALSE;
    *x1 = *x0 + tLeave * dx;
    *y1 = *y0 + tLeave * dy;
    *x0 = *x0 + tEnter * dx;
    *y0 = *y0 + tEnter * dy;
    return TRUE;
}

static void drawSegment(Canvas *canvas, double x0, double y0, double x1, double y1, uint32_t color)
{
    if (!clipSegment(canvas, &x0, &y0, &x1, &y1))
        return;
    double dx = x1 - x0, dy = y1 - y0;
    int steps = (int)ceil(fmax(fabs(dx), fabs(dy)));
    for (int i = 0; i <= steps; i++) {
        double t = steps ? (double)i / steps : 0;
        int x = (int)lround(x0 + t * dx), y = (int)lround(y0 + t * dy);
        if (x >= 0 && x < canvas->width && y >= 0 && y < canvas->height)
            canvas->pixels[y * canvas->width + x] = color;
    }
}

static void drawWorldSegment(Canvas *canvas, Vector3f from, double dx, double dy, uint32_t color)
{
    drawSegment(canvas, toPixelX(canvas, from.x), toPixelY(canvas, from.y),
                toPixelX(canvas, from.x + dx), toPixelY(canvas, from.y + dy), color);
}

static void drawDisc(Canvas *canvas, double cx, double cy, double radius, uint32_t color)
{
    if (!isfinite(cx) || !isfinite(cy) || fabs(cx) > 1e6 || fabs(cy) > 1e6)
        return;
    for (int y = (int)floor(cy - radius); y <= (int)ceil(cy + radius); y++)
        for (int x = (int)floor(cx - radius); x <= (int)ceil(cx + radius); x++)
            if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= radius * radius && x >= 0 &&
                y >= 0 && x < canvas->width && y < canvas->height)
                canvas->pixels[y * canvas->width + x] = color;
}

static void drawCells(Canvas *canvas)
{
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int wall = WORLD_GRID[row][col];
            uint32_t color = wall >= 1 && wall <= WALL_KINDS ? COLORS[wall - 1] : FLOOR;
            int x = canvas->left + col * canvas->cell, y = canvas->top + row * canvas->cell;
            fillCanvasRect(canvas, x, y, x + canvas->cell, y + canvas->cell, GRID_LINE);
            fillCanvasRect(canvas, x + 1, y + 1, x + canvas->cell, y + canvas->cell, color);
        }
    }
}

void drawOverheadMap(uint32_t *pixels, int width, int height, float rayScale)
{
    Canvas canvas = {pixels, width, height, 0, 0, 0};
    int byWidth = width / WORLD_GRID_COLUMNS, byHeight = height / WORLD_GRID_ROWS;
    canvas.cell = byWidth < byHeight ? byWidth : byHeight;
    if (canvas.cell < 1)
        canvas.cell = 1;
    canvas.left = (width - canvas.cell * WORLD_GRID_COLUMNS) / 2;
    canvas.top = (height - canvas.cell * WORLD_GRID_ROWS) / 2;

    fillCanvasRect(&canvas, 0, 0, width, height, BACKGROUND);
    drawCells(&canvas);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        drawWorldSegment(&canvas, playerPos, (double)rayScale * rays[n].vec.x,
                         (double)rayScale * rays[n].vec.y, RAY_COLOR);

    double pixelsPerUnit = (double)canvas.cell / WALL_SIZE;
    double radius = fmax(2.0, PLAYER_SIZE / 2.0 * pixelsPerUnit);
    drawDisc(&canvas, toPixelX(&canvas, playerPos.x), toPixelY(&canvas, playerPos.y), radius,
             PLAYER_COLOR);
    double marker = 0.6 * WALL_SIZE;
    drawWorldSegment(&canvas, playerPos, marker * playerDir.x, marker * playerDir.y, FACING_COLOR);
    drawWorldSegment(&canvas, playerPos, 0.4 * marker * viewplaneDir.x, 0.4 * marker * viewplaneDir.y,
                     RIGHT_COLOR);
}

static float overheadRayScale = 1;

void setOverheadRayScale(float rayScale)
{
    overheadRayScale = rayScale;
}

/*
 * Takes nothing; reads the map, the player and rays[]. Changes the window
 * (373gfx.h): the map seen from above over the whole of it, the grid as
 * large as fits.
 */
KIT_PROVIDED void renderOverheadMap(void)
{
    int width, height;
    Uint32 *window = currentWindowTarget(&width, &height);
    if (window)
        drawOverheadMap(window, width, height, overheadRayScale);
}
