/*
 * provided.h - how the engine defines the kit's provided code.
 *
 * A student file written against the 2015 kit carries its own copies of the
 * provided code: the globals above its DO NOT MODIFY banner, the provided
 * functions below it. Today's student files hold only the student's code.
 * Both must link, so every provided function and global the 2015 student
 * files held is defined here as a weak symbol: a file that brings its own
 * copy wins, and a file that does not uses the engine's.
 */
#ifndef PROVIDED_H
#define PROVIDED_H

#define KIT_PROVIDED __attribute__((weak))

#endif
