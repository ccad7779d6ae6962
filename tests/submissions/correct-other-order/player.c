/*
 * player.c - a correct stage 3 that turns viewplaneDir first, through a
 * copy that is written back.
 */
#include "player.h"
#include "raycaster.h"

void rotatePlayer(Matrix3f *rotMatrix)
{
    Vector3f right = viewplaneDir, facing = playerDir;
    matrixVectorMultiply(rotMatrix, &right);
    matrixVectorMultiply(rotMatrix, &facing);
    viewplaneDir = right;
    playerDir = facing;
}
