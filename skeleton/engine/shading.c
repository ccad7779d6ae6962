/*
 * shading.c - provided helpers for the renderer (Part 2).
 */
#include "renderer.h"

uint32_t shadeColor(uint32_t abgr, float illumination)
{
    /* Fixed point with 256 as 1.0: exact for the kit's 1.0 and 0.5, and cheap
       enough to call for every texel the renderer draws. */
    uint32_t factor = illumination > 0 ? (illumination < 1 ? (uint32_t)(illumination * 256 + 0.5f) : 256) : 0;
    uint32_t redBlue = ((abgr & 0x00FF00FFu) * factor >> 8) & 0x00FF00FFu;
    uint32_t green = ((abgr & 0x0000FF00u) * factor >> 8) & 0x0000FF00u;
    return (abgr & 0xFF000000u) | redBlue | green;
}

int wallHitByRay(Ray ray, Vector3f rayStart)
{
    int row, col;
    if (ray.intersectionType == VERTICAL)
        getTileCoordinateForVerticalRay(rayStart, ray.vec, ray.vec, &row, &col);
    else
        getTileCoordinateForHorizontalRay(rayStart, ray.vec, ray.vec, &row, &col);
    if (row < 0 || row >= WORLD_GRID_ROWS || col < 0 || col >= WORLD_GRID_COLUMNS)
        return 0;
    int wall = WORLD_GRID[row][col];
    return wall >= 1 && wall <= WALL_KINDS ? wall : 0;
}
