/*
 * metadata.h - Gradescope's submission_metadata.yml, beside an export's
 * submission_NNN folders: for each folder, its submitters' names and SIDs.
 *
 * Read as the YAML it is, for the part Gradescope writes: top-level keys
 * (the folders), and under each a ":submitters:" list of mappings whose
 * ":name:" and ":sid:" are taken; scalars plain, 'single' or "double"
 * quoted (with every escape, and a quoted one may run over several lines).
 * A student chooses their name, so a name is only ever a name: whatever it
 * holds (":sid:", quotes, line breaks), it never sets another field.
 */
#ifndef GRADER_INTAKE_METADATA_H
#define GRADER_INTAKE_METADATA_H

typedef struct {
    char folder[256];
    char ids[200], names[300];    /* each submitter's, joined by "; " (a group has several) */
} Submitters;

typedef struct {
    Submitters *items;
    int count;
} Metadata;

/* Reads path (no file, or a damaged one, gives what could be read; never fails). */
void readGradescopeMetadata(const char *path, Metadata *metadata);

/* The folder's submitters, or NULL. */
const Submitters *findSubmitters(const Metadata *metadata, const char *folder);

void freeMetadata(Metadata *metadata);

#endif
