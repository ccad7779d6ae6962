/*
 * player.c - stage 3, correct: it turns both vectors and then renormalizes
 * them, so that rounding errors cannot make them grow or shrink over many turns.
 */
#include "player.h"
#include "raycaster.h"

void rotatePlayer(Matrix3f *rotMatrix)
{
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
    playerDir = normalizeHomogeneousVector(playerDir);
    viewplaneDir = normalizeHomogeneousVector(viewplaneDir);
}
