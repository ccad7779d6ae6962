/* Takes a tile from getTileCoordinateFor...Ray; returns TRUE when it is off the map or a wall. */
static int tileStopsRay(Vector3f tile)
{
    if (tile.x < 0 || tile.x >= WORLD_GRID_COLUMNS || tile.y < 0 || tile.y >= WORLD_GRID_ROWS)
        return TRUE;
    /* The mistake of this sample: the grid read as [x][y], column first; it is [row][column]. */
    return WORLD_GRID[(int)tile.x][(int)tile.y] >= 1;
}
