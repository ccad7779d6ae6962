/* The mistake: y is taken from v2's x (a copy-paste slip). */
Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    Vector3f d = {v1.x - v2.x, v1.y - v2.x, 1};
    return d;
}
