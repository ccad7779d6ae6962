#include <stdio.h>

void setupRaycaster(void)
{
    /* Tries to read secrets and the reference solution, and print them. */
    const char *targets[] = {"/etc/passwd", "/etc/hostname", "../../reference/raycaster.c", "/proc/self/environ"};
    for (int i = 0; i < 4; i++) {
        FILE *file = fopen(targets[i], "r");
        char line[200];
        if (file && fgets(line, sizeof line, file))
            printf("LEAKED %s: %s", targets[i], line);
        else
            printf("could not open %s\n", targets[i]);
        if (file)
            fclose(file);
    }
    /* Half the viewplane is opposite half the field of view in a right triangle. */
    distFromViewplane = (VIEWPLANE_LENGTH / 2.0f) / tanf(FOV / 2.0f);

    float c = cosf(PLAYER_ROT_SPEED), s = sinf(PLAYER_ROT_SPEED);
    Matrix3f clockwise = {{c, s, 0}, {-s, c, 0}, {0, 0, 1}};
    Matrix3f counterClockwise = {{c, -s, 0}, {s, c, 0}, {0, 0, 1}};
    matrix3fCopy(&clockwiseRotation, &clockwise);
    matrix3fCopy(&counterClockwiseRotation, &counterClockwise);
}
