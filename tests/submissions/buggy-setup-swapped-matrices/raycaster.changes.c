void setupRaycaster(void)
{
    /* Half the viewplane is opposite half the field of view in a right triangle. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    /* The mistake of this sample: the two matrices are swapped. */
    matrix3fCopy(&clockwiseRotation, &counterClockwise);
    matrix3fCopy(&counterClockwiseRotation, &clockwise);
}
