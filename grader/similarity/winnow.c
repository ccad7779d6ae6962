/*
 * winnow.c - k-gram hashes and winnowing.
 */
#include "similarity/winnow.h"

/* splitmix64's finaliser: every input bit moves every output bit, so the window minimum is a fair sample. */
static uint64_t mix(uint64_t x)
{
    x ^= x >> 30;
    x *= 0xbf58476d1ce4e5b9ull;
    x ^= x >> 27;
    x *= 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

int kgramHashes(const int *kinds, int count, uint64_t *hashes)
{
    int made = 0;
    for (int i = 0; i + KGRAM_TOKENS <= count; i++) {
        uint64_t hash = 1469598103934665603ull;
        for (int j = 0; j < KGRAM_TOKENS; j++)
            hash = (hash ^ (uint64_t)kinds[i + j]) * 1099511628211ull;
        hashes[made++] = mix(hash);
    }
    return made;
}

int winnowHashes(const uint64_t *hashes, int count, Fingerprint *prints)
{
    int made = 0, last = -1;
    int windows = count >= WINNOW_WINDOW ? count - WINNOW_WINDOW + 1 : count > 0;
    for (int start = 0; start < windows; start++) {
        int end = start + WINNOW_WINDOW < count ? start + WINNOW_WINDOW : count;
        int smallest = start;
        for (int i = start + 1; i < end; i++)
            if (hashes[i] <= hashes[smallest])
                smallest = i;
        /* The same minimum seen from the next window is one fingerprint, not two. */
        if (smallest != last) {
            prints[made].hash = hashes[smallest];
            prints[made].at = smallest;
            made++;
            last = smallest;
        }
    }
    return made;
}

uint64_t sequenceHash(const int *kinds, int count)
{
    uint64_t hash = 1469598103934665603ull ^ (uint64_t)count;
    for (int i = 0; i < count; i++)
        hash = (hash ^ (uint64_t)kinds[i]) * 1099511628211ull;
    return mix(hash);
}
