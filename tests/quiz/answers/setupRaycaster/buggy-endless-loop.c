/* The mistake: a loop that never ends (the counter is never changed). */
void setupRaycaster(void)
{
    int i = 0;
    float d = 0;
    while (i < 1)
        d += 1.0f;
    distFromViewplane = d;
}
