/* Right: along the ray by t = S / rayVec.y, through MAKE_NONZERO. */
Vector3f findInitialHorizontalRayStepVector(Vector3f rayVec, Vector3f rayStart)
{
    double northY = floor(rayStart.y / WALL_SIZE) * WALL_SIZE;
    double across = rayVec.y < 0 ? northY - rayStart.y : northY + WALL_SIZE - rayStart.y;
    double t = across * across / MAKE_NONZERO(across * rayVec.y);
    Vector3f r = {(float)(t * rayVec.x), (float)(t * rayVec.y), 1};
    return r;
}
