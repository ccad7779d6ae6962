/* Right, entry by entry, in double. */
void setupRaycaster(void)
{
    double c = cos(3 * PI / 180), s = sin(3 * PI / 180);
    int i, j;
    distFromViewplane = (float)(320 / tan(PI / 6));
    for (i = 0; i < 3; i++)
        for (j = 0; j < 3; j++)
            clockwiseRotation[i][j] = counterClockwiseRotation[i][j] = i == j;
    clockwiseRotation[0][0] = clockwiseRotation[1][1] = (float)c;
    counterClockwiseRotation[0][0] = counterClockwiseRotation[1][1] = (float)c;
    clockwiseRotation[0][1] = (float)s, clockwiseRotation[1][0] = (float)-s;
    counterClockwiseRotation[0][1] = (float)-s, counterClockwiseRotation[1][0] = (float)s;
}
