/* Right, without the linalg functions, in double. */
void initializeRayDirections(void)
{
    int n;
    for (n = 0; n < VIEWPLANE_LENGTH; n++) {
        double offset = VIEWPLANE_LENGTH / 2 - n;
        double x = distFromViewplane * playerDir.x - offset * viewplaneDir.x;
        double y = distFromViewplane * playerDir.y - offset * viewplaneDir.y;
        double length = sqrt(x * x + y * y);
        rays[n].vec.x = (float)(x / length);
        rays[n].vec.y = (float)(y / length);
        rays[n].vec.z = 1;
    }
}
