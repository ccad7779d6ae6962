/* Right, written out. */
Vector3f homogeneousVectorProjection(Vector3f v1, Vector3f v2)
{
    double along = (double)v1.x * v2.x + (double)v1.y * v2.y;
    double squared = (double)v2.x * v2.x + (double)v2.y * v2.y;
    double k = along / MAKE_NONZERO(squared);
    Vector3f r = {(float)(v2.x * k), (float)(v2.y * k), 1};
    return r;
}
