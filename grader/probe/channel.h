/*
 * channel.h - whole reads and writes on a probe's descriptors, retried
 * through interruptions and short transfers.
 */
#ifndef GRADER_CHANNEL_H
#define GRADER_CHANNEL_H

#include <stddef.h>

/* Each returns 0 once all size bytes have gone (or come), -1 when the descriptor failed or ended first. */
int writeAllTo(int fd, const void *data, size_t size);
int readAllFrom(int fd, void *data, size_t size);

#endif
