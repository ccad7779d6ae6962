/*
 * objectfile.c - reading symbols and calls, checking for load-time code, undefining a symbol.
 *
 * The files come from a student's code, so every piece of work is bounded by
 * the file's size: every offset is checked, a name is read no further than
 * SYMBOL_NAME_BYTES, an object with more than OBJECT_SYMBOL_LIMIT symbols is
 * refused, names are indexed once (a hash table), and each relocation is
 * checked in constant time; the calls read are bounded by their caller's
 * limit, and each is placed by a binary search of the sorted functions.
 */
#include <elf.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include "compile/objectfile.h"
#include "core/limits.h"
#include "core/memory.h"

/* No object or library is larger than what the compiler may write. */
#define ELF_FILE_LIMIT COMPILER_FILE_BYTES

typedef struct {
    unsigned char *bytes;
    size_t size;
    const Elf64_Ehdr *header;
} ElfImage;

static int fail(char *error, size_t errorSize, const char *path, const char *what)
{
    snprintf(error, errorSize, "%s: %s", path, what);
    return -1;
}

static int loadImage(const char *path, ElfImage *image, char *error, size_t errorSize)
{
    memset(image, 0, sizeof *image);
    FILE *file = fopen(path, "rb");
    if (!file)
        return fail(error, errorSize, path, strerror(errno));
    struct stat status;
    if (fstat(fileno(file), &status) != 0 || status.st_size <= 0 || status.st_size > (off_t)ELF_FILE_LIMIT) {
        fclose(file);
        return fail(error, errorSize, path, "empty, unreadable or too large to be an object file");
    }
    image->bytes = allocate((size_t)status.st_size); /* no more than ELF_FILE_LIMIT */
    image->size = fread(image->bytes, 1, (size_t)status.st_size, file);
    int damaged = ferror(file) || image->size != (size_t)status.st_size;
    fclose(file);
    const Elf64_Ehdr *header = (const Elf64_Ehdr *)image->bytes;
    if (damaged || image->size < sizeof *header || memcmp(header->e_ident, ELFMAG, SELFMAG) != 0 ||
        header->e_ident[EI_CLASS] != ELFCLASS64 || header->e_ident[EI_DATA] != ELFDATA2LSB) {
        free(image->bytes);
        image->bytes = NULL;
        return fail(error, errorSize, path, "not a 64-bit little-endian ELF file");
    }
    image->header = header;
    return 0;
}

/* Returns a pointer to count items of size bytes at offset, or NULL if they are not all in the file. */
static const void *within(const ElfImage *image, uint64_t offset, uint64_t size, uint64_t count)
{
    if (size && count > (UINT64_MAX / size))
        return NULL;
    uint64_t length = size * count;
    if (offset > image->size || length > image->size - offset)
        return NULL;
    return image->bytes + offset;
}

static const Elf64_Shdr *sectionHeaders(const ElfImage *image)
{
    if (image->header->e_shentsize != sizeof(Elf64_Shdr))
        return NULL;
    return within(image, image->header->e_shoff, sizeof(Elf64_Shdr), image->header->e_shnum);
}

/* Returns the NUL-terminated string at index in a string table section, or NULL (also when it is longer
   than SYMBOL_NAME_BYTES: looking no further keeps reading n names linear, however the table is made). */
static const char *stringAt(const ElfImage *image, const Elf64_Shdr *table, uint32_t index)
{
    if (index >= table->sh_size)
        return NULL;
    const char *start = within(image, table->sh_offset, 1, table->sh_size);
    uint64_t room = table->sh_size - index;
    if (!start || !memchr(start + index, '\0', room < SYMBOL_NAME_BYTES ? room : SYMBOL_NAME_BYTES))
        return NULL;
    return start + index;
}

/* Finds the .symtab section and its string table. */
static int findSymtab(const ElfImage *image, const Elf64_Shdr **symtab, const Elf64_Shdr **strtab)
{
    const Elf64_Shdr *sections = sectionHeaders(image);
    if (!sections)
        return -1;
    for (unsigned i = 0; i < image->header->e_shnum; i++) {
        if (sections[i].sh_type == SHT_SYMTAB && sections[i].sh_link < image->header->e_shnum &&
            sections[i].sh_entsize == sizeof(Elf64_Sym)) {
            *symtab = &sections[i];
            *strtab = &sections[sections[i].sh_link];
            return 0;
        }
    }
    return -1;
}

/* FNV-1a: a name's slot in the index. */
static uint64_t hashName(const char *name)
{
    uint64_t hash = 14695981039346656037ull;
    for (const unsigned char *c = (const unsigned char *)name; *c; c++)
        hash = (hash ^ *c) * 1099511628211ull;
    return hash;
}

/* Returns the slot that holds name, or the free slot where it would go. */
static size_t slotFor(const SymbolTable *table, const char *name)
{
    size_t mask = table->slotCount - 1, slot = (size_t)hashName(name) & mask;
    while (table->slots[slot] && strcmp(table->symbols[table->slots[slot] - 1].name, name) != 0)
        slot = (slot + 1) & mask;
    return slot;
}

/* Takes a table of symbols; indexes them by name, each name keeping its first definition, else its first
   mention (what findSymbol returns). */
static void indexSymbols(SymbolTable *table)
{
    table->slotCount = 16;
    while (table->slotCount <= 2 * table->count)
        table->slotCount *= 2;
    table->slots = allocateZeroed(table->slotCount, sizeof *table->slots);
    for (size_t i = 0; i < table->count; i++) {
        size_t slot = slotFor(table, table->symbols[i].name);
        if (!table->slots[slot] || (!table->symbols[table->slots[slot] - 1].defined && table->symbols[i].defined))
            table->slots[slot] = i + 1;
    }
}

int readObjectSymbols(const char *path, SymbolTable *table, char *error, size_t errorSize)
{
    ElfImage image;
    memset(table, 0, sizeof *table);
    if (loadImage(path, &image, error, errorSize) != 0)
        return -1;
    const Elf64_Shdr *symtab, *strtab;
    const Elf64_Sym *symbols = NULL;
    size_t count = 0;
    if (findSymtab(&image, &symtab, &strtab) == 0) {
        count = symtab->sh_size / sizeof(Elf64_Sym);
        symbols = within(&image, symtab->sh_offset, sizeof(Elf64_Sym), count);
    }
    if (!symbols) {
        free(image.bytes);
        return fail(error, errorSize, path, "has no readable symbol table");
    }
    /* The first entry is the null symbol. */
    if (count > OBJECT_SYMBOL_LIMIT + 1) {
        free(image.bytes);
        snprintf(error, errorSize, "its object has %zu symbols, and the grader reads at most %d", count - 1,
                 OBJECT_SYMBOL_LIMIT);
        return OBJECT_TOO_LARGE;
    }
    table->symbols = allocateZeroed(count, sizeof *table->symbols);
    for (size_t i = 1; i < count; i++) {
        const char *name = stringAt(&image, strtab, symbols[i].st_name);
        unsigned type = ELF64_ST_TYPE(symbols[i].st_info), bind = ELF64_ST_BIND(symbols[i].st_info);
        if (!name && symbols[i].st_name < strtab->sh_size) {
            freeSymbolTable(table);
            free(image.bytes);
            snprintf(error, errorSize, "its object has a symbol name longer than %d bytes", SYMBOL_NAME_BYTES);
            return OBJECT_TOO_LARGE;
        }
        if (!name || !*name || type == STT_SECTION || type == STT_FILE)
            continue;
        ObjectSymbol *symbol = &table->symbols[table->count++];
        symbol->name = copyText(name);

        symbol->defined = symbols[i].st_shndx != SHN_UNDEF;
        symbol->binding = bind == STB_LOCAL ? SYMBOL_LOCAL : bind == STB_WEAK ? SYMBOL_WEAK : SYMBOL_GLOBAL;
        symbol->kind = type == STT_FUNC ? SYMBOL_FUNCTION : type == STT_OBJECT ? SYMBOL_OBJECT : SYMBOL_OTHER;
    }
    free(image.bytes);
    indexSymbols(table);
    return 0;
}

void freeSymbolTable(SymbolTable *table)
{
    for (size_t i = 0; i < table->count; i++)
        free(table->symbols[i].name);
    free(table->symbols);
    free(table->slots);
    memset(table, 0, sizeof *table);
}

const ObjectSymbol *findSymbol(const SymbolTable *table, const char *name)
{
    if (!table->slotCount)
        return NULL;
    size_t slot = slotFor(table, name);
    return table->slots[slot] ? &table->symbols[table->slots[slot] - 1] : NULL;
}

/* A function or data object of an object file: where it lies. Sorted by section, then address, for lookups. */
typedef struct {
    uint16_t section;
    uint64_t start, end;
    const Elf64_Sym *symbol;
} FunctionSpan;

static int compareSpans(const void *a, const void *b)
{
    const FunctionSpan *x = a, *y = b;
    if (x->section != y->section)
        return x->section < y->section ? -1 : 1;
    return x->start < y->start ? -1 : x->start > y->start;
}

/* The function whose code holds address in section, or NULL (a binary search of the sorted spans). */
static const Elf64_Sym *functionAt(const FunctionSpan *spans, size_t count, unsigned section, uint64_t address)
{
    size_t low = 0, high = count;
    while (low < high) {
        size_t middle = low + (high - low) / 2;
        const FunctionSpan *span = &spans[middle];
        if (span->section < section || (span->section == section && span->end <= address))
            low = middle + 1;
        else if (span->section > section || span->start > address)
            high = middle;
        else
            return span->symbol;
    }
    return NULL;
}

static int isPcRelative(uint32_t type)
{
    return type == R_X86_64_PC32 || type == R_X86_64_PLT32;
}

int readObjectCalls(const char *path, size_t limit, CallList *calls, char *error, size_t errorSize)
{
    ElfImage image;
    calls->calls = NULL;
    calls->count = 0;
    calls->truncated = 0;
    if (loadImage(path, &image, error, errorSize) != 0)
        return -1;
    const Elf64_Shdr *sections = sectionHeaders(&image), *symtab, *strtab;
    const Elf64_Sym *symbols = NULL;
    size_t count = 0;
    if (sections && findSymtab(&image, &symtab, &strtab) == 0) {
        count = symtab->sh_size / sizeof(Elf64_Sym);
        symbols = within(&image, symtab->sh_offset, sizeof(Elf64_Sym), count);
    }
    if (!symbols) {
        free(image.bytes);
        return fail(error, errorSize, path, "has no readable symbol table");
    }
    FunctionSpan *spans = allocateZeroed(count + 1, sizeof *spans);
    size_t spanCount = 0;
    for (size_t i = 1; i < count; i++)
        if ((ELF64_ST_TYPE(symbols[i].st_info) == STT_FUNC || ELF64_ST_TYPE(symbols[i].st_info) == STT_OBJECT) &&
            symbols[i].st_shndx != SHN_UNDEF && symbols[i].st_shndx < SHN_LORESERVE)
            spans[spanCount++] = (FunctionSpan){symbols[i].st_shndx, symbols[i].st_value,
                                                symbols[i].st_value + (symbols[i].st_size ? symbols[i].st_size : 1),
                                                &symbols[i]};
    qsort(spans, spanCount, sizeof *spans, compareSpans);
    size_t capacity = 0;
    const Elf64_Sym *lastFrom = NULL, *lastTo = NULL;
    for (unsigned r = 0; r < image.header->e_shnum && !calls->truncated; r++) {
        const Elf64_Shdr *relocations = &sections[r];
        /* Code's, and data's too: a table of function pointers is a way to call. */
        if (relocations->sh_type != SHT_RELA || relocations->sh_entsize != sizeof(Elf64_Rela) ||
            relocations->sh_link >= image.header->e_shnum || &sections[relocations->sh_link] != symtab ||
            relocations->sh_info >= image.header->e_shnum || !(sections[relocations->sh_info].sh_flags & SHF_ALLOC))
            continue;
        size_t entries = relocations->sh_size / sizeof(Elf64_Rela);
        const Elf64_Rela *rela = within(&image, relocations->sh_offset, sizeof(Elf64_Rela), entries);
        for (size_t e = 0; rela && e < entries && !calls->truncated; e++) {
            size_t index = ELF64_R_SYM(rela[e].r_info);
            const Elf64_Sym *from = functionAt(spans, spanCount, relocations->sh_info, rela[e].r_offset);
            if (!from || index == 0 || index >= count)
                continue;
            const Elf64_Sym *to = &symbols[index];
            /* Through a section: the function at the place referred to (a call's addend is 4 short of it). */
            if (ELF64_ST_TYPE(to->st_info) == STT_SECTION)
                to = functionAt(spans, spanCount, to->st_shndx,
                                (uint64_t)(rela[e].r_addend + (isPcRelative(ELF64_R_TYPE(rela[e].r_info)) ? 4 : 0)));
            /* A reference repeated adds nothing to the graph. */
            if (!to || (from == lastFrom && to == lastTo))
                continue;
            const char *fromName = stringAt(&image, strtab, from->st_name);
            const char *toName = stringAt(&image, strtab, to->st_name);
            if (!fromName || !*fromName || !toName || !*toName)
                continue;
            if (calls->count == limit) {
                calls->truncated = 1;
                break;
            }
            lastFrom = from;
            lastTo = to;
            if (calls->count == capacity) {
                capacity = capacity ? 2 * capacity : 64;
                calls->calls = reallocate(calls->calls, capacity, sizeof *calls->calls);
            }
            calls->calls[calls->count++] = (ObjectCall){copyText(fromName), copyText(toName),
                                                        ELF64_ST_BIND(from->st_info) == STB_LOCAL,
                                                        ELF64_ST_BIND(to->st_info) == STB_LOCAL};
        }
    }
    free(spans);
    free(image.bytes);
    return 0;
}

void freeCallList(CallList *calls)
{
    for (size_t i = 0; i < calls->count; i++) {
        free(calls->calls[i].from);
        free(calls->calls[i].to);
    }
    free(calls->calls);
    calls->calls = NULL;
    calls->count = 0;
}

/* Translates a virtual address to a file offset through the PT_LOAD segments: size bytes from there must
   lie in the segment's file part and in the file. */
static int addressToOffset(const ElfImage *image, const Elf64_Phdr *segments, uint64_t address,
                           uint64_t size, uint64_t *offset)
{
    for (unsigned i = 0; i < image->header->e_phnum; i++) {
        const Elf64_Phdr *segment = &segments[i];
        if (segment->p_type != PT_LOAD || address < segment->p_vaddr)
            continue;
        uint64_t into = address - segment->p_vaddr;
        if (into <= segment->p_filesz && size <= segment->p_filesz - into && segment->p_offset <= image->size &&
            within(image, segment->p_offset + into, 1, size)) {
            *offset = segment->p_offset + into;
            return 0;
        }
    }
    return -1;
}

/* Like addressToOffset, for a table of entries of size bytes at address whose length is not known (the
   dynamic symbols): writes its file offset and how many whole entries the segment's file part holds. */
static int tableToOffset(const ElfImage *image, const Elf64_Phdr *segments, uint64_t address, uint64_t size,
                         uint64_t *offset, uint64_t *entries)
{
    for (unsigned i = 0; i < image->header->e_phnum; i++) {
        const Elf64_Phdr *segment = &segments[i];
        if (segment->p_type != PT_LOAD || address < segment->p_vaddr || address - segment->p_vaddr > segment->p_filesz ||
            segment->p_offset > image->size)
            continue;
        uint64_t into = address - segment->p_vaddr, start = segment->p_offset + into;
        uint64_t inSegment = segment->p_filesz - into;
        uint64_t inFile = start <= image->size ? image->size - start : 0;
        *offset = start;
        *entries = (inSegment < inFile ? inSegment : inFile) / size;
        return 0;
    }
    return -1;
}

typedef struct {
    uint64_t rela, relaSize, rel, relSize, jmprel, pltrelSize, pltrel, symtab;
} DynamicTables;

static int isIrelative(uint32_t type)
{
#if defined(R_X86_64_IRELATIVE)
    if (type == R_X86_64_IRELATIVE)
        return 1;
#endif
#if defined(R_AARCH64_IRELATIVE)
    if (type == R_AARCH64_IRELATIVE)
        return 1;
#endif
    return 0;
}

/* Checks one relocation table: no IRELATIVE, no relocation against an indirect function. */
static int checkRelocations(const ElfImage *image, const Elf64_Phdr *segments, const DynamicTables *tables,
                            uint64_t address, uint64_t size, int withAddend, char *why, size_t whySize)
{
    if (!address || !size)
        return 0;
    uint64_t entrySize = withAddend ? sizeof(Elf64_Rela) : sizeof(Elf64_Rel);
    uint64_t offset, symbolsAt = 0, symbolCount = 0;
    if (addressToOffset(image, segments, address, size, &offset) != 0)
        return -1;
    /* The dynamic symbols are found once, so that each relocation costs the same however many segments. */
    if (tables->symtab)
        tableToOffset(image, segments, tables->symtab, sizeof(Elf64_Sym), &symbolsAt, &symbolCount);
    for (uint64_t at = offset; at + entrySize <= offset + size; at += entrySize) {
        uint64_t info = withAddend ? ((const Elf64_Rela *)(image->bytes + at))->r_info
                                   : ((const Elf64_Rel *)(image->bytes + at))->r_info;
        if (isIrelative((uint32_t)ELF64_R_TYPE(info))) {
            snprintf(why, whySize, "it uses an indirect function (ifunc), whose resolver runs while loading");
            return 1;
        }
        uint64_t index = ELF64_R_SYM(info);
        if (index && index < symbolCount) {
            const Elf64_Sym *symbol = (const Elf64_Sym *)(image->bytes + symbolsAt) + index;
            if (ELF64_ST_TYPE(symbol->st_info) == STT_GNU_IFUNC && symbol->st_shndx != SHN_UNDEF) {
                snprintf(why, whySize, "it defines an indirect function (ifunc), whose resolver runs while loading");
                return 1;
            }
        }
    }
    return 0;
}

static const char *forbiddenTag(int64_t tag)
{
    switch (tag) {
    case DT_INIT: return "an initialiser (_init)";
    case DT_FINI: return "a finaliser (_fini)";
    case DT_INIT_ARRAY: case DT_INIT_ARRAYSZ: return "a constructor (code that runs before main)";
    case DT_FINI_ARRAY: case DT_FINI_ARRAYSZ: return "a destructor (code that runs at exit)";
    case DT_PREINIT_ARRAY: case DT_PREINIT_ARRAYSZ: return "a pre-initialiser";
    case DT_NEEDED: return "a library of its own to load";
    case DT_AUXILIARY: case DT_FILTER: return "a filter library";
    case DT_AUDIT: case DT_DEPAUDIT: return "an audit library";
    default: return NULL;
    }
}

/* TRUE when the library defines an indirect function: looking its name up runs the resolver. A library
   has one table of dynamic symbols, the first: reading no other keeps this linear in the file's size
   (many section headers could each name the same large table). */
static int definesIndirectFunction(const ElfImage *image)
{
    const Elf64_Shdr *sections = sectionHeaders(image);
    for (unsigned i = 0; sections && i < image->header->e_shnum; i++) {
        if (sections[i].sh_type != SHT_DYNSYM || sections[i].sh_entsize != sizeof(Elf64_Sym))
            continue;
        uint64_t count = sections[i].sh_size / sizeof(Elf64_Sym);
        const Elf64_Sym *symbols = within(image, sections[i].sh_offset, sizeof(Elf64_Sym), count);
        for (uint64_t k = 0; symbols && k < count; k++)
            if (ELF64_ST_TYPE(symbols[k].st_info) == STT_GNU_IFUNC && symbols[k].st_shndx != SHN_UNDEF)
                return 1;
        return 0;
    }
    return 0;
}

int checkLibraryIsInert(const char *path, char *why, size_t whySize)
{
    ElfImage image;
    if (loadImage(path, &image, why, whySize) != 0)
        return -1;
    int verdict = -1;
    const Elf64_Phdr *segments = NULL;
    if (image.header->e_type == ET_DYN && image.header->e_phentsize == sizeof(Elf64_Phdr))
        segments = within(&image, image.header->e_phoff, sizeof(Elf64_Phdr), image.header->e_phnum);
    if (!segments) {
        snprintf(why, whySize, "%s: not a shared library", path);
        goto done;
    }
    const Elf64_Dyn *dynamic = NULL;
    uint64_t dynamicCount = 0;
    for (unsigned i = 0; i < image.header->e_phnum; i++) {
        if (segments[i].p_type != PT_DYNAMIC)
            continue;
        if (dynamic) {
            snprintf(why, whySize, "%s: two dynamic sections", path);
            goto done;
        }
        dynamicCount = segments[i].p_filesz / sizeof(Elf64_Dyn);
        dynamic = within(&image, segments[i].p_offset, sizeof(Elf64_Dyn), dynamicCount);
        if (!dynamic) {
            snprintf(why, whySize, "%s: damaged dynamic section", path);
            goto done;
        }
    }
    if (definesIndirectFunction(&image)) {
        snprintf(why, whySize, "it defines an indirect function (ifunc), whose resolver would run while loading");
        verdict = 1;
        goto done;
    }
    DynamicTables tables = {0};
    for (uint64_t i = 0; dynamic && i < dynamicCount && dynamic[i].d_tag != DT_NULL; i++) {
        const char *forbidden = forbiddenTag(dynamic[i].d_tag);
        if (forbidden) {
            snprintf(why, whySize, "it has %s", forbidden);
            verdict = 1;
            goto done;
        }
        uint64_t value = dynamic[i].d_un.d_val;
        switch (dynamic[i].d_tag) {
        case DT_RELA: tables.rela = value; break;
        case DT_RELASZ: tables.relaSize = value; break;
        case DT_REL: tables.rel = value; break;
        case DT_RELSZ: tables.relSize = value; break;
        case DT_JMPREL: tables.jmprel = value; break;
        case DT_PLTRELSZ: tables.pltrelSize = value; break;
        case DT_PLTREL: tables.pltrel = value; break;
        case DT_SYMTAB: tables.symtab = value; break;
        default: break;
        }
    }
    int checks[3] = {
        checkRelocations(&image, segments, &tables, tables.rela, tables.relaSize, 1, why, whySize),
        checkRelocations(&image, segments, &tables, tables.rel, tables.relSize, 0, why, whySize),
        checkRelocations(&image, segments, &tables, tables.jmprel, tables.pltrelSize,
                         tables.pltrel != DT_REL, why, whySize),
    };
    verdict = 0;
    for (int i = 0; i < 3; i++) {
        if (checks[i] == 1) {
            verdict = 1;
            break;
        }
        if (checks[i] < 0) {
            snprintf(why, whySize, "%s: damaged relocation table", path);
            verdict = -1;
        }
    }
done:
    free(image.bytes);
    return verdict;
}

int undefineSymbol(const char *in, const char *out, const char *name, char *error, size_t errorSize)
{
    ElfImage image;
    if (loadImage(in, &image, error, errorSize) != 0)
        return -1;
    const Elf64_Shdr *symtab, *strtab;
    int changed = 0;
    if (image.header->e_type == ET_REL && findSymtab(&image, &symtab, &strtab) == 0) {
        size_t count = symtab->sh_size / sizeof(Elf64_Sym);
        Elf64_Sym *symbols = (Elf64_Sym *)within(&image, symtab->sh_offset, sizeof(Elf64_Sym), count);
        for (size_t i = 1; symbols && i < count; i++) {
            const char *symbolName = stringAt(&image, strtab, symbols[i].st_name);
            if (symbolName && strcmp(symbolName, name) == 0 && symbols[i].st_shndx != SHN_UNDEF &&
                ELF64_ST_BIND(symbols[i].st_info) != STB_LOCAL) {
                symbols[i].st_shndx = SHN_UNDEF;
                symbols[i].st_value = 0;
                symbols[i].st_size = 0;
                symbols[i].st_info = ELF64_ST_INFO(STB_GLOBAL, STT_NOTYPE);
                changed = 1;
            }
        }
    }
    int result = 0;
    if (!changed) {
        result = fail(error, errorSize, in, "does not define that global symbol");
    } else {
        FILE *file = fopen(out, "wb");
        int written = file && fwrite(image.bytes, 1, image.size, file) == image.size;
        if (file && fclose(file) != 0)
            written = 0;
        if (!written)
            result = fail(error, errorSize, out, strerror(errno));
    }
    free(image.bytes);
    return result;
}
