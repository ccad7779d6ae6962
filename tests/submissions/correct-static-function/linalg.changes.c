static Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    Vector3f scaled = {s * v.x, s * v.y, 1};
    return scaled;
}
