void setupRaycaster(void)
{
    /* The mistake of this sample: FOV taken for degrees and converted to radians again. */
    float fovRadians = FOV * PI / 180.0f;
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(fovRadians / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}
