/* The mistake: the field of view taken as 60, in degrees, by tan. */
void setupRaycaster(void)
{
    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(60.0f / 2.0f);
    clockwiseRotation[0][0] = c, clockwiseRotation[0][1] = s, clockwiseRotation[1][0] = -s, clockwiseRotation[1][1] = c;
    counterClockwiseRotation[0][0] = c, counterClockwiseRotation[0][1] = -s;
    counterClockwiseRotation[1][0] = s, counterClockwiseRotation[1][1] = c;
}
