/*
 * api_matches_headers.c - the kit's headers declare every function of
 * kit_api.def with the signature the list gives it.
 *
 * Nothing runs: each entry is declared again after the headers, and C
 * rejects a declaration whose type differs from an earlier one, so this file
 * compiles (with -Werror) only while the headers and the list agree.
 */
#include "373assignment.h"
#include "linalg.h"
#include "map.h"
#include "player.h"
#include "raycaster.h"
#include "renderer.h"

#define PART1_FUNCTION(id, name, file, stage, call, returns, parameters) returns name parameters;
#define PART2_FUNCTION(id, name, file, stage, call, returns, parameters) returns name parameters;
#include "kit_api.def"

/* Every provided name must be declared by some header: taking its address fails to compile otherwise. */
static const void *const PROVIDED[] = {
#define PROVIDED_FUNCTION(name) (const void *)&name,
#define PROVIDED_GLOBAL(name) (const void *)&name,
#include "kit_api.def"
};

int main(void)
{
    return PROVIDED[0] == 0;
}
