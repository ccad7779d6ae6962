#include "batch.h"
#include "text.h"
int runBatch(const BatchOptions *options, const CheckSet *set, const GradeOptions *grade, char *error,
             size_t errorSize)
{
    (void)options; (void)set; (void)grade;
    formatText(error, errorSize, "batch: not yet");
    return -1;
}
