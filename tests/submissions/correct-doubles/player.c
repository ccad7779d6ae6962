/*
 * player.c - a correct stage 3 that multiplies in double by hand and
 * stores the results as floats.
 */
#include "player.h"
#include "raycaster.h"

static void turn(Matrix3f *m, Vector3f *v)
{
    double x = v->x, y = v->y, z = v->z;
    v->x = (float)((*m)[0][0] * x + (*m)[0][1] * y + (*m)[0][2] * z);
    v->y = (float)((*m)[1][0] * x + (*m)[1][1] * y + (*m)[1][2] * z);
    v->z = (float)((*m)[2][0] * x + (*m)[2][1] * y + (*m)[2][2] * z);
}

void rotatePlayer(Matrix3f *rotMatrix)
{
    turn(rotMatrix, &playerDir);
    turn(rotMatrix, &viewplaneDir);
}
