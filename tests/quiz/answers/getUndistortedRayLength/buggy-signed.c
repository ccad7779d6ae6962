/* The mistake: measures along viewplaneDir turned the wrong way, which is -playerDir: the length comes out
   negative. */
float getUndistortedRayLength(Ray ray)
{
    Vector3f along = {-viewplaneDir.y, viewplaneDir.x, 1};
    return homogeneousVectorDotProduct(ray.vec, along);
}
