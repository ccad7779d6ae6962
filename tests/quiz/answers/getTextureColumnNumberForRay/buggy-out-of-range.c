/* The mistake: the offset is not taken within the cell: columns far beyond 63. */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    Vector3f hit = homogeneousVectorAdd(rayStart, ray.vec);
    int col = (int)(ray.intersectionType == VERTICAL ? hit.y : hit.x);
    int flip = ray.intersectionType == VERTICAL ? ray.vec.x < 0 : ray.vec.y > 0;
    return flip ? TEXTURE_SIZE - 1 - col : col;
}
