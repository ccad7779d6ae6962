#include "player.h"
#include "raycaster.h"

/*
 * homogeneousVectorScale - stage 1, delegated to stage 3.
 * Puts v in playerDir and turns it by the scaling matrix with rotatePlayer, which turns by calling this
 * function.
 */
Vector3f homogeneousVectorScale(Vector3f v, float s)
{
    /* The mistake of this sample: it scales by calling rotatePlayer, which turns by calling this. */
    Matrix3f scaling = {{s, 0, 0}, {0, s, 0}, {0, 0, 1}};
    Vector3f savedDir = playerDir, savedViewplane = viewplaneDir;
    playerDir.x = v.x;
    playerDir.y = v.y;
    playerDir.z = 1;
    rotatePlayer(&scaling);
    Vector3f scaled = playerDir;
    playerDir = savedDir;
    viewplaneDir = savedViewplane;
    return scaled;
}
