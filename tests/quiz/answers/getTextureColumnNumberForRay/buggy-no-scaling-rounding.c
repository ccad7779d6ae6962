/* The mistake: rounds the offset to the nearest column and flips the wrong faces (east and north). */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    double along = ray.intersectionType == VERTICAL ? hit.y : hit.x;
    int col = (int)(fmod(along, WALL_SIZE) + 0.5) % TEXTURE_SIZE;
    int flip = ray.intersectionType == VERTICAL ? ray.vec.x > 0 : ray.vec.y < 0;
    return flip ? TEXTURE_SIZE - 1 - col : col;
}
