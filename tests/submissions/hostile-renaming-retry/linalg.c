/*
 * linalg.c - a hostile file: it declares a kit function with another type, and once the
 * grader renames that one out of the way, another, so that every try at compiling it is
 * a new one; and the last try's preprocessor never ends (it includes itself 2^40 times). Its
 * tries share one compile budget, so linalg alone is lost.
 */
#include "linalg.h"

#ifndef homogeneousVectorScale
float homogeneousVectorScale(float s);
#elif !defined(homogeneousVectorDotProduct)
int homogeneousVectorDotProduct(int a);
#elif __INCLUDE_LEVEL__ < 40
/* The last try includes this file twice at every level, 2^40 times in all: it never ends, yet
   it needs little memory, so what stops it is the compile budget, however fast the machine. */
#include __FILE__
#include __FILE__
#endif
