/*
 * objectfile.h - the little the grader needs to know about compiled student code.
 *
 * It reads 64-bit little-endian ELF files (the objects and shared libraries
 * made on the grading machine) with every offset checked, so a damaged file
 * is refused, never trusted.
 */
#ifndef GRADER_OBJECTFILE_H
#define GRADER_OBJECTFILE_H

#include <stddef.h>

typedef enum { SYMBOL_LOCAL, SYMBOL_GLOBAL, SYMBOL_WEAK } SymbolBinding;
typedef enum { SYMBOL_FUNCTION, SYMBOL_OBJECT, SYMBOL_OTHER } SymbolKind;

typedef struct {
    char *name;
    int defined;
    SymbolBinding binding;
    SymbolKind kind;
} ObjectSymbol;

typedef struct {
    ObjectSymbol *symbols;
    size_t count;
    size_t *slots;     /* the names' index, open-addressed: 1 + a symbol's position, or 0 for a free slot */
    size_t slotCount;  /* a power of two, more than twice count */
} SymbolTable;

/* What readObjectSymbols returns for an object it will not read: more than OBJECT_SYMBOL_LIMIT symbols,
   or a name longer than SYMBOL_NAME_BYTES (core/limits.h). */
#define OBJECT_TOO_LARGE (-2)

/*
 * Reads the symbol table of a relocatable object (.o) and indexes the names
 * once, so that each look-up after it takes constant time. Returns 0, -1
 * with a message when the file is not a readable object, or OBJECT_TOO_LARGE
 * with a message that names no path (it is for the student's report).
 */
int readObjectSymbols(const char *path, SymbolTable *table, char *error, size_t errorSize);
void freeSymbolTable(SymbolTable *table);

/* Returns the symbol with that name (the first definition, else the first mention), or NULL. */
const ObjectSymbol *findSymbol(const SymbolTable *table, const char *name);

/* One reference from a function's code (or a data object's contents) to a name: a call, or an address taken. */
typedef struct {
    char *from, *to;
    int fromLocal, toLocal;  /* TRUE for a static function (its name means something in its own file only) */
} ObjectCall;

typedef struct {
    ObjectCall *calls;
    size_t count;
    int truncated;           /* TRUE: there were more than the limit */
} CallList;

/*
 * Reads which function or data object of a relocatable object refers to
 * which name, from the relocations of its code and data (a table of
 * function pointers is a way to call). A function or object in a section of
 * its own that is referred to through its section is named after itself. A
 * reference repeated right after itself is read once. At most limit
 * references are read (then truncated is set). Returns 0, or -1 with a
 * message.
 */
int readObjectCalls(const char *path, size_t limit, CallList *calls, char *error, size_t errorSize);
void freeCallList(CallList *calls);

/*
 * Checks that loading a shared library runs none of its own code: no
 * initialisers or finalisers (constructors, _init), no indirect functions
 * (whose resolvers run during relocation), no libraries of its own to load.
 * Returns 0 when it is inert, 1 with the reason in why, or -1 when the file
 * cannot be read as ELF.
 */
int checkLibraryIsInert(const char *path, char *why, size_t whySize);

/*
 * Writes a copy of the object `in` to `out` in which the named function is
 * undefined: calls to it then bind at run time to whichever definition the
 * process holds. The grader's probes are built this way from the reference.
 * Returns 0, or -1 with a message.
 */
int undefineSymbol(const char *in, const char *out, const char *name, char *error, size_t errorSize);

#endif
