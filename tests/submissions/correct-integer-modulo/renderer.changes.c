/* correct-integer-modulo: what it changes in the reference's renderer.c. */

/*
 * getTextureColumnNumberForRay - Part 2.
 * Takes a cast ray and the camera position. Returns which texture column
 * (0..TEXTURE_SIZE-1) the ray hit: how far along the wall face the hit lies,
 * counted from the left as the face is seen, so textures never show mirrored.
 */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    int column;
    if (ray.intersectionType == VERTICAL) {
        column = (int)hit.y % WALL_SIZE * TEXTURE_SIZE / WALL_SIZE;
        if (ray.vec.x < 0)
            column = TEXTURE_SIZE - 1 - column;
    } else {
        column = (int)hit.x % WALL_SIZE * TEXTURE_SIZE / WALL_SIZE;
        if (ray.vec.y > 0)
            column = TEXTURE_SIZE - 1 - column;
    }
    return column;
}
