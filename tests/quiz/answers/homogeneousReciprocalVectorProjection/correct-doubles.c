/* Right, in doubles. */
Vector3f homogeneousReciprocalVectorProjection(Vector3f v1, Vector3f v2)
{
    double top = (double)v1.x * v1.x + (double)v1.y * v1.y;
    double bottom = (double)v1.x * v2.x + (double)v1.y * v2.y;
    double k = top / MAKE_NONZERO(bottom);
    Vector3f r = {(float)(k * v2.x), (float)(k * v2.y), 1};
    return r;
}
