/* Right, with integer arithmetic on the floor of the hit. */
int getTextureColumnNumberForRay(Ray ray, Vector3f rayStart)
{
    float alongF = ray.intersectionType == VERTICAL ? rayStart.y + ray.vec.y : rayStart.x + ray.vec.x;
    int along = (int)floorf(alongF);
    int col = ((along % WALL_SIZE) + WALL_SIZE) % WALL_SIZE * TEXTURE_SIZE / WALL_SIZE;
    if (ray.intersectionType == VERTICAL ? ray.vec.x < 0 : ray.vec.y > 0)
        col = TEXTURE_SIZE - 1 - col;
    return col;
}
