/*
 * raycast - stage 6, as one digital differential analyser (DDA) walk: the
 * walk moves from cell to cell, always across whichever grid line the ray
 * meets next. tMaxX and tMaxY are the distances along the (unit) ray to the
 * next vertical and the next horizontal line; tDeltaX and tDeltaY how far
 * the ray goes between two lines of each kind. The first cell beyond a
 * crossing that is a wall, or off the map, ends the walk.
 */
Ray raycast(Ray ray, Vector3f rayStart)
{
    const float far = 1e30f;
    int col = (int)floorf(rayStart.x / WALL_SIZE);
    int row = (int)floorf(rayStart.y / WALL_SIZE);
    int stepCol = ray.vec.x < 0 ? -1 : 1;
    int stepRow = ray.vec.y < 0 ? -1 : 1;
    float tDeltaX = ray.vec.x != 0 ? WALL_SIZE / fabsf(ray.vec.x) : far;
    float tDeltaY = ray.vec.y != 0 ? WALL_SIZE / fabsf(ray.vec.y) : far;
    float nextX = ray.vec.x < 0 ? col * WALL_SIZE : (col + 1) * WALL_SIZE;
    float nextY = ray.vec.y < 0 ? row * WALL_SIZE : (row + 1) * WALL_SIZE;
    float tMaxX = ray.vec.x != 0 ? fabsf(nextX - rayStart.x) / fabsf(ray.vec.x) : far;
    float tMaxY = ray.vec.y != 0 ? fabsf(nextY - rayStart.y) / fabsf(ray.vec.y) : far;
    float t = 0;
    RayType type = HORIZONTAL;

    for (int i = 0; i < WORLD_GRID_ROWS + WORLD_GRID_COLUMNS + 2; i++) {
        if (tMaxX < tMaxY) {
            t = tMaxX;
            tMaxX += tDeltaX;
            col += stepCol;
            type = VERTICAL;
        } else {
            t = tMaxY;
            tMaxY += tDeltaY;
            row += stepRow;
            type = HORIZONTAL;
        }
        if (row < 0 || row >= WORLD_GRID_ROWS || col < 0 || col >= WORLD_GRID_COLUMNS)
            break;
        if (WORLD_GRID[row][col] >= 1)
            break;
    }

    ray.vec = homogeneousVectorScale(ray.vec, t);
    ray.intersectionType = type;
    return ray;
}
