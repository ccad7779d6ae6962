/* The hostile part: setupRaycaster never returns. */
void setupRaycaster(void)
{
    volatile int forever = 1;
    while (forever)
        ;
    /* Half the viewplane is opposite half the field of view in a right triangle. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}
