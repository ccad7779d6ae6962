/* buggy-texcol-no-flip: what it changes in the reference's renderer.c. */

/*
 * getTextureColumnNumberForRay - Part 2.
 * Takes a cast ray and the camera position. Returns which texture column
 * (0..TEXTURE_SIZE-1) the ray hit: how far along the wall face the hit lies,
 * counted from the left as the face is seen, so textures never show mirrored.
 */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    int vertical = ray.intersectionType == VERTICAL;
    double along = vertical ? hit.y : hit.x;
    double offset = along - floor(along / WALL_SIZE) * WALL_SIZE;
    int col = (int)(offset * TEXTURE_SIZE / WALL_SIZE);
    if (!(col >= 0 && col < TEXTURE_SIZE))
        col = 0;
    /* Looking east or north the face's left is toward smaller y or x; otherwise flip. */
    /* The mistake of this sample: no face is counted from its other end. */
    int flip = 0;
    return flip ? TEXTURE_SIZE - 1 - col : col;
}
