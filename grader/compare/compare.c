#include "compare.h"
#include "text.h"
int runComparison(const CompareOptions *options, const BuildOptions *build, char *error, size_t errorSize)
{
    (void)options; (void)build;
    formatText(error, errorSize, "compare: not yet");
    return -1;
}
