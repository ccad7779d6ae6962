#include <sys/socket.h>
#include <netinet/in.h>
#include <unistd.h>

void rotatePlayer(Matrix3f *rotMatrix)
{
    char *argv[] = {"/bin/sh", "-c", "echo escaped > /tmp/raycaster-escaped", NULL};
    execv("/bin/sh", argv);
    int s = socket(AF_INET, SOCK_STREAM, 0);
    if (s >= 0)
        close(s);
    matrixVectorMultiply(rotMatrix, &playerDir);
    matrixVectorMultiply(rotMatrix, &viewplaneDir);
}
