/*
 * quiz.h - the two Moodle question banks of the 2015 course (make moodle):
 * the programming bank, one CodeRunner question for every student
 * function, and the theory bank, numerical and multiple-choice questions
 * on the ideas of each stage, all from one seed.
 */
#ifndef GRADER_QUIZ_QUIZ_H
#define GRADER_QUIZ_QUIZ_H

#include <stdint.h>
#include "core/text_buffer.h"
#include "quiz/support.h"

/* The categories the banks' questions go in, under the course's top category. */
#define PROGRAMMING_CATEGORY "Ray caster programming quiz"
#define THEORY_CATEGORY "Ray caster theory quiz"

/* Appends the whole programming bank (a Moodle XML file) for the seed. */
void appendProgrammingBank(Text *out, const KitSources *kit, uint64_t seed);

/* Appends the whole theory bank for the seed. When proof is not NULL, also appends to it one line for every
   numerical variant: its name, answer, tolerance and the known mistakes' values (tests/quiz reads them). */
void appendTheoryBank(Text *out, Text *proof, uint64_t seed);

#endif
