/* Right, in double precision. */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    double x = (double)v.x * s, y = (double)v.y * s;
    Vector3f r;
    r.x = (float)x;
    r.y = (float)y;
    r.z = 1;
    return r;
}
