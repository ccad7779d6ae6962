#include "vectors.h"
#include "text.h"
int writePublicVectors(const char *path, const CheckSet *set, const GradeOptions *grade, const char *repoRoot,
                       char *error, size_t errorSize)
{
    (void)path; (void)set; (void)grade; (void)repoRoot;
    formatText(error, errorSize, "not yet");
    return -1;
}
int readPublicVectors(const char *path, CheckSet *set, char *error, size_t errorSize)
{
    (void)path; (void)set;
    formatText(error, errorSize, "not yet");
    return -1;
}
