/* The mistake of this sample: any cell that is not 0 stops the ray, so the
   P cell (-1), which is open floor, is taken for a wall. */
static int tileStopsRay(Vector3f tile)
{
    if (tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS || tile.y < 0 || tile.y >= WORLD_GRID_ROWS)
        return TRUE;
    return WORLD_GRID[(int)tile.y][(int)tile.x] != 0;
}
