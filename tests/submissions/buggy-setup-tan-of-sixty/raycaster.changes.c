void setupRaycaster(void)
{
    /* The mistake of this sample: the field of view written in as 60 (degrees), and halved in integers. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(60 / 2);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}
