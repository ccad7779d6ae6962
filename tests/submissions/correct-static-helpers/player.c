/*
 * player.c - a correct stage 3 through a static helper.
 */
#include "player.h"
#include "raycaster.h"

static void turn(Vector3f *v, Matrix3f *m)
{
    matrixVectorMultiply(m, v);
}

void rotatePlayer(Matrix3f *rotMatrix)
{
    turn(&playerDir, rotMatrix);
    turn(&viewplaneDir, rotMatrix);
}
