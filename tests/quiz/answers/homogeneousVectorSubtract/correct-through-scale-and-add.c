/* Right: v1 + (-1) v2, through the kit's own functions. */
Vector3f homogeneousVectorSubtract(Vector3f v1, Vector3f v2)
{
    return homogeneousVectorAdd(v1, homogeneousVectorScale(v2, -1.0f));
}
