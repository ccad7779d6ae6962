/* Right: the ray's length times the cosine of its angle to playerDir. */
float getUndistortedRayLength(Ray ray)
{
    double length = sqrt((double)ray.vec.x * ray.vec.x + (double)ray.vec.y * ray.vec.y);
    double cosine = length > 0 ? (ray.vec.x * playerDir.x + ray.vec.y * playerDir.y) / length : 1;
    return (float)fabs(length * cosine);
}
