/*
 * objectfile_test.c - the grader's reader of compiled student objects
 * (grader/compile/objectfile.c) on objects the compiler made from hostile
 * assembler: the names' index answers as a scan of the whole table does, a
 * file with more than OBJECT_SYMBOL_LIMIT symbols or a name longer than
 * SYMBOL_NAME_BYTES is refused with a reason that names no path, and damaged
 * string tables are refused or skipped, never read past.
 *
 *   objectfile_test SCRATCH_DIR     (needs cc on PATH)
 */
#include <elf.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "compile/objectfile.h"
#include "core/limits.h"

static int failures;

static void check(int condition, const char *what)
{
    printf("%s %s\n", condition ? "ok" : "FAIL", what);
    failures += !condition;
}

static const char *scratch;

/* Takes assembler text; assembles it into SCRATCH/NAME.o and returns that path (static storage). */
static const char *assemble(const char *name, const char *assembler)
{
    static char object[4096];
    char source[4096], command[9000];
    snprintf(source, sizeof source, "%s/%s.s", scratch, name);
    snprintf(object, sizeof object, "%s/%s.o", scratch, name);
    FILE *file = fopen(source, "w");
    if (!file || fputs(assembler, file) < 0 || fclose(file) != 0) {
        fprintf(stderr, "cannot write %s\n", source);
        exit(1);
    }
    snprintf(command, sizeof command, "cc -c -o '%s' '%s'", object, source);
    if (system(command) != 0) {
        fprintf(stderr, "cannot assemble %s\n", source);
        exit(1);
    }
    return object;
}

/* The answer findSymbol gave before it had an index: a scan of every symbol, the first definition else
   the first mention. */
static const ObjectSymbol *scanFor(const SymbolTable *table, const char *name)
{
    const ObjectSymbol *found = NULL;
    for (size_t i = 0; i < table->count; i++)
        if (strcmp(table->symbols[i].name, name) == 0 && (!found || (!found->defined && table->symbols[i].defined)))
            found = &table->symbols[i];
    return found;
}

/* 3,000 undefined global names, and 1,000 defined globals each beside a local label. */
static void testIndexAgreesWithAScan(void)
{
    const char *object = assemble("mixed", ".altmacro\n"
                                           ".macro mention n\n.globl used_\\n\n.endm\n"
                                           ".macro define n\nlocal_\\n: .byte 0\n.globl both_\\n\nboth_\\n: .byte 0\n.endm\n"
                                           ".data\n.set i, 0\n.rept 3000\nmention %i\n.set i, i+1\n.endr\n"
                                           ".set i, 0\n.rept 1000\ndefine %i\n.set i, i+1\n.endr\n");
    SymbolTable table;
    char error[256];
    check(readObjectSymbols(object, &table, error, sizeof error) == 0, "an object with 5,000 symbols is read");
    int agree = 1;
    for (size_t i = 0; i < table.count; i++)
        agree &= findSymbol(&table, table.symbols[i].name) == scanFor(&table, table.symbols[i].name);
    check(agree, "every name's look-up gives what a scan of the whole table gives");
    const ObjectSymbol *both = findSymbol(&table, "both_7");
    check(both && both->defined && both->binding == SYMBOL_GLOBAL, "a defined global is found as defined");
    const ObjectSymbol *used = findSymbol(&table, "used_2999");
    check(used && !used->defined, "an undefined name is found as undefined");
    check(!findSymbol(&table, "used_3000") && !findSymbol(&table, "") && !findSymbol(&table, "both_"),
          "names the object does not have are not found");
    freeSymbolTable(&table);
    check(!findSymbol(&table, "used_1"), "a freed table finds nothing");
}

static void testTooManySymbols(void)
{
    char assembler[512], error[256];
    SymbolTable table;
    /* Four symbols of the assembler's own (the sections, the counter) come with it. */
    snprintf(assembler, sizeof assembler,
             ".altmacro\n.macro mention n\n.globl name_\\n\n.endm\n.set i, 0\n.rept %d\nmention %%i\n"
             ".set i, i+1\n.endr\n", OBJECT_SYMBOL_LIMIT - 8);
    check(readObjectSymbols(assemble("just-under", assembler), &table, error, sizeof error) == 0,
          "an object just under OBJECT_SYMBOL_LIMIT symbols is read");
    freeSymbolTable(&table);
    snprintf(assembler, sizeof assembler,
             ".altmacro\n.macro mention n\n.globl name_\\n\n.endm\n.set i, 0\n.rept %d\nmention %%i\n"
             ".set i, i+1\n.endr\n", OBJECT_SYMBOL_LIMIT + 1);
    const char *object = assemble("too-many", assembler);
    int read = readObjectSymbols(object, &table, error, sizeof error);
    check(read == OBJECT_TOO_LARGE, "an object with more than OBJECT_SYMBOL_LIMIT symbols is refused");
    check(strstr(error, "symbols") && !strstr(error, scratch), "the reason says symbols and names no path");
    check(table.count == 0 && !findSymbol(&table, "name_1"), "a refused object leaves an empty table");
}

static void testLongName(void)
{
    size_t length = SYMBOL_NAME_BYTES + 10;
    char *assembler = malloc(length + 64), error[256];
    strcpy(assembler, ".globl ");
    memset(assembler + 7, 'n', length);
    strcpy(assembler + 7 + length, "\n");
    SymbolTable table;
    int read = readObjectSymbols(assemble("long-name", assembler), &table, error, sizeof error);
    check(read == OBJECT_TOO_LARGE && strstr(error, "longer than"),
          "a symbol name longer than SYMBOL_NAME_BYTES refuses the object");
    free(assembler);
}

/* Rewrites the object's string table of symbol names so that no name ends: every name then runs to the
   end of the table (the read must stop at SYMBOL_NAME_BYTES, not scan the table once per name). */
static void testUnterminatedNames(void)
{
    const char *object = assemble("unterminated", ".globl a\n.globl b\n.globl c\n");
    FILE *file = fopen(object, "r+b");
    Elf64_Ehdr header;
    int patched = 0;
    if (file && fread(&header, sizeof header, 1, file) == 1) {
        for (unsigned i = 0; i < header.e_shnum; i++) {
            Elf64_Shdr section, strings;
            fseek(file, (long)(header.e_shoff + i * sizeof section), SEEK_SET);
            if (fread(&section, sizeof section, 1, file) != 1 || section.sh_type != SHT_SYMTAB)
                continue;
            fseek(file, (long)(header.e_shoff + section.sh_link * sizeof strings), SEEK_SET);
            if (fread(&strings, sizeof strings, 1, file) != 1)
                break;
            fseek(file, (long)strings.sh_offset, SEEK_SET);
            for (uint64_t k = 0; k < strings.sh_size; k++)
                fputc('x', file);
            patched = 1;
        }
    }
    if (file)
        fclose(file);
    check(patched, "the object's names were made to run on");
    SymbolTable table;
    char error[256];
    int read = readObjectSymbols(object, &table, error, sizeof error);
    check(read != 0 || table.count == 0, "names that never end are refused, never read past their table");
    if (read == 0)
        freeSymbolTable(&table);
}

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: objectfile_test SCRATCH_DIR\n");
        return 2;
    }
    scratch = argv[1];
    testIndexAgreesWithAScan();
    testTooManySymbols();
    testLongName();
    testUnterminatedNames();
    printf("%d failed\n", failures);
    return failures != 0;
}
