/*
 * overhead.c - the map seen from above: grid, walls, the player and its rays,
 * drawn through the 373gfx calls into the window, as the 2015 kit drew its HUD.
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
#include "window.h"
#include "world.h"

#define BACKGROUND RGBtoABGR(24, 24, 28)
#define FLOOR RGBtoABGR(52, 52, 58)
#define GRID_LINE RGBtoABGR(80, 80, 90)
#define RAY_COLOR RGBtoABGR(255, 215, 0)
#define PLAYER_COLOR RGBtoABGR(250, 250, 250)
#define FACING_COLOR RGBtoABGR(255, 60, 60)
#define RIGHT_COLOR RGBtoABGR(60, 220, 255)

/* Where the map lies in the window. */
typedef struct {
    int cell;      /* pixels per map cell */
    int left, top; /* pixel position of the map's north-west corner */
} Layout;

static float overheadRayScale = 1;

void setOverheadRayScale(float rayScale)
{
    overheadRayScale = rayScale;
}

static void useColor(Uint32 abgr)
{
    setDrawColor((int)ABGRtoR(abgr), (int)ABGRtoG(abgr), (int)ABGRtoB(abgr), 255);
}

/* Takes a world coordinate; returns it in window pixels (as a double: it may be far off). */
static double toPixelX(const Layout *layout, double worldX)
{
    return layout->left + worldX * layout->cell / WALL_SIZE;
}

static double toPixelY(const Layout *layout, double worldY)
{
    return layout->top + worldY * layout->cell / WALL_SIZE;
}

static void drawWorldSegment(const Layout *layout, Vector3f from, double dx, double dy, Uint32 color)
{
    useColor(color);
    drawWindowLine(toPixelX(layout, from.x), toPixelY(layout, from.y), toPixelX(layout, from.x + dx),
                   toPixelY(layout, from.y + dy));
}

static void drawDisc(double cx, double cy, double radius, Uint32 color)
{
    if (!isfinite(cx) || !isfinite(cy) || fabs(cx) > 1e6 || fabs(cy) > 1e6)
        return;
    useColor(color);
    for (int y = (int)floor(cy - radius); y <= (int)ceil(cy + radius); y++) {
        double half = radius * radius - (y - cy) * (y - cy);
        if (half < 0)
            continue;
        int first = (int)ceil(cx - sqrt(half)), last = (int)floor(cx + sqrt(half));
        fillRect(first, y, last - first + 1, 1);
    }
}

static void drawCells(const Layout *layout)
{
    for (int row = 0; row < WORLD_GRID_ROWS; row++) {
        for (int col = 0; col < WORLD_GRID_COLUMNS; col++) {
            int wall = WORLD_GRID[row][col];
            int x = layout->left + col * layout->cell, y = layout->top + row * layout->cell;
            useColor(GRID_LINE);
            fillRect(x, y, layout->cell, layout->cell);
            useColor(wall >= 1 && wall <= WALL_KINDS ? COLORS[wall - 1] : FLOOR);
            fillRect(x + 1, y + 1, layout->cell - 1, layout->cell - 1);
        }
    }
}

/*
 * Takes nothing; reads the map, the player and rays[]. Changes the window
 * (373gfx.h): the map seen from above over the whole of it, the grid as
 * large as fits, each ray drawn setOverheadRayScale times its length.
 */
KIT_PROVIDED void renderOverheadMap(void)
{
    int width, height;
    if (!currentWindowTarget(&width, &height))
        return;
    Layout layout;
    int byWidth = width / WORLD_GRID_COLUMNS, byHeight = height / WORLD_GRID_ROWS;
    layout.cell = byWidth < byHeight ? byWidth : byHeight;
    if (layout.cell < 1)
        layout.cell = 1;
    layout.left = (width - layout.cell * WORLD_GRID_COLUMNS) / 2;
    layout.top = (height - layout.cell * WORLD_GRID_ROWS) / 2;

    useColor(BACKGROUND);
    fillRect(0, 0, width, height);
    drawCells(&layout);
    for (int n = 0; n < VIEWPLANE_LENGTH; n++)
        drawWorldSegment(&layout, playerPos, (double)overheadRayScale * rays[n].vec.x,
                         (double)overheadRayScale * rays[n].vec.y, RAY_COLOR);

    double pixelsPerUnit = (double)layout.cell / WALL_SIZE;
    double radius = fmax(2.0, PLAYER_SIZE / 2.0 * pixelsPerUnit);
    drawDisc(toPixelX(&layout, playerPos.x), toPixelY(&layout, playerPos.y), radius, PLAYER_COLOR);
    double marker = 0.6 * WALL_SIZE;
    drawWorldSegment(&layout, playerPos, marker * playerDir.x, marker * playerDir.y, FACING_COLOR);
    drawWorldSegment(&layout, playerPos, 0.4 * marker * viewplaneDir.x, 0.4 * marker * viewplaneDir.y,
                     RIGHT_COLOR);
}
